//! The minimum-time climb with its ODE written as expressions (tables from the CSV data)
//! reaches the Rust ODE's answer on the same grid.

use dymos::grid::GridSpec;
use dymos::{RunSettings, run_problem};
use dymos_model::DerivMode;
use dymos_problems::min_time_climb;

fn t_f(mut oc: dymos::OptimalControlProblem) -> f64 {
    let r = run_problem(&mut oc, &RunSettings::new()).unwrap();
    assert!(r.is_success(), "{}", r.status);
    oc.final_value("phase0", "time").unwrap()
}

#[test]
fn the_expression_form_reaches_the_rust_odes_answer() {
    let grid = GridSpec::gauss_lobatto(15, 3);
    let ode = min_time_climb::expr::expr_ode().unwrap();
    let expr = t_f(min_time_climb::problem_of(
        min_time_climb::phase_with(ode, grid.clone()),
        DerivMode::Auto,
    )
    .unwrap());
    let rust = t_f(min_time_climb::problem(grid, DerivMode::Auto).unwrap());
    // The range (the paper's 321 s; Dymos 1.15.1 on this data 325.26 s, GL 15x3).
    assert!((318.0..=327.0).contains(&expr), "t_f = {expr}");
    // The same model: the tables interpolate the same data by the same methods.
    assert!(
        (expr - rust).abs() < 1e-5 * rust,
        "expressions {expr} vs Rust {rust}"
    );
}
