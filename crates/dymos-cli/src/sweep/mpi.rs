//! `mpirun -n N dymos sweep ...` (cargo feature `mpi`): the cases spread over the ranks
//! with dynamic load balancing ([`dymos::batch::Batch::run_mpi_with`]). Rank 0 opens the
//! results file (and, with `--resume`, skips the cases it already holds), hands out one case
//! at a time to each other rank and records each result as it comes back (committed to
//! the file in groups, see [`super::store`]); ranks 1.. solve,
//! one case at a time each, and never touch the file, so no two ranks write it. Rank 0 does
//! not solve: `mpirun -n N` solves on `N - 1` ranks.
//!
//! Started without `mpirun`, or by `mpirun -n 1`, the sweep runs on threads as usual
//! (`--jobs`). Under `mpirun` with more ranks, `--jobs` is refused: each rank is one solver,
//! so the number of solvers is chosen with `mpirun -n`; so is `--warm-start` (a rank does
//! not see the solutions of the others).

use super::cases::CaseTable;
use super::{Recorder, Target, finish, open_store, progress, solve_case};
use crate::cli::SweepArgs;
use crate::run::Outcome;
use anyhow::{Result, anyhow, bail};
use dymos::batch::mpi::rsmpi::environment::Universe;
use dymos::batch::mpi::rsmpi::topology::{Communicator, SimpleCommunicator};
use dymos::batch::{Batch, Case, CaseResult, Neighbour, SinkError};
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
    if args.warm_start {
        if rank != 0 {
            return Ok(Outcome::NotConverged);
        }
        bail!(
            "--warm-start under mpirun ({size} ranks): a rank solves its cases without the \
             other ranks' solutions; drop --warm-start, or run without mpirun to warm-start \
             on threads"
        );
    }
    let solve =
        |case: &Case, _: Option<Neighbour>| solve_case(target, args, table, case.index(), None);
    let mut no_sink = |_: CaseResult| -> Result<(), SinkError> { Ok(()) };
    if rank != 0 {
        Batch::new(Vec::new()).run_mpi_with(world, solve, &mut no_sink)?;
        return Ok(Outcome::Success);
    }
    let (mut store, done) = match open_store(args, table) {
        Ok(s) => s,
        Err(e) => {
            // An empty batch sends every other rank home before the error is reported.
            Batch::new(Vec::new()).run_mpi_with(world, solve, &mut no_sink)?;
            return Err(e);
        }
    };
    let cases: Vec<Case> = (0..table.rows.len())
        .filter(|i| !done.contains(i))
        .map(|i| Case::new(i, table.case(i)))
        .collect();
    if !args.quiet {
        eprintln!(
            "{}: {} cases ({} already in {}), {} on {size} MPI ranks (rank 0 hands out the cases and writes the results, {} solve)",
            args.problem,
            table.rows.len(),
            done.len(),
            args.out.display(),
            cases.len(),
            size - 1
        );
    }
    let t0 = Instant::now();
    let mut sink = Recorder {
        store: &mut store,
        progress: progress::Progress::new(table.rows.len(), done.len(), args.quiet),
        table,
    };
    let summary = Batch::new(cases).run_mpi_with(world, solve, &mut sink);
    sink.progress.finish();
    let flushed = store.flush();
    let summary = summary?;
    flushed?;
    finish(args, table, &store, &summary, t0, Some(size))
}
