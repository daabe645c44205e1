//! Batches of solves: one problem solved once per case of a table (a parameter sweep, a
//! Monte Carlo of dispersed inputs, a design study), the cases in parallel on rayon
//! threads, each result handed to one [`ResultSink`] as soon as it finishes.
//!
//! A [`Batch`] holds the cases ([`Case`]: named values) and how to run them: the number of
//! threads ([`Batch::jobs`]) and the [`RunSettings`] every solve shares.
//! [`Batch::run`] takes a closure that builds the problem of one case; [`Batch::run_with`]
//! takes a closure that solves one case itself (what `dymos sweep` uses for its built-in
//! problems and problem files).
//!
//! Nothing is lost when a case fails: a solve that does not converge is recorded with its
//! status, a problem that cannot be built with status `error` and the reason, a panic with
//! status `panic`; the batch goes on. Each solve stays on its own thread, so the results
//! do not depend on the number of threads (the same statuses and objectives bit for bit,
//! for a deterministic backend).
//!
//! Warm start ([`Batch::warm_start`], off by default): a case starts from the solution of
//! the nearest case solved so far (by the distance of their values, each name scaled by
//! its range over the table) as the initial guess only; every value the case fixes (a
//! fixed time, fixed initial or final states, parameters, bounds, the swept option) is the
//! case's own (see [`apply_warm_start`](crate::run::apply_warm_start)). The answer is the
//! cold start's within the solver's tolerance; on several threads the neighbour is the
//! nearest one already solved, so iteration counts (not statuses) may differ from one
//! thread's.
//!
//! # Example
//!
//! The double integrator `x'' = u`, `|u| <= 1`, from rest to rest in `T` seconds, going as
//! far as it can: bang-bang with the switch at `T/2`, so `x(T) = T^2/4`, swept over `T`.
//!
//! ```
//! use dymos::batch::{Batch, Case, CaseResult, SinkError};
//! use dymos::prelude::*;
//!
//! #[derive(Clone, Default)]
//! struct DoubleIntegrator { u: In, u_sq: Out }
//! impl Ode for DoubleIntegrator {
//!     fn setup(&mut self, s: &mut AdSetup) {
//!         self.u = s.input("u", "m/s**2");
//!         self.u_sq = s.output("u_sq", "m**2/s**4");
//!     }
//!     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
//!         o[self.u_sq] = i[self.u] * i[self.u];
//!     }
//! }
//!
//! /// The problem of one case: the duration `T` is the case's value.
//! fn build(case: &Case) -> Result<OptimalControlProblem, Box<dyn std::error::Error>> {
//!     let t = case.value("T")?;
//!     let mut phase = Phase::new("phase0", DoubleIntegrator::default(), GridSpec::radau(4, 3));
//!     phase.set_time_options(TimeOptions::new().fix_initial(true).fix_duration(true).duration(t));
//!     phase.add_state("x", StateOptions::new("v").fix_initial(true));
//!     phase.add_state("v", StateOptions::new("u").fix_initial(true).fix_final(true));
//!     phase.add_control("u", ControlOptions::new().bounds(-1.0, 1.0).continuity(false, false));
//!     phase.add_objective("x", Loc::Final, -1.0);
//!     let mut traj = Trajectory::new();
//!     traj.add_phase(phase);
//!     let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto)?;
//!     oc.set_time("phase0", 0.0, t)?;
//!     oc.set_linear_guess("phase0", "u", &[1.0], &[-1.0])?;
//!     Ok(oc)
//! }
//!
//! let cases: Vec<Case> = [1.0, 2.0, 3.0]
//!     .iter()
//!     .enumerate()
//!     .map(|(i, t)| Case::new(i, [("T", t)]))
//!     .collect();
//! let mut results: Vec<CaseResult> = Vec::new();
//! let mut sink = |r: CaseResult| -> Result<(), SinkError> {
//!     results.push(r);
//!     Ok(())
//! };
//! let summary = Batch::new(cases).jobs(2).run(build, &mut sink)?;
//! assert_eq!((summary.succeeded, summary.failed), (3, 0));
//! results.sort_by_key(|r| r.index);
//! for (r, t) in results.iter().zip([1.0_f64, 2.0, 3.0]) {
//!     // The distance itself (the objective is the maximum, not the negated value).
//!     assert!((r.objective.unwrap() - t * t / 4.0).abs() < 1e-6, "{r:?}");
//! }
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

mod case;
#[cfg(feature = "mpi")]
pub mod mpi;
mod neighbour;

pub use case::{Case, CaseResult, ResultSink, SinkError};
pub use neighbour::Neighbour;

use crate::error::DymosError;
use crate::problem::OptimalControlProblem;
use crate::run::{RestartGuess, RunSettings, run_problem_since};
use neighbour::Solved;
use rayon::prelude::*;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Mutex, mpsc};
use std::time::Instant;

