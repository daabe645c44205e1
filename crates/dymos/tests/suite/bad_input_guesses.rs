//! Bad guesses through the library (issue 14, "Bad input, found by trying"): non-finite
//! values, wrong lengths, unknown variables and non-positive durations, set on the phase
//! (applied at set-up), on the problem, or restored from a recording; each is refused with
//! a message naming the phase, the variable and the call, or (a non-positive duration
//! guess that the bounds let the solver move) solved to the right answer.
//!
//! Cases: 25 (phase guesses: 9; problem guesses: 11; restarts: 2; durations: 3, two
//! refused and one solved to the closed form).

use crate::common;
use common::bad::{cart, message, names, refused, solve, traj};
use dymos::prelude::*;
use dymos::run::{RestartGuess, apply_restart};

const NAN: f64 = f64::NAN;
const INF: f64 = f64::INFINITY;

#[test]
fn bad_phase_guesses_are_refused_at_set_up() {
    type Edit = Box<dyn Fn(&mut Phase<common::bad::Cart>)>;
    let cases: Vec<(&str, Edit, &[&str])> = vec![
        (
            "linear NaN",
            Box::new(|p| {
                p.set_linear_guess("x", &[NAN], &[1.0]);
            }),
            &["'go'", "'x'", "NaN"],
        ),
        (
            "linear inf",
            Box::new(|p| {
                p.set_linear_guess("v", &[0.0], &[INF]);
            }),
            &["'go'", "'v'", "inf"],
        ),
        (
            "linear length",
            Box::new(|p| {
                p.set_linear_guess("u", &[0.0, 1.0], &[1.0, 1.0]);
            }),
            &["'go'", "'u'", "1"],
        ),
        (
            "samples NaN",
            Box::new(|p| {
                p.set_guess("x", &[0.0, 1.0], &[0.0, NAN], Interp::Linear);
            }),
            &["'go'", "'x'", "NaN"],
        ),
        (
            "sample times NaN",
            Box::new(|p| {
                p.set_guess("x", &[0.0, NAN], &[0.0, 1.0], Interp::Linear);
            }),
            &["'go'", "'x'", "NaN"],
        ),
        (
            "sample times not increasing",
            Box::new(|p| {
                p.set_guess("u", &[0.0, 1.0, 0.5], &[0.0, 1.0, 2.0], Interp::Linear);
            }),
            &["'go'", "'u'", "increasing"],
        ),
        (
            "unknown variable",
            Box::new(|p| {
                p.set_linear_guess("y", &[0.0], &[1.0]);
            }),
            &["'go'", "'y'", "x, v, u"],
        ),
        (
            "time guess NaN",
            Box::new(|p| {
                p.set_time_guess(NAN, 1.0);
            }),
            &["'go'", "'time'", "set_time_guess"],
        ),
        (
            "time guess zero duration",
            Box::new(|p| {
                p.set_time_guess(0.0, 0.0);
            }),
            &["'go'", "'time'", "duration 0"],
        ),
    ];
    for (case, edit, parts) in cases {
        let mut ph = cart("go");
        edit(&mut ph);
        names(case, &refused(case, traj(ph)), parts);
    }
}

