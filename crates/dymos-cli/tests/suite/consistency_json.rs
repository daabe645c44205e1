//! The consistency check's result in `dymos run --json` and the summary table (issue 14):
//! per phase the largest relative simulation error, its state, the tolerance and the
//! verdict (`consistent`, `refuted`, `not_checked` with the reason).
//!
//! The refuted case is `x' = x + u`, `x(0) = 1`, `u` in [0, 1], over a fixed 4 s,
//! minimize `x(4)`, as a problem file on Radau with one segment of order 3: its
//! collocated optimum is x(4) = 34.333333 where the ODE gives exp(4) = 54.59815, a
//! relative error 0.5902373796 at t = 4 (numpy/scipy, the script in
//! crates/dymos/tests/suite/consistency.rs); on 10 segments the error is 2.18e-5.

use crate::common;
use serde_json::Value;

/// The growth problem on `segments` Radau segments of order 3.
pub(crate) fn growth(segments: usize) -> String {
    format!(
        r#"name = "growth"
description = "x' = x + u from x(0) = 1 over 4 s, minimize x(4)"

[[phase]]
name = "grow"
transcription = "radau"
segments = {segments}
order = 3

[phase.time]
fix_initial = true
fix_duration = true
initial = 0.0
duration = 4.0

[phase.ode]
outputs = [{{ name = "xdot", expr = "x + u" }}]

[phase.states.x]
rate_source = "xdot"
fix_initial = true
guess = [1.0, 50.0]

[phase.controls.u]
lower = 0.0
upper = 1.0
guess = [0.5, 0.5]

[objective]
name = "grow.x"
loc = "final"
"#
    )
}

/// `dymos run ARGS --json - --no-files`, its exit code and JSON.
fn run_json(dir: &std::path::Path, args: &[&str]) -> (Option<i32>, Value, String) {
    let mut all = vec!["run"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--json", "-", "--no-files"]);
    let o = common::dymos_in(dir, &all);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let v: Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("dymos {all:?}: not JSON ({e}); stderr: {err}"));
    (o.status.code(), v, err)
}

/// The one phase entry of `v`'s consistency object, checked for every field.
fn only_phase(v: &Value) -> &Value {
    let phases = v["consistency"]["phases"].as_array().expect("phases");
    assert_eq!(phases.len(), 1, "{v:#}");
    let p = &phases[0];
    for key in [
        "phase",
        "verdict",
        "max_error",
        "state",
        "time",
        "tolerance",
        "reason",
    ] {
        assert!(p.get(key).is_some(), "'{key}' missing: {p:#}");
    }
    p
}

