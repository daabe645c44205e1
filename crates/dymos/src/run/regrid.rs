//! Refinement on a consistency miss (issue 14): when a solve ends optimal but the explicit
//! simulation refutes it ([`check_consistency`]), the grid of the refuted phases is
//! refined and the problem re-solved from the refined interpolation of the solution, up to
//! [`RunSettings::consistency_passes`] times. A refuted "optimum" is the grid's, not the
//! ODE's (the orbit raise's deltav below the Hohmann bound, SOLVER_NOTES.md finding 9):
//! the remedy Dymos users apply by hand is a finer grid, and this does it.
//!
//! Each pass refines only the phases the check refutes, where their collocation error
//! estimate ([`estimate_errors`]) is largest: every segment whose error is within a decade
//! of the phase's worst gets the `ph` treatment of [`refine_segments`] against a tenth of
//! that worst error (its order raised by the error law, or split into segments of the
//! minimum order past the maximum order). This needs no tolerance of its own, is
//! independent of the problem's scale, and always changes the grid where the error is
//! largest; a phase whose estimate is zero or not finite has every segment's order raised.
//! The other phases keep their grids. The passes stop at the first solve the check
//! confirms, at a solve that fails, or when the grid can no longer grow (the segment limit
//! of [`RefineOptions::default`]); the kept pass is the confirmed one, otherwise the one
//! with the smallest simulation error, and the run's status then says the check refuted
//! it ([`Status::Inconsistent`](dymos_nlp::Status::Inconsistent)), unless the refined
//! grids did not shrink the simulation error (the kept pass's error not below half the
//! first's): then the miss is the simulation's own, not the grid's (an ODE unstable
//! forward in time, such as a race car's lateral offset, drifts from any trajectory), the
//! check is inconclusive and the solver's status stands, with a warning.
//!
//! Every solve of every pass is listed in [`RunResult::attempts`], the first of each pass
//! as [`Change::Refine`] from [`Start::Best`] (the refined interpolation of the previous
//! pass's solution).

use super::consistency::{ConsistencyCheck, OdeConsistency, check_consistency};
use super::observe::{AttemptCallback, AttemptStart};
use super::recover::{Change, Start, describe};
use super::result::RunResult;
use super::settings::RunSettings;
use super::verdict::Verdict;
use crate::error::DymosError;
use crate::grid::GridSpec;
use crate::problem::OptimalControlProblem;
use crate::refine::{RefineMethod, RefineOptions, Segments, estimate_errors, refine_segments};
use dymos_nlp::{HessianMode, NlpSettings, NlpSolver};
use std::time::Instant;

/// What the check and its refinement passes end with.
pub(super) struct Checked {
    /// The kept pass's result, with every attempt of every pass.
    pub result: RunResult,
    /// The kept pass's check.
    pub consistency: OdeConsistency,
    /// Why a refuted solution could not be refined further, when it could not.
    pub note: Option<String>,
    /// The refined grids did not shrink the simulation error (the kept pass's largest
    /// error is not below half the first pass's): the miss is not the grid's
    /// discretization error but the simulation's own (an ODE unstable forward in time
    /// drifts from any trajectory), so the check can neither confirm nor refute.
    pub inconclusive: bool,
}

/// Check `first` (the solve of `oc`, a success), and when the check refutes it, refine and
/// re-solve as the module says; `oc` ends as the kept pass's problem. `checked` is the
/// check of `first` with `check` when the caller already made it (a multi-start checks
/// every start it ranks): `first` is then not simulated again.
#[allow(clippy::too_many_arguments)]
pub(super) fn check_and_refine(
    oc: &mut OptimalControlProblem,
    solver: &dyn NlpSolver,
    settings_for: &dyn Fn(&str) -> NlpSettings,
    run: &RunSettings,
    check: &ConsistencyCheck,
    first: RunResult,
    checked: Option<OdeConsistency>,
    t_start: Instant,
) -> Result<Checked, DymosError> {
    let c = match checked {
        Some(c) => c,
        None => check_consistency(oc, check).0,
    };
    // A user's own refinement already chose the grid.
    if c.passed() || run.consistency_passes == 0 || run.refine.is_some() {
        return Ok(Checked {
            result: first,
            consistency: c,
            note: None,
            inconclusive: false,
        });
    }
    let mut attempts = first.attempts.clone();
    // Each pass: its result (attempts attached later), its check, and the index of its
    // kept attempt in `attempts`.
    let kept0 = first.attempts.iter().position(|a| a.kept).unwrap_or(0);
    // The passes refine the kept start's solution: under a multi-start, their attempts
    // belong to that start.
    let start_of_first = first.attempts.get(kept0).map_or(0, |a| a.multi_start);
    let mut passes: Vec<(RunResult, OdeConsistency, usize)> = vec![(first, c, kept0)];
    let mut problems: Vec<OptimalControlProblem> = Vec::new();
    let mut note = None;
    for _ in 0..run.consistency_passes {
        let last: &OptimalControlProblem = problems.last().unwrap_or(oc);
        let refuted = refuted_phases(last, &passes[passes.len() - 1].1);
        let grids = match next_grids(last, &refuted) {
            Ok(Some(g)) => g,
            Ok(None) => {
                note = Some("the refuted phases' grids cannot grow further (segment limit)".into());
                break;
            }
            Err(e) => {
                note = Some(format!("the grid could not be refined: {e}"));
                break;
            }
        };
        let mut next = match last.regrid(&grids) {
            Ok(p) => p,
            Err(e) => {
                note = Some(format!("the grid could not be refined: {e}"));
                break;
            }
        };
        let nodes = next
            .grids()
            .iter()
            .filter_map(|(_, g)| g.build().ok())
            .map(|g| g.num_nodes())
            .sum();
        let change = Change::Refine {
            phases: refuted.clone(),
            nodes,
        };
        let offset = attempts.len();
        let run_pass = settings_for_pass(run, offset, &change, start_of_first);
        let r =
            super::recover::solve(next.problem_mut(), solver, settings_for, &run_pass, t_start)?;
        for (k, a) in r.attempts.iter().enumerate() {
            let mut a = a.clone();
            if k == 0 {
                a.change = Some(change.clone());
                a.start = Start::Best;
            }
            a.multi_start = start_of_first;
            a.kept = false;
            attempts.push(a);
        }
        if !r.is_success() {
            note = Some(format!(
                "the solve on the refined grid ended {}",
                r.status.as_str()
            ));
            break;
        }
        let kept = offset + r.attempts.iter().position(|a| a.kept).unwrap_or(0);
        let (c, _) = check_consistency(&next, check);
        let passed = c.passed();
        passes.push((r, c, kept));
        problems.push(next);
        if passed {
            break;
        }
    }
    // The confirmed pass, otherwise the smallest simulation error (the first on ties).
    let best = (0..passes.len())
        .min_by(|&a, &b| rank(&passes[a].1).total_cmp(&rank(&passes[b].1)))
        .unwrap_or(0);
    if best > 0 {
        *oc = problems.swap_remove(best - 1);
    }
    // Refinement that does not shrink the error is evidence against the grid as the cause.
    let shrank = rank(&passes[best].1) < 0.5 * rank(&passes[0].1);
    let inconclusive = passes.len() > 1 && !passes[best].1.passed() && !shrank;
    let (mut result, consistency, kept) = passes.swap_remove(best);
    for (k, a) in attempts.iter_mut().enumerate() {
        a.kept = k == kept;
    }
    result.attempts = attempts;
    result.time.total = t_start.elapsed().as_secs_f64();
    Ok(Checked {
        result,
        consistency,
        note,
        inconclusive,
    })
}

