//! Every flag of `dymos run` on a problem file, each checked by what it produces, on the
//! shipped brachistochrone (examples/problems/brachistochrone.toml, Radau 10x3): the
//! known answer t_f = 1.8016 s (known-answers.md; 1.801603 at a tight tolerance) is
//! reached under every flag, and each flag's file is written and parses.

use crate::common;
use common::{dymos_in, scratch};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Brachistochrone t_f (known-answers.md), and the tolerance of a 10x3 Radau grid.
const T_F: f64 = 1.801603;
const TOL: f64 = 1e-4;

fn brachistochrone() -> String {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/problems/brachistochrone.toml")
        .display()
        .to_string()
}

/// `dymos run FILE args` in `cwd`, expecting exit code `code`.
fn run_in(cwd: &Path, args: &[&str], code: i32) -> std::process::Output {
    let f = brachistochrone();
    let mut all = vec!["run", f.as_str()];
    all.extend_from_slice(args);
    let o = dymos_in(cwd, &all);
    assert_eq!(
        o.status.code(),
        Some(code),
        "{all:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// `dymos run FILE args --json -`: the JSON, after exit code 0.
fn json_in(cwd: &Path, args: &[&str]) -> Value {
    let mut all = args.to_vec();
    all.extend(["--json", "-"]);
    serde_json::from_slice(&run_in(cwd, &all, 0).stdout).expect("stdout is JSON")
}

fn t_f(v: &Value) -> f64 {
    v["values"]["phase0.t_f"].as_f64().expect("phase0.t_f")
}

/// The CSV at `path`: its header cells and rows of numbers.
fn csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let header = lines
        .next()
        .expect("a header")
        .split(',')
        .map(|c| c.trim_matches('"').to_string())
        .collect();
    let rows = lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| l.split(',').map(|c| c.parse().expect("a number")).collect())
        .collect();
    (header, rows)
}

/// The column of `header` that starts with `name`.
fn column(header: &[String], rows: &[Vec<f64>], name: &str) -> Vec<f64> {
    let k = header
        .iter()
        .position(|h| h.starts_with(name))
        .unwrap_or_else(|| panic!("no column {name} in {header:?}"));
    rows.iter().map(|r| r[k]).collect()
}

#[test]
fn json_to_a_file_holds_the_summary() {
    let dir = scratch("pff-json");
    let path = dir.join("out.json");
    run_in(
        &dir,
        &["--no-files", "-q", "--json", path.to_str().unwrap()],
        0,
    );
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&path).expect("written"))
        .expect("the file is JSON");
    assert_eq!(v["status"], "optimal");
    assert_eq!(v["problem"], "brachistochrone");
    assert!((t_f(&v) - T_F).abs() < TOL, "{v}");
    // The timeseries ends at the file's fixed end point (x, y) = (10, 5).
    let last = |n: &str| {
        v["timeseries"][n]
            .as_array()
            .unwrap()
            .last()
            .unwrap()
            .clone()
    };
    assert!((last("phase0.x").as_f64().unwrap() - 10.0).abs() < 1e-8);
    assert!((last("phase0.y").as_f64().unwrap() - 5.0).abs() < 1e-8);
}

#[test]
fn simulate_writes_the_simulated_states() {
    let dir = scratch("pff-sim");
    let out = dir.join("out");
    let v = json_in(&dir, &["-q", "--simulate", "--out", out.to_str().unwrap()]);
    assert!((t_f(&v) - T_F).abs() < TOL, "{v}");
    let err = v["values"]["sim_max_err"].as_f64().expect("sim_max_err");
    assert!(err < 1e-3, "{v}");
    let (h, rows) = csv(&out.join("simulation.csv"));
    // The simulated end point is the file's (10, 5) to the grid's accuracy.
    let x = column(&h, &rows, "phase0.x");
    let y = column(&h, &rows, "phase0.y");
    assert!((x.last().unwrap() - 10.0).abs() < 1e-2, "{x:?}");
    assert!((y.last().unwrap() - 5.0).abs() < 1e-2, "{y:?}");
    // Energy is conserved along the simulated path: v = sqrt(2 g (10 - y)).
    let vel = column(&h, &rows, "phase0.v");
    for (v, y) in vel.iter().zip(&y) {
        let want = (2.0 * 9.80665 * (10.0 - y)).sqrt();
        assert!((v - want).abs() < 1e-6, "v {v} vs {want}");
    }
}

#[test]
fn refine_reports_its_passes_and_error() {
    let dir = scratch("pff-refine");
    let v = json_in(
        &dir,
        &["--no-files", "-q", "--refine", "--refine-tol", "1e-4"],
    );
    assert!((t_f(&v) - T_F).abs() < TOL, "{v}");
    let err = v["values"]["refine_max_err"]
        .as_f64()
        .expect("refine_max_err");
    assert!(err <= 1e-4, "{v}");
    assert!(v["values"]["refine_passes"].as_f64().expect("passes") >= 1.0);
}

