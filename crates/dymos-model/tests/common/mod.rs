//! Test models shared by the model tests: the Paraboloid and the Sellar MDA.
#![allow(dead_code)]

use dymos_model::*;

/// OpenMDAO's Paraboloid: f = (x-3)^2 + xy + (y+4)^2 - 3.
pub struct Paraboloid;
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

/// Sellar discipline 1 with hand-written partials: y1 = z1^2 + z2 + x - 0.2 y2.
pub struct SellarDis1;
impl ExplicitComponent for SellarDis1 {
    fn setup(&mut self, s: &mut ComponentSetup) {
        s.add_input("z", 2).val(&[5.0, 2.0]);
        s.add_input("x", 1).val(&[1.0]);
        s.add_input("y2", 1).val(&[1.0]);
        s.add_output("y1", 1).val(&[1.0]);
        s.declare_partials("y1", "*");
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let z = &i["z"];
        o["y1"][0] = z[0] * z[0] + z[1] + i.scalar("x") - 0.2 * i.scalar("y2");
        Ok(())
    }
    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        p.set("y1", "z", &[2.0 * i["z"][0], 1.0]);
        p.set("y1", "x", &[1.0]);
        p.set("y1", "y2", &[-0.2]);
        Ok(())
    }
}

/// Sellar discipline 2 with hand-written partials: y2 = sqrt(|y1|) + z1 + z2.
pub struct SellarDis2;
impl ExplicitComponent for SellarDis2 {
    fn setup(&mut self, s: &mut ComponentSetup) {
        s.add_input("z", 2).val(&[5.0, 2.0]);
        s.add_input("y1", 1).val(&[1.0]);
        s.add_output("y2", 1).val(&[1.0]);
        s.declare_partials("y2", "*");
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let z = &i["z"];
        o["y2"][0] = i.scalar("y1").abs().sqrt() + z[0] + z[1];
        Ok(())
    }
    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let y1 = i.scalar("y1");
        p.set("y2", "y1", &[0.5 * y1.signum() / y1.abs().sqrt()]);
        p.set("y2", "z", &[1.0, 1.0]);
        Ok(())
    }
}

/// Sellar discipline 1 by dual numbers (gives second derivatives).
pub struct SellarDis1Ad;
impl AdFunction for SellarDis1Ad {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("z", 2).val(&[5.0, 2.0]);
        s.add_input("x", 1).val(&[1.0]);
        s.add_input("y2", 1).val(&[1.0]);
        s.add_output("y1", 1).val(&[1.0]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let z = &i["z"];
        o.set("y1", z[0] * z[0] + z[1] + i.scalar("x") - i.scalar("y2") * 0.2);
    }
}

/// Sellar discipline 2 by dual numbers.
pub struct SellarDis2Ad;
impl AdFunction for SellarDis2Ad {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("z", 2).val(&[5.0, 2.0]);
        s.add_input("y1", 1).val(&[1.0]);
        s.add_output("y2", 1).val(&[1.0]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let z = &i["z"];
        o.set("y2", i.scalar("y1").abs().sqrt() + z[0] + z[1]);
    }
}

/// Objective and constraints of the Sellar problem.
pub struct SellarFuncs;
impl AdFunction for SellarFuncs {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("z", 2).val(&[5.0, 2.0]);
        s.add_input("x", 1).val(&[1.0]);
        s.add_input("y1", 1).val(&[1.0]);
        s.add_input("y2", 1).val(&[1.0]);
        s.add_output("obj", 1);
        s.add_output("con1", 1);
        s.add_output("con2", 1);
        s.depends("con1", &["y1"]).depends("con2", &["y2"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (x, y1, y2) = (i.scalar("x"), i.scalar("y1"), i.scalar("y2"));
        o.set("obj", x * x + i["z"][1] + y1 + (-y2).exp());
        o.set("con1", -y1 + 3.16);
        o.set("con2", y2 - 24.0);
    }
}

/// The Sellar MDA problem; `ad` picks the dual-number disciplines.
pub fn sellar(solver: NonlinearSolver, ad: bool) -> Problem {
    let mut cycle = Group::new();
    if ad {
        cycle.add_ad("d1", SellarDis1Ad, &["*"]).add_ad("d2", SellarDis2Ad, &["*"]);
    } else {
        cycle.add_explicit("d1", SellarDis1, &["*"]).add_explicit("d2", SellarDis2, &["*"]);
    }
    cycle.nonlinear_solver(solver);
    let mut model = Group::new();
    model.add_ivc(
        "dv",
        IndepVarComp::new().with_output("x", &[1.0], None).with_output("z", &[5.0, 2.0], None),
        &["*"],
    );
    model.add_group("cycle", cycle, &["*"]);
    model.add_ad("funcs", SellarFuncs, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("z", DesignVar::new().indices(vec![0]).bounds(-10.0, 10.0));
    p.add_design_var("z", DesignVar::new().indices(vec![1]).bounds(0.0, 10.0));
    p.add_design_var("x", DesignVar::new().bounds(0.0, 10.0));
    p.add_objective("obj", Objective::new());
    p.add_constraint("con1", Constraint::new().upper(0.0));
    p.add_constraint("con2", Constraint::new().upper(0.0));
    p
}
