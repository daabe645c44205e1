//! `[design]`: a system outside the trajectory (the model's group `design`): its
//! variables (an independent-variable component, optimized unless `opt = false`), and
//! its outputs as expressions of them (one component), feeding parameters whose `source`
//! names an output, and bounded by `[[design.constraints]]`.

use crate::check::units;
use crate::error::FileError;
use crate::parse::Parsed;
use crate::path;
use crate::schema::DesignSpec;
use dymos::ProblemBuilder;
use dymos_expr::{ExprComponent, Program, Table};
use dymos_model::{Constraint, DesignVar, Group, IndepVarComp};

/// The design system, ready to be put into a problem.
pub(crate) struct Design {
    group: Group,
}

/// The design system of the file, if it has one.
pub(crate) fn build(p: &Parsed, tables: &[(String, Table)]) -> Result<Option<Design>, FileError> {
    let Some(d) = &p.spec.design else {
        return Ok(None);
    };
    let mut ivc = IndepVarComp::new();
    for (n, v) in d.variables.iter() {
        ivc = ivc.with_output(n, &[v.value], v.units.as_deref().and_then(units));
    }
    let mut group = Group::new();
    group.add_ivc("ivc", ivc, &["*"]);
    if !d.outputs.is_empty() {
        group.add_ad("comp", component(p, d, tables)?, &["*"]);
    }
    Ok(Some(Design { group }))
}

/// The outputs' component (dymos-expr's [`ExprComponent`]): every design variable an
/// expression reads is an input, in the variable's units.
fn component(
    p: &Parsed,
    d: &DesignSpec,
    tables: &[(String, Table)],
) -> Result<ExprComponent, FileError> {
    let mut b = Program::builder();
    let used: Vec<String> = d
        .outputs
        .iter()
        .filter_map(|o| dymos_expr::names(&o.expr).ok())
        .flatten()
        .collect();
    let inputs: Vec<(&String, Option<&str>)> = d
        .variables
        .iter()
        .filter(|(n, _)| used.contains(n))
        .map(|(n, v)| (n, v.units.as_deref().and_then(units)))
        .collect();
    for (n, _) in &inputs {
        b = b.input(n);
    }
    for (n, v) in d.constants.iter() {
        b = b.constant(n, *v);
    }
    for (n, t) in tables {
        b = b.table(n, t.clone());
    }
    for o in &d.outputs {
        b = b.output(&o.name, &o.expr);
    }
    let fail = |e: dymos_expr::ExprError| {
        let k = e
            .output
            .as_ref()
            .and_then(|o| d.outputs.iter().position(|x| &x.name == o));
        match k {
            Some(k) => {
                let at = path!["design", "outputs", k, "expr"];
                crate::ode::expr_error(p, &at, &e)
            }
            None => {
                let at = path!["design"];
                FileError::Expr {
                    at: p.at(&at),
                    key: p.key(&at),
                    message: e.to_string(),
                }
            }
        }
    };
    let mut c = ExprComponent::new(b.build().map_err(fail)?);
    let outputs = d
        .outputs
        .iter()
        .map(|o| (&o.name, o.units.as_deref().and_then(units)));
    for (n, u) in inputs.into_iter().chain(outputs) {
        if let Some(u) = u {
            c = c.units(n, u).map_err(fail)?;
        }
    }
    Ok(c)
}

impl Design {
    /// Put the system into the problem: the group `design`, its design variables and
    /// constraints, and the connections to the parameters whose `source` it is.
    pub(crate) fn attach(self, p: &Parsed, b: &mut ProblemBuilder) -> Result<(), FileError> {
        let d = p.spec.design.clone().unwrap_or_default();
        b.add_system("design", self.group);
        for (n, v) in d.variables.iter().filter(|(_, v)| v.opt != Some(false)) {
            let mut dv = DesignVar::new().bounds(
                v.lower.unwrap_or(f64::NEG_INFINITY),
                v.upper.unwrap_or(f64::INFINITY),
            );
            if v.scaler.is_some() || v.adder.is_some() {
                dv = dv.scaler(v.scaler.unwrap_or(1.0), v.adder.unwrap_or(0.0));
            } else if v.ref_.is_some() || v.ref0.is_some() {
                dv = dv.refs(v.ref0.unwrap_or(0.0), v.ref_.unwrap_or(1.0));
            }
            b.add_design_var(&format!("design.{n}"), dv);
        }
        for (k, c) in d.constraints.iter().enumerate() {
            let known =
                d.outputs.iter().any(|o| o.name == c.name) || d.variables.get(&c.name).is_some();
            if !known {
                let at = path!["design", "constraints", k, "name"];
                return Err(FileError::Invalid {
                    at: p.at(&at),
                    key: p.key(&at),
                    message: format!("'{}' is not a design output or variable", c.name),
                });
            }
            let mut con = match c.equals {
                Some(v) => Constraint::equals(v),
                None => Constraint::new()
                    .lower(c.lower.unwrap_or(f64::NEG_INFINITY))
                    .upper(c.upper.unwrap_or(f64::INFINITY)),
            };
            if c.scaler.is_some() || c.adder.is_some() {
                con = con.scaler(c.scaler.unwrap_or(1.0), c.adder.unwrap_or(0.0));
            } else if c.ref_.is_some() || c.ref0.is_some() {
                con = con.refs(c.ref0.unwrap_or(0.0), c.ref_.unwrap_or(1.0));
            }
            b.add_constraint(&format!("design.{}", c.name), con);
        }
        for (n, t) in p.spec.trajectory.parameters.iter() {
            if let Some(src) = &t.source {
                b.connect_trajectory_parameter(&format!("design.{src}"), n);
            }
        }
        for ph in &p.spec.phase {
            for (n, par) in ph.parameters.iter() {
                if let Some(src) = &par.source {
                    b.connect_parameter(&format!("design.{src}"), &ph.name, n);
                }
            }
        }
        Ok(())
    }
}
