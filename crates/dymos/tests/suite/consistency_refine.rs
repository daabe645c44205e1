//! Refinement on a consistency miss (issue 14, `RunSettings::consistency_passes`, on by
//! default): a solve that ends optimal but that the explicit simulation refutes is not
//! handed back as optimal. The refuted phase's grid is refined where its error estimate
//! is largest and the problem solved again from the refined solution; a run that stays
//! refuted ends `inconsistent`, keeping the pass with the smallest simulation error.
//!
//! The problem (as in consistency.rs): `x' = x + u`, `x(0) = 1`, `u` in [0, 1], over a
//! fixed 4 s, minimize `x(4)`; the ODE's optimum is `u = 0`, `x(4) = exp(4) =
//! 54.5981500`. Radau with one segment of order 3 collocates 34.333333 (the check
//! refutes it, error 0.590); the refinement raises that segment's order by the error
//! law, ceil(ln(10) / ln(3)) = 3, to 6, where numpy's collocation gives 54.6023138106
//! with a simulation error of 1.70e-4. The expected values come from the module script
//! of consistency.rs with `n` the order (its `run(1.0, 4.0, 1, n)`; the script, with the
//! order as a parameter, is beside this file as consistency_refine.py):
//!
//! ```text
//! n = 3: x(4) = 34.3333333333335, error 0.590237379607736
//! n = 6: x(4) = 54.60231381055522, error 1.6981326923099389e-4
//! ```

use dymos::prelude::*;
use dymos::run::{Change, ConsistencyCheck, Recovery, Start};
use dymos_nlp::Status;

/// `xdot = x + u`.
#[derive(Clone)]
struct Growth;

impl Ode for Growth {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1);
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.depends("xdot", &["x", "u"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("x") + i.scalar("u"));
    }
}

/// The problem on one Radau segment of order 3.
fn problem() -> OptimalControlProblem {
    let mut p = Phase::new("grow", Growth, GridSpec::new(Transcription::Radau, 1, 3));
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(4.0),
    );
    p.add_state("x", StateOptions::new("xdot").fix_initial(true));
    p.add_control("u", ControlOptions::new().bounds(0.0, 1.0));
    p.add_objective("x", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).expect("set up");
    oc.set_time("grow", 0.0, 4.0).expect("time");
    oc.set_linear_guess("grow", "x", &[1.0], &[50.0])
        .expect("x guess");
    oc.set_linear_guess("grow", "u", &[0.5], &[0.5])
        .expect("u guess");
    oc
}

/// The segment orders of the problem's one phase.
fn orders(oc: &OptimalControlProblem) -> Vec<usize> {
    dymos::refine::Segments::of(&oc.grids()[0].1).orders
}

/// numpy's collocation on one segment of order 6 (the module's note).
const ORDER_6: f64 = 54.60231381055522;

