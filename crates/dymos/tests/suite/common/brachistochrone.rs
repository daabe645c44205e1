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

/// Dymos' brachistochrone phase `phase0` (crates/dymos-problems/src/brachistochrone.rs) on
/// `ode` and `grid`: from (0, 10) to (10, 5) with x, y fixed at both ends and v free at
/// the end, theta in degrees within (0.01, 179.9) (the ODE reads radians), g = 9.80665
/// m/s^2 a parameter, minimum time; `time` the time options.
pub fn phase<O: dymos::OdeSystem>(
    ode: O,
    grid: dymos::grid::GridSpec,
    time: dymos::TimeOptions,
) -> dymos::Phase<O> {
    use dymos::{ControlOptions, Loc, ParameterOptions, StateOptions};
    let mut p = dymos::Phase::new("phase0", ode, grid);
    p.set_time_options(time);
    for (s, rate, units, fix_final) in [
        ("x", "xdot", "m", true),
        ("y", "ydot", "m", true),
        ("v", "vdot", "m/s", false),
    ] {
        p.add_state(
            s,
            StateOptions::new(rate)
                .units(units)
                .fix_initial(true)
                .fix_final(fix_final),
        );
    }
    p.add_control(
        "theta",
        ControlOptions::new()
            .units("deg")
            .bounds(0.01, 179.9)
            .continuity(true, true),
    );
    p.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    p.add_objective("time", Loc::Final, 1.0);
    p
}

/// The time options of the minimum-time brachistochrone: t0 = 0 fixed, the duration in
/// [0.5, 10] s.
pub fn min_time() -> dymos::TimeOptions {
    dymos::TimeOptions::new()
        .fix_initial(true)
        .duration_bounds(0.5, 10.0)
}

/// The problem of the one phase `p`, with Dymos' guesses: duration `t_guess`, straight
/// lines for x, y and v, theta from `theta.0` to `theta.1` degrees.
pub fn problem<O: dymos::OdeSystem + 'static>(
    p: dymos::Phase<O>,
    t_guess: f64,
    theta: (f64, f64),
) -> dymos::OptimalControlProblem {
    let mut traj = dymos::Trajectory::new();
    traj.add_phase(p);
    let mut oc = dymos::OptimalControlProblem::new(traj, dymos_model::DerivMode::Auto).unwrap();
    oc.set_time("phase0", 0.0, t_guess).unwrap();
    oc.set_linear_guess("phase0", "x", &[0.0], &[10.0]).unwrap();
    oc.set_linear_guess("phase0", "y", &[10.0], &[5.0]).unwrap();
    oc.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    oc.set_linear_guess("phase0", "theta", &[theta.0], &[theta.1])
        .unwrap();
    oc
}
