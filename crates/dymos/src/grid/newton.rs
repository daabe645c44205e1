//! Newton polishing of polynomial roots to full double precision.

/// Refines `x0` towards a root of `f` (which returns value and derivative) with Newton steps.
///
/// Stops once a step is below a few ulps of the iterate, then takes one more step so the result
/// is as accurate as the evaluation of `f` allows; gives up after 100 steps (never reached from
/// the Chebyshev initial guesses used here).
pub(crate) fn newton_root(x0: f64, f: impl Fn(f64) -> (f64, f64)) -> f64 {
    let mut x = x0;
    for _ in 0..100 {
        let (v, d) = f(x);
        let dx = v / d;
        x -= dx;
        if dx.abs() <= 4.0 * f64::EPSILON * x.abs().max(1e-3) {
            let (v, d) = f(x);
            return x - v / d;
        }
    }
    x
}
