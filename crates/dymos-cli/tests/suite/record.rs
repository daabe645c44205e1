//! The case recorder end to end through the `dymos` binary: a solve killed mid-run leaves
//! every completed iteration; a finished run's final case holds the timeseries with units;
//! `dymos cases` shows them; `--restart` starts a finer grid from a coarse solution.

use dymos_recorder::CaseReader;
use serde_json::Value;
use std::path::Path;
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

use crate::common;
use common::{dymos_in, scratch};

/// A fresh scratch directory for one test.
fn ok(cwd: &Path, args: &[&str]) -> Output {
    let o = dymos_in(cwd, args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "dymos {args:?} failed:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

fn json(cwd: &Path, args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.extend_from_slice(&["--json", "-"]);
    serde_json::from_slice(&ok(cwd, &all).stdout).expect("stdout is JSON")
}

/// Brachistochrone, Radau: t_f = 1.8016 s (known-answers.md).
const T_F: f64 = 1.8016;

#[test]
fn a_killed_solve_leaves_every_completed_iteration() {
    let dir = scratch("record-kill");
    let db = dir.join("cases.db");
    // Min-time-climb Radau 300x3 to a tight tolerance: about 40 iterations and several
    // seconds (200x3 takes 3.3 s on the shared build machine).
    let mut child = Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args([
            "run",
            "min-time-climb",
            "--transcription",
            "radau",
            "--segments",
            "300",
            "--order",
            "3",
            "--tol",
            "1e-14",
            "--no-files",
            "-q",
            "--record",
        ])
        .arg(&db)
        .current_dir(&dir)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .spawn()
        .expect("the dymos binary starts");
    let t0 = Instant::now();
    let seen = loop {
        if let Some(status) = child.try_wait().expect("waiting on the child") {
            panic!("the solve ended ({status}) before 3 iterations were seen; pick a longer one");
        }
        let n = CaseReader::open(&db)
            .and_then(|r| r.iteration_count())
            .unwrap_or(0);
        if n >= 3 {
            break n;
        }
        assert!(
            t0.elapsed() < Duration::from_secs(300),
            "no 3 iterations in 300 s"
        );
        std::thread::sleep(Duration::from_millis(20));
    };
    child.kill().expect("SIGKILL");
    let status = child.wait().expect("the killed child is reaped");
    assert!(
        !status.success(),
        "the child was killed, not finished: {status}"
    );

    let r = CaseReader::open(&db).expect("the killed run's file opens");
    let its = r.iterations().expect("its iterations read");
    eprintln!(
        "killed after {:.2} s: {seen} iterations seen while running, {} in the file",
        t0.elapsed().as_secs_f64(),
        its.len()
    );
    assert!(its.len() >= seen, "{} < {seen}", its.len());
    let run = r.run_info().unwrap().expect("the run is recorded");
    assert_eq!(run.problem, "min-time-climb");
    for (k, it) in its.iter().enumerate() {
        assert_eq!(it.iter, k, "iterations are consecutive from 0");
        for (name, v) in [
            ("objective", it.objective),
            ("inf_pr", it.inf_pr),
            ("inf_du", it.inf_du),
            ("mu", it.mu),
            ("alpha_pr", it.alpha_pr),
            ("elapsed_s", it.elapsed_s),
        ] {
            assert!(v.is_finite(), "iteration {k}: {name} = {v}");
        }
        let x = it.x.as_ref().expect("the design variables are recorded");
        assert_eq!(x.len(), run.x_names.len());
        assert!(x.iter().all(|v| v.is_finite()), "iteration {k}: x");
        let g = it.g.as_ref().expect("the constraints are recorded");
        assert_eq!(g.len(), run.g_names.len());
        assert!(g.iter().all(|v| v.is_finite()), "iteration {k}: g");
    }
    assert!(its.windows(2).all(|w| w[1].elapsed_s >= w[0].elapsed_s));
    assert_eq!(
        r.final_case().unwrap(),
        None,
        "a killed run has no final case"
    );
}

#[test]
fn a_finished_run_records_the_timeseries_with_units_and_cases_shows_it() {
    let dir = scratch("record-final");
    let db = dir.join("cases.db");
    let db_s = db.to_str().unwrap();
    ok(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--simulate",
            "--no-files",
            "-q",
            "--record",
            db_s,
        ],
    );
    let r = CaseReader::open(&db).unwrap();
    let fin = r.final_case().unwrap().expect("a final case");
    assert!(fin.success, "{}", fin.status);
    let t_f = fin.values.iter().find(|(k, _)| k == "t_f").unwrap().1;
    assert!((t_f - T_F).abs() < 1e-3, "t_f = {t_f}");
    let col = |name: &str| {
        fin.timeseries
            .iter()
            .find(|c| c.name == name)
            .unwrap_or_else(|| panic!("no column {name}"))
    };
    let n = col("phase0.time").values.len();
    assert!(n > 10);
    for (name, units) in [
        ("phase0.time", "s"),
        ("phase0.x", "m"),
        ("phase0.y", "m"),
        ("phase0.v", "m/s"),
        ("phase0.theta", "deg"),
    ] {
        let c = col(name);
        assert_eq!(c.units.as_deref(), Some(units), "{name}");
        assert_eq!(c.values.len(), n, "{name}");
    }
    // The boundary conditions of the problem: from (0, 10) to x = 10, y = 5.
    let x = &col("phase0.x").values;
    let y = &col("phase0.y").values;
    assert!(x[0].abs() < 1e-9 && (x[n - 1] - 10.0).abs() < 1e-6);
    assert!((y[0] - 10.0).abs() < 1e-9 && (y[n - 1] - 5.0).abs() < 1e-6);
    assert!((col("phase0.time").values[n - 1] - t_f).abs() < 1e-9);
    assert!(
        !r.simulation().unwrap().is_empty(),
        "--simulate is recorded"
    );

    // The last iteration's recorded iterate is the solution: its duration is t_f.
    let run = r.run_info().unwrap().unwrap();
    let its = r.iterations().unwrap();
    assert_eq!(its.len(), fin.iterations + 1, "iterations 0..=n");
    let k = run
        .x_names
        .iter()
        .position(|s| s.contains("t_duration"))
        .expect("the duration is a design variable");
    let last_x = its.last().unwrap().x.as_ref().unwrap();
    assert!((last_x[k] - t_f).abs() < 1e-8, "{} vs {t_f}", last_x[k]);

    let text = String::from_utf8(ok(&dir, &["cases", db_s]).stdout).unwrap();
    for s in [
        "brachistochrone",
        "final case",
        "phase0.theta",
        "deg",
        "t_f",
    ] {
        assert!(text.contains(s), "`dymos cases` lacks {s}:\n{text}");
    }
    let table = String::from_utf8(ok(&dir, &["cases", db_s, "--iterations"]).stdout).unwrap();
    assert!(table.lines().count() > its.len(), "{table}");
    let v = json(&dir, &["cases", db_s, "--case", "final"]);
    let ts = v["final"]["timeseries"].as_array().unwrap();
    assert_eq!(ts.len(), fin.timeseries.len());
    let one = json(&dir, &["cases", db_s, "--case", "1"]);
    assert_eq!(one["iteration"]["iter"], 1);
    assert_eq!(
        one["iteration"]["x"].as_array().unwrap().len(),
        run.x_names.len()
    );

    let missing = dymos_in(&dir, &["cases", db_s, "--case", "9999"]);
    assert_eq!(missing.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("no iteration 9999"));
    let text_file = dir.join("notes.txt");
    std::fs::write(&text_file, "not a database\n".repeat(100)).unwrap();
    let foreign = dymos_in(&dir, &["cases", text_file.to_str().unwrap()]);
    assert_eq!(foreign.status.code(), Some(1));
    let err = String::from_utf8_lossy(&foreign.stderr);
    assert!(
        err.contains("notes.txt") && err.contains("not a dymos-rs case recording"),
        "{err}"
    );
}

#[test]
fn a_restart_from_a_coarse_recording_needs_fewer_iterations() {
    let dir = scratch("record-restart");
    let db = dir.join("coarse.db");
    let db_s = db.to_str().unwrap();
    ok(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--segments",
            "10",
            "--order",
            "3",
            "--no-files",
            "-q",
            "--record",
            db_s,
        ],
    );
    let fine = [
        "run",
        "brachistochrone",
        "--segments",
        "20",
        "--order",
        "3",
        "--no-files",
    ];
    let cold = json(&dir, &fine);
    let mut warm_args = fine.to_vec();
    warm_args.extend_from_slice(&["--restart", db_s]);
    let warm = json(&dir, &warm_args);
    let iters = |v: &Value| v["iterations"].as_u64().unwrap();
    let t_f = |v: &Value| v["values"]["t_f"].as_f64().unwrap();
    eprintln!(
        "brachistochrone 20x3: cold start {} iterations (t_f {}), restart from 10x3 {} iterations (t_f {})",
        iters(&cold),
        t_f(&cold),
        iters(&warm),
        t_f(&warm)
    );
    assert_eq!(warm["status"], cold["status"]);
    assert!((t_f(&warm) - t_f(&cold)).abs() < 1e-6);
    assert!((t_f(&warm) - T_F).abs() < 1e-3);
    assert!(
        iters(&warm) < iters(&cold),
        "restart {} vs cold {}",
        iters(&warm),
        iters(&cold)
    );

    // A recording without a final case, or of another problem, is refused with the reason.
    let bad = dymos_in(&dir, &["run", "hs071", "--no-files", "--restart", db_s]);
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("optimal-control"));
}

