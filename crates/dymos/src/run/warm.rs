//! Warm start: a neighbouring problem's solution (another case of a sweep) as the initial
//! guess of this one, and nothing more.
//!
//! A restart ([`apply_restart`], Dymos' `restart`) takes every recorded value, the fixed
//! ones too: right for the same problem on another grid, wrong for a neighbour. A sweep
//! case that fixes `x(t_f) = 10.5` started from the neighbour with `x(t_f) = 10` would be
//! solved as the neighbour (the fixed final value is not a design value, so nothing moves
//! it back). [`apply_warm_start`] keeps what the case fixes:
//!
//! - **time**: a fixed initial time or duration stays the case's; the neighbour's
//!   trajectory is then laid onto the case's time span in normalized time;
//! - **states, controls, polynomial controls**: every entry that is not a design value (a
//!   fixed initial or final state, a control that is not optimized) keeps the case's value;
//!   the neighbour's values are shifted by the piecewise-linear interpolation (in the
//!   phase's tau) of the differences at the fixed entries, so that the guess meets the
//!   fixed ends without a jump next to them;
//! - **parameters** are not part of a timeseries and are never touched.
//!
//! The rule is read from the model's design variables (what is not one is fixed), so it
//! holds for every transcription and option without a list of them.

use super::restart::{RestartGuess, apply_restart};
use crate::error::DymosError;
use crate::paths;
use crate::problem::OptimalControlProblem;

/// One array the warm start writes: its path, the case's values before, which flat entries
/// the case fixes, the tau of each node and the per-node size.
struct Kept {
    path: String,
    before: Vec<f64>,
    fixed: Vec<bool>,
    taus: Vec<f64>,
    size: usize,
}

/// Start `oc` from `guess`, a solution of a neighbouring problem (same phases and
/// variables, other fixed values or options), as the initial guess only: time, states and
/// controls from `guess` interpolated onto the current grid, every value `oc` fixes kept
/// (see the [module docs](self)). Returns how many variables were set, as
/// [`apply_restart`] does; a guess that does not fit the problem is the same error.
pub fn apply_warm_start(
    oc: &mut OptimalControlProblem,
    guess: &RestartGuess,
) -> Result<usize, DymosError> {
    let mut kept = Vec::new();
    let mut guess = guess.clone();
    for phase in oc.phase_names() {
        let l = oc.layout(&phase)?.clone();
        let connected = l.input_initial.iter().any(|s| s == "time");
        let (ti_path, td_path) = (l.path(paths::T_INITIAL), l.path(paths::T_DURATION));
        let ti = oc.problem().get_val(&ti_path)?[0];
        let td = oc.problem().get_val(&td_path)?[0];
        let (ti_fixed, td_fixed) = (
            !connected && fixed_mask(oc, &ti_path, 1)[0],
            fixed_mask(oc, &td_path, 1)[0],
        );
        if let Some((_, t)) = guess
            .columns
            .iter_mut()
            .find(|(n, _)| *n == crate::paths::timeseries_time(&phase))
        {
            remap_time(t, ti_fixed.then_some(ti), td_fixed.then_some(td));
        }
        for (path, fixed) in [(ti_path, ti_fixed), (td_path, td_fixed)] {
            if fixed {
                let before = oc.problem().get_val(&path)?;
                kept.push(Kept {
                    path,
                    before,
                    fixed: vec![true],
                    taus: vec![0.0],
                    size: 1,
                });
            }
        }
        for (var, _) in oc.guess_variables(&phase)? {
            let (path, taus, size) =
                oc.guess_target(&l, &var)
                    .map_err(|reason| DymosError::Phase {
                        phase: phase.clone(),
                        variable: var.clone(),
                        reason,
                    })?;
            let before = oc.problem().get_val(&path)?;
            let fixed = fixed_mask(oc, &path, before.len());
            if fixed.iter().any(|&f| f) {
                kept.push(Kept {
                    path,
                    before,
                    fixed,
                    taus,
                    size,
                });
            }
        }
    }
    let set = apply_restart(oc, &guess)?;
    for k in kept {
        let mut v = oc.problem().get_val(&k.path)?;
        keep_fixed(&mut v, &k);
        oc.problem_mut().set_val(&k.path, &v)?;
    }
    Ok(set)
}

