//! A linkage: `out = a_mult * a + b_mult * b` between two phases' values (linear), and the
//! linkage constraints of a trajectory built from it.

use crate::error::DymosError;
use crate::phase::{Loc, PhaseLayout};
use crate::trajectory::LinkageConstraint;
use dymos_model::{ComponentSetup, Constraint, EvalError, ExplicitComponent, Group, Vals, ValsMut};

/// `out = a_mult * a + b_mult * b`, entry by entry.
pub(crate) struct Linkage {
    pub size: usize,
    pub a_mult: f64,
    pub b_mult: f64,
    pub units: Option<String>,
}

impl ExplicitComponent for Linkage {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.size;
        for name in ["a", "b", "out"] {
            let v = if name == "out" {
                s.add_output(name, n)
            } else {
                s.add_input(name, n)
            };
            if let Some(u) = &self.units {
                v.units(u);
            }
        }
        let d: Vec<usize> = (0..n).collect();
        s.declare_partials_sparse("out", "a", d.clone(), d.clone())
            .val(&vec![self.a_mult; n]);
        s.declare_partials_sparse("out", "b", d.clone(), d)
            .val(&vec![self.b_mult; n]);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (a, b) = (&i["a"], &i["b"]);
        let out: Vec<f64> = a
            .iter()
            .zip(b)
            .map(|(x, y)| self.a_mult * x + self.b_mult * y)
            .collect();
        o.set("out", &out);
        Ok(())
    }
}

/// Add one `link_<k>` component per linkage constraint to the root group, fed by the two
/// phases' values at the linked ends (a parameter's value wherever it is linked), and return
/// the constraints on their outputs (root paths).
pub(crate) fn add_linkage_systems(
    linkages: &[LinkageConstraint],
    layouts: &[PhaseLayout],
    root: &mut Group,
) -> Result<Vec<(String, Constraint)>, DymosError> {
    let bad = |phase: &str, var: &str, reason: String| DymosError::Phase {
        phase: phase.into(),
        variable: var.into(),
        reason,
    };
    let mut cons = Vec::new();
    for (k, c) in linkages.iter().enumerate() {
        let side = |phase: &str, var: &str, loc: Loc| {
            let l = layouts.iter().find(|l| l.name == phase).ok_or_else(|| {
                DymosError::UnknownLinkedPhase {
                    phase: phase.into(),
                    linkage: "add_linkage_constraint",
                    known: layouts
                        .iter()
                        .map(|l| l.name.as_str())
                        .collect::<Vec<_>>()
                        .join(", "),
                }
            })?;
            let node = if loc == Loc::Initial {
                0
            } else {
                l.ptau.len() - 1
            };
            let size = l.size_of(var).ok_or_else(|| {
                bad(phase, var, "is not a variable of this phase, so it cannot be linked; link time, a state, control, control rate, parameter or ODE output".into())
            })?;
            let (path, idx) = l
                .locate(var, Some(node))
                .ok_or_else(|| bad(phase, var, "has no value at that node".into()))?;
            Ok::<_, DymosError>((l, format!("{phase}.{path}"), idx, size))
        };
        let (la, pa, ia, sa) = side(&c.phase_a, &c.var_a, c.loc_a)?;
        let (lb, pb, ib, sb) = side(&c.phase_b, &c.var_b, c.loc_b)?;
        let with = format!("(linkage with '{}' of phase '{}')", c.var_a, c.phase_a);
        c.bound
            .check(&format!("linkage constraint {with}"))
            .map_err(|r| bad(&c.phase_b, &c.var_b, r))?;
        for (name, what) in [(c.a_mult, "a_mult"), (c.b_mult, "b_mult")] {
            if !name.is_finite() {
                return Err(bad(
                    &c.phase_b,
                    &c.var_b,
                    format!(
                        "linkage {with} has {what} = {name}; give a finite multiplier (LinkageConstraint::mults)"
                    ),
                ));
            }
        }
        if sa != sb {
            return Err(bad(
                &c.phase_b,
                &c.var_b,
                format!(
                    "has size {sb} but is linked to '{}' of phase '{}' with size {sa}; link variables of the same shape",
                    c.var_a, c.phase_a
                ),
            ));
        }
        // Units of different dimensions would otherwise fail later, at a connection named
        // by internal paths.
        let (ua, ub) = (la.units_of(&c.var_a), lb.units_of(&c.var_b));
        if let Err(e) = dymos_model::units::conversion(ua.as_deref(), ub.as_deref()) {
            return Err(bad(
                &c.phase_b,
                &c.var_b,
                format!(
                    "has units {} but is linked to '{}' of phase '{}' with units {} ({e}); link variables of compatible units",
                    ub.as_deref().unwrap_or("(none)"),
                    c.var_a,
                    c.phase_a,
                    ua.as_deref().unwrap_or("(none)")
                ),
            ));
        }
        if la.is_fixed(&c.var_a, c.loc_a == Loc::Initial)
            && lb.is_fixed(&c.var_b, c.loc_b == Loc::Initial)
            && c.bound.lower == c.bound.upper
        {
            return Err(bad(
                &c.phase_b,
                &c.var_b,
                format!(
                    "is fixed at the linked end and so is '{}' of phase '{}': the linkage cannot be satisfied by the optimizer; free one of them",
                    c.var_a, c.phase_a
                ),
            ));
        }
        if c.bound.linear && !(la.is_linear_var(&c.var_a) && lb.is_linear_var(&c.var_b)) {
            return Err(bad(
                &c.phase_b,
                &c.var_b,
                format!(
                    "linkage {with} is declared linear (Bound::linear) but a side is not a linear function of the design variables (only time, states, controls and parameters are); drop Bound::linear"
                ),
            ));
        }
        let sel: Vec<usize> = match &c.bound.indices {
            None => (0..sa).collect(),
            Some(sel) => {
                if let Some(&i) = sel.iter().find(|&&i| i >= sa) {
                    return Err(bad(
                        &c.phase_b,
                        &c.var_b,
                        format!(
                            "linkage {with} has index {i} in Bound::indices but the linked variables have {sa} entries; give flat row-major indices below {sa}"
                        ),
                    ));
                }
                sel.clone()
            }
        };
        let name = format!("link_{k}");
        root.add_explicit(
            &name,
            Linkage {
                size: sa,
                a_mult: c.a_mult,
                b_mult: c.b_mult,
                units: la.units_of(&c.var_a),
            },
            &[],
        );
        root.connect_indices(&pa, &format!("{name}.a"), ia);
        root.connect_indices(&pb, &format!("{name}.b"), ib);
        cons.push((format!("{name}.out"), c.bound.constraint(sel)));
    }
    Ok(cons)
}
