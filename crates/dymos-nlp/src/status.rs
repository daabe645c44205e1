//! How a solve ended.

/// The outcome of a solve. A solve never fails with an error: it ends with one of these,
/// and the [`crate::NlpSolution`] holds the best point found.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Status {
    /// Converged to the requested tolerance.
    Optimal,
    /// Converged to the solver's looser "acceptable" tolerance.
    Acceptable,
    /// The solver concluded the constraints cannot be satisfied.
    Infeasible,
    /// The iteration limit was reached.
    IterationLimit,
    /// The iterates settled at a feasible point whose dual infeasibility no longer falls
    /// (`dymos::run_problem`'s stall detection stopped the solve before the iteration
    /// limit): typical of a model that is not differentiable at the solution. The point
    /// is the best one found, not a converged optimum.
    Stalled,
    /// The wall-time limit was reached.
    TimeLimit,
    /// The problem's functions failed (error or non-finite value) where the solver could not recover.
    EvaluationError,
    /// The iterates diverged (unbounded problem or numerical breakdown).
    Diverging,
    /// The restoration phase or line search failed; the point is the best one found.
    RestorationFailed,
    /// The problem's `intermediate` callback asked to stop.
    UserStop,
    /// The problem was rejected by the solver (for example inconsistent bounds).
    InvalidProblem,
    /// Any other ending the backend reported.
    SolverError,
    /// The solver converged, but an explicit simulation of the solution does not follow
    /// it (`dymos::run_problem`'s consistency check, after its grid-refinement passes):
    /// the optimum is the grid's, not the ODE's. Never reported by a backend. The point is
    /// the best one found (the smallest simulation error), not a trusted optimum.
    Inconsistent,
}

impl Status {
    /// Whether the point is a converged optimum (optimal or acceptable).
    pub fn is_success(self) -> bool {
        matches!(self, Status::Optimal | Status::Acceptable)
    }

    /// A stable lower-case name, used in JSON summaries (`"optimal"`, `"iteration_limit"`, ...).
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Optimal => "optimal",
            Status::Acceptable => "acceptable",
            Status::Infeasible => "infeasible",
            Status::IterationLimit => "iteration_limit",
            Status::Stalled => "stalled",
            Status::TimeLimit => "time_limit",
            Status::EvaluationError => "evaluation_error",
            Status::Diverging => "diverging",
            Status::RestorationFailed => "restoration_failed",
            Status::UserStop => "user_stop",
            Status::InvalidProblem => "invalid_problem",
            Status::SolverError => "solver_error",
            Status::Inconsistent => "inconsistent",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
