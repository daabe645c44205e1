//! Typed variable handles in `Ode::setup` (issue 13): the handle form gives the same values
//! and derivatives as the string form, a misspelt name or a panic in `setup` is a set-up
//! error naming the phase and the variable, a handle used before setup says so, and an
//! array handle feeds a vector state.

use dymos::OdeSystem;
use dymos::grid::{GridSpec, Transcription};
use dymos::prelude::*;
use dymos_problems::brachistochrone::{BrachistochroneOde, phase_with};
use dymos_problems::brachistochrone_vector;

/// The brachistochrone ODE in the string form: the same equations as
/// [`BrachistochroneOde`], which reads its variables through handles.
#[derive(Clone)]
struct ByName;

impl Ode for ByName {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1).units("m/s");
        s.add_input("theta", 1).units("rad");
        s.add_input("g", 1).units("m/s**2").val(&[9.80665]);
        s.add_output("xdot", 1).units("m/s");
        s.add_output("ydot", 1).units("m/s");
        s.add_output("vdot", 1).units("m/s**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, th, g) = (i.scalar("v"), i.scalar("theta"), i["g"][0]);
        o.set("xdot", v * th.sin());
        o.set("ydot", -v * th.cos());
        o["vdot"][0] = g * th.cos();
    }
}

/// A small deterministic generator (xorshift) for the random point.
fn rand(state: &mut u64) -> f64 {
    *state ^= *state << 13;
    *state ^= *state >> 7;
    *state ^= *state << 17;
    (*state >> 11) as f64 / (1u64 << 53) as f64
}

/// The dense total Jacobian and the objective and constraint values at a random point.
fn totals_at_random_point<O: OdeSystem>(ode: O) -> (Vec<Vec<f64>>, Vec<f64>) {
    let grid = GridSpec::new(Transcription::Radau, 5, 3);
    let mut traj = Trajectory::new();
    traj.add_phase(phase_with(ode, grid));
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).expect("builds");
    let prob = p.problem_mut();
    let names: Vec<(String, usize)> = prob
        .design_vars()
        .iter()
        .map(|(n, _)| (n.clone(), prob.get_val(n).expect("design var").len()))
        .collect();
    let mut seed = 0x9e37_79b9_7f4a_7c15u64;
    for (name, len) in &names {
        // Positive values (speeds and durations) between 0.5 and 2.5.
        let val: Vec<f64> = (0..*len).map(|_| 0.5 + 2.0 * rand(&mut seed)).collect();
        prob.set_val(name, &val).expect("set");
    }
    let jac = prob.compute_totals().expect("totals");
    let mut vals = Vec::new();
    for (name, _) in prob.constraints() {
        vals.extend(prob.get_val(name).expect("constraint value"));
    }
    (jac, vals)
}

#[test]
fn handles_give_the_string_forms_values_and_totals() {
    let (jac_h, val_h) = totals_at_random_point(BrachistochroneOde::default());
    let (jac_s, val_s) = totals_at_random_point(ByName);
    assert_eq!(val_h.len(), val_s.len());
    assert!(!val_h.is_empty());
    // Same arithmetic in the same order: the two agree to the last bit.
    assert_eq!(val_h, val_s, "constraint values");
    assert_eq!(jac_h.len(), jac_s.len());
    let nonzero = jac_h.iter().flatten().filter(|v| **v != 0.0).count();
    assert!(nonzero > 100, "the Jacobian has {nonzero} nonzeros");
    assert_eq!(jac_h, jac_s, "total Jacobian");
}

/// Builds a one-phase brachistochrone-like problem on `ode`; the error's message.
fn build_error<O: OdeSystem>(ode: O) -> String {
    let mut traj = Trajectory::new();
    traj.add_phase(phase_with(ode, GridSpec::radau(4, 3)));
    match OptimalControlProblem::new(traj, DerivMode::Auto) {
        Ok(_) => panic!("the problem was built"),
        Err(e) => {
            assert!(matches!(e, DymosError::OdeSetup { .. }), "{e:?}");
            e.to_string()
        }
    }
}

/// The string-form ODE with `theta` misspelt in compute.
#[derive(Clone)]
struct Misspelt;

impl Ode for Misspelt {
    fn setup(&mut self, s: &mut AdSetup) {
        ByName.setup(s);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, th, g) = (i.scalar("v"), i.scalar("theat"), i.scalar("g"));
        o.set("xdot", v * th.sin());
        o.set("ydot", -v * th.cos());
        o.set("vdot", g * th.cos());
    }
}

