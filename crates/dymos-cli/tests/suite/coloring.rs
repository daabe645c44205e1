//! End-to-end tests of `dymos coloring` and of the coloring cache.

use serde_json::Value;
use std::path::{Path, PathBuf};

use crate::common;
use common::{dymos_in, scratch};

const LCB: &str = "length-constrained-brachistochrone";

/// A fresh scratch directory for one test.
/// Run and parse stdout as JSON; also return stderr.
fn json(cwd: &Path, args: &[&str]) -> (Value, String) {
    let o = dymos_in(cwd, args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(0), "dymos {args:?} failed:\n{err}");
    let v = serde_json::from_slice(&o.stdout).unwrap_or_else(|e| {
        panic!(
            "stdout of dymos {args:?} is not JSON ({e}):\n{}",
            String::from_utf8_lossy(&o.stdout)
        )
    });
    (v, err)
}

fn colors(v: &Value) -> (u64, u64) {
    (
        v["colors"]["fwd"].as_u64().expect("fwd colors"),
        v["colors"]["rev"].as_u64().expect("rev colors"),
    )
}

fn cache_files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|r| r.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    files.retain(|p| {
        p.file_name()
            .is_some_and(|n| n.to_string_lossy().starts_with("coloring-"))
    });
    files
}

#[test]
fn the_plot_is_a_png_and_the_colors_are_those_of_the_run() {
    let d = scratch("coloring-plot");
    let png = d.join("lcb.png");
    let png_s = png.to_string_lossy().into_owned();
    let (c, _) = json(
        &d,
        &[
            "coloring",
            LCB,
            "--plot",
            &png_s,
            "--json",
            "-",
            "--no-coloring-cache",
        ],
    );
    let bytes = std::fs::read(&png).expect("the PNG was written");
    assert!(bytes.len() > 10_000, "{} bytes", bytes.len());
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    // The paper's 50x3 Radau sizes (section III.C): 746 design variables, 697 responses.
    assert_eq!(
        (c["ncols"].as_u64(), c["nrows"].as_u64()),
        (Some(746), Some(697))
    );
    let (f, r) = colors(&c);
    assert!(f + r <= 21, "bidirectional {f} + {r} > 21 (Dymos 1.15)");
    let (run, _) = json(
        &d,
        &[
            "run",
            LCB,
            "--derivatives",
            "bidirectional",
            "--json",
            "-",
            "--no-files",
        ],
    );
    assert_eq!(colors(&run), (f, r));
    assert_eq!(run["status"], "optimal");
    let per = run["totals"]["per_jacobian_s"]
        .as_f64()
        .expect("per Jacobian");
    let evals = run["totals"]["evaluations"].as_f64().expect("evaluations");
    let total = run["totals"]["time_s"].as_f64().expect("time in totals");
    assert!(evals >= 1.0 && (per * evals - total).abs() <= 1e-9 * total.max(1.0));
    assert!(run["time_s"]["sparsity"].as_f64().is_some_and(|t| t > 0.0));
    let svg = d.join("lcb.svg");
    let (_, _) = json(
        &d,
        &[
            "coloring",
            LCB,
            "--segments",
            "10",
            "--plot",
            &svg.to_string_lossy(),
            "--json",
            "-",
        ],
    );
    let text = std::fs::read_to_string(&svg).expect("the SVG was written");
    assert!(text.starts_with("<svg") && text.contains("solves per Jacobian"));
}

#[test]
fn the_cache_is_reused_and_a_bad_file_is_ignored_with_a_warning() {
    let d = scratch("coloring-cache");
    let out = d.join("out");
    let out_s = out.to_string_lossy().into_owned();
    let args = [
        "coloring",
        LCB,
        "--segments",
        "12",
        "--out",
        &out_s,
        "--json",
        "-",
    ];
    let (cold, _) = json(&d, &args);
    assert_eq!(cold["coloring_source"], "computed");
    let files = cache_files(&out);
    assert_eq!(files.len(), 1, "{files:?}");
    let (warm, _) = json(&d, &args);
    assert!(
        warm["coloring_source"]
            .as_str()
            .is_some_and(|s| s.starts_with("cached")),
        "{}",
        warm["coloring_source"]
    );
    assert_eq!(colors(&warm), colors(&cold));

    // Colors that do not recover the pattern, under the right key and fingerprint: every
    // forward and every reverse color merged into one (with one forward color, as the sparse
    // control interpolation gives here, merging the columns alone would change nothing).
    let mut file: Value =
        serde_json::from_str(&std::fs::read_to_string(&files[0]).unwrap()).unwrap();
    for key in ["col_colors", "row_colors"] {
        for c in file[key].as_array_mut().unwrap() {
            if c.as_i64() != Some(-1) {
                *c = 0.into();
            }
        }
    }
    assert!(
        file["row_colors"]
            .as_array()
            .unwrap()
            .iter()
            .any(|c| c.as_i64() == Some(0)),
        "the corruption must merge reverse colors"
    );
    std::fs::write(&files[0], file.to_string()).unwrap();
    let (bad, err) = json(&d, &args);
    assert!(
        err.contains("warning: ignoring the coloring cache file"),
        "{err}"
    );
    assert_eq!(bad["coloring_source"], "computed");
    assert_eq!(colors(&bad), colors(&cold));

    // Not JSON at all: also ignored, and rewritten.
    std::fs::write(&files[0], "{ not json").unwrap();
    let (_, err) = json(&d, &args);
    assert!(err.contains("not JSON"), "{err}");
    let (again, _) = json(&d, &args);
    assert!(
        again["coloring_source"]
            .as_str()
            .is_some_and(|s| s.starts_with("cached"))
    );

    // A different pattern (another grid) is another key.
    let mut other = args.to_vec();
    other[3] = "13";
    let (o, _) = json(&d, &other);
    assert_eq!(o["coloring_source"], "computed");
    assert_eq!(cache_files(&out).len(), 2);

    // Disabled: computed, and nothing new written.
    let mut off = args.to_vec();
    off[3] = "14";
    off.push("--no-coloring-cache");
    let (n, _) = json(&d, &off);
    assert_eq!(n["coloring_source"], "computed");
    assert_eq!(cache_files(&out).len(), 2);
}
