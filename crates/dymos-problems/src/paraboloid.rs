//! OpenMDAO's Paraboloid: `f = (x-3)^2 + xy + (y+4)^2 - 3`, minimum -82/3 at
//! `x = 20/3, y = -22/3` (from grad f = 0).

use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary, solve_and_summarize};
use dymos_model::{
    AdFunction, AdSetup, AdVals, AdValsMut, DesignVar, Group, Objective, Problem, Scalar,
};

/// The paraboloid function as a dual-number component.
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

/// The optimization problem: minimize `f_xy` over `x, y` in [-50, 50].
pub fn problem() -> Problem {
    let mut model = Group::new();
    model.add_ad("parab", Paraboloid, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(-50.0, 50.0));
    p.add_design_var("y", DesignVar::new().bounds(-50.0, 50.0));
    p.add_objective("f_xy", Objective::new());
    p
}

/// The built-in `paraboloid`.
pub struct ParaboloidProblem;

impl BuiltinProblem for ParaboloidProblem {
    fn name(&self) -> &'static str {
        "paraboloid"
    }
    fn description(&self) -> &'static str {
        "OpenMDAO's paraboloid; minimum -27.3333 at x = 6.6667, y = -7.3333"
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        solve_and_summarize(self.name(), problem(), opts, t0, |p| {
            Ok(vec![
                ("x".into(), p.get_val("x")?[0]),
                ("y".into(), p.get_val("y")?[0]),
                ("f_xy".into(), p.get_val("f_xy")?[0]),
            ])
        })
    }
}
