//! Running a built-in problem: options in, summary out. The solve, refinement,
//! simulation and summary are the library's ([`dymos::run_problem`]); this layer turns the
//! command line's options into [`RunSettings`] and adds the problem's name and its named
//! results.

use dymos::run::{RestartGuess, RunResult, RunSettings};
use dymos_model::{DerivMode, ModelError, Problem};
use dymos_nlp::NlpSettings;
use std::collections::BTreeMap;
use std::time::Instant;

pub use dymos::run::{IterateCallback, IterationCallback, SetupCallback, SetupInfo, Timings};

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
    /// current grid, instead of the problem's own guess (see [`dymos::run::apply_restart`]).
    pub restart: Option<RestartGuess>,
    /// Start an optimal-control solve from a neighbouring problem's solution as the initial
    /// guess only, keeping every value this problem fixes (see
    /// [`dymos::run::apply_warm_start`]; a sweep's warm start).
    pub warm_start: Option<RestartGuess>,
    /// After an optimal-control solve, simulate the trajectory explicitly and report the
    /// worst state mismatch as `values.sim_max_err` (and the simulated states).
    pub simulate: bool,
    /// Build and set up the problem (sparsity and coloring) but do not solve it: the
    /// summary then has status `user_stop`, no iterations, and the total-Jacobian
    /// coloring in [`RunResult::coloring`] (what `dymos coloring` shows).
    pub setup_only: bool,
    /// Refine the grid of an optimal-control problem (see [`dymos::refine`]): solve,
    /// estimate the segment errors, re-transcribe and re-solve until the tolerance is met
    /// or a limit is hit; reported as `values.refine_max_err`, `values.refine_passes` and
    /// [`RunResult::refine`].
    pub refine: Option<dymos::refine::RefineOptions>,
    /// What to do when a solve fails (see [`dymos::run::Recovery`]; default: retry).
    pub recovery: dymos::run::Recovery,
    /// Grid-refinement passes after a solve the consistency check refutes
    /// ([`RunSettings::consistency_passes`]; 0 only flags it).
    pub consistency_passes: usize,
    /// Automatic scaling before each solve ([`RunSettings::auto_scale`]).
    pub auto_scale: dymos_model::AutoScale,
    /// Build the scaling report ([`RunSettings::scaling_report`]).
    pub scaling_report: bool,
    /// Called when each solve of the run starts (the first and every recovery retry).
    pub on_attempt: Option<dymos::run::AttemptCallback>,
    /// Threads inside one solve ([`RunSettings::parallelism`]).
    pub parallelism: dymos_model::Parallelism,
    /// Extra starts, the best kept ([`RunSettings::multi_start`]; default none).
    pub multi_start: dymos::run::MultiStart,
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
            warm_start: None,
            recovery: dymos::run::Recovery::Default,
            consistency_passes: RunSettings::default().consistency_passes,
            auto_scale: dymos::scaling::DEFAULT_AUTO_SCALE,
            scaling_report: false,
            on_attempt: None,
            parallelism: dymos_model::Parallelism::default(),
            multi_start: dymos::run::MultiStart::off(),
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

impl RunOptions {
    /// The library's settings for these options (the observers are shared, not copied).
    pub fn run_settings(&self) -> RunSettings {
        RunSettings {
            solver: self.solver.clone(),
            nlp: self.settings.clone(),
            refine: self.refine.clone(),
            simulate: self.simulate.then(dymos::SimulateOptions::default),
            restart: self.restart.clone(),
            warm_start: self.warm_start.clone(),
            setup_only: self.setup_only,
            on_iteration: self.on_iteration.clone(),
            on_iterate: self.on_iterate.clone(),
            on_setup: self.on_setup.clone(),
            recovery: self.recovery.clone(),
            consistency_passes: self.consistency_passes,
            auto_scale: self.auto_scale,
            scaling_report: self.scaling_report,
            on_attempt: self.on_attempt.clone(),
            parallelism: self.parallelism,
            multi_start: self.multi_start,
            ..RunSettings::default()
        }
    }
}

/// What a run of a built-in problem reports: the library's [`RunResult`] (reached through
/// `Deref`, so `summary.status` reads the result's status), the problem's name and its
/// named results.
#[derive(Debug, Clone)]
pub struct RunSummary {
    /// The problem's name.
    pub problem: String,
    /// Named results (for example `t_f`), with `sim_max_err`, `refine_max_err` and
    /// `refine_passes` when the run simulated or refined.
    pub values: Vec<(String, f64)>,
    /// The simulated states as named columns ([`RunResult::simulation_table`]), when the
    /// run asked for a simulation.
    pub sim_timeseries: Vec<(String, Vec<f64>)>,
    /// The library's result.
    pub result: RunResult,
}

impl std::ops::Deref for RunSummary {
    type Target = RunResult;
    fn deref(&self) -> &RunResult {
        &self.result
    }
}

impl std::ops::DerefMut for RunSummary {
    fn deref_mut(&mut self) -> &mut RunResult {
        &mut self.result
    }
}

