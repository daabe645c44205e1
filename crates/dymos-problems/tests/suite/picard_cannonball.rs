//! The cannonball with its descent under Picard shooting (issue 16): from Dymos' guess
//! (a 10 s descent) and from a 3 s one, the optimizer reaches the range of an independent
//! integration of the same dynamics, and the ODE check confirms the solution.
//!
//! Before the Picard group's Newton fell back to a fixed-point sweep where its line search
//! fails (`NewtonOptions::sweep_on_failed_line_search`), the Newton on the four coupled
//! segments diverged from these guesses (|R| 1e5 -> 1e143 from a 5 s or a 10 s guess):
//! the run failed at the initial point, or, from other guesses, ended far from the
//! dynamics (a range of 3580.6 m with v_f = -1765 m/s was reported by last session).
//!
//! The reference: `picard_cannonball_reference.py` beside this file (scipy DOP853 at rtol
//! 1e-12 with a terminal event at h = 0, maximizing the range over the radius and the
//! launch angle with the launch energy at its 400 kJ bound, drag in the same 1976 table
//! interpolated by scipy's Akima): range 3183.081321 m, t_f 26.81932014 s, v_f 105.074003
//! m/s. With the troposphere in closed form instead of the table the same script gives
//! 3183.376816 m: the atmosphere's interpolation alone moves the range by 9e-5 relative,
//! so the tolerance is 2e-4 (Dymos' answer, 3183.25 m, is within it too; the spurious
//! answer is 12% off).

use dymos::grid::GridSpec;
use dymos::run::{ConsistencyCheck, check_consistency};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};

const RANGE: f64 = 3183.081321;
const T_F: f64 = 26.81932014;
const V_F: f64 = 105.074003;

fn solve(descent_guess: f64) {
    let mut p = dymos_problems::cannonball::problem(
        GridSpec::radau(5, 3),
        GridSpec::picard_shooting(4, 6).into(),
        DerivMode::Auto,
    )
    .unwrap();
    p.set_time("descent", 10.0, descent_guess).unwrap();
    let s = NlpSettings {
        tol: 1e-10,
        ..NlpSettings::default()
    };
    let r = p.run_driver(&*default_solver(), &s).unwrap();
    let what = format!("descent guess {descent_guess} s");
    assert_eq!(r.solution.status, Status::Optimal, "{what}");
    let last = |n: &str| *p.timeseries("descent", n).unwrap().last().unwrap();
    let (range, t_f, v_f, h_f) = (last("r"), last("time"), last("v"), last("h"));
    assert!(h_f.abs() < 1e-6, "{what}: h_f = {h_f}");
    assert!((range / RANGE - 1.0).abs() < 2e-4, "{what}: range {range}");
    assert!((t_f / T_F - 1.0).abs() < 5e-4, "{what}: t_f {t_f}");
    assert!((v_f / V_F - 1.0).abs() < 5e-4, "{what}: v_f {v_f}");
    let (c, _) = check_consistency(&p, &ConsistencyCheck::default());
    assert!(
        c.passed() && c.skipped.is_none(),
        "{what}: {:?}",
        c.warning()
    );
}

/// From Dymos' guesses (the descent guessed at 10 s), where the run used to fail at the
/// initial point (the Picard Newton diverged).
#[test]
fn picard_descent_from_dymos_guess_reaches_the_integrated_range() {
    solve(10.0);
}

/// From a 5 s guess (Newton diverged there too) and a 3 s guess.
#[test]
fn picard_descent_from_short_guesses_reaches_the_integrated_range() {
    solve(5.0);
    solve(3.0);
}
