//! Explicit components: outputs = f(inputs).

use super::{ComponentSetup, Partials, Vals, ValsMut};
use dymos_nlp::EvalError;

/// A component whose outputs are explicit functions of its inputs.
///
/// In the unified derivative equations its residual is `R = outputs - f(inputs)`.
pub trait ExplicitComponent: Send {
    /// Declare inputs, outputs and partials.
    fn setup(&mut self, s: &mut ComponentSetup);
    /// Compute the outputs from the inputs.
    fn compute(&mut self, inputs: &Vals, outputs: &mut ValsMut) -> Result<(), EvalError>;
    /// Compute the declared partials `d output / d input` (those with `PartialMethod::Exact`
    /// and no constant value).
    fn compute_partials(
        &mut self,
        _inputs: &Vals,
        _partials: &mut Partials,
    ) -> Result<(), EvalError> {
        Ok(())
    }
    /// The weighted sum of second derivatives `sum_k w_k d2 f_k / d in d in`, written in the
    /// order of the structure given to [`ComponentSetup::declare_hessian`]. `weights` has
    /// one entry per output scalar. Only called when a Hessian structure was declared.
    fn compute_hessian(
        &mut self,
        _inputs: &Vals,
        _weights: &Vals,
        _hess: &mut [f64],
    ) -> Result<(), EvalError> {
        Err(EvalError::new(
            "this component does not provide second derivatives",
        ))
    }
}
