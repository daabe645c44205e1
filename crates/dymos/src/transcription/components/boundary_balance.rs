//! The residual of a boundary balance: `R(p) = (value - target) / res_ref`, where `p` (the
//! balanced duration or parameter) is this component's implicit output and `value` is the
//! balanced quantity at the phase's initial or final node, an input fed from the model.
//!
//! The residual does not depend on `p` directly: `p` reaches `value` only through the rest of
//! the phase (time, the integrated states, the ODE), so the phase's group converges it by
//! Newton, and the totals through it come from the same unified derivative equations as
//! every other output. The residual is linear in its input: the partial is the constant
//! `1 / res_ref` and the second derivatives are zero.

use dymos_model::{ComponentSetup, EvalError, ImplicitComponent, Vals, ValsMut};

/// One balance: output `output` (the balanced variable), input `value`.
pub(crate) struct BalanceComp {
    /// The balanced variable's name (promoted into the phase: `t_duration`, `parameters:p`).
    pub output: String,
    /// Its units.
    pub units: Option<String>,
    /// Its starting value (the guess until the problem sets one).
    pub val: f64,
    /// Bounds the Newton steps are clamped to.
    pub lower: f64,
    /// See `lower`.
    pub upper: f64,
    /// The value the quantity must take.
    pub target: f64,
    /// The residual's reference magnitude.
    pub res_ref: f64,
}

impl ImplicitComponent for BalanceComp {
    fn setup(&mut self, s: &mut ComponentSetup) {
        s.add_input("value", 1);
        let out = s.add_output(&self.output, 1);
        out.val(&[self.val]);
        if let Some(u) = &self.units {
            out.units(u);
        }
        if self.lower.is_finite() {
            out.lower(self.lower);
        }
        if self.upper.is_finite() {
            out.upper(self.upper);
        }
        s.declare_partials(&self.output, "value")
            .val(&[1.0 / self.res_ref]);
        s.declare_hessian(Vec::new());
    }
    fn apply_nonlinear(&mut self, i: &Vals, _o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        r[self.output.as_str()][0] = (i.scalar("value") - self.target) / self.res_ref;
        Ok(())
    }
    fn compute_hessian(
        &mut self,
        _i: &Vals,
        _o: &Vals,
        _w: &Vals,
        _h: &mut [f64],
    ) -> Result<(), EvalError> {
        Ok(())
    }
}
