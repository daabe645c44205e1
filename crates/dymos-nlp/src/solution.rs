//! What a solve returns.

use crate::Status;

/// Statistics of one solver iteration.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct IterationStats {
    /// Iteration number (0 is the starting point).
    pub iter: usize,
    /// Objective value (unscaled).
    pub objective: f64,
    /// Primal infeasibility (constraint violation).
    pub inf_pr: f64,
    /// Dual infeasibility.
    pub inf_du: f64,
    /// Barrier parameter `mu`.
    pub mu: f64,
    /// Primal step size `alpha_pr` (0 at iteration 0).
    pub alpha_pr: f64,
    /// Seconds since the solve started.
    pub elapsed_s: f64,
}

/// The result of a solve: status, best point, multipliers and statistics.
#[derive(Debug, Clone)]
pub struct NlpSolution {
    /// How the solve ended.
    pub status: Status,
    /// The final (best) point, length `n`.
    pub x: Vec<f64>,
    /// The objective at `x`.
    pub objective: f64,
    /// The constraints at `x`, length `m`.
    pub g: Vec<f64>,
    /// Constraint multipliers, length `m` (IPOPT sign convention: the Lagrangian is
    /// `f + lambda^T g`).
    pub lambda: Vec<f64>,
    /// Multipliers of the lower variable bounds, length `n`.
    pub z_l: Vec<f64>,
    /// Multipliers of the upper variable bounds, length `n`.
    pub z_u: Vec<f64>,
    /// Number of iterations taken.
    pub iterations: usize,
    /// Per-iteration statistics, in order.
    pub history: Vec<IterationStats>,
    /// Wall time of the solve in seconds.
    pub solve_time_s: f64,
    /// The backend that produced this solution.
    pub solver: String,
    /// A backend message (for example why it stopped), possibly empty.
    pub message: String,
}
