//! Piecewise cubics through data on one axis, generic over the scalar of the data.
//!
//! Every method is a piecewise cubic Hermite polynomial: on interval `i`,
//! `p(x) = c0 + c1 dx + c2 dx^2 + c3 dx^3` with `dx = x - x_i`; the methods differ only in the
//! slopes at the knots. The data may be dual numbers (the n-D interpolant interpolates values
//! that already carry derivatives), so everything here is written for `D: Scalar`.

use super::{Extrapolation, Method};
use dymos_model::Scalar;

/// The interval of `xs` (increasing, at least 2 points) that holds `x`, clamped to the end
/// intervals so that points outside the grid use the end polynomials.
pub(crate) fn locate(xs: &[f64], x: f64) -> usize {
    let n = xs.len();
    // first knot strictly greater than x, minus one
    let k = xs.partition_point(|&v| v <= x);
    k.saturating_sub(1).min(n - 2)
}

/// Horner evaluation of one interval's cubic.
pub(crate) fn horner<D: Scalar>(c: &[D; 4], dx: D) -> D {
    ((c[3] * dx + c[2]) * dx + c[1]) * dx + c[0]
}

/// The cubic Hermite coefficients of interval `i` from the end values and slopes.
fn hermite<D: Scalar>(y0: D, y1: D, s0: D, s1: D, h: f64) -> [D; 4] {
    let delta = (y1 - y0) / h;
    [
        y0,
        s0,
        (delta * 3.0 - s0 * 2.0 - s1) / h,
        (s0 + s1 - delta * 2.0) / (h * h),
    ]
}

/// Knot slopes of a cubic spline (not-a-knot or natural ends), by the Thomas algorithm.
/// Needs at least 3 points (`n = 3` with not-a-knot gives the parabola through them).
fn spline_slopes<D: Scalar>(x: &[f64], y: &[D], natural: bool) -> Vec<D> {
    let n = x.len();
    let h: Vec<f64> = (0..n - 1).map(|i| x[i + 1] - x[i]).collect();
    let d: Vec<D> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    if n == 3 && !natural {
        // the parabola through the three points
        let c = (d[1] - d[0]) / (x[2] - x[0]);
        return vec![d[0] - c * h[0], d[0] + c * h[0], d[1] + c * h[1]];
    }
    // tridiagonal rows: sub[i] s_{i-1} + dia[i] s_i + sup[i] s_{i+1} = rhs[i]
    let mut sub = vec![0.0; n];
    let mut dia = vec![0.0; n];
    let mut sup = vec![0.0; n];
    let mut rhs = vec![D::from(0.0); n];
    for i in 1..n - 1 {
        sub[i] = h[i];
        dia[i] = 2.0 * (h[i - 1] + h[i]);
        sup[i] = h[i - 1];
        rhs[i] = (d[i - 1] * h[i] + d[i] * h[i - 1]) * 3.0;
    }
    if natural {
        dia[0] = 2.0;
        sup[0] = 1.0;
        rhs[0] = d[0] * 3.0;
        sub[n - 1] = 1.0;
        dia[n - 1] = 2.0;
        rhs[n - 1] = d[n - 2] * 3.0;
    } else {
        let w = x[2] - x[0];
        dia[0] = h[1];
        sup[0] = w;
        rhs[0] = (d[0] * ((h[0] + 2.0 * w) * h[1]) + d[1] * (h[0] * h[0])) / w;
        let w = x[n - 1] - x[n - 3];
        sub[n - 1] = w;
        dia[n - 1] = h[n - 3];
        rhs[n - 1] =
            (d[n - 3] * (h[n - 2] * h[n - 2]) + d[n - 2] * ((2.0 * w + h[n - 2]) * h[n - 3])) / w;
    }
    // forward elimination
    for i in 1..n {
        let f = sub[i] / dia[i - 1];
        dia[i] -= f * sup[i - 1];
        let r = rhs[i - 1] * f;
        rhs[i] -= r;
    }
    let mut s = vec![D::from(0.0); n];
    s[n - 1] = rhs[n - 1] / dia[n - 1];
    for i in (0..n - 1).rev() {
        s[i] = (rhs[i] - s[i + 1] * sup[i]) / dia[i];
    }
    s
}

