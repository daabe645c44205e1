//! Hock–Schittkowski problem 65.

use super::{HS1981, KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// HS065:
///
/// ```text
/// minimize   (x1 - x2)^2 + (x1 + x2 - 10)^2 / 9 + (x3 - 5)^2
/// subject to x1^2 + x2^2 + x3^2 <= 48
///            -4.5 <= x1, x2 <= 4.5,  -5 <= x3 <= 5,   x0 = (-5, 5, 0)
/// ```
///
/// The start lies outside the bounds (the solver must project it). Optimum (Hock &
/// Schittkowski 1981, problem 65): f* = 0.9535288567 at
/// x* = (3.650461821, 3.650461821, 4.620417051).
#[derive(Debug, Clone, Copy, Default)]
pub struct Hs065;

impl Nlp for Hs065 {
    fn n_vars(&self) -> usize {
        3
    }
    fn n_cons(&self) -> usize {
        1
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.copy_from_slice(&[-4.5, -4.5, -5.0]);
        x_u.copy_from_slice(&[4.5, 4.5, 5.0]);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l[0] = f64::NEG_INFINITY;
        g_u[0] = 48.0;
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&[-5.0, 5.0, 0.0]);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let s = x[0] + x[1] - 10.0;
        Ok((x[0] - x[1]).powi(2) + s * s / 9.0 + (x[2] - 5.0).powi(2))
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        let d = 2.0 * (x[0] - x[1]);
        let s = 2.0 * (x[0] + x[1] - 10.0) / 9.0;
        g[0] = d + s;
        g[1] = -d + s;
        g[2] = 2.0 * (x[2] - 5.0);
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x.iter().map(|v| v * v).sum();
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (0, 1), (0, 2)]
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[2.0 * x[0], 2.0 * x[1], 2.0 * x[2]]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some(vec![(0, 0), (1, 0), (1, 1), (2, 2)])
    }
    fn hessian_values(
        &mut self,
        _x: &[f64],
        s: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        let c = 2.0 * l[0];
        v.copy_from_slice(&[
            s * (2.0 + 2.0 / 9.0) + c,
            s * (-2.0 + 2.0 / 9.0),
            s * (2.0 + 2.0 / 9.0) + c,
            s * 2.0 + c,
        ]);
        Ok(())
    }
}

impl TestProblem for Hs065 {
    test_problem_basics!("hs065");
    fn known_solution(&self) -> Option<KnownSolution> {
        Some(KnownSolution {
            objective: 0.953_528_856_7,
            x: Some(vec![3.650_461_821, 3.650_461_821, 4.620_417_051]),
            source: HS1981,
        })
    }
}
