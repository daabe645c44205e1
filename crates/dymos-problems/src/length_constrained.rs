//! The length-constrained brachistochrone (the paper's Example 3, section III.C): the
//! brachistochrone plus a post-processing analysis, outside the phase, that reads the whole
//! timeseries of `x` and `theta` and computes the wire length by the trapezoidal rule
//! (eqs. 28-29, `dy/dx = 1/tan(theta)`), constrained to `S <= 11.4 m`. Known answer
//! `t_f = 1.8768 s` with the constraint active (known-answers.md).
//!
//! The analysis is written as a plain function of arrays (not per node): its total
//! Jacobian row is dense, as the phase duration's column is, which is what bidirectional
//! coloring is for.

use crate::brachistochrone::{grid_with_defaults, phase};
use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary};
use dymos::grid::GridSpec;
use dymos::{DymosError, OptimalControlProblem, ProblemBuilder, Trajectory};
use dymos_model::{
    ComponentSetup, Constraint, DerivMode, EvalError, ExplicitComponent, Group, Partials, Vals,
    ValsMut,
};

/// The wire length `S = sum_k (x_{k+1} - x_k) (w_k + w_{k+1}) / 2` with
/// `w = sqrt(1 + 1/tan(theta)^2)`, over `n` timeseries nodes: a plain analysis of arrays,
/// with its gradient and its (sparse) second derivatives by hand.
///
/// With `c = cot(theta)`: `w' = -c w` and `w'' = w (w^2 + c^2)`; `dS/dtheta_j = w'_j D_j`
/// where `D_j = (x_{j+1} - x_{j-1}) / 2` (one-sided at the ends).
#[derive(Clone, Debug)]
pub struct WireLength {
    /// Number of timeseries nodes (at least 2).
    pub n: usize,
}

impl WireLength {
    /// `(w, w', w'')` at `theta`.
    fn w(theta: f64) -> (f64, f64, f64) {
        let c = 1.0 / theta.tan();
        let w = (1.0 + c * c).sqrt();
        (w, -c * w, w * (w * w + c * c))
    }
    /// The nodes `D_j` differences, `[lo, hi]` (one-sided at the ends; `lo < hi` for
    /// `n >= 2`).
    fn neighbours(&self, j: usize) -> [usize; 2] {
        [j.saturating_sub(1), (j + 1).min(self.n - 1)]
    }
    /// `D_j = (x_hi - x_lo) / 2`.
    fn d(&self, x: &[f64], j: usize) -> f64 {
        let [lo, hi] = self.neighbours(j);
        0.5 * (x[hi] - x[lo])
    }
}

impl ExplicitComponent for WireLength {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        s.add_input("x", n).units("m");
        s.add_input("theta", n).units("rad").val(&[1.0]);
        s.add_output("S", 1).units("m");
        s.declare_partials("S", "x");
        s.declare_partials("S", "theta");
        // Over (x, theta): theta_j with its neighbours' x, and theta_j with itself.
        let mut h = Vec::new();
        for j in 0..n {
            let [lo, hi] = self.neighbours(j);
            h.extend([(n + j, lo), (n + j, hi), (n + j, n + j)]);
        }
        s.declare_hessian(h);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (x, th) = (&i["x"], &i["theta"]);
        let w: Vec<f64> = th.iter().map(|&t| Self::w(t).0).collect();
        let s: f64 = (0..self.n - 1)
            .map(|k| 0.5 * (x[k + 1] - x[k]) * (w[k] + w[k + 1]))
            .sum();
        if !s.is_finite() {
            return Err(EvalError::new(
                "wire length is not finite (theta = 0 or pi)",
            ));
        }
        o.set("S", &[s]);
        Ok(())
    }
    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (x, th, n) = (&i["x"], &i["theta"], self.n);
        let w: Vec<(f64, f64, f64)> = th.iter().map(|&t| Self::w(t)).collect();
        let dx: Vec<f64> = (0..n)
            .map(|j| {
                let left = if j >= 1 {
                    0.5 * (w[j - 1].0 + w[j].0)
                } else {
                    0.0
                };
                let right = if j + 1 < n {
                    0.5 * (w[j].0 + w[j + 1].0)
                } else {
                    0.0
                };
                left - right
            })
            .collect();
        let dth: Vec<f64> = (0..n).map(|j| w[j].1 * self.d(x, j)).collect();
        p.set("S", "x", &dx);
        p.set("S", "theta", &dth);
        Ok(())
    }
    fn compute_hessian(&mut self, i: &Vals, wt: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let (x, th, ws) = (&i["x"], &i["theta"], wt["S"][0]);
        for (j, &t) in th.iter().enumerate() {
            let (_, w1, w2) = Self::w(t);
            let dj = self.d(x, j);
            // Declared order: (theta_j, x_lo), (theta_j, x_hi), (theta_j, theta_j).
            h[3 * j] = -0.5 * ws * w1;
            h[3 * j + 1] = 0.5 * ws * w1;
            h[3 * j + 2] = ws * w2 * dj;
        }
        Ok(())
    }
}

