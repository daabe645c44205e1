//! `mpirun -n N dymos sweep` (issue 19, cargo feature `mpi`): the 21-case brachistochrone
//! sweep over the final x on 2 and 4 ranks (oversubscribed is fine) gives the same results
//! file as `--jobs 1`: the same case rows, statuses, messages, iterations, and objectives
//! and named outputs bit for bit (wall times and the order of arrival aside); the MPI path
//! was taken (rank 0 says so) and left no second file; `--resume` under MPI solves only the
//! missing cases; `--jobs` under mpirun is refused with the reason.
//!
//! Needs a binary built with `--features mpi` and `mpirun` on the PATH (or `$MPIRUN`);
//! without either the test prints why it skips, and with `DYMOS_REQUIRE_MPI=1` (CI) it
//! fails instead. CI: `cargo test --release -p dymos-cli --no-default-features --features
//! dymos-cli/default,dymos-cli/mpi --test sweep_mpi`.

use rusqlite::Connection;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use crate::common;
use common::{dymos_in, scratch};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// `mpirun`, or why the test cannot run (a failure under `DYMOS_REQUIRE_MPI=1`).
fn mpirun() -> Option<PathBuf> {
    let why = if !cfg!(feature = "mpi") {
        "the dymos binary is built without the cargo feature `mpi` (add --features dymos-cli/mpi)"
            .to_string()
    } else {
        let bin = std::env::var_os("MPIRUN").map_or_else(|| PathBuf::from("mpirun"), PathBuf::from);
        match Command::new(&bin).arg("--version").output() {
            Ok(o) if o.status.success() => return Some(bin),
            _ => format!(
                "{} not found (apt-get install openmpi-bin libopenmpi-dev, or set MPIRUN)",
                bin.display()
            ),
        }
    };
    if std::env::var("DYMOS_REQUIRE_MPI").as_deref() == Ok("1") {
        panic!("DYMOS_REQUIRE_MPI=1 but {why}");
    }
    eprintln!("SKIPPED: {why}");
    None
}

/// `mpirun -n ranks dymos args` in `dir` (as root too; more ranks than cores allowed).
fn mpi_dymos(mpirun: &Path, dir: &Path, ranks: usize, args: &[&str]) -> Output {
    Command::new(mpirun)
        .args(["-n", &ranks.to_string(), "--oversubscribe"])
        .arg(env!("CARGO_BIN_EXE_dymos"))
        .args(args)
        .current_dir(dir)
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .output()
        .expect("mpirun runs")
}

/// One recorded case: its swept value, status, success, objective (bits), iterations,
/// message and named outputs (bits), everything but the wall time.
#[derive(Debug, PartialEq)]
struct Row {
    case: i64,
    x_f: u64,
    status: String,
    success: i64,
    objective: Option<u64>,
    iterations: Option<i64>,
    message: String,
    outputs: Vec<(String, u64)>,
}

/// Every recorded case of a results file, in case order.
fn rows(db: &Path) -> Vec<Row> {
    let c = Connection::open(db).unwrap();
    let mut st = c
        .prepare(
            "SELECT case_index, x_f, status, success, objective, iterations, message
             FROM results JOIN cases USING (case_index) ORDER BY case_index",
        )
        .unwrap();
    let mut out: Vec<Row> = st
        .query_map([], |r| {
            Ok(Row {
                case: r.get(0)?,
                x_f: r.get::<_, f64>(1)?.to_bits(),
                status: r.get(2)?,
                success: r.get(3)?,
                objective: r.get::<_, Option<f64>>(4)?.map(f64::to_bits),
                iterations: r.get(5)?,
                message: r.get(6)?,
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

/// The acceptance line: `mpirun -n 2` and `mpirun -n 4` give the results file of
/// `--jobs 1`; a resume under MPI after losing half the cases restores the same file.
#[test]
fn mpirun_gives_the_results_file_of_one_thread() {
    let Some(mpirun) = mpirun() else { return };
    let dir = scratch("sweep-mpi");
    let args = |out: &str| -> Vec<String> {
        [
            "sweep",
            "brachistochrone",
            "--grid",
            "x_f=5:15:21",
            "--out",
            out,
        ]
        .iter()
        .map(|s| s.to_string())
        .collect()
    };
    fn strs(v: &[String]) -> Vec<&str> {
        v.iter().map(String::as_str).collect()
    }
    let mut one = args("j1.db");
    one.extend(["--jobs".into(), "1".into()]);
    let o = dymos_in(&dir, &strs(&one));
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let want = rows(&dir.join("j1.db"));
    assert_eq!(want.len(), 21);
    assert!(
        want.iter().all(|r| r.status == "optimal" && r.success == 1),
        "{want:?}"
    );

    for ranks in [2, 4] {
        let out = format!("n{ranks}.db");
        let o = mpi_dymos(&mpirun, &dir, ranks, &strs(&args(&out)));
        let (stdout, stderr) = (text(&o.stdout), text(&o.stderr));
        assert_eq!(
            o.status.code(),
            Some(0),
            "mpirun -n {ranks}:\n{stdout}\n{stderr}"
        );
        // The MPI path ran (not threads on each rank): rank 0's summary, once.
        assert_eq!(
            stdout.matches("21 cases solved in").count(),
            1,
            "mpirun -n {ranks}:\n{stdout}"
        );
        assert!(
            stdout.contains(&format!(
                "on {ranks} MPI ranks (1 dispatching, {} solving",
                ranks - 1
            )),
            "mpirun -n {ranks}:\n{stdout}"
        );
        assert_eq!(
            rows(&dir.join(&out)),
            want,
            "mpirun -n {ranks} against --jobs 1"
        );
    }
    // Only rank 0 wrote: each run left its results file and CSV summary, nothing else.
    let mut files: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    files.sort();
    assert_eq!(
        files,
        ["j1.csv", "j1.db", "n2.csv", "n2.db", "n4.csv", "n4.db"]
    );

    // Resume under MPI: drop the results of cases 10..20, as if the batch had been killed.
    std::fs::copy(dir.join("j1.db"), dir.join("r.db")).unwrap();
    {
        let c = Connection::open(dir.join("r.db")).unwrap();
        c.execute_batch(
            "DELETE FROM outputs WHERE case_index >= 10; DELETE FROM results WHERE case_index >= 10;",
        )
        .unwrap();
    }
    let mut resume = args("r.db");
    resume.push("--resume".into());
    let o = mpi_dymos(&mpirun, &dir, 3, &strs(&resume));
    let (stdout, stderr) = (text(&o.stdout), text(&o.stderr));
    assert_eq!(o.status.code(), Some(0), "resume:\n{stdout}\n{stderr}");
    assert!(stdout.contains("11 cases solved in"), "resume:\n{stdout}");
    assert!(stderr.contains("(10 already in r.db)"), "resume:\n{stderr}");
    assert_eq!(rows(&dir.join("r.db")), want, "resumed under mpirun -n 3");

    // --jobs and mpirun do not combine: refused once (by rank 0), naming both.
    let mut jobs = args("never.db");
    jobs.extend(["--jobs".into(), "2".into()]);
    let o = mpi_dymos(&mpirun, &dir, 2, &strs(&jobs));
    let stderr = text(&o.stderr);
    assert_ne!(o.status.code(), Some(0), "{stderr}");
    assert_eq!(
        stderr.matches("error: --jobs 2 under mpirun").count(),
        1,
        "{stderr}"
    );
    assert!(stderr.contains("mpirun -n"), "{stderr}");
    assert!(!dir.join("never.db").exists());
    let _ = std::fs::remove_dir_all(&dir);
}
