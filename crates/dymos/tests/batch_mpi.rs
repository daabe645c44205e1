//! `Batch::run_mpi` (cargo feature `mpi`, issue 19) on three MPI ranks: rank 0 hands out
//! the cases and alone calls the sink, ranks 1 and 2 solve. Each rank is this test binary
//! started by `mpirun` on the ignored test `mpi_rank`; the driving test compares what rank 0
//! recorded with the same batch on one thread in this process.
//!
//! The problem is the double integrator `x'' = u`, `|u| <= 1`, from rest to rest in `T`
//! seconds going as far as it can: bang-bang with the switch at `T/2`, so `x(T) = T^2/4`
//! (closed form). One case's `T` is not a number (status `error`), one case's build panics
//! (status `panic`): both are recorded like any other case.
//!
//! Needs `mpirun` on the PATH (or `$MPIRUN`); without it the test prints why it skips, and
//! with `DYMOS_REQUIRE_MPI=1` (CI) it fails instead.
//!
//! Its own test binary, not a module of `dymos_suite` (tests/suite/): each MPI rank runs this
//! binary, and a binary of one test keeps every rank's process to what the test needs.
#![cfg(feature = "mpi")]

use dymos::batch::mpi::rsmpi;
use dymos::batch::mpi::rsmpi::topology::Communicator;
use dymos::batch::{Batch, Case, CaseResult, SinkError};
use dymos::prelude::*;
use std::path::PathBuf;
use std::process::Command;

#[derive(Clone, Default)]
struct DoubleIntegrator {
    u: In,
    u_sq: Out,
}

impl Ode for DoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        self.u = s.input("u", "m/s**2");
        self.u_sq = s.output("u_sq", "m**2/s**4");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o[self.u_sq] = i[self.u] * i[self.u];
    }
}

/// The problem of one case (`T` its duration); `T = -1` panics, as a bug in a user's
/// build closure would.
fn build(case: &Case) -> Result<OptimalControlProblem, Box<dyn std::error::Error>> {
    let t = case.value("T")?;
    assert!(t > 0.0, "a panicking build for T = {t}");
    let mut phase = Phase::new("phase0", DoubleIntegrator::default(), GridSpec::radau(4, 3));
    phase.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(t),
    );
    phase.add_state("x", StateOptions::new("v").fix_initial(true));
    phase.add_state(
        "v",
        StateOptions::new("u").fix_initial(true).fix_final(true),
    );
    phase.add_control(
        "u",
        ControlOptions::new()
            .bounds(-1.0, 1.0)
            .continuity(false, false),
    );
    phase.add_objective("x", Loc::Final, -1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(phase);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    oc.set_time("phase0", 0.0, t)?;
    oc.set_linear_guess("phase0", "u", &[1.0], &[-1.0])?;
    Ok(oc)
}

/// Eight cases: six durations, one value that is not a number, one panicking build.
fn cases() -> Vec<Case> {
    ["1", "1.5", "2", "oops", "2.5", "-1", "3", "3.5"]
        .iter()
        .enumerate()
        .map(|(i, t)| Case::new(i, [("T", t)]))
        .collect()
}

/// A result as one line: index, status, success, objective bits, iterations, message.
fn line(r: &CaseResult) -> String {
    format!(
        "{} {} {} {:?} {:?} {:?}",
        r.index,
        r.status,
        r.success,
        r.objective.map(f64::to_bits),
        r.iterations,
        r.message
    )
}

/// One MPI rank (started by `mpirun` from the test below): rank 0 writes what its sink
/// received and its summary to `$DYMOS_MPI_RANK_OUT`, rank k its own summary to
/// `$DYMOS_MPI_RANK_OUT.k`. Ranks other than 0 get an empty batch: the cases are rank 0's.
#[test]
#[ignore = "one MPI rank's body: run under mpirun by run_mpi_on_three_ranks_records_what_one_thread_does"]
fn mpi_rank() {
    let Some(out) = std::env::var_os("DYMOS_MPI_RANK_OUT") else {
        return;
    };
    let universe = rsmpi::initialize().expect("MPI initialized once");
    let world = universe.world();
    let rank = world.rank();
    let batch = Batch::new(if rank == 0 { cases() } else { Vec::new() });
    let mut got: Vec<String> = Vec::new();
    let mut sink = |r: CaseResult| -> Result<(), SinkError> {
        got.push(line(&r));
        Ok(())
    };
    let s = batch
        .run_mpi(&world, build, &mut sink)
        .expect("the batch runs");
    let summary = format!("summary {} {} {}", s.cases, s.succeeded, s.failed);
    let path = match rank {
        0 => PathBuf::from(&out),
        k => PathBuf::from(format!("{}.{k}", out.to_string_lossy())),
    };
    got.push(summary);
    std::fs::write(path, got.join("\n")).unwrap();
}

