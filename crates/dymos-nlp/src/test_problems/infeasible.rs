//! A problem with no feasible point.

use super::{KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// The unit disk and a half-plane that misses it:
///
/// ```text
/// minimize   x^2 + y^2
/// subject to x^2 + y^2 <= 1
///            x + y >= 3,   x0 = (0.5, 0.5)
/// ```
///
/// The closest the disk comes to the line is `x + y = sqrt(2)`, so no point is feasible.
/// An interior-point solver ends in its restoration phase at a minimizer of the
/// infeasibility, here (1/sqrt 2, 1/sqrt 2), and reports [`crate::Status::Infeasible`]
/// (or another non-success status: every backend must end with `!status.is_success()`).
///
/// Observed: pounce and system IPOPT report `Infeasible` at that point after about 11
/// iterations. ripopt 0.8.2's restoration phase returns "success" without reducing the
/// violation (1.59), so it runs to the iteration limit ([`crate::Status::IterationLimit`],
/// 500 iterations, still at that point).
#[derive(Debug, Clone, Copy, Default)]
pub struct InfeasibleDisk;

impl Nlp for InfeasibleDisk {
    fn n_vars(&self) -> usize {
        2
    }
    fn n_cons(&self) -> usize {
        2
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.fill(f64::NEG_INFINITY);
        x_u.fill(f64::INFINITY);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.copy_from_slice(&[f64::NEG_INFINITY, 3.0]);
        g_u.copy_from_slice(&[1.0, f64::INFINITY]);
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&[0.5, 0.5]);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        Ok(x[0] * x[0] + x[1] * x[1])
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = 2.0 * x[0];
        g[1] = 2.0 * x[1];
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        g[0] = x[0] * x[0] + x[1] * x[1];
        g[1] = x[0] + x[1];
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (0, 1), (1, 0), (1, 1)]
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        v.copy_from_slice(&[2.0 * x[0], 2.0 * x[1], 1.0, 1.0]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some(vec![(0, 0), (1, 1)])
    }
    fn hessian_values(
        &mut self,
        _x: &[f64],
        s: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        let d = 2.0 * s + 2.0 * l[0];
        v.copy_from_slice(&[d, d]);
        Ok(())
    }
}

impl TestProblem for InfeasibleDisk {
    test_problem_basics!("infeasible_disk");
    fn known_solution(&self) -> Option<KnownSolution> {
        None
    }
}
