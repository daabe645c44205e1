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
            Status::TimeLimit => "time_limit",
            Status::EvaluationError => "evaluation_error",
            Status::Diverging => "diverging",
            Status::RestorationFailed => "restoration_failed",
            Status::UserStop => "user_stop",
            Status::InvalidProblem => "invalid_problem",
            Status::SolverError => "solver_error",
        }
    }
}

impl std::fmt::Display for Status {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}
