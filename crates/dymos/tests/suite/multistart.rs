//! Multi-start (issue 14, `RunSettings::multi_start`): on a problem with two local optima
//! the extra starts find the better one that the user's guess misses; with no extra start
//! the run is exactly the plain solve.
//!
//! The problem: `x' = u`, `x(0) = 0`, `x(T) = 1`, `c' = u^2`, `c(0) = 0`, the duration `T`
//! free in [0.5, 5], minimize `J = c(T) + 2 (T - 1)^2 (T - 3)^2`. For a given `T` the
//! cheapest control is the constant `u = 1/T` (Cauchy-Schwarz), so `c(T) = 1/T` and
//! `J(T) = 1/T + 2 (T - 1)^2 (T - 3)^2`, whose derivative `-1/T^2 + 8 (T - 1)(T - 2)(T - 3)`
//! has three roots in [0.5, 5]: a local minimum near 1.06, a local maximum near 1.97 and
//! the global minimum near 3.01. Radau collocation keeps this exact (its quadrature gives
//! `x(T) = sum w_k u_k` and `c(T) = sum w_k u_k^2`, with a constant `u` optimal), so the
//! NLP's two optima are those of `J(T)`. The expected values are computed here by
//! bisection on the derivative (independently of the solver), and agree with scipy:
//!
//! ```python
//! from scipy.optimize import brentq
//! J = lambda T: 1/T + 2*(T-1)**2*(T-3)**2
//! dJ = lambda T: -1/T**2 + 8*(T-1)*(T-2)*(T-3)
//! for a, b in [(1, 1.5), (3, 3.1)]:
//!     r = brentq(dJ, a, b, xtol=1e-15); print(r, J(r))
//! # 1.0609870401941817 0.970486911239095
//! # 3.0068424847469055 0.3329519114267173
//! ```
//!
//! From the guess `T = 1` the solve ends at the local optimum 0.9705; the duration draws of
//! the extra starts (log-uniform within [0.5, 5]) reach the other basin (`T > 1.97`).

use dymos::DymosError;
use dymos::prelude::*;
use dymos::refine::RefineOptions;
use dymos::run::{MultiStart, RunResult, RunSettings};

/// `u^2`, the rate of the cost state.
#[derive(Clone)]
struct Effort;

impl Ode for Effort {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("u_sq", 1);
        s.depends("u_sq", &["u"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let u = i.scalar("u");
        o.set("u_sq", u * u);
    }
}

/// The problem, guessed at `T = 1` with a constant control.
fn problem() -> OptimalControlProblem {
    let mut p = Phase::new("p", Effort, GridSpec::new(Transcription::Radau, 5, 3));
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 5.0),
    );
    p.add_state(
        "x",
        StateOptions::new("u").fix_initial(true).fix_final(true),
    );
    p.add_state("c", StateOptions::new("u_sq").fix_initial(true));
    p.add_control("u", ControlOptions::new().bounds(-10.0, 10.0));
    p.add_objective("J = c + 2 * (time - 1)**2 * (time - 3)**2", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).expect("set up");
    oc.set_time("p", 0.0, 1.0).unwrap();
    oc.set_linear_guess("p", "x", &[0.0], &[1.0]).unwrap();
    oc.set_linear_guess("p", "c", &[0.0], &[1.0]).unwrap();
    oc.set_linear_guess("p", "u", &[1.0], &[1.0]).unwrap();
    oc
}

/// `J(T)` and the root of its derivative in `[a, b]` by bisection.
fn optimum(mut a: f64, mut b: f64) -> (f64, f64) {
    let dj = |t: f64| -1.0 / (t * t) + 8.0 * (t - 1.0) * (t - 2.0) * (t - 3.0);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if dj(a) * dj(m) <= 0.0 {
            b = m;
        } else {
            a = m;
        }
    }
    let t = 0.5 * (a + b);
    (t, 1.0 / t + 2.0 * (t - 1.0).powi(2) * (t - 3.0).powi(2))
}

fn final_time(r: &RunResult) -> f64 {
    *r.column("p.time").unwrap().last().unwrap()
}

