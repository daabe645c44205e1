//! The optimal-control layer of dymos-rs, a Rust rebuild of NASA's Dymos: an optimal-control
//! problem is posed as phases of a trajectory, each transcribed by collocation into a sparse
//! nonlinear program that an interior-point solver (pounce-rs by default) solves with exact
//! first and second derivatives.
//!
//! * **The ODE** of a phase is an [`Ode`]: one node's right-hand side, written once for any
//!   [`Scalar`](dymos_model::Scalar) so that dual numbers give its exact derivatives; or an
//!   [`OdeModel`], a whole model group (implicit components, Newton solvers) evaluated at
//!   every node.
//! * **A [`Phase`]** holds time ([`TimeOptions`]), states ([`StateOptions`]: rate source,
//!   units, fixed ends, bounds, scaling), controls ([`ControlOptions`]) and parameters
//!   ([`ParameterOptions`]), boundary and path constraints ([`Bound`], [`Loc`]) and the
//!   objective, on a grid ([`grid::GridSpec`]: `GridSpec::radau(segments, order)` or
//!   `GridSpec::gauss_lobatto(segments, order)`, uniform or with chosen segment ends and
//!   orders, compressed or not). A constraint, the objective or a timeseries output may
//!   name a derived quantity as an equation, `"q = 0.5 * rho * v**2"` (as Dymos), computed
//!   at every node from the phase's variables with exact derivatives
//!   ([`Phase::add_timeseries_output`]).
//! * **The transcriptions** are Dymos' two (paper II.B): the Radau pseudospectral method
//!   on flipped Legendre-Gauss-Radau nodes, and high-order Gauss-Lobatto collocation with
//!   Hermite interpolation of the states, plus explicit (multiple) shooting
//!   (`GridSpec::explicit_shooting(segments, order).with_steps(n)`: each segment's initial
//!   states are design values and the states between are integrated by fixed-step
//!   Runge-Kutta, [`grid::RungeKutta`], inside the model with exact derivatives). [`grid`]
//!   holds their mathematics: LGL and LGR nodes and weights, Lagrange interpolation and
//!   differentiation matrices, the Hermite matrices, the Butcher tableaus and the node
//!   layout of a phase.
//! * **A [`Trajectory`]** holds phases ([`Trajectory::add_phase`] returns a
//!   [`PhaseHandle`], the phase's name written once), links them end to start, by
//!   constraint ([`Trajectory::link_phases`], [`LinkageConstraint`]) or by connection
//!   ([`Trajectory::link_phases_connected`]: a smaller NLP), and shares trajectory
//!   parameters among them.
//! * **The problem** ([`OptimalControlProblem`]) is the trajectory transcribed into a
//!   [`dymos_model::Problem`]: guesses in ([`set_time`](OptimalControlProblem::set_time),
//!   [`set_linear_guess`](OptimalControlProblem::set_linear_guess),
//!   [`set_guess`](OptimalControlProblem::set_guess)), a solve
//!   ([`run_driver`](OptimalControlProblem::run_driver) with any [`dymos_nlp`] backend and
//!   [`NlpSettings`](dymos_nlp::NlpSettings)), results out
//!   ([`timeseries`](OptimalControlProblem::timeseries),
//!   [`final_value`](OptimalControlProblem::final_value),
//!   [`timeseries_table`](OptimalControlProblem::timeseries_table)).
//! * **Embedding in a design model** (MDO): a [`ProblemBuilder`] puts the trajectory beside
//!   other systems (sizing before it, post-processing after it), connects them to its
//!   parameters and timeseries, and adds design variables, constraints and an objective
//!   anywhere in the model; the total derivatives across the whole model stay exact and
//!   colored.
//! * **Checking a solution**: [`simulate`] integrates the solved controls explicitly
//!   (adaptive Runge-Kutta, or BDF for stiff ODEs) and reports the gap to the collocated
//!   states; [`refine`] estimates every segment's error and refines the grid (p, h, ph, hp)
//!   until a tolerance is met; [`costate`] recovers the costates from the defect
//!   multipliers, for a check against the optimality conditions.
//!
//! [`prelude`] brings the names a first program needs in one `use`.
//!
//! # Example
//!
//! The double integrator `x'' = u`, `|u| <= 1`, from rest at `t = 0` to rest at `t = 1`,
//! going as far as it can: the answer is bang-bang (full thrust, then full braking from
//! `t = 0.5`), so `x(1) = 2 * (1/2) * (1/2)^2 = 0.25`. With the switch on a segment boundary
//! and the control free to jump there, the collocation polynomials hold the solution
//! exactly, and the solve matches the closed form to the solver's tolerance.
//!
//! ```
//! use dymos::prelude::*;
//!
//! /// The rates are the state `v` and the control `u` themselves; the ODE only reports the
//! /// control effort. `setup` stores the typed handles of its variables.
//! #[derive(Clone, Default)]
//! struct DoubleIntegrator { u: In, u_sq: Out }
//! impl Ode for DoubleIntegrator {
//!     fn setup(&mut self, s: &mut AdSetup) {
//!         self.u = s.input("u", "m/s**2");
//!         self.u_sq = s.output("u_sq", "m**2/s**4");
//!     }
//!     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
//!         o[self.u_sq] = i[self.u] * i[self.u];
//!     }
//! }
//!
//! let mut phase = Phase::new("phase0", DoubleIntegrator::default(), GridSpec::radau(4, 3));
//! phase.set_time_options(TimeOptions::new().fix_duration(true));
//! phase.add_state("x", StateOptions::new("v").units("m").fix_initial(true));
//! phase.add_state("v", StateOptions::new("u").units("m/s").fix_initial(true).fix_final(true));
//! phase.add_control("u", ControlOptions::new().units("m/s**2").bounds(-1.0, 1.0).continuity(false, false));
//! phase.add_objective("x", Loc::Final, -1.0); // maximize x(1)
//!
//! let mut traj = Trajectory::new();
//! let ph = traj.add_phase(phase);
//! let mut p = OptimalControlProblem::new(traj, DerivMode::Auto)?;
//! p.set_time(&ph, 0.0, 1.0)?;
//! p.set_linear_guess(&ph, "x", &[0.0], &[0.25])?;
//! p.set_linear_guess(&ph, "v", &[0.0], &[0.0])?;
//! p.set_linear_guess(&ph, "u", &[1.0], &[-1.0])?;
//! let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
//!
//! assert_eq!(r.solution.status, Status::Optimal);
//! assert!((p.final_value(&ph, "x")? - 0.25).abs() < 1e-6);
//! assert!(p.final_value(&ph, "v")?.abs() < 1e-9); // the fixed final state
//! // Full thrust before the switch, full braking after it.
//! let (t, u) = (p.timeseries(&ph, "time")?, p.timeseries(&ph, "u")?);
//! for (t, u) in t.iter().zip(&u) {
//!     let bang = if *t < 0.5 { 1.0 } else if *t > 0.5 { -1.0 } else { *u };
//!     assert!((u - bang).abs() < 1e-5, "u({t}) = {u}");
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The grid alone ([`grid`]):
//!
//! ```
//! use dymos::grid::GridSpec;
//! // The brachistochrone grid of Dymos' Gauss-Lobatto example: 10 segments of order 3.
//! let g = GridSpec::gauss_lobatto(10, 3).build()?;
//! assert_eq!(g.num_nodes(), 30);
//! assert_eq!(g.num_state_inputs(), 11);
//! assert_eq!(g.num_col_nodes(), 10);
//! # Ok::<(), dymos::GridError>(())
//! ```
//!
//! # Features
//!
//! `pounce` (default), `ripopt` and `ipopt` switch on the NLP backends of `dymos-nlp`, so
//! that [`default_solver`](dymos_nlp::default_solver) works in a program that depends on
//! `dymos` alone. A binary linking both pounce and ripopt needs
//! `-Wl,--allow-multiple-definition` (see `dymos-nlp`'s crate docs).

