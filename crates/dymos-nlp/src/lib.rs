//! Backend-neutral sparse nonlinear programming for dymos-rs.
//!
//! An [`Nlp`] states the problem
//!
//! ```text
//! minimize f(x)  subject to  g_l <= g(x) <= g_u,  x_l <= x <= x_u
//! ```
//!
//! through its sizes, bounds, functions, sparse Jacobian and optional sparse
//! lower-triangle Hessian of the Lagrangian; an [`NlpSolver`] solves it and returns an
//! [`NlpSolution`] whose [`Status`] says how the solve ended. `Err` is kept for misuse
//! (a setting the backend rejects, an unknown backend name): non-convergence,
//! infeasibility, failed evaluations, limits and malformed problems are statuses.
//!
//! # Backends
//!
//! | name | feature | |
//! |---|---|---|
//! | `"pounce"` | `pounce` (default) | pounce-rs 0.14, a pure-Rust port of IPOPT, EPL-2.0: **the default** ([`DEFAULT_SOLVER`]) |
//! | `"ripopt"` | `ripopt` (default) | ripopt 0.8.2, a pure-Rust IPOPT-like interior-point solver, EPL-2.0 |
//! | `"ipopt"` | `ipopt` | system IPOPT through its C interface (needs `libipopt`, e.g. Debian `coinor-libipopt-dev`) |
//!
//! Pick one with [`solver_by_name`], list them with [`available_solvers`], or take
//! [`default_solver`]. Every backend honours the typed [`NlpSettings`] (tolerance,
//! iteration and wall-time limits, print level, exact or limited-memory Hessian) and
//! passes IPOPT-named [`NlpSettings::options`] through; an option a backend does not
//! know is an [`NlpError::InvalidSetting`], never ignored.
//!
//! Before a backend runs, the problem is checked: crossed or NaN bounds, a non-finite
//! start, Jacobian or Hessian structure indices out of range, and Hessian entries above
//! the diagonal give a [`Status::InvalidProblem`] solution whose message names the entry.
//! During the solve an [`EvalError`] or a non-finite value from the problem is reported to
//! the backend as a failed evaluation (it backtracks); a panic in the problem or in a
//! backend is caught and ends the solve with [`Status::SolverError`].
//!
//! # Linking both pure-Rust backends
//!
//! pounce-rs (through feral 0.22) and ripopt (through feral 0.5) both contain feral's
//! `#[no_mangle]` C API (`feral_factor`, ...), so a binary that links both backends fails
//! with "duplicate symbol: feral_factor". No Rust code calls those C symbols, so it is safe
//! to let the linker keep either: this crate's `build.rs` passes
//! `-Wl,--allow-multiple-definition` (`/FORCE:MULTIPLE` on MSVC) to its own tests,
//! benches and doctests, but a build script's link arguments do not reach other crates.
//! **Every other package whose binaries or tests link dymos-nlp with both `pounce` and
//! `ripopt` needs the same flag**, e.g. a `build.rs` containing
//!
//! ```text
//! fn main() { println!("cargo:rustc-link-arg=-Wl,--allow-multiple-definition"); }
//! ```
//!
//! (or `rustflags = ["-C", "link-arg=-Wl,--allow-multiple-definition"]` in
//! `.cargo/config.toml`), or must enable only one of the two features.
//!
//! # Example
//!
//! ```
//! use dymos_nlp::{default_solver, EvalError, Nlp, NlpSettings, Status};
//!
//! /// minimize (x0 - 1)^2 + (x1 - 2)^2  subject to  x0 + x1 = 2
//! struct Tiny;
//!
//! impl Nlp for Tiny {
//!     fn n_vars(&self) -> usize { 2 }
//!     fn n_cons(&self) -> usize { 1 }
//!     fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
//!         x_l.fill(f64::NEG_INFINITY);
//!         x_u.fill(f64::INFINITY);
//!     }
//!     fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
//!         g_l[0] = 2.0;
//!         g_u[0] = 2.0;
//!     }
//!     fn initial_point(&self, x0: &mut [f64]) { x0.fill(0.0); }
//!     fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
//!         Ok((x[0] - 1.0).powi(2) + (x[1] - 2.0).powi(2))
//!     }
//!     fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
//!         g[0] = 2.0 * (x[0] - 1.0);
//!         g[1] = 2.0 * (x[1] - 2.0);
//!         Ok(())
//!     }
//!     fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
//!         g[0] = x[0] + x[1];
//!         Ok(())
//!     }
//!     fn jacobian_structure(&self) -> Vec<(usize, usize)> { vec![(0, 0), (0, 1)] }
//!     fn jacobian_values(&mut self, _x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
//!         v.fill(1.0);
//!         Ok(())
//!     }
//!     fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> { Some(vec![(0, 0), (1, 1)]) }
//!     fn hessian_values(&mut self, _x: &[f64], s: f64, _l: &[f64], v: &mut [f64])
//!         -> Result<(), EvalError> {
//!         v.fill(2.0 * s);
//!         Ok(())
//!     }
//! }
//!
//! let sol = default_solver().solve(&mut Tiny, &NlpSettings::default()).unwrap();
//! assert_eq!(sol.status, Status::Optimal);
//! assert!((sol.x[0] - 0.5).abs() < 1e-7 && (sol.x[1] - 1.5).abs() < 1e-7);
//! assert!((sol.objective - 0.5).abs() < 1e-7);
//! ```
//!
//! # Benchmark
//!
//! `cargo bench -p dymos-nlp --bench backends` (add `--features ipopt` for IPOPT), release
//! build; median wall time of the whole `solve` call, iterations, and the ratio to the
//! fastest backend in the same row. The banded problem is
//! [`test_problems::Brachistochrone`] (trapezoidal collocation), all runs with `tol = 1e-8`
//! and the exact Hessian.
//!
//! | problem | n | pounce | ripopt | ipopt |
//! |---|---:|---|---|---|
//! | HS071 | 4 | 8 it, 2.2 ms (18.0) | 8 it, 0.12 ms (**1.00**) | 8 it, 7.5 ms (62.3) |
//! | brachistochrone N=249 | 1001 | 15 it, 0.031 s (**1.00**) | 15 it, 0.063 s (2.06) | 15 it, 0.059 s (1.93) |
//! | brachistochrone N=2499 | 10001 | 20 it, 0.59 s (**1.00**) | 20 it, 1.38 s (2.35) | 20 it, 0.61 s (1.04) |
//! | brachistochrone N=24999 | 100001 | 104 it, 72.5 s (3.06) | 32 it, 23.7 s (**1.00**) | 102 it, 38.9 s (1.64) |
//! | same, `mu_strategy = adaptive`, N=249 | 1001 | 10 it, 0.025 s (**1.00**) | 10 it, 0.064 s (2.56) | 10 it, 0.028 s (1.11) |
//! | same, adaptive, N=2499 | 10001 | 10 it, 0.30 s (1.38) | 10 it, 1.45 s (6.76) | 10 it, 0.21 s (**1.00**) |
//! | same, adaptive, N=24999 | 100001 | 10 it, 6.5 s (1.42) | 10 it, 24.1 s (5.23) | 10 it, 4.6 s (**1.00**) |
//!
//! (ratio to the fastest in the row in parentheses; 2-core machine shared with other
//! builds, so read ratios rather than seconds; full tables and discussion in
//! `BENCH_NOTES.md`.) pounce is the default: it is the faster pure-Rust backend at 1e3-1e4
//! variables with the default settings and at every size with `mu_strategy = adaptive`, it
//! takes the same iterates as IPOPT, and it reports infeasibility where ripopt does not. With
//! IPOPT's default monotone barrier update it needs ~100 iterations at 1e5 variables, where
//! ripopt is 3x faster; `mu_strategy = adaptive` (10 iterations for every backend, 11x faster
//! for pounce at 1e5) is the better fix.
//!
//! The [`test_problems`] module holds the reference problems used by the tests and the
//! benchmark (Hock–Schittkowski 35, 40, 65, 71, 76, an infeasible problem, a problem with
//! a restricted domain, and the scalable brachistochrone).

#![warn(missing_docs)]

pub mod backends;
mod error;
mod problem;
mod registry;
mod settings;
mod solution;
mod solver;
mod status;
pub mod test_problems;
#[cfg_attr(
    not(any(feature = "pounce", feature = "ripopt", feature = "ipopt")),
    allow(dead_code)
)]
mod validate;

#[cfg(feature = "ipopt")]
pub use backends::IpoptSolver;
#[cfg(feature = "pounce")]
pub use backends::PounceSolver;
#[cfg(feature = "ripopt")]
pub use backends::RipoptSolver;
pub use error::{EvalError, NlpError};
pub use problem::Nlp;
pub use registry::{DEFAULT_SOLVER, available_solvers, default_solver, solver_by_name};
pub use settings::{HessianMode, NlpSettings, OptionValue};
pub use solution::{IterationStats, NlpSolution};
pub use solver::NlpSolver;
pub use status::Status;
