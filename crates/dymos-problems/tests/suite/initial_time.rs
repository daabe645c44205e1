//! The initial time of a phase: fixed by default, but optimized, as Dymos builds it (its
//! default is `fix_initial=False`), where the user did not call `fix_initial` and the
//! options only make sense with it optimized: initial-time bounds, or a linkage to the
//! phase's start time (issue 14: Dymos' two-burn orbit raise, ported with Dymos' options,
//! was otherwise solved with its coast and second burn pinned at the guessed start times).
//!
//! The problem is the brachistochrone split at an unknown time into phases `a` (from rest
//! at (0, 10), start fixed at 0) and `b` (ending at (10, 5)), linked in time and states:
//! the one-phase answer t_f = 1.801603 s (known-answers.md). `b`'s start is guessed at
//! 2.5 s, after the optimal arrival, so a start pinned at the guess cannot reach it.

use dymos::prelude::*;
use dymos_problems::brachistochrone::BrachistochroneOde;

/// The known brachistochrone time (known-answers.md).
const T_F: f64 = 1.801_603;

fn phase(name: &str, time: TimeOptions, first: bool) -> Phase<BrachistochroneOde> {
    let mut p = Phase::new(
        name,
        BrachistochroneOde::default(),
        GridSpec::new(Transcription::Radau, 6, 3),
    );
    p.set_time_options(time.duration_bounds(0.1, 5.0));
    for (s, rate, u) in [("x", "xdot", "m"), ("y", "ydot", "m"), ("v", "vdot", "m/s")] {
        let o = StateOptions::new(rate).units(u);
        p.add_state(
            s,
            match (first, s) {
                (true, _) => o.fix_initial(true),
                (false, "v") => o,
                (false, _) => o.fix_final(true),
            },
        );
    }
    p.add_control(
        "theta",
        ControlOptions::new().units("deg").bounds(0.01, 179.9),
    );
    p
}

/// The split brachistochrone with `b`'s time options `tb`, linked in `links`.
fn problem(tb: TimeOptions, links: &[&str]) -> OptimalControlProblem {
    let a = phase("a", TimeOptions::new().fix_initial(true), true);
    let mut b = phase("b", tb, false);
    b.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    let (a, b) = (traj.add_phase(a), traj.add_phase(b));
    traj.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    traj.link_phases(&[&a, &b], links);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time(&a, 0.0, 0.9).unwrap();
    p.set_time(&b, 2.5, 0.9).unwrap();
    for (ph, x, y, v, th) in [
        (&a, [0.0, 4.0], [10.0, 8.0], [0.0, 6.0], [5.0, 50.0]),
        (&b, [4.0, 10.0], [8.0, 5.0], [6.0, 9.9], [50.0, 100.0]),
    ] {
        p.set_linear_guess(ph, "x", &x[..1], &x[1..]).unwrap();
        p.set_linear_guess(ph, "y", &y[..1], &y[1..]).unwrap();
        p.set_linear_guess(ph, "v", &v[..1], &v[1..]).unwrap();
        p.set_linear_guess(ph, "theta", &th[..1], &th[1..]).unwrap();
    }
    p
}

/// Whether `b`'s initial time is a design variable.
fn b_start_optimized(p: &OptimalControlProblem) -> bool {
    p.problem()
        .design_vars()
        .iter()
        .any(|(n, _)| n == "b.t_initial")
}

fn t_f(p: &mut OptimalControlProblem) -> f64 {
    let r = run_problem(p, &RunSettings::new()).unwrap();
    assert!(r.is_success(), "{}", r.status);
    p.final_value("b", "time").unwrap()
}

#[test]
fn a_time_linkage_frees_a_default_initial_time() {
    let mut p = problem(TimeOptions::new(), &["*"]);
    assert!(b_start_optimized(&p));
    let t = t_f(&mut p);
    assert!((t - T_F).abs() < 1e-5, "t_f = {t}, known {T_F}");
    // The linkage holds: b starts when a ends.
    let (a_end, b_start) = (
        p.final_value("a", "time").unwrap(),
        p.initial_value("b", "time").unwrap(),
    );
    assert!((a_end - b_start).abs() < 1e-8, "{a_end} vs {b_start}");
}

#[test]
fn initial_bounds_free_a_default_initial_time() {
    // Linked in the states only: the bounds alone ask for an optimized start.
    let p = problem(
        TimeOptions::new().initial_bounds(0.5, 5.0),
        &["x", "y", "v"],
    );
    assert!(b_start_optimized(&p));
    assert!(p.warnings().is_empty(), "{:?}", p.warnings());
}

#[test]
fn an_explicit_fix_initial_is_kept_and_its_bounds_warned_about() {
    let mut p = problem(
        TimeOptions::new()
            .fix_initial(true)
            .initial_bounds(0.5, 5.0),
        &["*"],
    );
    assert!(!b_start_optimized(&p));
    let w = p.warnings().join("\n");
    for want in ["'b'", "'time'", "'initial_bounds'", "fix_initial"] {
        assert!(w.contains(want), "missing {want:?} in: {w}");
    }
    // Pinned at 2.5 s, b cannot start earlier: the arrival is later than the optimum.
    let t = t_f(&mut p);
    assert!(t > 2.5, "t_f = {t}");
}

#[test]
fn without_bounds_or_a_time_linkage_the_initial_time_stays_fixed() {
    let p = problem(TimeOptions::new(), &["x", "y", "v"]);
    assert!(!b_start_optimized(&p));
}
