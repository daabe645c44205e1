//! Hock–Schittkowski problem 40.

use super::{HS1981, KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// HS040, equality constraints only:
///
/// ```text
/// minimize   -x1 x2 x3 x4
/// subject to x1^3 + x2^2 = 1
///            x1^2 x4 - x3 = 0
///            x4^2 - x2 = 0,   x0 = (0.8, 0.8, 0.8, 0.8), no bounds
/// ```
///
/// Optimum (Hock & Schittkowski 1981, problem 40): f* = -0.25 at
/// x* = (2^(-1/3), 2^(-1/2), 2^(-11/12), 2^(-1/4)) = (0.793700526, 0.707106781,
/// 0.529731547, 0.840896415).
#[derive(Debug, Clone, Copy, Default)]
pub struct Hs040;

impl Nlp for Hs040 {
    fn n_vars(&self) -> usize {
        4
    }
    fn n_cons(&self) -> usize {
        3
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.fill(f64::NEG_INFINITY);
        x_u.fill(f64::INFINITY);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.copy_from_slice(&[1.0, 0.0, 0.0]);
        g_u.copy_from_slice(&[1.0, 0.0, 0.0]);
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.fill(0.8);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(-x[0] * x[1] * x[2] * x[3])
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = -x[1] * x[2] * x[3];
        g[1] = -x[0] * x[2] * x[3];
        g[2] = -x[0] * x[1] * x[3];
        g[3] = -x[0] * x[1] * x[2];
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0].powi(3) + x[1] * x[1];
        g[1] = x[0] * x[0] * x[3] - x[2];
        g[2] = x[3] * x[3] - x[1];
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (0, 1), (1, 0), (1, 2), (1, 3), (2, 1), (2, 3)]
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[
            3.0 * x[0] * x[0],
            2.0 * x[1],
            2.0 * x[0] * x[3],
            -1.0,
            x[0] * x[0],
            -1.0,
            2.0 * x[3],
        ]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some(vec![
            (0, 0),
            (1, 0),
            (1, 1),
            (2, 0),
            (2, 1),
            (3, 0),
            (3, 1),
            (3, 2),
            (3, 3),
        ])
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        s: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        v.copy_from_slice(&[
            l[0] * 6.0 * x[0] + l[1] * 2.0 * x[3], // (0,0)
            -s * x[2] * x[3],                      // (1,0)
            l[0] * 2.0,                            // (1,1)
            -s * x[1] * x[3],                      // (2,0)
            -s * x[0] * x[3],                      // (2,1)
            -s * x[1] * x[2] + l[1] * 2.0 * x[0],  // (3,0)
            -s * x[0] * x[2],                      // (3,1)
            -s * x[0] * x[1],                      // (3,2)
            l[2] * 2.0,                            // (3,3)
        ]);
        Ok(())
    }
}

impl TestProblem for Hs040 {
    test_problem_basics!("hs040");
    fn known_solution(&self) -> Option<KnownSolution> {
        Some(KnownSolution {
            objective: -0.25,
            x: Some(vec![
                2f64.powf(-1.0 / 3.0),
                2f64.powf(-0.5),
                2f64.powf(-11.0 / 12.0),
                2f64.powf(-0.25),
            ]),
            source: HS1981,
        })
    }
}
