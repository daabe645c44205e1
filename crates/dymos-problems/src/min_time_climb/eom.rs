//! The 2-D flight-path equations of motion over a flat earth with constant gravity (Bryson
//! eqs. 4.42-4.45; Dymos' `FlightPathEOM2D`).

use super::propulsion::G0;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Scalar};

/// The rates `(r_dot, h_dot, v_dot, gam_dot)` for thrust `t`, drag `d`, lift `l` (N), mass
/// `m` (kg), speed `v` (m/s), flight-path angle `gam` and angle of attack `alpha` (rad):
/// `v' = (T cos a - D)/m - g sin gam`, `gam' = (T sin a + L)/(m v) - g cos gam / v`,
/// `h' = v sin gam`, `r' = v cos gam`.
pub fn flight_path_rates<D: Scalar>(t: D, d: D, l: D, m: D, v: D, gam: D, alpha: D) -> [D; 4] {
    let (sa, ca) = (alpha.sin(), alpha.cos());
    let (sg, cg) = (gam.sin(), gam.cos());
    let v_dot = (t * ca - d) / m - sg * G0;
    let gam_dot = (t * sa + l) / (m * v) - cg * G0 / v;
    [v * cg, v * sg, v_dot, gam_dot]
}

/// The flight dynamics as a component over `n` nodes: inputs `thrust`, `f_drag`, `f_lift`
/// (N), `m` (kg), `v` (m/s), `gam`, `alpha` (rad); outputs `r_dot`, `h_dot` (m/s), `v_dot`
/// (m/s**2), `gam_dot` (rad/s).
#[derive(Debug, Clone, Copy)]
pub struct FlightPathEomComp {
    /// Number of nodes.
    pub n: usize,
}

impl AdFunction for FlightPathEomComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("thrust", 1).units("N");
        s.add_input("f_drag", 1).units("N");
        s.add_input("f_lift", 1).units("N");
        s.add_input("m", 1).units("kg");
        s.add_input("v", 1).units("m/s");
        s.add_input("gam", 1).units("rad");
        s.add_input("alpha", 1).units("rad");
        s.add_output("r_dot", 1).units("m/s");
        s.add_output("h_dot", 1).units("m/s");
        s.add_output("v_dot", 1).units("m/s**2");
        s.add_output("gam_dot", 1).units("rad/s");
        s.depends("r_dot", &["v", "gam"])
            .depends("h_dot", &["v", "gam"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let [r, h, v, g] = flight_path_rates(
            i.scalar("thrust"),
            i.scalar("f_drag"),
            i.scalar("f_lift"),
            i.scalar("m"),
            i.scalar("v"),
            i.scalar("gam"),
            i.scalar("alpha"),
        );
        o.set("r_dot", r);
        o.set("h_dot", h);
        o.set("v_dot", v);
        o.set("gam_dot", g);
    }
}
