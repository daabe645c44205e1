//! Recordings of runs that solve more than once (a recovery retry counts its iterations
//! from 0 again): every attempt's iterations are kept apart and marked, and a recording
//! of schema version 1 (before attempts) still reads, as one attempt.

use dymos_recorder::{AttemptRecord, CaseId, CaseReader, CaseRecorder, IterationCase};

fn iteration(attempt: usize, k: usize) -> IterationCase {
    IterationCase {
        attempt,
        iter: k,
        objective: 10.0 * attempt as f64 + k as f64,
        inf_pr: 0.1,
        inf_du: 0.2,
        mu: 0.01,
        alpha_pr: 1.0,
        elapsed_s: 0.0,
        x: Some(vec![k as f64]),
        g: None,
    }
}

#[test]
fn a_retry_keeps_the_first_attempts_iterations_and_is_marked() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("cases.db");
    let mut rec = CaseRecorder::create(&path).unwrap();
    let attempts = [
        AttemptRecord {
            attempt: 0,
            description: "first attempt".into(),
            backend: "pounce".into(),
        },
        AttemptRecord {
            attempt: 1,
            description: "L-BFGS Hessian from the guess".into(),
            backend: "pounce".into(),
        },
    ];
    rec.record_attempt(&attempts[0]).unwrap();
    for k in 0..4 {
        rec.record_iteration(&iteration(0, k)).unwrap();
    }
    rec.record_attempt(&attempts[1]).unwrap();
    for k in 0..3 {
        rec.record_iteration(&iteration(1, k)).unwrap();
    }
    drop(rec);

    let r = CaseReader::open(&path).unwrap();
    assert_eq!(r.version(), 2);
    assert_eq!(r.attempts().unwrap(), attempts);
    let expected: Vec<IterationCase> = (0..4)
        .map(|k| iteration(0, k))
        .chain((0..3).map(|k| iteration(1, k)))
        .collect();
    assert_eq!(r.iterations().unwrap(), expected);
    assert_eq!(r.iteration_count().unwrap(), 7);
    // Cases are numbered over the attempts in order.
    assert_eq!(r.iteration(5).unwrap(), Some(iteration(1, 1)));
    assert_eq!(r.iteration(7).unwrap(), None);
    let cases = r.cases().unwrap();
    assert_eq!(cases.len(), 7);
    assert_eq!(
        (cases[4].id, cases[4].attempt, cases[4].iter),
        (CaseId::Iteration(4), 1, 0)
    );
    assert_eq!(cases[4].objective, 10.0);
}

/// The tables of schema version 1, as the earlier builds wrote them.
const V1: &str = "
CREATE TABLE meta (format TEXT NOT NULL, version INTEGER NOT NULL);
CREATE TABLE run (id INTEGER PRIMARY KEY CHECK (id = 1), problem TEXT NOT NULL,
    solver TEXT NOT NULL, deriv_mode TEXT NOT NULL, dymos_version TEXT NOT NULL,
    started_unix_s REAL NOT NULL);
CREATE TABLE run_options (name TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE nlp_names (kind TEXT NOT NULL, idx INTEGER NOT NULL, name TEXT NOT NULL,
    PRIMARY KEY (kind, idx));
CREATE TABLE iterations (iter INTEGER PRIMARY KEY, objective REAL, inf_pr REAL,
    inf_du REAL, mu REAL, alpha_pr REAL, elapsed_s REAL, x BLOB, g BLOB);
CREATE TABLE final_case (id INTEGER PRIMARY KEY CHECK (id = 1), status TEXT NOT NULL,
    success INTEGER NOT NULL, objective REAL, iterations INTEGER NOT NULL);
CREATE TABLE final_values (name TEXT PRIMARY KEY, value REAL);
CREATE TABLE columns (kind TEXT NOT NULL, pos INTEGER NOT NULL, name TEXT NOT NULL,
    units TEXT, data BLOB NOT NULL, PRIMARY KEY (kind, pos));
INSERT INTO meta VALUES ('dymos-rs case recording', 1);
INSERT INTO iterations (iter, objective, inf_pr, inf_du, mu, alpha_pr, elapsed_s, x, g)
    VALUES (0, 3.0, 0.1, 0.2, 0.01, 0.0, 0.0, NULL, NULL),
           (1, 2.0, 0.1, 0.2, 0.01, 1.0, 0.5, NULL, NULL);
";

#[test]
fn a_version_1_recording_reads_as_one_attempt() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("old.db");
    rusqlite::Connection::open(&path)
        .unwrap()
        .execute_batch(V1)
        .unwrap();
    let r = CaseReader::open(&path).unwrap();
    assert_eq!(r.version(), 1);
    assert!(r.attempts().unwrap().is_empty());
    let its = r.iterations().unwrap();
    let got: Vec<(usize, usize, f64)> = its
        .iter()
        .map(|i| (i.attempt, i.iter, i.objective))
        .collect();
    assert_eq!(got, [(0, 0, 3.0), (0, 1, 2.0)]);
    assert_eq!(r.iteration(1).unwrap().map(|i| i.elapsed_s), Some(0.5));
    assert_eq!(r.cases().unwrap()[1].id, CaseId::Iteration(1));
}
