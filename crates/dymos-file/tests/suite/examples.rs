//! The shipped problem files reach the known answers of the Rust built-ins they mirror:
//! brachistochrone t_f = 1.801603 s (within 1e-4), cannonball range 3183.25 m (within
//! 1%), double integrator x_f = 0.25 m (bang-bang closed form, within 1e-4), and the
//! minimum-time climb 318-327 s (known-answers.md). Each file is posed and solved through
//! the library with the file's own settings.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

/// Solve example `name` with `sets`; the solved problem.
fn solve(name: &str, sets: &[&str]) -> dymos::OptimalControlProblem {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let f = ProblemFile::load(&example(name), &sets).unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let settings = f.run_settings().expect("settings");
    let r = dymos::run_problem(&mut oc, &settings).expect("the solve runs");
    assert!(r.status.is_success(), "{name}: {}", r.status);
    oc
}

#[test]
fn brachistochrone_reaches_the_known_time() {
    let oc = solve("brachistochrone.toml", &[]);
    let tf = oc.final_value("phase0", "time").unwrap();
    assert!((tf - 1.801603).abs() < 1e-4, "t_f = {tf}");
    // The end conditions of the file hold (x and y fixed at both ends).
    assert!((oc.final_value("phase0", "x").unwrap() - 10.0).abs() < 1e-9);
    assert!((oc.final_value("phase0", "y").unwrap() - 5.0).abs() < 1e-9);
}

#[test]
fn cannonball_reaches_the_known_range() {
    let oc = solve("cannonball.toml", &[]);
    let range = oc.final_value("descent", "r").unwrap();
    assert!((range / 3183.25 - 1.0).abs() < 0.01, "range = {range}");
    // The linkage: the descent starts where the ascent ends.
    for v in ["r", "h", "v", "gam", "time"] {
        let (a, d) = (
            oc.final_value("ascent", v).unwrap(),
            oc.initial_value("descent", v).unwrap(),
        );
        assert!((a - d).abs() < 1e-6 * (1.0 + a.abs()), "{v}: {a} vs {d}");
    }
    // The sizing expression fed the trajectory: the radius is inside its bounds and the
    // initial kinetic energy constraint (400 kJ) is active, as in Dymos' solution.
    let r = oc.problem().get_val("design.radius").unwrap()[0];
    assert!((0.01..=0.10).contains(&r), "radius {r}");
    let m = 7870.0 * 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
    let v0 = oc.initial_value("ascent", "v").unwrap();
    assert!(
        (0.5 * m * v0 * v0 / 4e5 - 1.0).abs() < 1e-5,
        "ke = {}",
        0.5 * m * v0 * v0
    );
}

#[test]
fn double_integrator_reaches_the_closed_form() {
    let oc = solve("double_integrator.toml", &[]);
    let xf = oc.final_value("phase0", "x").unwrap();
    assert!((xf - 0.25).abs() < 1e-4, "x_f = {xf}");
}

#[test]
fn an_override_changes_the_grid_and_the_answer_stays() {
    let oc = solve(
        "brachistochrone.toml",
        &[
            "phases.phase0.segments=20",
            "phases.phase0.transcription=gauss-lobatto",
        ],
    );
    // Gauss-Lobatto 20 x 3: 3 nodes in each segment (the file's Radau 10 x 3 has 40).
    assert_eq!(oc.timeseries("phase0", "time").unwrap().len(), 60);
    let tf = oc.final_value("phase0", "time").unwrap();
    assert!((tf - 1.801603).abs() < 1e-4, "t_f = {tf}");
}

#[test]
fn min_time_climb_reaches_the_known_time() {
    let oc = solve("min_time_climb.toml", &[]);
    let tf = oc.final_value("phase0", "time").unwrap();
    assert!((318.0..=327.0).contains(&tf), "t_f = {tf}");
    // The final conditions of the file hold.
    assert!((oc.final_value("phase0", "h").unwrap() - 20000.0).abs() < 1e-3);
    assert!((oc.final_value("phase0", "mach").unwrap() - 1.0).abs() < 1e-6);
}