#[test]
fn plot_writes_a_png_and_an_svg_per_variable() {
    let dir = scratch("pff-plot");
    let plots = dir.join("plots");
    run_in(
        &dir,
        &["--no-files", "-q", "--plot", plots.to_str().unwrap()],
        0,
    );
    let files: Vec<PathBuf> = std::fs::read_dir(&plots)
        .expect("the plot directory")
        .map(|e| e.unwrap().path())
        .collect();
    let ext = |e: &str| {
        files
            .iter()
            .filter(|p| p.extension().is_some_and(|x| x == e))
            .cloned()
            .collect::<Vec<_>>()
    };
    let (png, svg) = (ext("png"), ext("svg"));
    // x, y, v, theta at least.
    assert!(png.len() >= 4 && png.len() == svg.len(), "{files:?}");
    for p in &png {
        let bytes = std::fs::read(p).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", p.display());
    }
    for p in &svg {
        let text = std::fs::read_to_string(p).unwrap();
        assert!(
            text.contains("<svg") && text.trim_end().ends_with("</svg>"),
            "{}",
            p.display()
        );
    }
    assert!(
        svg.iter()
            .any(|p| p.file_name().unwrap().to_string_lossy().contains("theta")),
        "{svg:?}"
    );
}

#[test]
fn report_writes_an_html_page_with_the_answer() {
    let dir = scratch("pff-report");
    let path = dir.join("report.html");
    run_in(
        &dir,
        &["--no-files", "-q", "--report", path.to_str().unwrap()],
        0,
    );
    let html = std::fs::read_to_string(&path).expect("written");
    assert!(
        html.starts_with("<!DOCTYPE html>") || html.starts_with("<html"),
        "{}",
        &html[..80]
    );
    assert!(html.trim_end().ends_with("</html>"));
    for part in ["brachistochrone", "phase0.t_f", "1.8016", "<svg"] {
        assert!(html.contains(part), "the report lacks {part}");
    }
}

#[test]
fn record_then_restart_from_the_recording() {
    let dir = scratch("pff-record");
    let db = dir.join("cases.db");
    let db_s = db.to_str().unwrap();
    let cold = json_in(&dir, &["--no-files", "--record", db_s]);
    // The recording holds the problem's iterations and its final timeseries.
    let o = dymos_in(&dir, &["cases", db_s, "--case", "final", "--json", "-"]);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let fin: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let ts = fin["final"]["timeseries"].as_array().expect("timeseries");
    assert!(!ts.is_empty(), "{fin}");
    let o = dymos_in(&dir, &["cases", db_s, "--json", "-"]);
    let all: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    let n = all["iterations"].as_array().expect("iterations").len() as u64;
    assert_eq!(n, cold["iterations"].as_u64().unwrap() + 1, "{all}");
    // Restarted on a finer grid from the recording: the same answer in fewer iterations.
    let warm = json_in(&dir, &["--no-files", "--segments", "20", "--restart", db_s]);
    let fresh = json_in(&dir, &["--no-files", "--segments", "20"]);
    assert!((t_f(&warm) - T_F).abs() < TOL, "{warm}");
    let it = |v: &Value| v["iterations"].as_u64().unwrap();
    assert!(
        it(&warm) < it(&fresh),
        "restart {} vs cold {}",
        it(&warm),
        it(&fresh)
    );
}

#[test]
fn derivative_modes_reach_the_same_answer() {
    let dir = scratch("pff-deriv");
    let mut seen = Vec::new();
    for mode in ["fwd", "rev", "fwd-uncolored"] {
        let v = json_in(&dir, &["--no-files", "-q", "--derivatives", mode]);
        assert_eq!(v["derivatives"], mode, "{v}");
        seen.push(t_f(&v));
    }
    assert!((seen[0] - T_F).abs() < TOL, "{seen:?}");
    for t in &seen {
        assert!((t - seen[0]).abs() < 1e-8, "{seen:?}");
    }
}

#[test]
fn solver_options_reach_the_solver() {
    let dir = scratch("pff-solver");
    // An iteration limit of 3 stops the solve: exit code 2, 3 iterations, not optimal.
    let o = run_in(
        &dir,
        &[
            "--no-files",
            "-q",
            "--recovery",
            "off",
            "--max-iter",
            "3",
            "--json",
            "-",
        ],
        2,
    );
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(v["iterations"], 3, "{v}");
    assert_ne!(v["status"], "optimal");
    // A loose tolerance and a backend option by its own name still solve.
    let v = json_in(
        &dir,
        &[
            "--no-files",
            "-q",
            "--tol",
            "1e-6",
            "--option",
            "mu_strategy=monotone",
        ],
    );
    assert_eq!(v["status"], "optimal");
    assert!((t_f(&v) - T_F).abs() < TOL, "{v}");
    // A backend option the backend does not know is refused, naming it.
    let o = run_in(
        &dir,
        &["--no-files", "-q", "--option", "no_such_option=1"],
        1,
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("no_such_option"));
}
