//! End-to-end tests of the `dymos` binary: known answers through `--json -`, exit codes and
//! error messages.

use serde_json::Value;
use std::process::{Command, Output};

/// Run the binary in a scratch directory, so the files a run writes stay out of the source
/// tree.
fn dymos(args: &[&str]) -> Output {
    let cwd = std::env::temp_dir().join(format!("dymos-cli-tests-{}", std::process::id()));
    std::fs::create_dir_all(&cwd).expect("a scratch directory");
    Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(args)
        .current_dir(&cwd)
        .output()
        .expect("the dymos binary runs")
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Run with `--json -`, check the exit code and that stdout is one JSON object.
fn run_json(args: &[&str]) -> Value {
    let mut all = vec!["run"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--json", "-"]);
    let o = dymos(&all);
    assert_eq!(
        o.status.code(),
        Some(0),
        "dymos {all:?} failed:\n{}",
        stderr(&o)
    );
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout of dymos {all:?} is not pure JSON ({e}):\n{}",
            String::from_utf8_lossy(&o.stdout)
        )
    })
}

fn objective(v: &Value) -> f64 {
    v["objective"].as_f64().expect("objective is a number")
}

#[test]
fn list_names_every_problem_and_its_options() {
    let o = dymos(&["list"]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8_lossy(&o.stdout);
    for name in ["hs071", "paraboloid", "sellar", "--mda", "--partials"] {
        assert!(text.contains(name), "list lacks {name}:\n{text}");
    }
}

#[test]
fn solvers_lists_the_default() {
    let o = dymos(&["solvers"]);
    assert_eq!(o.status.code(), Some(0));
    let text = String::from_utf8_lossy(&o.stdout);
    assert!(text.contains("(default)"), "{text}");
}

#[test]
fn hs071_json_has_the_known_answer_and_all_keys() {
    let v = run_json(&["hs071"]);
    assert_eq!(v["status"], "optimal");
    assert!((objective(&v) - 17.0140173).abs() < 1e-6, "{v}");
    for key in [
        "problem",
        "status",
        "objective",
        "iterations",
        "n_vars",
        "n_cons",
        "colors",
        "time_s",
        "solver",
        "derivatives",
        "hessian",
        "values",
    ] {
        assert!(v.get(key).is_some(), "JSON lacks '{key}': {v}");
    }
    assert_eq!(v["problem"], "hs071");
    assert_eq!(v["n_vars"], 4);
    assert_eq!(v["n_cons"], 2);
    assert!(v["colors"]["fwd"].is_u64() && v["colors"]["rev"].is_u64());
    for t in ["setup", "coloring", "solve", "total"] {
        assert!(
            v["time_s"][t].as_f64().is_some_and(|x| x >= 0.0),
            "time_s.{t}: {v}"
        );
    }
    assert!((v["values"]["x1"].as_f64().unwrap() - 1.0).abs() < 1e-5);
}

#[test]
fn sellar_json_has_the_known_answer() {
    let v = run_json(&["sellar"]);
    assert_eq!(v["status"], "optimal");
    assert!((objective(&v) - 3.18339).abs() < 1e-4, "{v}");
    assert!(
        (v["values"]["z1"].as_f64().unwrap() - 1.9776).abs() < 1e-3,
        "{v}"
    );
}

#[test]
fn paraboloid_in_reverse_mode() {
    let v = run_json(&["paraboloid", "--derivatives", "rev"]);
    assert_eq!(v["status"], "optimal");
    assert_eq!(v["derivatives"], "rev");
    assert!((objective(&v) + 82.0 / 3.0).abs() < 1e-6, "{v}");
}

#[test]
fn every_derivative_mode_gives_the_same_sellar_optimum() {
    let modes = [
        "auto",
        "fwd",
        "rev",
        "fwd-uncolored",
        "rev-uncolored",
        "bidirectional",
    ];
    let reference = objective(&run_json(&["sellar", "--derivatives", "auto"]));
    for mode in modes {
        let v = run_json(&["sellar", "--derivatives", mode]);
        assert_eq!(v["status"], "optimal", "{mode}: {v}");
        assert!(
            (objective(&v) - reference).abs() < 1e-8,
            "{mode}: {} vs {reference}",
            objective(&v)
        );
        assert!((objective(&v) - 3.18339).abs() < 1e-4, "{mode}: {v}");
    }
}

#[test]
fn sellar_problem_options_reach_the_problem() {
    let v = run_json(&["sellar", "--mda", "nlbgs", "--partials=analytic"]);
    assert_eq!(v["status"], "optimal");
    assert!((objective(&v) - 3.18339).abs() < 1e-4, "{v}");
}

#[test]
fn limited_memory_hessian_is_reported() {
    let v = run_json(&["hs071", "--hessian", "lbfgs", "--max-iter", "200"]);
    assert!(
        v["hessian"].as_str().unwrap().starts_with("limited-memory"),
        "{v}"
    );
    assert!((objective(&v) - 17.0140173).abs() < 1e-5, "{v}");
}

#[test]
fn each_compiled_in_solver_solves_hs071() {
    let o = dymos(&["solvers"]);
    let text = String::from_utf8_lossy(&o.stdout).into_owned();
    for line in text.lines() {
        let name = line.split_whitespace().next().unwrap();
        let v = run_json(&["hs071", "--solver", name]);
        assert_eq!(v["solver"], name);
        assert!((objective(&v) - 17.0140173).abs() < 1e-6, "{name}: {v}");
    }
}

#[test]
fn json_to_a_file_and_human_output_to_stdout() {
    let path = std::env::temp_dir().join(format!("dymos-cli-test-{}.json", std::process::id()));
    let p = path.to_str().unwrap();
    let o = dymos(&["run", "paraboloid", "--json", p]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("status") && out.contains("optimal") && out.contains("iter"),
        "{out}"
    );
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    std::fs::remove_file(&path).ok();
    assert_eq!(v["problem"], "paraboloid");
}

#[test]
fn iteration_limit_prints_the_summary_and_exits_2() {
    let o = dymos(&["run", "sellar", "--max-iter", "1", "--json", "-"]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON even when not converged");
    assert_eq!(v["status"], "iteration_limit");
    assert!(
        stderr(&o).contains("iteration_limit"),
        "the table goes to stderr: {}",
        stderr(&o)
    );
}

#[test]
fn unknown_problem_exits_1_naming_the_problems() {
    let o = dymos(&["run", "nosuch"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("nosuch")
            && e.contains("hs071")
            && e.contains("sellar")
            && e.contains("paraboloid"),
        "{e}"
    );
}

#[test]
fn unknown_option_exits_1_naming_the_valid_options() {
    let o = dymos(&["run", "sellar", "--segments", "10"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(
        e.contains("--segments") && e.contains("--mda") && e.contains("--partials"),
        "{e}"
    );
    let o = dymos(&["run", "hs071", "--mda", "newton"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(stderr(&o).contains("no options"), "{}", stderr(&o));
}

#[test]
fn bad_values_exit_1() {
    for args in [
        &["run", "sellar", "--mda", "jacobi"][..],
        &["run", "sellar", "--derivatives", "sideways"],
        &["run", "sellar", "--tol", "-1"],
        &["run", "sellar", "--max-iter", "many"],
        &["run", "sellar", "--mda"],
        &["run"],
        &["frobnicate"],
    ] {
        let o = dymos(args);
        assert_eq!(o.status.code(), Some(1), "{args:?}: {}", stderr(&o));
        assert!(!stderr(&o).contains("panicked"), "{args:?}: {}", stderr(&o));
    }
}

#[test]
fn unknown_solver_exits_1() {
    let o = dymos(&["run", "hs071", "--solver", "nosuch"]);
    assert_eq!(o.status.code(), Some(1));
    let e = stderr(&o);
    assert!(e.contains("nosuch"), "{e}");
}

#[test]
fn quiet_prints_one_line() {
    let o = dymos(&["run", "paraboloid", "-q"]);
    assert_eq!(o.status.code(), Some(0));
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(out.lines().count(), 1, "{out}");
    assert!(out.contains("optimal"));
}

#[test]
fn help_exits_0() {
    let o = dymos(&["run", "--help"]);
    assert_eq!(o.status.code(), Some(0));
    assert!(String::from_utf8_lossy(&o.stdout).contains("--derivatives"));
}

#[test]
fn brachistochrone_takes_generic_problem_options() {
    for transcription in ["radau", "gauss-lobatto"] {
        let v = run_json(&[
            "brachistochrone",
            "--transcription",
            transcription,
            "--segments",
            "8",
        ]);
        assert_eq!(v["status"], "optimal", "{transcription}: {v}");
        let t_f = v["values"]["t_f"].as_f64().expect("t_f is reported");
        assert!((t_f - 1.8016).abs() < 1e-3, "{transcription}: t_f = {t_f}");
        let ts = v["timeseries"]
            .as_object()
            .expect("an optimal-control run has a timeseries");
        assert!(
            ts.values()
                .all(|c| c.as_array().is_some_and(|a| !a.is_empty())),
            "{v}"
        );
    }
    let o = dymos(&["run", "brachistochrone", "--segments", "many"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("segments"), "{}", stderr(&o));
}

#[test]
fn refine_meets_the_tolerance_on_hyper_sensitive_and_brachistochrone() {
    // The published optimum (the closed form of x'' = 2x; tests/suite/refine.rs of
    // dymos-problems derives it).
    let v = run_json(&["hyper-sensitive", "--refine", "--no-files"]);
    assert!((objective(&v) - 1.67309).abs() < 1e-4, "{v}");
    assert!(
        v["values"]["refine_max_err"].as_f64().unwrap() <= 1e-6,
        "{v}"
    );
    assert!(v["values"]["refine_passes"].as_f64().unwrap() >= 2.0, "{v}");
    let v = run_json(&[
        "brachistochrone",
        "--refine",
        "--refine-tol",
        "1e-5",
        "--refine-method",
        "ph",
        "--no-files",
    ]);
    assert!((objective(&v) - 1.8016).abs() < 1e-3, "{v}");
    assert!(
        v["values"]["refine_max_err"].as_f64().unwrap() <= 1e-5,
        "{v}"
    );
    // The human output has the table of passes.
    let o = dymos(&["run", "hyper-sensitive", "--refine", "--no-files"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("grid refinement") && out.contains("Converged"),
        "{out}"
    );
    let o = dymos(&["run", "hyper-sensitive", "--refine", "--refine-method", "x"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
}

#[test]
fn a_refused_backend_option_is_named_with_the_backends_reason() {
    if !String::from_utf8_lossy(&dymos(&["solvers"]).stdout).contains("pounce") {
        return; // the refusals below are pounce's
    }
    // Accepted when set, refused when the solve starts: pounce implements FERAL and MA57.
    let o = dymos(&[
        "run",
        "hs071",
        "--solver",
        "pounce",
        "--option",
        "linear_solver=mumps",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("'linear_solver'") && e.contains("not implemented") && !e.contains("(options)"),
        "{e}"
    );
    // Refused when set: an unknown name.
    let o = dymos(&["run", "hs071", "--solver", "pounce", "--option", "foo=bar"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(e.contains("'foo'") && e.contains("Unknown option"), "{e}");
    // A malformed --option.
    let o = dymos(&["run", "hs071", "--option", "foo"]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    assert!(stderr(&o).contains("NAME=VALUE"), "{}", stderr(&o));
}

#[test]
fn a_maximization_shows_the_maximum_in_the_table_the_log_and_the_json() {
    // The double integrator maximizes x_f = 0.25 (known-answers.md).
    let v = run_json(&["double-integrator", "--no-files"]);
    assert!((objective(&v) - 0.25).abs() < 1e-6, "{v}");
    let o = dymos(&["run", "double-integrator", "--no-files"]);
    assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
    let out = String::from_utf8_lossy(&o.stdout);
    let row = out
        .lines()
        .find(|l| l.starts_with("objective "))
        .expect("an objective row");
    let shown: f64 = row.split_whitespace().nth(1).unwrap().parse().unwrap();
    assert!((shown - 0.25).abs() < 1e-6, "{row}");
    // The last line of the iteration log: `iter objective ...`.
    let last = out
        .lines()
        .take_while(|l| !l.starts_with("problem "))
        .filter(|l| {
            l.split_whitespace()
                .next()
                .is_some_and(|w| w.parse::<usize>().is_ok())
        })
        .last()
        .expect("an iteration log");
    let logged: f64 = last.split_whitespace().nth(1).unwrap().parse().unwrap();
    assert!((logged - 0.25).abs() < 1e-6, "{last}");
    assert!(out.contains("status        optimal"), "{out}");
}
