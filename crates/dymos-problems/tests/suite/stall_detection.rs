//! The stall detection of `run_problem` (on by default, SOLVER_NOTES.md finding 8) leaves
//! solves that converge untouched: the reference problems reach their known answers in the
//! same iterations with it on and off.
//!
//! Known answers (known-answers.md): brachistochrone t_f = 1.8016 s (13 iterations with
//! the defaults), cannonball range 3183.25 m, min-time climb about 324.06 s, energy climb
//! 281.10 s.

use dymos::OptimalControlProblem;
use dymos::grid::{GridSpec, Transcription};
use dymos::run::RunSettings;
use dymos_model::DerivMode;
use dymos_problems::{RunOptions, brachistochrone, cannonball, energy_climb, min_time_climb};

/// Solve a fresh problem with the defaults, stall detection on or off: (objective,
/// iterations).
fn run(build: &dyn Fn() -> OptimalControlProblem, stall: bool) -> (f64, usize) {
    let mut oc = build();
    let mut s = RunSettings::new();
    if !stall {
        s = s.stall_detection(None);
    }
    let r = dymos::run_problem(&mut oc, &s).unwrap();
    assert!(r.is_success(), "{}", r.status);
    (r.objective, r.iterations)
}

fn same_with_and_without(
    name: &str,
    build: &dyn Fn() -> OptimalControlProblem,
    known: f64,
    rtol: f64,
) -> usize {
    let (on, off) = (run(build, true), run(build, false));
    println!(
        "{name}: {:.7} in {} iterations (stall detection on), {:.7} in {} (off)",
        on.0, on.1, off.0, off.1
    );
    assert_eq!(on, off, "{name}");
    assert!(
        (on.0.abs() - known).abs() <= rtol * known,
        "{name}: {}",
        on.0
    );
    on.1
}

#[test]
fn brachistochrone_is_unchanged() {
    let grid = brachistochrone::grid_from(&RunOptions::default()).unwrap();
    let build = || brachistochrone::problem(grid.clone(), DerivMode::Auto).unwrap();
    assert_eq!(
        same_with_and_without("brachistochrone", &build, 1.8016031, 1e-6),
        13
    );
}

#[test]
fn cannonball_is_unchanged() {
    let build = || {
        cannonball::problem(
            GridSpec::new(Transcription::Radau, 5, 3),
            GridSpec::new(Transcription::GaussLobatto, 5, 3),
            DerivMode::Auto,
        )
        .unwrap()
    };
    same_with_and_without("cannonball", &build, 3183.2541, 1e-6);
}

#[test]
fn climbs_are_unchanged() {
    let o = RunOptions::default();
    let grid = min_time_climb::grid_from(&o).unwrap();
    let build = || min_time_climb::problem(grid.clone(), DerivMode::Auto).unwrap();
    same_with_and_without("min-time-climb", &build, 324.0596, 1e-6);
    let grid = GridSpec::new(Transcription::Radau, 50, 3);
    let build = || energy_climb::problem(grid.clone(), DerivMode::Auto).unwrap();
    same_with_and_without("energy-climb", &build, 281.1010, 1e-6);
}
