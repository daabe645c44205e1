//! `dymos sweep` commits its results in groups (issue 19: one SQLite transaction per 64
//! cases or per half second, not per case): a batch larger than a group ends with every
//! row, and a batch that lost a group (as a kill mid-group leaves it) resumes to the same
//! rows, each case once.
//!
//! Independent check of the values: the brachistochrone's time to (x_f, 5) is the cycloid's,
//! which increases with x_f (the script in sweep.rs), so the recorded t_f increase along the
//! grid.

use rusqlite::Connection;
use std::path::Path;

use crate::common;
use common::{dymos_in, scratch};

/// Run `dymos sweep args` in `dir`, expecting success; returns stderr.
fn sweep(dir: &Path, args: &[&str]) -> String {
    let mut all = vec!["sweep"];
    all.extend(args);
    let o = dymos_in(dir, &all);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(0), "dymos {all:?}:\n{err}");
    err
}

/// `(case, status, objective bits, t_f bits)` of every recorded case in case order, and the
/// number of rows of `results` and `outputs`.
type Rows = (Vec<(i64, String, u64, u64)>, i64, i64);

fn rows(db: &Path) -> Rows {
    let c = Connection::open(db).unwrap();
    let mut st = c
        .prepare(
            "SELECT case_index, status, objective, outputs.value FROM results
             JOIN outputs USING (case_index) WHERE outputs.name = 't_f' ORDER BY case_index",
        )
        .unwrap();
    let rows = st
        .query_map([], |r| {
            Ok((
                r.get(0)?,
                r.get(1)?,
                r.get::<_, f64>(2)?.to_bits(),
                r.get::<_, f64>(3)?.to_bits(),
            ))
        })
        .unwrap()
        .collect::<rusqlite::Result<_>>()
        .unwrap();
    let count = |t: &str| -> i64 {
        c.query_row(&format!("SELECT count(*) FROM {t}"), [], |r| r.get(0))
            .unwrap()
    };
    (rows, count("results"), count("outputs"))
}

/// 66 cases (more than one group of 64; Radau 5x3 to keep it short) on 2 threads: all 66
/// rows at the end, each case once, optimal, t_f increasing with x_f; with cases 10..30
/// dropped (a lost group), `--resume` solves those 20 only and ends with the same rows.
#[test]
fn a_batch_larger_than_a_group_keeps_every_row_at_the_end_and_after_a_resume() {
    let dir = scratch("sweep-groups");
    let args = |out: &'static str| {
        vec![
            "brachistochrone",
            "--grid",
            "x_f=5:15:66",
            "--out",
            out,
            "--jobs",
            "2",
            "--segments",
            "5",
        ]
    };
    sweep(&dir, &args("full.db"));
    let (full, n_results, n_outputs) = rows(&dir.join("full.db"));
    let cases: Vec<i64> = full.iter().map(|r| r.0).collect();
    assert_eq!(cases, (0..66).collect::<Vec<_>>());
    assert_eq!(n_results, 66);
    assert_eq!(n_outputs % 66, 0, "{n_outputs} outputs for 66 cases");
    assert!(full.iter().all(|r| r.1 == "optimal"), "{full:?}");
    let t_f: Vec<f64> = full.iter().map(|r| f64::from_bits(r.3)).collect();
    assert!(t_f.windows(2).all(|w| w[1] > w[0]), "{t_f:?}");
    let csv = std::fs::read_to_string(dir.join("full.csv")).unwrap();
    assert_eq!(csv.lines().count(), 67, "{csv}");

    std::fs::copy(dir.join("full.db"), dir.join("part.db")).unwrap();
    let c = Connection::open(dir.join("part.db")).unwrap();
    c.execute_batch(
        "DELETE FROM outputs WHERE case_index BETWEEN 10 AND 29;
         DELETE FROM results WHERE case_index BETWEEN 10 AND 29;",
    )
    .unwrap();
    drop(c);
    let mut resume = args("part.db");
    resume.push("--resume");
    let err = sweep(&dir, &resume);
    assert!(
        err.contains("66 cases (46 already in part.db), 20 on 2 threads"),
        "{err}"
    );
    assert_eq!(
        rows(&dir.join("part.db")),
        (full, n_results, n_outputs),
        "resumed"
    );
    let _ = std::fs::remove_dir_all(&dir);
}
