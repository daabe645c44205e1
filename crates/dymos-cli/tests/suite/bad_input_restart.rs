//! `--restart` from files that cannot be restarted from (issue 14, "Bad input, found by
//! trying"): a file that is not a recording, a recording of a problem without timeseries,
//! a recording of another problem; each refused with exit code 1 naming the file and the
//! problems, before any solve. A recording of the same problem on another grid restarts.
//!
//! Cases: 5 (refused: 4; accepted: 1).

use crate::common;
use common::{dymos_in, refused_naming, scratch};

fn ok(dir: &std::path::Path, args: &[&str]) {
    let o = dymos_in(dir, args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
}

#[test]
fn restarts_that_cannot_fit_are_refused_naming_the_file_and_the_problems() {
    let dir = scratch("bad-restart-kinds");
    std::fs::write(dir.join("notes.txt"), "my notes\n".repeat(40)).unwrap();
    ok(
        &dir,
        &["run", "hs071", "--no-files", "-q", "--record", "h.db"],
    );
    ok(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--no-files",
            "-q",
            "--segments",
            "4",
            "--record",
            "b.db",
        ],
    );
    let cases: &[(&[&str], &[&str])] = &[
        (
            &[
                "run",
                "brachistochrone",
                "--no-files",
                "--restart",
                "notes.txt",
            ],
            &[
                "--restart",
                "notes.txt",
                "not a dymos-rs case recording",
                "--record",
            ],
        ),
        (
            &["run", "brachistochrone", "--no-files", "--restart", "h.db"],
            &["--restart", "h.db", "'hs071'", "not of 'brachistochrone'"],
        ),
        (
            &[
                "run",
                "brachistochrone-vector",
                "--no-files",
                "--restart",
                "b.db",
            ],
            &[
                "--restart",
                "b.db",
                "'brachistochrone'",
                "not of 'brachistochrone-vector'",
            ],
        ),
        (
            &["run", "hs071", "--no-files", "--restart", "b.db"],
            &["--restart", "b.db", "'brachistochrone'", "not of 'hs071'"],
        ),
    ];
    for (args, parts) in cases {
        let err = refused_naming(&dir, args, parts);
        assert!(!err.contains("setting up"), "the solve started: {err}");
    }
}

#[test]
fn a_recording_of_the_same_problem_on_another_grid_restarts_to_the_known_answer() {
    let dir = scratch("restart-other-grid");
    ok(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--no-files",
            "-q",
            "--segments",
            "4",
            "--record",
            "b.db",
        ],
    );
    let o = dymos_in(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--no-files",
            "--segments",
            "10",
            "--restart",
            "b.db",
            "--json",
            "-",
        ],
    );
    assert_eq!(
        o.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // Dymos' brachistochrone: t_f = 1.8016 s.
    let t_f = v["values"]["t_f"].as_f64().unwrap();
    assert!((t_f - 1.8016).abs() < 1e-3, "t_f = {t_f}");
}
