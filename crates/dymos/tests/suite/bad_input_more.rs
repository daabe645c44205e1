//! More inputs a new user would write (issue 14, "Bad input, found by trying"): each is
//! refused at set-up with a message that names the phase, the variable and the option.
//!
//! Cases: 9 (names: 3; linkages: 1; objectives: 1; bounds: 3; parameters: 1).

use crate::common;
use common::bad::{Cart, cart, names, planar, refused, traj};
use dymos::prelude::*;

#[test]
fn bad_phase_names_are_refused() {
    let cases: Vec<(&str, Trajectory, &[&str])> = vec![
        ("empty phase name", traj(cart("")), &["phase ''", "name"]),
        (
            "a dot in the name",
            traj(cart("a.b")),
            &["'a.b'", "name", "'.'"],
        ),
        (
            "two phases of one name",
            {
                let mut t = Trajectory::new();
                t.add_phase(cart("p"));
                t.add_phase(cart("p"));
                t
            },
            &["'p'", "share this name"],
        ),
    ];
    for (case, t, parts) in cases {
        names(case, &refused(case, t), parts);
    }
}

#[test]
fn a_linkage_of_a_state_one_phase_lacks_names_the_phase_and_the_state() {
    let mut t = Trajectory::new();
    t.add_phase(cart("a"));
    t.add_phase(planar("b"));
    t.link_phases(&["a", "b"], &["x"]);
    let case = "link of a missing state";
    names(case, &refused(case, t), &["'b'", "'x'"]);
}

#[test]
fn an_objective_on_an_unknown_name_in_a_gauss_lobatto_phase_is_refused() {
    let mut ph = Phase::new("gl", Cart, GridSpec::gauss_lobatto(4, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective("nope", Loc::Final, 1.0);
    let case = "objective on an unknown name";
    names(case, &refused(case, traj(ph)), &["'gl'", "'nope'"]);
}

#[test]
fn inverted_bounds_are_refused_naming_the_variable() {
    let mut control = cart("c");
    *control.control_mut("u").unwrap() = ControlOptions::new().bounds(1.0, -1.0);
    let mut state = cart("s");
    *state.state_mut("v").unwrap() = StateOptions::new("vdot").bounds(5.0, 0.0);
    let mut time = cart("t");
    time.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(10.0, 0.1)
            .duration(1.5),
    );
    let cases: Vec<(&str, Trajectory, &[&str])> = vec![
        (
            "control lower > upper",
            traj(control),
            &["'c'", "'u'", "bounds"],
        ),
        (
            "state lower > upper",
            traj(state),
            &["'s'", "'v'", "bounds"],
        ),
        (
            "duration lower > upper",
            traj(time),
            &["'t'", "duration_bounds"],
        ),
    ];
    for (case, t, parts) in cases {
        names(case, &refused(case, t), parts);
    }
}

#[test]
fn a_nan_parameter_value_is_refused_naming_the_parameter() {
    let mut ph = cart("go");
    ph.add_parameter("mass", ParameterOptions::new(&[f64::NAN]).opt(false));
    let case = "NaN parameter";
    names(
        case,
        &refused(case, traj(ph)),
        &["'go'", "'mass'", "finite"],
    );
}
