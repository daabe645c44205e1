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

/// A discrete Poisson problem `2 x_i - x_{i-1} - x_{i+1} = b_i` with `x_0 = x_{n+1} = 0`:
/// one strongly coupled block of size `n`, larger than the dense-block limit, so the totals
/// go through the global sparse LU.
struct Poisson(usize);
impl ImplicitComponent for Poisson {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.0;
        s.add_input("b", n);
        s.add_output("x", n);
        let (mut r, mut c) = (Vec::new(), Vec::new());
        for i in 0..n {
            for j in i.saturating_sub(1)..(i + 2).min(n) {
                r.push(i);
                c.push(j);
            }
        }
        let vals: Vec<f64> = r
            .iter()
            .zip(&c)
            .map(|(i, j)| if i == j { 2.0 } else { -1.0 })
            .collect();
        s.declare_partials_sparse("x", "x", r, c).val(&vals);
        s.declare_partials_sparse("x", "b", (0..n).collect(), (0..n).collect())
            .val(&vec![-1.0; n]);
    }
    fn apply_nonlinear(&mut self, i: &Vals, o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        let (x, b, n) = (&o["x"], &i["b"], self.0);
        for k in 0..n {
            let l = if k > 0 { x[k - 1] } else { 0.0 };
            let h = if k + 1 < n { x[k + 1] } else { 0.0 };
            r["x"][k] = 2.0 * x[k] - l - h - b[k];
        }
        Ok(())
    }
}

#[test]
fn large_coupled_block_uses_the_sparse_lu_and_matches_the_closed_form() {
    let n = 450;
    let mut g = Group::new();
    g.add_implicit("poisson", Poisson(n), &["*"]);
    g.nonlinear_solver(NonlinearSolver::newton());
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new().with_output("b", &vec![1.0; n], None),
        &["*"],
    );
    model.add_group("sub", g, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("b", DesignVar::new().indices(vec![0, n / 2]));
    p.add_objective("x", Objective::new().index(n / 2));
    p.setup().unwrap();
    p.run_model().unwrap();
    // With b = 1 the solution is x_k = k (n + 1 - k) / 2 for k = 1..n.
    let x = p.get_val("x").unwrap();
    let m = n / 2 + 1;
    assert!(
        (x[n / 2] - (m * (n + 1 - m)) as f64 / 2.0).abs() < 1e-8,
        "{}",
        x[n / 2]
    );
    // dx_m / db_j is the Green's function G(m, j) = min(m, j) (n + 1 - max(m, j)) / (n + 1).
    let t = p.compute_totals().unwrap();
    let green = |a: usize, b: usize| (a.min(b) * (n + 1 - a.max(b))) as f64 / (n + 1) as f64;
    assert!((t[0][0] - green(m, 1)).abs() < 1e-10, "{}", t[0][0]);
    assert!((t[0][1] - green(m, m)).abs() < 1e-10, "{}", t[0][1]);
}
