//! The brachistochrone by trapezoidal collocation: a banded, scalable NLP.

use super::{KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// Standard gravity used by the dymos brachistochrone example, m/s^2.
const G: f64 = 9.80665;

/// The minimum-time brachistochrone transcribed with trapezoidal collocation on `N`
/// equal segments: the structure of a dymos phase's defect constraints.
///
/// ```text
/// states x, y, v, control theta at nodes 0..=N, final time tf
/// minimize   tf
/// subject to s_{k+1} - s_k - tf/(2N) (f_s(k) + f_s(k+1)) = 0    for s in x, y, v, k < N
///            xdot = v sin(theta), ydot = -v cos(theta), vdot = g cos(theta)
///            x_0 = 0, y_0 = 10, v_0 = 0, x_N = 10, y_N = 5
///            0.01 deg <= theta <= 179.9 deg,  0.5 <= tf <= 10
/// ```
///
/// Variables are ordered node by node, `(x_k, y_k, v_k, theta_k)` at `4k..4k+4`, with `tf`
/// last, so the Jacobian (19 N nonzeros) and the Hessian (4 (N+1) lower-triangle
/// nonzeros) are banded apart from the `tf` column / row. `n = 4(N+1) + 1`, `m = 3N`.
/// Boundary values are fixed through equal bounds. The start is the dymos example's
/// linear guess (theta from 5 to 100.5 deg, tf = 2).
///
/// The continuous optimum is tf* = 1.8016 s ([`Brachistochrone::REFERENCE_TF`], the
/// dymos documentation's value); the trapezoidal optimum approaches it as O(1/N^2), so
/// [`TestProblem::known_solution`] is `None`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Brachistochrone {
    /// Number of collocation segments `N` (at least 1).
    pub n_segments: usize,
}

impl Brachistochrone {
    /// The continuous problem's minimum time, s (dymos documentation, brachistochrone).
    pub const REFERENCE_TF: f64 = 1.8016;

    /// A transcription with `n_segments` segments (at least 1).
    pub fn new(n_segments: usize) -> Self {
        Brachistochrone {
            n_segments: n_segments.max(1),
        }
    }

    /// The transcription with the number of variables closest to `n_vars`
    /// (`n = 4(N+1) + 1`): `with_vars(1000)` has 1001 variables, `with_vars(100_000)`
    /// has 100001.
    pub fn with_vars(n_vars: usize) -> Self {
        let n = n_vars.saturating_sub(5) as f64 / 4.0;
        Self::new(n.round() as usize)
    }

    fn idx(k: usize, s: usize) -> usize {
        4 * k + s
    }

    fn tf_index(&self) -> usize {
        4 * (self.n_segments + 1)
    }
}

impl Default for Brachistochrone {
    /// 100 segments (405 variables).
    fn default() -> Self {
        Self::new(100)
    }
}

impl Nlp for Brachistochrone {
    fn n_vars(&self) -> usize {
        4 * (self.n_segments + 1) + 1
    }

