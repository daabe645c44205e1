//! Hock-Schittkowski problem 71 (IPOPT's example), stated as a model:
//!
//! minimize `x1 x4 (x1 + x2 + x3) + x3` subject to `x1 x2 x3 x4 >= 25`,
//! `x1^2 + x2^2 + x3^2 + x4^2 = 40`, `1 <= x <= 5`, from `x0 = (1, 5, 5, 1)`.
//! Optimum `f = 17.0140173` at `x = (1, 4.743, 3.8211, 1.3794)` (Hock and Schittkowski 1981).

use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary, solve_and_summarize};
use dymos_model::{
    AdFunction, AdSetup, AdVals, AdValsMut, Constraint, DesignVar, Group, IndepVarComp, Objective,
    Problem, Scalar,
};

/// Objective and constraints of HS071 from the vector `x`.
pub struct Hs071Funcs;

impl AdFunction for Hs071Funcs {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 4);
        s.add_output("f", 1);
        s.add_output("prod", 1);
        s.add_output("sumsq", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let x = &i["x"];
        o.set("f", x[0] * x[3] * (x[0] + x[1] + x[2]) + x[2]);
        o.set("prod", x[0] * x[1] * x[2] * x[3]);
        o.set(
            "sumsq",
            x.iter().map(|v| *v * *v).fold(D::from(0.0), |a, b| a + b),
        );
    }
}

/// The HS071 problem.
pub fn problem() -> Problem {
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new().with_output("x", &[1.0, 5.0, 5.0, 1.0], None),
        &["*"],
    );
    model.add_ad("funcs", Hs071Funcs, &["*"]);
    let mut p = Problem::new(model);
    p.add_design_var("x", DesignVar::new().bounds(1.0, 5.0));
    p.add_objective("f", Objective::new());
    p.add_constraint("prod", Constraint::new().lower(25.0));
    p.add_constraint("sumsq", Constraint::equals(40.0));
    p
}

/// The built-in `hs071`.
pub struct Hs071Problem;

impl BuiltinProblem for Hs071Problem {
    fn name(&self) -> &'static str {
        "hs071"
    }
    fn description(&self) -> &'static str {
        "Hock-Schittkowski 71 (IPOPT's example); f = 17.0140173 at x = (1, 4.743, 3.8211, 1.3794)"
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        solve_and_summarize(self.name(), problem(), opts, t0, |p| {
            let x = p.get_val("x")?;
            Ok(vec![
                ("f".into(), p.get_val("f")?[0]),
                ("x1".into(), x[0]),
                ("x2".into(), x[1]),
                ("x3".into(), x[2]),
                ("x4".into(), x[3]),
            ])
        })
    }
}
