//! The phase's expression quantities (`name = expression` of its constraints, objective
//! and timeseries outputs) compiled into one [`Program`]: checked (names, units, repeats,
//! cycles), ordered so that each reads only earlier ones, with the phase variables it
//! reads as inputs. The transcription evaluates it at every node (`expression_nodes.rs`),
//! a simulation at the simulated nodes.

use super::Phase;
use super::expression_error::ExpressionProblem;
use super::expression_error::nearest;
use super::expressions::{PhaseExpr, is_name};
use crate::error::DymosError;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::transcription::build::{rate_units, rate2_units};
use dymos_expr::{DiagnosedExpr, ExprComponent, Program};
use std::sync::Arc;

/// A name an expression may read: its size per node, units, what it is, and whether the
/// timeseries holds it.
pub(super) struct Readable {
    pub name: String,
    pub size: usize,
    pub units: Option<String>,
    pub kind: &'static str,
    pub in_timeseries: bool,
}

/// Every name an expression of the phase may read (its quantities aside).
pub(super) fn readable<O: OdeSystem>(ph: &super::Phase<O>, sig: &OdeSignature) -> Vec<Readable> {
    let tu = &ph.time.units;
    let var = |name: String, size, units: Option<String>, kind, ts| Readable {
        name,
        size,
        units,
        kind,
        in_timeseries: ts,
    };
    let mut v = vec![var("time".into(), 1, tu.clone(), "the time", true)];
    for t in ["time_phase", "t_initial", "t_duration"] {
        v.push(var(t.into(), 1, tu.clone(), "a time variable", false));
    }
    for (s, o) in &ph.states {
        v.push(var(s.clone(), o.size, o.units.clone(), "a state", true));
    }
    let controls = ph
        .controls
        .iter()
        .map(|(c, o)| (c, o.size, &o.units, "a control"))
        .chain(
            ph.polynomial_controls
                .iter()
                .map(|(c, o)| (c, o.size, &o.units, "a polynomial control")),
        );
    for (c, size, u, kind) in controls {
        v.push(var(c.clone(), size, u.clone(), kind, true));
        let rate = "a control rate";
        v.push(var(
            format!("{c}_rate"),
            size,
            rate_units(u, tu),
            rate,
            true,
        ));
        v.push(var(
            format!("{c}_rate2"),
            size,
            rate2_units(u, tu),
            rate,
            true,
        ));
    }
    for (p, o) in &ph.params {
        let ts = o.include_timeseries;
        v.push(var(
            p.clone(),
            o.val.len(),
            o.units.clone(),
            "a parameter",
            ts,
        ));
    }
    for o in &sig.outputs {
        v.push(var(
            o.name.clone(),
            o.size,
            o.units.clone(),
            "an ODE output",
            true,
        ));
    }
    v
}

/// Units `a` and `b` are the same (both none, or converting with factor 1 and no offset).
fn same_units(a: Option<&str>, b: Option<&str>) -> bool {
    match (a, b) {
        (None, None) => true,
        (Some(a), Some(b)) => dymos_model::units::conversion(Some(a), Some(b))
            .is_ok_and(|(f, o)| (f - 1.0).abs() < 1e-12 && o == 0.0),
        _ => false,
    }
}

/// The compiled quantities of a phase.
pub(crate) struct PhaseProgram {
    /// The program: one output per quantity (and `time_phase` when read).
    pub program: Arc<Program>,
    /// Its inputs: phase variables by name, with their sizes per node.
    pub inputs: Vec<(String, usize)>,
    /// Its outputs with their units, in evaluation order.
    pub outputs: Vec<(String, Option<String>)>,
}

