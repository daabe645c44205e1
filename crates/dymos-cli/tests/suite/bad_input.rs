//! Bad command lines and files through the `dymos` binary (issue 14, "Bad input, found by
//! trying"): each is refused with exit code 1 and a message that names the option and the
//! path, output targets before any solving, and none is answered with a wrong result.
//!
//! Cases: 32 command lines in 9 tests (iteration counts and tolerances: 5; restart from a
//! directory or a missing file: 2; --record over other files: 4; unwritable or wrong-kind
//! targets: 15; `dymos cases` on killed runs and foreign files: 6).

use dymos_recorder::{CaseReader, CaseRecorder, RunInfo};
use std::path::Path;
use std::process::Output;

use crate::common;
use common::{dymos_in, scratch};

/// Run `dymos args` in `cwd`, expect misuse (exit 1), and return stderr.
fn refused(cwd: &Path, args: &[&str]) -> String {
    let o = dymos_in(cwd, args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "dymos {args:?}: {err}");
    err
}

/// Each of `parts` is in `text`.
fn names(text: &str, parts: &[&str]) {
    for p in parts {
        assert!(text.contains(p), "'{text}' lacks '{p}'");
    }
}

fn ok(cwd: &Path, args: &[&str]) -> Output {
    let o = dymos_in(cwd, args);
    assert_eq!(
        o.status.code(),
        Some(0),
        "dymos {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// A target refused before the solve: the message names the option and the path, and the
/// run never reached set-up (its "setting up" progress line is absent).
fn refused_before_solving(cwd: &Path, args: &[&str], parts: &[&str]) {
    let err = refused(cwd, args);
    names(&err, parts);
    assert!(!err.contains("setting up"), "the solve started: {err}");
}

#[test]
fn a_negative_or_fractional_max_iter_says_a_whole_number_is_needed() {
    let dir = scratch("bad-max-iter");
    for v in ["-1", "2.5", "many"] {
        let err = refused(&dir, &["run", "hs071", "--no-files", "--max-iter", v]);
        names(&err, &["--max-iter", "whole number", v]);
        assert!(
            !err.contains("-- -1"),
            "clap's tip that does not work: {err}"
        );
    }
    let err = refused(
        &dir,
        &["run", "hs071", "--refine", "--refine-max-passes", "-3"],
    );
    names(&err, &["--refine-max-passes", "whole number", "-3"]);
    // A negative tolerance reaches the check that names it (not clap's tip).
    let err = refused(&dir, &["run", "hs071", "--no-files", "--tol", "-1"]);
    names(&err, &["--tol", "positive"]);
}

#[test]
fn restart_from_a_directory_says_it_is_a_directory() {
    let dir = scratch("bad-restart-dir");
    let err = refused(
        &dir,
        &["run", "brachistochrone", "--no-files", "--restart", "."],
    );
    names(&err, &["--restart", "is a directory", "--record FILE"]);
    assert!(!err.contains("no such file"), "{err}");
    let err = refused(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--no-files",
            "--restart",
            "nope.db",
        ],
    );
    names(&err, &["--restart", "nope.db", "no such file"]);
}

#[test]
fn record_refuses_to_overwrite_a_file_that_is_not_a_recording_unless_forced() {
    let dir = scratch("bad-record-foreign");
    let notes = dir.join("notes.txt");
    let text = "my notes, not a recording\n".repeat(50);
    std::fs::write(&notes, &text).unwrap();
    let args = ["run", "hs071", "--no-files", "-q", "--record", "notes.txt"];
    refused_before_solving(&dir, &args, &["--record", "notes.txt", "--force"]);
    assert_eq!(std::fs::read_to_string(&notes).unwrap(), text, "file kept");
    // --force replaces it with a recording of the run.
    let mut forced = args.to_vec();
    forced.push("--force");
    ok(&dir, &forced);
    let r = CaseReader::open(&notes).expect("now a recording");
    assert_eq!(r.run_info().unwrap().unwrap().problem, "hs071");
    assert!(r.final_case().unwrap().is_some());
    // --force means nothing without --record.
    let err = refused(&dir, &["run", "hs071", "--no-files", "--force"]);
    names(&err, &["--force", "--record"]);
}

#[test]
fn record_replaces_an_existing_recording_as_dymos_does() {
    let dir = scratch("bad-record-again");
    let args = ["run", "hs071", "--no-files", "-q", "--record", "cases.db"];
    ok(&dir, &args);
    let first = CaseReader::open(dir.join("cases.db"))
        .unwrap()
        .run_info()
        .unwrap()
        .unwrap()
        .started_unix_s;
    std::thread::sleep(std::time::Duration::from_millis(20));
    ok(&dir, &args);
    let r = CaseReader::open(dir.join("cases.db")).unwrap();
    let second = r.run_info().unwrap().unwrap().started_unix_s;
    assert!(second > first, "the second run replaced the first");
    assert!(r.final_case().unwrap().is_some());
}

#[test]
fn output_targets_under_a_file_are_refused_before_solving() {
    let dir = scratch("bad-targets-under-file");
    std::fs::write(dir.join("afile"), "x").unwrap();
    let base = ["run", "brachistochrone", "-q"];
    for (option, path) in [
        ("--json", "afile/out.json"),
        ("--report", "afile/report.html"),
        ("--record", "afile/cases.db"),
        ("--plot", "afile/plots"),
        ("--out", "afile/sub/dir"),
    ] {
        let mut args = base.to_vec();
        args.extend([option, path]);
        if option != "--out" {
            args.push("--no-files");
        }
        refused_before_solving(&dir, &args, &[option, path, "afile is a file"]);
        assert!(!dir.join(path).exists());
    }
}

#[test]
fn a_file_where_a_directory_is_needed_and_the_reverse_are_refused_before_solving() {
    let dir = scratch("bad-targets-kind");
    std::fs::write(dir.join("plot.png"), "x").unwrap();
    std::fs::create_dir_all(dir.join("adir")).unwrap();
    let base = ["run", "brachistochrone", "-q", "--no-files"];
    let plot = [&base[..], &["--plot", "plot.png"]].concat();
    let err = refused(&dir, &plot);
    names(&err, &["--plot", "plot.png", "is a file, not a directory"]);
    assert!(!err.contains("setting up"), "{err}");
    for option in ["--json", "--report", "--record"] {
        let args = [&base[..], &[option, "adir"]].concat();
        refused_before_solving(&dir, &args, &[option, "adir", "is a directory"]);
    }
    let out = ["run", "brachistochrone", "-q", "--out", "plot.png"];
    refused_before_solving(&dir, &out, &["--out", "plot.png", "is a file"]);
}

/// `/sys` refuses new files even to root (whom permission bits do not stop).
#[cfg(target_os = "linux")]
#[test]
fn read_only_locations_are_refused_before_solving() {
    let dir = scratch("bad-targets-read-only");
    let base = ["run", "brachistochrone", "-q", "--no-files"];
    for (option, path) in [
        ("--json", "/sys/dymos.json"),
        ("--report", "/sys/dymos.html"),
        ("--record", "/sys/dymos.db"),
        ("--plot", "/sys/dymos-plots"),
    ] {
        let args = [&base[..], &[option, path]].concat();
        refused_before_solving(&dir, &args, &[option, path, "cannot write in /sys"]);
    }
    let out = ["run", "brachistochrone", "-q", "--out", "/sys/dymos-out"];
    refused_before_solving(&dir, &out, &["--out", "/sys/dymos-out", "cannot write"]);
}

fn run_info() -> RunInfo {
    RunInfo {
        problem: "brachistochrone".into(),
        solver: "pounce".into(),
        deriv_mode: "auto".into(),
        options: Vec::new(),
        dymos_version: "0".into(),
        started_unix_s: 0.0,
        x_names: Vec::new(),
        g_names: Vec::new(),
    }
}

#[test]
fn cases_on_a_run_killed_before_its_first_iteration_says_so() {
    let dir = scratch("bad-cases-killed");
    let db = dir.join("killed.db");
    // What a run leaves when killed during set-up: the schema and the run, no iteration.
    drop(CaseRecorder::create_for_run(&db, &run_info()).unwrap());
    let o = ok(&dir, &["cases", "killed.db"]);
    let text = String::from_utf8_lossy(&o.stdout);
    names(
        &text,
        &["brachistochrone", "killed before its first iteration"],
    );
    let err = refused(&dir, &["cases", "killed.db", "--case", "0"]);
    names(&err, &["killed.db", "killed before its first iteration"]);
}

#[test]
fn cases_on_something_that_is_not_a_recording_names_the_file() {
    let dir = scratch("bad-cases-foreign");
    std::fs::write(dir.join("empty.db"), "").unwrap();
    std::fs::write(dir.join("text.db"), "plain text\n".repeat(100)).unwrap();
    std::fs::create_dir_all(dir.join("adir")).unwrap();
    for (file, why) in [
        ("empty.db", "empty"),
        ("text.db", "not an SQLite database"),
        ("adir", "is a directory"),
        ("missing.db", "no such file"),
    ] {
        let err = refused(&dir, &["cases", file]);
        names(&err, &[file, "not a dymos-rs case recording", why]);
        assert!(!err.contains("no such table"), "{err}");
    }
}
