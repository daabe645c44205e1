//! `mpirun -n N dymos sweep ...` (cargo feature `mpi`): the cases spread over the ranks
//! with dynamic load balancing ([`dymos::batch::Batch::run_mpi_with`]). Rank 0 opens the
//! results file (and, with `--resume`, skips the cases it already holds), hands out one case
//! at a time to each other rank and writes each result as it comes back; ranks 1.. solve,
//! one case at a time each, and never touch the file, so no two ranks write it. Rank 0 does
//! not solve: `mpirun -n N` solves on `N - 1` ranks.
//!
//! Started without `mpirun`, or by `mpirun -n 1`, the sweep runs on threads as usual
//! (`--jobs`). Under `mpirun` with more ranks, `--jobs` is refused: each rank is one solver,
//! so the number of solvers is chosen with `mpirun -n`.

use super::cases::CaseTable;
use super::{Target, settings_text, solve_case, store};
use crate::cli::SweepArgs;
use crate::run::Outcome;
use anyhow::{Result, anyhow, bail};
use dymos::batch::mpi::rsmpi::environment::Universe;
use dymos::batch::mpi::rsmpi::topology::{Communicator, SimpleCommunicator};
use dymos::batch::{Batch, Case, SinkError};
use std::time::Instant;

/// The MPI world of a process that `mpirun` started with more than one rank. MPI is
/// finalized when it is dropped.
pub(super) struct World {
    world: SimpleCommunicator,
    // Dropped last: finalizes MPI.
    _universe: Universe,
}

/// Environment variables that MPI launchers set in every rank they start (Open MPI, PMIx,
/// MPICH's Hydra, Intel MPI, Slurm's `srun --mpi=pmi2`).
const LAUNCHER_VARS: [&str; 4] = ["OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "PMI_RANK"];

/// The MPI world when this process was started by an MPI launcher with more than one rank,
/// else `None` (MPI is not even initialized without a launcher, so a plain `dymos sweep`
/// never pays MPI's start-up).
pub(super) fn world() -> Result<Option<World>> {
    if !LAUNCHER_VARS.iter().any(|v| std::env::var_os(v).is_some()) {
        return Ok(None);
    }
    let universe = dymos::batch::mpi::rsmpi::initialize()
        .ok_or_else(|| anyhow!("MPI was already initialized in this process"))?;
    let world = universe.world();
    if world.size() < 2 {
        return Ok(None);
    }
    Ok(Some(World {
        world,
        _universe: universe,
    }))
}

/// `dymos sweep` over the ranks of `world`, once the case table and the problem are
/// checked (every rank checks the same arguments, so a bad input stops every rank before
/// any message is sent). Rank 0 returns the batch's outcome; the other ranks
/// [`Outcome::Success`] once rank 0 sends them home.
pub(super) fn sweep(
    world: &World,
    args: &SweepArgs,
    table: &CaseTable,
    target: &Target,
) -> Result<Outcome> {
    let world = &world.world;
    let (rank, size) = (world.rank(), world.size());
    if let Some(n) = args.jobs {
        // The same refusal on every rank; only rank 0 says it.
        if rank != 0 {
            return Ok(Outcome::NotConverged);
        }
        bail!(
            "--jobs {n} under mpirun ({size} ranks): each rank but 0 solves one case at a time, \
             so mpirun -n sets the number of solvers (here {}); drop --jobs, or run without \
             mpirun to solve on {n} threads",
            size - 1
        );
    }
    let solve = |case: &Case, _: Option<dymos::batch::Neighbour>| {
        to_batch(solve_case(target, args, table, case.index()))
    };
    if rank != 0 {
        let mut no_sink = |_: dymos::batch::CaseResult| -> Result<(), SinkError> { Ok(()) };
        Batch::new(Vec::new()).run_mpi_with(world, solve, &mut no_sink)?;
        return Ok(Outcome::Success);
    }
    let settings = settings_text(args);
    let key = store::BatchKey {
        problem: &args.problem,
        settings: &settings,
        table,
    };
    let opened = match args.resume {
        true => store::Store::resume(&args.out, &key),
        false => store::Store::create(&args.out, &key).map(|s| (s, Default::default())),
    };
    let (mut store, done) = match opened {
        Ok(s) => s,
        Err(e) => {
            // An empty batch sends every other rank home before the error is reported.
            let mut none = |_: dymos::batch::CaseResult| -> Result<(), SinkError> { Ok(()) };
            Batch::new(Vec::new()).run_mpi_with(world, solve, &mut none)?;
            return Err(e);
        }
    };
    let cases: Vec<Case> = (0..table.rows.len())
        .filter(|i| !done.contains(i))
        .map(|i| Case::new(i, table.case(i)))
        .collect();
    let pending = cases.len();
    if !args.quiet {
        eprintln!(
            "{}: {} cases ({} already in {}), {pending} on {size} MPI ranks (rank 0 hands out the cases and writes the results, {} solve)",
            args.problem,
            table.rows.len(),
            done.len(),
            args.out.display(),
            size - 1
        );
    }
    let t0 = Instant::now();
    let total = table.rows.len();
    let (mut failed, mut finished) = (0usize, done.len());
    let mut sink = |r: dymos::batch::CaseResult| -> Result<(), SinkError> {
        let r = from_batch(r);
        store.write(&r).map_err(|e| -> SinkError { e.into() })?;
        finished += 1;
        if !r.success {
            failed += 1;
        }
        if !args.quiet {
            let obj = r.objective.map_or("-".to_string(), |o| format!("{o:.6}"));
            eprintln!(
                "[{finished}/{total}] case {} {}: {} objective {obj}",
                r.index,
                table.label(r.index),
                r.status
            );
        }
        Ok(())
    };
    Batch::new(cases).run_mpi_with(world, solve, &mut sink)?;
    let csv = args.out.with_extension("csv");
    let rows = store.write_csv(table, &csv)?;
    println!(
        "{pending} cases solved in {:.2} s on {size} MPI ranks (1 dispatching, {} solving; {failed} not converged); results {} ({rows} rows), summary {}",
        t0.elapsed().as_secs_f64(),
        size - 1,
        args.out.display(),
        csv.display()
    );
    Ok(if failed == 0 && rows == total {
        Outcome::Success
    } else {
        Outcome::NotConverged
    })
}

/// The sweep's result as the library's (the same fields; the sweep keeps no timeseries).
fn to_batch(r: super::CaseResult) -> dymos::batch::CaseResult {
    dymos::batch::CaseResult {
        index: r.index,
        status: r.status,
        success: r.success,
        objective: r.objective,
        iterations: r.iterations,
        seconds: r.seconds,
        message: r.message,
        outputs: r.outputs,
        timeseries: Vec::new(),
        warm_from: None,
    }
}

/// The library's result as the sweep's store records it.
fn from_batch(r: dymos::batch::CaseResult) -> super::CaseResult {
    super::CaseResult {
        index: r.index,
        status: r.status,
        success: r.success,
        objective: r.objective,
        iterations: r.iterations,
        seconds: r.seconds,
        message: r.message,
        outputs: r.outputs,
    }
}
