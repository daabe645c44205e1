//! What a run does: the backend and its settings, and the optional steps around the solve
//! (restart, grid refinement, simulation), with the observers that watch it.

use super::consistency::ConsistencyCheck;
use super::multistart::MultiStart;
use super::observe::{AttemptCallback, IterateCallback, IterationCallback, SetupCallback};
use super::recover::Recovery;
use super::restart::RestartGuess;
use super::stall::StallDetection;
use crate::refine::RefineOptions;
use crate::simulate::SimulateOptions;
use dymos_model::{AutoScale, Parallelism};
use dymos_nlp::{NlpSettings, OptionValue};

/// How [`run_problem`](super::run_problem) runs a problem: Dymos' `run_problem` arguments
/// (`refine_iteration_limit`, `simulate`, `restart`) plus the solver's settings.
///
/// The default solves once with the default backend, its default settings plus the
/// collocation defaults of [`collocation_settings`] (the same settings the `dymos` command
/// uses), and neither refines nor simulates.
///
/// ```
/// use dymos::run::RunSettings;
/// let s = RunSettings::new().solver("pounce").simulate(true);
/// assert_eq!(s.solver, "pounce");
/// assert!(s.simulate.is_some() && s.refine.is_none());
/// ```
#[derive(Debug, Clone)]
pub struct RunSettings {
    /// Backend name (`"default"`, `"pounce"`, `"ripopt"`, `"ipopt"`; see
    /// [`dymos_nlp::solver_by_name`]).
    pub solver: String,
    /// Solver settings (tolerance, iteration limit, print level, Hessian mode, backend
    /// options). Backend options given here win over the collocation defaults.
    pub nlp: NlpSettings,
    /// Add the collocation defaults of [`collocation_settings`] to [`nlp`](Self::nlp)
    /// (default `true`; `false` hands the backend exactly `nlp`).
    pub collocation_defaults: bool,
    /// Refine the grid of an optimal-control problem (see [`crate::refine`]): solve,
    /// estimate the segment errors, re-transcribe and re-solve until the tolerance is met
    /// or a limit is hit (Dymos' `refine_iteration_limit`).
    pub refine: Option<RefineOptions>,
    /// After the solve, simulate the trajectory explicitly with these options (Dymos'
    /// `simulate=True`).
    pub simulate: Option<SimulateOptions>,
    /// Start from this recorded solution, interpolated onto the current grid, instead of
    /// the problem's own guess (Dymos' `restart`), with the warm-start options of
    /// [`warm_start_settings`](super::warm_start_settings).
    pub restart: Option<RestartGuess>,
    /// Start from this solution of a neighbouring problem (another case of a sweep) as the
    /// initial guess only: its time, states and controls interpolated onto the current
    /// grid, while every value this problem fixes (a fixed initial time or duration, fixed
    /// initial or final states, controls that are not optimized, parameters) stays this
    /// problem's (see [`apply_warm_start`](super::apply_warm_start)). With the warm-start
    /// options of [`warm_start_settings`](super::warm_start_settings), as a restart. Not
    /// together with [`restart`](Self::restart).
    pub warm_start: Option<RestartGuess>,
    /// Set up the problem (sparsity and coloring) but do not solve it: the result then has
    /// status `user_stop`, no iterations, and the total-Jacobian coloring in
    /// [`RunResult::coloring`](super::RunResult::coloring).
    pub setup_only: bool,
    /// Automatic scaling applied at the initial point before each solve (see
    /// [`crate::scaling`]); the user's `ref`/`scaler`/`defect_ref` of a variable or
    /// constraint always wins. The scaling chosen is in
    /// [`RunResult::scaling`](super::RunResult::scaling).
    pub auto_scale: AutoScale,
    /// Build the scaling report at the initial point of each solve into
    /// [`RunResult::scaling`](super::RunResult::scaling) (default `false`: it costs one
    /// model evaluation and one total Jacobian per solve and per recovery attempt, so it
    /// is built only when asked for, as `dymos run -v`, `--scaling-report` and `--report`
    /// do). The automatic scaling itself does not need it.
    pub scaling_report: bool,
    /// Called after every solver iteration, while the solve runs.
    pub on_iteration: Option<IterationCallback>,
    /// Called after every solver iteration with the current iterate too (a recorder).
    pub on_iterate: Option<IterateCallback>,
    /// Called once setup is done, before the solve.
    pub on_setup: Option<SetupCallback>,
    /// Called when each solve starts: the first attempt and every recovery retry (whose
    /// iterations count from 0 again).
    pub on_attempt: Option<AttemptCallback>,
    /// What to do when a solve fails: retry with another Hessian, barrier update or
    /// backend ([`Recovery::Default`], the default), a custom order, or nothing
    /// ([`Recovery::Off`]).
    pub recovery: Recovery,
    /// Stop a solve that has stalled at a feasible point (status
    /// [`Stalled`](dymos_nlp::Status::Stalled)) instead of letting it cycle to the
    /// iteration limit (default on, see [`StallDetection`]; `None` turns it off). A
    /// converging solve is never stopped, so solves that succeed are unchanged.
    pub stall_detection: Option<StallDetection>,
    /// When the [`consistency_check`](Self::consistency_check) refutes a successful solve,
    /// refine the grid of the refuted phases and solve again from the refined solution, up
    /// to this many times (default 3; 0: only flag it). A solve the check confirms is
    /// never refined, so consistent problems keep their answers and iteration counts. When
    /// no pass is confirmed, the run keeps the pass with the smallest simulation error and
    /// its status is [`Inconsistent`](dymos_nlp::Status::Inconsistent), unless the
    /// refined grids did not shrink the simulation's error (the simulation's own drift,
    /// not the grid's: the solver's status stands, with a warning). Every pass's
    /// solves are listed in [`RunResult::attempts`](super::RunResult::attempts). A run
    /// with [`refine`](Self::refine) set does not add these passes.
    pub consistency_passes: usize,
    /// After a successful solve of an optimal-control problem, simulate the solution
    /// explicitly and compare it with the collocated states (default on, see
    /// [`ConsistencyCheck`]; `None` turns it off): a success the ODE does not follow gets
    /// [`RunResult::consistency`](super::RunResult::consistency) failed and a warning
    /// naming the phase and state, and (unless
    /// [`consistency_passes`](Self::consistency_passes) is 0) a refined grid. It runs
    /// after the solve and never changes a solve it confirms, so consistent answers and
    /// iteration counts are the same with and without it.
    pub consistency_check: Option<ConsistencyCheck>,
    /// Where one solve's own evaluations (the ODE at every node, its derivatives, the
    /// colored solves of the totals and the Hessian) split over threads: automatic by
    /// default, which splits only large phases (see [`Parallelism`]) and stays serial
    /// inside a batch; [`Parallelism::serial`] forces one thread. The answer is
    /// bit-identical whatever is set.
    pub parallelism: Parallelism,
    /// Solve from this many more starts after the user's guess, each the guess with its
    /// free parts redrawn within the bounds, and keep the best verified success (default
    /// none; see [`MultiStart`]): a global strategy for problems whose solves end
    /// `optimal` at different local optima, which recovery cannot see.
    pub multi_start: MultiStart,
}

