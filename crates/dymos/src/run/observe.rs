//! Observers of a run: functions called once setup is done and after every solver
//! iteration, while the solve runs. The CLI's live iteration table and the case recorder
//! plug in here; the run itself knows neither.

use dymos_model::Iterate;
use dymos_nlp::IterationStats;
use std::sync::{Arc, Mutex};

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

/// The start of one solve of a run: the first attempt, or a retry of the recovery
/// ([`RunSettings::recovery`](super::RunSettings::recovery)), whose iterations count from
/// 0 again. What a recorder needs to keep the attempts apart.
#[derive(Debug, Clone, PartialEq)]
pub struct AttemptStart {
    /// Its index in [`RunResult::attempts`](super::RunResult::attempts) (0: the first).
    pub index: usize,
    /// What it changes against the first attempt (`None` for the first).
    pub change: Option<super::Change>,
    /// Where it starts.
    pub start: super::Start,
    /// The backend.
    pub backend: String,
    /// A short description, as [`Attempt::describe`](super::Attempt::describe) gives it:
    /// `first attempt`, `mu_strategy monotone from the guess`, ...
    pub description: String,
}

/// A function called when each solve of a run starts, before its first iteration (a
/// recorder marks where each attempt begins). Cheap to clone.
#[derive(Clone)]
pub struct AttemptCallback(Arc<dyn Fn(&AttemptStart) + Send + Sync>);

impl AttemptCallback {
    /// Wrap `f`.
    pub fn new(f: impl Fn(&AttemptStart) + Send + Sync + 'static) -> Self {
        AttemptCallback(Arc::new(f))
    }

    /// Call the function.
    pub fn call(&self, start: &AttemptStart) {
        (self.0)(start)
    }
}

impl std::fmt::Debug for AttemptCallback {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("AttemptCallback(..)")
    }
}
