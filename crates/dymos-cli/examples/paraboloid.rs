//! The README's library example: OpenMDAO's Paraboloid, solved with exact derivatives.
//! `cargo run --release --example paraboloid`

use dymos_model::{
    AdFunction, AdSetup, AdVals, AdValsMut, DesignVar, Group, Objective, Problem, Scalar,
};
use dymos_nlp::{NlpSettings, default_solver};

/// f(x, y) = (x - 3)^2 + xy + (y + 4)^2 - 3, written once for any (dual-number) scalar:
/// its exact first and second derivatives come from the types.
struct Paraboloid;

impl AdFunction for Paraboloid {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1).val(&[3.0]);
        s.add_input("y", 1).val(&[-4.0]);
        s.add_output("f_xy", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (x, y) = (i.scalar("x"), i.scalar("y"));
        o.set("f_xy", (x - 3.0).powi(2) + x * y + (y + 4.0).powi(2) - 3.0);
    }
}

/// Build the problem, solve it, print the optimum.
pub fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut model = Group::new();
    model.add_ad("parab", Paraboloid, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(-50.0, 50.0));
    p.add_design_var("y", DesignVar::new().bounds(-50.0, 50.0));
    p.add_objective("f_xy", Objective::new());
    p.setup()?;
    let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
    let (x, y) = (p.get_val("x")?[0], p.get_val("y")?[0]);
    println!(
        "{}: f = {:.6} at x = {x:.4}, y = {y:.4}",
        r.status(),
        r.objective
    );
    assert!((r.objective + 82.0 / 3.0).abs() < 1e-6);
    Ok(())
}
