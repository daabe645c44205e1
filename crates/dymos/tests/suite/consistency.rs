//! The check of a successful solve against its own ODE (issue 14,
//! `RunSettings::consistency_check`, on by default): a coarse grid whose "optimal"
//! solution the ODE does not follow gets a failed check and a warning naming the phase
//! and the state; the same problem on a fine grid passes.
//!
//! The problem: `x' = x + u`, `x(0) = 1`, `u` in [0, 1], over a fixed 4 s, minimize
//! `x(4)`; so `u = 0` and the ODE's solution is `x = exp(t)`, `x(4) = 54.5981500`. Radau
//! collocation of order 3 on one segment does not follow it: its `x(4)` is 34.333333. The
//! expected values come from an independent calculation (numpy's Legendre roots for the
//! Radau nodes, a dense solve of the collocation equations, scipy's `solve_ivp` at
//! 1e-12 for the ODE):
//!
//! ```python
//! import numpy as np
//! from scipy.integrate import solve_ivp
//! def lgr(n):
//!     c = np.zeros(n + 1); c[n - 1] = 1; c[n] = 1
//!     return np.sort(np.polynomial.legendre.legroots(c))
//! def segment(k, h, x0, n=3):
//!     tau = np.append(lgr(n), 1.0); m = len(tau); D = np.zeros((n, m))
//!     for j in range(m):
//!         others = [tau[i] for i in range(m) if i != j]
//!         p = np.poly1d(others, r=True) / np.prod([tau[j] - o for o in others])
//!         for i in range(n):
//!             D[i, j] = p.deriv()(tau[i])
//!     A = D.copy(); A[:, :n] -= (h / 2) * k * np.eye(n)
//!     return tau, np.concatenate([[x0], np.linalg.solve(A[:, 1:], -A[:, 0] * x0)])
//! def run(k, T, N):
//!     h = T / N; t0 = 0.0; x0 = 1.0; ts = []; xs = []
//!     for s in range(N):
//!         tau, x = segment(k, h, x0)
//!         ts += list(t0 + (tau + 1) * h / 2); xs += list(x); t0 += h; x0 = x[-1]
//!     ts, xs = np.array(ts), np.array(xs); u = np.unique(ts)
//!     sol = solve_ivp(lambda t, y: k * y, (0, T), [1.0], t_eval=u, rtol=1e-12, atol=1e-12).y[0]
//!     sim = np.interp(ts, u, sol)
//!     err = np.abs(xs - sim) / max(1.0, np.abs(xs).max()); i = err.argmax()
//!     return xs[-1], err.max(), ts[i], sim[i], xs[i]
//! print(run(1.0, 4.0, 1))   # (34.3333333333335, 0.590237379607736, 4.0, 54.5981500331992, 34.33333)
//! print(run(1.0, 4.0, 10))  # (54.5978578810483, 2.18255917011479e-05, 3.74202041028867, ...)
//! ```

use dymos::prelude::*;
use dymos::run::{ConsistencyCheck, Recovery, check_consistency};
use dymos::simulate::SimulateOptions;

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

