//! The commands: `list`, `run` and `solvers`.

use crate::cli::{Hessian, RunArgs};
use crate::output::{self, Out};
use anyhow::{Result, bail};
use dymos_nlp::{HessianMode, NlpSettings, OptionValue};
use dymos_problems::{BuiltinProblem, IterationCallback, ProblemError, RunOptions};
use std::io::Write;
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};

/// How a command ended, as the process exit code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Done (for `run`: the solve converged).
    Success,
    /// `run` solved without converging (iteration limit, infeasible, ...).
    NotConverged,
}

/// `dymos list`: every built-in problem with its description and options.
pub fn list() -> Result<Outcome> {
    let mut out = std::io::stdout().lock();
    for p in dymos_problems::all() {
        writeln!(out, "{}\n    {}", p.name(), p.description())?;
        for (name, help) in p.options() {
            writeln!(out, "    --{:<24} {help}", format!("{name} <VALUE>"))?;
        }
    }
    Ok(Outcome::Success)
}

/// `dymos solvers`: the compiled-in backends, the default marked.
pub fn solvers() -> Result<Outcome> {
    let mut out = std::io::stdout().lock();
    let default = dymos_nlp::default_solver();
    let names = dymos_nlp::available_solvers();
    if names.is_empty() {
        writeln!(
            out,
            "no solver backend compiled in (enable the ripopt, pounce or ipopt feature)"
        )?;
        return Ok(Outcome::Success);
    }
    for n in names {
        let mark = if n == default.name() {
            "  (default)"
        } else {
            ""
        };
        writeln!(out, "{n}{mark}")?;
    }
    Ok(Outcome::Success)
}

