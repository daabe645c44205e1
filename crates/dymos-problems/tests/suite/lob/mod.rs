//! The drag-free lob shared by the boundary-balance tests: the ODE and its closed form.

use dymos::{Ode, OptimalControlProblem};
use dymos_model::{AdSetup, AdVals, AdValsMut, Scalar};

/// Standard gravity (m/s^2).
pub const G: f64 = 9.80665;
/// Launch speed (m/s).
pub const V0: f64 = 100.0;
/// Launch height (m).
pub const H0: f64 = 100.0;

/// A drag-free projectile launched at speed `v0` and angle `theta` (parameters) at time 0:
/// `x' = v0 cos(theta)`, `y' = v0 sin(theta) - g t`.
#[derive(Clone, Default)]
pub struct Lob;

impl Ode for Lob {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("theta", 1);
        s.add_input("v0", 1);
        s.add_input("time", 1);
        s.add_output("xdot", 1);
        s.add_output("ydot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (th, v, t) = (i.scalar("theta"), i.scalar("v0"), i.scalar("time"));
        o.set("xdot", v * th.cos());
        o.set("ydot", v * th.sin() - t * G);
    }
}

/// The last timeseries value of `name` in the phase `lob`.
pub fn last(p: &OptimalControlProblem, name: &str) -> f64 {
    *p.timeseries("lob", name).unwrap().last().unwrap()
}

/// The time of flight of the closed form: the positive root of
/// `H0 + v0 sin(theta) t - g t^2 / 2 = 0`.
pub fn flight_time(theta: f64) -> f64 {
    let vy = V0 * theta.sin();
    (vy + (vy * vy + 2.0 * G * H0).sqrt()) / G
}
