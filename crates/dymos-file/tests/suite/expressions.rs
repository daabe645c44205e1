//! Expressions of the phase's variables in a problem file: a boundary constraint, the
//! objective and an extra timeseries output written as equations (`q = EXPR`), as Dymos'
//! `add_boundary_constraint("r = sqrt(x**2 + y**2)", ...)` accepts them.
//!
//! The brachistochrone with `x_f` left free and the final radius `sqrt(x^2 + y^2)` held at
//! `sqrt(125)` (with `y_f = 5` fixed, so `x_f = 10`) is the original problem: t_f = 1.801603
//! s (the cycloid through (10, 5), by bisection); the objective `t2 = 2 * time` then has the
//! value 2 t_f, and `q = 0.5 * v**2` equals half the square of the speed at every node.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

/// The brachistochrone example with the expressions above.
fn with_expressions() -> String {
    let text = example_text("brachistochrone.toml");
    let text = mutate(
        &text,
        "fix_initial = true\nfix_final = true\nguess = [0.0, 10.0]",
        "fix_initial = true\nguess = [0.0, 10.0]",
    );
    let text = mutate(
        &text,
        "name = \"phase0.time\"",
        "name = \"phase0.t2 = 2 * time\"",
    );
    let extra = "\n[[phase.boundary_constraints]]\nname = \"r = sqrt(x**2 + y**2)\"\nloc = \"final\"\nequals = 11.180339887498949\n\n[[phase.timeseries_outputs]]\nname = \"q = 0.5 * v**2\"\nunits = \"m**2/s**2\"\n";
    mutate(&text, "\n[objective]", &format!("{extra}\n[objective]"))
}

#[test]
fn constraint_objective_and_timeseries_expressions_solve_to_the_known_answer() {
    let text = with_expressions();
    let f = ProblemFile::parse(&text, &example("brachistochrone.toml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let settings = f.run_settings().expect("settings");
    let r = dymos::run_problem(&mut oc, &settings).expect("the solve runs");
    assert!(r.status.is_success(), "{}", r.status);
    let tf = oc.final_value("phase0", "time").unwrap();
    assert!((tf - 1.801603).abs() < 1e-5, "t_f = {tf}");
    assert!(
        (r.objective - 2.0 * tf).abs() < 1e-6 * tf,
        "objective {}",
        r.objective
    );
    let xf = oc.final_value("phase0", "x").unwrap();
    assert!((xf - 10.0).abs() < 1e-6, "x_f = {xf}");
    let v = oc.timeseries("phase0", "v").unwrap();
    let q = oc.timeseries("phase0", "q").unwrap();
    assert_eq!(v.len(), q.len());
    for (v, q) in v.iter().zip(&q) {
        assert!(
            (q - 0.5 * v * v).abs() < 1e-12 * (1.0 + q.abs()),
            "q {q} v {v}"
        );
    }
}

#[test]
fn an_unknown_name_in_a_constraint_expression_is_named_at_its_key() {
    let text = mutate(
        &with_expressions(),
        "sqrt(x**2 + y**2)",
        "sqrt(x**2 + yy**2)",
    );
    let e = refused("brachistochrone.toml", &text, &[]);
    let line = line_of(&text, "[[phase.boundary_constraints]]");
    names(
        &e,
        "brachistochrone.toml",
        line,
        &["boundary_constraints", "yy", "'y'"],
    );
}

#[test]
fn a_syntax_error_in_a_timeseries_expression_is_named_at_its_key() {
    let text = mutate(&with_expressions(), "0.5 * v**2", "0.5 * * v");
    let e = refused("brachistochrone.toml", &text, &[]);
    let line = line_of(&text, "[[phase.timeseries_outputs]]");
    names(
        &e,
        "brachistochrone.toml",
        line,
        &["timeseries_outputs", "q = 0.5 * * v"],
    );
}