pub mod batch;
mod builder;
pub mod costate;
pub mod error;
mod expr_ode;
pub mod grid;
mod guess;
mod handle;
mod limits;
pub mod memory;
mod ode;
mod ode_system;
mod paths;
mod phase;
pub mod prelude;
mod problem;
pub mod refine;
pub mod run;
pub mod scaling;
pub mod simulate;
mod trajectory;
mod transcription;
mod values;

pub use builder::ProblemBuilder;
pub use dymos_expr as expr;
pub use error::{DymosError, GridError};
pub use expr_ode::ExprOde;
pub use guess::Interp;
pub use handle::PhaseHandle;
pub use limits::{ColumnLimits, Limit, LimitKind, PhaseLimits, PhaseSummary};
pub use memory::MemoryLimit;
pub use ode::Ode;
pub use ode_system::{OdeModel, OdeSignature, OdeSystem, OdeVar};
pub use phase::split_equation;
pub use phase::{
    Bound, BoundaryBalance, ControlOptions, ElementBounds, ExpressionProblem, Loc,
    ObjectiveOptions, ParameterOptions, Phase, PhaseLayout, PolynomialControlOptions, StateOptions,
    TimeOptions,
};
pub use problem::OptimalControlProblem;
pub use run::{RunResult, RunSettings, run_problem};
pub use simulate::{PhaseSimulation, SimMethod, SimStatus, SimulateOptions, Simulation};
pub use trajectory::{AnyPhase, LinkageConstraint, Trajectory, TranscribedPhase};
pub use transcription::{LinkageExpression, LinkageProblem};

/// The model layer (`dymos-model`): groups, components, design variables, constraints,
/// objectives and the problem, for what a trajectory is embedded in
/// ([`ProblemBuilder`]).
pub use dymos_model as model;
/// The NLP layer (`dymos-nlp`): the solver backends, their settings and statuses.
pub use dymos_nlp as nlp;
