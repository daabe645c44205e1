//! Running a built-in problem: options in, summary out.

use dymos_model::{DerivMode, DriverResult, HessianSource, Iterate, ModelError, Problem};
use dymos_nlp::{IterationStats, NlpSettings, Status};
use std::collections::BTreeMap;
use std::sync::{Arc, Mutex};
use std::time::Instant;

/// A function called after every solver iteration with its statistics, while the solve
/// runs (the CLI's live iteration table, a recorder). Returning `false` asks the solver to
/// stop (status `user_stop`). Cheap to clone: clones share the one function.
#[derive(Clone)]
pub struct IterationCallback(Arc<Mutex<IterationFn>>);

/// The function behind an [`IterationCallback`].
type IterationFn = dyn FnMut(&IterationStats) -> bool + Send;

impl IterationCallback {
    /// Wrap `f`.
    pub fn new(f: impl FnMut(&IterationStats) -> bool + Send + 'static) -> Self {
        IterationCallback(Arc::new(Mutex::new(f)))
    }

    /// Call the function (a poisoned lock, from an earlier panic inside it, stops the solve).
    pub fn call(&self, stats: &IterationStats) -> bool {
        match self.0.lock() {
            Ok(mut f) => f(stats),
            Err(_) => false,
        }
    }
}

/// What setup produced, reported once it is done and before the solve starts.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SetupInfo {
    /// Number of NLP variables.
    pub n_vars: usize,
    /// Number of NLP constraints.
    pub n_cons: usize,
    /// Forward and reverse colors.
    pub colors: (usize, usize),
    /// Seconds since building the problem began (including coloring).
    pub setup_s: f64,
    /// Seconds in sparsity and coloring.
    pub coloring_s: f64,
}

/// A function called once setup (with coloring) is done, before the solve (the CLI's
/// progress line). Cheap to clone.
#[derive(Clone)]
pub struct SetupCallback(Arc<dyn Fn(&SetupInfo) + Send + Sync>);

impl SetupCallback {
    /// Wrap `f`.
    pub fn new(f: impl Fn(&SetupInfo) + Send + Sync + 'static) -> Self {
        SetupCallback(Arc::new(f))
    }

    /// Call the function.
    pub fn call(&self, info: &SetupInfo) {
        (self.0)(info)
    }
}

impl std::fmt::Debug for SetupCallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("SetupCallback(..)")
    }
}

/// A function called after every solver iteration with its statistics and the current
/// iterate (design variables and constraints in model units, with their names): what a
/// case recorder stores. Returning `false` stops the solve, like [`IterationCallback`].
#[derive(Clone)]
pub struct IterateCallback(Arc<Mutex<IterateFn>>);

/// The function behind an [`IterateCallback`].
type IterateFn = dyn FnMut(&IterationStats, &Iterate<'_>) -> bool + Send;

impl IterateCallback {
    /// Wrap `f`.
    pub fn new(f: impl FnMut(&IterationStats, &Iterate<'_>) -> bool + Send + 'static) -> Self {
        IterateCallback(Arc::new(Mutex::new(f)))
    }

    /// Call the function (a poisoned lock stops the solve).
    pub fn call(&self, stats: &IterationStats, at: &Iterate<'_>) -> bool {
        match self.0.lock() {
            Ok(mut f) => f(stats, at),
            Err(_) => false,
        }
    }
}

impl std::fmt::Debug for IterateCallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("IterateCallback(..)")
    }
}