#[test]
fn bad_problem_guesses_are_refused_by_name() {
    type Call = Box<dyn Fn(&mut OptimalControlProblem) -> Result<(), DymosError>>;
    let cases: Vec<(&str, Call, &[&str])> = vec![
        (
            "set_time NaN",
            Box::new(|p| p.set_time("go", NAN, 1.0)),
            &["'go'", "'time'", "NaN"],
        ),
        (
            "set_time inf",
            Box::new(|p| p.set_time("go", 0.0, INF)),
            &["'go'", "'time'", "inf"],
        ),
        (
            "set_time unknown phase",
            Box::new(|p| p.set_time("og", 0.0, 1.0)),
            &["'og'"],
        ),
        (
            "linear NaN",
            Box::new(|p| p.set_linear_guess("go", "x", &[0.0], &[NAN])),
            &["'go'", "'x'", "NaN"],
        ),
        (
            "linear length",
            Box::new(|p| p.set_linear_guess("go", "x", &[0.0, 0.0], &[1.0, 1.0])),
            &["'go'", "'x'", "1 values"],
        ),
        (
            "samples NaN",
            Box::new(|p| p.set_guess("go", "v", &[0.0, 0.5, 1.0], &[0.0, NAN, 0.0])),
            &["'go'", "'v'", "NaN"],
        ),
        (
            "samples length",
            Box::new(|p| p.set_guess("go", "v", &[0.0, 1.0], &[0.0, 1.0, 2.0])),
            &["'go'", "'v'"],
        ),
        (
            "parameter NaN",
            Box::new(|p| p.set_parameter("go", "k", &[NAN])),
            &["'go'", "'k'", "NaN"],
        ),
        (
            "parameter length",
            Box::new(|p| p.set_parameter("go", "k", &[1.0, 2.0])),
            &["'go'", "'k'", "1"],
        ),
        (
            "parameter unknown",
            Box::new(|p| p.set_parameter("go", "kk", &[1.0])),
            &["'go'", "'kk'", "its parameters: k"],
        ),
        (
            "trajectory parameter NaN",
            Box::new(|p| p.set_trajectory_parameter("k", &[NAN])),
            &["'k'", "NaN", "finite"],
        ),
    ];
    for (case, call, parts) in cases {
        let mut ph = cart("go");
        ph.add_parameter("k", ParameterOptions::new(&[1.0]));
        let mut p = OptimalControlProblem::new(traj(ph), DerivMode::Auto).unwrap();
        names(case, &message(case, call(&mut p)), parts);
    }
}

/// The columns of a recording of the cart phase `go`: 4 nodes, `x` from 0 to 1.
fn columns() -> Vec<(String, Vec<f64>)> {
    vec![
        ("go.time".into(), vec![0.0, 0.5, 1.5, 2.0]),
        ("go.x".into(), vec![0.0, 0.1, 0.9, 1.0]),
        ("go.v".into(), vec![0.0, 0.5, 0.5, 0.0]),
        ("go.u".into(), vec![1.0, 1.0, -1.0, -1.0]),
    ]
}

#[test]
fn bad_restart_values_are_refused_by_name() {
    let mut p = OptimalControlProblem::new(traj(cart("go")), DerivMode::Auto).unwrap();
    // The recording as it is restores.
    let good = RestartGuess { columns: columns() };
    assert_eq!(apply_restart(&mut p, &good).unwrap(), 3);
    // A NaN state value.
    let mut cols = columns();
    cols[2].1[1] = NAN;
    let msg = message(
        "restart NaN",
        apply_restart(&mut p, &RestartGuess { columns: cols }),
    );
    names("restart NaN", &msg, &["'go'", "'v'", "NaN"]);
    // An infinite time.
    let mut cols = columns();
    cols[0].1[3] = INF;
    let msg = message(
        "restart inf",
        apply_restart(&mut p, &RestartGuess { columns: cols }),
    );
    names("restart inf time", &msg, &["'go'", "time", "not finite"]);
}

#[test]
fn a_non_positive_duration_guess_without_a_lower_bound_is_refused() {
    // Minimum time with no duration bounds: the guess -1 would be walked to negative time.
    let mut ph = cart("go");
    ph.set_time_options(TimeOptions::new().fix_initial(true).duration(1.5));
    ph.set_time_guess(0.0, -1.0);
    let msg = refused("time guess -1", traj(ph));
    names(
        "time guess -1",
        &msg,
        &["'go'", "'time'", "-1", "duration_bounds"],
    );
    // The same guess set on the built problem.
    let mut ph = cart("go");
    ph.set_time_options(TimeOptions::new().fix_initial(true).duration(1.5));
    let mut p = OptimalControlProblem::new(traj(ph), DerivMode::Auto).unwrap();
    let msg = message("set_time -1", p.set_time("go", 0.0, -1.0));
    names(
        "set_time -1",
        &msg,
        &["'go'", "'time'", "-1", "duration_bounds"],
    );
}

#[test]
fn a_non_positive_duration_guess_inside_the_bounds_solves_to_the_optimum() {
    // Rest to rest over a unit distance with |u| <= 1: bang-bang, t = 2 sqrt(1) = 2 s.
    let mut ph = cart("go");
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.1, 10.0)
            .duration(-1.0),
    );
    let mut p = OptimalControlProblem::new(traj(ph), DerivMode::Auto).unwrap();
    let (status, tf) = solve(&mut p, "go");
    assert_eq!(status, Status::Optimal);
    assert!((tf - 2.0).abs() < 1e-6, "t_f = {tf}");
}
