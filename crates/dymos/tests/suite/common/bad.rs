//! Shared pieces of the bad-input suites (`tests/bad_input_*.rs`): two small ODEs with
//! known optima, phases built from them, and the checks that an error names what it must.

use dymos::prelude::*;

/// The double integrator `x' = v`, `v' = u` (lengths in m).
#[derive(Clone)]
pub struct Cart;

impl Ode for Cart {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1).units("m/s");
        s.add_input("u", 1).units("m/s**2");
        s.add_output("xdot", 1).units("m/s");
        s.add_output("vdot", 1).units("m/s**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i["v"][0]);
        o.set("vdot", i["u"][0]);
    }
}

/// A point in the plane driven by a velocity control: `r' = w` with `r`, `w` of size 2.
#[derive(Clone)]
pub struct Planar;

impl Ode for Planar {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("w", 2).units("m/s");
        s.add_output("rdot", 2).units("m/s");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (w0, w1) = (i["w"][0], i["w"][1]);
        let r = &mut o["rdot"];
        r[0] = w0;
        r[1] = w1;
    }
}

/// Rest to rest over x from 0 to 1 in minimum time with `|u| <= 1`: bang-bang with the
/// switch at half time, t = 2 sqrt(1) = 2 s. Phase `name` on a Radau 4x3 grid, whose middle
/// segment boundary is the switch, and the control free to jump there (no continuity), so
/// the discrete optimum is the exact one.
pub fn cart(name: &str) -> Phase<Cart> {
    let mut ph = Phase::new(name, Cart, GridSpec::radau(4, 3));
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.1, 10.0)
            .duration(1.5)
            .units("s"),
    );
    ph.add_state(
        "x",
        StateOptions::new("xdot")
            .units("m")
            .fix_initial(true)
            .fix_final(true),
    );
    ph.add_state(
        "v",
        StateOptions::new("vdot")
            .units("m/s")
            .fix_initial(true)
            .fix_final(true),
    );
    ph.add_control(
        "u",
        ControlOptions::new()
            .units("m/s**2")
            .bounds(-1.0, 1.0)
            .continuity(false, false),
    );
    ph.set_linear_guess("x", &[0.0], &[1.0]);
    ph.add_objective("time", Loc::Final, 1.0);
    ph
}

/// `r` from the origin, maximize `r[0]` at the end with `|w| <= 1` per element in 1 s.
pub fn planar(name: &str) -> Phase<Planar> {
    let mut ph = Phase::new(name, Planar, GridSpec::radau(4, 3));
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(1.0),
    );
    ph.add_state(
        "r",
        StateOptions::new("rdot")
            .units("m")
            .shape(&[2])
            .fix_initial(true),
    );
    ph.add_control(
        "w",
        ControlOptions::new()
            .units("m/s")
            .shape(&[2])
            .bounds(-1.0, 1.0),
    );
    ph.add_objective_with("r", Loc::Final, ObjectiveOptions::maximize().index(0));
    ph
}

/// A trajectory of one phase.
pub fn traj(phase: impl dymos::AnyPhase + 'static) -> Trajectory {
    let mut t = Trajectory::new();
    t.add_phase(phase);
    t
}

/// Set up `traj`, expecting a refusal; returns its message (`case` names it on failure).
pub fn refused(case: &str, traj: Trajectory) -> String {
    match OptimalControlProblem::new(traj, DerivMode::Auto) {
        Ok(_) => panic!("{case}: accepted"),
        Err(e) => e.to_string(),
    }
}

/// Set up `traj`, expecting success.
pub fn built(traj: Trajectory) -> OptimalControlProblem {
    OptimalControlProblem::new(traj, DerivMode::Auto).unwrap_or_else(|e| panic!("refused: {e}"))
}

/// The error's message, expecting an error (`case` names it on failure).
pub fn message<T>(case: &str, r: Result<T, DymosError>) -> String {
    match r {
        Ok(_) => panic!("{case}: accepted"),
        Err(e) => e.to_string(),
    }
}

/// Each of `parts` is in `msg` (case `case` of a table, for the failure message).
pub fn names(case: &str, msg: &str, parts: &[&str]) {
    for p in parts {
        assert!(msg.contains(p), "{case}: '{msg}' lacks '{p}'");
    }
}

/// Solve with the default backend and settings; the status and the final time of `phase`.
pub fn solve(p: &mut OptimalControlProblem, phase: &str) -> (Status, f64) {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap_or_else(|e| panic!("the solve failed to run: {e}"));
    (r.solution.status, p.final_value(phase, "time").unwrap())
}
