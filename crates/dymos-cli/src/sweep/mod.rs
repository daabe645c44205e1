//! `dymos sweep`: one problem solved once per case of a table, the cases in parallel on
//! rayon threads, each result written to one SQLite file by one writer thread as it
//! finishes (committed in groups, see [`store`]), then a CSV summary beside it.
//!
//! The batch itself runs in the library ([`dymos::batch::Batch::run_with`]): it takes a
//! closure that solves one case (here: a built-in problem or a problem file with the
//! case's values) and a sink that records one result (here: the results file, the
//! progress display), so the same runner serves Rust programs and this command.

pub mod cases;
#[cfg(feature = "mpi")]
mod mpi;
mod plot;
mod progress;
pub mod random;
pub mod store;

pub use dymos::batch::CaseResult;

use crate::cli::SweepArgs;
use crate::run::Outcome;
use anyhow::{Context, Result, bail};
use cases::CaseTable;
use dymos::batch::{Batch, BatchSummary, Case, Neighbour, ResultSink, SinkError};
use dymos_nlp::NlpSettings;
use dymos_problems::{BuiltinProblem, RunOptions};
use std::collections::BTreeMap;
use std::path::Path;
use std::time::Instant;

/// How one case is solved: a built-in problem, or a problem file loaded with the case's
/// overrides.
enum Target {
    Builtin(&'static dyn BuiltinProblem),
    File { path: std::path::PathBuf },
}

/// `dymos sweep`.
pub fn sweep(args: SweepArgs) -> Result<Outcome> {
    let (table, target) = prepare(&args)?;
    // Under `mpirun -n N` (N > 1) the cases go over the ranks instead (sweep/mpi.rs).
    #[cfg(feature = "mpi")]
    if let Some(world) = mpi::world()? {
        return mpi::sweep(&world, &args, &table, &target);
    }
    let (mut store, done) = open_store(&args, &table)?;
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
    let cases: Vec<Case> = pending
        .iter()
        .map(|&i| Case::new(i, table.case(i)))
        .collect();
    let batch = Batch::new(cases).jobs(jobs).warm_start(args.warm_start);
    let solve = |case: &Case, warm: Option<Neighbour>| {
        solve_case(&target, &args, &table, case.index(), warm)
    };
    let mut sink = Recorder {
        store: &mut store,
        progress: progress::Progress::new(table.rows.len(), done.len(), args.quiet),
        table: &table,
    };
    let summary = run_batch(&batch, solve, &mut sink);
    sink.progress.finish();
    // The last group is committed also when the batch stopped on an error (the batch's
    // error is the one reported).
    let flushed = store.flush();
    let summary = summary?;
    flushed?;
    finish(&args, &table, &store, &summary, t0, None)
}

/// Run the batch: the one place where a sweep's cases are solved (on this process's
/// threads; an MPI build hands them out to ranks here, with `sink` on rank 0 only).
fn run_batch<S, K>(batch: &Batch, solve: S, sink: &mut K) -> Result<BatchSummary>
where
    S: Fn(&Case, Option<Neighbour>) -> CaseResult + Sync,
    K: ResultSink + ?Sized,
{
    Ok(batch.run_with(solve, sink)?)
}

/// Where each finished case goes: the progress display, then the results file (its pending
/// group, committed by [`store::Store::write`] when full). One thread calls it, so the file
/// has one writer.
struct Recorder<'a> {
    store: &'a mut store::Store,
    progress: progress::Progress,
    table: &'a CaseTable,
}

impl ResultSink for Recorder<'_> {
    fn record(&mut self, r: CaseResult) -> Result<(), SinkError> {
        self.progress.record(&r, &self.table.label(r.index));
        self.store.write(r)?;
        Ok(())
    }
}

/// The case table and the problem of a sweep, every input checked before anything runs.
fn prepare(args: &SweepArgs) -> Result<(CaseTable, Target)> {
    let table = case_table(args)?;
    if let Some(n) = table.names.iter().find(|n| args.extra.contains_key(*n)) {
        bail!("option '{n}' is both swept and given as --{n}; drop one");
    }
    dymos_nlp::solver_by_name(&args.solver)?;
    if let Some(p) = &args.plot {
        plot::check(p)?;
    }
    if !(args.tol.is_finite() && args.tol > 0.0) {
        bail!("--tol must be a positive number, got {}", args.tol);
    }
    check_paths(args)?;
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
            file_problem(path, args, &table, i)
                .with_context(|| format!("case {i} ({})", table.label(i)))?;
        }
    }
    // Colorings are shared through the process's memory cache only: no two threads write
    // a cache file.
    dymos_model::ColoringCache::set_enabled(true);
    dymos_model::ColoringCache::set_dir(None);
    Ok((table, target))
}