#[test]
fn multi_start_finds_the_better_of_two_local_optima() {
    let (t_local, j_local) = optimum(1.0, 1.5);
    let (t_best, j_best) = optimum(3.0, 3.1);
    assert!((j_local - 0.970486911239095).abs() < 1e-12);
    assert!((j_best - 0.3329519114267173).abs() < 1e-12);

    // The user's guess alone: the local optimum.
    let mut oc = problem();
    let single = dymos::run_problem(&mut oc, &RunSettings::new()).unwrap();
    assert!(single.is_verified_success(), "{}", single.status);
    assert!(
        (single.objective - j_local).abs() < 1e-6,
        "{}",
        single.objective
    );
    assert!((final_time(&single) - t_local).abs() < 1e-5);

    // Four extra starts with the default seed 0: their durations are drawn at 1.033, 1.937,
    // 0.888 and 2.787 (the draw's first number, log-uniform in [0.5, 5]), so one start lies
    // in the better basin; the run keeps the global optimum (the timeseries are read from the model, so
    // it was left at the kept start's point).
    let mut oc = problem();
    let s = RunSettings::new().multi_start(MultiStart::new(4));
    let r = dymos::run_problem(&mut oc, &s).unwrap();
    let seen: Vec<(usize, String, f64)> = r
        .attempts
        .iter()
        .map(|a| (a.multi_start, a.status.to_string(), a.objective))
        .collect();
    assert!(r.is_verified_success(), "{} {seen:?}", r.status);
    assert!(
        (r.objective - j_best).abs() < 1e-6,
        "{} {seen:?}",
        r.objective
    );
    assert!((final_time(&r) - t_best).abs() < 1e-5, "{}", final_time(&r));

    // Every start's attempts are recorded, numbered by start, one kept.
    let starts: Vec<usize> = r.attempts.iter().map(|a| a.multi_start).collect();
    assert_eq!(starts.first(), Some(&0));
    assert_eq!(starts.last(), Some(&4));
    assert!(starts.windows(2).all(|w| w[0] <= w[1]), "{starts:?}");
    assert_eq!(r.attempts.iter().filter(|a| a.kept).count(), 1);
    let kept = r.attempts.iter().find(|a| a.kept).unwrap();
    assert!(kept.multi_start > 0);
    assert!((kept.objective - j_best).abs() < 1e-6);
    assert!(r.attempts[0].describe() == "first attempt");
    assert!(
        kept.describe()
            .starts_with(&format!("start {}:", kept.multi_start))
    );

    // The same seed gives the same run.
    let mut oc = problem();
    let again = dymos::run_problem(&mut oc, &s).unwrap();
    assert_eq!(again.objective.to_bits(), r.objective.to_bits());
    assert_eq!(again.attempts, {
        let mut a = r.attempts.clone();
        for (x, y) in a.iter_mut().zip(&again.attempts) {
            x.time_s = y.time_s;
        }
        a
    });
}

#[test]
fn no_extra_start_is_exactly_the_plain_solve() {
    let mut a = problem();
    let plain = dymos::run_problem(&mut a, &RunSettings::new()).unwrap();
    let mut b = problem();
    let zero = RunSettings::new().multi_start(MultiStart::new(0).seed(99));
    let r = dymos::run_problem(&mut b, &zero).unwrap();
    assert_eq!(RunSettings::new().multi_start, MultiStart::off());
    assert_eq!(r.objective.to_bits(), plain.objective.to_bits());
    assert_eq!(r.iterations, plain.iterations);
    assert_eq!(r.status, plain.status);
    assert_eq!(r.attempts.len(), plain.attempts.len());
    assert!(r.attempts.iter().all(|a| a.multi_start == 0));
    assert_eq!(r.timeseries, plain.timeseries);
}

#[test]
fn multi_start_with_refinement_is_refused() {
    let mut oc = problem();
    let s = RunSettings::new()
        .multi_start(MultiStart::new(2))
        .refine(RefineOptions::default());
    let e = dymos::run_problem(&mut oc, &s).unwrap_err();
    assert!(matches!(e, DymosError::MultiStartAndRefine), "{e}");
    assert!(e.to_string().contains("multi-start"));
}
