//! The rule that makes the extra starts of a multi-start run: each one is the user's guess
//! with its free parts redrawn, from a seeded stream, within the problem's own bounds.
//!
//! What is free is read from the model's design variables (an entry that is not one is
//! fixed and keeps the user's value), so the rule holds for every transcription and
//! option without a list of them. Per phase, in the phases' order:
//!
//! - **duration** (when it is a design variable): log-uniform within its bounds when both
//!   are finite and the lower one positive (durations span decades); otherwise the guess
//!   times a log-uniform factor in [1/2, 2], clipped to the bounds;
//! - **initial time** (when free): a phase whose guess started where the guess of the
//!   phase before it ended still does (linked phases stay linked); otherwise it keeps the
//!   user's guess;
//! - **states**: each free end value (the first and the last design node) is the guess
//!   times a log-uniform factor in [1/2, 2]; an end guessed 0 is uniform within the state's
//!   bounds when both are finite, else stays 0. The values between the ends keep the shape
//!   of the user's guess, shifted by the straight line between the two end changes (a fixed
//!   end does not move, so the guess still meets it);
//! - **controls and polynomial controls**: the same, except that a free end with finite
//!   bounds on both sides is uniform within them (controls have no natural scale but their
//!   bounds);
//! - **parameters and every design variable outside the phases** (a trajectory parameter,
//!   a model variable such as the cannonball's radius): each free entry uniform within its
//!   bounds when both are finite, else the guess times a log-uniform factor in [1/2, 2];
//! - every entry is then clipped into its bounds; other internal values of a phase (a
//!   transcription's own design values) keep the user's guess.
//!
//! Vector variables draw each entry on its own. The stream is splitmix64 (Steele, Lea and
//! Flood 2014) seeded by the multi-start's seed and the start's number, so start `k` is the
//! same on every machine and whatever else the run does.

use crate::error::DymosError;
use crate::paths;
use crate::problem::OptimalControlProblem;
use dymos_model::DesignVar;

/// The seeded generator of one start (splitmix64).
pub(super) struct Rng(u64);

impl Rng {
    /// The stream of start `k` under `seed`.
    pub(super) fn for_start(seed: u64, k: usize) -> Self {
        let mut r = Rng(seed ^ 0x6d75_6c74_6973_7461); // "multista"
        for _ in 0..=k {
            r.next_u64();
        }
        Rng(r.next_u64())
    }
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
    fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        (lo.ln() + (hi.ln() - lo.ln()) * self.unit()).exp()
    }
    /// `x` times a log-uniform factor in [1/2, 2].
    fn around(&mut self, x: f64) -> f64 {
        x * self.log_uniform(0.5, 2.0)
    }
}

/// Whether both bounds are finite (and ordered).
fn finite(lo: f64, hi: f64) -> bool {
    lo.is_finite() && hi.is_finite() && lo <= hi
}

/// The bounds of each of the `n` flat entries of a design variable: `None` for an entry
/// that is not optimized (fixed).
fn entry_bounds(dv: &DesignVar, n: usize) -> Vec<Option<(f64, f64)>> {
    let idx: Vec<usize> = match &dv.indices {
        None => (0..n).collect(),
        Some(i) => i.clone(),
    };
    let mut out = vec![None; n];
    for (j, &i) in idx.iter().enumerate().filter(|(_, i)| **i < n) {
        out[i] = Some(match &dv.bounds_per_index {
            Some(b) => b.get(j).copied().unwrap_or((dv.lower, dv.upper)),
            None => (dv.lower, dv.upper),
        });
    }
    out
}

/// What kind of curve a guess target is: states keep their scale, controls fill their
/// bounds.
#[derive(Clone, Copy, PartialEq)]
enum Kind {
    State,
    Control,
}

/// Redraw the free end values of one curve (`v`, nodes at `taus`, `size` entries per
/// node) and shift the rest of it by the straight line between the end changes.
fn perturb_curve(
    v: &mut [f64],
    bounds: &[Option<(f64, f64)>],
    taus: &[f64],
    size: usize,
    kind: Kind,
    rng: &mut Rng,
) {
    let nodes = v.len() / size.max(1);
    if nodes == 0 || taus.len() != nodes {
        return;
    }
    let (first, last) = (0, nodes - 1);
    let (t0, t1) = (taus[first], taus[last]);
    for e in 0..size {
        let at = |n: usize| n * size + e;
        let end_change = |n: usize, rng: &mut Rng| -> f64 {
            let Some((lo, hi)) = bounds[at(n)] else {
                return 0.0;
            };
            let x = v[at(n)];
            let new = match (kind, finite(lo, hi)) {
                (Kind::Control, true) => rng.uniform(lo, hi),
                (_, true) if x == 0.0 => rng.uniform(lo, hi),
                _ => rng.around(x),
            };
            new.clamp(lo, hi) - x
        };
        let d0 = end_change(first, rng);
        let d1 = if last == first {
            d0
        } else {
            end_change(last, rng)
        };
        for n in 0..nodes {
            let Some((lo, hi)) = bounds[at(n)] else {
                continue;
            };
            let s = if t1 > t0 {
                (taus[n] - t0) / (t1 - t0)
            } else {
                0.0
            };
            v[at(n)] = (v[at(n)] + d0 + s * (d1 - d0)).clamp(lo, hi);
        }
    }
}

/// Replace the free entries of `v` by uniform draws within finite bounds, or the value
/// times a log-uniform factor in [1/2, 2] (clipped) otherwise.
fn perturb_entries(v: &mut [f64], bounds: &[Option<(f64, f64)>], rng: &mut Rng) {
    for (x, b) in v.iter_mut().zip(bounds) {
        if let Some((lo, hi)) = *b {
            let new = match finite(lo, hi) {
                true => rng.uniform(lo, hi),
                false => rng.around(*x),
            };
            *x = new.clamp(lo, hi);
        }
    }
}

