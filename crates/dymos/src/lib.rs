//! The optimal-control layer of dymos-rs (a Rust rebuild of NASA's Dymos).
//!
//! This crate will hold phases, trajectories and the transcriptions that turn an optimal-control
//! problem into a nonlinear program. For now it holds the grid mathematics both transcriptions
//! stand on ([`grid`]):
//!
//! * Legendre-Gauss-Lobatto nodes ($\pm 1$ and the roots of $P'_{n-1}$, weights
//!   $2/(n(n-1)P_{n-1}(\tau_i)^2)$) and Legendre-Gauss-Radau nodes (the roots of
//!   $P_{n-1} + P_n$: $-1$ included, $+1$ excluded), by Newton's method to double precision;
//! * Lagrange interpolation $L_{ij} = \ell_j(y_i)$ and differentiation $D_{ij} = \ell_j'(y_i)$
//!   matrices (barycentric form), used by the Radau method as $x'_a = \frac{2}{\Delta t_{seg}} D x_a$
//!   (paper eq. 7);
//! * the Hermite matrices of the Gauss-Lobatto method (paper eqs. 2-3),
//!   $x_c = A_i x_d + \frac{\Delta t_{seg}}{2} B_i f_d$ and
//!   $\dot x_c = \frac{2}{\Delta t_{seg}} A_d x_d + B_d f_d$;
//! * the segment layout of a phase ([`grid::GridData`]): node locations, roles
//!   (state discretization, collocation, control) and the compressed input maps.
//!
//! # Example
//! ```
//! use dymos::grid::{GridSpec, Transcription};
//! // The brachistochrone grid of Dymos' Gauss-Lobatto example: 10 segments of order 3.
//! let g = GridSpec::new(Transcription::GaussLobatto, 10, 3).build()?;
//! assert_eq!(g.num_nodes(), 30);
//! assert_eq!(g.num_state_inputs(), 11);
//! assert_eq!(g.num_col_nodes(), 10);
//! # Ok::<(), dymos::GridError>(())
//! ```

mod builder;
pub mod costate;
pub mod error;
pub mod grid;
mod limits;
mod ode;
mod ode_system;
mod phase;
mod problem;
pub mod refine;
pub mod run;
pub mod simulate;
mod trajectory;
mod transcription;

pub use builder::ProblemBuilder;
pub use error::{DymosError, GridError};
pub use limits::{ColumnLimits, Limit, LimitKind, PhaseLimits, PhaseSummary};
pub use ode::Ode;
pub use ode_system::{OdeModel, OdeSignature, OdeSystem, OdeVar};
pub use phase::{
    Bound, ControlOptions, Loc, ParameterOptions, Phase, PhaseLayout, StateOptions, TimeOptions,
};
pub use problem::OptimalControlProblem;
pub use run::{RunResult, RunSettings, run_problem};
pub use simulate::{PhaseSimulation, SimMethod, SimStatus, SimulateOptions, Simulation};
pub use trajectory::{AnyPhase, LinkageConstraint, Trajectory, TranscribedPhase};
