//! The library's run call ([`dymos::run_problem`]): the objective with its user-facing sign,
//! and the same solver settings by default as the `dymos` command.

use dymos::run::{IterationCallback, RunSettings};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, default_solver};
use dymos_problems::brachistochrone::grid_with_defaults;
use dymos_problems::{RunOptions, by_name, double_integrator, length_constrained};
use std::sync::{Arc, Mutex};

#[test]
fn a_maximization_reports_the_maximum_everywhere() {
    // The double integrator maximizes x_f (objective scaler -1): x_f = 0.25, bang-bang
    // (known-answers.md). The solver minimizes -x_f; the result, the observers and the
    // history report +0.25.
    let mut oc =
        double_integrator::problem(double_integrator::default_grid(), DerivMode::Auto).unwrap();
    let seen = Arc::new(Mutex::new(Vec::new()));
    let sink = seen.clone();
    let settings = RunSettings::new().on_iteration(IterationCallback::new(move |st| {
        sink.lock().unwrap().push(st.objective);
        true
    }));
    let r = dymos::run_problem(&mut oc, &settings).unwrap();
    assert!(r.is_success(), "{}", r.status);
    assert!((r.objective - 0.25).abs() < 1e-6, "{}", r.objective);
    let last = *seen.lock().unwrap().last().unwrap();
    assert!((last - 0.25).abs() < 1e-6, "last observed objective {last}");
    let h = r.history.last().unwrap().objective;
    assert!((h - 0.25).abs() < 1e-6, "last history objective {h}");
}

#[test]
fn the_cannonball_range_is_reported_positive_in_metres() {
    // Dymos' multi-phase cannonball maximizes the range with scaler -1/1000: 3183.25 m
    // (known-answers.md); the solver sees -3.18325.
    let s = by_name("cannonball")
        .unwrap()
        .run(&RunOptions::default())
        .unwrap();
    assert!(s.status.is_success(), "{}", s.status);
    assert!((s.objective - 3183.25).abs() < 0.05, "{}", s.objective);
    let h = s.history.last().unwrap().objective;
    assert!((h - 3183.25).abs() < 0.05, "last history objective {h}");
}

#[test]
fn the_library_solves_with_the_commands_settings_by_default() {
    // The length-constrained brachistochrone (t_f = 1.8768 s, paper Example 3) takes a
    // different number of iterations with and without the collocation defaults
    // (BENCHMARKS.md: 18 without, 10 with); the run call, OptimalControlProblem::run_driver
    // and the built-in (the `dymos` command's path) must all take the same path.
    // The built-in's grid: Radau 50x3, uncompressed.
    let grid = || grid_with_defaults(&RunOptions::default(), 50, false).unwrap();
    let oc = || length_constrained::problem(grid(), DerivMode::Auto).unwrap();
    let mut a = oc();
    let ra = dymos::run_problem(&mut a, &RunSettings::new()).unwrap();
    let mut b = oc();
    let rb = b
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    let builtin = by_name("length-constrained-brachistochrone")
        .unwrap()
        .run(&RunOptions::default())
        .unwrap();
    let mut c = oc();
    let rc = dymos::run_problem(&mut c, &RunSettings::new().collocation_defaults(false)).unwrap();
    assert!(ra.is_success() && rb.status().is_success() && rc.is_success());
    assert_eq!(ra.iterations, rb.solution.iterations);
    assert_eq!(ra.iterations, builtin.iterations);
    assert_ne!(
        ra.iterations, rc.iterations,
        "the collocation defaults change the path (else this test checks nothing)"
    );
    for t_f in [ra.objective, rb.objective, rc.objective] {
        assert!((t_f - 1.8768).abs() < 1e-3, "t_f = {t_f}");
    }
}
