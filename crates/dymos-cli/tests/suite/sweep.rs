//! `dymos sweep` (issue 19): a batch of brachistochrone solves over the final x, recorded in
//! one SQLite file; the results against `dymos run` and the cycloid's closed form, their
//! independence of the number of threads, resuming a partial or killed batch, failed
//! cases, and bad input refused before anything runs.
//!
//! Independent answer: the brachistochrone from (0, 10) to (x_f, 5) is the cycloid
//! x = r (phi - sin phi), drop = r (1 - cos phi) through the end point, travelled in
//! t_f = phi_f sqrt(r / g). This script (Python, bisection on phi_f) gives `CYCLOID`:
//!
//! ```python
//! import math
//! g, h = 9.80665, 5.0
//! for xf in [5, 7.5, 10, 12.5, 15]:
//!     f = lambda p: (p - math.sin(p)) / (1 - math.cos(p)) - xf / h
//!     a, b = 1e-6, 2 * math.pi - 1e-9
//!     for _ in range(200):
//!         m = (a + b) / 2
//!         if f(a) * f(m) <= 0: b = m
//!         else: a = m
//!     p = (a + b) / 2; r = h / (1 - math.cos(p)); print(xf, p * math.sqrt(r / g))
//! ```

use rusqlite::Connection;
use std::path::Path;
use std::process::Command;

use crate::common;
use common::{dymos_in, refused_naming, scratch};

/// `(x_f, t_f)` of the cycloid (the script above).
const CYCLOID: [(f64, f64); 5] = [
    (5.0, 1.3036164832695503),
    (7.5, 1.5504681876994746),
    (10.0, 1.801603122453081),
    (12.5, 2.0449770355894934),
    (15.0, 2.2774058547390226),
];

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// Run `dymos sweep args` in `dir`, expecting exit code `code`; returns stderr.
fn sweep(dir: &Path, args: &[&str], code: i32) -> String {
    let mut all = vec!["sweep"];
    all.extend(args);
    let o = dymos_in(dir, &all);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(code), "dymos {all:?}:\n{err}");
    err
}

/// One recorded case: index, its swept values, status, objective and iterations, and its
/// named outputs, all as stored.
#[derive(Debug, PartialEq)]
struct Row {
    case: i64,
    values: Vec<String>,
    status: String,
    objective: Option<u64>,
    iterations: Option<i64>,
    outputs: Vec<(String, u64)>,
}

/// Every recorded case of a results file in case order (objectives and outputs as bits, to
/// compare them exactly).
fn rows(db: &Path) -> Vec<Row> {
    let c = Connection::open(db).unwrap();
    let n_values = c.prepare("SELECT * FROM cases").unwrap().column_count() - 1;
    let mut st = c
        .prepare(
            "SELECT cases.*, status, objective, iterations FROM results
             JOIN cases USING (case_index) ORDER BY case_index",
        )
        .unwrap();
    let mut out: Vec<Row> = st
        .query_map([], |r| {
            let values = (1..=n_values)
                .map(|j| {
                    let v: rusqlite::types::Value = r.get(j)?;
                    Ok(format!("{v:?}"))
                })
                .collect::<rusqlite::Result<_>>()?;
            Ok(Row {
                case: r.get(0)?,
                values,
                status: r.get(n_values + 1)?,
                objective: r.get::<_, Option<f64>>(n_values + 2)?.map(f64::to_bits),
                iterations: r.get(n_values + 3)?,
                outputs: Vec::new(),
            })
        })
        .unwrap()
        .collect::<rusqlite::Result<_>>()
        .unwrap();
    let mut o = c
        .prepare("SELECT name, value FROM outputs WHERE case_index = ?1 ORDER BY name")
        .unwrap();
    for row in &mut out {
        row.outputs = o
            .query_map([row.case], |r| {
                Ok((r.get::<_, String>(0)?, r.get::<_, f64>(1)?.to_bits()))
            })
            .unwrap()
            .collect::<rusqlite::Result<_>>()
            .unwrap();
    }
    out
}

