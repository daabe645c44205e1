//! Set-up validation of time, state and control options: every bad option is refused
//! before anything is solved, with a message naming the phase, the variable and the option;
//! and the warnings of a problem that builds but is likely ill-posed.
//!
//! Cases: 39 (refused options: 35, the table of `every_bad_option_is_refused_by_name`;
//! warnings: 4). Part of the bad-input suite with `dymos/tests/suite/bad_input_*.rs`.

use dymos::grid::{GridSpec, Transcription};
use dymos::{ControlOptions, OptimalControlProblem, Phase, StateOptions, TimeOptions, Trajectory};
use dymos_model::DerivMode;
use dymos_problems::brachistochrone::{BrachistochroneOde, phase};

type Edit = Box<dyn Fn(&mut Phase<BrachistochroneOde>)>;

fn build(edit: &dyn Fn(&mut Phase<BrachistochroneOde>)) -> Result<OptimalControlProblem, String> {
    let mut ph = phase(GridSpec::new(Transcription::Radau, 5, 3));
    edit(&mut ph);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    OptimalControlProblem::new(traj, DerivMode::Auto).map_err(|e| e.to_string())
}

fn v() -> StateOptions {
    StateOptions::new("vdot").units("m/s").fix_initial(true)
}

fn theta() -> ControlOptions {
    ControlOptions::new().units("deg")
}

fn state(o: StateOptions) -> Edit {
    Box::new(move |p| *p.state_mut("v").unwrap() = o.clone())
}

fn state_x(o: StateOptions) -> Edit {
    Box::new(move |p| *p.state_mut("x").unwrap() = o.clone())
}

fn control(o: ControlOptions) -> Edit {
    Box::new(move |p| *p.control_mut("theta").unwrap() = o.clone())
}

fn time(o: TimeOptions) -> Edit {
    Box::new(move |p| {
        p.set_time_options(o.clone());
    })
}

/// The brachistochrone's time options with one change.
fn t() -> TimeOptions {
    TimeOptions::new()
        .fix_initial(true)
        .duration_bounds(0.5, 10.0)
        .duration(2.0)
}

