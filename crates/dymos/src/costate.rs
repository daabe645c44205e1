//! Costate estimates from the NLP multipliers of the collocation defects.
//!
//! Both transcriptions enforce, at each collocation node `j` of a segment, the defect
//! `D x - (dt/dstau) f = 0` in segment time `stau` (Radau: `D` the LGR differentiation
//! matrix; Gauss-Lobatto: the derivative of the Hermite interpolant). With the Lagrangian
//! `J + sum_j mu_j^T defect_j` (IPOPT's sign convention, unscaled multipliers from
//! [`dymos_model::Problem::constraint_multipliers`]), the stationarity conditions of the
//! NLP are a quadrature of the adjoint equations `lambda' = -dH/dx`: the multiplier of a
//! defect is minus the costate times the quadrature weight of its node,
//! `lambda_j = -mu_j / w_j`. This is the transformed adjoint of Garg et al. (2010, 2011)
//! for Radau, with `w` the LGR weights of the segment; at the segment's end node (not a
//! collocation node) the stationarity in the end state gives
//! `lambda_end = -sum_j mu_j D_{j,end}`, which is the transversality condition
//! `dPhi/dx(t_f)` (plus the multipliers of any constraint on that state) at the phase end.
//!
//! For Gauss-Lobatto the collocation nodes are the odd nodes of the segment's LGL rule and
//! `w` their LGL weights (for order 3, the Simpson weight 4/3: the classical Hermite-Simpson
//! costate estimate). The discretization nodes carry no defect; their costates are
//! interpolated in time by the cubic through the four nearest collocation nodes of the
//! phase (extrapolated at its ends), fourth-order accurate.
//!
//! The costate of a state is `d J* / d x`: objective units per state units. Estimates are
//! meaningful at an optimal point; where a path constraint is active the costate jumps and
//! these estimates are only as good as the grid there.

use crate::error::DymosError;
use crate::grid::{GridData, differentiation_matrix, lgl, lgr};
use crate::paths;
use crate::phase::PhaseLayout;
use crate::problem::OptimalControlProblem;

impl OptimalControlProblem {
    /// Costate estimates of every state of `phase` at every node (node-major, `size`
    /// entries per node, like [`OptimalControlProblem::timeseries`]), from the defect
    /// multipliers of the last solve (see the [module docs](crate::costate)).
    ///
    /// # Errors
    /// [`DymosError::UnknownPhase`]; [`DymosError::Model`] when the problem has not been
    /// solved (no multipliers yet).
    pub fn costates(&self, phase: &str) -> Result<Vec<(String, Vec<f64>)>, DymosError> {
        let (l, spec) = self.phase_grid(phase)?;
        let t = spec.transcription;
        if let Some(r) = t.costate_refusal() {
            return Err(r.error(phase, t.name()));
        }
        // A state solved by `solve_segments` has no defect constraints, hence no multipliers.
        if let Some(s) = l.solved_states.first() {
            return Err(DymosError::UnsupportedByTranscription {
                phase: phase.into(),
                option: format!("costate estimates of state '{s}' with solve_segments"),
                transcription: t.name(),
                fix: "the solved defects are not constraints and have no multipliers; solve with solve_segments off to estimate the costates".into(),
            });
        }
        let grid = GridData::new(spec).map_err(|source| DymosError::Grid {
            phase: phase.into(),
            source,
        })?;
        let mut out = Vec::new();
        for (s, size, _) in &l.states {
            let name = l.path(&paths::of(&paths::collocation(s), "defect"));
            let mu = self.problem().multipliers_of(&name)?;
            let mut lam = vec![f64::NAN; grid.num_nodes() * size];
            for e in 0..*size {
                let mu_e: Vec<f64> = (0..grid.num_col_nodes())
                    .map(|r| mu.get(r * size + e).copied().flatten().unwrap_or(0.0))
                    .collect();
                let lam_e = grid
                    .transcription()
                    .costate(&grid, &mu_e)
                    .ok_or_else(|| DymosError::UnsupportedByTranscription {
                        phase: phase.into(),
                        option: "costate estimation".into(),
                        transcription: t.name(),
                        fix: "the transcription has no collocation defects whose multipliers estimate the costates; solve on a Radau or Gauss-Lobatto grid for them".into(),
                    })?
                .map_err(|source| DymosError::Grid {
                    phase: phase.into(),
                    source,
                })?;
                for (k, v) in lam_e.into_iter().enumerate() {
                    lam[k * size + e] = v;
                }
            }
            out.push((s.clone(), lam));
        }
        Ok(out)
    }