#[test]
fn the_brachistochrone_is_consistent_in_the_json() {
    let dir = common::scratch("consistency-json-brach");
    let (code, v, err) = run_json(&dir, &["brachistochrone", "-q"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(v["consistency"]["verdict"], "consistent", "{v:#}");
    let p = only_phase(&v);
    assert_eq!(p["phase"], "phase0");
    assert_eq!(p["verdict"], "consistent");
    assert_eq!(p["tolerance"].as_f64(), Some(5e-2));
    assert!(p["reason"].is_null(), "{p:#}");
    let e = p["max_error"].as_f64().expect("a number");
    assert!(e > 0.0 && e < 5e-2, "{e}");
    let state = p["state"].as_str().expect("a state");
    assert!(["x", "y", "v"].contains(&state), "{state}");
}

#[test]
fn a_coarse_grid_the_simulation_refutes_is_refuted_in_the_json_and_the_table() {
    let dir = common::scratch("consistency-json-coarse");
    std::fs::write(dir.join("growth.toml"), growth(1)).expect("write");
    // Without the refinement passes: the refuted solve itself, not optimal (exit 2).
    let (code, v, err) = run_json(
        &dir,
        &[
            "growth.toml",
            "--recovery",
            "off",
            "--consistency-passes",
            "0",
        ],
    );
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(v["status"], "inconsistent");
    assert_eq!(v["consistency"]["verdict"], "refuted", "{v:#}");
    let p = only_phase(&v);
    assert_eq!((&p["phase"], &p["state"]), (&"grow".into(), &"x".into()));
    assert_eq!(p["verdict"], "refuted");
    // numpy/scipy (the module's note): 0.5902373796 at t = 4; the check integrates at
    // rtol 1e-6.
    let e = p["max_error"].as_f64().expect("a number");
    assert!((e - 0.5902373796).abs() < 3e-5, "{e}");
    assert_eq!(p["time"].as_f64(), Some(4.0));
    // The summary table (on stderr beside a JSON stdout) says it too, and the warning.
    assert!(
        err.contains("consistency   refuted (largest simulation error 5.902e-1 on grow.x"),
        "{err}"
    );
    assert!(err.contains("warning: the solver reports success"), "{err}");
}

#[test]
fn by_default_the_refuted_grid_is_refined_and_the_attempts_say_so() {
    let dir = common::scratch("consistency-json-refined");
    std::fs::write(dir.join("growth.toml"), growth(1)).expect("write");
    let (code, v, err) = run_json(&dir, &["growth.toml", "--recovery", "off"]);
    assert_eq!(code, Some(0), "{err}");
    assert_eq!(v["status"], "optimal");
    assert_eq!(v["consistency"]["verdict"], "consistent", "{v:#}");
    // One segment of order 6 (numpy, crates/dymos/tests/suite/consistency_refine.rs).
    let obj = v["objective"].as_f64().expect("a number");
    assert!((obj - 54.60231381055522).abs() < 1e-6, "{obj}");
    let attempts = v["attempts"].as_array().expect("attempts");
    assert_eq!(attempts.len(), 2, "{attempts:?}");
    assert_eq!(attempts[0]["kept"], false);
    assert_eq!(attempts[1]["kept"], true);
    let what = attempts[1]["attempt"].as_str().expect("text");
    assert!(what.contains("grid of 'grow' refined"), "{what}");
    assert!(err.contains("--consistency-passes 0"), "{err}");
}

#[test]
fn a_fine_grid_of_the_same_problem_is_consistent() {
    let dir = common::scratch("consistency-json-fine");
    std::fs::write(dir.join("growth.toml"), growth(10)).expect("write");
    let (code, v, err) = run_json(&dir, &["growth.toml", "--recovery", "off"]);
    assert_eq!(code, Some(0), "{err}");
    let p = only_phase(&v);
    assert_eq!(p["verdict"], "consistent", "{p:#}");
    // numpy/scipy: 2.18256e-5 (the default check's integrator adds its own ~1e-6).
    let e = p["max_error"].as_f64().expect("a number");
    assert!((e - 2.18256e-5).abs() < 5e-6, "{e}");
}

#[test]
fn a_failed_solve_is_not_checked_and_says_why() {
    let dir = common::scratch("consistency-json-failed");
    let (code, v, err) = run_json(
        &dir,
        &[
            "brachistochrone",
            "-q",
            "--max-iter",
            "2",
            "--recovery",
            "off",
        ],
    );
    assert_eq!(code, Some(2), "{err}");
    assert_eq!(v["status"], "iteration_limit");
    assert_eq!(v["consistency"]["verdict"], "not_checked");
    let p = only_phase(&v);
    assert_eq!(p["verdict"], "not_checked");
    assert!(
        p["max_error"].is_null() && p["tolerance"].is_null(),
        "{p:#}"
    );
    let why = p["reason"].as_str().expect("a reason");
    assert!(why.contains("did not converge"), "{why}");
}

#[test]
fn a_plain_nlp_has_no_consistency() {
    let dir = common::scratch("consistency-json-nlp");
    let (code, v, err) = run_json(&dir, &["sellar", "-q"]);
    assert_eq!(code, Some(0), "{err}");
    assert!(v["consistency"].is_null(), "{v:#}");
}