impl std::fmt::Debug for IterationCallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("IterationCallback(..)")
    }
}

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
    /// Called after every solver iteration, while the solve runs.
    pub on_iteration: Option<IterationCallback>,
    /// Called once setup is done, before the solve.
    pub on_setup: Option<SetupCallback>,
    /// Called after every solver iteration with the current iterate too (a recorder).
    pub on_iterate: Option<IterateCallback>,
    /// Start an optimal-control solve from this recorded solution, interpolated onto the
    /// current grid, instead of the problem's own guess (see [`crate::apply_restart`]).
    pub restart: Option<crate::RestartGuess>,
    /// After an optimal-control solve, simulate the trajectory explicitly and report the
    /// worst state mismatch as `values.sim_max_err` (and the simulated states).
    pub simulate: bool,
    /// Build and set up the problem (sparsity and coloring) but do not solve it: the
    /// summary then has status `user_stop`, no iterations, and the total-Jacobian
    /// coloring in [`RunSummary::coloring`] (what `dymos coloring` shows).
    pub setup_only: bool,
    /// Refine the grid of an optimal-control problem (see [`dymos::refine`]): solve,
    /// estimate the segment errors, re-transcribe and re-solve until the tolerance is met
    /// or a limit is hit; reported as `values.refine_max_err`, `values.refine_passes` and
    /// [`RunSummary::refine`].
    pub refine: Option<dymos::refine::RefineOptions>,
}

