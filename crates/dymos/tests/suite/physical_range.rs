//! The warning when a state leaves its physical range, only where no guessing is needed
//! (issue 14): a state whose units are a mass going negative, or an absolute temperature
//! below zero, in a converged solution. Other units (a length) are not judged. (A state in
//! degC or degF cannot be posed: its rate's units `degC/s` are refused, as in OpenMDAO.)
//!
//! The problem: `q' = u`, `q(0) = 1`, `u` in [-2, 0], over a fixed 1 s, minimize `q(1)`:
//! `u = -2` throughout and `q(1) = 1 - 2 = -1` (closed form; the solution is linear, so
//! the collocation is exact; the objective is compared to 1e-7, the solver's bound
//! relaxation of 1e-8 on the control's bound `u >= -2` over 1 s). With the lower bound
//! `q >= 0` the optimum is `q(1) = 0`.

use dymos::prelude::*;

/// The ODE reports nothing of its own; the rate is the control.
#[derive(Clone)]
struct Drain;

impl Ode for Drain {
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

/// Solve the problem with the state `q` in `units`, bounded below by `lower` if given.
fn solve(units: &str, lower: Option<f64>) -> RunResult {
    let mut p = Phase::new("drain", Drain, GridSpec::new(Transcription::Radau, 5, 3));
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(1.0),
    );
    let mut q = StateOptions::new("u").units(units).fix_initial(true);
    if let Some(lo) = lower {
        q = q.bounds(lo, f64::INFINITY);
    }
    p.add_state("q", q);
    p.add_control("u", ControlOptions::new().bounds(-2.0, 0.0));
    p.add_objective("q", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).expect("set up");
    oc.set_time("drain", 0.0, 1.0).expect("time");
    oc.set_linear_guess("drain", "q", &[1.0], &[0.5])
        .expect("q guess");
    oc.set_linear_guess("drain", "u", &[-1.0], &[-1.0])
        .expect("u guess");
    let r = dymos::run_problem(&mut oc, &RunSettings::new()).expect("run");
    assert!(r.is_success(), "{units}: {} {}", r.status, r.message);
    r
}

/// The warnings about the physical range.
fn range_warnings(r: &RunResult) -> Vec<&String> {
    r.warnings
        .iter()
        .filter(|w| w.contains("no physical system has"))
        .collect()
}

#[test]
fn a_negative_mass_is_warned_about_naming_the_phase_the_state_and_the_value() {
    for units in ["kg", "lbm", "slug"] {
        let r = solve(units, None);
        // The closed form: q(1) = -1 (in the state's own units).
        assert!((r.objective + 1.0).abs() < 1e-7, "{units}: {}", r.objective);
        let w = range_warnings(&r);
        assert_eq!(w.len(), 1, "{units}: {:?}", r.warnings);
        for part in [
            "phase 'drain'",
            "state 'q'",
            "a negative mass",
            &format!("{units} at t = 1)"),
            "lower = 0",
        ] {
            assert!(w[0].contains(part), "'{part}' not in: {}", w[0]);
        }
    }
}

#[test]
fn a_temperature_below_absolute_zero_is_warned_about() {
    for units in ["K", "degR"] {
        let r = solve(units, None);
        let w = range_warnings(&r);
        assert_eq!(w.len(), 1, "{units}: {:?}", r.warnings);
        assert!(
            w[0].contains("a temperature below absolute zero"),
            "{}",
            w[0]
        );
    }
}

#[test]
fn other_units_a_bounded_mass_and_no_units_are_not_judged() {
    // A length can be negative in some frame: no guess is made.
    for units in ["m", "ft", "kg/s"] {
        let r = solve(units, None);
        assert!((r.objective + 1.0).abs() < 1e-7, "{units}: {}", r.objective);
        assert!(range_warnings(&r).is_empty(), "{units}: {:?}", r.warnings);
    }
    // Bounded at zero, the mass ends on its bound (within the solver's bound relaxation),
    // which is not a violation.
    let r = solve("kg", Some(0.0));
    assert!(r.objective.abs() < 1e-6, "{}", r.objective);
    assert!(range_warnings(&r).is_empty(), "{:?}", r.warnings);
}
