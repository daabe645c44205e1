//! Recovery from a failed solve: when the first attempt ends in a failure (infeasible,
//! iteration limit, restoration failure, evaluation error, divergence, a backend error),
//! [`run_problem`](super::run_problem) retries in a documented order and keeps the best
//! result, with every attempt listed in [`RunResult::attempts`](super::RunResult::attempts).
//!
//! The default order ([`Recovery::Default`]) changes one thing at a time against the first
//! attempt's settings, each from the original guess and then from the best point found so
//! far (lowest infeasibility, then lowest objective):
//!
//! 1. the other barrier update: `mu_strategy` adaptive <-> monotone. First because the
//!    collocation default `adaptive` is ours, not IPOPT's: from a bad guess it can raise
//!    the barrier parameter to 10-50 in the first iterations and end infeasible where
//!    IPOPT's monotone default converges (crates/dymos-nlp/SOLVER_NOTES.md);
//! 2. the other Hessian: exact <-> limited-memory (L-BFGS), what Dymos' own IPOPT runs
//!    often use and what rescued most of the failures of issue 14 (skipped when the model
//!    has no exact Hessian, since "exact" would fall back to L-BFGS again);
//! 3. every other compiled-in backend (`ripopt`, `ipopt`), with the collocation defaults
//!    of that backend and the user's own options.
//!
//! When to go on is the plan's decision (`Plan::next`, plan.rs): the retries stop
//! at the second successful one. The first success is confirmed by a later retry of the
//! plan with another change, from the guess, and the best of all attempts is kept (lower
//! infeasibility, then lower objective). A solve that failed once is not well
//! conditioned from that guess, and a retry's "optimal" can be a worse local optimum:
//! Dymos' two-burn orbit raise on Radau 5x3 fails its first attempt, the monotone retry
//! ends "optimal" at deltav 0.8065, the L-BFGS one at Dymos' 0.3995; on Gauss-Lobatto 5x3
//! the monotone retry ends "optimal" at 0.6759, the L-BFGS one fails (restoration), and
//! the ripopt one reaches 0.3990 (crates/dymos-nlp/SOLVER_NOTES.md, finding 7). A failed
//! confirmation confirms nothing, so the run goes on to the next change from the guess;
//! on the brachistochrone of finding 1 the order of the good and the bad retry is the
//! other way round. The confirmation costs solves only when the first attempt failed. The user's explicit settings (tolerance,
//! iteration limit, wall-time limit per attempt, backend options) are kept in every retry
//! except the one being varied. A solve stopped by the user's callback (`user_stop`), by
//! the wall-time limit (`time_limit`) or refused as an invalid problem is not retried.
//!
//! Recovery never hides a failure: when every attempt fails the result is the best failed
//! attempt's (its point, its status, which is a failure) and all attempts are listed.

mod attempt;
mod plan;

pub use attempt::Attempt;
pub use plan::{Change, Recovery, Retry, Start};
use plan::{Outcome, Plan};

use super::drive;
use super::result::RunResult;
use super::settings::RunSettings;
use crate::error::DymosError;
pub(super) use attempt::describe;
use attempt::{announce, attempt, option_str, refused};
use dymos_model::Problem;
use dymos_nlp::{HessianMode, Nlp, NlpSettings, NlpSolver, OptionValue, Status};
use std::time::Instant;

/// Whether a failure of this kind is worth a retry.
fn retryable(s: Status) -> bool {
    matches!(
        s,
        Status::Infeasible
            | Status::IterationLimit
            | Status::Stalled
            | Status::EvaluationError
            | Status::Diverging
            | Status::RestorationFailed
            | Status::SolverError
    )
}

/// The current (scaled) point of the problem's design variables, the start of a solve.
fn current_point(problem: &mut Problem) -> Option<Vec<f64>> {
    let nlp = problem.nlp().ok()?;
    let mut x = vec![0.0; nlp.n_vars()];
    nlp.initial_point(&mut x);
    Some(x)
}

/// Put the model at the (scaled) point `x`, the start of the next solve.
fn set_point(problem: &mut Problem, x: &[f64]) {
    if let Ok(mut nlp) = problem.nlp()
        && nlp.n_vars() == x.len()
    {
        // Sets the design variables and runs the model; an evaluation failure there is
        // the solver's to report.
        let _ = nlp.objective(x);
    }
}