impl Default for RunOptions {
    fn default() -> Self {
        RunOptions {
            solver: "default".into(),
            deriv_mode: DerivMode::Auto,
            settings: NlpSettings::default(),
            extra: BTreeMap::new(),
            simulate: false,
            on_iteration: None,
            on_setup: None,
            setup_only: false,
            refine: None,
            on_iterate: None,
            restart: None,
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
    /// The total-Jacobian coloring, or reading it from the cache (part of setup).
    pub coloring: f64,
    /// The total-Jacobian sparsity pattern (part of setup).
    pub sparsity: f64,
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
    /// The simulated states at the solution's nodes (`<phase>.time`, `<phase>.<state>`),
    /// when the run asked for a simulation.
    pub sim_timeseries: Vec<(String, Vec<f64>)>,
    /// The units of each timeseries column (same order as `timeseries`; `None` when the
    /// variable has none or they are not known).
    pub timeseries_units: Vec<Option<String>>,
    /// The limits of each timeseries column (same order as `timeseries`): state and control
    /// bounds and path-constraint limits; empty for plain NLPs.
    pub timeseries_limits: Vec<dymos::ColumnLimits>,
    /// The phases' transcriptions and grids; empty for plain NLPs.
    pub phases: Vec<dymos::PhaseSummary>,
    /// The inequality constraints and variable bounds on their limits at the solution.
    pub active_constraints: Vec<crate::active::ActiveConstraint>,
    /// Total-Jacobian evaluations and their time.
    pub n_totals: usize,
    /// Seconds in total derivatives.
    pub totals_s: f64,
    /// Where the coloring came from: `computed`, `cached (memory)` or `cached (<file>)`.
    pub coloring_source: String,
    /// Why a coloring cache file was not used (or written), when it was not.
    pub coloring_warning: Option<String>,
    /// The optimal-control problem's set-up warnings
    /// ([`OptimalControlProblem::warnings`](dymos::OptimalControlProblem::warnings)).
    pub setup_warnings: Vec<String>,
    /// The total-Jacobian coloring (with its pattern), filled by a
    /// [`RunOptions::setup_only`] run.
    pub coloring: Option<dymos_model::Coloring>,
    /// The grid refinement's passes and outcome, when the run refined (the rest of the
    /// summary is the kept pass's).
    pub refine: Option<dymos::refine::RefineReport>,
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
    if opts.restart.is_some() {
        return Err(ProblemError::Dymos(format!(
            "problem '{name}': a restart from a recording applies to optimal-control problems only; drop the restart"
        )));
    }
    problem.set_deriv_mode(opts.deriv_mode)?;
    problem.setup()?;
    let mut s = drive(name, &mut problem, opts, t_start)?;
    if opts.setup_only {
        return Ok(s);
    }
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
    if let Some(guess) = &opts.restart {
        crate::restart::apply_restart(&mut oc, guess)?;
    }
    let tuned = match &opts.restart {
        Some(_) => transcription_settings(&crate::restart::warm_start_settings(opts)),
        None => transcription_settings(opts),
    };
    if opts.setup_only {
        let mut s = drive(name, oc.problem_mut(), &tuned, t_start)?;
        s.setup_warnings = oc.warnings().to_vec();
        return Ok(s);
    }
    let mut s = match &opts.refine {
        None => drive(name, oc.problem_mut(), &tuned, t_start)?,
        Some(ro) => refine_oc(name, &mut oc, &tuned, ro, t_start)?,
    };
    let mut refined = Vec::new();
    if let Some(r) = &s.refine {
        let kept = r
            .passes
            .get(r.best_pass)
            .map_or(f64::INFINITY, |p| p.max_error);
        refined.push(("refine_max_err".to_string(), kept));
        refined.push(("refine_passes".to_string(), r.passes.len() as f64));
    }
    s.setup_warnings = oc.warnings().to_vec();
    s.values = values(&oc).map_err(|e| ProblemError::Dymos(e.to_string()))?;
    s.values.extend(refined);
    s.timeseries = oc
        .timeseries_table()
        .map_err(|e| ProblemError::Dymos(e.to_string()))?;
    if opts.simulate {
        let sim = oc
            .simulate(&dymos::SimulateOptions::default())
            .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        s.values.push(("sim_max_err".into(), sim.max_error()));
        for ph in &sim.phases {
            s.sim_timeseries
                .push((format!("{}.time", ph.phase), ph.time.clone()));
            for (name, v) in &ph.states {
                let size = v.len() / ph.time.len().max(1);
                for e in 0..size {
                    let label = if size == 1 {
                        format!("{}.{name}", ph.phase)
                    } else {
                        format!("{}.{name}[{e}]", ph.phase)
                    };
                    s.sim_timeseries
                        .push((label, v.iter().skip(e).step_by(size).copied().collect()));
                }
            }
        }
    }
    s.timeseries_units = oc
        .timeseries_table_units()
        .map_err(|e| ProblemError::Dymos(e.to_string()))?
        .into_iter()
        .map(|(_, u)| u)
        .collect();
    s.timeseries_limits = oc
        .timeseries_limits()
        .map_err(|e| ProblemError::Dymos(e.to_string()))?;
    s.phases = oc.phase_summaries();
    // Costate estimates from the defect multipliers (objective units per state units),
    // when the solver returned multipliers.
    if let Ok(costates) = oc.costate_table() {
        s.timeseries_units.extend(costates.iter().map(|_| None));
        s.timeseries_limits
            .extend(costates.iter().map(|(column, _)| dymos::ColumnLimits {
                column: column.clone(),
                limits: Vec::new(),
            }));
        s.timeseries.extend(costates);
    }
    Ok(s)
}

/// Refine `oc` (the refinement hook of [`solve_oc`]): every pass is driven like a plain
/// solve; the summary is the kept pass's, with the report attached.
fn refine_oc(
    name: &str,
    oc: &mut dymos::OptimalControlProblem,
    opts: &RunOptions,
    ro: &dymos::refine::RefineOptions,
    t_start: Instant,
) -> Result<RunSummary, ProblemError> {
    let mut sums: Vec<RunSummary> = Vec::new();
    let mut failure: Option<ProblemError> = None;
    let report = dymos::refine::refine(
        oc,
        |p| match drive(name, p.problem_mut(), opts, t_start) {
            Ok(s) => {
                let info = dymos::refine::SolveInfo {
                    success: s.status.is_success(),
                    iterations: s.iterations,
                    status: s.status.as_str().to_string(),
                };
                sums.push(s);
                Ok(info)
            }
            Err(e) => {
                let msg = e.to_string();
                failure = Some(e);
                Err(dymos::DymosError::Phase {
                    phase: "(refinement)".into(),
                    variable: "solve".into(),
                    reason: msg,
                })
            }
        },
        ro,
    );
    let report = match (report, failure) {
        (Ok(r), _) => r,
        (Err(_), Some(e)) => return Err(e),
        (Err(e), None) => return Err(ProblemError::Dymos(e.to_string())),
    };
    let k = report.best_pass.min(sums.len().saturating_sub(1));
    let mut s = sums
        .into_iter()
        .nth(k)
        .ok_or_else(|| ProblemError::Dymos("the refinement ran no solve".into()))?;
    s.time.total = t_start.elapsed().as_secs_f64();
    s.refine = Some(report);
    Ok(s)
}

/// The interior-point options that suit collocation problems, unless the caller chose
/// them: the adaptive barrier update (`mu_strategy = adaptive`) and no iterative refinement
/// in the KKT solves (`feral_refine = no`). Measured over the built-in optimal-control
/// problems (BENCHMARKS.md): the same optima with fewer iterations on 9 of 10 (the
/// length-constrained brachistochrone 18 -> 10, Gauss-Lobatto 50x3 15 -> 11,
/// min-time-climb GL 15x3 28 -> 21), more on one (min-time-climb Radau 50x3, 23 -> 30).
/// Only for the pounce backend (the default), whose option names these are.
pub fn transcription_settings(opts: &RunOptions) -> RunOptions {
    let mut o = opts.clone();
    let backend = dymos_nlp::solver_by_name(&opts.solver).map(|s| s.name().to_string());
    if backend.as_deref() != Ok("pounce") {
        return o;
    }
    for (k, v) in [("mu_strategy", "adaptive"), ("feral_refine", "no")] {
        if !o.settings.options.iter().any(|(n, _)| n == k) {
            o.settings
                .options
                .push((k.into(), dymos_nlp::OptionValue::Str(v.into())));
        }
    }
    o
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
    if let Some(cb) = &opts.on_setup {
        let (n_vars, n_cons) = problem.nlp_size().unwrap_or((0, 0));
        cb.call(&SetupInfo {
            n_vars,
            n_cons,
            colors: problem.colors().unwrap_or((0, 0)),
            setup_s: setup,
            coloring_s: problem.coloring_time_s(),
        });
    }
    let (source, warning) = problem
        .coloring_source()
        .map(|(s, w)| (s.to_string(), w.map(str::to_string)))
        .unwrap_or_default();
    if opts.setup_only {
        return Ok(setup_summary(
            name,
            problem,
            solver.name(),
            setup,
            t_start,
            source,
            warning,
        ));
    }
    let r: DriverResult = if opts.on_iteration.is_some() || opts.on_iterate.is_some() {
        let mut f = |st: &IterationStats, at: &Iterate<'_>| {
            let a = opts.on_iteration.as_ref().is_none_or(|cb| cb.call(st));
            let b = opts.on_iterate.as_ref().is_none_or(|cb| cb.call(st, at));
            a && b
        };
        problem.run_driver_observed(&*solver, &opts.settings, Some(&mut f))?
    } else {
        problem.run_driver(&*solver, &opts.settings)?
    };
    let hessian = match &r.hessian {
        HessianSource::Exact => "exact".to_string(),
        HessianSource::LimitedMemory(why) => format!("limited-memory ({why})"),
    };
    let active_constraints = crate::active::active_constraints(problem, &r.solution);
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
            sparsity: r.sparsity_s,
            solve: r.solve_s,
            total: t_start.elapsed().as_secs_f64(),
        },
        solver: solver.name().to_string(),
        deriv_mode: problem.deriv_mode(),
        hessian,
        values: Vec::new(),
        timeseries: Vec::new(),
        timeseries_units: Vec::new(),
        sim_timeseries: Vec::new(),
        timeseries_limits: Vec::new(),
        phases: Vec::new(),
        active_constraints,
        history: r.solution.history.clone(),
        n_totals: r.n_totals,
        totals_s: r.totals_s,
        coloring_source: source,
        coloring_warning: warning,
        setup_warnings: Vec::new(),
        coloring: None,
        refine: None,
    })
}