#[test]
fn every_bad_option_is_refused_by_name() {
    let nan = f64::NAN;
    let x_fixed = || StateOptions::new("xdot").units("m").fix_initial(true);
    let cases: Vec<(&str, &str, &str, Edit)> = vec![
        // States.
        ("v", "'ref'", "ref0", state(v().refs(2.0, 2.0))),
        ("v", "'ref0'", "NaN", state(v().refs(nan, 1.0))),
        ("v", "'defect_ref'", "non-zero", state(v().defect_ref(0.0))),
        ("v", "'defect_ref'", "NaN", state(v().defect_ref(nan))),
        (
            "v",
            "'defect_scaler'",
            "non-zero",
            state(v().defect_scaler(0.0)),
        ),
        ("v", "'scaler'", "non-zero", state(v().scaler(0.0))),
        (
            "v",
            "'scaler'",
            "both",
            state(v().scaler(2.0).refs(0.0, 5.0)),
        ),
        ("v", "'bounds", "swap", state(v().bounds(5.0, 1.0))),
        ("v", "'bounds", "NaN", state(v().bounds(nan, 1.0))),
        (
            "v",
            "'bounds_per_element",
            "one per element",
            state(v().bounds_per_element(&[0.0, 0.0], &[1.0, 1.0])),
        ),
        (
            "v",
            "'bounds_per_element'",
            "swap",
            state(v().bounds_per_element(&[2.0], &[1.0])),
        ),
        (
            "v",
            "'bounds_per_element'",
            "NaN",
            state(v().bounds_per_element(&[0.0], &[nan])),
        ),
        (
            "v",
            "'final_bounds'",
            "swap",
            state(v().final_bounds(1.0, 0.0)),
        ),
        (
            "v",
            "'final_bounds'",
            "NaN",
            state(v().final_bounds(nan, 1.0)),
        ),
        (
            "v",
            "'initial_bounds'",
            "fix_initial",
            state(v().initial_bounds(0.0, 1.0)),
        ),
        (
            "v",
            "'initial_bounds",
            "one per element",
            state(StateOptions::new("vdot").initial_bounds_per_element(&[0.0; 3], &[1.0; 3])),
        ),
        (
            "x",
            "'final_bounds'",
            "fix_final",
            state_x(x_fixed().fix_final(true).final_bounds(9.0, 11.0)),
        ),
        (
            "x",
            "'fix_final_elements'",
            "one per element",
            state_x(x_fixed().fix_final_elements(&[true, false])),
        ),
        (
            "x",
            "'fix_initial_elements'",
            "one per element",
            state_x(
                StateOptions::new("xdot")
                    .fix_final(true)
                    .fix_initial_elements(&[]),
            ),
        ),
        // Controls.
        ("theta", "'ref'", "ref0", control(theta().refs(1.0, 1.0))),
        ("theta", "'ref'", "NaN", control(theta().ref_(nan))),
        (
            "theta",
            "'bounds",
            "swap",
            control(theta().bounds(10.0, 1.0)),
        ),
        ("theta", "'bounds", "NaN", control(theta().bounds(0.0, nan))),
        (
            "theta",
            "'bounds_per_element",
            "one per element",
            control(theta().bounds_per_element(&[0.0, 1.0], &[2.0, 3.0])),
        ),
        (
            "theta",
            "'continuity_scaler'",
            "non-zero",
            control(theta().continuity_scaler(0.0)),
        ),
        (
            "theta",
            "'rate_continuity_scaler'",
            "NaN",
            control(theta().rate_continuity_scaler(nan)),
        ),
        (
            "theta",
            "'rate2_continuity_scaler'",
            "inf",
            control(theta().rate2_continuity_scaler(f64::INFINITY)),
        ),
        // Time.
        (
            "time",
            "'duration_ref'",
            "ref0",
            time(t().duration_ref(0.0)),
        ),
        (
            "time",
            "'duration_ref0'",
            "NaN",
            time(t().duration_ref0(nan)),
        ),
        (
            "time",
            "'initial_ref'",
            "ref0",
            time(t().initial_ref(3.0).initial_ref0(3.0)),
        ),
        (
            "time",
            "'duration_bounds'",
            "swap",
            time(t().duration_bounds(5.0, 1.0)),
        ),
        (
            "time",
            "'initial_bounds'",
            "NaN",
            time(t().fix_initial(false).initial_bounds(nan, 1.0)),
        ),
        ("time", "'initial'", "NaN", time(t().initial(nan))),
        ("time", "'duration'", "NaN", time(t().duration(nan))),
        (
            "time",
            "'duration'",
            "negative time",
            time(TimeOptions::new().duration(-1.0)),
        ),
    ];
    let n = cases.len();
    for (var, option, hint, edit) in cases {
        let e = match build(&*edit) {
            Ok(_) => panic!("{var} {option} {hint}: accepted"),
            Err(e) => e,
        };
        for want in ["'phase0'", &format!("'{var}'"), option, hint] {
            assert!(e.contains(want), "{var} {option}: missing {want:?} in: {e}");
        }
    }
    assert!(n >= 35);
}

#[test]
fn warnings_name_phase_variable_and_option() {
    // The brachistochrone as posed: nothing to warn about.
    assert!(build(&|_| {}).unwrap().warnings().is_empty());
    // Minimum time with no lower bound on the duration: unbounded below.
    let p = build(&*time(
        TimeOptions::new()
            .duration(2.0)
            .duration_bounds(f64::NEG_INFINITY, 10.0),
    ))
    .unwrap();
    let w = p.warnings().join("\n");
    for want in ["'phase0'", "'time'", "'duration_bounds'", "unbounded below"] {
        assert!(w.contains(want), "missing {want:?} in: {w}");
    }
    // A non-positive duration guess is fine when the bounds allow it to be moved.
    assert!(
        build(&*time(t().duration(-1.0)))
            .unwrap()
            .warnings()
            .is_empty()
    );
    // Time bounds on a fixed initial time have no effect.
    let p = build(&*time(t().initial_bounds(0.0, 1.0))).unwrap();
    let w = p.warnings().join("\n");
    for want in ["'phase0'", "'time'", "'initial_bounds'", "fix_initial"] {
        assert!(w.contains(want), "missing {want:?} in: {w}");
    }
}
