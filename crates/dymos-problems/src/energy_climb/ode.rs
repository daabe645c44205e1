//! The energy-state climb's ODE (the paper's Figure 7) as a model group over `n` nodes:
//! altitude from the specific energy and the speed, the steady-flight group (atmosphere,
//! Mach, aerodynamics and the lift balance `L - m g = 0` for alpha, converged by Newton),
//! propulsion (maximum thrust, fuel flow), and the energy rate
//! `E' = v (T - D) / (m g)` (the paper's `E' = v (T - D) / m` with `E` per unit weight
//! instead of per unit mass). Every component gives exact first and second derivatives, so
//! the phase gets the exact Hessian through the Newton solver.

use crate::min_time_climb::propulsion::{G0, PropulsionComp};
use crate::min_time_climb::steady_flight::steady_flight_group;
use dymos::OdeModel;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Group, Scalar};

/// Altitude from the specific energy: `h = E - v^2 / (2 g)` over `n` nodes (inputs `E` (m),
/// `v` (m/s); output `h` (m)).
#[derive(Debug, Clone, Copy)]
pub struct AltitudeComp {
    /// Number of nodes.
    pub n: usize,
}

impl AdFunction for AltitudeComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("E", 1).units("m");
        s.add_input("v", 1).units("m/s");
        s.add_output("h", 1).units("m");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let v = i.scalar("v");
        o.set("h", i.scalar("E") - v * v * (0.5 / G0));
    }
}

/// The energy rate `E_dot = v (thrust - f_drag) / (m g)` (m/s) over `n` nodes.
#[derive(Debug, Clone, Copy)]
pub struct EnergyRateComp {
    /// Number of nodes.
    pub n: usize,
}

impl AdFunction for EnergyRateComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("v", 1).units("m/s");
        s.add_input("thrust", 1).units("N");
        s.add_input("f_drag", 1).units("N");
        s.add_input("m", 1).units("kg");
        s.add_output("E_dot", 1).units("m/s");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, t, d, m) = (
            i.scalar("v"),
            i.scalar("thrust"),
            i.scalar("f_drag"),
            i.scalar("m"),
        );
        o.set("E_dot", v * (t - d) / (m * G0));
    }
}

/// The ODE group over `n` nodes in the order of the paper's Figure 7. Its unconnected inputs
/// are `E`, `v`, `m` (and `throttle`, 1 by default); its outputs include `h`, `mach`,
/// `alpha`, `f_lift`, `f_drag`, `thrust`, `E_dot` and `m_dot`. Only the steady-flight
/// subgroup (where alpha is implicit) runs Newton.
pub fn energy_climb_group(n: usize) -> Group {
    let mut g = Group::new();
    g.add_ad("altitude", AltitudeComp { n }, &["*"])
        .add_group("flight", steady_flight_group(n), &["*"])
        .add_ad("prop", PropulsionComp::new(n), &["*"])
        .add_ad("energy", EnergyRateComp { n }, &["*"]);
    g
}

/// The ODE as a phase uses it: [`energy_climb_group`] with its per-node variables.
pub fn energy_climb_ode() -> OdeModel {
    OdeModel::new(energy_climb_group)
        .input("E", 1, Some("m"))
        .input("v", 1, Some("m/s"))
        .input("m", 1, Some("kg"))
        .output("E_dot", 1, Some("m/s"))
        .output("m_dot", 1, Some("kg/s"))
        .output("h", 1, Some("m"))
        .output("mach", 1, None)
        .output("alpha", 1, Some("rad"))
        .output("thrust", 1, Some("N"))
        .output("f_drag", 1, Some("N"))
        .output("f_lift", 1, Some("N"))
}