/// The files a sweep writes must not be one another or its case table: the CSV summary
/// is `--out` with the extension `.csv`, so `--out s.csv` or `--cases s.csv --out s.db`
/// would overwrite the results file or the user's cases with the summary.
fn check_paths(args: &SweepArgs) -> Result<()> {
    let same = |a: &Path, b: &Path| match (a.canonicalize(), b.canonicalize()) {
        (Ok(a), Ok(b)) => a == b,
        _ => a == b,
    };
    let summary = args.out.with_extension("csv");
    if same(&summary, &args.out) {
        bail!(
            "--out {}: the CSV summary is written beside the results file as the same name with .csv, \
             which here is the results file itself; give --out a name ending in .db",
            args.out.display()
        );
    }
    if args.random.is_empty()
        && let Some(cases) = &args.cases
        && same(Path::new(cases), &summary)
    {
        bail!(
            "--cases {cases} --out {}: the CSV summary ({}) would overwrite the case table; \
             give --out another name (e.g. {})",
            args.out.display(),
            summary.display(),
            args.out
                .with_file_name(format!(
                    "{}-results.db",
                    args.out
                        .file_stem()
                        .map_or("sweep".into(), |s| s.to_string_lossy())
                ))
                .display()
        );
    }
    if let Some(plot) = &args.plot
        && (same(plot, &args.out) || same(plot, &summary))
    {
        bail!(
            "--plot {}: the same file as the results ({}) or their CSV summary ({}); give the plot another name",
            plot.display(),
            args.out.display(),
            summary.display()
        );
    }
    Ok(())
}

/// The results file: a new one, or the one being resumed with the cases it holds.
fn open_store(
    args: &SweepArgs,
    table: &CaseTable,
) -> Result<(store::Store, std::collections::BTreeSet<usize>)> {
    let settings = settings_text(args);
    let key = store::BatchKey {
        problem: &args.problem,
        settings: &settings,
        table,
    };
    if args.resume {
        store::Store::resume(&args.out, &key)
    } else {
        Ok((store::Store::create(&args.out, &key)?, Default::default()))
    }
}

/// After the batch: the CSV summary, the plot, the final count (`mpi_ranks`: the world
/// size when the cases went over MPI ranks, for the count's wording).
fn finish(
    args: &SweepArgs,
    table: &CaseTable,
    store: &store::Store,
    summary: &BatchSummary,
    t0: Instant,
    mpi_ranks: Option<i32>,
) -> Result<Outcome> {
    let total = table.rows.len();
    let csv = args.out.with_extension("csv");
    let rows = store.write_csv(table, &csv)?;
    if let Some(p) = &args.plot {
        let n = plot::write(
            p,
            &args.problem,
            table,
            &store.objectives()?,
            !args.random.is_empty(),
        )?;
        if !args.quiet {
            eprintln!("plot of {n} cases: {}", p.display());
        }
    }
    let on = match mpi_ranks {
        Some(n) => format!(" on {n} MPI ranks (1 dispatching, {} solving;", n - 1),
        None => " (".to_string(),
    };
    println!(
        "{} cases solved in {:.2} s{on}{} not converged); results {} ({rows} rows), summary {}",
        summary.cases,
        t0.elapsed().as_secs_f64(),
        summary.failed,
        args.out.display(),
        csv.display()
    );
    Ok(if summary.failed == 0 && rows == total {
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
    if args.warm_start {
        parts.push("warm-start".into());
    }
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
fn solve_case(
    target: &Target,
    args: &SweepArgs,
    table: &CaseTable,
    i: usize,
    warm: Option<Neighbour>,
) -> CaseResult {
    let t0 = Instant::now();
    let options = |extra| {
        let mut o = run_options(args, extra);
        o.warm_start = warm.map(|n| n.solution.clone());
        o
    };
    let run = || -> Result<dymos_problems::RunSummary> {
        match target {
            Target::Builtin(p) => {
                let mut extra = args.extra.clone();
                extra.extend(table.case(i).map(|(n, v)| (n.to_string(), v.to_string())));
                Ok(p.run(&options(extra))?)
            }
            Target::File { path } => {
                let f = file_problem(path, args, table, i)?;
                Ok(f.run(&options(BTreeMap::new()))?)
            }
        }
    };
    match run() {
        Ok(s) => {
            let keep = args.warm_start && s.status.is_success();
            let mut r = CaseResult::from_run(i, s.result, t0.elapsed().as_secs_f64());
            r.outputs = s.values;
            // Kept for the neighbours' warm start only (the batch drops it after).
            if !keep {
                r.timeseries.clear();
            }
            r.warm_from = warm.map(|n| n.index);
            r
        }
        Err(e) => CaseResult::failed(i, "error", t0.elapsed().as_secs_f64(), crate::message(&e)),
    }
}

/// The case table of the arguments: a CSV file, grids, or Monte Carlo draws.
fn case_table(args: &SweepArgs) -> Result<CaseTable> {
    if !args.random.is_empty() {
        let Some(n) = &args.cases else {
            bail!("--random needs --cases N, the number of draws (and --seed S)");
        };
        let n: usize = match n.trim().parse() {
            Ok(n) if n >= 1 => n,
            _ => bail!(
                "--cases {n}: with --random, --cases is the number of cases to draw, a whole number 1 or more"
            ),
        };
        return random::from_random(&args.random, n, args.seed);
    }
    if args.seed.is_some() {
        bail!("--seed applies to --random draws; give --random NAME=uniform(LO,HI) or drop --seed");
    }
    match &args.cases {
        Some(path) => CaseTable::from_csv(Path::new(path)),
        None => CaseTable::from_grids(&args.grid),
    }
}
