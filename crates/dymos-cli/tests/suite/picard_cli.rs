//! `dymos run brachistochrone --transcription picard-shooting`: the known answer
//! (known-answers.md: t_f = 1.801603 s) forward on CGL nodes and backward on LGL nodes, with
//! the grid from `--segments`, `--nodes-per-seg`, `--grid-type` and `--solve-segments`; bad
//! values and options of other transcriptions are refused naming them.

use serde_json::Value;

use crate::common;
use common::{dymos_in, refused_naming, scratch};

fn solve(name: &str, extra: &[&str]) -> Value {
    let dir = scratch(name);
    let mut args = vec![
        "run",
        "brachistochrone",
        "--transcription",
        "picard-shooting",
    ];
    args.extend_from_slice(extra);
    args.extend_from_slice(&["--json", "-"]);
    let o = dymos_in(&dir, &args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{args:?}:\n{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON on stdout");
    let _ = std::fs::remove_dir_all(&dir);
    v
}

#[test]
fn picard_shooting_reaches_the_known_answer_forward_and_backward() {
    for (name, extra) in [
        (
            "picard-fwd",
            &["--segments", "10", "--nodes-per-seg", "10"][..],
        ),
        (
            "picard-bwd",
            &[
                "--segments",
                "10",
                "--nodes-per-seg",
                "10",
                "--grid-type",
                "lgl",
                "--solve-segments",
                "backward",
            ][..],
        ),
    ] {
        let v = solve(name, extra);
        assert_eq!(v["status"], "optimal", "{name}: {v}");
        let t_f = v["values"]["t_f"].as_f64().expect("values.t_f");
        assert!((t_f - 1.801603).abs() < 1e-4, "{name}: t_f = {t_f}");
    }
}

#[test]
fn bad_picard_options_are_refused_naming_them() {
    let dir = scratch("picard-bad");
    let b = ["run", "brachistochrone", "--no-files"];
    let with = |more: &[&'static str]| -> Vec<&'static str> {
        b.iter().copied().chain(more.iter().copied()).collect()
    };
    refused_naming(
        &dir,
        &with(&[
            "--transcription",
            "picard-shooting",
            "--solve-segments",
            "sideways",
        ]),
        &["solve-segments", "sideways"],
    );
    refused_naming(
        &dir,
        &with(&["--nodes-per-seg", "5"]),
        &["'--nodes-per-seg'", "picard-shooting", "'radau'"],
    );
    refused_naming(
        &dir,
        &with(&["--transcription", "picard-shooting", "--order", "5"]),
        &["'--order'", "'picard-shooting'"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}
