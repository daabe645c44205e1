//! The command line: clap types, and the split of problem-specific `--key value` options
//! from the options clap knows.

use clap::{Args, CommandFactory, Parser, Subcommand, ValueEnum};
use std::collections::BTreeMap;
use std::ffi::OsString;
use std::path::PathBuf;

/// Text shown after `dymos run --help`.
const RUN_AFTER_HELP: &str = "\
Problem options:
  Any other `--KEY VALUE` (or `--KEY=VALUE`) is a problem-specific option, passed to the
  problem as is; `dymos list` shows each problem's options. For example:
    dymos run sellar --mda nlbgs --partials analytic

Exit codes: 0 converged, 2 solved without converging (the summary is still printed),
1 misuse (unknown problem, solver or option, bad value).";

/// Optimal control and MDO problems, solved with exact sparse derivatives.
#[derive(Debug, Parser)]
#[command(name = "dymos", version, about, long_about = None, propagate_version = true)]
pub struct Cli {
    /// What to do.
    #[command(subcommand)]
    pub command: Command,
}

/// The subcommands.
// Parsed once per process: the size of `RunArgs` does not matter.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Subcommand)]
pub enum Command {
    /// List the built-in problems, with their options.
    List,
    /// Solve a built-in problem and print the iteration log and a summary.
    #[command(after_help = RUN_AFTER_HELP)]
    Run(RunArgs),
    /// List the compiled-in solver backends and the default.
    Solvers,
    /// Set up a built-in problem without solving it and show its total-Jacobian sparsity
    /// and coloring (sizes, colors, times; `--plot` draws the paper's Figure 9a).
    #[command(after_help = COLORING_AFTER_HELP)]
    Coloring(ColoringArgs),
    /// Show what a recording (`dymos run <problem> --record FILE`) holds.
    Cases(CasesArgs),
    /// Check a problem file without solving it: parse, validate, pose and set up the
    /// problem, and print the NLP's size (variables, constraints, nonzeros).
    Check(crate::check::CheckArgs),
}

/// Text shown after `dymos coloring --help`.
const COLORING_AFTER_HELP: &str = "\
Problem options (`--KEY VALUE`) are passed to the problem as with `dymos run`, for example:
  dymos coloring length-constrained-brachistochrone --segments 20 --plot lcb.png

The coloring is cached in the output directory (coloring-<hash>.json) and reused while the
sparsity pattern does not change; a cache file that does not fit is ignored with a warning.";

/// Arguments of `dymos coloring`.
#[derive(Debug, Args)]
pub struct ColoringArgs {
    /// The built-in problem (see `dymos list`).
    pub problem: String,

    /// The coloring to compute.
    #[arg(long = "derivatives", value_enum, default_value_t = Derivatives::Bidirectional)]
    pub derivatives: Derivatives,

    /// Draw the colored sparsity pattern to FILE (`.png` or `.svg`).
    #[arg(long, value_name = "FILE")]
    pub plot: Option<PathBuf>,

    /// Also write the result as JSON to this file (`-` for stdout; the text then goes to
    /// stderr).
    #[arg(long, value_name = "FILE|-")]
    pub json: Option<PathBuf>,

    /// Directory of the coloring cache; default `dymos_out/<problem>`.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,

    /// Compute the coloring even if a cached one fits, and write no cache file.
    #[arg(long = "no-coloring-cache")]
    pub no_coloring_cache: bool,

    /// Problem-specific options (`--KEY VALUE`), filled by [`split_problem_options`].
    #[arg(skip)]
    pub extra: BTreeMap<String, String>,
}

/// Arguments of `dymos cases`.
#[derive(Debug, Args)]
pub struct CasesArgs {
    /// The recording (an SQLite file written by `--record`).
    pub file: PathBuf,

    /// List every recorded iteration (objective, infeasibilities, barrier, step, time).
    #[arg(long, conflicts_with = "case")]
    pub iterations: bool,

    /// Print one case in full: an iteration number (with its design variables and
    /// constraints) or `final` (with every timeseries value).
    #[arg(long, value_name = "N|final", allow_negative_numbers = true)]
    pub case: Option<String>,

    /// Also write what is shown as JSON to this file (`-` for stdout instead of the tables).
    #[arg(long, value_name = "FILE|-")]
    pub json: Option<PathBuf>,
}

/// Arguments of `dymos run`.
#[derive(Debug, Args)]
pub struct RunArgs {
    /// The built-in problem to solve (see `dymos list`), or a problem file (a path ending
    /// in `.toml`, or an existing file; see docs/problem-files.md).
    pub problem: String,

    /// Problem files: override a key of the file before it is checked, repeatable:
    /// `--set phases.phase0.segments=40`, `--set solver.tol=1e-6`.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Solver backend (see `dymos solvers`).
    #[arg(long, default_value = "default")]
    pub solver: String,