impl Default for RunSettings {
    fn default() -> Self {
        RunSettings {
            solver: "default".into(),
            nlp: NlpSettings::default(),
            collocation_defaults: true,
            refine: None,
            simulate: None,
            restart: None,
            warm_start: None,
            setup_only: false,
            auto_scale: crate::scaling::DEFAULT_AUTO_SCALE,
            scaling_report: false,
            on_iteration: None,
            on_iterate: None,
            on_setup: None,
            on_attempt: None,
            recovery: Recovery::Default,
            stall_detection: Some(StallDetection::default()),
            consistency_passes: 3,
            consistency_check: Some(ConsistencyCheck::default()),
            parallelism: Parallelism::default(),
            multi_start: MultiStart::off(),
        }
    }
}

impl RunSettings {
    /// The defaults (see [`RunSettings`]).
    pub fn new() -> Self {
        Self::default()
    }
    /// Use this backend.
    pub fn solver(mut self, name: &str) -> Self {
        self.solver = name.into();
        self
    }
    /// Use these solver settings.
    pub fn nlp(mut self, nlp: NlpSettings) -> Self {
        self.nlp = nlp;
        self
    }
    /// Whether to add the collocation defaults (see [`collocation_settings`]).
    pub fn collocation_defaults(mut self, on: bool) -> Self {
        self.collocation_defaults = on;
        self
    }
    /// Refine the grid with these options.
    pub fn refine(mut self, opts: RefineOptions) -> Self {
        self.refine = Some(opts);
        self
    }
    /// Simulate after the solve (`true`: with the default [`SimulateOptions`]).
    pub fn simulate(mut self, on: bool) -> Self {
        self.simulate = on.then(SimulateOptions::default);
        self
    }
    /// Simulate after the solve with these options.
    pub fn simulate_with(mut self, opts: SimulateOptions) -> Self {
        self.simulate = Some(opts);
        self
    }
    /// Start from this recorded solution.
    pub fn restart(mut self, guess: RestartGuess) -> Self {
        self.restart = Some(guess);
        self
    }
    /// Start from a neighbouring problem's solution as the initial guess only (see
    /// [`warm_start`](Self::warm_start)).
    pub fn warm_start(mut self, guess: RestartGuess) -> Self {
        self.warm_start = Some(guess);
        self
    }
    /// Set up only, without solving.
    pub fn setup_only(mut self, on: bool) -> Self {
        self.setup_only = on;
        self
    }
    /// Apply this automatic scaling before each solve.
    pub fn auto_scale(mut self, mode: AutoScale) -> Self {
        self.auto_scale = mode;
        self
    }
    /// Build the scaling report of each solve (see [`scaling_report`](Self::scaling_report)).
    pub fn scaling_report(mut self, on: bool) -> Self {
        self.scaling_report = on;
        self
    }
    /// Call `cb` after every solver iteration.
    pub fn on_iteration(mut self, cb: IterationCallback) -> Self {
        self.on_iteration = Some(cb);
        self
    }
    /// Call `cb` after every solver iteration, with the iterate.
    pub fn on_iterate(mut self, cb: IterateCallback) -> Self {
        self.on_iterate = Some(cb);
        self
    }
    /// Call `cb` once setup is done.
    pub fn on_setup(mut self, cb: SetupCallback) -> Self {
        self.on_setup = Some(cb);
        self
    }
    /// Call `cb` when each solve (attempt) starts.
    pub fn on_attempt(mut self, cb: AttemptCallback) -> Self {
        self.on_attempt = Some(cb);
        self
    }
    /// Detect stalls with these options (`None`: run every solve to its own end).
    pub fn stall_detection(mut self, opts: Option<StallDetection>) -> Self {
        self.stall_detection = opts;
        self
    }
    /// Refine and re-solve a refuted solve up to `passes` times (0: only flag it; see
    /// [`consistency_passes`](Self::consistency_passes)).
    pub fn consistency_passes(mut self, passes: usize) -> Self {
        self.consistency_passes = passes;
        self
    }
    /// Check successful solves against their ODE with these options (`None`: do not
    /// check; see [`consistency_check`](Self::consistency_check)).
    pub fn consistency_check(mut self, opts: Option<ConsistencyCheck>) -> Self {
        self.consistency_check = opts;
        self
    }
    /// Split one solve's own evaluations over threads as `p` says (see
    /// [`parallelism`](Self::parallelism)).
    pub fn parallelism(mut self, p: Parallelism) -> Self {
        self.parallelism = p;
        self
    }
    /// Solve from extra starts and keep the best (see [`MultiStart`]).
    pub fn multi_start(mut self, ms: MultiStart) -> Self {
        self.multi_start = ms;
        self
    }
    /// Retry failed solves as `recovery` says (see [`Recovery`]).
    pub fn recovery(mut self, recovery: Recovery) -> Self {
        self.recovery = recovery;
        self
    }
}

