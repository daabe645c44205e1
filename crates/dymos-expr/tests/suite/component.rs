//! `ExprComponent` in a model outside any trajectory: a sizing expression (the cannonball's
//! mass from its radius) with a design variable, an objective and a constraint; totals
//! against the closed form and finite differences, and the optimum against the closed form.

use dymos_expr::{ExprComponent, ExprErrorKind, Program};
use dymos_model::{Constraint, DesignVar, Group, Objective, Problem};
use dymos_nlp::{NlpSettings, Status, default_solver};
use std::f64::consts::PI;

const RHO: f64 = 7870.0; // steel, kg/m^3

fn sizing() -> ExprComponent {
    let p = Program::builder()
        .input("radius")
        .constant("rho", RHO)
        .output("area", "pi * radius^2")
        .output("mass", "rho * 4/3 * pi * radius^3")
        .build()
        .unwrap();
    ExprComponent::new(p)
        .units("radius", "m")
        .unwrap()
        .units("mass", "kg")
        .unwrap()
        .units("area", "m**2")
        .unwrap()
}

fn problem() -> Problem {
    let mut model = Group::new();
    model.add_ad("size", sizing(), &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("radius", DesignVar::new().bounds(0.01, 1.0));
    p.add_objective("mass", Objective::new());
    p.add_constraint("area", Constraint::new().lower(0.05));
    p.setup().unwrap();
    p
}

#[test]
fn totals_match_the_closed_form_and_finite_differences() {
    let mut p = problem();
    let r = 0.1;
    p.set_val("radius", &[r]).unwrap();
    p.run_model().unwrap();
    assert!((p.get_val("mass").unwrap()[0] - RHO * 4.0 / 3.0 * PI * r.powi(3)).abs() < 1e-12);
    let t = p.compute_totals().unwrap();
    // Rows: the objective, then the constraint; one column (radius).
    let dm = 4.0 * PI * RHO * r * r;
    let da = 2.0 * PI * r;
    assert!((t[0][0] - dm).abs() < 1e-10 * dm, "{}", t[0][0]);
    assert!((t[1][0] - da).abs() < 1e-14, "{}", t[1][0]);
    let c = p.check_totals(1e-6).unwrap();
    assert!(c.max_rel_err < 1e-7, "{c:?}");
}

#[test]
fn the_lightest_ball_of_a_given_area_is_found() {
    let mut p = problem();
    p.set_val("radius", &[0.5]).unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.status(), Status::Optimal);
    // The area bound is active: r = sqrt(0.05 / pi).
    let radius = p.get_val("radius").unwrap()[0];
    assert!((radius - (0.05 / PI).sqrt()).abs() < 1e-7, "{radius}");
}

#[test]
fn units_are_checked_by_name_and_by_parsing() {
    let p = Program::builder()
        .input("radius")
        .output("mass", "radius^3")
        .build()
        .unwrap();
    let e = ExprComponent::new(p.clone())
        .units("raduis", "m")
        .unwrap_err();
    assert!(
        matches!(e.kind, ExprErrorKind::UnknownName { ref suggestions, .. } if suggestions == &["radius"])
    );
    let e = ExprComponent::new(p)
        .units("mass", "kilogramz")
        .unwrap_err();
    assert!(
        matches!(e.kind, ExprErrorKind::BadUnits { ref name, .. } if name == "mass"),
        "{e}"
    );
}

#[test]
fn a_component_at_several_nodes_evaluates_each() {
    let p = Program::builder()
        .input("x")
        .input_array("r", 2)
        .output("y", "x * r[0] + r[1]^2")
        .build()
        .unwrap();
    let mut model = Group::new();
    model.add_ad("c", ExprComponent::new(p).nodes(3), &["*"]);
    let mut prob = Problem::new(model);
    prob.add_design_var("x", DesignVar::new());
    prob.add_objective("y", Objective::new().index(2));
    prob.setup().unwrap();
    prob.set_val("x", &[1.0, 2.0, 3.0]).unwrap();
    prob.set_val("r", &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]).unwrap();
    prob.run_model().unwrap();
    assert_eq!(
        prob.get_val("y").unwrap(),
        [1.0 + 4.0, 6.0 + 16.0, 15.0 + 36.0]
    );
}