/// `(x_f, t_f)` of every recorded case, in case order.
fn t_f_by_x_f(db: &Path) -> Vec<(f64, f64)> {
    let c = Connection::open(db).unwrap();
    let mut st = c
        .prepare(
            "SELECT cases.x_f, outputs.value FROM cases JOIN outputs USING (case_index)
             WHERE outputs.name = 't_f' ORDER BY case_index",
        )
        .unwrap();
    st.query_map([], |r| Ok((r.get(0)?, r.get(1)?)))
        .unwrap()
        .collect::<rusqlite::Result<_>>()
        .unwrap()
}

/// `t_f` of `dymos run brachistochrone --x_f V`, read from its JSON as text and parsed by
/// Rust (exact to the bit).
fn run_t_f(dir: &Path, x_f: &str) -> f64 {
    let args = [
        "run",
        "brachistochrone",
        "--x_f",
        x_f,
        "-q",
        "--no-files",
        "--json",
        "-",
    ];
    let o = dymos_in(dir, &args);
    assert_eq!(o.status.code(), Some(0), "{args:?}:\n{}", text(&o.stderr));
    let out = text(&o.stdout);
    let at = out.find("\"t_f\": ").expect("t_f in the JSON") + 7;
    let end = out[at..].find([',', '\n', '}']).unwrap() + at;
    out[at..end].trim().parse().unwrap()
}

/// The acceptance command on 5 cases: every case optimal, t_f increasing with x_f, each
/// t_f the cycloid's (to 1e-7 relative: Radau 10x3 is within 5e-9 of it, the solver's tolerance
/// 1e-8), the same bits as `dymos run --x_f V`,
/// and the known 1.801603 at x_f = 10; the CSV summary has one row per case.
#[test]
fn a_sweep_of_the_final_x_matches_dymos_run_and_the_cycloid() {
    let dir = scratch("sweep-xf");
    sweep(
        &dir,
        &[
            "brachistochrone",
            "--grid",
            "x_f=5:15:5",
            "--out",
            "s.db",
            "--jobs",
            "2",
        ],
        0,
    );
    let db = dir.join("s.db");
    let r = rows(&db);
    assert_eq!(r.len(), 5);
    assert!(r.iter().all(|r| r.status == "optimal"), "{r:?}");
    let t = t_f_by_x_f(&db);
    assert_eq!(t.len(), 5);
    for (k, ((x, t_f), (x_c, t_c))) in t.iter().zip(CYCLOID).enumerate() {
        assert_eq!(*x, x_c);
        assert!(
            ((t_f - t_c) / t_c).abs() < 1e-7,
            "x_f = {x}: t_f = {t_f}, cycloid {t_c}"
        );
        if k > 0 {
            assert!(*t_f > t[k - 1].1, "t_f not increasing: {t:?}");
        }
        assert_eq!(
            t_f.to_bits(),
            run_t_f(&dir, &format!("{x}")).to_bits(),
            "x_f = {x}"
        );
    }
    // Known answer (known-answers.md: IPOPT at tight tolerance on this grid).
    assert!((t[2].1 - 1.801603).abs() < 1e-6, "t_f = {}", t[2].1);
    let csv = std::fs::read_to_string(dir.join("s.csv")).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(lines.len(), 6, "{csv}");
    assert!(
        lines[0].starts_with("case,x_f,status,objective,iterations,seconds,t_f"),
        "{}",
        lines[0]
    );
    assert!(lines[3].starts_with("2,10,optimal,"), "{}", lines[3]);
    let _ = std::fs::remove_dir_all(&dir);
}

/// The same batch on one thread and on two: the same statuses, objectives, iterations and
/// outputs, bit for bit.
#[test]
fn the_results_do_not_depend_on_the_number_of_threads() {
    let dir = scratch("sweep-jobs");
    for (jobs, out) in [("1", "one.db"), ("2", "two.db")] {
        sweep(
            &dir,
            &[
                "brachistochrone",
                "--grid",
                "x_f=6:14:5",
                "--out",
                out,
                "--jobs",
                jobs,
                "-q",
            ],
            0,
        );
    }
    let (one, two) = (rows(&dir.join("one.db")), rows(&dir.join("two.db")));
    assert_eq!(one.len(), 5);
    assert_eq!(one, two);
    let _ = std::fs::remove_dir_all(&dir);
}

