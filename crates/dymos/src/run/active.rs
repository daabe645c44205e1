//! Which constraints and variable bounds are active at a solution: the rows of the NLP whose
//! value sits on a bound, with the bound and the multiplier, in the model's units.

use dymos_model::{Problem, Scaling};
use dymos_nlp::NlpSolution;

/// What an active row bounds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ActiveKind {
    /// An inequality constraint.
    Constraint,
    /// A design variable's bound.
    VariableBound,
}

/// Which side of its range an active row is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// At its lower limit.
    Lower,
    /// At its upper limit.
    Upper,
}

impl Side {
    /// `"lower"` or `"upper"`.
    pub fn as_str(self) -> &'static str {
        match self {
            Side::Lower => "lower",
            Side::Upper => "upper",
        }
    }
}

/// One active row: an inequality constraint or a design-variable bound on its limit.
#[derive(Debug, Clone, PartialEq)]
pub struct ActiveConstraint {
    /// Constraint or variable bound.
    pub kind: ActiveKind,
    /// The model variable (`phase0.rhs.check`, `phase0.controls:theta`).
    pub name: String,
    /// The flat index within the variable.
    pub index: usize,
    /// Lower or upper.
    pub side: Side,
    /// The value, unscaled.
    pub value: f64,
    /// The limit it sits on, unscaled.
    pub bound: f64,
    /// The multiplier, in the model's units: the objective changes by about
    /// `-multiplier` per unit the limit moves outwards (zero or positive when the solver's
    /// sign convention holds; a row can be on its limit with a zero multiplier).
    pub multiplier: f64,
}

/// The scaled distance below which a row counts as on its limit, relative to `1 + |limit|`.
const ACTIVE_TOL: f64 = 1e-6;

/// The side of `[lower, upper]` that `value` sits on, in the optimizer's scaling, if any.
fn on_limit(s: &Scaling, lower: f64, upper: f64, value: f64) -> Option<(Side, f64)> {
    if lower == upper {
        return None;
    }
    let near = |b: f64| {
        b.is_finite() && s.scaler.abs() * (value - b).abs() <= ACTIVE_TOL * (1.0 + s.apply(b).abs())
    };
    if near(lower) {
        Some((Side::Lower, lower))
    } else if near(upper) {
        Some((Side::Upper, upper))
    } else {
        None
    }
}

/// The active inequality constraints and variable bounds of `sol`, the solution of
/// `problem`'s NLP (equality constraints are left out: they are always on their value).
/// Empty when the solution does not match the problem's sizes (a failed solve).
pub fn active_constraints(problem: &Problem, sol: &NlpSolution) -> Vec<ActiveConstraint> {
    let Some((x_names, g_names)) = problem.nlp_names() else {
        return Vec::new();
    };
    let f_scale = problem.objective().map_or(1.0, |o| o.1.scaling.scaler);
    let f_scale = if f_scale == 0.0 { 1.0 } else { f_scale };
    let mut out = Vec::new();
    if sol.g.len() == g_names.len() && sol.lambda.len() == g_names.len() {
        for (k, (name, index)) in g_names.iter().enumerate() {
            let Some((_, c)) = problem.constraints().iter().find(|(n, _)| n == name) else {
                continue;
            };
            let value = c.scaling.invert(sol.g[k]);
            if let Some((side, bound)) = on_limit(&c.scaling, c.lower, c.upper, value) {
                let m = sol.lambda[k] * c.scaling.scaler / f_scale;
                out.push(ActiveConstraint {
                    kind: ActiveKind::Constraint,
                    name: name.clone(),
                    index: *index,
                    side,
                    value,
                    bound,
                    multiplier: if side == Side::Upper { m } else { -m },
                });
            }
        }
    }
    let n = x_names.len();
    if sol.x.len() == n && sol.z_l.len() == n && sol.z_u.len() == n {
        for (k, (name, index)) in x_names.iter().enumerate() {
            let Some((_, d)) = problem.design_vars().iter().find(|(n, _)| n == name) else {
                continue;
            };
            let value = d.scaling.invert(sol.x[k]);
            if let Some((side, bound)) = on_limit(&d.scaling, d.lower, d.upper, value) {
                // A negative scaler swaps which scaled bound is the unscaled lower one.
                let flip = d.scaling.scaler < 0.0;
                let z = match (side, flip) {
                    (Side::Lower, false) | (Side::Upper, true) => sol.z_l[k],
                    _ => sol.z_u[k],
                };
                out.push(ActiveConstraint {
                    kind: ActiveKind::VariableBound,
                    name: name.clone(),
                    index: *index,
                    side,
                    value,
                    bound,
                    multiplier: z * d.scaling.scaler.abs() / f_scale,
                });
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_on_a_limit_are_found_in_unscaled_terms() {
        let s = Scaling::from_refs(0.0, 10.0);
        assert_eq!(on_limit(&s, 0.0, 5.0, 5.0 - 1e-7), Some((Side::Upper, 5.0)));
        assert_eq!(on_limit(&s, 0.0, 5.0, 1e-7), Some((Side::Lower, 0.0)));
        assert_eq!(on_limit(&s, 0.0, 5.0, 2.5), None);
        assert_eq!(
            on_limit(&s, 1.0, 1.0, 1.0),
            None,
            "equalities are not reported"
        );
        assert_eq!(on_limit(&s, f64::NEG_INFINITY, f64::INFINITY, 0.0), None);
    }
}