/// The problem on Radau with `segments` segments of order 3.
fn problem(segments: usize) -> OptimalControlProblem {
    let mut p = Phase::new(
        "grow",
        Growth,
        GridSpec::new(Transcription::Radau, segments, 3),
    );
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

/// Solve; the solver must converge (the kept attempt's status: a run the check refutes
/// ends `inconsistent`, see consistency_refine.rs).
fn solve(oc: &mut OptimalControlProblem, settings: &RunSettings) -> RunResult {
    let r = dymos::run_problem(oc, settings).expect("run");
    let kept = r.attempts.iter().find(|a| a.kept).expect("a kept attempt");
    assert!(kept.status.is_success(), "{}: {}", r.status, r.message);
    r
}

#[test]
fn a_coarse_grid_success_that_the_ode_does_not_follow_is_flagged() {
    let mut oc = problem(1);
    // Without the refinement passes (consistency_refine.rs), the refuted solve itself.
    let r = solve(
        &mut oc,
        &RunSettings::new()
            .recovery(Recovery::Off)
            .consistency_passes(0),
    );
    assert_eq!(r.status, dymos_nlp::Status::Inconsistent);
    // The collocated optimum is the coarse grid's, 34.333333 (numpy, the module's
    // script), not the ODE's exp(4) = 54.59815.
    assert!(
        (r.objective - 34.3333333333).abs() < 1e-6,
        "{}",
        r.objective
    );
    let c = r
        .consistency
        .as_ref()
        .expect("the check ran after the success");
    assert!(!c.passed(), "{c:?}");
    assert!(!r.is_verified_success());
    let worst = c.worst().expect("a state");
    assert_eq!((worst.phase.as_str(), worst.state.as_str()), ("grow", "x"));
    // The simulation is the ODE's exp(t) at t = 4 (scipy 54.5981500332; the default
    // check integrates at rtol 1e-6), the error (54.59815 - 34.33333) / 34.33333 =
    // 0.5902373796 (the script's).
    assert!((worst.time - 4.0).abs() < 1e-12, "{}", worst.time);
    assert!(
        (worst.simulated - 4.0_f64.exp()).abs() < 1e-3,
        "{}",
        worst.simulated
    );
    assert!(
        (worst.collocated - 34.3333333333).abs() < 1e-6,
        "{}",
        worst.collocated
    );
    assert!((worst.error - 0.5902373796).abs() < 3e-5, "{}", worst.error);
    // At the integrator's tight tolerance, the script's error to 1e-9.
    let tight = ConsistencyCheck::new().simulate_with(SimulateOptions {
        rtol: 1e-12,
        atol: 1e-12,
        ..SimulateOptions::default()
    });
    let (c, _) = check_consistency(&oc, &tight);
    let e = c.worst().expect("a state").error;
    assert!((e - 0.590237379607736).abs() < 1e-9, "{e}");
    // The warning names the phase, the state and the error, and the remedy.
    let w = r
        .warnings
        .iter()
        .find(|w| w.contains("explicit simulation"))
        .expect("a warning");
    for part in ["phase 'grow'", "state 'x'", "5.902e-1", "refine"] {
        assert!(w.contains(part), "'{part}' not in: {w}");
    }
}

#[test]
fn the_same_problem_on_a_fine_grid_passes_the_check() {
    let mut oc = problem(10);
    let r = solve(&mut oc, &RunSettings::new().recovery(Recovery::Off));
    // numpy: 54.5978578810483 on 10 segments; the error 2.18256e-5 (the script's).
    assert!(
        (r.objective - 54.5978578810483).abs() < 1e-6,
        "{}",
        r.objective
    );
    let c = r.consistency.as_ref().expect("the check ran");
    assert!(c.passed(), "{c:?}");
    assert!(r.is_verified_success());
    assert!(r.warnings.is_empty(), "{:?}", r.warnings);
    let tight = ConsistencyCheck::new().simulate_with(SimulateOptions {
        rtol: 1e-12,
        atol: 1e-12,
        ..SimulateOptions::default()
    });
    let (c, _) = check_consistency(&oc, &tight);
    let e = c.worst().expect("a state").error;
    assert!((e - 2.18255917011479e-5).abs() < 1e-10, "{e}");
}

#[test]
fn the_check_does_not_change_the_solve_and_can_be_turned_off() {
    let mut a = problem(1);
    let on = solve(
        &mut a,
        &RunSettings::new()
            .recovery(Recovery::Off)
            .consistency_passes(0),
    );
    let mut b = problem(1);
    let off = solve(
        &mut b,
        &RunSettings::new()
            .recovery(Recovery::Off)
            .consistency_check(None),
    );
    assert!(off.consistency.is_none() && off.warnings.is_empty());
    assert_eq!(on.iterations, off.iterations);
    assert_eq!(on.objective.to_bits(), off.objective.to_bits());
    // A looser tolerance lets the coarse grid's 0.59 through.
    let mut c = problem(1);
    let loose = solve(
        &mut c,
        &RunSettings::new()
            .recovery(Recovery::Off)
            .consistency_check(Some(ConsistencyCheck::new().tol(0.6))),
    );
    assert!(loose.is_verified_success(), "{:?}", loose.consistency);
}
