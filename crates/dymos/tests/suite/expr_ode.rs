//! `ExprOde`: an ODE written as expressions solves the problems the Rust ODEs solve, and its
//! mistakes are typed errors.

use dymos::grid::GridSpec;
use dymos::prelude::*;

use crate::common;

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

/// Dymos' brachistochrone (crates/dymos-problems/src/brachistochrone.rs) on `ode`.
fn brachistochrone(ode: ExprOde, grid: GridSpec) -> OptimalControlProblem {
    let time = common::brachistochrone::min_time().duration(2.0);
    let p = common::brachistochrone::phase(ode, grid, time);
    common::brachistochrone::problem(p, 2.0, (5.0, 100.5))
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

#[test]
fn a_non_finite_output_is_an_error_naming_the_output_expression_and_node() {
    // sqrt(v - 20) is NaN for the whole guess (v from 0 to 9.9); the set-up's trial
    // evaluation at the defaults must not fail because of it.
    let ode = ExprOde::new()
        .input("v", Some("m/s"))
        .input("theta", Some("rad"))
        .input("g", Some("m/s**2"))
        .output("xdot", "v*sin(theta)", Some("m/s"))
        .output("ydot", "-v*cos(theta)", Some("m/s"))
        .output("vdot", "g*cos(theta) * sqrt(v - 20)", Some("m/s**2"))
        .build()
        .unwrap();
    let mut oc = brachistochrone(ode, GridSpec::radau(4, 3));
    let e = oc.problem_mut().run_model().unwrap_err().to_string();
    assert!(
        e.contains(
            "output 'vdot' = 'g*cos(theta) * sqrt(v - 20)' is not finite: 'sqrt(v - 20)' gave NaN at node 0"
        ),
        "{e}"
    );
}

#[test]
fn a_non_finite_phase_quantity_names_its_expression_and_node() {
    // A quantity of the phase (not of the ODE), NaN for the whole guess (v from 0 to 9.9):
    // the message names the phase, the quantity, its expression, the operation and the
    // node, as for an ExprOde output.
    let mut p = Phase::new("phase0", brachistochrone_ode(), GridSpec::radau(4, 3));
    p.add_state("x", StateOptions::new("xdot").fix_initial(true));
    p.add_state("y", StateOptions::new("ydot").fix_initial(true));
    p.add_state("v", StateOptions::new("vdot").fix_initial(true));
    p.add_control("theta", ControlOptions::new().units("rad"));
    p.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    p.add_timeseries_output("s = 2 * sqrt(v - 20)", None);
    p.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    let e = oc.problem_mut().run_model().unwrap_err().to_string();
    assert!(
        e.contains(
            "phase 'phase0' expression output 's' = '2 * sqrt(v - 20)' is not finite: 'sqrt(v - 20)' gave NaN at node 0"
        ),
        "{e}"
    );
}

#[test]
fn simulate_gives_the_phase_quantities_from_the_simulated_states() {
    // q reads a state, w an ODE output, a control (in its own units, deg) and time_phase:
    // each is checked against its closed form in the simulated v and the node values of
    // theta and time, on Radau and Gauss-Lobatto (whose nodes the simulation also visits).
    for grid in [
        GridSpec::radau(10, 3),
        GridSpec::new(dymos::grid::Transcription::GaussLobatto, 10, 3),
    ] {
        let time = common::brachistochrone::min_time().duration(2.0);
        let mut p = common::brachistochrone::phase(brachistochrone_ode(), grid, time);
        p.add_timeseries_output("q = 0.5 * v**2", Some("m**2/s**2"));
        p.add_timeseries_output("w = xdot * time_phase + theta", None);
        let mut oc = common::brachistochrone::problem(p, 2.0, (5.0, 100.5));
        let r = run_problem(&mut oc, &RunSettings::new().simulate(true)).unwrap();
        assert!(r.is_success(), "{}", r.status);
        let sim = &r.simulation.as_ref().expect("simulated").phases[0];
        assert_eq!(sim.status, dymos::simulate::SimStatus::Completed);
        let col = |n: &str| &sim.outputs.iter().find(|o| o.0 == n).expect(n).1;
        let v = &sim.states.iter().find(|s| s.0 == "v").unwrap().1;
        let theta = oc.timeseries("phase0", "theta").unwrap();
        assert_eq!(col("q").len(), sim.time.len());
        for k in 0..sim.time.len() {
            assert!((col("q")[k] - 0.5 * v[k] * v[k]).abs() < 1e-12, "node {k}");
            let xdot = v[k] * theta[k].to_radians().sin();
            let w = xdot * (sim.time[k] - sim.time[0]) + theta[k];
            assert!(
                (col("w")[k] - w).abs() < 1e-9,
                "node {k}: {} vs {w}",
                col("w")[k]
            );
        }
        // The simulated table carries them as columns.
        let table = r.simulation_table();
        assert!(table.iter().any(|c| c.0 == "phase0.q"), "{table:?}");
    }
}

#[test]
fn mistakes_are_typed_errors() {
    let e = ExprOde::new()
        .input("theta", Some("rad"))
        .output("xdot", "2 * thta", None)
        .build()
        .unwrap_err();
    let DymosError::Expr { error, .. } = &e else {
        panic!("{e:?}")
    };
    assert_eq!((error.line, error.column), (1, 5));
    assert_eq!(
        e.to_string(),
        "ExprOde: line 1, column 5: unknown name 'thta'; did you mean 'theta'? (in the expression of 'xdot')"
    );
    let e = ExprOde::new()
        .input("theta", Some("radz"))
        .output("xdot", "theta", None)
        .build()
        .unwrap_err();
    assert!(
        matches!(&e, DymosError::ExprUnits { variable, units, .. } if variable == "theta" && units == "radz"),
        "{e:?}"
    );
    // An ODE that was never built is a set-up error, not a panic.
    let unbuilt = ExprOde::new().input("v", None).output("xdot", "v", None);
    let mut p = Phase::new("phase0", unbuilt, GridSpec::radau(2, 3));
    p.add_state("x", StateOptions::new("xdot"));
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let Err(e) = OptimalControlProblem::new(traj, DerivMode::Auto) else {
        panic!("an unbuilt ExprOde was accepted")
    };
    assert!(e.to_string().contains("call .build()"), "{e}");
}

#[test]
fn units_convert_into_the_expressions_units() {
    // The same ODE reading theta in degrees, the control in radians: the phase converts.
    let ode = ExprOde::new()
        .input("v", Some("m/s"))
        .input("theta", Some("deg"))
        .input("g", Some("m/s**2"))
        .constant("d2r", std::f64::consts::PI / 180.0)
        .output("xdot", "v*sin(theta*d2r)", Some("m/s"))
        .output("ydot", "-v*cos(theta*d2r)", Some("m/s"))
        .output("vdot", "g*cos(theta*d2r)", Some("m/s**2"))
        .build()
        .unwrap();
    let mut oc = brachistochrone(ode, GridSpec::radau(10, 3));
    let r = run_problem(&mut oc, &RunSettings::new()).unwrap();
    assert!(r.is_success(), "{}", r.status);
    let t_f = oc.final_value("phase0", "time").unwrap();
    assert!((t_f - 1.801603).abs() < 1e-6, "t_f = {t_f}");
}
