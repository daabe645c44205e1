//! Creating a recording: the file appears only with its schema (and the run), so a process
//! killed at any moment never leaves an empty file; paths that cannot hold a recording are
//! errors that say why.
//!
//! Cases: 4 (a fresh recording; a path under a file; a directory; an empty file).

use dymos_recorder::{CaseReader, CaseRecorder, RecorderError, RunInfo};

fn run_info() -> RunInfo {
    RunInfo {
        problem: "cannonball".into(),
        solver: "pounce".into(),
        deriv_mode: "auto".into(),
        options: vec![("tol".into(), "1e-8".into())],
        dymos_version: "0".into(),
        started_unix_s: 12.0,
        x_names: Vec::new(),
        g_names: Vec::new(),
    }
}

#[test]
fn a_new_recording_holds_the_schema_and_the_run_before_any_iteration() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cases.db");
    let rec = CaseRecorder::create_for_run(&path, &run_info()).unwrap();
    // Read by another connection while the writer is still open, as `dymos cases` would
    // read a run killed during set-up.
    let r = CaseReader::open(&path).unwrap();
    assert_eq!(r.run_info().unwrap(), Some(run_info()));
    assert_eq!(r.iteration_count().unwrap(), 0);
    assert!(r.final_case().unwrap().is_none());
    drop(rec);
    // No temporary file is left beside it.
    let mut left: Vec<String> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|n| !n.starts_with("cases.db"))
        .collect();
    left.sort();
    assert!(left.is_empty(), "{left:?}");
}

#[test]
fn a_path_under_a_file_says_the_file_is_not_a_directory() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("afile"), "x").unwrap();
    let e = CaseRecorder::create(dir.path().join("afile/cases.db")).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("afile is a file, not a directory") && msg.contains("cases.db"),
        "{msg}"
    );
    // Nothing existed to replace, so the message does not speak of replacing a file.
    assert!(!msg.contains("replace"), "{msg}");
}

#[test]
fn a_directory_is_neither_written_nor_read_as_a_recording() {
    let dir = tempfile::tempdir().unwrap();
    let e = CaseRecorder::create(dir.path()).unwrap_err();
    assert!(matches!(e, RecorderError::IsADirectory { .. }), "{e}");
    let e = CaseReader::open(dir.path()).unwrap_err();
    assert!(matches!(e, RecorderError::IsADirectory { .. }), "{e}");
    assert!(e.to_string().contains("--record FILE"), "{e}");
}

#[test]
fn an_empty_file_is_reported_as_empty_not_as_a_missing_table() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("empty.db");
    std::fs::write(&path, "").unwrap();
    let msg = CaseReader::open(&path).unwrap_err().to_string();
    assert!(
        msg.contains("empty.db") && msg.contains("empty") && !msg.contains("no such table"),
        "{msg}"
    );
}