impl PhaseProgram {
    /// The component evaluating the quantities at `n` nodes, its failures diagnosed.
    pub fn component<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        n: usize,
    ) -> Result<DiagnosedExpr, DymosError> {
        // Inputs unitless: each is read in the units the phase declares for it.
        let mut f = ExprComponent::new(Arc::clone(&self.program)).nodes(n);
        for (name, units) in &self.outputs {
            if let Some(u) = units {
                // Units were checked above (a quantity's) or are the phase's time units.
                f = f.units(name, u).map_err(|e| {
                    let text = ph
                        .exprs
                        .defs
                        .iter()
                        .find(|d| &d.name == name)
                        .map_or("", |d| &d.text);
                    let problem = ExpressionProblem::BadUnits {
                        units: u.clone(),
                        reason: e.to_string(),
                    };
                    ph.expr_err(text, problem)
                })?;
            }
        }
        // A non-finite quantity is reported naming its expression, the operation and the
        // node, as an ExprOde's output is.
        let context = format!("phase '{}' expression", ph.name);
        Ok(f.diagnosed(&context))
    }

    /// The quantities the phase defines (not the helper `time_phase`), in evaluation order.
    pub fn quantities<'a, O: OdeSystem>(
        &'a self,
        ph: &'a Phase<O>,
    ) -> impl Iterator<Item = &'a str> {
        self.outputs
            .iter()
            .map(|o| o.0.as_str())
            .filter(|n| ph.exprs.defines(n))
    }
}

impl<O: OdeSystem> Phase<O> {
    pub(super) fn expr_err(&self, text: &str, problem: ExpressionProblem) -> DymosError {
        DymosError::PhaseExpression {
            phase: self.name.clone(),
            expression: text.into(),
            problem: Box::new(problem),
        }
    }

    /// Check the plain timeseries outputs and the expressions, and compile the quantities
    /// (`None` if the phase has none).
    pub(crate) fn expression_program(
        &self,
        sig: &OdeSignature,
    ) -> Result<Option<PhaseProgram>, DymosError> {
        let ph = self;
        let vars = readable(ph, sig);
        let find = |n: &str| vars.iter().find(|v| v.name == n);
        for (name, units) in &ph.exprs.plain {
            let own = if let Some(q) = ph.exprs.quantities().into_iter().find(|q| &q.0 == name) {
                q.1
            } else {
                match find(name).filter(|v| v.in_timeseries) {
                    Some(v) => v.units.clone(),
                    None => return Err(self.unknown_plain(name, &vars)),
                }
            };
            if let Some(u) = units
                && !same_units(Some(u), own.as_deref())
            {
                let problem = ExpressionProblem::PlainUnits {
                    units: u.clone(),
                    own,
                };
                return Err(self.expr_err(name, problem));
            }
        }
        let defs = self.unique_defs(&vars)?;
        if defs.is_empty() {
            return Ok(None);
        }
        // What each quantity reads: other quantities (ordered first) and phase variables.
        let mut reads = Vec::with_capacity(defs.len());
        for d in &defs {
            let names = dymos_expr::names(&d.rhs).map_err(|e| self.parse_err(d, e))?;
            for n in &names {
                if !defs.iter().any(|q| &q.name == n) && find(n).is_none() {
                    let known = vars
                        .iter()
                        .map(|v| v.name.as_str())
                        .chain(defs.iter().map(|q| q.name.as_str()));
                    let problem = ExpressionProblem::UnknownName {
                        name: n.clone(),
                        nearest: nearest(n, known),
                    };
                    return Err(self.expr_err(&d.text, problem));
                }
            }
            reads.push(names);
        }
        let order = self.order(&defs, &reads)?;
        let mut inputs: Vec<(String, usize)> = Vec::new();
        let mut want = |n: &str| {
            if !inputs.iter().any(|i| i.0 == n)
                && let Some(v) = find(n)
            {
                inputs.push((n.to_string(), v.size));
            }
        };
        let phase_time = reads.iter().flatten().any(|n| n == "time_phase");
        if phase_time {
            want("time");
            want("t_initial");
        }
        for &k in &order {
            for n in &reads[k] {
                if n != "time_phase" && !defs.iter().any(|q| &q.name == n) {
                    want(n);
                }
            }
        }
        let mut b = Program::builder();
        for (n, size) in &inputs {
            b = if *size == 1 {
                b.input(n)
            } else {
                b.input_array(n, *size)
            };
        }
        let mut outputs: Vec<(String, Option<String>)> = Vec::new();
        if phase_time {
            b = b.output("time_phase", "time - t_initial");
            outputs.push(("time_phase".into(), ph.time.units.clone()));
        }
        for &k in &order {
            b = b.output(&defs[k].name, &defs[k].rhs);
            outputs.push((defs[k].name.clone(), defs[k].units.clone()));
        }
        let program = b.build().map_err(|e| {
            let d = e
                .output
                .as_ref()
                .and_then(|o| defs.iter().find(|d| &d.name == o))
                .unwrap_or(&defs[0]);
            self.parse_err(d, e.clone())
        })?;
        Ok(Some(PhaseProgram {
            program: Arc::new(program),
            inputs,
            outputs,
        }))
    }

