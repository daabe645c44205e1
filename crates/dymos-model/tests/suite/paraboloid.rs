//! The Paraboloid: min -27.3333 at x = 6.6667, y = -7.3333 (OpenMDAO's first tutorial).

use dymos_model::*;
use dymos_nlp::{NlpSettings, Status, default_solver};

#[test]
fn paraboloid_minimum() {
    let mut model = Group::new();
    model.add_ad("parab", dymos_problems::paraboloid::Paraboloid, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(-50.0, 50.0));
    p.add_design_var("y", DesignVar::new().bounds(-50.0, 50.0));
    p.add_objective("f_xy", Objective::new());
    p.setup().unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.status(), Status::Optimal);
    assert_eq!(r.hessian, HessianSource::Exact);
    // Closed form: grad = 0 gives x = 20/3, y = -22/3, f = -82/3.
    assert!((r.objective + 82.0 / 3.0).abs() < 1e-6, "{}", r.objective);
    assert!((p.get_val("x").unwrap()[0] - 20.0 / 3.0).abs() < 1e-5);
    assert!((p.get_val("y").unwrap()[0] + 22.0 / 3.0).abs() < 1e-5);
}

#[test]
fn paraboloid_constrained_with_scaling() {
    // OpenMDAO's constrained paraboloid: x - y >= -15 ... here c = x + y = 0 with scaling;
    // closed form: minimize f on x = -y: f(x) = (x-3)^2 - x^2 + (4-x)^2 - 3 -> x = 7, f = -27.
    struct Con;
    impl AdFunction for Con {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("x", 1);
            s.add_input("y", 1);
            s.add_output("c", 1);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            o.set("c", i.scalar("x") + i.scalar("y"));
        }
    }
    let mut model = Group::new();
    model
        .add_ad("parab", dymos_problems::paraboloid::Paraboloid, &["*"])
        .add_ad("con", Con, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(-50.0, 50.0).refs(0.0, 10.0));
    p.add_design_var("y", DesignVar::new().bounds(-50.0, 50.0).refs(-5.0, 5.0));
    p.add_objective("f_xy", Objective::new().scaler(0.1));
    p.add_constraint("c", Constraint::equals(0.0).scaler(2.0, 0.0));
    p.setup().unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.status(), Status::Optimal);
    assert!((r.objective + 27.0).abs() < 1e-6, "{}", r.objective);
    assert!((p.get_val("x").unwrap()[0] - 7.0).abs() < 1e-5);
}