/// `mpirun`, or why the test cannot run (a failure under `DYMOS_REQUIRE_MPI=1`).
fn mpirun() -> Option<PathBuf> {
    let bin = std::env::var_os("MPIRUN").map_or_else(|| PathBuf::from("mpirun"), PathBuf::from);
    match Command::new(&bin).arg("--version").output() {
        Ok(o) if o.status.success() => Some(bin),
        _ => {
            let why = format!(
                "{} not found (apt-get install openmpi-bin libopenmpi-dev, or set MPIRUN)",
                bin.display()
            );
            if std::env::var("DYMOS_REQUIRE_MPI").as_deref() == Ok("1") {
                panic!("DYMOS_REQUIRE_MPI=1 but {why}");
            }
            eprintln!("SKIPPED: {why}");
            None
        }
    }
}

/// Rank 0 records every case exactly once (the error and the panic too), with the same
/// statuses, iterations, messages and objectives bit for bit as one thread; the
/// objectives are the closed form's; ranks 1 and 2 solved all the cases between them.
#[test]
fn run_mpi_on_three_ranks_records_what_one_thread_does() {
    let Some(mpirun) = mpirun() else { return };
    let dir = std::env::temp_dir().join(format!("dymos-batch-mpi-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("rank0.txt");
    let o = Command::new(&mpirun)
        .args(["-n", "3", "--oversubscribe"])
        .arg(std::env::current_exe().unwrap())
        .args(["--exact", "mpi_rank", "--ignored", "--test-threads=1"])
        .env("DYMOS_MPI_RANK_OUT", &out)
        .env("OMPI_ALLOW_RUN_AS_ROOT", "1")
        .env("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1")
        .output()
        .expect("mpirun runs");
    let log = format!(
        "{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(o.status.success(), "mpirun:\n{log}");
    let text = std::fs::read_to_string(&out).unwrap_or_else(|e| panic!("{e}:\n{log}"));
    let mut got: Vec<&str> = text.lines().collect();
    assert_eq!(got.pop(), Some("summary 8 6 2"), "{text}");
    got.sort_by_key(|l| l.split(' ').next().unwrap().parse::<usize>().unwrap());

    let mut threads: Vec<CaseResult> = Vec::new();
    let mut sink = |r: CaseResult| -> Result<(), SinkError> {
        threads.push(r);
        Ok(())
    };
    Batch::new(cases()).jobs(1).run(build, &mut sink).unwrap();
    threads.sort_by_key(|r| r.index);
    let want: Vec<String> = threads.iter().map(line).collect();
    assert_eq!(got, want);
    assert_eq!(threads[3].status, "error");
    assert!(
        threads[3].message.contains("oops"),
        "{}",
        threads[3].message
    );
    assert_eq!(threads[5].status, "panic");
    assert!(
        threads[5].message.contains("a panicking build"),
        "{}",
        threads[5].message
    );
    for r in threads.iter().filter(|r| r.success) {
        let t: f64 = cases()[r.index].value("T").unwrap();
        let x = r.objective.unwrap();
        assert!((x - t * t / 4.0).abs() < 1e-6, "T = {t}: x(T) = {x}");
    }
    // The solving ranks' own summaries: together every case, once.
    let solved: usize = (1..=2)
        .map(|k| {
            let s = std::fs::read_to_string(format!("{}.{k}", out.display())).unwrap();
            let n: Vec<usize> = s
                .trim_start_matches("summary ")
                .split(' ')
                .map(|x| x.parse().unwrap())
                .collect();
            assert_eq!(n[0], n[1] + n[2], "rank {k}: {s}");
            n[0]
        })
        .sum();
    assert_eq!(solved, 8);
    let _ = std::fs::remove_dir_all(&dir);
}
