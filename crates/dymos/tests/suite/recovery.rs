//! Recovery from failed solves (issue 14): a failed first attempt is retried with another
//! Hessian, barrier update or backend and the best result kept; a truly infeasible problem
//! stays infeasible with every attempt listed; `Recovery::Off` solves once. Plus the
//! negative-duration warning.

use dymos::grid::GridSpec;
use dymos::run::{Change, Recovery, RunSettings, Start};
use dymos::{
    ControlOptions, Loc, Ode, OptimalControlProblem, Phase, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{HessianMode, NlpSettings, Status};

use crate::common;
use common::brachistochrone::{self, BrachistochroneOde as Brachistochrone};

/// From (0, 10) to (10, 5) in minimum time, duration in `[0.5, 10]`; `duration` fixes the
/// duration instead (an infeasible problem when too short), `theta` is the control's
/// linear guess in degrees, `t_guess` the duration guess.
fn brachistochrone(
    duration: Option<f64>,
    t_guess: f64,
    theta: (f64, f64),
) -> OptimalControlProblem {
    let time = TimeOptions::new().fix_initial(true);
    let time = match duration {
        Some(d) => time.fix_duration(true).duration(d),
        None => time.duration_bounds(0.5, 10.0).duration(t_guess),
    };
    let p = brachistochrone::phase(Brachistochrone, GridSpec::radau(10, 3), time);
    brachistochrone::problem(p, duration.unwrap_or(t_guess), theta)
}

/// The final time of the (only) phase.
fn final_time(r: &dymos::run::RunResult) -> f64 {
    *r.timeseries[0].1.last().unwrap()
}

/// The guess that starts with theta = 170 deg (pointing up and back) and turns to 1 deg
/// over a 0.6 s duration: the default first attempt (pounce, exact Hessian, the adaptive
/// barrier update of the collocation defaults) declares this feasible problem infeasible
/// (it has the solution t_f = 1.8016 s). A guess a new user could write: theta linear
/// from one end of its range to the other, the wrong way round.
fn backward_guess() -> OptimalControlProblem {
    brachistochrone(None, 0.6, (170.0, 1.0))
}

#[test]
fn a_false_infeasibility_of_the_first_attempt_is_rescued() {
    let mut oc = backward_guess();
    let r = dymos::run_problem(&mut oc, &RunSettings::new()).unwrap();
    print_attempts(&r);
    // Without recovery this run ends infeasible (the first attempt is the whole run).
    assert_eq!(r.attempts[0].status, Status::Infeasible);
    assert_eq!(r.attempts[0].change, None);
    assert!(r.is_success(), "{}", r.status);
    assert!(r.attempts.len() >= 2);
    let kept = r.attempts.iter().find(|a| a.kept).unwrap();
    assert!(kept.status.is_success() && kept.change.is_some());
    // Within IPOPT's constr_viol_tol (1e-4).
    assert!(kept.infeasibility < 1e-4, "{}", kept.infeasibility);
    // A solution of the problem: the ends are met and no path beats the brachistochrone.
    let x = r.column("phase0.x").unwrap();
    let y = r.column("phase0.y").unwrap();
    assert!((x[x.len() - 1] - 10.0).abs() < 1e-9 && (y[y.len() - 1] - 5.0).abs() < 1e-9);
    assert!(final_time(&r) >= 1.8016 - 1e-4, "{}", final_time(&r));
    // The monotone barrier update (the first retry) reaches Dymos' answer 1.8016 s from
    // this guess on every backend (SOLVER_NOTES.md).
    assert_eq!(kept.change, Some(Change::Barrier));
    assert!(
        (final_time(&r) - 1.801603).abs() < 1e-6,
        "{}",
        final_time(&r)
    );
    assert!((r.objective - final_time(&r)).abs() < 1e-12);
}

#[test]
fn recovery_off_solves_once_and_keeps_the_failure() {
    let mut oc = backward_guess();
    let r = dymos::run_problem(&mut oc, &RunSettings::new().recovery(Recovery::Off)).unwrap();
    assert_eq!(r.status, Status::Infeasible);
    assert_eq!(r.attempts.len(), 1);
    assert!(r.attempts[0].kept);
}

/// The mechanism on a deterministic failure (not a natural one): an iteration limit of 12
/// is too small for the exact-Hessian first attempt from the standard guess (it needs
/// about 20) and for every pounce retry, but a retry from the best point so far (ripopt,
/// as measured) converges within it, to the known answer t_f = 1.8016 s.
#[test]
fn an_iteration_limit_is_rescued_from_the_best_point_with_the_users_limit_kept() {
    let mut oc = brachistochrone(None, 2.0, (5.0, 100.5));
    let nlp = NlpSettings {
        max_iter: 12,
        ..NlpSettings::default()
    };
    let r = dymos::run_problem(&mut oc, &RunSettings::new().nlp(nlp)).unwrap();
    print_attempts(&r);
    assert_eq!(r.attempts[0].status, Status::IterationLimit);
    assert!(r.is_success(), "{}", r.status);
    let kept = r.attempts.iter().find(|a| a.kept).unwrap();
    assert_eq!(kept.start, Start::Best);
    assert!(
        kept.iterations <= 12,
        "the user's max_iter is kept: {}",
        kept.iterations
    );
    // Dymos' answer 1.8016 s (1.801603 at tight tolerance).
    assert!(
        (final_time(&r) - 1.801603).abs() < 1e-6,
        "{}",
        final_time(&r)
    );
    // The kept attempt's options are the first attempt's (the collocation defaults).
    assert!(r.attempts.iter().all(|a| a.error.is_none()));
}

#[test]
fn a_custom_order_runs_only_its_steps() {
    let mut oc = backward_guess();
    let plan = Recovery::Custom(vec![dymos::run::Retry::new(Change::Barrier, Start::Guess)]);
    let r = dymos::run_problem(&mut oc, &RunSettings::new().recovery(plan)).unwrap();
    assert!(r.attempts.len() <= 2, "{}", r.attempts.len());
    if let Some(a) = r.attempts.get(1) {
        assert_eq!(a.change, Some(Change::Barrier));
        // The first attempt had the collocation default `adaptive`: the retry flips it.
        assert!(a.options.iter().any(
            |(n, v)| n == "mu_strategy" && *v == dymos_nlp::OptionValue::Str("monotone".into())
        ));
        assert_eq!(a.hessian, HessianMode::Exact);
    }
}

/// 10 m of horizontal travel in a fixed 0.5 s: even falling freely the bead covers
/// g t^2 / 2 = 1.23 m of path, so no path exists.
#[test]
fn a_truly_infeasible_problem_stays_infeasible_with_every_attempt_listed() {
    let mut oc = brachistochrone(Some(0.5), 0.5, (5.0, 100.5));
    let r = dymos::run_problem(&mut oc, &RunSettings::new()).unwrap();
    print_attempts(&r);
    assert!(!r.is_success(), "{}", r.status);
    assert!(r.attempts.iter().all(|a| !a.status.is_success()));
    // The first attempt, then the default plan: the other Hessian, the other barrier
    // update and every other backend, each from the guess and (when it moved) the best point.
    let backends = dymos_nlp::available_solvers().len();
    assert!(r.attempts.len() >= 1 + 2 + backends, "{}", r.attempts.len());
    assert_eq!(r.attempts.iter().filter(|a| a.kept).count(), 1);
    let kept = r.attempts.iter().find(|a| a.kept).unwrap();
    assert_eq!(r.status, kept.status);
    assert!(kept.infeasibility > 1e-3, "{}", kept.infeasibility);
    for b in dymos_nlp::available_solvers() {
        assert!(r.attempts.iter().any(|a| a.backend == b), "{b}");
    }
}

fn print_attempts(r: &dymos::run::RunResult) {
    for a in &r.attempts {
        println!(
            "{:40} {:8} {:18} {:4} obj {:.6} inf {:.2e} {}",
            a.describe(),
            a.backend,
            a.status.to_string(),
            a.iterations,
            a.objective,
            a.infeasibility,
            if a.kept { "kept" } else { "" }
        );
    }
}

/// Scratch: the first attempt's outcome from bad guesses (run with --ignored --nocapture).
#[test]
#[ignore]
fn explore_bad_guesses() {
    for t in [0.6, 2.0, 9.0] {
        for th in [(0.02, 0.02), (179.0, 179.0), (90.0, 90.0), (170.0, 1.0)] {
            for h in [HessianMode::Exact, HessianMode::LimitedMemory] {
                let nlp = NlpSettings {
                    hessian: h,
                    ..NlpSettings::default()
                };
                let list = std::env::var("EXPLORE_BACKENDS").unwrap_or("pounce,ripopt".into());
                for b in list.split(',') {
                    let mut oc = brachistochrone(None, t, th);
                    let r = dymos::run_problem(
                        &mut oc,
                        &RunSettings::new()
                            .solver(b)
                            .nlp(nlp.clone())
                            .recovery(Recovery::Off),
                    )
                    .unwrap();
                    println!(
                        "{b} t={t} th={th:?} {h:?}: {} {} it, tf={}",
                        r.status,
                        r.iterations,
                        final_time(&r)
                    );
                }
            }
        }
    }
}

/// `x' = u` with `u` in `[1, 2]`, from `x = 0` to `x = -1` in minimum time: the only
/// solutions run backward in time, and the fastest is `t_f = -1` (u = 1).
#[derive(Clone)]
struct Drift;

impl Ode for Drift {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.depends("xdot", &["u"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("u"));
    }
}

fn drift(time: TimeOptions) -> OptimalControlProblem {
    let mut p = Phase::new("drift", Drift, GridSpec::radau(5, 3));
    p.set_time_options(time.fix_initial(true).duration(1.0));
    p.add_state(
        "x",
        StateOptions::new("xdot").fix_initial(true).fix_final(true),
    );
    p.add_control("u", ControlOptions::new().bounds(1.0, 2.0));
    p.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_time("drift", 0.0, 1.0).unwrap();
    oc.set_linear_guess("drift", "x", &[0.0], &[-1.0]).unwrap();
    oc.set_linear_guess("drift", "u", &[1.5], &[1.5]).unwrap();
    oc
}

#[test]
fn a_negative_duration_without_a_lower_bound_is_warned_about() {
    let mut oc = drift(TimeOptions::new());
    let r = dymos::run_problem(&mut oc, &RunSettings::new()).unwrap();
    assert!(r.is_success(), "{}", r.status);
    assert!((final_time(&r) + 1.0).abs() < 1e-6, "{}", r.objective);
    let w = r.warnings.join("\n");
    for part in ["drift", "negative duration", "duration_bounds"] {
        assert!(w.contains(part), "'{w}' lacks '{part}'");
    }
    // The same answer with bounds that allow it: the user's choice, no warning.
    let mut oc = drift(TimeOptions::new().duration_bounds(-5.0, 5.0));
    let r = dymos::run_problem(&mut oc, &RunSettings::new()).unwrap();
    assert!((final_time(&r) + 1.0).abs() < 1e-6, "{}", r.objective);
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
}

/// Scratch for SOLVER_NOTES.md: the backward guesses per backend and barrier update
/// (`EXPLORE_BACKENDS=pounce,ripopt,ipopt` with `--features dymos-nlp/ipopt`).
#[test]
#[ignore]
fn explore_barrier_per_backend() {
    let list = std::env::var("EXPLORE_BACKENDS").unwrap_or("pounce,ripopt".into());
    for t in [0.6, 2.0, 9.0] {
        for b in list.split(',') {
            for mu in ["monotone", "adaptive"] {
                let nlp = NlpSettings {
                    options: vec![("mu_strategy".into(), dymos_nlp::OptionValue::Str(mu.into()))],
                    ..NlpSettings::default()
                };
                let mut oc = brachistochrone(None, t, (170.0, 1.0));
                let s = RunSettings::new()
                    .solver(b)
                    .nlp(nlp)
                    .recovery(Recovery::Off);
                let r = dymos::run_problem(&mut oc, &s).unwrap();
                let h: Vec<String> = r
                    .history
                    .iter()
                    .take(6)
                    .map(|h| format!("{:.1e}/{:.1e}/{:.0e}", h.inf_pr, h.inf_du, h.mu))
                    .collect();
                let last = r
                    .history
                    .last()
                    .map(|h| format!("inf_pr {:.1e} mu {:.0e}", h.inf_pr, h.mu))
                    .unwrap_or_default();
                println!(
                    "{b} t={t} {mu}: {} {} it tf={:.6} | {} | last {last}",
                    r.status,
                    r.iterations,
                    final_time(&r),
                    h.join(" ")
                );
            }
        }
    }
}
