//! Everything a first program needs, in one `use dymos::prelude::*`: the ODE trait and the
//! automatic-differentiation types it is written with, grids, phase and trajectory options,
//! the problem, and the solver settings.
//!
//! The names come from three crates (`dymos`, `dymos-model`, `dymos-nlp`); a program that
//! depends only on `dymos` reaches them here, and the rest of those crates through
//! [`dymos::model`](crate::model) and [`dymos::nlp`](crate::nlp).
//!
//! | for | names |
//! |---|---|
//! | the ODE | [`Ode`], [`ExprOde`], [`OdeModel`], [`AdSetup`], [`AdVals`], [`AdValsMut`], [`Scalar`], the variable handles [`In`], [`InArray`], [`Out`], [`OutArray`] |
//! | the grid | [`GridSpec`], [`Transcription`] |
//! | a phase | [`Phase`], [`StateOptions`], [`ElementBounds`], [`ControlOptions`], [`PolynomialControlOptions`], [`ParameterOptions`], [`TimeOptions`], [`Bound`], [`Loc`], [`ObjectiveOptions`], [`BoundaryBalance`], [`Interp`] (guesses) |
//! | a trajectory | [`Trajectory`], [`PhaseHandle`], [`LinkageConstraint`], [`LinkageExpression`] |
//! | the problem | [`OptimalControlProblem`], [`ProblemBuilder`], [`DerivMode`], [`DymosError`], [`SimulateOptions`] |
//! | the run call | [`run_problem`], [`RunSettings`], [`RunResult`] |
//! | the solver | [`default_solver`], [`solver_by_name`], [`NlpSettings`], [`HessianMode`], [`Status`] |

pub use crate::grid::{GridSpec, Transcription};
pub use crate::{
    Bound, BoundaryBalance, ControlOptions, DymosError, ElementBounds, ExprOde, Interp,
    LinkageConstraint, LinkageExpression, Loc, ObjectiveOptions, Ode, OdeModel,
    OptimalControlProblem, ParameterOptions, Phase, PhaseHandle, PolynomialControlOptions,
    ProblemBuilder, RunResult, RunSettings, SimulateOptions, StateOptions, TimeOptions, Trajectory,
    run_problem,
};
pub use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, In, InArray, Out, OutArray, Scalar};
pub use dymos_nlp::{HessianMode, NlpSettings, Status, default_solver, solver_by_name};
