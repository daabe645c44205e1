//! `dymos run FILE.toml` and `dymos check FILE.toml` end to end: the shipped examples
//! solve through the binary to the built-ins' answers, overrides (`--set`, `--KEY VALUE`)
//! reach the posed problem, `check` sizes the NLP without solving, and a mistake in a file
//! exits with code 1 and an error naming the file, the line and the key.

use crate::common;
use common::{dymos_in, scratch};
use serde_json::Value;
use std::path::PathBuf;

fn example(name: &str) -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/problems")
        .join(name)
        .display()
        .to_string()
}

/// `dymos <args> --json -` in a scratch directory: exit code 0 and the JSON.
fn json(dir: &str, args: &[&str]) -> Value {
    let cwd = scratch(dir);
    let mut all = args.to_vec();
    all.extend(["--json", "-"]);
    let o = dymos_in(&cwd, &all);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{all:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_slice(&o.stdout).expect("stdout is JSON")
}

#[test]
fn run_solves_the_brachistochrone_file() {
    let f = example("brachistochrone.toml");
    let v = json("pf-run", &["run", &f, "--no-files", "-q"]);
    assert_eq!(v["status"], "optimal");
    let tf = v["values"]["phase0.t_f"].as_f64().expect("t_f");
    assert!((tf - 1.801603).abs() < 1e-4, "{v}");
    assert_eq!(v["problem"], "brachistochrone");
}

#[test]
fn overrides_reach_the_problem() {
    let f = example("brachistochrone.toml");
    let base = json("pf-set", &["check", &f]);
    // Radau 10 x 3 (the file): 40 nodes; 20 x 3 by --set and by the built-ins' --segments.
    let set = json(
        "pf-set",
        &["check", &f, "--set", "phases.phase0.segments=20"],
    );
    let flag = json("pf-set", &["check", &f, "--segments", "20"]);
    let n = |v: &Value| v["n_vars"].as_u64().expect("n_vars");
    assert!(n(&set) > n(&base), "{set} vs {base}");
    assert_eq!(n(&set), n(&flag));
    // The states' design values grow by 3 per node (x, y, v) and theta's by 3 per segment
    // (10 more segments of 3 nodes each): 10 * 3 * (3 + 1) = 120 more.
    assert_eq!(n(&set) - n(&base), 120, "{set} vs {base}");
}

#[test]
fn check_prints_the_nlp_size_without_solving() {
    let cwd = scratch("pf-check");
    let o = dymos_in(&cwd, &["check", &example("cannonball.toml")]);
    let text = String::from_utf8_lossy(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{text}");
    for part in [
        "variables",
        "constraints",
        "nonzeros",
        "ascent",
        "descent",
        "not solved",
    ] {
        assert!(text.contains(part), "{part}: {text}");
    }
}

#[test]
fn a_mistake_in_a_file_exits_1_naming_file_line_and_key() {
    let cwd = scratch("pf-bad");
    let text = std::fs::read_to_string(example("brachistochrone.toml")).expect("example");
    let bad = text.replacen("rate_source = \"xdot\"", "rate_source = \"xdto\"", 1);
    let line = bad[..bad.find("xdto").expect("mutated")]
        .matches('\n')
        .count()
        + 1;
    let path = cwd.join("bad.toml");
    std::fs::write(&path, bad).expect("write");
    for cmd in ["run", "check"] {
        let o = dymos_in(&cwd, &[cmd, path.to_str().expect("utf-8")]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(1), "{cmd}: {err}");
        assert!(
            err.contains(&format!("bad.toml:{line}:"))
                && err.contains("phases.phase0.states.x.rate_source")
                && err.contains("did you mean 'xdot'"),
            "{cmd}: {err}"
        );
    }
}

#[test]
fn set_on_a_builtin_problem_is_refused() {
    let cwd = scratch("pf-builtin");
    let o = dymos_in(&cwd, &["run", "brachistochrone", "--set", "segments=5"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stderr).contains("--set applies to problem files"));
}

#[test]
fn simulate_runs_on_a_file() {
    let f = example("double_integrator.toml");
    let v = json("pf-sim", &["run", &f, "--no-files", "-q", "--simulate"]);
    let xf = v["values"]["phase0.x_f"].as_f64().expect("x_f");
    assert!((xf - 0.25).abs() < 1e-4, "{v}");
    let err = v["values"]["sim_max_err"].as_f64().expect("sim_max_err");
    assert!(err < 1e-6, "{v}");
}
