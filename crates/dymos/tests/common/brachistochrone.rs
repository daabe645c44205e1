//! The brachistochrone ODE as Dymos' documentation poses it (g = 9.80665 m/s^2 by default,
//! an input that a parameter may feed), shared by the Gauss-Lobatto and recovery tests.

use dymos::Ode;
use dymos_model::{AdSetup, AdVals, AdValsMut, Scalar};

/// `x' = v sin(theta)`, `y' = -v cos(theta)`, `v' = g cos(theta)`.
#[derive(Clone, Copy, Debug, Default)]
pub struct BrachistochroneOde;

impl Ode for BrachistochroneOde {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1).units("m/s");
        s.add_input("theta", 1).units("rad");
        s.add_input("g", 1).units("m/s**2").val(&[9.80665]);
        s.add_output("xdot", 1).units("m/s");
        s.add_output("ydot", 1).units("m/s");
        s.add_output("vdot", 1).units("m/s**2");
        s.depends("xdot", &["v", "theta"])
            .depends("ydot", &["v", "theta"])
            .depends("vdot", &["theta", "g"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, th, g) = (i.scalar("v"), i.scalar("theta"), i.scalar("g"));
        o.set("xdot", v * th.sin());
        o.set("ydot", -v * th.cos());
        o.set("vdot", g * th.cos());
    }
}