    fn n_cons(&self) -> usize {
        3 * self.n_segments
    }

    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        let n = self.n_segments;
        x_l.fill(f64::NEG_INFINITY);
        x_u.fill(f64::INFINITY);
        for k in 0..=n {
            x_l[Self::idx(k, 3)] = 0.01f64.to_radians();
            x_u[Self::idx(k, 3)] = 179.9f64.to_radians();
        }
        for (i, v) in [
            (Self::idx(0, 0), 0.0),
            (Self::idx(0, 1), 10.0),
            (Self::idx(0, 2), 0.0),
        ] {
            x_l[i] = v;
            x_u[i] = v;
        }
        for (i, v) in [(Self::idx(n, 0), 10.0), (Self::idx(n, 1), 5.0)] {
            x_l[i] = v;
            x_u[i] = v;
        }
        x_l[self.tf_index()] = 0.5;
        x_u[self.tf_index()] = 10.0;
    }

    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.fill(0.0);
        g_u.fill(0.0);
    }

    fn initial_point(&self, x0: &mut [f64]) {
        let n = self.n_segments;
        for k in 0..=n {
            let t = k as f64 / n as f64;
            x0[Self::idx(k, 0)] = 10.0 * t;
            x0[Self::idx(k, 1)] = 10.0 - 5.0 * t;
            x0[Self::idx(k, 2)] = 9.9 * t;
            x0[Self::idx(k, 3)] = (5.0 + 95.5 * t).to_radians();
        }
        x0[self.tf_index()] = 2.0;
    }

    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(x[self.tf_index()])
    }

    fn gradient(&mut self, _x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        grad.fill(0.0);
        grad[self.tf_index()] = 1.0;
        Ok(())
    }

    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let n = self.n_segments;
        let h2 = x[self.tf_index()] / (2.0 * n as f64);
        let f = |k: usize| {
            let (v, th) = (x[Self::idx(k, 2)], x[Self::idx(k, 3)]);
            let (s, c) = th.sin_cos();
            [v * s, -v * c, G * c]
        };
        let mut fk = f(0);
        for k in 0..n {
            let fk1 = f(k + 1);
            for s in 0..3 {
                g[3 * k + s] = x[Self::idx(k + 1, s)] - x[Self::idx(k, s)] - h2 * (fk[s] + fk1[s]);
            }
            fk = fk1;
        }
        Ok(())
    }

    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        let n = self.n_segments;
        let tf = self.tf_index();
        let mut s = Vec::with_capacity(19 * n);
        for k in 0..n {
            let (a, b) = (k, k + 1);
            for st in 0..2 {
                let r = 3 * k + st;
                s.extend_from_slice(&[
                    (r, Self::idx(a, st)),
                    (r, Self::idx(b, st)),
                    (r, Self::idx(a, 2)),
                    (r, Self::idx(a, 3)),
                    (r, Self::idx(b, 2)),
                    (r, Self::idx(b, 3)),
                    (r, tf),
                ]);
            }
            let r = 3 * k + 2;
            s.extend_from_slice(&[
                (r, Self::idx(a, 2)),
                (r, Self::idx(b, 2)),
                (r, Self::idx(a, 3)),
                (r, Self::idx(b, 3)),
                (r, tf),
            ]);
        }
        s
    }

    fn jacobian_values(&mut self, x: &[f64], vals: &mut [f64]) -> Result<(), EvalError> {
        let n = self.n_segments;
        let inv = 1.0 / (2.0 * n as f64);
        let h2 = x[self.tf_index()] * inv;
        let node = |k: usize| {
            let (v, th) = (x[Self::idx(k, 2)], x[Self::idx(k, 3)]);
            let (s, c) = th.sin_cos();
            (v, s, c)
        };
        let mut i = 0;
        for k in 0..n {
            let (va, sa, ca) = node(k);
            let (vb, sb, cb) = node(k + 1);
            let row_x = [
                -1.0,
                1.0,
                -h2 * sa,
                -h2 * va * ca,
                -h2 * sb,
                -h2 * vb * cb,
                -inv * (va * sa + vb * sb),
            ];
            let row_y = [
                -1.0,
                1.0,
                h2 * ca,
                -h2 * va * sa,
                h2 * cb,
                -h2 * vb * sb,
                inv * (va * ca + vb * cb),
            ];
            let row_v = [-1.0, 1.0, h2 * G * sa, h2 * G * sb, -inv * G * (ca + cb)];
            vals[i..i + 7].copy_from_slice(&row_x);
            vals[i + 7..i + 14].copy_from_slice(&row_y);
            vals[i + 14..i + 19].copy_from_slice(&row_v);
            i += 19;
        }
        Ok(())
    }

    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        let tf = self.tf_index();
        let mut s = Vec::with_capacity(4 * (self.n_segments + 1));
        for k in 0..=self.n_segments {
            let (v, th) = (Self::idx(k, 2), Self::idx(k, 3));
            s.extend_from_slice(&[(th, v), (th, th), (tf, v), (tf, th)]);
        }
        Some(s)
    }

    fn hessian_values(
        &mut self,
        x: &[f64],
        _obj_factor: f64,
        lambda: &[f64],
        vals: &mut [f64],
    ) -> Result<(), EvalError> {
        // The objective tf is linear; only the defects -tf/(2N) * sum_j w_j . f(v_j, theta_j)
        // contribute, with w_j the sum of the multipliers of the segments touching node j.
        let n = self.n_segments;
        let inv = 1.0 / (2.0 * n as f64);
        let h2 = x[self.tf_index()] * inv;
        for k in 0..=n {
            let mut w = [0.0; 3];
            for seg in [k.checked_sub(1), (k < n).then_some(k)]
                .into_iter()
                .flatten()
            {
                for (s, ws) in w.iter_mut().enumerate() {
                    *ws += lambda[3 * seg + s];
                }
            }
            let (v, th) = (x[Self::idx(k, 2)], x[Self::idx(k, 3)]);
            let (s, c) = th.sin_cos();
            let a = w[0] * s - w[1] * c; // d/dv of w . f
            let b = w[0] * v * c + w[1] * v * s - w[2] * G * s; // d/dtheta
            let cvt = w[0] * c + w[1] * s; // d2/dv dtheta
            let e = -w[0] * v * s + w[1] * v * c - w[2] * G * c; // d2/dtheta2
            vals[4 * k..4 * k + 4].copy_from_slice(&[-h2 * cvt, -h2 * e, -inv * a, -inv * b]);
        }
        Ok(())
    }
}

impl TestProblem for Brachistochrone {
    test_problem_basics!("brachistochrone");
    fn known_solution(&self) -> Option<KnownSolution> {
        None
    }
}