/// What can stop a batch (a case that fails does not: it is a result).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum BatchError {
    /// The thread pool could not be started.
    #[error("starting the batch's {jobs} threads: {reason}")]
    Threads {
        /// Threads asked for.
        jobs: usize,
        /// The system's reason.
        reason: String,
    },
    /// The sink refused a result (a full disk, a closed file): no further case started.
    #[error("recording case {case}: {source}")]
    Sink {
        /// The case whose result could not be recorded.
        case: usize,
        /// The sink's error.
        source: SinkError,
    },
    /// A case was asked for a name it does not set.
    #[error("case {case} has no value '{name}' (its names: {})", names.join(", "))]
    MissingValue {
        /// The case.
        case: usize,
        /// The name asked for.
        name: String,
        /// The names the case sets.
        names: Vec<String>,
    },
    /// A case's value is not a finite number where one is needed.
    #[error("case {case}: '{name}' = '{value}' is not a finite number")]
    NotANumber {
        /// The case.
        case: usize,
        /// The name.
        name: String,
        /// The value as written.
        value: String,
    },
    /// The batch cannot run over MPI ranks as set up (cargo feature `mpi`).
    #[error("running the batch over MPI ranks: {reason}")]
    Mpi {
        /// Why, and what to do instead.
        reason: String,
    },
    /// Two cases have the same index (results are matched to cases by index).
    #[error("two cases have index {index}; give each case its own index (its row)")]
    DuplicateIndex {
        /// The index given twice.
        index: usize,
    },
}

/// How a batch ended.
#[derive(Debug, Clone, PartialEq)]
pub struct BatchSummary {
    /// Cases run (every case, unless the sink stopped the batch).
    pub cases: usize,
    /// Cases whose solve converged.
    pub succeeded: usize,
    /// Cases that did not (not converged, error or panic).
    pub failed: usize,
    /// Wall-clock seconds of the whole batch.
    pub seconds: f64,
}

/// A batch of cases and how to run them (see the [module docs](self)).
#[derive(Debug, Clone)]
pub struct Batch {
    cases: Vec<Case>,
    jobs: Option<usize>,
    warm_start: bool,
    keep_timeseries: bool,
    settings: RunSettings,
}

impl Batch {
    /// A batch of `cases`, run on all cores, each from its problem's own guess, with the
    /// default [`RunSettings`] (print level 0: many solves at once would interleave).
    pub fn new(cases: Vec<Case>) -> Self {
        let mut settings = RunSettings::new();
        settings.nlp.print_level = 0;
        Batch {
            cases,
            jobs: None,
            warm_start: false,
            keep_timeseries: false,
            settings,
        }
    }

    /// Solve `n` cases at once, on `n` threads (default: all cores; 0 counts as 1). Each
    /// solve is single-threaded, so `n` threads keep `n` cores busy without oversubscribing.
    pub fn jobs(mut self, n: usize) -> Self {
        self.jobs = Some(n.max(1));
        self
    }

    /// Start each case from the solution of the nearest case solved so far, as the
    /// initial guess only (default off; see the [module docs](self)). The `solve` closure
    /// of [`run_with`](Self::run_with) is then given that neighbour; [`run`](Self::run)
    /// uses it through [`RunSettings::warm_start`].
    pub fn warm_start(mut self, on: bool) -> Self {
        self.warm_start = on;
        self
    }

    /// Hand each result's solved timeseries to the sink ([`CaseResult::timeseries`];
    /// default off, to keep a large batch's memory and results small).
    pub fn keep_timeseries(mut self, on: bool) -> Self {
        self.keep_timeseries = on;
        self
    }

    /// The settings every solve of [`run`](Self::run) shares (backend, tolerance, recovery).
    pub fn settings(mut self, settings: RunSettings) -> Self {
        self.settings = settings;
        self
    }

    /// The cases.
    pub fn cases(&self) -> &[Case] {
        &self.cases
    }

    /// The threads a run uses.
    pub fn threads(&self) -> usize {
        self.jobs.unwrap_or_else(|| {
            std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
        })
    }

    /// Build each case's problem with `build`, solve it with [`run_problem`](crate::run_problem)
    /// and the batch's settings, and hand the result to `sink`. The result's `outputs` are
    /// the final value of every timeseries column (`phase0.time`, `phase0.x`, ...). A
    /// problem that cannot be built (`build` returns an error) is recorded with status
    /// `error` and the error's text.
    pub fn run<B, E, K>(&self, build: B, sink: &mut K) -> Result<BatchSummary, BatchError>
    where
        B: Fn(&Case) -> Result<OptimalControlProblem, E> + Sync,
        E: std::fmt::Display,
        K: ResultSink + ?Sized,
    {
        self.run_with(|case, warm| self.solve_built(&build, case, warm), sink)
    }