    /// The costates of every phase as timeseries columns `<phase>.costate_<state>` (with
    /// `[i]` per element of a vector state), in phase order.
    ///
    /// # Errors
    /// As [`OptimalControlProblem::costates`].
    pub fn costate_table(&self) -> Result<Vec<(String, Vec<f64>)>, DymosError> {
        let mut cols = Vec::new();
        for name in self.phase_names() {
            for (s, v) in self.costates(&name)? {
                let size = self.layout_of(&name)?.size_of(&s).unwrap_or(1);
                for e in 0..size {
                    let label = if size == 1 {
                        format!("{name}.costate_{s}")
                    } else {
                        format!("{name}.costate_{s}[{e}]")
                    };
                    cols.push((label, v.iter().skip(e).step_by(size).copied().collect()));
                }
            }
        }
        Ok(cols)
    }

    fn layout_of(&self, phase: &str) -> Result<&PhaseLayout, DymosError> {
        self.phase_grid(phase).map(|(l, _)| l)
    }
}

/// Radau: `lambda_j = -mu_j / w_j` at the LGR nodes of each segment and
/// `lambda_end = -sum_j mu_j D_{j,end}` at its end node.
pub(crate) fn radau_costate(grid: &GridData, mu: &[f64]) -> Result<Vec<f64>, crate::GridError> {
    let mut lam = vec![0.0; grid.num_nodes()];
    let mut row = 0;
    for seg in 0..grid.num_segments() {
        let nodes = grid.segment_nodes(seg);
        let k = grid.orders()[seg];
        let q = lgr(k)?;
        let stau = &grid.node_stau()[nodes.clone()];
        let d = differentiation_matrix(stau, &stau[..k])?;
        let mut end = 0.0;
        for j in 0..k {
            lam[nodes.start + j] = -mu[row + j] / q.weights[j];
            end -= mu[row + j] * d[(j, k)];
        }
        lam[nodes.start + k] = end;
        row += k;
    }
    Ok(lam)
}

/// Gauss-Lobatto: `lambda_c = -mu_c / W_c` at the collocation (odd LGL) nodes, the local
/// cubic in phase time in between and beyond.
pub(crate) fn gl_costate(grid: &GridData, mu: &[f64]) -> Result<Vec<f64>, crate::GridError> {
    let mut at: Vec<(f64, f64)> = Vec::with_capacity(mu.len());
    let mut row = 0;
    for seg in 0..grid.num_segments() {
        let nodes = grid.segment_nodes(seg);
        let q = lgl(grid.orders()[seg])?;
        for (local, node) in nodes.enumerate() {
            if local % 2 == 1 {
                at.push((grid.node_ptau()[node], -mu[row] / q.weights[local]));
                row += 1;
            }
        }
    }
    Ok(grid
        .node_ptau()
        .iter()
        .map(|&t| local_polynomial(&at, t, 4))
        .collect())
}

/// The polynomial through the `m` consecutive points of `pts` (sorted by `t`) nearest to
/// `t`, evaluated at `t` (through all of them when there are fewer).
fn local_polynomial(pts: &[(f64, f64)], t: f64, m: usize) -> f64 {
    let n = pts.len();
    if n == 0 || m == 0 {
        return f64::NAN;
    }
    let m = n.min(m);
    // The window of m consecutive points whose span is nearest t.
    let i = pts.partition_point(|p| p.0 < t);
    let mut lo = i.saturating_sub(m / 2 + m % 2).min(n - m);
    while lo + m < n && (t - pts[lo].0) > (pts[lo + m].0 - t) {
        lo += 1;
    }
    while lo > 0 && (pts[lo + m - 1].0 - t) > (t - pts[lo - 1].0) {
        lo -= 1;
    }
    let w = &pts[lo..lo + m];
    (0..m)
        .map(|a| {
            let basis: f64 = (0..m)
                .filter(|&b| b != a)
                .map(|b| (t - w[b].0) / (w[a].0 - w[b].0))
                .product();
            basis * w[a].1
        })
        .sum()
}

#[cfg(test)]
mod tests {
    use super::local_polynomial;

    #[test]
    fn local_polynomials_reproduce_polynomials_from_the_nearest_points() {
        // p(t) = 1 + 2t - t^3 through any 4 points; a far point that would spoil it.
        let p = |t: f64| 1.0 + 2.0 * t - t * t * t;
        let pts: Vec<(f64, f64)> = [0.0, 0.4, 1.0, 1.5, 1.7]
            .iter()
            .map(|&t| (t, p(t)))
            .collect();
        for t in [-0.3, 0.0, 0.25, 0.7, 1.2, 1.5, 2.0] {
            assert!((local_polynomial(&pts, t, 4) - p(t)).abs() < 1e-12, "{t}");
        }
        let mut far = pts.clone();
        far.push((10.0, 1e6));
        assert!((local_polynomial(&far, 0.2, 4) - p(0.2)).abs() < 1e-12);
        let q = |t: f64| 3.0 - t;
        let line = [(0.0, q(0.0)), (2.0, q(2.0))];
        assert!((local_polynomial(&line, 0.5, 4) - q(0.5)).abs() < 1e-12);
        assert_eq!(local_polynomial(&line[..1], 7.0, 4), q(0.0));
        assert!(local_polynomial(&[], 1.0, 4).is_nan());
    }
}
