//! The MDO framework of dymos-rs: the subset of OpenMDAO that optimal control needs.
//!
//! A model is a tree of [`Group`]s whose leaves are components: explicit
//! (`outputs = f(inputs)`), implicit (`R(inputs, outputs) = 0`), and independent variables.
//! Variables have shapes and units; inputs are connected to outputs by promotion or by
//! [`Group::connect`] (with index selection and unit conversion). Coupled groups converge
//! with [`NonlinearSolver::newton`] or [`NonlinearSolver::nlbgs`].
//!
//! Derivatives are exact and sparse:
//! - partials are declared sparse and computed by the component, by dual numbers from a
//!   function written once ([`AdFunction`]), or by finite differences;
//! - totals come from the unified derivative equations
//!   $\frac{\partial R}{\partial u}\frac{du}{dx} = I$ with one sparse LU per point and one
//!   solve per color (forward, reverse or bidirectional, see [`DerivMode`]); the total
//!   sparsity is propagated from the declared partial structures at setup;
//! - the Hessian of the Lagrangian is $Z^T W Z$ with the adjoint-weighted second
//!   derivatives $W$ of the components and $Z = du/dx$, exact whenever every nonlinear
//!   component gives second derivatives (dual numbers do), else the solver falls back to
//!   limited memory and the [`DriverResult`] says why.
//!
//! A [`Problem`] adds design variables, an objective and constraints, and is an NLP of
//! [`dymos_nlp`]. See [`Problem`] for an example.

#![allow(clippy::needless_range_loop)]

mod component;
mod derivatives;
mod error;
mod graph;
mod model;
pub mod parallel;
mod problem;
mod solvers;
pub mod units;
mod vars;

pub use component::{
    AdComponent, AdFunction, AdSetup, AdVals, AdValsMut, ComponentSetup, ExplicitComponent,
    FaultKind, FaultVar, ImplicitComponent, In, InArray, IndepVarComp, NodeFault, Out, OutArray,
    PartialDecl, PartialMethod, Partials, Scalar, Vals, ValsMut, VarLayout,
};
pub use derivatives::{COLORING_FORMAT, ColoringCache, ColoringSource, DerivMode};
pub use dymos_nlp::EvalError;
pub use dymos_sparse::{Coloring, ColoringMode, Direction, Pattern};
pub use error::ModelError;
pub use graph::{Group, System};
pub use parallel::{DEFAULT_MIN_NODES, Parallelism, Threads};
pub use problem::{
    AutoScale, LARGE_JACOBIAN, LARGE_VALUE, SMALL_JACOBIAN, ScaleKind, ScaleSource, ScalingFlag,
    ScalingGroup, ScalingReport,
};
pub use problem::{
    Constraint, ConstraintMultiplier, DesignVar, DriverResult, HessianCheck, HessianSource,
    Iterate, Objective, ObserverFn, PartialsCheck, PartialsRow, Problem, Scaling, SetupTimes,
    SparseTotals, TotalsCheck,
};
pub use solvers::{NewtonOptions, NlbgsOptions, NonlinearSolver};
pub use vars::{Shape, VarSpec};
