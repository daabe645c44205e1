//! The n-D interpolant on a structured (tensor-product) grid.

use super::poly::{all_coeffs, eval_coeffs, eval_data};
use super::{Extrapolation, InterpError, Method, check_axis, check_values};
use dymos_model::Scalar;

/// A table on a structured grid `axes[0] x axes[1] x ...`, values row-major (the last axis
/// varies fastest), interpolated one axis at a time (tensor product, as OpenMDAO's
/// `MetaModelStructuredComp` does): along the last axis from precomputed real coefficients,
/// then along each earlier axis through the (dual-valued) intermediate values.
///
/// ```
/// use dymos_components::interp::{GridInterp, Method};
/// // f(x, y) = 1 + 2x + 3y + 4xy is bilinear, so linear interpolation is exact
/// let (xs, ys) = (vec![0.0, 1.0, 3.0], vec![-1.0, 2.0]);
/// let vals: Vec<f64> = xs.iter().flat_map(|&x| ys.iter().map(move |&y| 1.0 + 2.0 * x + 3.0 * y + 4.0 * x * y)).collect();
/// let g = GridInterp::new(vec![xs, ys], &vals, Method::Linear).unwrap();
/// let v = g.eval(&[2.0_f64, 0.5]).unwrap();
/// assert!((v - (1.0 + 4.0 + 1.5 + 4.0)).abs() < 1e-12);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct GridInterp {
    axes: Vec<Vec<f64>>,
    method: Method,
    extrap: Extrapolation,
    /// Coefficients along the last axis, one set per slice (row-major over the other axes).
    last: Vec<Vec<[f64; 4]>>,
}

impl GridInterp {
    /// Interpolate `values` (row-major, `prod(len(axes))` of them) on the grid `axes` (each
    /// strictly increasing with at least 2 points) by `method`, extrapolating polynomially.
    pub fn new(axes: Vec<Vec<f64>>, values: &[f64], method: Method) -> Result<Self, InterpError> {
        if axes.is_empty() {
            return Err(InterpError::TooFewPoints { axis: 0, n: 0 });
        }
        for (k, a) in axes.iter().enumerate() {
            check_axis(k, a)?;
        }
        let total: usize = axes.iter().map(Vec::len).product();
        check_values(total, values)?;
        let xl = axes.last().expect("nonempty");
        let last = values
            .chunks(xl.len())
            .map(|slice| all_coeffs(xl, slice, method))
            .collect();
        Ok(GridInterp {
            axes,
            method,
            extrap: Extrapolation::default(),
            last,
        })
    }
    /// Set the extrapolation (on every axis).
    pub fn with_extrapolation(mut self, e: Extrapolation) -> Self {
        self.extrap = e;
        self
    }
    /// The grid axes.
    pub fn axes(&self) -> &[Vec<f64>] {
        &self.axes
    }
    /// Number of axes.
    pub fn ndim(&self) -> usize {
        self.axes.len()
    }
    /// The value at `point` (one coordinate per axis, in axis order).
    pub fn eval<D: Scalar>(&self, point: &[D]) -> Result<D, InterpError> {
        let d = self.axes.len();
        if point.len() != d {
            return Err(InterpError::WrongDimension {
                expected: d,
                got: point.len(),
            });
        }
        let xl = &self.axes[d - 1];
        let mut vals: Vec<D> = self
            .last
            .iter()
            .map(|c| eval_coeffs(xl, c, self.extrap, point[d - 1]))
            .collect();
        for k in (0..d - 1).rev() {
            let xk = &self.axes[k];
            vals = vals
                .chunks(xk.len())
                .map(|slice| eval_data(xk, slice, self.method, self.extrap, point[k]))
                .collect();
        }
        Ok(vals[0])
    }
}
