//! `Trajectory::add_linkage_expression`: a constraint on an expression of the phases'
//! boundary values, evaluated at trajectory level with exact derivatives.
//!
//! The double integrator `x'' = u`, `|u| <= 1`, in two phases `accel` on [0, 0.5] (from
//! rest at 0) and `brake` on [0.5, 1] (ending at rest), maximizing x(1). Linked end to
//! start in x and v, the optimum is bang-bang with the switch on the phase boundary:
//! x(1) = 0.25 (closed form). The linkages are written as expressions; a nonlinear one
//! (`v_b^3 = v_a^3`, equivalent for real speeds) reaches the same answer. Mistakes are
//! refused naming the phase, the variable and the nearest names.

use dymos::prelude::*;
use dymos::{DymosError, LinkageProblem};

#[derive(Clone)]
struct DoubleIntegrator;

impl Ode for DoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("u_sq", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("u_sq", i.scalar("u") * i.scalar("u"));
    }
}

/// The two phases, unlinked, with `links` as linkage expressions.
fn traj(links: &[&str]) -> Trajectory {
    let phase = |name: &str, first: bool| {
        let mut p = Phase::new(name, DoubleIntegrator, GridSpec::radau(4, 3));
        p.set_time_options(TimeOptions::new().fix_duration(true));
        p.add_state("x", StateOptions::new("v").fix_initial(first));
        p.add_state(
            "v",
            StateOptions::new("u").fix_initial(first).fix_final(!first),
        );
        p.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
        p
    };
    let mut brake = phase("brake", false);
    brake.add_objective("x", Loc::Final, -1.0);
    let mut t = Trajectory::new();
    t.add_phase(phase("accel", true));
    t.add_phase(brake);
    for l in links {
        t.add_linkage_expression(LinkageExpression::new(l));
    }
    t
}

/// Solve; x(1) and the linked values at the switch.
fn solve(links: &[&str]) -> (f64, [(f64, f64); 2]) {
    let mut p = OptimalControlProblem::new(traj(links), DerivMode::Auto).expect("builds");
    p.set_time("accel", 0.0, 0.5).unwrap();
    p.set_time("brake", 0.5, 0.5).unwrap();
    for (ph, x, v) in [
        ("accel", [0.0, 0.1], [0.0, 0.4]),
        ("brake", [0.1, 0.2], [0.4, 0.0]),
    ] {
        p.set_linear_guess(ph, "x", &x[..1], &x[1..]).unwrap();
        p.set_linear_guess(ph, "v", &v[..1], &v[1..]).unwrap();
    }
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .expect("runs");
    assert_eq!(r.solution.status, Status::Optimal);
    let at = |v| {
        (
            p.final_value("accel", v).unwrap(),
            p.initial_value("brake", v).unwrap(),
        )
    };
    (p.final_value("brake", "x").unwrap(), [at("x"), at("v")])
}

#[test]
fn expression_linkages_reach_the_closed_form() {
    let (xf, switch) = solve(&[
        "brake.x@initial - accel.x@final",
        "brake.v@initial - accel.v@final",
    ]);
    assert!((xf - 0.25).abs() < 1e-6, "x(1) = {xf}");
    for (a, b) in switch {
        assert!((a - b).abs() < 1e-9, "{a} vs {b}");
    }
    // At the switch: full speed after 0.5 s of full thrust.
    assert!((switch[1].0 - 0.5).abs() < 1e-6);
}

#[test]
fn a_nonlinear_expression_linkage_reaches_the_closed_form() {
    let (xf, switch) = solve(&[
        "brake.x@initial - accel.x@final",
        "brake.v@initial**3 - accel.v@final**3",
    ]);
    assert!((xf - 0.25).abs() < 1e-6, "x(1) = {xf}");
    assert!((switch[1].0 - switch[1].1).abs() < 1e-6, "{:?}", switch[1]);
}

/// The build's error for one linkage expression `expr`.
fn problem(expr: &str) -> (String, LinkageProblem) {
    match OptimalControlProblem::new(traj(&[expr]), DerivMode::Auto) {
        Err(e @ DymosError::LinkageExpression { .. }) => {
            let msg = e.to_string();
            let DymosError::LinkageExpression { problem, .. } = e else {
                unreachable!()
            };
            (msg, *problem)
        }
        Err(e) => panic!("{expr}: another error: {e}"),
        Ok(_) => panic!("{expr}: accepted"),
    }
}

#[test]
fn an_unknown_phase_is_named_with_the_nearest() {
    let (msg, p) = problem("brak.x@initial - accel.x@final");
    assert!(matches!(p, LinkageProblem::UnknownPhase { ref phase, .. } if phase == "brak"));
    assert!(
        msg.contains("nearest: 'brake'") && msg.contains("'accel'"),
        "{msg}"
    );
}

#[test]
fn an_unknown_variable_is_named_with_the_nearest() {
    let (msg, p) = problem("brake.vv@initial - accel.v@final");
    assert!(
        matches!(p, LinkageProblem::UnknownVariable { ref phase, ref variable, .. } if phase == "brake" && variable == "vv")
    );
    assert!(msg.contains("nearest: 'v'"), "{msg}");
}

#[test]
fn a_location_other_than_initial_or_final_is_refused() {
    let (msg, p) = problem("brake.v@middle - accel.v@final");
    assert!(matches!(p, LinkageProblem::BadLocation { ref loc, .. } if loc == "middle"));
    assert!(msg.contains("'@initial' or '@final'"), "{msg}");
}

#[test]
fn an_expression_without_references_is_refused() {
    let (_, p) = problem("1 + 2");
    assert_eq!(p, LinkageProblem::NoReference);
    let (_, p) = problem("brake.v@initial - vv");
    assert!(matches!(p, LinkageProblem::FreeName { ref name } if name == "vv"));
}

#[test]
fn a_linear_or_indexed_bound_is_refused() {
    for (bound, want) in [
        (Bound::equals(0.0).linear(), LinkageProblem::Linear),
        (Bound::equals(0.0).indices(&[1]), LinkageProblem::Indices),
    ] {
        let mut t = traj(&[]);
        t.add_linkage_expression(
            LinkageExpression::new("brake.v@initial - accel.v@final").bound(bound),
        );
        match OptimalControlProblem::new(t, DerivMode::Auto) {
            Err(DymosError::LinkageExpression { problem, .. }) => assert_eq!(*problem, want),
            Err(e) => panic!("another error: {e}"),
            Ok(_) => panic!("accepted"),
        }
    }
}
