//! The command line: clap types (the subcommands and their arguments; `dymos run`'s in
//! `cli/run_args.rs`), and the split of problem-specific `--key value` options from the
//! options clap knows (`cli/split.rs`).

mod run_args;
mod split;
mod sweep_args;

pub use run_args::{RunArgs, given_flags};
pub use split::{run_flags, split_problem_options};
pub use sweep_args::SweepArgs;

use clap::{Args, Parser, Subcommand, ValueEnum};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Text shown after `dymos run --help`.
const RUN_AFTER_HELP: &str = "\
Problem options:
  Any other `--KEY VALUE` (or `--KEY=VALUE`) is a problem-specific option, passed to the
  problem as is; `dymos list` shows each problem's options. For example:
    dymos run sellar --mda nlbgs --partials analytic

Exit codes: 0 converged, 2 solved without converging (the summary is still printed),
1 misuse (unknown problem, solver or option, bad value).";

/// Optimal control and MDO problems, built in or written as problem files (TOML), solved with
/// exact sparse derivatives.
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
    /// Solve a built-in problem or a problem file (`.toml`) and print the iteration log and
    /// a summary.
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
    /// Solve a problem once per case of a table (`--grid` or `--cases`), on several threads,
    /// recording each case's status, objective, iterations and time in an SQLite file as it
    /// finishes (and a CSV summary); a failed case is recorded and the batch goes on.
    #[command(after_help = SWEEP_AFTER_HELP)]
    Sweep(SweepArgs),
}

/// Text shown after `dymos sweep --help`.
const SWEEP_AFTER_HELP: &str = "\
Problem options (`--KEY VALUE`) not swept are shared by every case, for example:
  dymos sweep brachistochrone --grid x_f=5:15:21 --segments 20 --out s.db

A killed batch continues with the same command and --resume: the cases already in the file
are skipped. Exit codes: 0 every case converged, 2 some case did not (it is recorded),
1 misuse (bad --grid, unknown option, ...).";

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
