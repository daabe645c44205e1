//! `dymos run --multi-start K [--seed S]` (issue 14): every start's attempts are in the
//! JSON, numbered by start, one kept; the brachistochrone keeps its known answer
//! (t_f = 1.801603 s, Dymos' documentation); with `--refine` it is refused with the fix.

use serde_json::Value;
use std::process::{Command, Output};

fn dymos(args: &[&str]) -> Output {
    let cwd = std::env::temp_dir().join(format!("dymos-cli-multistart-{}", std::process::id()));
    std::fs::create_dir_all(&cwd).expect("a scratch directory");
    Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(args)
        .current_dir(&cwd)
        .output()
        .expect("the dymos binary runs")
}

#[test]
fn multi_start_lists_every_start_and_keeps_the_answer() {
    let o = dymos(&[
        "run",
        "brachistochrone",
        "--multi-start",
        "2",
        "--seed",
        "3",
        "--no-files",
        "--json",
        "-",
    ]);
    let j: Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}", String::from_utf8_lossy(&o.stderr)));
    assert_eq!(j["status"], "optimal", "{j}");
    let tf = j["objective"].as_f64().unwrap();
    assert!((tf - 1.801603).abs() < 1e-5, "{tf}");
    let attempts = j["attempts"].as_array().unwrap();
    let starts: Vec<u64> = attempts
        .iter()
        .map(|a| a["multi_start"].as_u64().unwrap())
        .collect();
    assert_eq!(starts.first(), Some(&0), "{starts:?}");
    assert_eq!(starts.last(), Some(&2), "{starts:?}");
    assert_eq!(attempts.iter().filter(|a| a["kept"] == true).count(), 1);

    // The text output prints the attempts of every start.
    let o = dymos(&["run", "brachistochrone", "--multi-start", "1", "--no-files"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("multi-start") && out.contains("start 1:"),
        "{out}"
    );
}

#[test]
fn multi_start_with_refine_is_refused() {
    let o = dymos(&[
        "run",
        "brachistochrone",
        "--multi-start",
        "2",
        "--refine",
        "--no-files",
    ]);
    assert_ne!(o.status.code(), Some(0));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(
        err.contains("multi-start") && err.contains("refine"),
        "{err}"
    );
}