/// `dymos run`: validate the arguments, solve while printing the iteration log, print the
/// summary, write the timeseries CSV and the JSON.
pub fn run(mut args: RunArgs) -> Result<Outcome> {
    let file = match crate::problem_file::is_problem_file(&args.problem) {
        true => {
            let path = std::path::PathBuf::from(&args.problem);
            let sets = crate::problem_file::overrides(&path, &args.set, &args.extra)?;
            let f = crate::problem_file::FileProblem::load(&path, &sets, &args.given)?;
            // The recording, the restart check and the output directory name the problem.
            args.problem = f.name().to_string();
            Some(f)
        }
        false => {
            if !args.set.is_empty() {
                bail!(
                    "--set applies to problem files (a path ending in .toml); '{}' is a built-in problem, whose options are --KEY VALUE (see dymos list)",
                    args.problem
                );
            }
            None
        }
    };
    let problem: &dyn BuiltinProblem = match &file {
        Some(f) => f,
        None => dymos_problems::by_name(&args.problem)?,
    };
    if file.is_none() {
        check_options(problem, &args)?;
    }
    // Resolve the solver up front, so a bad name is reported before any work.
    dymos_nlp::solver_by_name(&args.solver)?;
    if !(args.tol.is_finite() && args.tol > 0.0) {
        bail!("--tol must be a positive number, got {}", args.tol);
    }
    crate::preflight::check(&args, problem.name())?;
    let json_stdout = args.json.as_deref().is_some_and(|p| p.as_os_str() == "-");
    let out = Out::new(json_stdout);
    // Lines the live log printed (a backend that reports no live iterations gets its
    // history printed after the solve instead).
    let lines = Arc::new(AtomicUsize::new(0));
    let mut opts = RunOptions {
        solver: args.solver.clone(),
        deriv_mode: args.derivatives.mode(),
        settings: NlpSettings {
            tol: args.tol,
            max_iter: args.max_iter,
            print_level: if args.verbose { 5 } else { 0 },
            hessian: match args.hessian {
                Hessian::Exact => HessianMode::Exact,
                Hessian::Lbfgs => HessianMode::LimitedMemory,
            },
            options: backend_options(&args.option)?,
            ..NlpSettings::default()
        },
        extra: args.extra.clone(),
        // With --verbose the backend prints its own log live; the uniform log follows the
        // solve then, so that the two do not interleave.
        on_iteration: (!args.quiet && !args.verbose && !args.compare_derivatives)
            .then(|| live_log(out, lines.clone())),
        on_setup: (!args.quiet).then(|| {
            dymos_problems::SetupCallback::new(|i| output::progress(&output::setup_done_line(i)))
        }),
        simulate: args.simulate,
        setup_only: false,
        refine: refine_options(&args)?,
        recovery: args.recovery.clone(),
        multi_start: dymos::run::MultiStart::new(args.multi_start).seed(args.seed),
        consistency_passes: args.consistency_passes,
        auto_scale: args.auto_scale,
        // Only what prints it pays for the scaling report.
        scaling_report: args.verbose || args.scaling_report || args.report.is_some(),
        parallelism: dymos_model::Parallelism::new()
            .threads(dymos_model::Threads::from_count(args.threads)),
        ..RunOptions::default()
    };
    crate::coloring::configure_cache(
        problem.name(),
        args.out.as_deref(),
        !args.no_files,
        !args.no_coloring_cache,
    );
    if let Some(path) = &args.restart {
        opts.restart = Some(crate::record::restart_guess(path, problem.name())?);
    }
    let recording = match &args.record {
        Some(path) => Some(crate::record::Recording::create(
            path,
            crate::record::run_info(&args)?,
        )?),
        None => None,
    };
    // The recorder commits an iteration before the live log prints it.
    opts.on_iterate = recording
        .as_ref()
        .map(|r| r.callback(opts.on_iteration.take()));
    opts.on_attempt = recording.as_ref().map(|r| r.attempt_callback());
    if args.compare_derivatives {
        return compare(problem, &opts, &out);
    }
    if !args.quiet {
        output::progress(&format!("{}: setting up ...\n", problem.name()));
    }
    let summary = {
        // Whatever a backend prints itself (IPOPT's banner, a verbose log) must not reach a
        // JSON stdout.
        let _guard = json_stdout.then(crate::redirect::StdoutToStderr::new);
        problem.run(&opts).map_err(|e| explain(problem, e))?
    };
    if let Some(w) = &summary.coloring_warning {
        eprintln!("warning: {w}");
    }
    for w in summary.setup_warnings.iter().chain(&summary.warnings) {
        eprintln!("warning: {w}");
    }
    if args.quiet {
        output::print_one_line(&out, &summary);
    } else {
        if lines.load(Ordering::Relaxed) == 0 {
            output::print_history(&out, &summary.history);
        } else {
            out.write("\n");
        }
        output::print_table(&out, &summary, args.verbose);
        if summary.attempts.len() > 1 {
            out.write(&format!(
                "\n{}\n{}",
                crate::attempts::heading(&summary.attempts),
                crate::attempts::table(&summary.attempts)
            ));
        }
        if args.verbose || args.scaling_report {
            crate::scaling::print(&out, &summary, args.scaling_report);
        }
        if let Some(r) = &summary.refine {
            out.write(&format!("\ngrid refinement\n{}", r.table()));
        }
    }
    if !args.no_files && !summary.timeseries.is_empty() {
        let dir = args
            .out
            .clone()
            .unwrap_or_else(|| crate::files::default_out_dir(problem.name()));
        let path = crate::files::write_timeseries(&dir, &summary)?;
        if !args.quiet {
            out.write(&format!(
                "csv           {} ({} columns)\n",
                path.display(),
                summary.timeseries.len()
            ));
        }
    }
    if !args.no_files && !summary.sim_timeseries.is_empty() {
        let dir = args
            .out
            .clone()
            .unwrap_or_else(|| crate::files::default_out_dir(problem.name()));
        let path = crate::files::write_simulation(&dir, &summary)?;
        if !args.quiet {
            out.write(&format!("simulation    {}\n", path.display()));
        }
    }
    if let (Some(rec), Some(path)) = (&recording, &args.record) {
        rec.finish(&summary)?;
        if !args.quiet {
            out.write(&format!("recording     {}\n", path.display()));
        }
    }
    if let Some(dir) = &args.plot {
        write_plots(&out, dir, &summary, args.quiet)?;
    }
    if let Some(path) = &args.report {
        crate::report::write(path, &summary)?;
        if !args.quiet {
            out.write(&format!("report        {}\n", path.display()));
        }
    }
    let json = output::to_json(&summary);
    crate::output::write_json(args.json.as_deref(), &json)?;
    Ok(if summary.status.is_success() {
        Outcome::Success
    } else {
        Outcome::NotConverged
    })
}

/// The `--refine` options (`None` without `--refine`).
fn refine_options(args: &RunArgs) -> Result<Option<dymos::refine::RefineOptions>> {
    if !args.refine {
        return Ok(None);
    }
    if !(args.refine_tol.is_finite() && args.refine_tol > 0.0) {
        bail!(
            "--refine-tol must be a positive number, got {}",
            args.refine_tol
        );
    }
    let method = args
        .refine_method
        .parse()
        .map_err(|e: String| anyhow::anyhow!("--refine-method: {e}"))?;
    Ok(Some(dymos::refine::RefineOptions {
        tol: args.refine_tol,
        method,
        max_passes: args.refine_max_passes,
        ..Default::default()
    }))
}