/// Which flat entries of the `n`-entry value at `path` are not design values (all of them
/// when the path is not a design variable).
fn fixed_mask(oc: &OptimalControlProblem, path: &str, n: usize) -> Vec<bool> {
    match oc.problem().design_vars().iter().find(|(p, _)| p == path) {
        None => vec![true; n],
        Some((_, dv)) => match &dv.indices {
            None => vec![false; n],
            Some(idx) => {
                let mut m = vec![true; n];
                for &i in idx.iter().filter(|&&i| i < n) {
                    m[i] = false;
                }
                m
            }
        },
    }
}

/// Lay the recorded time column `t` onto the initial time `ti` and duration `td` the case
/// fixes (each `None` when free: the recording's is the guess), in normalized time. A
/// column already on that span is left as it is, bit for bit.
fn remap_time(t: &mut [f64], ti: Option<f64>, td: Option<f64>) {
    let (Some(&first), Some(&last)) = (t.first(), t.last()) else {
        return;
    };
    let (t0, dur) = (first, last - first);
    let (new_t0, new_dur) = (ti.unwrap_or(t0), td.unwrap_or(dur));
    if (new_t0 == t0 && new_dur == dur) || dur == 0.0 || !dur.is_finite() {
        return;
    }
    for x in t.iter_mut() {
        *x = new_t0 + (*x - t0) / dur * new_dur;
    }
}

/// Put the case's values back at its fixed entries of `v` and shift the others by the
/// piecewise-linear interpolation, in tau, of the differences at the fixed nodes (constant
/// beyond the first and last of them), per entry of a vector variable.
fn keep_fixed(v: &mut [f64], k: &Kept) {
    let nodes = v.len() / k.size.max(1);
    for e in 0..k.size {
        let at = |node: usize| node * k.size + e;
        let diffs: Vec<(f64, f64)> = (0..nodes)
            .filter(|&n| k.fixed[at(n)])
            .map(|n| (k.taus[n], k.before[at(n)] - v[at(n)]))
            .collect();
        if diffs.is_empty() {
            continue;
        }
        for n in 0..nodes {
            let i = at(n);
            if k.fixed[i] {
                v[i] = k.before[i];
            } else {
                v[i] += interpolate(&diffs, k.taus[n]);
            }
        }
    }
}

/// The piecewise-linear interpolation of `pts` (by increasing tau, ties allowed) at `tau`,
/// constant beyond the ends.
fn interpolate(pts: &[(f64, f64)], tau: f64) -> f64 {
    let (first, last) = (pts[0], pts[pts.len() - 1]);
    if tau <= first.0 {
        return first.1;
    }
    if tau >= last.0 {
        return last.1;
    }
    for w in pts.windows(2) {
        let ((a, da), (b, db)) = (w[0], w[1]);
        if tau <= b && b > a {
            return da + (tau - a) / (b - a) * (db - da);
        }
    }
    last.1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_ends_are_kept_and_the_rest_follows_smoothly() {
        // Three nodes of a scalar state, both ends fixed: the neighbour ends at 10, the
        // case at 12; the middle moves by half the final difference.
        let k = Kept {
            path: String::new(),
            before: vec![0.0, 99.0, 12.0],
            fixed: vec![true, false, true],
            taus: vec![-1.0, 0.0, 1.0],
            size: 1,
        };
        let mut v = vec![0.0, 5.0, 10.0];
        keep_fixed(&mut v, &k);
        assert_eq!(v, [0.0, 6.0, 12.0]);
        // Only the initial value fixed: the whole curve shifts by its difference.
        let k = Kept {
            fixed: vec![true, false, false],
            before: vec![1.0, 0.0, 0.0],
            ..k
        };
        let mut v = vec![0.0, 5.0, 10.0];
        keep_fixed(&mut v, &k);
        assert_eq!(v, [1.0, 6.0, 11.0]);
    }

    #[test]
    fn a_fixed_duration_lays_the_neighbour_onto_the_case_span() {
        let mut t = vec![0.0, 0.5, 1.0];
        remap_time(&mut t, Some(0.0), Some(1.5));
        assert_eq!(t, [0.0, 0.75, 1.5]);
        // Free time: the neighbour's span is the guess, untouched.
        let mut t = vec![0.0, 0.5, 1.0];
        remap_time(&mut t, Some(0.0), None);
        assert_eq!(t, [0.0, 0.5, 1.0]);
    }
}