    /// How total derivatives are computed.
    #[arg(long = "derivatives", value_enum, default_value_t = Derivatives::Auto)]
    pub derivatives: Derivatives,

    /// A backend option by the backend's own name (IPOPT's names for pounce and ipopt),
    /// repeatable: `--option linear_solver=ma57`. VALUE is read as an integer, else a
    /// number, else a string. An option the backend refuses is an error naming it, with
    /// the backend's reason.
    #[arg(long = "option", value_name = "NAME=VALUE")]
    pub option: Vec<String>,

    /// Convergence tolerance.
    #[arg(long, default_value_t = 1e-8, allow_negative_numbers = true)]
    pub tol: f64,

    /// Iteration limit (a whole number, 0 or more).
    #[arg(
        long = "max-iter",
        value_name = "N",
        default_value_t = 500,
        allow_negative_numbers = true,
        value_parser = count("--max-iter", "iterations")
    )]
    pub max_iter: usize,

    /// Second derivatives: exact Hessian of the Lagrangian, or limited-memory BFGS.
    #[arg(long, value_enum, default_value_t = Hessian::Exact)]
    pub hessian: Hessian,

    /// When the solve fails: `default` retries with the other Hessian, the other barrier
    /// update and the other backends, each from the guess and from the best point, and
    /// keeps the best (the attempts are printed); `off` solves once; or a list such as
    /// `hessian,barrier@guess,backend=ripopt@best`.
    #[arg(long, value_name = "off|default|LIST", default_value = "default", value_parser = parse_recovery)]
    pub recovery: dymos::run::Recovery,

    /// Also write the summary as JSON to this file (`-` for stdout; everything else then
    /// goes to stderr).
    #[arg(long, value_name = "FILE|-")]
    pub json: Option<PathBuf>,

    /// Directory for the files a run writes (for optimal-control problems the timeseries,
    /// `timeseries.csv`); default `dymos_out/<problem>`.
    #[arg(long, value_name = "DIR")]
    pub out: Option<PathBuf>,

    /// Write no files (only the terminal output and `--json`).
    #[arg(long = "no-files", conflicts_with = "out")]
    pub no_files: bool,

    /// Compute the total-Jacobian coloring even if a cached one fits (by default it is kept
    /// in the output directory as `coloring-<hash>.json` and reused while the sparsity
    /// pattern does not change).
    #[arg(long = "no-coloring-cache")]
    pub no_coloring_cache: bool,

    /// Write a PNG and an SVG plot of every timeseries variable against time into DIR
    /// (optimal-control problems).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,

    /// Write a self-contained HTML report (summary, time split, iteration history, the
    /// timeseries plots as inline SVG) to FILE.
    #[arg(long, value_name = "FILE")]
    pub report: Option<PathBuf>,

    /// Record every solver iteration (design variables, constraints, objective,
    /// infeasibilities), the final case with its timeseries, and the simulation (with
    /// `--simulate`) to this SQLite file; a killed run leaves every iteration it printed.
    /// An existing recording at FILE is replaced, as Dymos' recorder replaces its case
    /// file; any other existing file is refused unless `--force`.
    #[arg(long, value_name = "FILE")]
    pub record: Option<PathBuf>,

    /// With `--record FILE`: replace FILE even when it exists and is not a recording.
    #[arg(long, requires = "record")]
    pub force: bool,

    /// Start from the final case of this recording: its timeseries, interpolated by time
    /// onto the current grid, become the initial guess of every phase's states and controls.
    #[arg(long, value_name = "FILE")]
    pub restart: Option<PathBuf>,

    /// Simulate the solved trajectory explicitly (adaptive Runge-Kutta) and report the worst
    /// state mismatch as `sim_max_err`; the simulated states go to `simulation.csv`.
    #[arg(long)]
    pub simulate: bool,

    /// Refine the grid (optimal-control problems): solve, estimate each segment's error,
    /// re-transcribe where it exceeds the tolerance, warm-start and re-solve; prints the
    /// table of passes and reports `refine_max_err` and `refine_passes`.
    #[arg(long)]
    pub refine: bool,

    /// The refinement's tolerance on the relative segment error.
    #[arg(
        long = "refine-tol",
        value_name = "TOL",
        default_value_t = 1e-6,
        requires = "refine",
        allow_negative_numbers = true
    )]
    pub refine_tol: f64,

    /// The refinement strategy: hp (Liu-Hager-Rao, also merges and lowers), ph or h (split
    /// where the order would pass the maximum), p (orders only).
    #[arg(
        long = "refine-method",
        value_name = "METHOD",
        default_value = "hp",
        requires = "refine"
    )]
    pub refine_method: String,

    /// The largest number of refinement passes after the first solve.
    #[arg(
        long = "refine-max-passes",
        value_name = "N",
        default_value_t = 10,
        requires = "refine",
        allow_negative_numbers = true,
        value_parser = count("--refine-max-passes", "passes")
    )]
    pub refine_max_passes: usize,

    /// Solve once per derivative mode and print the paper's Table 2 (colors, times, largest
    /// difference between the modes' Jacobians).
    #[arg(long = "compare-derivatives")]
    pub compare_derivatives: bool,

    /// Automatic scaling before the solve: `off`, `bounds` (also `on`: GPOPS-II's rule,
    /// variables from their bounds and guess, constraints from the Jacobian's rows) or
    /// `jacobian` (equilibration of the Jacobian's rows and columns). A `ref`, `scaler` or
    /// `defect_ref` the problem gives a variable always wins. `-v` prints the scaling chosen.
    #[arg(long = "auto-scale", value_name = "MODE", default_value_t = dymos::scaling::DEFAULT_AUTO_SCALE)]
    pub auto_scale: dymos_model::AutoScale,

    /// Print the scaling report (per design variable and constraint: scaling, its source,
    /// scaled values and Jacobian entries at the initial point, ill-scaled ones flagged).
    #[arg(long = "scaling-report")]
    pub scaling_report: bool,

    /// Print only a one-line result (no iteration log, no table).
    #[arg(short, long, conflicts_with = "verbose")]
    pub quiet: bool,

    /// Also print the backend's own iteration log (live; the uniform log then follows the
    /// solve), and derivative statistics.
    #[arg(short, long)]
    pub verbose: bool,

    /// Problem-specific options (`--KEY VALUE`), filled by [`split_problem_options`].
    #[arg(skip)]
    pub extra: BTreeMap<String, String>,

    /// The long flags given on the command line (`tol`, `solver`, ...), filled by
    /// [`given_flags`]: a problem file's setting yields to a flag that was given.
    #[arg(skip)]
    pub given: std::collections::BTreeSet<String>,
}

