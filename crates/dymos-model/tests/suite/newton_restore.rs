//! `NewtonOptions::restore_on_failure`: a failed Newton solve puts the group's outputs back
//! at the last solution (and still reports the failure), so the next solve starts there
//! instead of from where the failed one stopped.

use dymos_model::*;

/// R(x) = x^2 - c, x bounded below by 0.5: a root sqrt(c) for c >= 0.25, none for c < 0.
struct SquareRoot;
impl ImplicitComponent for SquareRoot {
    fn setup(&mut self, s: &mut ComponentSetup) {
        s.add_input("c", 1).val(&[4.0]);
        s.add_output("x", 1).val(&[3.0]).lower(0.5);
        s.declare_partials("x", "*");
    }
    fn apply_nonlinear(&mut self, i: &Vals, o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        let x = o.scalar("x");
        r["x"][0] = x * x - i.scalar("c");
        Ok(())
    }
    fn linearize(&mut self, _i: &Vals, o: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        p.set("x", "c", &[-1.0]);
        p.set("x", "x", &[2.0 * o.scalar("x")]);
        Ok(())
    }
}

fn problem(restore: bool) -> Problem {
    let mut g = Group::new();
    g.add_implicit("sqrt", SquareRoot, &["*"]);
    g.nonlinear_solver(NonlinearSolver::Newton(NewtonOptions {
        restore_on_failure: restore,
        ..Default::default()
    }));
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new().with_output("c", &[4.0], None),
        &["*"],
    );
    model.add_group("sub", g, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("c", DesignVar::new());
    p.add_objective("x", Objective::new());
    p.setup().unwrap();
    p
}

/// Solve at c = 4 (x = 2), fail at c = -1 (no root: Newton heads for x = 0 and stops at
/// the bound 0.5), and return x after the failure.
fn x_after_a_failure(restore: bool) -> f64 {
    let mut p = problem(restore);
    p.run_model().unwrap();
    let x = p.get_val("x").unwrap()[0];
    assert!((x - 2.0).abs() < 1e-10, "{x}");
    p.set_val("c", &[-1.0]).unwrap();
    let e = p.run_model().unwrap_err().to_string();
    assert!(e.contains("Newton") && e.contains("sub"), "{e}");
    p.get_val("x").unwrap()[0]
}

#[test]
fn a_failed_solve_leaves_the_last_solution_and_still_fails() {
    let converged = {
        let mut p = problem(true);
        p.run_model().unwrap();
        p.get_val("x").unwrap()[0]
    };
    // With the option, the outputs are the last solution, bit for bit.
    assert_eq!(x_after_a_failure(true), converged);
    // Without it, the failed solve's last iterate stays (near the bound).
    let left = x_after_a_failure(false);
    assert!((left - 2.0).abs() > 0.5, "{left}");
}
