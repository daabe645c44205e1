//! Forward = reverse = bidirectional totals on a model with a dense row and a dense column.

use dymos_model::*;

const N: usize = 12;

/// y_i = s * x_i^2 + sin(x_i): block diagonal in x, dense in the scalar s.
struct Nodes;
impl AdFunction for Nodes {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(N);
        s.add_input("x", 1);
        s.add_input("s", 1);
        s.add_output("y", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let x = i.scalar("x");
        o.set("y", i.scalar("s") * x * x + x.sin());
    }
}

/// total = sum_i y_i^2 / 2: a dense row.
struct Sum;
impl AdFunction for Sum {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("y", N);
        s.add_output("total", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set(
            "total",
            i["y"].iter().fold(D::from(0.0), |a, &y| a + y * y * 0.5),
        );
    }
}

fn problem(mode: DerivMode) -> Problem {
    let x0: Vec<f64> = (0..N).map(|k| 0.3 + 0.1 * k as f64).collect();
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new()
            .with_output("x", &x0, None)
            .with_output("s", &[1.5], None),
        &["*"],
    );
    // The scalar s is broadcast to every node by repeated source indices.
    model.add_ad("nodes", Nodes, &["x", "y"]);
    model.connect_indices("s", "nodes.s", vec![0; N]);
    model.add_ad("sum", Sum, &["*"]);
    let mut p = Problem::new(model);
    p.set_deriv_mode(mode).unwrap();
    p.add_design_var("x", DesignVar::new());
    p.add_design_var("s", DesignVar::new());
    p.add_objective("total", Objective::new());
    p.add_constraint("y", Constraint::new().upper(10.0));
    p
}

#[test]
fn all_modes_agree_and_match_finite_differences() {
    let mut reference: Option<Vec<Vec<f64>>> = None;
    let modes = [
        DerivMode::Fwd,
        DerivMode::Rev,
        DerivMode::FwdUncolored,
        DerivMode::RevUncolored,
        DerivMode::Bidirectional,
        DerivMode::Auto,
    ];
    for mode in modes {
        let mut p = problem(mode);
        p.setup().unwrap();
        p.run_model().unwrap();
        let c = p.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-5, "{mode:?}: {}", c.max_rel_err);
        let t = c.computed;
        if let Some(r) = &reference {
            for (a, b) in t.iter().flatten().zip(r.iter().flatten()) {
                assert!(
                    (a - b).abs() <= 1e-8 * b.abs().max(1.0),
                    "{mode:?}: {a} vs {b}"
                );
            }
        } else {
            reference = Some(t);
        }
    }
}

#[test]
fn colors_reflect_the_dense_row_and_column() {
    // Rows: total (dense) + N constraints y_i (each on x_i and s). Columns: N x's + s.
    let count = |mode| {
        let mut p = problem(mode);
        p.setup().unwrap();
        p.colors().unwrap()
    };
    assert_eq!(count(DerivMode::FwdUncolored), (N + 1, 0));
    assert_eq!(count(DerivMode::RevUncolored), (0, N + 1));
    // The dense row forces N + 1 forward colors; the dense column forces N + 1 reverse colors.
    assert_eq!(count(DerivMode::Fwd), (N + 1, 0));
    assert_eq!(count(DerivMode::Rev), (0, N + 1));
    let (f, r) = count(DerivMode::Bidirectional);
    assert!(f + r <= 3, "bidirectional used {f} + {r}");
}

#[test]
fn exact_hessian_matches_finite_differences() {
    let mut p = problem(DerivMode::Auto);
    p.setup().unwrap();
    p.run_model().unwrap();
    let lambda: Vec<f64> = (0..N).map(|k| 0.1 * k as f64 - 0.4).collect();
    let c = p.check_hessian(1.3, &lambda, 1e-5).unwrap();
    assert!(c.max_rel_err < 1e-6, "{}", c.max_rel_err);
}
