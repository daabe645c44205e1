//! Running a built-in problem: options in, summary out.

use dymos_model::{DerivMode, DriverResult, HessianSource, ModelError, Problem};
use dymos_nlp::{IterationStats, NlpSettings, Status};
use std::collections::BTreeMap;
use std::time::Instant;

/// How to run a built-in problem.
#[derive(Debug, Clone)]
pub struct RunOptions {
    /// Backend name (`"default"`, `"ripopt"`, `"pounce"`, `"ipopt"`).
    pub solver: String,
    /// Total-derivative mode.
    pub deriv_mode: DerivMode,
    /// Solver settings (tolerance, iteration limit, print level, Hessian mode).
    pub settings: NlpSettings,
    /// Problem-specific options by name (for example `segments = 10`).
    pub extra: BTreeMap<String, String>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            solver: "default".into(),
            deriv_mode: DerivMode::Auto,
            settings: NlpSettings::default(),
            extra: BTreeMap::new(),
        }
    }
}

impl RunOptions {
    /// A problem-specific option parsed as `T`, or `default` when absent.
    pub fn get<T: std::str::FromStr>(&self, key: &str, default: T) -> Result<T, ProblemError> {
        match self.extra.get(key) {
            None => Ok(default),
            Some(s) => s.parse().map_err(|_| ProblemError::BadOption {
                option: key.to_string(),
                value: s.clone(),
            }),
        }
    }
}

/// Wall times of a run, in seconds.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timings {
    /// Building and setting up the model (including coloring).
    pub setup: f64,
    /// Sparsity and coloring (part of setup).
    pub coloring: f64,
    /// The solve.
    pub solve: f64,
    /// Everything.
    pub total: f64,
}

/// What a run of a built-in problem reports.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// The problem's name.
    pub problem: String,
    /// How the solve ended.
    pub status: Status,
    /// The (unscaled) objective.
    pub objective: f64,
    /// Solver iterations.
    pub iterations: usize,
    /// Number of NLP variables.
    pub n_vars: usize,
    /// Number of NLP constraints.
    pub n_cons: usize,
    /// Forward and reverse colors.
    pub colors: (usize, usize),
    /// Times.
    pub time: Timings,
    /// The backend used.
    pub solver: String,
    /// The derivative mode used.
    pub deriv_mode: DerivMode,
    /// Exact or limited-memory Hessian (with the reason).
    pub hessian: String,
    /// Named results (for example `t_f`).
    pub values: Vec<(String, f64)>,
    /// Per-iteration statistics.
    pub history: Vec<IterationStats>,
    /// Timeseries of optimal-control problems: `(column name, values at every node)`, the
    /// time column first; empty for plain NLPs.
    pub timeseries: Vec<(String, Vec<f64>)>,
    /// Total-Jacobian evaluations and their time.
    pub n_totals: usize,
    /// Seconds in total derivatives.
    pub totals_s: f64,
}

/// Errors of the problems crate: bad options or a model error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ProblemError {
    /// No built-in problem of this name.
    #[error("unknown problem '{name}'; available: {available}")]
    UnknownProblem {
        /// The name asked for.
        name: String,
        /// The built-in names.
        available: String,
    },
    /// An option value does not parse.
    #[error("option '{option}': cannot use value '{value}'")]
    BadOption {
        /// The option.
        option: String,
        /// The value given.
        value: String,
    },
    /// The solver could not be found.
    #[error(transparent)]
    Solver(#[from] dymos_nlp::NlpError),
    /// The model rejected something.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The optimal-control layer rejected something.
    #[error("{0}")]
    Dymos(String),
}

/// Set up `problem`, solve it with `opts`, and summarize; `values` reads the named results
/// from the solved problem. `t_start` is when building the problem began.
pub fn solve_and_summarize(
    name: &str,
    mut problem: Problem,
    opts: &RunOptions,
    t_start: Instant,
    values: impl Fn(&Problem) -> Result<Vec<(String, f64)>, ModelError>,
) -> Result<RunSummary, ProblemError> {
    problem.set_deriv_mode(opts.deriv_mode)?;
    problem.setup()?;
    let mut s = drive(name, &mut problem, opts, t_start)?;
    s.values = values(&problem)?;
    Ok(s)
}

/// Solve a set-up optimal-control problem and summarize, like [`solve_and_summarize`].
pub fn solve_oc(
    name: &str,
    mut oc: dymos::OptimalControlProblem,
    opts: &RunOptions,
    t_start: Instant,
    values: impl Fn(&dymos::OptimalControlProblem) -> Result<Vec<(String, f64)>, dymos::DymosError>,
) -> Result<RunSummary, ProblemError> {
    let mut s = drive(name, oc.problem_mut(), opts, t_start)?;
    s.values = values(&oc).map_err(|e| ProblemError::Dymos(e.to_string()))?;
    s.timeseries = oc
        .timeseries_table()
        .map_err(|e| ProblemError::Dymos(e.to_string()))?;
    Ok(s)
}

/// Run the driver on a set-up problem and fill the summary (without values).
fn drive(
    name: &str,
    problem: &mut Problem,
    opts: &RunOptions,
    t_start: Instant,
) -> Result<RunSummary, ProblemError> {
    let setup = t_start.elapsed().as_secs_f64();
    let solver = dymos_nlp::solver_by_name(&opts.solver)?;
    let r: DriverResult = problem.run_driver(&*solver, &opts.settings)?;
    let hessian = match &r.hessian {
        HessianSource::Exact => "exact".to_string(),
        HessianSource::LimitedMemory(why) => format!("limited-memory ({why})"),
    };
    Ok(RunSummary {
        problem: name.to_string(),
        status: r.solution.status,
        objective: r.objective,
        iterations: r.solution.iterations,
        n_vars: r.n_vars,
        n_cons: r.n_cons,
        colors: r.colors,
        time: Timings {
            setup,
            coloring: r.coloring_s,
            solve: r.solve_s,
            total: t_start.elapsed().as_secs_f64(),
        },
        solver: solver.name().to_string(),
        deriv_mode: problem.deriv_mode(),
        hessian,
        values: Vec::new(),
        timeseries: Vec::new(),
        history: r.solution.history.clone(),
        n_totals: r.n_totals,
        totals_s: r.totals_s,
    })
}

/// A built-in problem, runnable from the CLI, tests and benchmarks.
pub trait BuiltinProblem: Sync {
    /// The name used on the command line.
    fn name(&self) -> &'static str;
    /// One line on what it is and its known answer.
    fn description(&self) -> &'static str;
    /// Problem-specific options `(name, help)`.
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[]
    }
    /// Build, solve and summarize.
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError>;
}
