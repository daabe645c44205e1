//! The 1-D interpolant.

use super::poly::{all_coeffs, eval_coeffs};
use super::{Extrapolation, InterpError, Method, check_axis, check_values};
use dymos_model::Scalar;

/// A 1-D table `y(x)` interpolated by a piecewise cubic, evaluated for any scalar type.
///
/// ```
/// use dymos_components::interp::{Interp1d, Method};
/// let f = Interp1d::new(&[0.0, 1.0, 2.0, 3.0], &[0.0, 1.0, 8.0, 27.0], Method::Cubic).unwrap();
/// assert!((f.eval(1.5_f64) - 3.375).abs() < 1e-12); // not-a-knot is exact on cubics
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Interp1d {
    x: Vec<f64>,
    coeffs: Vec<[f64; 4]>,
    method: Method,
    extrap: Extrapolation,
}

impl Interp1d {
    /// Interpolate `y` on the strictly increasing `x` (at least 2 points) by `method`, with
    /// polynomial extrapolation.
    pub fn new(x: &[f64], y: &[f64], method: Method) -> Result<Self, InterpError> {
        check_axis(0, x)?;
        check_values(x.len(), y)?;
        Ok(Interp1d {
            x: x.to_vec(),
            coeffs: all_coeffs(x, y, method),
            method,
            extrap: Extrapolation::default(),
        })
    }
    /// Set the extrapolation.
    pub fn with_extrapolation(mut self, e: Extrapolation) -> Self {
        self.extrap = e;
        self
    }
    /// The method.
    pub fn method(&self) -> Method {
        self.method
    }
    /// The grid.
    pub fn x(&self) -> &[f64] {
        &self.x
    }
    /// The value at `x` (dual numbers carry the derivatives).
    pub fn eval<D: Scalar>(&self, x: D) -> D {
        eval_coeffs(&self.x, &self.coeffs, self.extrap, x)
    }
}
