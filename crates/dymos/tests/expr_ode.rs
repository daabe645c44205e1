//! `ExprOde`: an ODE written as expressions solves the problems the Rust ODEs solve, and its
//! mistakes are typed errors.

use dymos::grid::GridSpec;
use dymos::prelude::*;

/// The brachistochrone ODE as expressions, `g` a phase parameter.
fn brachistochrone_ode() -> ExprOde {
    ExprOde::new()
        .input("v", Some("m/s"))
        .input("theta", Some("rad"))
        .input("g", Some("m/s**2"))
        .output("xdot", "v*sin(theta)", Some("m/s"))
        .output("ydot", "-v*cos(theta)", Some("m/s"))
        .output("vdot", "g*cos(theta)", Some("m/s**2"))
        .build()
        .unwrap()
}

/// Dymos' brachistochrone phase (crates/dymos-problems/src/brachistochrone.rs) on `ode`.
fn brachistochrone(ode: ExprOde, grid: GridSpec) -> OptimalControlProblem {
    let mut p = Phase::new("phase0", ode, grid);
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 10.0)
            .duration(2.0),
    );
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
    // The control in degrees, read by the ODE in radians: converted by the phase.
    p.add_control(
        "theta",
        ControlOptions::new()
            .units("deg")
            .bounds(0.01, 179.9)
            .continuity(true, true),
    );
    p.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    p.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_time("phase0", 0.0, 2.0).unwrap();
    oc.set_linear_guess("phase0", "x", &[0.0], &[10.0]).unwrap();
    oc.set_linear_guess("phase0", "y", &[10.0], &[5.0]).unwrap();
    oc.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    oc.set_linear_guess("phase0", "theta", &[5.0], &[100.5])
        .unwrap();
    oc
}

#[test]
fn the_brachistochrone_as_expressions_reaches_dymos_answer() {
    let mut oc = brachistochrone(brachistochrone_ode(), GridSpec::radau(10, 3));
    let r = run_problem(&mut oc, &RunSettings::new()).unwrap();
    assert!(r.is_success(), "{}", r.status);
    let t_f = oc.final_value("phase0", "time").unwrap();
    // Dymos' answer 1.8016 s (1.801603 at tight tolerance, known-answers.md).
    assert!((t_f - 1.801603).abs() < 1e-6, "t_f = {t_f}");
    // The bead ends at rest height difference: v_f = sqrt(2 g 5).
    let v_f = oc.final_value("phase0", "v").unwrap();
    assert!(
        (v_f - (2.0 * 9.80665 * 5.0f64).sqrt()).abs() < 1e-4,
        "v_f = {v_f}"
    );
}