impl RunSummary {
    /// A summary of `result` for problem `name`, without named values.
    pub fn new(name: &str, mut result: RunResult) -> Self {
        result.warnings.extend(solve_segments_hint(&result));
        RunSummary {
            problem: name.to_string(),
            values: Vec::new(),
            sim_timeseries: result.simulation_table(),
            result,
        }
    }
}

/// Why a phase with `solve_segments` may fail before the first iteration: the states are
/// integrated inside the model from the guess's one free value per phase (compressed) or
/// per segment, with the guessed controls, and where those controls do not fly the
/// guessed states the integration can leave the ODE's domain (NaN, or a Newton solve that
/// does not converge). Dymos behaves the same (its release notes recommend explicit
/// shooting where solve_segments fails to converge); the hint names the remedies.
fn solve_segments_hint(r: &RunResult) -> Option<String> {
    if r.status != dymos_nlp::Status::EvaluationError || r.iterations > 0 {
        return None;
    }
    let phases: Vec<&str> = r
        .phases
        .iter()
        .filter(|p| p.transcription.contains("solve_segments"))
        .map(|p| p.phase.as_str())
        .collect();
    (!phases.is_empty()).then(|| {
        format!(
            "the model failed at the initial point of phase(s) {}, whose states solve_segments integrates from the guess with the guessed controls: a control guess that does not fly the guessed states can drive them out of the ODE's domain; use an uncompressed grid (compressed = false: each segment starts from its guessed states, multiple shooting), a control guess consistent with the states, explicit shooting, or solve_segments off",
            phases.join(", ")
        )
    })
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
    /// An option of one transcription given with another (it would be ignored).
    #[error(
        "option '--{option}' applies only under --transcription {applies_to}, not under '{transcription}'; add --transcription {applies_to} or drop --{option}"
    )]
    OptionNotApplicable {
        /// The option given.
        option: String,
        /// The transcription chosen.
        transcription: String,
        /// The transcription the option belongs to.
        applies_to: &'static str,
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

impl From<dymos::DymosError> for ProblemError {
    fn from(e: dymos::DymosError) -> Self {
        match e {
            dymos::DymosError::Solver(e) => ProblemError::Solver(e),
            dymos::DymosError::Model(e) => ProblemError::Model(e),
            other => ProblemError::Dymos(other.to_string()),
        }
    }
}

/// Set up `problem`, solve it with `opts` ([`dymos::run::run_model`]), and summarize;
/// `values` reads the named results from the solved problem. `t_start` is when building
/// the problem began.
pub fn solve_and_summarize(
    name: &str,
    mut problem: Problem,
    opts: &RunOptions,
    t_start: Instant,
    values: impl Fn(&Problem) -> Result<Vec<(String, f64)>, ModelError>,
) -> Result<RunSummary, ProblemError> {
    if opts.restart.is_some() || opts.warm_start.is_some() {
        return Err(ProblemError::Dymos(format!(
            "problem '{name}': a restart from a recording or a warm start applies to optimal-control problems only; drop it"
        )));
    }
    problem.set_deriv_mode(opts.deriv_mode)?;
    problem.setup()?;
    let r = dymos::run::run_model(&mut problem, &opts.run_settings(), t_start)?;
    let mut s = RunSummary::new(name, r);
    if opts.setup_only {
        return Ok(s);
    }
    s.values = values(&problem)?;
    Ok(s)
}

/// Solve a set-up optimal-control problem with [`dymos::run_problem`] and summarize, like
/// [`solve_and_summarize`]: the named results of `values`, then `refine_max_err` and
/// `refine_passes` after a refinement and `sim_max_err` after a simulation.
pub fn solve_oc(
    name: &str,
    mut oc: dymos::OptimalControlProblem,
    opts: &RunOptions,
    t_start: Instant,
    values: impl Fn(&dymos::OptimalControlProblem) -> Result<Vec<(String, f64)>, dymos::DymosError>,
) -> Result<RunSummary, ProblemError> {
    let r = dymos::run::run_problem_since(&mut oc, &opts.run_settings(), t_start)?;
    let mut s = RunSummary::new(name, r);
    if opts.setup_only {
        return Ok(s);
    }
    s.values = values(&oc)?;
    if let Some(r) = &s.result.refine {
        let kept = r
            .passes
            .get(r.best_pass)
            .map_or(f64::INFINITY, |p| p.max_error);
        s.values.push(("refine_max_err".to_string(), kept));
        s.values
            .push(("refine_passes".to_string(), r.passes.len() as f64));
    }
    if let Some(sim) = &s.result.simulation {
        let e = sim.max_error();
        s.values.push(("sim_max_err".into(), e));
    }
    Ok(s)
}

/// A built-in problem, runnable from the CLI, tests and benchmarks.
pub trait BuiltinProblem: Sync {
    /// The name used on the command line (a built-in's is `'static`; a problem file's is
    /// its own).
    fn name(&self) -> &str;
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
    use dymos_nlp::Status;
    use std::sync::atomic::{AtomicUsize, Ordering};
    use std::sync::{Arc, Mutex};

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
        assert_eq!(s.status, Status::UserStop, "{}", s.status);
        assert!(s.iterations <= 3, "{} iterations", s.iterations);
    }
}