/// The settings of a retry: the first attempt's with `change` applied.
fn retry_settings(
    change: &Change,
    first: &NlpSettings,
    first_backend: &str,
    settings_for: &dyn Fn(&str) -> NlpSettings,
) -> NlpSettings {
    match change {
        Change::Hessian => NlpSettings {
            hessian: match first.hessian {
                HessianMode::Exact => HessianMode::LimitedMemory,
                HessianMode::LimitedMemory => HessianMode::Exact,
            },
            ..first.clone()
        },
        Change::Barrier => {
            // Every backend's own default is monotone (IPOPT's).
            let now = option_str(&first.options, "mu_strategy").unwrap_or("monotone");
            let other = if now == "adaptive" {
                "monotone"
            } else {
                "adaptive"
            };
            let mut s = first.clone();
            s.options.retain(|(n, _)| n != "mu_strategy");
            s.options
                .push(("mu_strategy".into(), OptionValue::Str(other.into())));
            s
        }
        // Refused before a solve (see `solve`); never a setting of its own.
        Change::Refine { .. } => first.clone(),
        Change::Backend(b) if b == first_backend => first.clone(),
        Change::Backend(b) => NlpSettings {
            hessian: first.hessian,
            ..settings_for(b)
        },
    }
}

/// Solve with `first` and `settings_for(first.name())`, then retry as `run.recovery` says
/// when that fails; the result is the best attempt's, with every attempt in
/// [`RunResult::attempts`]. The model is left at the returned point. `settings_for`
/// gives a backend's settings (the user's plus that backend's defaults).
pub(super) fn solve(
    problem: &mut Problem,
    first: &dyn NlpSolver,
    settings_for: &dyn Fn(&str) -> NlpSettings,
    run: &RunSettings,
    t_start: Instant,
) -> Result<RunResult, DymosError> {
    let guess = current_point(problem);
    let nlp0 = settings_for(first.name());
    if !run.setup_only {
        announce(run, 0, None, Start::Guess, first.name(), &nlp0);
    }
    let d0 = drive::drive_point(problem, first, &nlp0, run, t_start)?;
    let mut attempts = vec![attempt(&d0, None, Start::Guess, first.name(), &nlp0)];
    if run.setup_only
        || d0.result.is_success()
        || !retryable(d0.result.status)
        || run.recovery.plan(first.name()).is_empty()
    {
        return Ok(finish(d0.result, attempts, 0));
    }
    let exact_available = d0.exact_available;
    let mut best = d0;
    let mut best_k = 0;
    let mut last_k = 0;
    let mut outcomes = vec![Outcome {
        change: None,
        success: false,
    }];
    let mut plan = Plan::new(&run.recovery, first.name());
    while let Some(retry) = plan.next(&outcomes) {
        let x0 = match retry.start {
            Start::Guess => guess.clone(),
            Start::Best => Some(best.x.clone()),
        };
        let Some(x0) = x0.filter(|x| x.iter().all(|v| v.is_finite())) else {
            continue;
        };
        // The best point is the guess itself (no attempt moved): nothing new to try.
        if retry.start == Start::Best && guess.as_ref() == Some(&x0) {
            continue;
        }
        if retry.change == Change::Hessian && !exact_available {
            continue;
        }
        if let Change::Refine { .. } = retry.change {
            let why = "a grid refinement is not a retry of the recovery plan: the run refines after a solve the explicit simulation refutes (RunSettings::consistency_passes)";
            attempts.push(refused(&retry, first.name(), &nlp0, why.into()));
            continue;
        }
        let nlp = retry_settings(&retry.change, &nlp0, first.name(), settings_for);
        let solver: Box<dyn NlpSolver> = match &retry.change {
            Change::Backend(b) => match dymos_nlp::solver_by_name(b) {
                Ok(s) => s,
                Err(e) => {
                    attempts.push(refused(&retry, b, &nlp, e.to_string()));
                    continue;
                }
            },
            _ => dymos_nlp::solver_by_name(first.name())?,
        };
        set_point(problem, &x0);
        let index = attempts.len();
        announce(
            run,
            index,
            Some(&retry.change),
            retry.start,
            solver.name(),
            &nlp,
        );
        let d = match drive::drive_point(problem, &*solver, &nlp, run, t_start) {
            Ok(d) => d,
            Err(e) => {
                attempts.push(refused(&retry, solver.name(), &nlp, e.to_string()));
                continue;
            }
        };
        let a = attempt(
            &d,
            Some(retry.change.clone()),
            retry.start,
            solver.name(),
            &nlp,
        );
        last_k = attempts.len();
        attempts.push(a);
        outcomes.push(Outcome {
            change: Some(retry.change),
            success: d.result.is_success(),
        });
        if attempts[last_k].key(d.minimized) < attempts[best_k].key(best.minimized) {
            best = d;
            best_k = last_k;
        }
    }
    if best_k != last_k {
        set_point(problem, &best.x);
    }
    Ok(finish(best.result, attempts, best_k))
}

/// The result of the kept attempt `k`, with the attempts attached.
fn finish(mut r: RunResult, mut attempts: Vec<Attempt>, k: usize) -> RunResult {
    if let Some(a) = attempts.get_mut(k) {
        a.kept = true;
    }
    r.attempts = attempts;
    r
}
