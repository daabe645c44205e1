//! The arguments of `dymos run`, and the flags given on its command line.

use super::{Derivatives, Hessian};
use clap::Args;
use std::collections::BTreeMap;
use std::ffi::OsString;
use std::path::PathBuf;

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

    /// Solve from K more starts after the problem's guess, each the guess with its free
    /// parts (durations, free state end values, controls, parameters) redrawn within the
    /// bounds, and keep the best solution that passes the consistency check: for problems
    /// with several local optima, which end `optimal` where recovery cannot see them.
    /// Costs about K + 1 solves; 0 (the default) solves the guess alone.
    #[arg(long = "multi-start", value_name = "K", default_value_t = 0)]
    pub multi_start: usize,

    /// The seed of the `--multi-start` draws (the same seed gives the same starts).
    #[arg(long, value_name = "S", default_value_t = 0)]
    pub seed: u64,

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

    /// When the explicit simulation refutes a successful solve (the consistency check),
    /// refine the refuted phases' grids and solve again, up to N times; a run that stays
    /// refuted ends with status `inconsistent`. 0 only flags it.
    #[arg(
        long = "consistency-passes",
        value_name = "N",
        default_value_t = 3,
        allow_negative_numbers = true,
        value_parser = count("--consistency-passes", "passes")
    )]
    pub consistency_passes: usize,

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

    /// Threads inside this solve: `0` (default) automatic, which splits only large phases
    /// (the ODE of a phase of 2,000 nodes or more, its derivatives and the colored solves
    /// of the totals) over all cores; `1` serial; `N` that many. The answer is
    /// bit-identical whatever is chosen.
    #[arg(long, value_name = "N", default_value_t = 0)]
    pub threads: usize,

    /// Print only a one-line result (no iteration log, no table).
    #[arg(short, long, conflicts_with = "verbose")]
    pub quiet: bool,

    /// Also print the backend's own iteration log (live; the uniform log then follows the
    /// solve), and derivative statistics.
    #[arg(short, long)]
    pub verbose: bool,

    /// Problem-specific options (`--KEY VALUE`), filled by
    /// [`split_problem_options`](super::split_problem_options).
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

/// `--recovery`: the library's own parser, so the command line and `Recovery` agree.
pub(super) fn parse_recovery(s: &str) -> Result<dymos::run::Recovery, String> {
    s.parse()
}
