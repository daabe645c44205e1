//! An implicit component converged by Newton: totals by the implicit function theorem.

use dymos_model::*;

/// R(x) = a x^2 + b x + c (OpenMDAO's QuadraticComp), hand-written partials.
struct Quadratic;
impl ImplicitComponent for Quadratic {
    fn setup(&mut self, s: &mut ComponentSetup) {
        s.add_input("a", 1).val(&[1.0]);
        s.add_input("b", 1).val(&[-4.0]);
        s.add_input("c", 1).val(&[3.0]);
        s.add_output("x", 1).val(&[5.0]);
        s.declare_partials("x", "*");
    }
    fn apply_nonlinear(&mut self, i: &Vals, o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        let x = o.scalar("x");
        r["x"][0] = i.scalar("a") * x * x + i.scalar("b") * x + i.scalar("c");
        Ok(())
    }
    fn linearize(&mut self, i: &Vals, o: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let x = o.scalar("x");
        p.set("x", "a", &[x * x]);
        p.set("x", "b", &[x]);
        p.set("x", "c", &[1.0]);
        p.set("x", "x", &[2.0 * i.scalar("a") * x + i.scalar("b")]);
        Ok(())
    }
}

fn problem() -> Problem {
    let mut g = Group::new();
    g.add_implicit("quad", Quadratic, &["*"]);
    g.nonlinear_solver(NonlinearSolver::newton());
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new()
            .with_output("a", &[1.0], None)
            .with_output("b", &[-4.0], None)
            .with_output("c", &[3.0], None),
        &["*"],
    );
    model.add_group("sub", g, &["*"]);
    let mut p = Problem::new(model);
    for v in ["a", "b", "c"] {
        p.add_design_var(v, DesignVar::new());
    }
    p.add_objective("x", Objective::new());
    p
}

#[test]
fn newton_finds_the_root_and_totals_follow_the_implicit_function_theorem() {
    let mut p = problem();
    p.setup().unwrap();
    p.run_model().unwrap();
    // From x0 = 5, Newton on x^2 - 4x + 3 converges to the root 3.
    let x = p.get_val("x").unwrap()[0];
    assert!((x - 3.0).abs() < 1e-10, "{x}");
    // dx/dp = -(dR/dp)/(dR/dx) with dR/dx = 2ax + b = 2: (-x^2, -x, -1)/2.
    let t = p.compute_totals().unwrap();
    let expect = [-4.5, -1.5, -0.5];
    for (k, e) in expect.iter().enumerate() {
        assert!((t[0][k] - e).abs() < 1e-10, "{:?}", t[0]);
    }
    let c = p.check_totals(1e-6).unwrap();
    assert!(c.max_rel_err < 1e-5, "{c:?}");
}

#[test]
fn every_mode_gives_the_same_totals_through_newton() {
    let mut reference: Option<Vec<Vec<f64>>> = None;
    for mode in [
        DerivMode::Fwd,
        DerivMode::Rev,
        DerivMode::FwdUncolored,
        DerivMode::RevUncolored,
        DerivMode::Bidirectional,
        DerivMode::Auto,
    ] {
        let mut p = problem();
        p.set_deriv_mode(mode).unwrap();
        p.setup().unwrap();
        let t = p.compute_totals().unwrap();
        match &reference {
            None => reference = Some(t),
            Some(r) => assert_eq!(&t, r, "{mode:?}"),
        }
    }
}

#[test]
fn unconverged_newton_is_an_error_not_a_wrong_value() {
    let mut g = Group::new();
    g.add_implicit("quad", Quadratic, &["*"]);
    g.nonlinear_solver(NonlinearSolver::Newton(NewtonOptions {
        max_iter: 1,
        ..Default::default()
    }));
    let mut model = Group::new();
    model.add_group("sub", g, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("a", DesignVar::new());
    p.add_objective("x", Objective::new());
    p.setup().unwrap();
    let e = p.run_model().unwrap_err().to_string();
    assert!(
        e.contains("Newton") && e.contains("sub") && e.contains("did not converge"),
        "{e}"
    );
}
