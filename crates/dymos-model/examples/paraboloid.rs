//! The smallest optimization: OpenMDAO's Paraboloid written once as a dual-number function.
//!
//! `cargo run -p dymos-model --example paraboloid`

use dymos_model::{
    AdFunction, AdSetup, AdVals, AdValsMut, DesignVar, Group, Objective, Problem, Scalar,
};
use dymos_nlp::{NlpSettings, default_solver};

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

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut model = Group::new();
    model.add_ad("parab", Paraboloid, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(-50.0, 50.0));
    p.add_design_var("y", DesignVar::new().bounds(-50.0, 50.0));
    p.add_objective("f_xy", Objective::new());
    p.setup()?;
    let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
    println!(
        "status {} after {} iterations",
        r.status(),
        r.solution.iterations
    );
    println!(
        "f = {:.6} at x = {:.6}, y = {:.6}",
        r.objective,
        p.get_val("x")?[0],
        p.get_val("y")?[0]
    );
    Ok(())
}
