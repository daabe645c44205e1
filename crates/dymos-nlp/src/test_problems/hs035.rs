//! Hock–Schittkowski problem 35 (Beale's problem).

use super::{HS1981, KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// HS035, a convex QP:
///
/// ```text
/// minimize   9 - 8 x1 - 6 x2 - 4 x3 + 2 x1^2 + 2 x2^2 + x3^2 + 2 x1 x2 + 2 x1 x3
/// subject to x1 + x2 + 2 x3 <= 3
///            x >= 0,   x0 = (0.5, 0.5, 0.5)
/// ```
///
/// Optimum (Hock & Schittkowski 1981, problem 35): f* = 1/9 = 0.1111111 at
/// x* = (4/3, 7/9, 4/9).
#[derive(Debug, Clone, Copy, Default)]
pub struct Hs035;

impl Nlp for Hs035 {
    fn n_vars(&self) -> usize {
        3
    }
    fn n_cons(&self) -> usize {
        1
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.fill(0.0);
        x_u.fill(f64::INFINITY);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l[0] = f64::NEG_INFINITY;
        g_u[0] = 3.0;
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.fill(0.5);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let [a, b, c] = [x[0], x[1], x[2]];
        Ok(9.0 - 8.0 * a - 6.0 * b - 4.0 * c
            + 2.0 * a * a
            + 2.0 * b * b
            + c * c
            + 2.0 * a * b
            + 2.0 * a * c)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = -8.0 + 4.0 * x[0] + 2.0 * x[1] + 2.0 * x[2];
        g[1] = -6.0 + 4.0 * x[1] + 2.0 * x[0];
        g[2] = -4.0 + 2.0 * x[2] + 2.0 * x[0];
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0] + x[1] + 2.0 * x[2];
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (0, 1), (0, 2)]
    }
    fn jacobian_values(&mut self, _x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[1.0, 1.0, 2.0]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some(vec![(0, 0), (1, 0), (1, 1), (2, 0), (2, 2)])
    }
    fn hessian_values(
        &mut self,
        _x: &[f64],
        s: f64,
        _l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        v.copy_from_slice(&[4.0 * s, 2.0 * s, 4.0 * s, 2.0 * s, 2.0 * s]);
        Ok(())
    }
}

impl TestProblem for Hs035 {
    test_problem_basics!("hs035");
    fn known_solution(&self) -> Option<KnownSolution> {
        Some(KnownSolution {
            objective: 1.0 / 9.0,
            x: Some(vec![4.0 / 3.0, 7.0 / 9.0, 4.0 / 9.0]),
            source: HS1981,
        })
    }
}
