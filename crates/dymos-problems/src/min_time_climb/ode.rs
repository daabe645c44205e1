//! The min-time-climb ODE: atmosphere, Mach, aerodynamics, propulsion and flight dynamics
//! (the XDSM of the paper's Figure 4), composed as generic per-node functions in one
//! [`Ode`], and the same disciplines as separate components in a group ([`xdsm_group`]).

use super::aero::{AeroComp, lift_drag};
use super::eom::{FlightPathEomComp, flight_path_rates};
use super::propulsion::{PropulsionComp, mass_rate, max_thrust, thrust_table};
use dymos::Ode;
use dymos_components::atmosphere::{AtmosphereComp, UsAtmosphere1976};
use dymos_components::interp::GridInterp;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Group, In, Out, Scalar};
use std::sync::Arc;

/// The ODE of the minimum time to climb: inputs `h` (m), `v` (m/s), `gam` (rad), `m` (kg),
/// `alpha` (rad); outputs the rates `r_dot`, `h_dot`, `v_dot`, `gam_dot`, `m_dot` and `mach`,
/// `thrust`, `f_drag`, `f_lift` for constraints and the timeseries.
#[derive(Clone)]
pub struct MinTimeClimbOde {
    thrust: Arc<GridInterp>,
    atm: &'static UsAtmosphere1976,
    vars: Vars,
    /// Multiplies the drag (1 by default): a dispersed aerodynamic model in a Monte Carlo.
    drag_factor: f64,
}

impl MinTimeClimbOde {
    /// The ODE with the drag multiplied by `factor` (Dymos' example has 1).
    pub fn with_drag_factor(mut self, factor: f64) -> Self {
        self.drag_factor = factor;
        self
    }
}

/// The handles of [`MinTimeClimbOde`]'s variables, set in its `setup`.
#[derive(Clone, Copy, Debug, Default)]
struct Vars {
    h: In,
    v: In,
    gam: In,
    m: In,
    alpha: In,
    r_dot: Out,
    h_dot: Out,
    v_dot: Out,
    gam_dot: Out,
    m_dot: Out,
    mach: Out,
    thrust: Out,
    f_drag: Out,
    f_lift: Out,
}

impl Default for MinTimeClimbOde {
    fn default() -> Self {
        MinTimeClimbOde {
            thrust: thrust_table(),
            atm: UsAtmosphere1976::standard(),
            vars: Vars::default(),
            drag_factor: 1.0,
        }
    }
}

impl Ode for MinTimeClimbOde {
    fn setup(&mut self, s: &mut AdSetup) {
        self.vars = Vars {
            h: s.input("h", "m"),
            v: s.input("v", "m/s"),
            gam: s.input("gam", "rad"),
            m: s.input("m", "kg"),
            alpha: s.input("alpha", "rad"),
            r_dot: s.output("r_dot", "m/s"),
            h_dot: s.output("h_dot", "m/s"),
            v_dot: s.output("v_dot", "m/s**2"),
            gam_dot: s.output("gam_dot", "rad/s"),
            m_dot: s.output("m_dot", "kg/s"),
            mach: s.output("mach", None),
            thrust: s.output("thrust", "N"),
            f_drag: s.output("f_drag", "N"),
            f_lift: s.output("f_lift", "N"),
        };
        s.depends("r_dot", &["v", "gam"])
            .depends("h_dot", &["v", "gam"])
            .depends("m_dot", &["h", "v"])
            .depends("mach", &["h", "v"])
            .depends("thrust", &["h", "v"])
            .depends("f_drag", &["h", "v", "alpha"])
            .depends("f_lift", &["h", "v", "alpha"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let x = &self.vars;
        let (h, v, gam, m, alpha) = (i[x.h], i[x.v], i[x.gam], i[x.m], i[x.alpha]);
        let atm = self.atm.eval(h);
        let mach = v / atm.sos;
        let (l, d) = lift_drag(mach, atm.rho, v, alpha);
        let d = d * self.drag_factor;
        let t = max_thrust(&self.thrust, mach, h);
        let [r_dot, h_dot, v_dot, gam_dot] = flight_path_rates(t, d, l, m, v, gam, alpha);
        o[x.r_dot] = r_dot;
        o[x.h_dot] = h_dot;
        o[x.v_dot] = v_dot;
        o[x.gam_dot] = gam_dot;
        o[x.m_dot] = mass_rate(t);
        o[x.mach] = mach;
        o[x.thrust] = t;
        o[x.f_drag] = d;
        o[x.f_lift] = l;
    }
}

/// `mach = v / sos` over `n` nodes.
#[derive(Debug, Clone, Copy)]
pub struct MachComp {
    /// Number of nodes.
    pub n: usize,
}

impl AdFunction for MachComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("v", 1).units("m/s");
        s.add_input("sos", 1).units("m/s");
        s.add_output("mach", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("mach", i.scalar("v") / i.scalar("sos"));
    }
}

/// The ODE's disciplines as components over `n` nodes, connected by promotion in the order
/// of the paper's Figure 4: atmosphere (`h` to `rho`, `sos`), Mach, aerodynamics (lift and
/// drag), propulsion (thrust and fuel flow), flight dynamics (the rates). Its unconnected
/// inputs are `h`, `v`, `gam`, `m`, `alpha`, `throttle`.
pub fn xdsm_group(n: usize) -> Group {
    let mut g = Group::new();
    g.add_ad("atmos", AtmosphereComp::new(n), &["*"])
        .add_ad("mach_comp", MachComp { n }, &["*"])
        .add_ad("aero", AeroComp { n }, &["*"])
        .add_ad("prop", PropulsionComp::new(n), &["*"])
        .add_ad("eom", FlightPathEomComp { n }, &["*"]);
    g
}
