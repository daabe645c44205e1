//! `dymos run --recovery`: the attempts of a failed solve are printed and in the JSON;
//! `--recovery off` solves once; a bad value is refused with the accepted forms.

use serde_json::Value;
use std::process::{Command, Output};

fn dymos(args: &[&str]) -> Output {
    let cwd = std::env::temp_dir().join(format!("dymos-cli-recovery-{}", std::process::id()));
    std::fs::create_dir_all(&cwd).expect("a scratch directory");
    Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(args)
        .current_dir(&cwd)
        .output()
        .expect("the dymos binary runs")
}

fn json(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "not JSON ({e}): {}\n{}",
            String::from_utf8_lossy(&o.stdout),
            String::from_utf8_lossy(&o.stderr)
        )
    })
}

/// Three iterations are too few for any attempt: every retry is listed, all failed.
#[test]
fn a_failed_solve_lists_its_attempts_and_off_solves_once() {
    let base = ["run", "brachistochrone", "--max-iter", "3", "--no-files"];
    let o = dymos(&[&base[..], &["--json", "-"]].concat());
    let j = json(&o);
    assert_eq!(j["status"], "iteration_limit", "{j}");
    let attempts = j["attempts"].as_array().unwrap();
    assert!(attempts.len() > 1, "{attempts:?}");
    assert_eq!(attempts[0]["attempt"], "first attempt");
    assert!(attempts.iter().all(|a| a["status"] != "optimal"));
    assert_eq!(attempts.iter().filter(|a| a["kept"] == true).count(), 1);

    let o = dymos(&[&base[..], &["--recovery", "off", "--json", "-"]].concat());
    let j = json(&o);
    assert_eq!(j["attempts"].as_array().unwrap().len(), 1, "{j}");

    // The text output prints the table.
    let o = dymos(&base);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(
        out.contains("recovery") && out.contains("L-BFGS Hessian from the guess"),
        "{out}"
    );
}

#[test]
fn a_bad_recovery_value_is_refused_with_the_forms() {
    let o = dymos(&["run", "brachistochrone", "--recovery", "lbfgs"]);
    assert_ne!(o.status.code(), Some(0));
    let err = String::from_utf8_lossy(&o.stderr);
    for part in ["--recovery", "lbfgs", "hessian", "backend=<name>"] {
        assert!(err.contains(part), "'{err}' lacks '{part}'");
    }
}
