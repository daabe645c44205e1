//! Warnings about a solution outside its physical range, only where no guessing is
//! needed (issue 14): a state whose units are a mass (`kg`, `lbm`, `slug`, ...) that goes
//! negative, or an absolute temperature (`K`, `degR`) below zero (a unit with an offset
//! is counted from its absolute zero). Nothing physical has a negative mass or a temperature
//! below absolute zero, whatever the problem; a speed, a length or an altitude can be
//! negative in some frame, so those are not judged. (A negative duration is warned about
//! by the run itself.) Such a solution usually means the optimizer found that the ODE
//! pays off outside its domain (a rocket that burns more propellant than it carries), so
//! the answer is not physical even when the NLP converged.
//!
//! A value counts as negative when it is below zero by more than a millionth of the
//! state's largest magnitude: a state bounded at zero may end a bound-relaxation's hair
//! below it (IPOPT's `bound_relax_factor` 1e-8), which is not a physical violation.

use crate::problem::OptimalControlProblem;
use dymos_model::units::{Dims, NUM_DIMS, parse_unit};

/// The exponents of a dimension alone: `MASS` is `[0, 1, 0, ...]`.
const fn only(k: usize) -> Dims {
    let mut d = [0; NUM_DIMS];
    d[k] = 1;
    d
}
/// A mass.
const MASS: Dims = only(1);
/// A temperature.
const TEMPERATURE: Dims = only(3);

/// The warnings for every state of `oc`'s current solution that is a mass or an absolute
/// temperature below zero (see the module documentation).
pub(super) fn physical_range(oc: &OptimalControlProblem) -> Vec<String> {
    let mut out = Vec::new();
    for l in oc.layouts() {
        let Ok(time) = oc.timeseries(&l.name, "time") else {
            continue;
        };
        for (name, size, units) in &l.states {
            let Some(u) = units.as_deref().and_then(|u| parse_unit(u).ok()) else {
                continue;
            };
            let what = match u.dims() {
                MASS => "a negative mass",
                TEMPERATURE => "a temperature below absolute zero",
                _ => continue,
            };
            let Ok(v) = oc.timeseries(&l.name, name) else {
                continue;
            };
            // In the SI base unit (kg, K), where zero is the physical zero.
            let base = |x: f64| (x + u.offset()) * u.factor();
            let largest = v.iter().fold(0.0_f64, |m, &x| m.max(base(x).abs()));
            let Some((i, &x)) = v
                .iter()
                .enumerate()
                .filter(|(_, x)| x.is_finite())
                .min_by(|a, b| base(*a.1).total_cmp(&base(*b.1)))
            else {
                continue;
            };
            if base(x) >= -1e-6 * largest {
                continue;
            }
            let t = time.get(i / (*size).max(1)).copied().unwrap_or(f64::NAN);
            let unit = u.name();
            out.push(format!(
                "phase '{}', state '{name}': the solution has {what} ({x} {unit} at t = {t}), which no physical system has; the optimizer used the ODE outside its domain, so the answer is not physical: bound the state (StateOptions::bounds, lower = {zero}) and check the model where it ran out",
                l.name,
                // The absolute zero in the state's units (+ 0.0: not "-0").
                zero = 0.0 - u.offset()
            ));
        }
    }
    out
}
