//! A problem whose functions are undefined on part of the space.

use super::{KnownSolution, TestProblem, test_problem_basics};
use crate::{EvalError, Nlp};

/// Functions defined only for `x, y > 0`, started next to that edge:
///
/// ```text
/// minimize   (x + 1)^2 + (y + 1)^2          (undefined unless x, y > 0)
/// subject to ln x + ln y >= 0               (i.e. x y >= 1)
///            no bounds,   x0 = (0.05, 3)
/// ```
///
/// The unconstrained minimizer (-1, -1) lies outside the domain, so early Newton steps
/// point out of it; every evaluation there returns an [`EvalError`] and the solver must
/// cut its step back. The optimum is f* = 8 at x* = (1, 1) (by symmetry and convexity:
/// the point of the branch `x y = 1` closest to (-1, -1)), with multiplier `lambda = -4`.
///
/// [`LogDomain::failures`] counts the evaluations that were refused.
#[derive(Debug, Clone, Copy, Default)]
pub struct LogDomain {
    /// How many evaluations were outside the domain so far.
    pub failures: usize,
}

impl LogDomain {
    fn check(&mut self, x: &[f64]) -> Result<(), EvalError> {
        if x[0] > 0.0 && x[1] > 0.0 {
            Ok(())
        } else {
            self.failures += 1;
            Err(EvalError::new(format!(
                "ln undefined at ({}, {}): x and y must be positive",
                x[0], x[1]
            )))
        }
    }
}

impl Nlp for LogDomain {
    fn n_vars(&self) -> usize {
        2
    }
    fn n_cons(&self) -> usize {
        1
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.fill(f64::NEG_INFINITY);
        x_u.fill(f64::INFINITY);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l[0] = 0.0;
        g_u[0] = f64::INFINITY;
    }
    fn initial_point(&self, x0: &mut [f64]) {
        x0.copy_from_slice(&[0.05, 3.0]);
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.check(x)?;
        Ok((x[0] + 1.0).powi(2) + (x[1] + 1.0).powi(2))
    }
    fn gradient(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.check(x)?;
        g[0] = 2.0 * (x[0] + 1.0);
        g[1] = 2.0 * (x[1] + 1.0);
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.check(x)?;
        g[0] = x[0].ln() + x[1].ln();
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        vec![(0, 0), (0, 1)]
    }
    fn jacobian_values(&mut self, x: &[f64], v: &mut [f64]) -> Result<(), EvalError> {
        self.check(x)?;
        v.copy_from_slice(&[1.0 / x[0], 1.0 / x[1]]);
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        Some(vec![(0, 0), (1, 1)])
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        s: f64,
        l: &[f64],
        v: &mut [f64],
    ) -> Result<(), EvalError> {
        self.check(x)?;
        v[0] = 2.0 * s - l[0] / (x[0] * x[0]);
        v[1] = 2.0 * s - l[0] / (x[1] * x[1]);
        Ok(())
    }
}

impl TestProblem for LogDomain {
    test_problem_basics!("log_domain");
    fn known_solution(&self) -> Option<KnownSolution> {
        Some(KnownSolution {
            objective: 8.0,
            x: Some(vec![1.0, 1.0]),
            source: "analytic (closest point of x y = 1 to (-1, -1))",
        })
    }
}