/// The design variable at `path`, when it is one.
fn design_var<'a>(oc: &'a OptimalControlProblem, path: &str) -> Option<&'a DesignVar> {
    oc.problem()
        .design_vars()
        .iter()
        .find(|(p, _)| p == path)
        .map(|(_, dv)| dv)
}

/// Redraw the free parts of `oc`'s current guess as the [module docs](self) say.
pub(super) fn perturb(oc: &mut OptimalControlProblem, rng: &mut Rng) -> Result<(), DymosError> {
    let mut handled: Vec<String> = Vec::new();
    let mut phase_prefixes: Vec<String> = Vec::new();
    // The guessed end of the phase before (original, redrawn).
    let mut previous_end: Option<(f64, f64)> = None;
    for phase in oc.phase_names() {
        let l = oc.layout(&phase)?.clone();
        phase_prefixes.push(format!("{}.", l.name));
        let (ti_path, td_path) = (l.path(paths::T_INITIAL), l.path(paths::T_DURATION));
        let ti = oc.problem().get_val(&ti_path)?[0];
        let td = oc.problem().get_val(&td_path)?[0];
        let mut new_td = td;
        if let Some((lo, hi)) = design_var(oc, &td_path).and_then(|dv| entry_bounds(dv, 1)[0]) {
            new_td = match finite(lo, hi) && lo > 0.0 {
                true => rng.log_uniform(lo, hi),
                false => rng.around(td),
            }
            .clamp(lo, hi);
            oc.problem_mut().set_val(&td_path, &[new_td])?;
        }
        let mut new_ti = ti;
        let connected = l.input_initial.iter().any(|s| s == "time");
        if let (false, Some((lo, hi)), Some((end, new_end))) = (
            connected,
            design_var(oc, &ti_path).and_then(|dv| entry_bounds(dv, 1)[0]),
            previous_end,
        ) && (ti - end).abs() <= 1e-12 * end.abs().max(1.0)
        {
            new_ti = new_end.clamp(lo, hi);
            oc.problem_mut().set_val(&ti_path, &[new_ti])?;
        }
        previous_end = Some((ti + td, new_ti + new_td));
        handled.extend([ti_path, td_path]);
        for (var, _) in oc.guess_variables(&phase)? {
            let kind = match l.states.iter().any(|s| s.0 == var) {
                true => Kind::State,
                false => Kind::Control,
            };
            let (path, taus, size) =
                oc.guess_target(&l, &var)
                    .map_err(|reason| DymosError::Phase {
                        phase: phase.clone(),
                        variable: var.clone(),
                        reason,
                    })?;
            let mut v = oc.problem().get_val(&path)?;
            if let Some(dv) = design_var(oc, &path) {
                let bounds = entry_bounds(dv, v.len());
                perturb_curve(&mut v, &bounds, &taus, size, kind, rng);
                oc.problem_mut().set_val(&path, &v)?;
            }
            handled.push(path);
        }
    }
    // Parameters, and the design variables outside every phase.
    let others: Vec<(String, DesignVar)> = oc
        .problem()
        .design_vars()
        .iter()
        .filter(|(p, _)| !handled.contains(p))
        .filter(|(p, _)| {
            match phase_prefixes
                .iter()
                .find(|pre| p.starts_with(pre.as_str()))
            {
                None => true,
                Some(pre) => p[pre.len()..].starts_with(&paths::parameter("")),
            }
        })
        .map(|(p, dv)| (p.clone(), dv.clone()))
        .collect();
    for (path, dv) in others {
        let mut v = oc.problem().get_val(&path)?;
        let bounds = entry_bounds(&dv, v.len());
        perturb_entries(&mut v, &bounds, rng);
        oc.problem_mut().set_val(&path, &v)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fixed_ends_stay_and_the_shape_follows_the_end_changes() {
        // A state fixed at the start (entry 0 not optimized), free elsewhere, unbounded:
        // the start keeps 0, the end is 10 x [1/2, 2], the middle moves by half of that.
        let mut v = vec![0.0, 5.0, 10.0];
        let inf = f64::INFINITY;
        let b = vec![None, Some((-inf, inf)), Some((-inf, inf))];
        let mut rng = Rng::for_start(1, 1);
        perturb_curve(&mut v, &b, &[-1.0, 0.0, 1.0], 1, Kind::State, &mut rng);
        assert_eq!(v[0], 0.0);
        assert!((5.0..=20.0).contains(&v[2]), "{v:?}");
        assert!((v[1] - 5.0 - 0.5 * (v[2] - 10.0)).abs() < 1e-12, "{v:?}");
    }

    #[test]
    fn bounded_controls_are_drawn_within_their_bounds() {
        let b = vec![Some((-1.0, 1.0)); 4];
        for k in 1..50 {
            let mut v = vec![0.0; 4];
            perturb_curve(
                &mut v,
                &b,
                &[-1.0, -0.5, 0.5, 1.0],
                1,
                Kind::Control,
                &mut Rng::for_start(3, k),
            );
            assert!(v.iter().all(|x| (-1.0..=1.0).contains(x)), "{v:?}");
        }
    }

    #[test]
    fn a_start_is_the_same_for_the_same_seed_and_differs_between_starts() {
        let draw = |seed, k| Rng::for_start(seed, k).unit();
        assert_eq!(draw(7, 2), draw(7, 2));
        assert_ne!(draw(7, 1), draw(7, 2));
        assert_ne!(draw(7, 1), draw(8, 1));
    }
}
