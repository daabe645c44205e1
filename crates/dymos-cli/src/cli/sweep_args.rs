//! The arguments of `dymos sweep`.

use super::Derivatives;
use clap::{ArgGroup, Args};
use std::collections::BTreeMap;
use std::path::PathBuf;

/// Arguments of `dymos sweep`.
#[derive(Debug, Args)]
#[command(group(ArgGroup::new("table").required(true).args(["grid", "cases"])))]
pub struct SweepArgs {
    /// The built-in problem (see `dymos list`) or a problem file (a path ending in `.toml`).
    pub problem: String,

    /// Sweep an option over N evenly spaced values from LO to HI, both included; repeatable
    /// (the cases are the product, the first grid varying slowest). The option is a problem
    /// option of a built-in (`--grid x_f=5:15:21`) or a `--set` key of a problem file
    /// (`--grid phases.phase0.segments=10:30:3`).
    #[arg(long, value_name = "NAME=LO:HI:N", conflicts_with = "cases")]
    pub grid: Vec<String>,

    /// The cases as a CSV file: a header row of option names (as for `--grid`), then one
    /// row of values per case. With `--random`: the number of cases to draw.
    #[arg(long, value_name = "FILE|N")]
    pub cases: Option<String>,

    /// Monte Carlo: draw an option of every case from a distribution,
    /// `NAME=uniform(LO,HI)` or `NAME=normal(MEAN,SIGMA)`; repeatable (each drawn
    /// independently), with `--cases N` draws and `--seed S`. The same seed gives the
    /// same cases on any machine and any number of threads.
    #[arg(
        long,
        value_name = "NAME=DIST(A,B)",
        conflicts_with = "grid",
        requires = "cases"
    )]
    pub random: Vec<String>,

    /// The seed of the `--random` draws (default 0).
    #[arg(long, value_name = "S")]
    pub seed: Option<u64>,

    /// Start each case from the solution of the solved case nearest to it in the table
    /// (fewer iterations along a sweep; with several threads the neighbour is the nearest
    /// one already solved, so iteration counts may differ from `--jobs 1`).
    #[arg(long = "warm-start")]
    pub warm_start: bool,

    /// Draw the objective of every case against the swept option(s) to this SVG or PNG
    /// file (one panel per swept option; failed cases as crosses); with `--random`, the
    /// histogram of the converged cases' objectives.
    #[arg(long, value_name = "FILE.svg|png")]
    pub plot: Option<PathBuf>,

    /// The results file (SQLite); the CSV summary is written beside it (same name, `.csv`).
    #[arg(long, value_name = "FILE")]
    pub out: PathBuf,

    /// Cases solved at once, on this many threads (default: all cores).
    #[arg(long, value_name = "N", value_parser = jobs)]
    pub jobs: Option<usize>,

    /// Continue the batch of an existing results file: the cases it holds are skipped (the
    /// problem, options and case table must be the same).
    #[arg(long)]
    pub resume: bool,

    /// Problem files: override a key of the file for every case, repeatable.
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Solver backend (see `dymos solvers`).
    #[arg(long, default_value = "default")]
    pub solver: String,

    /// How total derivatives are computed.
    #[arg(long = "derivatives", value_enum, default_value_t = Derivatives::Auto)]
    pub derivatives: Derivatives,

    /// Convergence tolerance.
    #[arg(long, default_value_t = 1e-8, allow_negative_numbers = true)]
    pub tol: f64,

    /// Iteration limit of each solve.
    #[arg(long = "max-iter", value_name = "N", default_value_t = 500)]
    pub max_iter: usize,

    /// When a solve fails: as `dymos run --recovery` (`off`, `default` or a list).
    #[arg(long, value_name = "off|default|LIST", default_value = "default", value_parser = super::run_args::parse_recovery)]
    pub recovery: dymos::run::Recovery,

    /// Print only the final count (no line per case).
    #[arg(short, long)]
    pub quiet: bool,

    /// Problem options shared by every case (`--KEY VALUE`), filled by
    /// [`split_problem_options`](super::split_problem_options).
    #[arg(skip)]
    pub extra: BTreeMap<String, String>,

    /// The long flags given on the command line, filled by
    /// [`given_flags`](super::given_flags): a problem file's setting yields to a flag given.
    #[arg(skip)]
    pub given: std::collections::BTreeSet<String>,
}

/// `--jobs`: a whole number of threads, 1 or more.
fn jobs(s: &str) -> Result<usize, String> {
    match s.trim().parse::<usize>() {
        Ok(n) if n >= 1 => Ok(n),
        _ => Err(format!(
            "--jobs needs a whole number of threads, 1 or more, not '{s}'"
        )),
    }
}
