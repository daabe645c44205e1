//! Writing a recording and reading it back; foreign, missing and damaged files.

use dymos_recorder::{
    CaseId, CaseReader, CaseRecorder, Column, FinalCase, IterationCase, RecorderError, RunInfo,
};

fn iteration(k: usize) -> IterationCase {
    let kf = k as f64;
    IterationCase {
        attempt: 0,
        iter: k,
        objective: 10.0 - kf,
        inf_pr: 0.5f64.powi(k as i32),
        inf_du: 0.25f64.powi(k as i32),
        mu: 0.1 / (1.0 + kf),
        alpha_pr: if k == 0 { 0.0 } else { 1.0 },
        elapsed_s: 0.01 * kf,
        x: Some(vec![kf, -kf, 1e-300]),
        g: k.is_multiple_of(2).then(|| vec![kf * 2.0]),
    }
}

fn run_info() -> RunInfo {
    RunInfo {
        problem: "brachistochrone".into(),
        solver: "pounce".into(),
        deriv_mode: "auto".into(),
        options: vec![
            ("segments".into(), "10".into()),
            ("tol".into(), "1e-8".into()),
        ],
        dymos_version: "0.1.0".into(),
        started_unix_s: 1.7e9,
        x_names: vec!["a[0]".into(), "a[1]".into(), "b".into()],
        g_names: vec!["c".into()],
    }
}

#[test]
fn everything_recorded_reads_back_equal() {
    let dir = tempfile::tempdir().unwrap();
    // Missing parent directories are created.
    let path = dir.path().join("out/deeper/cases.db");
    let mut rec = CaseRecorder::create(&path).unwrap();
    rec.record_run(&run_info()).unwrap();
    for k in 0..5 {
        rec.record_iteration(&iteration(k)).unwrap();
    }
    let ts = vec![
        Column {
            name: "phase0.time".into(),
            units: Some("s".into()),
            values: vec![0.0, 0.5, 1.0],
        },
        Column {
            name: "phase0.theta".into(),
            units: None,
            values: vec![0.1, f64::INFINITY, -3.0],
        },
    ];
    let fin = FinalCase {
        status: "success".into(),
        success: true,
        objective: 1.8016,
        iterations: 4,
        values: vec![("t_f".into(), 1.8016), ("x_f".into(), 10.0)],
        timeseries: ts.clone(),
    };
    // Readable while the writer is still open.
    let early = CaseReader::open(&path).unwrap();
    assert_eq!(early.iteration_count().unwrap(), 5);
    assert_eq!(early.final_case().unwrap(), None);
    rec.record_final(&fin).unwrap();
    rec.record_simulation(&ts[..1]).unwrap();
    drop(rec);

    let r = CaseReader::open(&path).unwrap();
    assert_eq!(r.run_info().unwrap().unwrap(), run_info());
    let its = r.iterations().unwrap();
    assert_eq!(its, (0..5).map(iteration).collect::<Vec<_>>());
    assert_eq!(r.iteration(3).unwrap(), Some(iteration(3)));
    assert_eq!(r.iteration(9).unwrap(), None);
    assert_eq!(r.final_case().unwrap().unwrap(), fin);
    assert_eq!(r.timeseries().unwrap(), ts);
    assert_eq!(r.simulation().unwrap(), ts[..1].to_vec());
    let cases = r.cases().unwrap();
    assert_eq!(cases.len(), 6);
    assert_eq!(cases[2].id, CaseId::Iteration(2));
    assert_eq!(cases[2].objective, 8.0);
    assert_eq!(cases[5].id, CaseId::Final);
    assert_eq!(cases[5].objective, 1.8016);
}

#[test]
fn create_replaces_an_old_recording() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cases.db");
    let mut rec = CaseRecorder::create(&path).unwrap();
    for k in 0..3 {
        rec.record_iteration(&iteration(k)).unwrap();
    }
    drop(rec);
    let mut rec = CaseRecorder::create(&path).unwrap();
    rec.record_iteration(&iteration(7)).unwrap();
    let r = CaseReader::open(&path).unwrap();
    let its = r.iterations().unwrap();
    assert_eq!(its.len(), 1);
    assert_eq!(its[0].iter, 7);
}

#[test]
fn foreign_missing_and_damaged_files_are_errors_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let missing = dir.path().join("nope.db");
    let e = CaseReader::open(&missing).unwrap_err();
    assert!(matches!(e, RecorderError::NotARecording { .. }), "{e}");
    assert!(e.to_string().contains("nope.db"), "{e}");

    let text = dir.path().join("notes.txt");
    std::fs::write(&text, "just some text, not a database at all ".repeat(200)).unwrap();
    let e = CaseReader::open(&text).unwrap_err();
    assert!(matches!(e, RecorderError::NotARecording { .. }), "{e}");
    assert!(e.to_string().contains("notes.txt"), "{e}");
    assert!(e.to_string().contains("--record"), "{e}");

    let other = dir.path().join("other.db");
    let c = rusqlite::Connection::open(&other).unwrap();
    c.execute_batch("CREATE TABLE t (a INTEGER); INSERT INTO t VALUES (1);")
        .unwrap();
    drop(c);
    let e = CaseReader::open(&other).unwrap_err();
    assert!(matches!(e, RecorderError::NotARecording { .. }), "{e}");

    let newer = dir.path().join("newer.db");
    drop(CaseRecorder::create(&newer).unwrap());
    let c = rusqlite::Connection::open(&newer).unwrap();
    c.execute("UPDATE meta SET version = 99", []).unwrap();
    drop(c);
    let e = CaseReader::open(&newer).unwrap_err();
    assert!(
        matches!(e, RecorderError::UnsupportedVersion { found: 99, .. }),
        "{e}"
    );

    let damaged = dir.path().join("damaged.db");
    let mut rec = CaseRecorder::create(&damaged).unwrap();
    rec.record_iteration(&iteration(0)).unwrap();
    drop(rec);
    let c = rusqlite::Connection::open(&damaged).unwrap();
    c.execute("UPDATE iterations SET x = X'0102030405'", [])
        .unwrap();
    drop(c);
    let r = CaseReader::open(&damaged).unwrap();
    let e = r.iterations().unwrap_err();
    assert!(matches!(e, RecorderError::Corrupt { .. }), "{e}");
    assert!(e.to_string().contains("damaged.db"), "{e}");
}

#[test]
fn case_ids_parse_from_the_command_line_form() {
    assert_eq!("final".parse::<CaseId>().unwrap(), CaseId::Final);
    assert_eq!("12".parse::<CaseId>().unwrap(), CaseId::Iteration(12));
    assert!("-1".parse::<CaseId>().is_err());
    assert_eq!(CaseId::Iteration(3).to_string(), "3");
}
