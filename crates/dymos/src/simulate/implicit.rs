//! The implicit integrator for stiff ODEs: the variable-order (1-5) backward
//! differentiation formulas (BDF, as in SciPy's `BDF` and LSODE's stiff mode), from the
//! `differential-equations` crate, with its finite-difference Jacobian. An explicit
//! Runge-Kutta method needs step sizes of the order of the fastest time constant even where
//! the solution is smooth; BDF steps follow the solution's accuracy instead.
//!
//! The crate's RADAU5 was tried first: with a dynamically sized state (`Vec<f64>`) it panics
//! on its first step (it builds its Newton starting values with `Y::zeros()`, an empty
//! vector, in 0.7.0). BDF evaluates its first rate into such an empty vector, which the
//! right-hand side below resizes. Any panic inside the integrator is caught here and
//! reported as a failed simulation, never passed on.

use super::SegmentRhs;
use differential_equations::prelude::{BackwardDifferentiationFormula, IVP, ODE};

/// The right-hand side seen by the integrator: a failure is remembered and NaN returned.
struct StiffRhs<'a, 'b>(&'a SegmentRhs<'b>);

impl ODE<f64, Vec<f64>> for StiffRhs<'_, '_> {
    fn diff(&self, t: f64, y: &Vec<f64>, dydt: &mut Vec<f64>) {
        // The crate sometimes hands over a rate vector built by `Y::zeros()` (empty for a
        // `Vec`) before its first evaluation.
        dydt.resize(y.len(), 0.0);
        if let Err(e) = self.0.eval(t, y, dydt) {
            self.0.failure.borrow_mut().get_or_insert(e);
            dydt.fill(f64::NAN);
        }
    }
}

/// Integrate from `(t0, y)` to `t1` by BDF at the given tolerances; the state at `t1`.
pub(super) fn bdf(
    rhs: &SegmentRhs<'_>,
    t0: f64,
    t1: f64,
    y: Vec<f64>,
    rtol: f64,
    atol: f64,
) -> Result<Vec<f64>, String> {
    let ode = StiffRhs(rhs);
    let run = || {
        let method = BackwardDifferentiationFormula::adaptive()
            .rtol(rtol)
            .atol(atol)
            .max_steps(100_000);
        IVP::ode(&ode, t0, t1, y)
            .t_eval([t1])
            .method(method)
            .solve()
            .map_err(|e| format!("BDF between t = {t0} and {t1}: {e:?}"))
            .map(|sol| sol.iter().next_back().map(|(t, y)| (*t, y.clone())))
    };
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)) {
        Err(_) => Err(format!(
            "the BDF integrator failed internally between t = {t0} and {t1}"
        )),
        Ok(Err(e)) => Err(e),
        Ok(Ok(Some((t, y)))) if (t - t1).abs() <= 1e-12 * t1.abs().max(1.0) => Ok(y),
        Ok(Ok(_)) => Err(format!(
            "BDF between t = {t0} and {t1} did not reach t = {t1}"
        )),
    }
}