    /// A plain timeseries output the phase does not have.
    fn unknown_plain(&self, name: &str, vars: &[Readable]) -> DymosError {
        if !is_name(name) {
            return self.expr_err(name, ExpressionProblem::NotAnEquation);
        }
        let known = vars
            .iter()
            .filter(|v| v.in_timeseries)
            .map(|v| v.name.as_str());
        let problem = ExpressionProblem::UnknownName {
            name: name.into(),
            nearest: nearest(name, known),
        };
        self.expr_err(name, problem)
    }

    /// The expression error of `d`, its column counted in the whole equation.
    fn parse_err(&self, d: &PhaseExpr, mut e: dymos_expr::ExprError) -> DymosError {
        if e.line == 1 {
            e.column += d.rhs_offset;
        }
        e.output = None;
        self.expr_err(&d.text, ExpressionProblem::Parse(e))
    }

    /// Each quantity once (checked against its repeats), with a name that is free.
    fn unique_defs(&self, vars: &[Readable]) -> Result<Vec<PhaseExpr>, DymosError> {
        let mut defs: Vec<PhaseExpr> = Vec::new();
        for d in &self.exprs.defs {
            if !is_name(&d.name) {
                let problem = ExpressionProblem::NotAName {
                    lhs: d.name.clone(),
                };
                return Err(self.expr_err(&d.text, problem));
            }
            if let Some(v) = vars.iter().find(|v| v.name == d.name) {
                let with = v.kind.to_string();
                let name = d.name.clone();
                return Err(self.expr_err(&d.text, ExpressionProblem::Collides { name, with }));
            }
            if let Some(u) = &d.units
                && let Err(e) = dymos_model::units::parse_unit(u)
            {
                let problem = ExpressionProblem::BadUnits {
                    units: u.clone(),
                    reason: e.to_string(),
                };
                return Err(self.expr_err(&d.text, problem));
            }
            let squeeze = |s: &str| s.split_whitespace().collect::<String>();
            match defs.iter_mut().find(|q| q.name == d.name) {
                None => defs.push(d.clone()),
                Some(q) if squeeze(&q.rhs) != squeeze(&d.rhs) => {
                    let problem = ExpressionProblem::Redefined {
                        name: d.name.clone(),
                        other: q.text.clone(),
                    };
                    return Err(self.expr_err(&d.text, problem));
                }
                Some(q) => match (&q.units, &d.units) {
                    (Some(a), Some(b)) if !same_units(Some(a), Some(b)) => {
                        let problem = ExpressionProblem::UnitsConflict {
                            name: d.name.clone(),
                            first: a.clone(),
                            second: b.clone(),
                        };
                        return Err(self.expr_err(&d.text, problem));
                    }
                    (None, Some(_)) => q.units = d.units.clone(),
                    _ => {}
                },
            }
        }
        Ok(defs)
    }

    /// An order of the quantities in which each reads only earlier ones.
    fn order(&self, defs: &[PhaseExpr], reads: &[Vec<String>]) -> Result<Vec<usize>, DymosError> {
        let mut done = vec![false; defs.len()];
        let mut order = Vec::with_capacity(defs.len());
        while order.len() < defs.len() {
            let ready = (0..defs.len()).find(|&k| {
                !done[k]
                    && reads[k].iter().all(|n| {
                        defs.iter()
                            .position(|q| &q.name == n)
                            .is_none_or(|j| done[j])
                    })
            });
            let Some(k) = ready else {
                let names: Vec<String> = (0..defs.len())
                    .filter(|&k| !done[k])
                    .map(|k| defs[k].name.clone())
                    .collect();
                let first = (0..defs.len()).find(|&k| !done[k]).unwrap_or(0);
                let problem = ExpressionProblem::Cycle { names };
                return Err(self.expr_err(&defs[first].text, problem));
            };
            done[k] = true;
            order.push(k);
        }
        Ok(order)
    }
}
