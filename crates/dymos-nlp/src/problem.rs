//! The backend-neutral NLP: what a solver needs to know about a problem.

use crate::EvalError;

/// A sparse nonlinear program
///
/// ```text
/// minimize f(x)  subject to  g_l <= g(x) <= g_u,  x_l <= x <= x_u
/// ```
///
/// Structures (Jacobian and Hessian sparsity) are asked for once; values are asked for
/// at every iterate. Evaluations return [`EvalError`] instead of panicking; a solver
/// treats such a point as an evaluation failure (it may backtrack, or stop with
/// [`crate::Status::EvaluationError`]).
///
/// Bounds use `f64::INFINITY` / `f64::NEG_INFINITY` for "no bound"; an equality
/// constraint has `g_l == g_u`.
pub trait Nlp {
    /// Number of variables `n`.
    fn n_vars(&self) -> usize;
    /// Number of constraints `m`.
    fn n_cons(&self) -> usize;
    /// Variable bounds `x_l`, `x_u` (each of length `n`).
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]);
    /// Constraint bounds `g_l`, `g_u` (each of length `m`).
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]);
    /// The starting point (length `n`).
    fn initial_point(&self, x0: &mut [f64]);
    /// The objective `f(x)`.
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError>;
    /// The gradient of the objective (length `n`).
    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError>;
    /// The constraints `g(x)` (length `m`).
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError>;
    /// The sparsity of the constraint Jacobian as `(row, col)` pairs, asked for once.
    fn jacobian_structure(&self) -> Vec<(usize, usize)>;
    /// The Jacobian values in the order of [`Nlp::jacobian_structure`].
    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError>;
    /// The sparsity of the lower triangle (`row >= col`) of the Hessian of the Lagrangian
    /// `sigma * f(x) + lambda^T g(x)`, or `None` when the problem cannot give exact
    /// second derivatives (the solver then uses a limited-memory quasi-Newton approximation).
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        None
    }
    /// The Hessian-of-the-Lagrangian values in the order of [`Nlp::hessian_structure`].
    fn hessian_values(
        &mut self,
        _x: &[f64],
        _obj_factor: f64,
        _lambda: &[f64],
        _values: &mut [f64],
    ) -> Result<(), EvalError> {
        Err(EvalError::new("this problem provides no exact Hessian"))
    }
    /// Called once per solver iteration with its statistics; return `false` to stop the
    /// solve (the solution then has [`crate::Status::UserStop`]).
    fn intermediate(&mut self, _stats: &crate::IterationStats) -> bool {
        true
    }
}