/// The long flags of `args` (without the leading `--` and any `=VALUE`), up to a `--`.
pub fn given_flags(args: &[OsString]) -> std::collections::BTreeSet<String> {
    args.iter()
        .map(|a| a.to_string_lossy().into_owned())
        .take_while(|a| a != "--")
        .filter_map(|a| {
            let body = a.strip_prefix("--")?;
            Some(body.split_once('=').map_or(body, |(n, _)| n).to_string())
        })
        .chain(
            args.iter()
                .any(|a| a == "-v")
                .then(|| "verbose".to_string()),
        )
        .collect()
}

/// The `--derivatives` choices (the names of [`dymos_model::DerivMode`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Derivatives {
    /// The colored mode with the fewest linear solves.
    Auto,
    /// Forward mode, colored.
    Fwd,
    /// Reverse mode, colored.
    Rev,
    /// Forward mode, one solve per design variable.
    FwdUncolored,
    /// Reverse mode, one solve per response.
    RevUncolored,
    /// Bidirectional coloring.
    Bidirectional,
}

impl Derivatives {
    /// The model's derivative mode.
    pub fn mode(self) -> dymos_model::DerivMode {
        use dymos_model::DerivMode as M;
        match self {
            Derivatives::Auto => M::Auto,
            Derivatives::Fwd => M::Fwd,
            Derivatives::Rev => M::Rev,
            Derivatives::FwdUncolored => M::FwdUncolored,
            Derivatives::RevUncolored => M::RevUncolored,
            Derivatives::Bidirectional => M::Bidirectional,
        }
    }
}

/// The `--hessian` choices.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Hessian {
    /// Exact Hessian of the Lagrangian (falls back to L-BFGS where the model has none).
    Exact,
    /// Limited-memory BFGS.
    #[value(alias = "limited-memory")]
    Lbfgs,
}

/// The parser of a count option: a whole number, 0 or more, or a message that names the
/// option and says so (clap's own message for `-1` suggests `-- -1`, which does not work).
fn count(
    option: &'static str,
    what: &'static str,
) -> impl Fn(&str) -> Result<usize, String> + Clone {
    move |s: &str| {
        s.trim().parse::<usize>().map_err(|_| {
            format!(
                "{option} needs a whole number of {what}, 0 or more (for example {option} 100), not '{s}'"
            )
        })
    }
}

/// Misuse found while splitting the command line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitError(pub String);

impl std::fmt::Display for SplitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SplitError {}