#[test]
fn a_misspelt_name_is_a_set_up_error_naming_it() {
    let msg = build_error(Misspelt);
    for word in [
        "phase0",
        "Misspelt",
        "input 'theat'",
        "v, theta, g",
        "declare it in setup",
    ] {
        assert!(msg.contains(word), "'{word}' not in: {msg}");
    }
}

/// The string-form ODE writing an output that setup does not declare.
#[derive(Clone)]
struct UnknownOutput;

impl Ode for UnknownOutput {
    fn setup(&mut self, s: &mut AdSetup) {
        ByName.setup(s);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        ByName.compute(i, o);
        o.set("x_dot", i.scalar("v"));
    }
}

#[test]
fn an_undeclared_output_is_a_set_up_error_naming_it() {
    let msg = build_error(UnknownOutput);
    for word in ["phase0", "output 'x_dot'", "xdot, ydot, vdot"] {
        assert!(msg.contains(word), "'{word}' not in: {msg}");
    }
}

/// An ODE whose setup panics.
#[derive(Clone)]
struct PanicsInSetup;

impl Ode for PanicsInSetup {
    fn setup(&mut self, _s: &mut AdSetup) {
        panic!("the table file is missing");
    }
    fn compute<D: Scalar>(&self, _i: &AdVals<D>, _o: &mut AdValsMut<D>) {}
}

#[test]
fn a_panic_in_setup_is_a_set_up_error() {
    let msg = build_error(PanicsInSetup);
    for word in ["phase0", "PanicsInSetup", "the table file is missing"] {
        assert!(msg.contains(word), "'{word}' not in: {msg}");
    }
}

/// The handle ODE with one handle never stored (`g` is declared but its field stays the
/// default).
#[derive(Clone, Default)]
struct Forgot {
    v: In,
    theta: In,
    g: In,
    rates: [Out; 3],
}

impl Ode for Forgot {
    fn setup(&mut self, s: &mut AdSetup) {
        self.v = s.input("v", "m/s");
        self.theta = s.input("theta", "rad");
        s.input("g", "m/s**2"); // the handle is dropped: a programming error
        self.rates = [
            s.output("xdot", "m/s"),
            s.output("ydot", "m/s"),
            s.output("vdot", "m/s**2"),
        ];
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, th, g) = (i[self.v], i[self.theta], i[self.g]);
        o[self.rates[0]] = v * th.sin();
        o[self.rates[1]] = -v * th.cos();
        o[self.rates[2]] = g * th.cos();
    }
}

#[test]
fn a_handle_used_before_setup_is_a_set_up_error_saying_so() {
    let msg = build_error(Forgot::default());
    assert!(msg.contains("handle used before setup"), "{msg}");
}

#[test]
#[should_panic(expected = "input handle used before setup")]
fn indexing_with_a_default_handle_panics_saying_so() {
    // Outside a phase (no set-up check) the programming error is a panic with the reason.
    use dymos_model::{AdComponent, AdFunction, ComponentSetup, ExplicitComponent};
    #[derive(Default)]
    struct F {
        x: In,
        y: Out,
    }
    impl AdFunction for F {
        fn setup(&mut self, s: &mut AdSetup) {
            s.input("x", None);
            self.y = s.output("y", None);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            o[self.y] = i[self.x];
        }
    }
    AdComponent::new(F::default()).setup(&mut ComponentSetup::default());
}

#[test]
fn an_array_handle_feeds_a_vector_state() {
    // BrachistochroneVectorOde writes its position rate through an OutArray handle.
    let grid = GridSpec::new(Transcription::Radau, 10, 3);
    let mut p = brachistochrone_vector::problem(grid, DerivMode::Auto).expect("builds");
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .expect("solves");
    assert_eq!(r.solution.status, Status::Optimal);
    let t_f = p.final_value("phase0", "time").expect("t_f");
    assert!((t_f - 1.8016).abs() < 1e-4, "t_f = {t_f}"); // known-answers.md
    let pos = p.final_values("phase0", "pos").expect("pos");
    assert!(
        (pos[0] - 10.0).abs() < 1e-9 && (pos[1] - 5.0).abs() < 1e-9,
        "{pos:?}"
    );
}