/// Akima's (1970) knot slope at knot `i`, with the extended end slopes
/// `m[-1] = 2 m[0] - m[1]`, `m[-2] = 3 m[0] - 2 m[1]` (and likewise at the far end).
fn akima_slope<D: Scalar>(x: &[f64], y: &[D], i: usize) -> D {
    let n = x.len();
    let seg = |k: usize| (y[k + 1] - y[k]) / (x[k + 1] - x[k]);
    // slope of (extended) segment k, k in -2..=n
    let m = |k: isize| -> D {
        let last = n as isize - 2;
        if k < 0 {
            let (m0, m1) = (seg(0), seg(1));
            if k == -1 {
                m0 * 2.0 - m1
            } else {
                m0 * 3.0 - m1 * 2.0
            }
        } else if k > last {
            let (ma, mb) = (seg(n - 2), seg(n - 3));
            if k == last + 1 {
                ma * 2.0 - mb
            } else {
                ma * 3.0 - mb * 2.0
            }
        } else {
            seg(k as usize)
        }
    };
    let i = i as isize;
    let (m2, m1, m0, p1) = (m(i - 2), m(i - 1), m(i), m(i + 1));
    let w1 = (p1 - m0).abs();
    let w2 = (m1 - m2).abs();
    let den = w1 + w2;
    if den.re() <= 1e-300 {
        (m1 + m0) * 0.5
    } else {
        (m1 * w1 + m0 * w2) / den
    }
}

/// The coefficients of interval `i` of the interpolant of `(x, y)` by `method` (the
/// splines solve for every slope; the local methods use only neighbouring data).
pub(crate) fn interval_coeffs<D: Scalar>(x: &[f64], y: &[D], method: Method, i: usize) -> [D; 4] {
    let n = x.len();
    let h = x[i + 1] - x[i];
    let linear = || {
        let z = D::from(0.0);
        [y[i], (y[i + 1] - y[i]) / h, z, z]
    };
    match method {
        Method::Linear => linear(),
        Method::Akima if n >= 3 => {
            let (s0, s1) = (akima_slope(x, y, i), akima_slope(x, y, i + 1));
            hermite(y[i], y[i + 1], s0, s1, h)
        }
        Method::Cubic | Method::NaturalCubic if n >= 3 => {
            let s = spline_slopes(x, y, method == Method::NaturalCubic);
            hermite(y[i], y[i + 1], s[i], s[i + 1], h)
        }
        _ => linear(),
    }
}

/// Every interval's coefficients (one spline solve for the splines).
pub(crate) fn all_coeffs<D: Scalar>(x: &[f64], y: &[D], method: Method) -> Vec<[D; 4]> {
    let n = x.len();
    match method {
        Method::Cubic | Method::NaturalCubic if n >= 3 => {
            let s = spline_slopes(x, y, method == Method::NaturalCubic);
            (0..n - 1)
                .map(|i| hermite(y[i], y[i + 1], s[i], s[i + 1], x[i + 1] - x[i]))
                .collect()
        }
        _ => (0..n - 1)
            .map(|i| interval_coeffs(x, y, method, i))
            .collect(),
    }
}

/// Evaluate at `xq` from precomputed (real) coefficients, with extrapolation.
pub(crate) fn eval_coeffs<D: Scalar>(
    x: &[f64],
    coeffs: &[[f64; 4]],
    extrap: Extrapolation,
    xq: D,
) -> D {
    let n = x.len();
    let xr = xq.re();
    let (i, dx) = if extrap == Extrapolation::Constant && xr < x[0] {
        (0, D::from(0.0))
    } else if extrap == Extrapolation::Constant && xr > x[n - 1] {
        (n - 2, D::from(x[n - 1] - x[n - 2]))
    } else {
        let i = locate(x, xr);
        (i, xq - x[i])
    };
    let c = coeffs[i].map(D::from);
    horner(&c, dx)
}

/// Evaluate the interpolant of `(x, y)` at `xq` directly from the data (computing only the
/// interval needed for the local methods).
pub(crate) fn eval_data<D: Scalar>(
    x: &[f64],
    y: &[D],
    method: Method,
    extrap: Extrapolation,
    xq: D,
) -> D {
    let n = x.len();
    let xr = xq.re();
    let (i, dx) = if extrap == Extrapolation::Constant && xr < x[0] {
        (0, D::from(0.0))
    } else if extrap == Extrapolation::Constant && xr > x[n - 1] {
        (n - 2, D::from(x[n - 1] - x[n - 2]))
    } else {
        let i = locate(x, xr);
        (i, xq - x[i])
    };
    horner(&interval_coeffs(x, y, method, i), dx)
}