/// A run that retries records each attempt and keeps the iterations of every one: three
/// iterations are too few, so the first attempt and its L-BFGS retry both stop at the
/// limit, each with iterations 0..=3 (a recording of schema 1 kept only the retry's, which
/// replaced the first attempt's iterations of the same numbers).
#[test]
fn each_retry_attempt_is_marked_and_keeps_its_iterations() {
    let dir = scratch("record-attempts");
    let db = dir.join("cases.db");
    let db_s = db.to_str().unwrap();
    let run = [
        "run",
        "brachistochrone",
        "--max-iter",
        "3",
        "--recovery",
        "hessian@guess",
        "--no-files",
        "--quiet",
        "--record",
        db_s,
    ];
    let o = dymos_in(&dir, &run);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );

    let r = CaseReader::open(&db).unwrap();
    let attempts = r.attempts().unwrap();
    let what: Vec<&str> = attempts.iter().map(|a| a.description.as_str()).collect();
    assert_eq!(what, ["first attempt", "L-BFGS Hessian from the guess"]);
    let its: Vec<(usize, usize)> = r
        .iterations()
        .unwrap()
        .iter()
        .map(|it| (it.attempt, it.iter))
        .collect();
    let expected: Vec<(usize, usize)> = (0..2).flat_map(|a| (0..=3).map(move |i| (a, i))).collect();
    assert_eq!(its, expected);

    // `dymos cases` lists the attempts and numbers the cases across them.
    let j = json(&dir, &["cases", db_s]);
    assert_eq!(
        j["attempts"][1]["description"], "L-BFGS Hessian from the guess",
        "{j}"
    );
    assert_eq!(j["iterations"].as_array().unwrap().len(), 8, "{j}");
    let case = json(&dir, &["cases", db_s, "--case", "5"]);
    assert_eq!(
        (&case["iteration"]["attempt"], &case["iteration"]["iter"]),
        (&Value::from(1), &Value::from(1)),
        "{case}"
    );
    let text =
        String::from_utf8_lossy(&ok(&dir, &["cases", db_s, "--iterations"]).stdout).into_owned();
    assert!(
        text.contains("attempts      2 solves") && text.contains("case attempt"),
        "{text}"
    );
}
