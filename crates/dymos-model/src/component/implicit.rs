//! Implicit components: residuals R(inputs, outputs) = 0.

use super::{ComponentSetup, Partials, Vals, ValsMut};
use dymos_nlp::EvalError;

/// A component whose outputs are defined implicitly by residual equations, converged by a
/// nonlinear solver (Newton) on an enclosing group, or by its own `solve_nonlinear`.
///
/// Partials are declared `of` an output name (meaning its residual) `wrt` inputs and outputs.
pub trait ImplicitComponent: Send {
    /// Declare inputs, outputs (one residual per output scalar) and partials.
    fn setup(&mut self, s: &mut ComponentSetup);
    /// Evaluate the residuals.
    fn apply_nonlinear(
        &mut self,
        inputs: &Vals,
        outputs: &Vals,
        residuals: &mut ValsMut,
    ) -> Result<(), EvalError>;
    /// Compute the declared partials of the residuals.
    fn linearize(
        &mut self,
        _inputs: &Vals,
        _outputs: &Vals,
        _partials: &mut Partials,
    ) -> Result<(), EvalError> {
        Ok(())
    }
    /// Optionally converge the outputs itself; return `None` to rely on the group's solver.
    fn solve_nonlinear(
        &mut self,
        _inputs: &Vals,
        _outputs: &mut ValsMut,
    ) -> Option<Result<(), EvalError>> {
        None
    }
    /// The weighted sum of residual second derivatives over the concatenation
    /// `(inputs, outputs)`, in the order of the declared Hessian structure.
    fn compute_hessian(
        &mut self,
        _inputs: &Vals,
        _outputs: &Vals,
        _weights: &Vals,
        _hess: &mut [f64],
    ) -> Result<(), EvalError> {
        Err(EvalError::new(
            "this component does not provide second derivatives",
        ))
    }
}