/// `--compare-derivatives`: one solve per mode, as a table.
fn compare(problem: &dyn BuiltinProblem, opts: &RunOptions, out: &Out) -> Result<Outcome> {
    let rows = match problem.name() {
        "length-constrained-brachistochrone" => dymos_problems::length_constrained::compare(opts)?,
        "brachistochrone" => dymos_problems::brachistochrone::compare(opts)?,
        other => bail!(
            "--compare-derivatives is available for length-constrained-brachistochrone and brachistochrone, not '{other}'"
        ),
    };
    out.write(&dymos_problems::compare::table(&rows));
    let worst = rows.iter().map(|r| r.max_rel_diff).fold(0.0, f64::max);
    out.write(&format!(
        "largest difference between the modes' Jacobians: {worst:.1e} (relative to each row's largest entry)\n"
    ));
    Ok(if rows.iter().all(|r| r.status.is_success()) {
        Outcome::Success
    } else {
        Outcome::NotConverged
    })
}

/// The live iteration log: its header before the first iteration, then one line per
/// iteration as the solver reports it.
fn live_log(out: Out, lines: Arc<AtomicUsize>) -> IterationCallback {
    IterationCallback::new(move |stats| {
        if lines.fetch_add(1, Ordering::Relaxed) == 0 {
            out.write(&output::history_header());
        }
        out.write(&output::history_line(stats));
        true
    })
}

/// `--plot DIR`: the timeseries plots (an error for a problem without a timeseries).
fn write_plots(
    out: &Out,
    dir: &std::path::Path,
    summary: &dymos_problems::RunSummary,
    quiet: bool,
) -> Result<()> {
    if summary.timeseries.is_empty() {
        bail!(
            "--plot: problem '{}' has no timeseries to plot (it is not an optimal-control problem)",
            summary.problem
        );
    }
    let files = dymos_plot::write_figures(&crate::report::figures(summary)?, dir)?;
    if !quiet {
        out.write(&format!(
            "plots         {} ({} PNG and SVG files)\n",
            dir.display(),
            files.len()
        ));
    }
    Ok(())
}

/// The `--option NAME=VALUE` backend options: each value an integer, else a number, else
/// a string (the backend checks names, types and ranges when the solve starts).
pub fn backend_options(given: &[String]) -> Result<Vec<(String, OptionValue)>> {
    given
        .iter()
        .map(|o| {
            let Some((name, value)) = o.split_once('=') else {
                bail!("--option {o}: expected NAME=VALUE, e.g. --option mu_strategy=adaptive");
            };
            let (name, value) = (name.trim(), value.trim());
            if name.is_empty() || value.is_empty() {
                bail!("--option {o}: expected NAME=VALUE with both parts non-empty");
            }
            let v = if let Ok(i) = value.parse::<i64>() {
                OptionValue::Int(i)
            } else if let Ok(x) = value.parse::<f64>() {
                OptionValue::Num(x)
            } else {
                OptionValue::Str(value.to_string())
            };
            Ok((name.to_string(), v))
        })
        .collect()
}

/// Reject problem options the problem does not declare, naming the ones it does.
fn check_options(problem: &dyn BuiltinProblem, args: &RunArgs) -> Result<()> {
    let known = problem.options();
    for key in args.extra.keys() {
        if known.iter().any(|(n, _)| n == key) {
            continue;
        }
        let valid = if known.is_empty() {
            format!("problem '{}' has no options", problem.name())
        } else {
            let list: Vec<String> = known.iter().map(|(n, h)| format!("--{n} ({h})")).collect();
            format!("valid options of '{}': {}", problem.name(), list.join(", "))
        };
        let general = crate::cli::run_flags().join(", ");
        bail!(
            "unknown option '--{key}' for problem '{}'; {valid} (general options: {general})",
            problem.name()
        );
    }
    Ok(())
}

/// A problem error, with the option's help added when a value was rejected.
fn explain(problem: &dyn BuiltinProblem, e: ProblemError) -> anyhow::Error {
    if let ProblemError::BadOption { option, .. } = &e
        && let Some((_, help)) = problem.options().iter().find(|(n, _)| n == option)
    {
        return anyhow::anyhow!("{e} (--{option}: {help})");
    }
    e.into()
}
