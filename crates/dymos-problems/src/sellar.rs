//! The Sellar MDA (Sellar, Batill and Renaud 1996; OpenMDAO's coupled-solver test): two
//! coupled disciplines `y1 = z1^2 + z2 + x - 0.2 y2`, `y2 = sqrt(y1) + z1 + z2`; minimize
//! `x^2 + z2 + y1 + exp(-y2)` subject to `3.16 - y1 <= 0`, `y2 - 24 <= 0`,
//! `-10 <= z1 <= 10`, `0 <= z2 <= 10`, `0 <= x <= 10`. Optimum 3.18339 at
//! `z = (1.9776, 0), x = 0`.

use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary, solve_and_summarize};
use dymos_model::*;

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
        o.set(
            "y1",
            z[0] * z[0] + z[1] + i.scalar("x") - i.scalar("y2") * 0.2,
        );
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
        cycle
            .add_ad("d1", SellarDis1Ad, &["*"])
            .add_ad("d2", SellarDis2Ad, &["*"]);
    } else {
        cycle
            .add_explicit("d1", SellarDis1, &["*"])
            .add_explicit("d2", SellarDis2, &["*"]);
    }
    cycle.nonlinear_solver(solver);
    let mut model = Group::new();
    model.add_ivc(
        "dv",
        IndepVarComp::new()
            .with_output("x", &[1.0], None)
            .with_output("z", &[5.0, 2.0], None),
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

/// The built-in `sellar`: Newton on the coupled group by default (`solver = newton|nlbgs`),
/// disciplines by dual numbers (`partials = ad`) or hand-written (`partials = analytic`).
pub struct SellarProblem;

impl BuiltinProblem for SellarProblem {
    fn name(&self) -> &'static str {
        "sellar"
    }
    fn description(&self) -> &'static str {
        "Sellar MDA, coupled disciplines under Newton or NLBGS; objective 3.18339 at z = (1.9776, 0), x = 0"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[
            ("mda", "newton|nlbgs (default newton)"),
            ("partials", "ad|analytic (default ad)"),
        ]
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let solver = match opts.get("mda", "newton".to_string())?.as_str() {
            "newton" => NonlinearSolver::newton(),
            "nlbgs" => NonlinearSolver::nlbgs(),
            other => {
                return Err(ProblemError::BadOption {
                    option: "mda".into(),
                    value: other.into(),
                });
            }
        };
        let ad = match opts.get("partials", "ad".to_string())?.as_str() {
            "ad" => true,
            "analytic" => false,
            other => {
                return Err(ProblemError::BadOption {
                    option: "partials".into(),
                    value: other.into(),
                });
            }
        };
        solve_and_summarize(self.name(), sellar(solver, ad), opts, t0, |p| {
            let z = p.get_val("z")?;
            Ok(vec![
                ("obj".into(), p.get_val("obj")?[0]),
                ("z1".into(), z[0]),
                ("z2".into(), z[1]),
                ("x".into(), p.get_val("x")?[0]),
                ("y1".into(), p.get_val("y1")?[0]),
                ("y2".into(), p.get_val("y2")?[0]),
            ])
        })
    }
}
