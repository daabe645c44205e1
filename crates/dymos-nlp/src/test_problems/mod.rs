//! Reference problems with known answers, shared by the tests, the benchmarks and the CLI.
//!
//! | problem | n | m | what it exercises | reference |
//! |---|---|---|---|---|
//! | [`Hs071`] | 4 | 2 | the IPOPT tutorial problem: an inequality and an equality, bounds | f* = 17.0140173 |
//! | [`Hs035`] | 3 | 1 | convex QP with one linear inequality and `x >= 0` | f* = 1/9 |
//! | [`Hs040`] | 4 | 3 | equality constraints only, no bounds | f* = -0.25 |
//! | [`Hs065`] | 3 | 1 | nonlinear inequality, start outside the bounds | f* = 0.9535288567 |
//! | [`Hs076`] | 4 | 3 | convex QP, an active bound with a strictly positive multiplier | f* = -103/22 |
//! | [`InfeasibleDisk`] | 2 | 2 | no feasible point: a solver must not report success | - |
//! | [`LogDomain`] | 2 | 1 | functions undefined for `x <= 0`, start near that edge | f* = 8 |
//! | [`Brachistochrone`] | 4(N+1)+1 | 3N | banded collocation defects (trapezoidal), scalable to 1e5 variables | tf -> 1.8016 |
//!
//! The Hock–Schittkowski numbers are from W. Hock and K. Schittkowski, *Test Examples for
//! Nonlinear Programming Codes*, Lecture Notes in Economics and Mathematical Systems 187,
//! Springer, 1981 (problem numbers as in the collection). Every problem has exact first
//! derivatives and an exact lower-triangle Hessian of the Lagrangian.
//!
//! ```
//! use dymos_nlp::test_problems::{hock_schittkowski, TestProblem};
//! use dymos_nlp::{default_solver, NlpSettings};
//! for mut p in hock_schittkowski() {
//!     let known = p.known_solution().unwrap();
//!     let sol = default_solver().solve(p.as_nlp_mut(), &NlpSettings::default()).unwrap();
//!     assert!(sol.status.is_success(), "{}", p.name());
//!     assert!((sol.objective - known.objective).abs() <= 1e-6 * known.objective.abs().max(1.0));
//! }
//! ```

mod brachistochrone;
mod hs035;
mod hs040;
mod hs065;
mod hs071;
mod hs076;
mod infeasible;
mod log_domain;

pub use brachistochrone::Brachistochrone;
pub use hs035::Hs035;
pub use hs040::Hs040;
pub use hs065::Hs065;
pub use hs071::Hs071;
pub use hs076::Hs076;
pub use infeasible::InfeasibleDisk;
pub use log_domain::LogDomain;

use crate::Nlp;

/// A published optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct KnownSolution {
    /// The optimal objective value.
    pub objective: f64,
    /// The optimal point, where published.
    pub x: Option<Vec<f64>>,
    /// Where the numbers come from.
    pub source: &'static str,
}

/// A test problem: an [`Nlp`] with a name and, where one is known, its optimum.
pub trait TestProblem: Nlp {
    /// A short name, e.g. `"hs071"`.
    fn name(&self) -> &'static str;
    /// The published optimum, or `None` (infeasible or discretization-dependent problems).
    fn known_solution(&self) -> Option<KnownSolution>;
    /// This problem as a `&mut dyn Nlp` (for [`crate::NlpSolver::solve`]).
    fn as_nlp_mut(&mut self) -> &mut dyn Nlp;
}

/// The Hock–Schittkowski problems of this module, boxed: HS035, HS040, HS065, HS071, HS076.
pub fn hock_schittkowski() -> Vec<Box<dyn TestProblem>> {
    vec![
        Box::new(Hs035),
        Box::new(Hs040),
        Box::new(Hs065),
        Box::new(Hs071),
        Box::new(Hs076),
    ]
}

/// Implements [`TestProblem::as_nlp_mut`] and [`TestProblem::name`].
macro_rules! test_problem_basics {
    ($name:literal) => {
        fn name(&self) -> &'static str {
            $name
        }
        fn as_nlp_mut(&mut self) -> &mut dyn $crate::Nlp {
            self
        }
    };
}
pub(crate) use test_problem_basics;

/// The Hock–Schittkowski source line used in the doc comments and [`KnownSolution::source`].
pub(crate) const HS1981: &str = "W. Hock, K. Schittkowski, Test Examples for Nonlinear Programming Codes, \
     Lecture Notes in Economics and Mathematical Systems 187, Springer, 1981";