/// Split `args` (the whole command line, program name first) into what clap parses and the
/// problem-specific `--key value` options of `dymos run`.
///
/// The long options that `run` knows are read from the clap definition itself, so a new
/// flag never needs a second list here. Anything else of the form `--key value` or
/// `--key=value` after `run` is a problem option. Arguments after `--` are left to clap.
pub fn split_problem_options(
    args: Vec<OsString>,
) -> Result<(Vec<OsString>, BTreeMap<String, String>), SplitError> {
    let mut extra = BTreeMap::new();
    // The subcommand is the first argument after the program name that is not a flag.
    let Some(run_at) = args
        .iter()
        .skip(1)
        .position(|a| !a.to_string_lossy().starts_with('-'))
        .map(|i| i + 1)
    else {
        return Ok((args, extra));
    };
    let sub = args[run_at].to_string_lossy().into_owned();
    if sub != "run" && sub != "coloring" && sub != "check" {
        return Ok((args, extra));
    }
    let cmd = Cli::command();
    let run = cmd
        .find_subcommand(&sub)
        .expect("the run, coloring and check subcommands exist");
    let known = |name: &str| -> Option<bool> {
        if name == "help" || name == "version" {
            return Some(false);
        }
        run.get_arguments()
            .find(|a| a.get_long() == Some(name))
            .map(|a| a.get_action().takes_values())
    };
    let mut kept: Vec<OsString> = args[..=run_at].to_vec();
    let mut it = args.into_iter().skip(run_at + 1);
    while let Some(arg) = it.next() {
        let s = arg.to_string_lossy().into_owned();
        if s == "--" {
            kept.push(arg);
            kept.extend(it);
            break;
        }
        let Some(body) = s.strip_prefix("--") else {
            kept.push(arg);
            continue;
        };
        let (name, inline) = match body.split_once('=') {
            Some((n, v)) => (n.to_string(), Some(v.to_string())),
            None => (body.to_string(), None),
        };
        match known(&name) {
            Some(takes_value) => {
                kept.push(arg);
                if takes_value && inline.is_none() {
                    kept.extend(it.next());
                }
            }
            None => {
                let value = match inline {
                    Some(v) => v,
                    None => match it.next() {
                        Some(v) => v.to_string_lossy().into_owned(),
                        None => {
                            return Err(SplitError(format!(
                                "problem option '--{name}' needs a value"
                            )));
                        }
                    },
                };
                if name.is_empty() {
                    return Err(SplitError(format!("empty option name in '{s}'")));
                }
                if extra.insert(name.clone(), value).is_some() {
                    return Err(SplitError(format!("problem option '--{name}' given twice")));
                }
            }
        }
    }
    Ok((kept, extra))
}

/// The long flags of `dymos run` (`--solver`, ...), from the clap definition.
pub fn run_flags() -> Vec<String> {
    let cmd = Cli::command();
    let run = cmd
        .find_subcommand("run")
        .expect("the run subcommand exists");
    run.get_arguments()
        .filter_map(|a| a.get_long())
        .map(|l| format!("--{l}"))
        .collect()
}

/// `--recovery`: the library's own parser, so the command line and `Recovery` agree.
fn parse_recovery(s: &str) -> Result<dymos::run::Recovery, String> {
    s.parse()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn split(s: &str) -> Result<(Vec<String>, BTreeMap<String, String>), SplitError> {
        let args = s.split_whitespace().map(OsString::from).collect();
        split_problem_options(args).map(|(k, e)| {
            (
                k.into_iter()
                    .map(|a| a.to_string_lossy().into_owned())
                    .collect(),
                e,
            )
        })
    }

    #[test]
    fn known_flags_stay_and_unknown_pairs_move() {
        let (kept, extra) =
            split("dymos run sellar --mda nlbgs --solver pounce --partials=analytic -q").unwrap();
        assert_eq!(kept, ["dymos", "run", "sellar", "--solver", "pounce", "-q"]);
        assert_eq!(extra["mda"], "nlbgs");
        assert_eq!(extra["partials"], "analytic");
    }

    #[test]
    fn value_of_a_known_flag_is_not_taken_for_an_option() {
        let (kept, extra) = split("dymos run hs071 --json - --tol 1e-6").unwrap();
        assert_eq!(
            kept,
            ["dymos", "run", "hs071", "--json", "-", "--tol", "1e-6"]
        );
        assert!(extra.is_empty());
    }

    #[test]
    fn other_commands_are_untouched() {
        let (kept, extra) = split("dymos list --foo bar").unwrap();
        assert_eq!(kept.len(), 4);
        assert!(extra.is_empty());
    }

    #[test]
    fn missing_value_and_duplicates_are_errors() {
        assert!(split("dymos run sellar --mda").is_err());
        assert!(split("dymos run sellar --mda a --mda b").is_err());
    }

    #[test]
    fn clap_definition_is_valid() {
        Cli::command().debug_assert();
    }
}