/// The run's settings for a refinement pass whose attempts are numbered from `offset` in
/// the run and belong to multi-start `start` (0 without one): the observer of attempts
/// (a recorder) sees the pass's first solve as what [`RunResult::attempts`] lists it as,
/// `change` from [`Start::Best`], not as the run's first attempt.
fn settings_for_pass(
    run: &RunSettings,
    offset: usize,
    change: &Change,
    start: usize,
) -> RunSettings {
    let mut s = run.clone();
    if let Some(cb) = run.on_attempt.clone() {
        let change = change.clone();
        s.on_attempt = Some(AttemptCallback::new(move |a: &AttemptStart| {
            let mut a = a.clone();
            if a.index == 0 {
                a.change = Some(change.clone());
                a.start = Start::Best;
                // The refinement's words need neither the Hessian nor the options.
                a.description = describe(&a.change, a.start, HessianMode::Exact, &[]);
            }
            if start > 0 {
                a.description = format!("start {start}: {}", a.description);
            }
            a.index += offset;
            cb.call(&a)
        }));
    }
    s
}

/// A pass's rank: 0 when confirmed, else its largest simulation error (infinite when the
/// simulation stopped early).
fn rank(c: &OdeConsistency) -> f64 {
    if c.passed() {
        return 0.0;
    }
    if !c.failed.is_empty() {
        return f64::INFINITY;
    }
    c.worst().map_or(f64::INFINITY, |w| w.error)
}

/// The phases of `oc` the check `c` refutes, in trajectory order.
fn refuted_phases(oc: &OptimalControlProblem, c: &OdeConsistency) -> Vec<String> {
    let names = oc.phase_names();
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    c.by_phase(&names)
        .into_iter()
        .filter(|p| p.verdict == Verdict::Refuted)
        .map(|p| p.phase)
        .collect()
}

/// Every phase's next grid (the refuted ones refined as the module says, the others
/// kept); `None` when no refuted phase can grow.
fn next_grids(
    oc: &OptimalControlProblem,
    refuted: &[String],
) -> Result<Option<Vec<GridSpec>>, DymosError> {
    let grids = oc.grids();
    for (phase, g) in &grids {
        if refuted.contains(phase)
            && let Some(r) = g.transcription.refine_refusal()
        {
            return Err(r.error(phase, g.transcription.name()));
        }
    }
    let errors = estimate_errors(oc)?;
    let limits = RefineOptions::default();
    let mut changed = false;
    let mut out = Vec::with_capacity(grids.len());
    for (phase, g) in &grids {
        let e = errors.iter().find(|e| &e.phase == phase);
        let (Some(e), true) = (e, refuted.contains(phase)) else {
            out.push(g.clone());
            continue;
        };
        let worst = e.max();
        let (errs, tol) = if worst.is_finite() && worst > 0.0 {
            (e.segments.clone(), worst / 10.0)
        } else {
            (vec![1.0; e.segments.len()], 0.1)
        };
        let opts = RefineOptions {
            tol,
            method: RefineMethod::Ph,
            ..limits.clone()
        };
        let new = refine_segments(g.transcription, &Segments::of(g), &errs, &opts).to_spec(g);
        if new.num_segments > limits.max_segments || new == *g {
            out.push(g.clone());
            continue;
        }
        changed = true;
        out.push(new);
    }
    Ok(changed.then_some(out))
}
