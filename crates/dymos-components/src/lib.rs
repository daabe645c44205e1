//! Reusable model building blocks for dymos-rs, written once generic over the dual scalar
//! (`D: Scalar`) so that exact first and second derivatives come from the types:
//!
//! - [`interp`]: interpolation of tables on structured grids, 1-D and n-D, linear, cubic
//!   spline (not-a-knot or natural) and Akima, with extrapolation; as plain functions for use
//!   inside an ODE and as the node-vectorized component [`interp::InterpComp`];
//! - [`atmosphere`]: the 1976 US Standard Atmosphere (SI), as a function and as the
//!   component [`atmosphere::AtmosphereComp`].
//!
//! Use them inside a [`dymos::Ode`](https://docs.rs/dymos)-style per-node function, or add
//! the components to a [`dymos_model::Group`].

pub mod atmosphere;
pub mod interp;
