//! One attempt of a run ([`Attempt`]): how it was set, how it ended, how attempts are
//! ranked, and how each is described to the observers and in the report.

use super::super::drive::Driven;
use super::super::settings::RunSettings;
use super::plan::{Change, Retry, Start};
use dymos_nlp::{HessianMode, NlpSettings, OptionValue, Status};

/// A constraint violation (in the solver's scaling) at or below this counts as feasible
/// when attempts are ranked, so that the objective decides between feasible points:
/// IPOPT's default `constr_viol_tol`.
const FEASIBLE: f64 = 1e-4;

/// One solve of a run: what it changed, how it was set and how it ended.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// What this attempt changed against the first one (`None` for the first).
    pub change: Option<Change>,
    /// Where it started.
    pub start: Start,
    /// The backend.
    pub backend: String,
    /// The Hessian actually used (limited memory when the model has no exact one).
    pub hessian: HessianMode,
    /// The backend options passed (the collocation defaults and the user's).
    pub options: Vec<(String, OptionValue)>,
    /// How it ended (`solver_error` when the attempt could not run, see `error`).
    pub status: Status,
    /// Solver iterations.
    pub iterations: usize,
    /// The objective at its point, with its user-facing sign.
    pub objective: f64,
    /// The largest violation of a constraint or variable bound at its point, in the
    /// solver's scaling (NaN when unknown).
    pub infeasibility: f64,
    /// Wall time of the attempt in seconds.
    pub time_s: f64,
    /// Why the attempt could not run (a backend refusing an option), when it could not.
    pub error: Option<String>,
    /// Whether this attempt's result is the one the run returns.
    pub kept: bool,
    /// Which start of a multi-start run ([`MultiStart`](crate::run::MultiStart)) it
    /// belongs to: 0 for the user's guess (and in every run without multi-start), `k` for
    /// the `k`-th drawn start.
    pub multi_start: usize,
}

impl Attempt {
    /// A short description: `first attempt`, `L-BFGS Hessian from the best point`, ...
    pub fn describe(&self) -> String {
        let d = describe(&self.change, self.start, self.hessian, &self.options);
        match self.multi_start {
            0 => d,
            k => format!("start {k}: {d}"),
        }
    }

    /// The attempts' ranking key: success first, then lower infeasibility (any violation
    /// up to [`FEASIBLE`] counts as none), then lower minimized objective.
    pub(super) fn key(&self, minimized: f64) -> (u8, f64, f64) {
        let inf = match self.infeasibility {
            v if v.is_nan() => f64::INFINITY,
            v if v <= FEASIBLE => 0.0,
            v => v,
        };
        let obj = if minimized.is_nan() {
            f64::INFINITY
        } else {
            minimized
        };
        (u8::from(!self.status.is_success()), inf, obj)
    }
}

/// What an attempt is: `change` from `start` with the Hessian and options it uses (the
/// words of [`Attempt::describe`], also given to the observers of attempts).
pub(in crate::run) fn describe(
    change: &Option<Change>,
    start: Start,
    hessian: HessianMode,
    options: &[(String, OptionValue)],
) -> String {
    let what = match change {
        None => return "first attempt".into(),
        Some(Change::Hessian) => match hessian {
            HessianMode::Exact => "exact Hessian".to_string(),
            HessianMode::LimitedMemory => "L-BFGS Hessian".to_string(),
        },
        Some(Change::Barrier) => format!(
            "mu_strategy {}",
            option_str(options, "mu_strategy").unwrap_or("?")
        ),
        Some(Change::Backend(b)) => format!("backend {b}"),
        Some(Change::Refine { phases, nodes }) => {
            let start = match start {
                Start::Guess => "the guess",
                Start::Best => "the refined solution",
            };
            return format!(
                "grid of {} refined ({nodes} nodes) from {start}",
                phases
                    .iter()
                    .map(|p| format!("'{p}'"))
                    .collect::<Vec<_>>()
                    .join(", ")
            );
        }
    };
    let from = match start {
        Start::Guess => "the guess",
        Start::Best => "the best point",
    };
    format!("{what} from {from}")
}

/// Tell `run.on_attempt` that attempt `index` starts.
pub(super) fn announce(
    run: &RunSettings,
    index: usize,
    change: Option<&Change>,
    start: Start,
    backend: &str,
    nlp: &NlpSettings,
) {
    if let Some(cb) = &run.on_attempt {
        let change = change.cloned();
        cb.call(&super::super::AttemptStart {
            index,
            description: describe(&change, start, nlp.hessian, &nlp.options),
            change,
            start,
            backend: backend.to_string(),
        });
    }
}

pub(super) fn option_str<'a>(options: &'a [(String, OptionValue)], name: &str) -> Option<&'a str> {
    options.iter().rev().find_map(|(n, v)| match v {
        OptionValue::Str(s) if n == name => Some(s.as_str()),
        _ => None,
    })
}

/// The record of a finished solve `d`.
pub(super) fn attempt(
    d: &Driven,
    change: Option<Change>,
    start: Start,
    backend: &str,
    nlp: &NlpSettings,
) -> Attempt {
    Attempt {
        change,
        start,
        backend: backend.to_string(),
        hessian: if d.result.hessian == "exact" {
            HessianMode::Exact
        } else {
            HessianMode::LimitedMemory
        },
        options: nlp.options.clone(),
        status: d.result.status,
        iterations: d.result.iterations,
        objective: d.result.objective,
        infeasibility: d.infeasibility,
        time_s: d.result.time.solve,
        error: None,
        kept: false,
        multi_start: 0,
    }
}

/// An attempt that could not run (an unknown backend, a refused option).
pub(super) fn refused(retry: &Retry, backend: &str, nlp: &NlpSettings, why: String) -> Attempt {
    Attempt {
        change: Some(retry.change.clone()),
        start: retry.start,
        backend: backend.to_string(),
        hessian: nlp.hessian,
        options: nlp.options.clone(),
        status: Status::SolverError,
        iterations: 0,
        objective: f64::NAN,
        infeasibility: f64::NAN,
        time_s: 0.0,
        error: Some(why),
        kept: false,
        multi_start: 0,
    }
}