    /// Build `case`'s problem with `build` and solve it (what [`run`](Self::run) does for
    /// each case).
    fn solve_built<B, E>(&self, build: &B, case: &Case, warm: Option<Neighbour>) -> CaseResult
    where
        B: Fn(&Case) -> Result<OptimalControlProblem, E>,
        E: std::fmt::Display,
    {
        let t0 = Instant::now();
        let mut settings = self.settings.clone();
        if let Some(n) = &warm {
            settings.warm_start = Some(n.solution.clone());
        }
        let solved = build(case).map_err(|e| e.to_string()).and_then(|mut oc| {
            run_problem_since(&mut oc, &settings, t0).map_err(|e: DymosError| e.to_string())
        });
        match solved {
            Ok(r) => CaseResult {
                warm_from: warm.map(|n| n.index),
                ..CaseResult::from_run(case.index(), r, t0.elapsed().as_secs_f64())
            },
            Err(e) => CaseResult::failed(case.index(), "error", t0.elapsed().as_secs_f64(), e),
        }
    }

    /// Solve each case with `solve` (given the case and, with [`warm_start`](Self::warm_start),
    /// the solved neighbour to start from, else `None`) and hand its result to `sink` on
    /// one thread as soon as it is ready. A `solve` that panics is recorded with status `panic` and the batch goes
    /// on; when `sink` fails no further case starts and its error is returned.
    pub fn run_with<S, K>(&self, solve: S, sink: &mut K) -> Result<BatchSummary, BatchError>
    where
        S: Fn(&Case, Option<Neighbour>) -> CaseResult + Sync,
        K: ResultSink + ?Sized,
    {
        let mut seen = std::collections::BTreeSet::new();
        if let Some(c) = self.cases.iter().find(|c| !seen.insert(c.index())) {
            return Err(BatchError::DuplicateIndex { index: c.index() });
        }
        let jobs = self.threads();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(jobs)
            .thread_name(|i| format!("dymos-batch-{i}"))
            .build()
            .map_err(|e| BatchError::Threads {
                jobs,
                reason: e.to_string(),
            })?;
        let t0 = Instant::now();
        let solved = Mutex::new(Solved::new(&self.cases));
        let stop = AtomicBool::new(false);
        let (tx, rx) = mpsc::channel::<CaseResult>();
        let counts = std::thread::scope(|scope| {
            let stop = &stop;
            let writer = scope.spawn(move || -> Result<(usize, usize), BatchError> {
                let (mut ok, mut bad) = (0, 0);
                for r in rx {
                    match r.success {
                        true => ok += 1,
                        false => bad += 1,
                    }
                    let case = r.index;
                    if let Err(source) = sink.record(r) {
                        stop.store(true, Ordering::Relaxed);
                        return Err(BatchError::Sink { case, source });
                    }
                }
                Ok((ok, bad))
            });
            pool.install(|| {
                self.cases.par_iter().for_each_with(tx, |tx, case| {
                    if stop.load(Ordering::Relaxed) {
                        return;
                    }
                    let t_case = Instant::now();
                    let near = match self.warm_start {
                        true => lock(&solved).nearest(case),
                        false => None,
                    };
                    let warm = near.as_ref().map(|(index, solution)| Neighbour {
                        index: *index,
                        solution,
                    });
                    let mut r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        solve(case, warm)
                    }))
                    .unwrap_or_else(|p| {
                        CaseResult::failed(
                            case.index(),
                            "panic",
                            t_case.elapsed().as_secs_f64(),
                            panic_text(&p),
                        )
                    });
                    if self.warm_start && r.success && !r.timeseries.is_empty() {
                        let guess = RestartGuess {
                            columns: match self.keep_timeseries {
                                true => r.timeseries.clone(),
                                false => std::mem::take(&mut r.timeseries),
                            },
                        };
                        lock(&solved).add(case, guess);
                    }
                    if !self.keep_timeseries {
                        r.timeseries = Vec::new();
                    }
                    // The writer only stops receiving after a failed record (then `stop` is set).
                    let _ = tx.send(r);
                });
            });
            writer.join().unwrap_or_else(|p| {
                Err(BatchError::Sink {
                    case: usize::MAX,
                    source: format!("the sink panicked: {}", panic_text(&p)).into(),
                })
            })
        })?;
        Ok(BatchSummary {
            cases: counts.0 + counts.1,
            succeeded: counts.0,
            failed: counts.1,
            seconds: t0.elapsed().as_secs_f64(),
        })
    }
}

/// Lock `m`, also after a panic of another holder (the table of solved cases stays valid:
/// it is only appended to).
fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(std::sync::PoisonError::into_inner)
}

/// The text of a panic's payload.
fn panic_text(p: &Box<dyn std::any::Any + Send>) -> String {
    p.downcast_ref::<&str>()
        .map(|s| s.to_string())
        .or_else(|| p.downcast_ref::<String>().cloned())
        .unwrap_or_else(|| "panic".into())
}
