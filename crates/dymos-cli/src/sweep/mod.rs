//! `dymos sweep`: one problem solved once per case of a table, the cases in parallel on
//! rayon threads, each result written to one SQLite file as it finishes by one writer
//! thread (see [`store`]), then a CSV summary beside it.
//!
//! The batch runner [`run_batch`] knows nothing of problems: it takes a closure that
//! solves one case and a closure that records one result, so the same runner serves
//! built-in problems and problem files.

pub mod cases;
#[cfg(feature = "mpi")]
mod mpi;
pub mod store;

use crate::cli::SweepArgs;
use crate::run::Outcome;
use anyhow::{Context, Result, bail};
use cases::CaseTable;
use dymos_nlp::NlpSettings;
use dymos_problems::{BuiltinProblem, RunOptions};
use rayon::prelude::*;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc;
use std::time::Instant;

/// The result of one case, as recorded.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The case's row in the table.
    pub index: usize,
    /// How it ended: the solver's status (`optimal`, `iteration_limit`, ...), or `error`
    /// when the problem could not be built or solved, or `panic`.
    pub status: String,
    /// Whether the solve converged.
    pub success: bool,
    /// The objective at the end of the solve (`None` when there was no solve).
    pub objective: Option<f64>,
    /// Solver iterations (`None` when there was no solve).
    pub iterations: Option<usize>,
    /// Wall-clock seconds of the case.
    pub seconds: f64,
    /// The solver's message, or the error.
    pub message: String,
    /// The problem's named results (for example `t_f`).
    pub outputs: Vec<(String, f64)>,
}

/// Solve the cases `pending` on `jobs` threads with `solve`, handing each result to
/// `record` on one thread as soon as it is ready (so `record` is the only writer). A case
/// whose `solve` panics is recorded with status `panic` and the batch goes on; when `record`
/// fails no further case starts and the error is returned.
pub fn run_batch<S, W>(pending: &[usize], jobs: usize, solve: S, record: W) -> Result<()>
where
    S: Fn(usize) -> CaseResult + Sync,
    W: FnMut(CaseResult) -> Result<()> + Send,
{
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs)
        .thread_name(|i| format!("dymos-sweep-{i}"))
        .build()
        .context("starting the sweep's threads")?;
    let stop = AtomicBool::new(false);
    let (tx, rx) = mpsc::channel::<CaseResult>();
    std::thread::scope(|scope| {
        let stop = &stop;
        let writer = scope.spawn(move || {
            let mut record = record;
            for r in rx {
                if let Err(e) = record(r) {
                    stop.store(true, Ordering::Relaxed);
                    return Err(e);
                }
            }
            Ok(())
        });
        pool.install(|| {
            pending.par_iter().for_each_with(tx, |tx, &i| {
                if stop.load(Ordering::Relaxed) {
                    return;
                }
                let t0 = Instant::now();
                let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| solve(i)))
                    .unwrap_or_else(|p| CaseResult {
                        index: i,
                        status: "panic".into(),
                        success: false,
                        objective: None,
                        iterations: None,
                        seconds: t0.elapsed().as_secs_f64(),
                        message: panic_text(&p),
                        outputs: Vec::new(),
                    });
                // The writer only stops receiving after a failed write (then `stop` is set).
                let _ = tx.send(r);
            });
        });
        writer
            .join()
            .unwrap_or_else(|_| bail!("the sweep's writer thread panicked"))
    })
}

/// The text of a panic's payload.
fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}

