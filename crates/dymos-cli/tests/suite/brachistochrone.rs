//! Acceptance of the README's main job, `dymos run brachistochrone`: the known answer on
//! both transcriptions and two grids through `--json -`, the live iteration log, and the
//! timeseries CSV.
//!
//! Known answer (known-answers.md): t_f = 1.8016 s. Boundary conditions of the problem:
//! x from 0 to 10 m, y from 10 to 5 m.

use serde_json::Value;
use std::path::Path;

use crate::common;
use common::{dymos_in, scratch};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// The acceptance command of issue 3 for one grid; returns the JSON summary.
fn solve(transcription: &str, segments: &str) -> Value {
    let dir = scratch(&format!("{transcription}-{segments}"));
    let args = [
        "run",
        "brachistochrone",
        "--transcription",
        transcription,
        "--segments",
        segments,
        "--order",
        "3",
        "--json",
        "-",
    ];
    let o = dymos_in(&dir, &args);
    assert_eq!(o.status.code(), Some(0), "{args:?}:\n{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: stdout is not JSON ({e}):\n{}", text(&o.stdout)));
    let _ = std::fs::remove_dir_all(&dir);
    v
}

fn check_known_answer(transcription: &str, segments: &str) {
    let v = solve(transcription, segments);
    let what = format!("{transcription} {segments}x3");
    assert_eq!(v["status"], "optimal", "{what}: {v}");
    let t_f = v["values"]["t_f"].as_f64().expect("values.t_f");
    assert!((t_f - 1.8016).abs() < 1e-3, "{what}: t_f = {t_f}");
    let iters = v["iterations"].as_u64().expect("iterations");
    assert!(iters <= 20, "{what}: {iters} iterations");
    assert_eq!(v["hessian"], "exact", "{what}");
}

#[test]
fn radau_10x3() {
    check_known_answer("radau", "10");
}

#[test]
fn gauss_lobatto_10x3() {
    check_known_answer("gauss-lobatto", "10");
}

#[test]
fn radau_50x3() {
    check_known_answer("radau", "50");
}

#[test]
fn gauss_lobatto_50x3() {
    check_known_answer("gauss-lobatto", "50");
}

/// A CSV file as (header, columns), every row checked to have the header's width.
fn read_csv(path: &Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let body = std::fs::read_to_string(path).expect("the CSV is readable");
    let mut lines = body.lines();
    let header: Vec<String> = lines
        .next()
        .expect("a header line")
        .split(',')
        .map(str::to_string)
        .collect();
    let mut cols = vec![Vec::new(); header.len()];
    for (r, line) in lines.enumerate() {
        let cells: Vec<&str> = line.split(',').collect();
        assert_eq!(cells.len(), header.len(), "row {r} of {}", path.display());
        for (c, cell) in cells.iter().enumerate() {
            let x: f64 = cell
                .parse()
                .unwrap_or_else(|_| panic!("row {r}, column {}: '{cell}'", header[c]));
            cols[c].push(x);
        }
    }
    (header, cols)
}

fn column<'a>(header: &[String], cols: &'a [Vec<f64>], prefix: &str) -> &'a [f64] {
    let k = header
        .iter()
        .position(|h| h == prefix || h.starts_with(&format!("{prefix} [")))
        .unwrap_or_else(|| panic!("no column {prefix} in {header:?}"));
    &cols[k]
}

