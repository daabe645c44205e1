//! Optimal-control problems reach their known answers (known-answers.md), and bad phase
//! declarations fail with errors that name the phase and the variable.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, Loc, OptimalControlProblem, ParameterOptions, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::DerivMode;
use dymos_nlp::Status;
use dymos_problems::brachistochrone::BrachistochroneOde;
use dymos_problems::{RunOptions, RunSummary, by_name};

fn run(name: &str, extra: &[(&str, &str)]) -> RunSummary {
    let mut o = RunOptions::default();
    for (k, v) in extra {
        o.extra.insert(k.to_string(), v.to_string());
    }
    by_name(name).unwrap().run(&o).unwrap()
}

fn value(s: &RunSummary, k: &str) -> f64 {
    s.values.iter().find(|(n, _)| n == k).unwrap().1
}

#[test]
fn double_integrator_is_bang_bang() {
    let s = run("double-integrator", &[("transcription", "radau")]);
    assert_eq!(s.status, Status::Optimal, "{}", s.status);
    let (x_f, v_f, t_f) = (value(&s, "x_f"), value(&s, "v_f"), value(&s, "t_f"));
    eprintln!(
        "double-integrator: x_f = {x_f}, {} iterations",
        s.iterations
    );
    assert!((x_f - 0.25).abs() < 1e-4, "x_f = {x_f}");
    assert!(v_f.abs() < 1e-9, "v_f = {v_f}");
    assert!((t_f - 1.0).abs() < 1e-12, "t_f = {t_f}");
}

#[test]
fn brachistochrone_vector_state() {
    let s = run("brachistochrone-vector", &[("transcription", "radau")]);
    assert!(s.status.is_success(), "{}", s.status);
    let t_f = value(&s, "t_f");
    eprintln!(
        "brachistochrone-vector: t_f = {t_f}, {} iterations",
        s.iterations
    );
    assert!((t_f - 1.8016).abs() < 1e-3, "t_f = {t_f}");
    assert!(
        (value(&s, "x_f") - 10.0).abs() < 1e-6,
        "{}",
        value(&s, "x_f")
    );
    assert!(
        (value(&s, "y_f") - 5.0).abs() < 1e-6,
        "{}",
        value(&s, "y_f")
    );
    // Same answer as the scalar-state version.
    let scalar = run("brachistochrone", &[("transcription", "radau")]);
    assert!((value(&scalar, "t_f") - t_f).abs() < 1e-6);
}

// ---- Bad inputs: every error names the phase and the variable. ----

/// The brachistochrone phase, named `descent`, with `edit` applied before the parameter
/// (so `edit` may leave it out).
fn descent(
    grid: GridSpec,
    with_g: bool,
    edit: impl FnOnce(&mut Phase<BrachistochroneOde>),
) -> String {
    let mut p = Phase::new("descent", BrachistochroneOde::default(), grid);
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 10.0)
            .duration(2.0),
    );
    p.add_state(
        "x",
        StateOptions::new("xdot")
            .units("m")
            .fix_initial(true)
            .fix_final(true),
    );
    p.add_state(
        "y",
        StateOptions::new("ydot")
            .units("m")
            .fix_initial(true)
            .fix_final(true),
    );
    p.add_state(
        "v",
        StateOptions::new("vdot").units("m/s").fix_initial(true),
    );
    p.add_control(
        "theta",
        ControlOptions::new().units("deg").bounds(0.01, 179.9),
    );
    if with_g {
        p.add_parameter("g", ParameterOptions::new(&[9.80665]));
    }
    p.add_objective("time", Loc::Final, 1.0);
    edit(&mut p);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    match OptimalControlProblem::new(traj, DerivMode::Auto) {
        Ok(_) => panic!("the bad phase was accepted"),
        Err(e) => e.to_string(),
    }
}

fn radau() -> GridSpec {
    GridSpec::new(Transcription::Radau, 5, 3)
}

fn assert_names(e: &str, variable: &str) {
    assert!(e.contains("'descent'"), "no phase name in: {e}");
    assert!(
        e.contains(&format!("'{variable}'")),
        "no '{variable}' in: {e}"
    );
}