/// How one case is solved: a built-in problem, or a problem file loaded with the case's
/// overrides.
enum Target {
    Builtin(&'static dyn BuiltinProblem),
    File { path: std::path::PathBuf },
}

/// `dymos sweep`.
pub fn sweep(args: SweepArgs) -> Result<Outcome> {
    let table = match &args.cases {
        Some(path) => CaseTable::from_csv(path)?,
        None => CaseTable::from_grids(&args.grid)?,
    };
    if let Some(n) = table.names.iter().find(|n| args.extra.contains_key(*n)) {
        bail!("option '{n}' is both swept and given as --{n}; drop one");
    }
    dymos_nlp::solver_by_name(&args.solver)?;
    if !(args.tol.is_finite() && args.tol > 0.0) {
        bail!("--tol must be a positive number, got {}", args.tol);
    }
    let target = if crate::problem_file::is_problem_file(&args.problem) {
        if !Path::new(&args.problem).is_file() {
            bail!("problem file '{}' does not exist", args.problem);
        }
        Target::File {
            path: args.problem.clone().into(),
        }
    } else {
        if !args.set.is_empty() {
            bail!(
                "--set applies to problem files (a path ending in .toml); '{}' is a built-in problem, whose options are --KEY VALUE (see dymos list)",
                args.problem
            );
        }
        let p = dymos_problems::by_name(&args.problem)?;
        let known = p.options();
        for n in table.names.iter().chain(args.extra.keys()) {
            if !known.iter().any(|(k, _)| k == n) {
                let list: Vec<&str> = known.iter().map(|(k, _)| *k).collect();
                bail!(
                    "unknown option '{n}' for problem '{}'; its options: {}",
                    p.name(),
                    if list.is_empty() {
                        "none".to_string()
                    } else {
                        list.join(", ")
                    }
                );
            }
        }
        Target::Builtin(p)
    };
    // Every case of a problem file is loaded once before any solve, so that an unknown key
    // or a bad value is reported before anything runs.
    if let Target::File { path } = &target {
        for i in 0..table.rows.len() {
            file_problem(path, &args, &table, i)
                .with_context(|| format!("case {i} ({})", table.label(i)))?;
        }
    }
    // Colorings are shared through the process's memory cache only: no two threads write
    // a cache file.
    dymos_model::ColoringCache::set_enabled(true);
    dymos_model::ColoringCache::set_dir(None);
    // Under `mpirun -n N` (N > 1) the cases go over the ranks instead (sweep/mpi.rs).
    #[cfg(feature = "mpi")]
    if let Some(world) = mpi::world()? {
        return mpi::sweep(&world, &args, &table, &target);
    }
    let settings = settings_text(&args);
    let key = store::BatchKey {
        problem: &args.problem,
        settings: &settings,
        table: &table,
    };
    let (mut store, done) = if args.resume {
        store::Store::resume(&args.out, &key)?
    } else {
        (store::Store::create(&args.out, &key)?, Default::default())
    };
    let pending: Vec<usize> = (0..table.rows.len())
        .filter(|i| !done.contains(i))
        .collect();
    let jobs = args.jobs.unwrap_or_else(|| {
        std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
    });
    if !args.quiet {
        eprintln!(
            "{}: {} cases ({} already in {}), {} on {jobs} threads",
            args.problem,
            table.rows.len(),
            done.len(),
            args.out.display(),
            pending.len()
        );
    }
    let t0 = Instant::now();
    let mut failed = 0usize;
    let mut finished = done.len();
    let total = table.rows.len();
    let solve = |i: usize| solve_case(&target, &args, &table, i);
    run_batch(&pending, jobs, solve, |r| {
        store.write(&r)?;
        finished += 1;
        if !r.success {
            failed += 1;
        }
        if !args.quiet {
            let obj = r.objective.map_or("-".to_string(), |o| format!("{o:.6}"));
            eprintln!(
                "[{finished}/{total}] case {} {}: {} objective {obj} ({} iterations, {:.2} s){}",
                r.index,
                table.label(r.index),
                r.status,
                r.iterations.map_or("-".to_string(), |n| n.to_string()),
                r.seconds,
                if r.success || r.message.is_empty() {
                    String::new()
                } else {
                    format!(": {}", r.message)
                }
            );
        }
        Ok(())
    })?;
    let csv = args.out.with_extension("csv");
    let rows = store.write_csv(&table, &csv)?;
    println!(
        "{} cases solved in {:.2} s ({failed} not converged); results {} ({rows} rows), summary {}",
        pending.len(),
        t0.elapsed().as_secs_f64(),
        args.out.display(),
        csv.display()
    );
    Ok(if failed == 0 && rows == total {
        Outcome::Success
    } else {
        Outcome::NotConverged
    })
}

/// The settings every case shares, as the text the results file keeps (a resume with other
/// settings is refused).
fn settings_text(args: &SweepArgs) -> String {
    let mut parts = vec![
        format!("solver={}", args.solver),
        format!("derivatives={:?}", args.derivatives),
        format!("tol={}", args.tol),
        format!("max-iter={}", args.max_iter),
        format!("recovery={:?}", args.recovery),
    ];
    parts.extend(args.extra.iter().map(|(k, v)| format!("--{k}={v}")));
    parts.extend(args.set.iter().map(|s| format!("--set {s}")));
    parts.join(" ")
}

/// The run options of case `i`: the shared settings, the shared problem options and the
/// case's values (as `dymos run` would build them, with no output).
fn run_options(args: &SweepArgs, extra: BTreeMap<String, String>) -> RunOptions {
    RunOptions {
        solver: args.solver.clone(),
        deriv_mode: args.derivatives.mode(),
        settings: NlpSettings {
            tol: args.tol,
            max_iter: args.max_iter,
            print_level: 0,
            ..NlpSettings::default()
        },
        extra,
        recovery: args.recovery.clone(),
        ..RunOptions::default()
    }
}

/// The problem file of case `i`: the file with the shared `--set`s, then the case's values
/// as `--set KEY=VALUE`.
fn file_problem(
    path: &Path,
    args: &SweepArgs,
    table: &CaseTable,
    i: usize,
) -> Result<crate::problem_file::FileProblem> {
    let mut sets = args.set.clone();
    sets.extend(table.case(i).map(|(n, v)| format!("{n}={v}")));
    let sets = crate::problem_file::overrides(path, &sets, &args.extra)?;
    crate::problem_file::FileProblem::load(path, &sets, &args.given)
}

/// Solve case `i` and summarize it (an error is a result with status `error`).
fn solve_case(target: &Target, args: &SweepArgs, table: &CaseTable, i: usize) -> CaseResult {
    let t0 = Instant::now();
    let run = || -> Result<dymos_problems::RunSummary> {
        match target {
            Target::Builtin(p) => {
                let mut extra = args.extra.clone();
                extra.extend(table.case(i).map(|(n, v)| (n.to_string(), v.to_string())));
                Ok(p.run(&run_options(args, extra))?)
            }
            Target::File { path } => {
                let f = file_problem(path, args, table, i)?;
                Ok(f.run(&run_options(args, BTreeMap::new()))?)
            }
        }
    };
    match run() {
        Ok(s) => CaseResult {
            index: i,
            status: s.status.as_str().to_string(),
            success: s.status.is_success(),
            objective: Some(s.objective),
            iterations: Some(s.iterations),
            seconds: t0.elapsed().as_secs_f64(),
            message: s.message.clone(),
            outputs: s.values.clone(),
        },
        Err(e) => CaseResult {
            index: i,
            status: "error".into(),
            success: false,
            objective: None,
            iterations: None,
            seconds: t0.elapsed().as_secs_f64(),
            message: crate::message(&e),
            outputs: Vec::new(),
        },
    }
}
