//! Multi-start: a global strategy for problems with several local optima (issue 14).
//!
//! Recovery ([`Recovery`](super::Recovery)) reacts to a failed solve. A solve that ends
//! `optimal` at a worse local optimum is no failure, so nothing reacts to it: the energy
//! climb ends at one of a dozen genuine KKT points (281.10 s, 281.46 s, 282.19 s, ...)
//! depending on the guess, every one reported optimal (crates/dymos-nlp/SOLVER_NOTES.md,
//! finding 6). The only general remedy is to look elsewhere: [`MultiStart`] solves the
//! user's guess and `starts` more, each the user's guess with its free parts redrawn by a
//! documented, seeded rule within the problem's bounds (the durations, the free state end
//! values, the controls, the parameters; see [`draw`](self::draw)'s rule), and keeps the
//! best.
//!
//! - Every start is solved as a run without multi-start would be: the run's settings,
//!   recovery included.
//! - **The best** is the lowest objective (in the sense the problem optimizes) among the
//!   *verified* successes: optimal or acceptable, and passing the consistency check
//!   against an explicit simulation ([`RunSettings::consistency_check`], on by default),
//!   so that a start that exploits the grid's discretization error is never preferred.
//!   Without a verified success, an unverified success; without any success, the best
//!   failure (lowest infeasibility, then objective). A tie keeps the earlier start, so
//!   the user's guess wins a tie.
//! - **Every attempt** of every start is in [`RunResult::attempts`] in order, with
//!   [`Attempt::multi_start`](super::Attempt::multi_start) saying which start it belongs
//!   to (0: the user's guess) and only the kept one marked kept.
//! - **Deterministic**: the starts run one after the other, on the problem the run was
//!   given, so the result does not depend on the number of threads (a batch that solves
//!   cases on rayon's threads keeps one solve per thread; no nested parallelism).
//! - A drawn start that cannot be solved at all (the model fails to evaluate at its
//!   guess: an error the plain run would return) is recorded as a failed attempt
//!   (`evaluation_error`, with the error) and passed over; an error at the user's own
//!   guess is the run's error, as without multi-start.
//! - `starts = 0` (the default) is exactly the solve without multi-start.
//!
//! It costs about `starts + 1` solves. Measured on the convergence benchmark
//! (BENCHMARKS.md, "Convergence from random guesses"); it is off by default.

mod draw;

use super::consistency::{OdeConsistency, check_consistency};
use super::observe::{AttemptCallback, AttemptStart};
use super::recover;
use super::result::RunResult;
use super::settings::RunSettings;
use crate::error::DymosError;
use crate::problem::OptimalControlProblem;
use dymos_nlp::{NlpSettings, NlpSolver};
use std::time::Instant;

/// How many extra starts a run makes, and the seed of their draws (see the
/// [module docs](self)). The default, `starts = 0`, solves the user's guess alone.
///
/// ```
/// use dymos::run::{MultiStart, RunSettings};
/// let s = RunSettings::new().multi_start(MultiStart::new(4).seed(7));
/// assert_eq!((s.multi_start.starts, s.multi_start.seed), (4, 7));
/// assert_eq!(RunSettings::new().multi_start, MultiStart::off());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct MultiStart {
    /// Extra starts after the user's guess (0: none).
    pub starts: usize,
    /// The seed of the draws: the same seed gives the same starts on every machine.
    pub seed: u64,
}

impl MultiStart {
    /// `starts` extra starts, seed 0.
    pub fn new(starts: usize) -> Self {
        MultiStart { starts, seed: 0 }
    }
    /// No extra start (the default).
    pub fn off() -> Self {
        Self::default()
    }
    /// Draw the starts from this seed.
    pub fn seed(mut self, seed: u64) -> Self {
        self.seed = seed;
        self
    }
}

/// Every value of the model (each output, the design variables and the implicit states
/// of its Newton solves included), unscaled: a guess or a solution to come back to. The
/// implicit states matter: a Newton solve started from another start's solution need not
/// converge at this one's point, and a start must not depend on the starts before it.
struct Snapshot(Vec<(String, Vec<f64>)>);

impl Snapshot {
    fn take(oc: &OptimalControlProblem) -> Result<Self, DymosError> {
        let p = oc.problem();
        let mut v = Vec::new();
        for name in p.output_names() {
            let val = p.get_val(&name)?;
            v.push((name, val));
        }
        Ok(Snapshot(v))
    }
    fn restore(&self, oc: &mut OptimalControlProblem) -> Result<(), DymosError> {
        for (path, v) in &self.0 {
            oc.problem_mut().set_val(path, v)?;
        }
        Ok(())
    }
}

/// How a start ranks (lower is better): verified success, then unverified success, then
/// failure; then infeasibility (failures only) and the objective as minimized.
fn rank(r: &RunResult, verified: bool, sign: f64) -> (u8, f64, f64) {
    let class = match (r.is_success(), verified) {
        (true, true) => 0,
        (true, false) => 1,
        (false, _) => 2,
    };
    let kept = r.attempts.iter().find(|a| a.kept);
    let inf = match kept.map(|a| a.infeasibility) {
        _ if class < 2 => 0.0,
        Some(v) if !v.is_nan() => v,
        _ => f64::INFINITY,
    };
    let obj = match sign * r.objective {
        v if v.is_nan() => f64::INFINITY,
        v => v,
    };
    (class, inf, obj)
}

