//! The paper's Table 2: one solve per total-derivative mode, with the colors, the solve
//! time, the time in derivatives, and the largest difference between the modes' total
//! Jacobians at a common point.

use crate::run::{BuiltinProblem, ProblemError, RunOptions};
use dymos_model::{DerivMode, Problem};
use std::time::Instant;

/// The modes of Table 2, in its order.
pub const MODES: [DerivMode; 6] = [
    DerivMode::FwdUncolored,
    DerivMode::RevUncolored,
    DerivMode::Fwd,
    DerivMode::Rev,
    DerivMode::Bidirectional,
    DerivMode::Auto,
];

/// One row of the comparison.
#[derive(Debug, Clone)]
pub struct ModeRow {
    /// The mode.
    pub mode: DerivMode,
    /// Forward and reverse colors (linear solves per total Jacobian).
    pub colors: (usize, usize),
    /// Status of the solve.
    pub status: dymos_nlp::Status,
    /// Objective at the solution.
    pub objective: f64,
    /// NLP iterations.
    pub iterations: usize,
    /// Whole solve, s (setup, coloring and the optimization).
    pub solve_s: f64,
    /// Time to compute the total-Jacobian sparsity, s.
    pub sparsity_s: f64,
    /// Time to compute the coloring, s (the first setup in this mode; the solve after it
    /// reuses the coloring from the in-process cache).
    pub coloring_s: f64,
    /// Where the coloring of the first setup came from (`computed`, or a cache file).
    pub coloring_source: String,
    /// Total Jacobians computed during the solve, and the time spent in them, s.
    pub n_totals: usize,
    /// Total time in total derivatives, s.
    pub totals_s: f64,
    /// One total Jacobian at the initial point, s.
    pub jacobian_s: f64,
    /// Largest difference from the forward-uncolored Jacobian at the initial point,
    /// relative to the largest entry of its row.
    pub max_rel_diff: f64,
}

/// A problem whose model can be built at its initial point in any mode.
pub type Build = dyn Fn(DerivMode) -> Result<Problem, ProblemError>;

/// Solve `problem` once per mode of [`MODES`] and compare the modes' Jacobians at the
/// initial point of `build`.
pub fn compare_derivatives(
    problem: &dyn BuiltinProblem,
    opts: &RunOptions,
    build: &Build,
) -> Result<Vec<ModeRow>, ProblemError> {
    let mut reference: Option<Vec<Vec<f64>>> = None;
    let mut rows = Vec::new();
    for mode in MODES {
        let mut p = build(mode)?;
        let (sparsity_s, coloring_s) = (p.sparsity_time_s(), p.coloring_time_s());
        let coloring_source = p
            .coloring_source()
            .map(|(s, _)| s.to_string())
            .unwrap_or_default();
        p.run_model()?;
        let t0 = Instant::now();
        let t = p.compute_totals_sparse()?;
        let jacobian_s = t0.elapsed().as_secs_f64();
        let mut dense = vec![vec![0.0; t.ncols]; t.nrows];
        for k in 0..t.values.len() {
            dense[t.rows[k]][t.cols[k]] = t.values[k];
        }
        let max_rel_diff = match &reference {
            None => {
                reference = Some(dense);
                0.0
            }
            Some(r) => max_rel_diff(r, &dense),
        };
        let mut o = opts.clone();
        o.deriv_mode = mode;
        let s = problem.run(&o)?;
        rows.push(ModeRow {
            mode,
            colors: s.colors,
            status: s.status,
            objective: s.objective,
            iterations: s.iterations,
            solve_s: s.time.total,
            sparsity_s,
            coloring_s,
            coloring_source,
            n_totals: s.n_totals,
            totals_s: s.totals_s,
            jacobian_s,
            max_rel_diff,
        });
    }
    Ok(rows)
}

fn max_rel_diff(a: &[Vec<f64>], b: &[Vec<f64>]) -> f64 {
    let mut worst: f64 = 0.0;
    for (ra, rb) in a.iter().zip(b) {
        let scale = ra.iter().fold(1e-300_f64, |m, v| m.max(v.abs()));
        for (x, y) in ra.iter().zip(rb) {
            worst = worst.max((x - y).abs() / scale);
        }
    }
    worst
}

/// The comparison as a table like the paper's Table 2 (a `*` after the coloring time: read
/// from a cache file).
pub fn table(rows: &[ModeRow]) -> String {
    let mut s = format!(
        "{:<16} {:>6} {:>6} {:>9} {:>5} {:>10} {:>10} {:>11} {:>12} {:>12} {:>10}\n",
        "mode",
        "fwd",
        "rev",
        "status",
        "iter",
        "solve s",
        "sparsity s",
        "coloring s",
        "jacobian s",
        "derivs s",
        "max diff"
    );
    for r in rows {
        s.push_str(&format!(
            "{:<16} {:>6} {:>6} {:>9} {:>5} {:>10.4} {:>10.4} {:>10.4}{} {:>12.6} {:>12.4} {:>10.1e}\n",
            r.mode.as_str(),
            r.colors.0,
            r.colors.1,
            r.status.to_string(),
            r.iterations,
            r.solve_s,
            r.sparsity_s,
            r.coloring_s,
            if r.coloring_source.starts_with("cached") { "*" } else { " " },
            r.jacobian_s,
            r.totals_s,
            r.max_rel_diff
        ));
    }
    s
}
