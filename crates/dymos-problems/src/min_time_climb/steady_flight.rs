//! Steady flight for the energy-state climb (the paper's section III.B, Figure 7): the angle
//! of attack is not a control but the implicit variable of `R(alpha) = L(h, v, alpha) - m g
//! = 0`, converged by Newton inside the model, so the optimizer never sees it. Derivatives
//! through the solver come from the unified derivative equations (the implicit function
//! theorem), never from differencing across it.
//!
//! The phase's ODE built on it is `crate::energy_climb`.

use super::aero::AeroComp;
use super::ode::MachComp;
use super::propulsion::G0;
use dymos_components::atmosphere::AtmosphereComp;
use dymos_model::{
    ComponentSetup, EvalError, Group, ImplicitComponent, NewtonOptions, NonlinearSolver, Vals,
    ValsMut,
};

/// The lift balance over `n` nodes: inputs `f_lift` (N), `m` (kg); implicit output `alpha`
/// (rad) with residual `f_lift - m g`. The residual is linear in its inputs, so the partials
/// are constant (declared with their values) and the second derivatives are zero.
#[derive(Debug, Clone, Copy)]
pub struct LiftBalanceComp {
    /// Number of nodes.
    pub n: usize,
}

impl ImplicitComponent for LiftBalanceComp {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        s.add_input("f_lift", n).units("N");
        s.add_input("m", n).units("kg");
        s.add_output("alpha", n).units("rad").val(&vec![0.05; n]);
        let diag = || ((0..n).collect::<Vec<_>>(), (0..n).collect::<Vec<_>>());
        let (r, c) = diag();
        s.declare_partials_sparse("alpha", "f_lift", r, c)
            .val(&vec![1.0; n]);
        let (r, c) = diag();
        s.declare_partials_sparse("alpha", "m", r, c)
            .val(&vec![-G0; n]);
        s.declare_hessian(Vec::new());
    }
    fn apply_nonlinear(&mut self, i: &Vals, _o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        for k in 0..self.n {
            r["alpha"][k] = i["f_lift"][k] - i["m"][k] * G0;
        }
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

/// Atmosphere, Mach, aerodynamics and the lift balance over `n` nodes, converged by Newton:
/// from `h`, `v`, `m` to the trimmed `alpha` and the drag `f_drag` of steady level flight.
///
/// The residuals are forces of order 1e5 N, so their round-off floor is about 1e-10 N: the
/// absolute tolerance is 1e-7 N (1e-12 of the weight). With the default 1e-10, a warm start
/// already within round-off of the solution could never meet either tolerance, and the
/// optimizer saw a failed evaluation near its optimum (measured: `energy-climb` ended in
/// restoration failure one iteration after reaching inf_pr 1e-7).
pub fn steady_flight_group(n: usize) -> Group {
    let mut g = Group::new();
    g.add_ad("atmos", AtmosphereComp::new(n), &["*"])
        .add_ad("mach_comp", MachComp { n }, &["*"])
        .add_ad("aero", AeroComp { n }, &["*"])
        .add_implicit("balance", LiftBalanceComp { n }, &["*"]);
    g.nonlinear_solver(NonlinearSolver::Newton(NewtonOptions {
        atol: 1e-7,
        ..Default::default()
    }));
    g
}