#[test]
fn the_good_phase_is_accepted() {
    // The helper's phase itself is fine: only the edits below make it bad.
    let mut p = Phase::new("descent", BrachistochroneOde::default(), radau());
    p.add_state("x", StateOptions::new("xdot").units("m").fix_initial(true));
    p.add_state("y", StateOptions::new("ydot").units("m").fix_initial(true));
    p.add_state(
        "v",
        StateOptions::new("vdot").units("m/s").fix_initial(true),
    );
    p.add_control("theta", ControlOptions::new().units("deg"));
    p.add_parameter("g", ParameterOptions::new(&[9.80665]));
    p.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    if let Err(e) = OptimalControlProblem::new(traj, DerivMode::Auto) {
        panic!("{e}");
    }
}

#[test]
fn unknown_rate_source() {
    let e = descent(radau(), true, |p| {
        p.add_state("z", StateOptions::new("zdot"));
    });
    assert_names(&e, "z");
    assert!(e.contains("zdot"), "{e}");
}

#[test]
fn rate_source_of_the_wrong_size() {
    let e = descent(radau(), true, |p| {
        p.add_state("pos", StateOptions::new("xdot").size(2));
    });
    assert_names(&e, "pos");
    assert!(e.contains("xdot"), "{e}");
}

#[test]
fn duplicate_state_name() {
    let e = descent(radau(), true, |p| {
        p.add_state("x", StateOptions::new("xdot"));
    });
    assert_names(&e, "x");
    assert!(e.contains("twice"), "{e}");
}

#[test]
fn state_and_control_share_a_name() {
    let e = descent(radau(), true, |p| {
        p.add_control("v", ControlOptions::new());
    });
    assert_names(&e, "v");
}

#[test]
fn even_gauss_lobatto_order() {
    let e = descent(
        GridSpec::new(Transcription::GaussLobatto, 10, 4),
        true,
        |_| {},
    );
    assert!(e.contains("'descent'"), "{e}");
    assert!(
        e.contains("Gauss-Lobatto order 4") && e.contains("odd"),
        "{e}"
    );
}

#[test]
fn zero_segments() {
    let e = descent(GridSpec::new(Transcription::Radau, 0, 3), true, |_| {});
    assert!(e.contains("'descent'"), "{e}");
    assert!(e.contains("num_segments"), "{e}");
}

#[test]
fn control_bounds_lower_above_upper() {
    let e = descent(radau(), true, |p| {
        p.add_control("phi", ControlOptions::new().bounds(1.0, -1.0));
    });
    assert_names(&e, "phi");
    assert!(e.contains("lower"), "{e}");
}

#[test]
fn state_bounds_lower_above_upper() {
    let e = descent(radau(), true, |p| {
        p.add_state("z", StateOptions::new("xdot").bounds(3.0, 2.0));
    });
    assert_names(&e, "z");
    assert!(e.contains("lower"), "{e}");
}

#[test]
fn boundary_constraint_on_a_fixed_value() {
    let e = descent(radau(), true, |p| {
        p.add_boundary_constraint("x", Loc::Final, Bound::equals(10.0), None);
    });
    assert_names(&e, "x");
    assert!(e.contains("fixed"), "{e}");
}

#[test]
fn boundary_constraint_lower_above_upper() {
    let e = descent(radau(), true, |p| {
        p.add_boundary_constraint("v", Loc::Final, Bound::between(2.0, 1.0), None);
    });
    assert_names(&e, "v");
}

#[test]
fn boundary_constraint_on_an_unknown_name() {
    let e = descent(radau(), true, |p| {
        p.add_boundary_constraint("speed", Loc::Final, Bound::lower(1.0), None);
    });
    assert_names(&e, "speed");
}

#[test]
fn ode_input_that_is_not_a_phase_variable() {
    // The ODE reads `g`, but the phase has no parameter `g`.
    let e = descent(radau(), false, |_| {});
    assert_names(&e, "g");
    assert!(e.contains("parameter"), "{e}");
}
