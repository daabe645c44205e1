//! Hock–Schittkowski problem 71.

use super::{HS1981, KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// HS071, the IPOPT tutorial problem:
///
/// ```text
/// minimize   x1 x4 (x1 + x2 + x3) + x3
/// subject to x1 x2 x3 x4 >= 25
///            x1^2 + x2^2 + x3^2 + x4^2 = 40
///            1 <= xi <= 5,   x0 = (1, 5, 5, 1)
/// ```
///
/// Optimum (Hock & Schittkowski 1981, problem 71): f* = 17.0140173 at
/// x* = (1, 4.7429994, 3.8211503, 1.3794082); IPOPT's multipliers are
/// lambda = (-0.55229366, 0.16146856), z_l = (1.0878745, 0, 0, 0).
#[derive(Debug, Clone, Copy, Default)]
pub struct Hs071;

impl Hs071 {
    /// The published optimal point.
    pub const X_STAR: [f64; 4] = [1.0, 4.742_999_4, 3.821_150_3, 1.379_408_2];
    /// The published optimal objective.
    pub const F_STAR: f64 = 17.014_017_3;
    /// IPOPT's constraint multipliers at the optimum (Lagrangian `f + lambda^T g`).
    pub const LAMBDA_STAR: [f64; 2] = [-0.552_293_66, 0.161_468_56];
}

impl Nlp for Hs071 {
    fn n_vars(&self) -> usize {
        4
    }
    fn n_cons(&self) -> usize {
        2
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.fill(1.0);
        x_u.fill(5.0);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.copy_from_slice(&[25.0, 40.0]);
        g_u.copy_from_slice(&[f64::INFINITY, 40.0]);
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&[1.0, 5.0, 5.0, 1.0]);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2])
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[3] * (2.0 * x[0] + x[1] + x[2]);
        g[1] = x[0] * x[3];
        g[2] = x[0] * x[3] + 1.0;
        g[3] = x[0] * (x[0] + x[1] + x[2]);
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0] * x[1] * x[2] * x[3];
        g[1] = x.iter().map(|v| v * v).sum();
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        (0..2).flat_map(|r| (0..4).map(move |c| (r, c))).collect()
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[
            x[1] * x[2] * x[3],
            x[0] * x[2] * x[3],
            x[0] * x[1] * x[3],
            x[0] * x[1] * x[2],
            2.0 * x[0],
            2.0 * x[1],
            2.0 * x[2],
            2.0 * x[3],
        ]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some((0..4).flat_map(|r| (0..=r).map(move |c| (r, c))).collect())
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        s: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        v.copy_from_slice(&[
            s * 2.0 * x[3] + l[1] * 2.0,                         // (0,0)
            s * x[3] + l[0] * x[2] * x[3],                       // (1,0)
            l[1] * 2.0,                                          // (1,1)
            s * x[3] + l[0] * x[1] * x[3],                       // (2,0)
            l[0] * x[0] * x[3],                                  // (2,1)
            l[1] * 2.0,                                          // (2,2)
            s * (2.0 * x[0] + x[1] + x[2]) + l[0] * x[1] * x[2], // (3,0)
            s * x[0] + l[0] * x[0] * x[2],                       // (3,1)
            s * x[0] + l[0] * x[0] * x[1],                       // (3,2)
            l[1] * 2.0,                                          // (3,3)
        ]);
        Ok(())
    }
}

impl TestProblem for Hs071 {
    test_problem_basics!("hs071");
    fn known_solution(&self) -> Option<KnownSolution> {
        Some(KnownSolution {
            objective: Self::F_STAR,
            x: Some(Self::X_STAR.to_vec()),
            source: HS1981,
        })
    }
}
