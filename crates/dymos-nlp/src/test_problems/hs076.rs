//! Hock–Schittkowski problem 76.

use super::{HS1981, KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// HS076, a convex QP with linear inequalities:
///
/// ```text
/// minimize   x1^2 + x2^2/2 + x3^2 + x4^2/2 - x1 x3 + x3 x4 - x1 - 3 x2 + x3 - x4
/// subject to x1 + 2 x2 + x3 + x4 <= 5
///            3 x1 + x2 + 2 x3 - x4 <= 4
///            x2 + 4 x3 >= 1.5
///            x >= 0,   x0 = (0.5, 0.5, 0.5, 0.5)
/// ```
///
/// Optimum (Hock & Schittkowski 1981, problem 76): f* = -4.681818181 (= -103/22) at
/// x* = (0.2727273, 2.090909, -0.26e-10, 0.5454545), i.e. (3/11, 23/11, 0, 6/11); the
/// bound `x3 >= 0` is active with multiplier 19/11.
#[derive(Debug, Clone, Copy, Default)]
pub struct Hs076;

impl Nlp for Hs076 {
    fn n_vars(&self) -> usize {
        4
    }
    fn n_cons(&self) -> usize {
        3
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.fill(0.0);
        x_u.fill(f64::INFINITY);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.copy_from_slice(&[f64::NEG_INFINITY, f64::NEG_INFINITY, 1.5]);
        g_u.copy_from_slice(&[5.0, 4.0, f64::INFINITY]);
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.fill(0.5);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        let [a, b, c, d] = [x[0], x[1], x[2], x[3]];
        Ok(a * a + 0.5 * b * b + c * c + 0.5 * d * d - a * c + c * d - a - 3.0 * b + c - d)
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = 2.0 * x[0] - x[2] - 1.0;
        g[1] = x[1] - 3.0;
        g[2] = 2.0 * x[2] - x[0] + x[3] + 1.0;
        g[3] = x[3] + x[2] - 1.0;
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0] + 2.0 * x[1] + x[2] + x[3];
        g[1] = 3.0 * x[0] + x[1] + 2.0 * x[2] - x[3];
        g[2] = x[1] + 4.0 * x[2];
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![
            (0, 0),
            (0, 1),
            (0, 2),
            (0, 3),
            (1, 0),
            (1, 1),
            (1, 2),
            (1, 3),
            (2, 1),
            (2, 2),
        ]
    }
    fn jacobian_values(&mut self, _x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[1.0, 2.0, 1.0, 1.0, 3.0, 1.0, 2.0, -1.0, 1.0, 4.0]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some(vec![(0, 0), (1, 1), (2, 0), (2, 2), (3, 2), (3, 3)])
    }
    fn hessian_values(
        &mut self,
        _x: &[f64],
        s: f64,
        _l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        v.copy_from_slice(&[2.0 * s, s, -s, 2.0 * s, s, s]);
        Ok(())
    }
}

impl TestProblem for Hs076 {
    test_problem_basics!("hs076");
    fn known_solution(&self) -> Option<KnownSolution> {
        Some(KnownSolution {
            objective: -103.0 / 22.0,
            x: Some(vec![3.0 / 11.0, 23.0 / 11.0, 0.0, 6.0 / 11.0]),
            source: HS1981,
        })
    }
}