/// A batch cut short (cases 1 and 3 removed from a finished file, as a kill before their
/// commit leaves it) resumes with `--resume`: only the missing cases are solved, and the
/// file ends with the same rows as the uninterrupted batch and no duplicate.
#[test]
fn resume_solves_only_the_missing_cases() {
    let dir = scratch("sweep-resume");
    let args = |out: &'static str| {
        vec![
            "brachistochrone",
            "--grid",
            "x_f=5:15:5",
            "--out",
            out,
            "--jobs",
            "2",
        ]
    };
    sweep(&dir, &args("full.db"), 0);
    std::fs::copy(dir.join("full.db"), dir.join("part.db")).unwrap();
    let c = Connection::open(dir.join("part.db")).unwrap();
    c.execute_batch(
        "DELETE FROM outputs WHERE case_index IN (1, 3);
         DELETE FROM results WHERE case_index IN (1, 3);",
    )
    .unwrap();
    drop(c);
    assert_eq!(rows(&dir.join("part.db")).len(), 3);
    let mut resume = args("part.db");
    resume.push("--resume");
    let err = sweep(&dir, &resume, 0);
    assert!(
        err.contains("5 cases (3 already in part.db), 2 on 2 threads"),
        "{err}"
    );
    let solved: Vec<&str> = err.lines().filter(|l| l.starts_with('[')).collect();
    assert_eq!(solved.len(), 2, "{err}");
    assert!(
        solved
            .iter()
            .all(|l| l.contains("case 1 ") || l.contains("case 3 ")),
        "{err}"
    );
    assert_eq!(rows(&dir.join("part.db")), rows(&dir.join("full.db")));
    // A finished batch resumes to nothing; another case table is refused.
    let err = sweep(&dir, &resume, 0);
    assert!(err.contains("(5 already in part.db), 0 on"), "{err}");
    refused_naming(
        &dir,
        &[
            "sweep",
            "brachistochrone",
            "--grid",
            "x_f=5:15:6",
            "--out",
            "part.db",
            "--resume",
        ],
        &["another case table", "part.db"],
    );
    // Without --resume an existing file is not overwritten.
    refused_naming(
        &dir,
        &{
            let mut a = vec!["sweep"];
            a.extend(args("full.db"));
            a
        },
        &["exists", "--resume"],
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The acceptance of issue 19: a batch of 21 cases killed (SIGKILL) after a few cases are
/// recorded resumes to the 21 optimal rows of an uninterrupted batch, with no duplicate.
#[test]
fn a_killed_batch_resumes_to_the_same_rows() {
    let dir = scratch("sweep-kill");
    let args = |out: &'static str| {
        vec![
            "sweep",
            "brachistochrone",
            "--grid",
            "x_f=5:15:21",
            "--out",
            out,
            "--jobs",
            "1",
            // 80 segments: each case long enough for the kill to land mid-batch.
            "--segments",
            "80",
        ]
    };
    let mut child = Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(args("killed.db"))
        .current_dir(&dir)
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let db = dir.join("killed.db");
    // Read-only: opening the file read-write before the child creates it would create it.
    let recorded = || -> i64 {
        Connection::open_with_flags(&db, rusqlite::OpenFlags::SQLITE_OPEN_READ_ONLY)
            .and_then(|c| c.query_row("SELECT count(*) FROM results", [], |r| r.get(0)))
            .unwrap_or(0)
    };
    let start = std::time::Instant::now();
    while recorded() < 3 && start.elapsed().as_secs() < 120 {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap(); // SIGKILL on Unix
    child.wait().unwrap();
    let before = recorded();
    assert!(
        (3..21).contains(&before),
        "{before} cases recorded when killed"
    );
    let mut resume = args("killed.db");
    resume.push("--resume");
    let o = dymos_in(&dir, &resume);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let o = dymos_in(&dir, &args("whole.db"));
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let (killed, whole) = (rows(&db), rows(&dir.join("whole.db")));
    assert_eq!(killed.len(), 21);
    assert!(killed.iter().all(|r| r.status == "optimal"), "{killed:?}");
    assert_eq!(killed, whole);
    let t = t_f_by_x_f(&db);
    assert!(t.windows(2).all(|w| w[1].1 > w[0].1), "{t:?}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A case that fails is recorded with its status and the others still run: x_f = -5 and 0
/// are refused by the problem (the bead only moves to larger x), x_f = 5 is solved; the
/// exit code says not every case converged.
#[test]
fn a_failed_case_is_recorded_and_the_batch_goes_on() {
    let dir = scratch("sweep-fail");
    sweep(
        &dir,
        &["brachistochrone", "--grid", "x_f=-5:5:3", "--out", "f.db"],
        2,
    );
    let r = rows(&dir.join("f.db"));
    let status: Vec<&str> = r.iter().map(|r| r.status.as_str()).collect();
    assert_eq!(status, ["error", "error", "optimal"]);
    let c = Connection::open(dir.join("f.db")).unwrap();
    let msg: String = c
        .query_row(
            "SELECT message FROM results WHERE case_index = 0",
            [],
            |r| r.get(0),
        )
        .unwrap();
    assert!(msg.contains("x_f") && msg.contains("-5"), "{msg}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// A problem file sweeps its `--set` keys: the brachistochrone example on 10 and 20
/// segments, both near the known 1.8016 s.
#[test]
fn a_problem_file_sweeps_its_keys() {
    let dir = scratch("sweep-file");
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../examples/problems/brachistochrone.toml"
    );
    sweep(
        &dir,
        &[
            file,
            "--grid",
            "phases.phase0.segments=10:20:2",
            "--out",
            "p.db",
            "-q",
        ],
        0,
    );
    let r = rows(&dir.join("p.db"));
    assert_eq!(r.len(), 2);
    for row in &r {
        assert_eq!(row.status, "optimal");
        let t_f = f64::from_bits(row.objective.unwrap());
        assert!((t_f - 1.8016).abs() < 1e-4, "{row:?}");
    }
    refused_naming(
        &dir,
        &[
            "sweep",
            file,
            "--grid",
            "phases.phase0.segmentz=10:20:2",
            "--out",
            "q.db",
        ],
        &["segmentz"],
    );
    assert!(!dir.join("q.db").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bad input is a clear error (exit 1) before anything runs: no results file is created.
#[test]
fn bad_input_is_refused_before_anything_runs() {
    let dir = scratch("sweep-bad");
    let b = "brachistochrone";
    for (args, says) in [
        (
            vec![b, "--grid", "x_f=5:15", "--out", "b.db"],
            vec!["--grid x_f=5:15", "NAME=LO:HI:N"],
        ),
        (
            vec![b, "--grid", "x_f=5:a:3", "--out", "b.db"],
            vec!["HI 'a' is not a finite number"],
        ),
        (
            vec![b, "--grid", "x_f=5:15:0", "--out", "b.db"],
            vec!["N '0'"],
        ),
        (
            vec![b, "--grid", "xf=5:15:3", "--out", "b.db"],
            vec!["unknown option 'xf'", "x_f"],
        ),
        (
            vec![
                b,
                "--grid",
                "x_f=5:15:3",
                "--out",
                "b.db",
                "--segmentz",
                "4",
            ],
            vec!["unknown option 'segmentz'"],
        ),
        (
            vec![b, "--grid", "x_f=5:15:3", "--out", "b.db", "--x_f", "4"],
            vec!["both swept and given"],
        ),
        (
            vec![b, "--grid", "x_f=5:15:3", "--out", "b.db", "--jobs", "0"],
            vec!["--jobs needs a whole number"],
        ),
        (vec![b, "--out", "b.db"], vec!["--grid", "--cases"]),
        (
            vec!["no-such-problem", "--grid", "x_f=5:15:3", "--out", "b.db"],
            vec!["unknown problem"],
        ),
        (
            vec![b, "--cases", "missing.csv", "--out", "b.db"],
            vec!["missing.csv"],
        ),
    ] {
        let mut all = vec!["sweep"];
        all.extend(args);
        refused_naming(&dir, &all, &says);
        assert!(
            !dir.join("b.db").exists(),
            "{all:?} created the results file"
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
