//! Aerodynamics of the F-4: Dymos' smooth fits of Bryson's CLalpha, CD0 and kappa versus
//! Mach (data README), and lift and drag from dynamic pressure.

use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Scalar};

/// Reference wing area, m^2 (530 ft^2).
pub const S_REF: f64 = 49.2386;

fn sech2<D: Scalar>(x: D) -> D {
    let t = x.tanh();
    -(t * t) + 1.0
}

/// Lift-curve slope CLalpha (1/rad) at `mach`.
pub fn cl_alpha<D: Scalar>(mach: D) -> D {
    if mach.re() < 1.15 {
        sech2((mach - 1.0) / 0.06) + 3.44
    } else {
        let c = 3.44 + sech2(0.15_f64 / 0.06);
        -(mach - 1.15) * (0.96 / 0.63) + c
    }
}

/// Zero-lift drag coefficient CD0 at `mach`.
pub fn cd0<D: Scalar>(mach: D) -> D {
    if mach.re() < 1.15 {
        (((mach - 0.98) / 0.06).tanh() + 1.0) * 0.0144 + 0.013
    } else {
        let c = 0.013 + 0.0144 * (1.0 + (0.17_f64 / 0.06).tanh());
        -(mach - 1.15) * 0.011 + c
    }
}

/// Induced-drag factor kappa (Bryson's eta) at `mach`.
pub fn kappa<D: Scalar>(mach: D) -> D {
    if mach.re() < 1.15 {
        (((mach - 0.9) / 0.06).tanh() + 1.0) * 0.15 + 0.54
    } else {
        let c = 0.54 + 0.15 * (1.0 + (0.25_f64 / 0.06).tanh());
        (mach - 1.15) * 0.14 + c
    }
}

/// Lift and drag (N): `CL = CLalpha alpha`, `CD = CD0 + kappa CLalpha alpha^2`,
/// `q = rho v^2 / 2`, `L = q S CL`, `D = q S CD` (`alpha` in rad).
pub fn lift_drag<D: Scalar>(mach: D, rho: D, v: D, alpha: D) -> (D, D) {
    let cla = cl_alpha(mach);
    let qs = rho * v * v * (0.5 * S_REF);
    let cl = cla * alpha;
    let cd = cd0(mach) + kappa(mach) * cla * alpha * alpha;
    (qs * cl, qs * cd)
}

/// The aerodynamics discipline as a component over `n` nodes: inputs `mach`, `rho`
/// (kg/m**3), `v` (m/s), `alpha` (rad); outputs `CL`, `CD`, `f_lift`, `f_drag` (N).
#[derive(Debug, Clone, Copy)]
pub struct AeroComp {
    /// Number of nodes.
    pub n: usize,
}

impl AdFunction for AeroComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("mach", 1);
        s.add_input("rho", 1).units("kg/m**3");
        s.add_input("v", 1).units("m/s");
        s.add_input("alpha", 1).units("rad");
        s.add_output("CL", 1);
        s.add_output("CD", 1);
        s.add_output("f_lift", 1).units("N");
        s.add_output("f_drag", 1).units("N");
        s.depends("CL", &["mach", "alpha"])
            .depends("CD", &["mach", "alpha"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (mach, rho, v, alpha) = (
            i.scalar("mach"),
            i.scalar("rho"),
            i.scalar("v"),
            i.scalar("alpha"),
        );
        let cla = cl_alpha(mach);
        o.set("CL", cla * alpha);
        o.set("CD", cd0(mach) + kappa(mach) * cla * alpha * alpha);
        let (l, d) = lift_drag(mach, rho, v, alpha);
        o.set("f_lift", l);
        o.set("f_drag", d);
    }
}