/// The maximum wire length (m).
pub const MAX_LENGTH: f64 = 11.4;

/// The problem on this grid: the brachistochrone phase, the wire-length analysis `length`
/// fed by the phase's timeseries, and `length.S <= 11.4`.
pub fn problem(grid: GridSpec, mode: DerivMode) -> Result<OptimalControlProblem, DymosError> {
    let n = grid.clone().build().map_err(|e| DymosError::Grid {
        phase: "phase0".into(),
        source: e,
    })?;
    let n = n.num_nodes();
    let mut traj = Trajectory::new();
    traj.add_phase(phase(grid));
    let mut post = Group::new();
    post.add_explicit("wire", WireLength { n }, &["*"]);
    let mut b = ProblemBuilder::new(traj);
    b.add_system("length", post)
        .connect_timeseries("phase0", "x", "length.x")
        .connect_timeseries("phase0", "theta", "length.theta")
        .add_constraint("length.S", Constraint::new().upper(MAX_LENGTH));
    let mut p = b.build(mode)?;
    p.set_time("phase0", 0.0, 2.0)?;
    p.set_linear_guess("phase0", "x", &[0.0], &[10.0])?;
    p.set_linear_guess("phase0", "y", &[10.0], &[5.0])?;
    p.set_linear_guess("phase0", "v", &[0.0], &[9.9])?;
    p.set_linear_guess("phase0", "theta", &[5.0], &[100.5])?;
    Ok(p)
}

/// The built-in `length-constrained-brachistochrone`.
pub struct LengthConstrainedProblem;

impl BuiltinProblem for LengthConstrainedProblem {
    fn name(&self) -> &'static str {
        "length-constrained-brachistochrone"
    }
    fn description(&self) -> &'static str {
        "brachistochrone with a wire-length analysis S <= 11.4 m outside the phase (paper Example 3); t_f = 1.8768 s"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[
            ("transcription", "radau|gauss-lobatto (default radau)"),
            ("segments", "number of segments (default 50)"),
            ("order", "order of each segment (default 3)"),
            ("compressed", "true|false (default false, as in the paper)"),
        ]
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let grid = grid_with_defaults(opts, 50, false)?;
        let oc = problem(grid, opts.deriv_mode).map_err(|e| ProblemError::Dymos(e.to_string()))?;
        crate::run::solve_oc(self.name(), oc, opts, t0, |p| {
            let f = |n: &str| p.final_value("phase0", n);
            let s = p.problem().get_val("length.S")?[0];
            Ok(vec![
                ("t_f".into(), f("time")?),
                ("S".into(), s),
                ("x_f".into(), f("x")?),
                ("y_f".into(), f("y")?),
                ("v_f".into(), f("v")?),
            ])
        })
    }
}

/// Table 2 of the paper: one solve per derivative mode on this problem (see
/// [`compare_derivatives`](crate::compare::compare_derivatives)).
pub fn compare(opts: &RunOptions) -> Result<Vec<crate::compare::ModeRow>, ProblemError> {
    let grid = grid_with_defaults(opts, 50, false)?;
    let build = move |mode: DerivMode| {
        problem(grid.clone(), mode)
            .map(OptimalControlProblem::into_problem)
            .map_err(|e| ProblemError::Dymos(e.to_string()))
    };
    crate::compare::compare_derivatives(&LengthConstrainedProblem, opts, &build)
}