/// The summary of a set-up problem that is not solved ([`RunOptions::setup_only`]).
fn setup_summary(
    name: &str,
    problem: &Problem,
    solver: &str,
    setup: f64,
    t_start: Instant,
    coloring_source: String,
    coloring_warning: Option<String>,
) -> RunSummary {
    let (n_vars, n_cons) = problem.nlp_size().unwrap_or((0, 0));
    RunSummary {
        problem: name.to_string(),
        status: Status::UserStop,
        objective: f64::NAN,
        iterations: 0,
        n_vars,
        n_cons,
        colors: problem.colors().unwrap_or((0, 0)),
        time: Timings {
            setup,
            coloring: problem.coloring_time_s(),
            sparsity: problem.sparsity_time_s(),
            solve: 0.0,
            total: t_start.elapsed().as_secs_f64(),
        },
        solver: solver.to_string(),
        deriv_mode: problem.deriv_mode(),
        hessian: String::new(),
        values: Vec::new(),
        history: Vec::new(),
        timeseries: Vec::new(),
        sim_timeseries: Vec::new(),
        timeseries_units: Vec::new(),
        n_totals: 0,
        totals_s: 0.0,
        coloring_source,
        coloring_warning,
        setup_warnings: Vec::new(),
        coloring: problem.total_coloring().cloned(),
        timeseries_limits: Vec::new(),
        phases: Vec::new(),
        active_constraints: Vec::new(),
        refine: None,
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::atomic::{AtomicUsize, Ordering};

    #[test]
    fn the_iterate_callback_ends_at_the_known_solution() {
        // HS071 (Hock and Schittkowski 1981): x* = (1, 4.74299963, 3.82114998, 1.37940829).
        let last = Arc::new(Mutex::new((Vec::new(), Vec::new(), 0usize)));
        let seen = last.clone();
        let opts = RunOptions {
            on_iterate: Some(IterateCallback::new(move |_, at| {
                let mut s = seen.lock().unwrap();
                *s = (at.x.to_vec(), at.g.to_vec(), at.x_names.len());
                true
            })),
            ..RunOptions::default()
        };
        let s = crate::by_name("hs071").unwrap().run(&opts).unwrap();
        assert!(s.status.is_success());
        let (x, g, names) = last.lock().unwrap().clone();
        assert_eq!(names, x.len());
        let want = [1.0, 4.74299963, 3.82114998, 1.37940829];
        assert_eq!(x.len(), 4);
        for (a, b) in x.iter().zip(want) {
            assert!((a - b).abs() < 1e-6, "x = {x:?}");
        }
        // The constraints at x*: the product >= 25 and the sum of squares = 40, both active.
        assert_eq!(g.len(), 2);
        assert!(
            (g[0] - 25.0).abs() < 1e-6 && (g[1] - 40.0).abs() < 1e-6,
            "g = {g:?}"
        );
    }

    #[test]
    fn the_iteration_callback_sees_every_iteration_and_can_stop() {
        let seen = Arc::new(AtomicUsize::new(0));
        let counter = seen.clone();
        let opts = RunOptions {
            on_iteration: Some(IterationCallback::new(move |_| {
                counter.fetch_add(1, Ordering::Relaxed);
                true
            })),
            ..RunOptions::default()
        };
        let s = crate::by_name("hs071").unwrap().run(&opts).unwrap();
        assert!(s.status.is_success());
        assert!(!s.history.is_empty());
        assert_eq!(seen.load(Ordering::Relaxed), s.history.len());

        let stop = RunOptions {
            on_iteration: Some(IterationCallback::new(|st| st.iter < 2)),
            ..RunOptions::default()
        };
        let s = crate::by_name("hs071").unwrap().run(&stop).unwrap();
        assert_eq!(s.status, Status::UserStop, "{:?}", s.status);
        assert!(s.iterations <= 3, "{} iterations", s.iterations);
    }
}