/// The run's settings for start `k` whose attempts are numbered from `offset`: the
/// observer of attempts sees them in the run's numbering, described with their start.
fn settings_for_start(run: &RunSettings, k: usize, offset: usize) -> RunSettings {
    let mut s = run.clone();
    if let Some(cb) = run.on_attempt.clone() {
        s.on_attempt = Some(AttemptCallback::new(move |a: &AttemptStart| {
            cb.call(&AttemptStart {
                index: a.index + offset,
                description: match k {
                    0 => a.description.clone(),
                    k => format!("start {k}: {}", a.description),
                },
                ..a.clone()
            })
        }));
    }
    s
}

/// One solved start: its rank, number, the index of its kept attempt in the run's
/// attempts, its result, its point and its consistency check (when it was checked: a
/// success with the check on).
struct Start {
    rank: (u8, f64, f64),
    k: usize,
    kept: usize,
    result: RunResult,
    point: Snapshot,
    check: Option<OdeConsistency>,
}

/// Solve start `k` from the problem's current guess, appending its attempts (numbered in
/// the run, marked with their start, none kept yet) to `attempts`.
#[allow(clippy::too_many_arguments)]
fn solve_start(
    oc: &mut OptimalControlProblem,
    solver: &dyn NlpSolver,
    settings_for: &dyn Fn(&str) -> NlpSettings,
    run: &RunSettings,
    t_start: Instant,
    k: usize,
    sign: f64,
    attempts: &mut Vec<super::Attempt>,
) -> Result<Start, DymosError> {
    let offset = attempts.len();
    let run_k = settings_for_start(run, k, offset);
    let r = recover::solve(oc.problem_mut(), solver, settings_for, &run_k, t_start)?;
    let point = Snapshot::take(oc)?;
    let check = match (r.is_success(), &run.consistency_check) {
        (true, Some(opts)) => Some(check_consistency(oc, opts).0),
        _ => None,
    };
    let verified = check.as_ref().is_none_or(OdeConsistency::passed);
    let kept = offset + r.attempts.iter().position(|a| a.kept).unwrap_or(0);
    for a in &r.attempts {
        let mut a = a.clone();
        a.multi_start = k;
        a.kept = false;
        attempts.push(a);
    }
    Ok(Start {
        rank: rank(&r, verified, sign),
        k,
        kept,
        result: r,
        point,
        check,
    })
}

/// The record of drawn start `k` whose solve could not run (`e`).
fn failed_start(
    solver: &dyn NlpSolver,
    settings_for: &dyn Fn(&str) -> NlpSettings,
    k: usize,
    e: DymosError,
) -> super::Attempt {
    let nlp = settings_for(solver.name());
    super::Attempt {
        change: None,
        start: super::Start::Guess,
        backend: solver.name().to_string(),
        hessian: nlp.hessian,
        options: nlp.options,
        status: dymos_nlp::Status::EvaluationError,
        iterations: 0,
        objective: f64::NAN,
        infeasibility: f64::NAN,
        time_s: 0.0,
        error: Some(e.to_string()),
        kept: false,
        multi_start: k,
    }
}

/// Solve `oc` from the user's guess and, when `run.multi_start` asks for it, from the
/// extra starts, keeping the best (see the [module docs](self)); the model is left at the
/// kept point. Without extra starts this is the plain solve with recovery.
///
/// Also returns the kept start's consistency check when one was made (a multi-start
/// checks every successful start to rank it): the run's own check of the kept result
/// ([`regrid::check_and_refine`](super::regrid::check_and_refine)) takes it instead of
/// simulating the same point again.
pub(super) fn solve(
    oc: &mut OptimalControlProblem,
    solver: &dyn NlpSolver,
    settings_for: &dyn Fn(&str) -> NlpSettings,
    run: &RunSettings,
    t_start: Instant,
) -> Result<(RunResult, Option<OdeConsistency>), DymosError> {
    let ms = run.multi_start;
    if ms.starts == 0 || run.setup_only {
        let r = recover::solve(oc.problem_mut(), solver, settings_for, run, t_start)?;
        return Ok((r, None));
    }
    let guess = Snapshot::take(oc)?;
    let sign = match oc.problem().objective() {
        Some((_, o)) if o.scaling.scaler < 0.0 => -1.0,
        _ => 1.0,
    };
    let mut attempts = Vec::new();
    let mut best = solve_start(
        oc,
        solver,
        settings_for,
        run,
        t_start,
        0,
        sign,
        &mut attempts,
    )?;
    for k in 1..=ms.starts {
        guess.restore(oc)?;
        draw::perturb(oc, &mut draw::Rng::for_start(ms.seed, k))?;
        match solve_start(
            oc,
            solver,
            settings_for,
            run,
            t_start,
            k,
            sign,
            &mut attempts,
        ) {
            Ok(s) if s.rank < best.rank => best = s,
            Ok(_) => {}
            // A drawn start the model cannot evaluate (its guess is outside where the ODE
            // is defined) is a failed start, not a failed run: recorded, and passed over.
            Err(e) => attempts.push(failed_start(solver, settings_for, k, e)),
        }
    }
    let Start {
        k,
        kept,
        result: mut r,
        point: at,
        check,
        ..
    } = best;
    if k != ms.starts {
        // Put the model back at the kept start's point (and evaluate it there).
        at.restore(oc)?;
        oc.problem_mut().run_model()?;
    }
    if let Some(a) = attempts.get_mut(kept) {
        a.kept = true;
    }
    r.attempts = attempts;
    r.time.total = t_start.elapsed().as_secs_f64();
    Ok((r, check))
}
