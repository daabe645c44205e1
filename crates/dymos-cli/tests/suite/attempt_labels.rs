//! How the attempts of a run are named outside the run (issue 14): the recording
//! (`--record`) labels each solve as the run's attempts list it, and the report's
//! attempts paragraph (`--report`) says why the run made more than one solve: a failure
//! retried, a refuted solve refined, or a multi-start, never "the first solve failed"
//! when it did not.
//!
//! The refined run is the growth problem of consistency_json.rs (`x' = x + u` on one
//! Radau segment of order 3): its first solve ends optimal, the explicit simulation
//! refutes it (error 0.590, numpy), and one refinement pass (order 6, 7 nodes) confirms it.

use crate::common::{dymos_in, scratch};
use crate::consistency_json::growth;
use dymos_recorder::CaseReader;
use serde_json::Value;
use std::path::Path;

/// `dymos run ARGS --no-files --json -` in `dir` with the report written to
/// `dir/report.html`: the JSON summary and the report's attempts paragraph (the text of
/// its `<p>`).
fn run_with_report(dir: &Path, args: &[&str]) -> (Value, String) {
    let report = dir.join("report.html");
    let report_s = report.to_str().expect("a UTF-8 path");
    let mut all = vec!["run"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--no-files", "--json", "-", "--report", report_s]);
    let o = dymos_in(dir, &all);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    let v: Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("dymos {all:?}: not JSON ({e}); stderr: {err}"));
    let html = std::fs::read_to_string(&report).expect("the report is written");
    let para = html
        .split("<h2>Attempts</h2>")
        .nth(1)
        .and_then(|s| s.split("<p>").nth(1))
        .and_then(|s| s.split("</p>").next())
        .unwrap_or_else(|| panic!("no attempts paragraph in the report:\n{html}"))
        .to_string();
    (v, para)
}

/// The statuses of the JSON's attempts.
fn statuses(v: &Value) -> Vec<String> {
    v["attempts"]
        .as_array()
        .expect("attempts")
        .iter()
        .map(|a| a["status"].as_str().expect("a status").to_string())
        .collect()
}

#[test]
fn the_recording_labels_a_refinement_pass_as_the_attempts_list_it() {
    let dir = scratch("labels-record");
    std::fs::write(dir.join("growth.toml"), growth(1)).expect("write");
    let db = dir.join("cases.db");
    let db_s = db.to_str().expect("a UTF-8 path");
    let args = [
        "run",
        "growth.toml",
        "--recovery",
        "off",
        "--no-files",
        "--record",
        db_s,
        "--json",
        "-",
    ];
    let o = dymos_in(&dir, &args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let listed: Vec<&str> = v["attempts"]
        .as_array()
        .expect("attempts")
        .iter()
        .map(|a| a["attempt"].as_str().expect("text"))
        .collect();
    let r = CaseReader::open(&db).expect("the recording opens");
    let recorded = r.attempts().expect("the attempts table");
    let labels: Vec<&str> = recorded.iter().map(|a| a.description.as_str()).collect();
    assert_eq!(labels, listed);
    assert_eq!(
        labels,
        [
            "first attempt",
            "grid of 'grow' refined (7 nodes) from the refined solution"
        ]
    );
    // Each solve's iterations are under its own attempt, each counted from 0.
    let its = r.iterations().expect("the iterations");
    for k in 0..2 {
        assert_eq!(
            its.iter().find(|it| it.attempt == k).map(|it| it.iter),
            Some(0),
            "attempt {k}"
        );
    }
}

#[test]
fn the_report_says_a_refuted_solve_was_refined_not_that_it_failed() {
    let dir = scratch("labels-report-refined");
    std::fs::write(dir.join("growth.toml"), growth(1)).expect("write");
    let (v, para) = run_with_report(&dir, &["growth.toml", "--recovery", "off"]);
    assert_eq!(statuses(&v), ["optimal", "optimal"]);
    assert_eq!(
        para,
        "The explicit simulation refuted a successful solve, so the grid of the refuted \
         phases was refined and the problem solved again from the refined solution (1 \
         refinement pass). The result above is the kept attempt's."
    );
}

#[test]
fn the_report_says_a_failed_solve_was_retried() {
    let dir = scratch("labels-report-retried");
    let (v, para) = run_with_report(
        &dir,
        &[
            "brachistochrone",
            "--max-iter",
            "3",
            "--recovery",
            "hessian@guess",
        ],
    );
    assert_eq!(statuses(&v), ["iteration_limit", "iteration_limit"]);
    assert!(
        para.starts_with("A solve failed, so it was retried"),
        "{para}"
    );
    assert!(
        !para.contains("multi-start") && !para.contains("refuted"),
        "{para}"
    );
}

#[test]
fn the_report_says_a_multi_start_was_made_and_a_failure_only_if_one_was() {
    let dir = scratch("labels-report-multistart");
    let (v, para) = run_with_report(
        &dir,
        &["brachistochrone", "--multi-start", "1", "--seed", "3"],
    );
    assert!(
        para.starts_with(
            "The problem was solved from the guess and from 1 start drawn around it \
             (multi-start), and the best verified success kept."
        ),
        "{para}"
    );
    // The guess's solve succeeds (13 iterations, the reference run): a failure is named
    // only when an attempt failed.
    let st = statuses(&v);
    assert_eq!(st[0], "optimal", "{st:?}");
    let failed = st.iter().any(|s| s != "optimal" && s != "acceptable");
    assert_eq!(para.contains("A solve failed"), failed, "{st:?}: {para}");
}
