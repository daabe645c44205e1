//! Bad input through the library that used to give a misleading message: each test checks
//! that the error names the offending item (issue 14, "Bad input, found by trying").
//!
//! Cases: 8 (no phases; Radau order 1; timeseries of time; unknown targets: 3; two
//! sources; index into time).

use dymos::prelude::*;

/// `x' = u`: one state driven by one control.
#[derive(Clone)]
struct Rhs;

impl Ode for Rhs {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("xdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i["u"][0]);
    }
}

fn phase(grid: GridSpec, control: ControlOptions) -> Phase<Rhs> {
    let mut ph = Phase::new("climb", Rhs, grid);
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_control("u", control.bounds(-1.0, 1.0));
    ph.add_objective("x", Loc::Final, -1.0);
    ph
}

#[test]
fn a_trajectory_without_phases_is_a_no_phases_error() {
    let e = OptimalControlProblem::new(Trajectory::new(), DerivMode::Auto)
        .err()
        .expect("an empty trajectory is refused");
    assert_eq!(e, DymosError::NoPhases);
    let msg = e.to_string();
    assert!(
        msg.contains("no phases") && msg.contains("add_phase") && !msg.contains("no phase named"),
        "{msg}"
    );
}

#[test]
fn rate_continuity_on_radau_order_1_names_the_control_and_the_option() {
    let mut traj = Trajectory::new();
    traj.add_phase(phase(GridSpec::radau(10, 1), ControlOptions::new()));
    let msg = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .expect("rate continuity cannot hold on order-1 segments")
        .to_string();
    for part in ["climb", "'u'", "rate_continuity", "continuity(true, false)"] {
        assert!(msg.contains(part), "'{msg}' lacks '{part}'");
    }
    // The fix the message gives works: without rate continuity the same grid sets up.
    let mut traj = Trajectory::new();
    traj.add_phase(phase(
        GridSpec::radau(10, 1),
        ControlOptions::new().continuity(true, false),
    ));
    OptimalControlProblem::new(traj, DerivMode::Auto).expect("value continuity alone fits");
}

#[test]
fn a_bad_timeseries_connection_of_time_names_time_not_the_internal_path() {
    let mut traj = Trajectory::new();
    traj.add_phase(phase(GridSpec::radau(3, 3), ControlOptions::new()));
    let mut b = ProblemBuilder::new(traj);
    b.connect_timeseries("climb", "time", "post.t_in");
    let e = b
        .build(DerivMode::Auto)
        .err()
        .expect("there is no system 'post'");
    assert!(
        matches!(&e, DymosError::Phase { phase, variable, .. } if phase == "climb" && variable == "time"),
        "{e:?}"
    );
    let msg = e.to_string();
    for part in ["variable 'time'", "connect_timeseries", "post.t_in"] {
        assert!(msg.contains(part), "'{msg}' lacks '{part}'");
    }
    assert!(!msg.contains("'climb.t'"), "{msg}");
}

#[test]
fn a_target_that_is_no_ode_input_is_refused_by_name() {
    // A misspelt target used to feed nothing: the ODE input kept its default and the
    // problem solved into an answer for another ODE.
    let cases: Vec<(Phase<Rhs>, &str, &str)> = vec![
        (
            phase(
                GridSpec::radau(4, 3),
                ControlOptions::new().targets(&["uu"]),
            ),
            "'u'",
            "targets",
        ),
        (
            phase(
                GridSpec::radau(4, 3),
                ControlOptions::new().rate_targets(&["u_dot"]),
            ),
            "'u'",
            "rate_targets",
        ),
        (
            {
                let mut ph = phase(GridSpec::radau(4, 3), ControlOptions::new());
                ph.add_parameter("k", ParameterOptions::new(&[1.0]).targets(&["kk"]));
                ph
            },
            "'k'",
            "targets",
        ),
    ];
    for (ph, var, option) in cases {
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let msg = OptimalControlProblem::new(traj, DerivMode::Auto)
            .err()
            .expect("an unknown target is refused")
            .to_string();
        assert!(
            msg.contains("climb")
                && msg.contains(var)
                && msg.contains(&format!("option '{option}'"))
                && msg.contains("not an input of the ODE")
                && msg.contains("u"),
            "{msg}"
        );
    }
}

#[test]
fn an_ode_input_with_two_sources_is_refused_naming_both() {
    // The state x targets the ODE input u, which the control u also feeds by its name.
    let mut ph = Phase::new("climb", Rhs, GridSpec::radau(4, 3));
    ph.add_state(
        "x",
        StateOptions::new("xdot").fix_initial(true).targets(&["u"]),
    );
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective("x", Loc::Final, -1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let msg = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .expect("two sources for one input are refused")
        .to_string();
    assert!(
        msg.contains("climb")
            && msg.contains("'u'")
            && msg.contains("x, u")
            && msg.contains("targets"),
        "{msg}"
    );
}

#[test]
fn an_index_into_time_other_than_0_is_refused() {
    // Time is a scalar; index 1 used to be ignored and constrain time itself.
    let mut ph = phase(GridSpec::radau(4, 3), ControlOptions::new());
    ph.add_boundary_constraint("time", Loc::Final, Bound::upper(5.0), Some(1));
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let msg = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .expect("index 1 into time is refused")
        .to_string();
    assert!(
        msg.contains("climb") && msg.contains("'time'") && msg.contains("index 1"),
        "{msg}"
    );
}