#[test]
fn a_refuted_coarse_grid_is_refined_until_the_simulation_confirms_it() {
    let mut oc = problem();
    let r = dymos::run_problem(&mut oc, &RunSettings::new().recovery(Recovery::Off)).expect("run");
    assert_eq!(r.status, Status::Optimal, "{}", r.message);
    assert!(r.is_verified_success(), "{:?}", r.consistency);
    // The refined grid's optimum (numpy), within 1.7e-4 of the ODE's exp(4).
    assert!((r.objective - ORDER_6).abs() < 1e-6, "{}", r.objective);
    assert!((r.objective - 4.0_f64.exp()).abs() / 4.0_f64.exp() < 1.7e-4);
    assert_eq!(orders(&oc), [6]);
    // The attempts: the refuted solve, then the refinement, kept.
    assert_eq!(r.attempts.len(), 2, "{:?}", r.attempts);
    assert_eq!(r.attempts[0].change, None);
    assert!((r.attempts[0].objective - 34.3333333333).abs() < 1e-6);
    assert!(!r.attempts[0].kept && r.attempts[1].kept);
    assert_eq!(r.attempts[1].start, Start::Best);
    match &r.attempts[1].change {
        Some(Change::Refine { phases, nodes }) => {
            assert_eq!(phases, &["grow".to_string()]);
            assert_eq!(*nodes, 7);
        }
        other => panic!("{other:?}"),
    }
    assert!(r.attempts[1].describe().contains("grid of 'grow' refined"));
    // The kept check is the refined grid's: numpy's 1.70e-4 (the check integrates at
    // rtol 1e-6).
    let e = r.consistency.as_ref().unwrap().worst().unwrap().error;
    assert!((e - 1.6981326923e-4).abs() < 3e-6, "{e}");
    assert!(
        !r.warnings.iter().any(|w| w.contains("explicit simulation")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn with_no_passes_the_refuted_solve_is_inconsistent_not_optimal() {
    let mut oc = problem();
    let settings = RunSettings::new()
        .recovery(Recovery::Off)
        .consistency_passes(0);
    let r = dymos::run_problem(&mut oc, &settings).expect("run");
    assert_eq!(r.status, Status::Inconsistent);
    assert!(!r.is_success());
    // The solver's own word is kept in the attempt.
    assert_eq!(r.attempts.len(), 1);
    assert_eq!(r.attempts[0].status, Status::Optimal);
    assert!(
        (r.objective - 34.3333333333).abs() < 1e-6,
        "{}",
        r.objective
    );
    assert_eq!(orders(&oc), [3]);
}

#[test]
fn a_run_that_stays_refuted_is_inconsistent_and_keeps_the_best_pass() {
    // At a tolerance below what one pass reaches (1.7e-4), one pass is not enough.
    let mut oc = problem();
    let settings = RunSettings::new()
        .recovery(Recovery::Off)
        .consistency_passes(1)
        .consistency_check(Some(ConsistencyCheck::new().tol(1e-5)));
    let r = dymos::run_problem(&mut oc, &settings).expect("run");
    assert_eq!(r.status, Status::Inconsistent);
    // The smaller simulation error is the refined pass: its point and grid are kept.
    assert!((r.objective - ORDER_6).abs() < 1e-6, "{}", r.objective);
    assert_eq!(orders(&oc), [6]);
    assert_eq!(r.attempts.len(), 2);
    assert!(r.attempts[1].kept);
    assert!(
        r.warnings.iter().any(|w| w.contains("explicit simulation")),
        "{:?}",
        r.warnings
    );
}

#[test]
fn a_refinement_in_a_custom_recovery_plan_is_refused_not_ignored() {
    use dymos::run::Retry;
    let plan = Recovery::Custom(vec![Retry::new(
        Change::Refine {
            phases: vec!["grow".into()],
            nodes: 7,
        },
        Start::Guess,
    )]);
    let mut oc = problem();
    // One iteration: the first attempt fails, so the plan runs.
    let nlp = dymos_nlp::NlpSettings {
        max_iter: 1,
        ..Default::default()
    };
    let r = dymos::run_problem(&mut oc, &RunSettings::new().nlp(nlp).recovery(plan)).expect("run");
    assert_eq!(r.attempts.len(), 2, "{:?}", r.attempts);
    let why = r.attempts[1].error.as_deref().expect("refused");
    assert!(why.contains("not a retry of the recovery plan"), "{why}");
}

/// Attempts as (index, description) pairs.
type Labels = Vec<(usize, String)>;

/// What the observer of attempts (a recorder) is told when each solve starts, and the
/// attempts of the run.
fn announced_and_listed(settings: RunSettings) -> (Labels, Labels) {
    use dymos::run::{AttemptCallback, AttemptStart};
    use std::sync::{Arc, Mutex};
    let seen = Arc::new(Mutex::new(Vec::new()));
    let log = seen.clone();
    let settings = settings.on_attempt(AttemptCallback::new(move |a: &AttemptStart| {
        log.lock().unwrap().push((a.index, a.description.clone()));
    }));
    let r = dymos::run_problem(&mut problem(), &settings).expect("run");
    let listed = r
        .attempts
        .iter()
        .enumerate()
        .map(|(k, a)| (k, a.describe()))
        .collect();
    let seen = seen.lock().unwrap().clone();
    (seen, listed)
}

/// A recorder labels a refinement pass's first solve as the run's attempts list it (the
/// grid refined, from the refined solution), at its index in the run, not as the run's
/// "first attempt" at index 0.
#[test]
fn the_observer_sees_the_refinement_pass_as_the_attempts_list_it() {
    let (seen, listed) = announced_and_listed(RunSettings::new().recovery(Recovery::Off));
    assert_eq!(seen.len(), 2, "{seen:?}");
    assert_eq!(seen, listed);
    assert_eq!(seen[0].1, "first attempt");
    assert_eq!(
        seen[1].1,
        "grid of 'grow' refined (7 nodes) from the refined solution"
    );
}

/// The same under a multi-start (whose starts are all refuted on this grid, so the kept
/// one is refined): every solve is announced at its index with its listed description.
#[test]
fn under_a_multi_start_the_observer_sees_every_solve_as_listed() {
    use dymos::run::MultiStart;
    let settings = RunSettings::new()
        .recovery(Recovery::Off)
        .multi_start(MultiStart::new(2).seed(5));
    let (seen, listed) = announced_and_listed(settings);
    assert_eq!(seen, listed);
    assert!(
        seen.last()
            .is_some_and(|(_, d)| d.contains("grid of 'grow' refined")),
        "{seen:?}"
    );
}
