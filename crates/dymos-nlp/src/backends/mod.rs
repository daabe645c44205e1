//! The solver backends, one file each, behind cargo features.
//!
//! | backend | feature | what it is |
//! |---|---|---|
//! | [`PounceSolver`] (`"pounce"`) | `pounce` (default) | pounce-rs 0.14, a pure-Rust port of IPOPT (EPL-2.0) |
//! | [`RipoptSolver`] (`"ripopt"`) | `ripopt` (default) | ripopt 0.8.2, a pure-Rust IPOPT-like interior-point solver (EPL-2.0) |
//! | `IpoptSolver` (`"ipopt"`) | `ipopt` | system IPOPT (3.11+) through its C interface |
//!
//! Every backend runs the same checks first (see [`crate::NlpSolver::solve`]), turns
//! [`crate::EvalError`]s and non-finite values into failed evaluations, catches panics,
//! and fills the same [`crate::NlpSolution`].
//!
//! # Status mapping
//!
//! | [`crate::Status`] | pounce / IPOPT return code | ripopt `SolveStatus` |
//! |---|---|---|
//! | `Optimal` | `Solve_Succeeded` | `Optimal` |
//! | `Acceptable` | `Solved_To_Acceptable_Level` | `Acceptable` |
//! | `Infeasible` | `Infeasible_Problem_Detected` | `Infeasible`, `LocalInfeasibility` |
//! | `IterationLimit` | `Maximum_Iterations_Exceeded` | `MaxIterations` |
//! | `TimeLimit` | `Maximum_CpuTime_Exceeded`, `Maximum_WallTime_Exceeded` | `MaxTimeExceeded` |
//! | `EvaluationError` | `Invalid_Number_Detected` | `EvaluationError` |
//! | `Diverging` | `Diverging_Iterates` | `DivergingIterates` |
//! | `RestorationFailed` | `Restoration_Failed` | `RestorationFailed` |
//! | `UserStop` | `User_Requested_Stop` | `UserRequestedStop` |
//! | `InvalidProblem` | `Not_Enough_Degrees_Of_Freedom`, `Invalid_Problem_Definition` | - |
//! | `SolverError` | `Search_Direction_Becomes_Too_Small`, `Feasible_Point_Found`, `Error_In_Step_Computation`, exceptions | `NumericalError`, `StopAtTinyStep`, `InternalError` |
//!
//! `Invalid_Option` is returned as [`crate::NlpError::InvalidSetting`]. Three overrides
//! apply to every backend: a stop requested by [`crate::Nlp::intermediate`] is `UserStop`;
//! a panic in the problem is `SolverError` (with the panic message); and a non-success
//! ending in which the objective could never be evaluated is `EvaluationError`. The
//! backend's own name for the ending is in [`crate::NlpSolution::message`].

// Without a backend the shared adapter code has no user.
#[cfg_attr(
    not(any(feature = "pounce", feature = "ripopt", feature = "ipopt")),
    allow(dead_code)
)]
pub(crate) mod common;
#[cfg(feature = "ipopt")]
pub mod ipopt;
#[cfg(feature = "pounce")]
pub mod pounce;
#[cfg(feature = "ripopt")]
pub mod ripopt;

#[cfg(feature = "ipopt")]
pub use ipopt::IpoptSolver;
#[cfg(feature = "pounce")]
pub use pounce::PounceSolver;
#[cfg(feature = "ripopt")]
pub use ripopt::RipoptSolver;