#[test]
fn the_main_job_writes_the_timeseries_csv() {
    let dir = scratch("csv");
    let o = dymos_in(&dir, &["run", "brachistochrone"]);
    let out = text(&o.stdout);
    assert_eq!(o.status.code(), Some(0), "{out}\n{}", text(&o.stderr));
    let path = dir.join("dymos_out/brachistochrone/timeseries.csv");
    assert!(
        out.contains("dymos_out/brachistochrone/timeseries.csv"),
        "the output names the CSV:\n{out}"
    );
    // The live log: a header, then one line per iteration, before the summary.
    let log_at = out.find("inf_pr").expect("an iteration log");
    assert!(log_at < out.find("status").expect("a summary"), "{out}");
    let (header, cols) = read_csv(&path);
    let n = cols[0].len();
    assert!(n > 10, "{n} rows");
    assert!(cols.iter().all(|c| c.len() == n));
    for name in ["phase0.x", "phase0.y", "phase0.v", "phase0.theta"] {
        column(&header, &cols, name);
    }
    let t = column(&header, &cols, "phase0.time");
    assert_eq!(t[0], 0.0);
    assert!(
        t.windows(2).all(|w| w[1] >= w[0]),
        "time is monotone: {t:?}"
    );
    assert!((t[n - 1] - 1.8016).abs() < 1e-3, "t_f = {}", t[n - 1]);
    let (x, y) = (
        column(&header, &cols, "phase0.x"),
        column(&header, &cols, "phase0.y"),
    );
    assert!(x[0].abs() < 1e-9 && (x[n - 1] - 10.0).abs() < 1e-6, "{x:?}");
    assert!(
        (y[0] - 10.0).abs() < 1e-9 && (y[n - 1] - 5.0).abs() < 1e-6,
        "{y:?}"
    );
    assert!(
        header.iter().any(|h| h == "phase0.x [m]"),
        "units in the header: {header:?}"
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn out_and_no_files() {
    let dir = scratch("out");
    let o = dymos_in(
        &dir,
        &["run", "brachistochrone", "--out", "elsewhere", "-q"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert_eq!(text(&o.stdout).lines().count(), 1, "{}", text(&o.stdout));
    assert!(dir.join("elsewhere/timeseries.csv").is_file());
    assert!(!dir.join("dymos_out").exists());
    let o = dymos_in(&dir, &["run", "brachistochrone", "--no-files"]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(!dir.join("dymos_out").exists(), "--no-files writes nothing");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn plot_writes_png_and_svg_for_every_variable() {
    let dir = scratch("plot");
    let o = dymos_in(
        &dir,
        &["run", "brachistochrone", "--plot", "plots", "--no-files"],
    );
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    assert!(text(&o.stdout).contains("plots"), "{}", text(&o.stdout));
    for var in ["x", "y", "v", "theta"] {
        let png = std::fs::read(dir.join(format!("plots/{var}.png"))).expect("a PNG");
        assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n", "{var}.png");
        assert!(png.len() > 10_000, "{var}.png: {} bytes", png.len());
        let svg = std::fs::read_to_string(dir.join(format!("plots/{var}.svg"))).expect("an SVG");
        assert!(svg.contains("<svg") && svg.contains("<circle"), "{var}.svg");
    }
    let x = std::fs::read_to_string(dir.join("plots/x.svg")).unwrap();
    assert!(
        x.contains("x [m]") && x.contains("time [s]"),
        "units on the axes"
    );
    // --plot on a problem without a timeseries is misuse, named as such.
    let o = dymos_in(&dir, &["run", "hs071", "--plot", "plots"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        text(&o.stderr).contains("no timeseries"),
        "{}",
        text(&o.stderr)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn report_is_one_self_contained_html_file() {
    let dir = scratch("report");
    let o = dymos_in(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--report",
            "out/report.html",
            "--no-files",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let html = std::fs::read_to_string(dir.join("out/report.html")).expect("the report");
    assert!(html.starts_with("<!DOCTYPE html>") && html.trim_end().ends_with("</html>"));
    for part in [
        "Summary",
        "Time",
        "Iterations",
        "Timeseries",
        "t_f",
        "primal infeasibility",
    ] {
        assert!(html.contains(part), "the report lacks {part}");
    }
    // The convergence plot and one plot per timeseries variable (at least x, y, v, theta),
    // inline.
    let svgs = html.matches("<svg").count();
    assert!(svgs >= 5, "{svgs} inline SVGs");
    // Nothing to fetch: no scripts, no external files.
    for external in ["<script", "src=", "<link", "url("] {
        assert!(!html.contains(external), "the report refers to {external}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