/// The interior-point options that suit collocation problems, added to `settings` unless
/// the caller chose them: the adaptive barrier update (`mu_strategy = adaptive`) and no
/// iterative refinement in the KKT solves (`feral_refine = no`). Measured over the
/// built-in optimal-control problems (BENCHMARKS.md): the same optima with fewer
/// iterations on 9 of 10 (the length-constrained brachistochrone 18 -> 10, Gauss-Lobatto
/// 50x3 15 -> 11, min-time-climb GL 15x3 28 -> 21), more on one (min-time-climb Radau
/// 50x3, 23 -> 30). Kept against `monotone` by the convergence benchmark from random
/// guesses (BENCHMARKS.md, crates/dymos-nlp/SOLVER_NOTES.md finding 4): the same rates on
/// the brachistochrone, the climb and the cannonball, higher on the energy climb (22-44%
/// against 8-14%), lower on the shuttle reentry (90% against 97%), fewer iterations;
/// recovery's barrier retry turns a failure into a monotone solve. Only for the pounce backend (`backend` is the resolved backend's
/// name, e.g. [`NlpSolver::name`](dymos_nlp::NlpSolver::name)), whose option names these
/// are; other backends get `settings` unchanged.
///
/// [`run_problem`](super::run_problem) and
/// [`OptimalControlProblem::run_driver`](crate::OptimalControlProblem::run_driver) apply
/// them, so the library and the `dymos` command solve with the same settings.
///
/// ```
/// use dymos_nlp::{NlpSettings, OptionValue};
/// let s = dymos::run::collocation_settings("pounce", &NlpSettings::default());
/// assert!(s.options.contains(&("mu_strategy".into(), OptionValue::Str("adaptive".into()))));
/// // A choice of the caller's is kept.
/// let mine = NlpSettings {
///     options: vec![("mu_strategy".into(), OptionValue::Str("monotone".into()))],
///     ..NlpSettings::default()
/// };
/// let s = dymos::run::collocation_settings("pounce", &mine);
/// assert_eq!(s.options.iter().filter(|(n, _)| n == "mu_strategy").count(), 1);
/// assert_eq!(dymos::run::collocation_settings("ripopt", &mine), mine);
/// ```
pub fn collocation_settings(backend: &str, settings: &NlpSettings) -> NlpSettings {
    let mut o = settings.clone();
    if backend != "pounce" {
        return o;
    }
    for (k, v) in [("mu_strategy", "adaptive"), ("feral_refine", "no")] {
        if !o.options.iter().any(|(n, _)| n == k) {
            o.options.push((k.into(), OptionValue::Str(v.into())));
        }
    }
    o
}
