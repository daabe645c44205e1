//! The n-D interpolant on a structured (tensor-product) grid.

use super::poly::{all_coeffs, eval_coeffs, eval_data, locate};
use super::{Extrapolation, InterpError, Method, check_axis, check_values};
use dymos_model::Scalar;

/// A table on a structured grid `axes[0] x axes[1] x ...`, values row-major (the last axis
/// varies fastest), interpolated one axis at a time (tensor product, as OpenMDAO's
/// `MetaModelStructuredComp` does).
///
/// The linear and spline methods are linear in the data, so the tensor product is a
/// piecewise polynomial with `4^d` real coefficients per cell, computed once here; a query
/// is then one nested Horner evaluation in `D`, without allocation. Akima is not linear in
/// the data: it interpolates along the last axis from precomputed real coefficients, then
/// along each earlier axis through the (dual-valued) intermediate values.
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
    /// Akima: coefficients along the last axis, one set per slice (row-major over the other
    /// axes).
    last: Vec<Vec<[f64; 4]>>,
    /// Linear-in-data methods: the cell coefficients, an array of shape
    /// `(4 (n_0 - 1), ..., 4 (n_{d-1} - 1))` (interval-major, then power), row-major.
    tensor: Vec<f64>,
    /// Row-major strides of `tensor`.
    strides: Vec<usize>,
}

/// Replace axis `k` of the row-major array `a` (shape `shape`) by its interval
/// coefficients: length `n_k` becomes `4 (n_k - 1)`.
fn transform_axis(a: &[f64], shape: &mut [usize], k: usize, x: &[f64], method: Method) -> Vec<f64> {
    let n = shape[k];
    let inner: usize = shape[k + 1..].iter().product();
    let outer: usize = shape[..k].iter().product();
    let m = 4 * (n - 1);
    let mut out = vec![0.0; outer * m * inner];
    let mut fiber = vec![0.0; n];
    for o in 0..outer {
        for i in 0..inner {
            for (j, f) in fiber.iter_mut().enumerate() {
                *f = a[(o * n + j) * inner + i];
            }
            for (c, cell) in all_coeffs(x, &fiber, method).iter().enumerate() {
                for (p, v) in cell.iter().enumerate() {
                    out[(o * m + 4 * c + p) * inner + i] = *v;
                }
            }
        }
    }
    shape[k] = m;
    out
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
        let (mut last, mut tensor, mut strides) = (Vec::new(), Vec::new(), Vec::new());
        if method == Method::Akima {
            let xl = axes.last().expect("nonempty");
            last = values
                .chunks(xl.len())
                .map(|slice| all_coeffs(xl, slice, method))
                .collect();
        } else {
            let mut shape: Vec<usize> = axes.iter().map(Vec::len).collect();
            tensor = values.to_vec();
            for (k, x) in axes.iter().enumerate() {
                tensor = transform_axis(&tensor, &mut shape, k, x, method);
            }
            strides = vec![1; shape.len()];
            for k in (0..shape.len() - 1).rev() {
                strides[k] = strides[k + 1] * shape[k + 1];
            }
        }
        Ok(GridInterp {
            axes,
            method,
            extrap: Extrapolation::default(),
            last,
            tensor,
            strides,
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
        if self.method != Method::Akima {
            return Ok(self.eval_tensor(point));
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

    /// The interval and offset along axis `k` for coordinate `x` (with extrapolation).
    fn cell<D: Scalar>(&self, k: usize, x: D) -> (usize, D) {
        let xs = &self.axes[k];
        let n = xs.len();
        let xr = x.re();
        if self.extrap == Extrapolation::Constant && xr < xs[0] {
            (0, D::from(0.0))
        } else if self.extrap == Extrapolation::Constant && xr > xs[n - 1] {
            (n - 2, D::from(xs[n - 1] - xs[n - 2]))
        } else {
            let i = locate(xs, xr);
            (i, x - xs[i])
        }
    }
    /// The tensor-product piecewise polynomial at `point` (nested Horner, up to 8 axes on the
    /// stack).
    fn eval_tensor<D: Scalar>(&self, point: &[D]) -> D {
        let d = point.len();
        let mut base = 0;
        let mut dx = [D::from(0.0); 8];
        let mut dx_heap = Vec::new();
        let dxs: &mut [D] = if d <= 8 {
            &mut dx[..d]
        } else {
            dx_heap.resize(d, D::from(0.0));
            &mut dx_heap
        };
        for k in 0..d {
            let (i, h) = self.cell(k, point[k]);
            base += 4 * i * self.strides[k];
            dxs[k] = h;
        }
        self.horner_nd(0, base, dxs)
    }
    fn horner_nd<D: Scalar>(&self, k: usize, off: usize, dx: &[D]) -> D {
        if k == dx.len() {
            return D::from(self.tensor[off]);
        }
        let s = self.strides[k];
        let mut acc = self.horner_nd(k + 1, off + 3 * s, dx);
        for p in (0..3).rev() {
            acc = acc * dx[k] + self.horner_nd(k + 1, off + p * s, dx);
        }
        acc
    }
}
