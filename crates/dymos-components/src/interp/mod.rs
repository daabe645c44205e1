//! Interpolation on structured grids: 1-D ([`Interp1d`]) and n-D ([`GridInterp`], tensor
//! product, one axis at a time) with linear, cubic-spline and Akima methods, and the model
//! component [`InterpComp`] that evaluates a table at every node.
//!
//! The interpolants are written generic over the scalar (`D: Scalar`): the interval is found
//! from the real part of the query, then the piecewise cubic is evaluated in `D`, so dual
//! numbers give exact first and second derivatives (piecewise: at a knot the derivative is
//! the one of the interval to its right; the linear method has kinks there).
//!
//! Reproduction properties (tested): every method is exact on linear data; the not-a-knot
//! [`Method::Cubic`] spline is exact on cubic data; the natural spline has zero second
//! derivative at the ends.

mod component;
mod grid;
mod one_d;
mod poly;

pub use component::InterpComp;
pub use grid::GridInterp;
pub use one_d::Interp1d;

/// How a table is interpolated along each axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Piecewise linear (C0).
    Linear,
    /// Cubic spline with not-a-knot ends (C2; SciPy's `CubicSpline` default). Three points
    /// give the parabola through them, two a line.
    #[default]
    Cubic,
    /// Cubic spline with natural ends (zero second derivative at both ends; C2).
    NaturalCubic,
    /// Akima's (1970) local cubic (C1, little overshoot; SciPy's `Akima1DInterpolator`).
    /// Two points give a line.
    Akima,
}

/// What the interpolant does outside the grid.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Extrapolation {
    /// Continue the end intervals' polynomials (SciPy's and OpenMDAO's `extrapolate=True`).
    #[default]
    Polynomial,
    /// Hold the end values (zero derivative outside).
    Constant,
}

/// Why a table was rejected.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum InterpError {
    /// An axis has fewer than two points.
    #[error("axis {axis} has {n} points; an interpolation axis needs at least 2")]
    TooFewPoints {
        /// Axis index.
        axis: usize,
        /// Its number of points.
        n: usize,
    },
    /// An axis is not strictly increasing or not finite.
    #[error(
        "axis {axis} is not strictly increasing and finite at index {index}; sort the grid and remove duplicates"
    )]
    NotIncreasing {
        /// Axis index.
        axis: usize,
        /// First offending index.
        index: usize,
    },
    /// The number of values does not match the grid.
    #[error(
        "the table has {got} values but the grid needs {expected} (the product of the axis lengths, row-major)"
    )]
    ShapeMismatch {
        /// Values needed.
        expected: usize,
        /// Values given.
        got: usize,
    },
    /// A value is NaN or infinite.
    #[error("table value {index} is not finite")]
    NonFinite {
        /// Index in the flat table.
        index: usize,
    },
    /// A query has the wrong number of coordinates.
    #[error("the query has {got} coordinates but the grid has {expected} axes")]
    WrongDimension {
        /// Axes of the grid.
        expected: usize,
        /// Coordinates given.
        got: usize,
    },
}

/// Check one axis: at least 2 points, strictly increasing, finite.
fn check_axis(axis: usize, x: &[f64]) -> Result<(), InterpError> {
    if x.len() < 2 {
        return Err(InterpError::TooFewPoints { axis, n: x.len() });
    }
    for (k, w) in x.windows(2).enumerate() {
        if !(w[0].is_finite() && w[1].is_finite() && w[1] > w[0]) {
            return Err(InterpError::NotIncreasing { axis, index: k + 1 });
        }
    }
    Ok(())
}

/// Check the values: right number, finite.
fn check_values(expected: usize, y: &[f64]) -> Result<(), InterpError> {
    if y.len() != expected {
        return Err(InterpError::ShapeMismatch {
            expected,
            got: y.len(),
        });
    }
    match y.iter().position(|v| !v.is_finite()) {
        Some(index) => Err(InterpError::NonFinite { index }),
        None => Ok(()),
    }
}
