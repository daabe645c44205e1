//! The brachistochrone by trapezoidal collocation, assembled from plain model components:
//! a banded, collocation-shaped NLP that exercises the framework at scale (1e3 to 1e5
//! variables) before the pseudospectral transcriptions exist.
//!
//! States `(x, y, v)` and the control `theta` at `n` nodes, the final time `t_f`;
//! `xdot = v sin(theta)`, `ydot = -v cos(theta)`, `vdot = g cos(theta)`; defects
//! `X_{k+1} - X_k - dt/2 (f_k + f_{k+1}) = 0` with `dt = t_f / (n - 1)`; start at
//! `(0, 10, 0)`, end at `x = 10, y = 5`; minimize `t_f`. Known answer `t_f = 1.8016 s`
//! (known-answers.md; 1.801603 at tight tolerance).

use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary, solve_and_summarize};
use dymos_model::{
    AdFunction, AdSetup, AdVals, AdValsMut, Constraint, DesignVar, Group, IndepVarComp, Objective,
    Problem, Scalar,
};

/// Standard gravity, m/s^2.
pub const G: f64 = 9.80665;

/// The brachistochrone ODE at each node.
pub struct Ode {
    /// Number of nodes.
    pub n: usize,
}

impl AdFunction for Ode {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        s.add_input("X", 3);
        s.add_input("theta", 1);
        s.add_output("f", 3);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let v = i["X"][2];
        let th = i.scalar("theta");
        let f = &mut o["f"];
        f[0] = v * th.sin();
        f[1] = -v * th.cos();
        f[2] = th.cos() * G;
    }
}

/// The trapezoidal defects on each interval.
pub struct Defects {
    /// Number of intervals.
    pub m: usize,
}

impl AdFunction for Defects {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.m);
        s.add_input("xa", 3);
        s.add_input("xb", 3);
        s.add_input("fa", 3);
        s.add_input("fb", 3);
        s.add_input("tf", 1);
        s.add_output("defect", 3);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let h = i.scalar("tf") * (0.5 / self.m as f64);
        for k in 0..3 {
            o["defect"][k] = i["xb"][k] - i["xa"][k] - h * (i["fa"][k] + i["fb"][k]);
        }
    }
}

/// The problem with `n` nodes (`4n` variables, `3(n-1) + 2` constraints).
pub fn problem(n: usize) -> Problem {
    let n = n.max(3);
    let m = n - 1;
    // Initial guess: a straight line, theta = 90 deg, t_f = 2.
    let mut x0 = Vec::with_capacity(3 * n);
    for k in 0..n {
        let s = k as f64 / m as f64;
        x0.extend([10.0 * s, 10.0 - 5.0 * s, 9.9 * s]);
    }
    let theta0 = vec![std::f64::consts::FRAC_PI_2; n];
    let mut model = Group::new();
    model.add_ivc(
        "ivc",
        IndepVarComp::new()
            .with_output("X", &x0, None)
            .with_output("theta", &theta0, None)
            .with_output("tf", &[2.0], None),
        &["*"],
    );
    model.add_ad("ode", Ode { n }, &["X", "theta"]);
    model.add_ad("defects", Defects { m }, &["defect"]);
    let first: Vec<usize> = (0..3 * m).collect();
    let next: Vec<usize> = (3..3 * n).collect();
    model.connect_indices("X", "defects.xa", first.clone());
    model.connect_indices("X", "defects.xb", next.clone());
    model.connect_indices("ode.f", "defects.fa", first);
    model.connect_indices("ode.f", "defects.fb", next);
    model.connect_indices("tf", "defects.tf", vec![0; m]);
    let mut p = Problem::new(model);
    p.add_design_var("X", DesignVar::new().indices((3..3 * n).collect()));
    p.add_design_var(
        "theta",
        DesignVar::new().bounds(0.01f64.to_radians(), 179.9f64.to_radians()),
    );
    p.add_design_var("tf", DesignVar::new().bounds(0.5, 10.0));
    p.add_objective("tf", Objective::new());
    p.add_constraint("defect", Constraint::equals(0.0));
    p.add_constraint("X", Constraint::equals(10.0).indices(vec![3 * m]));
    p.add_constraint("X", Constraint::equals(5.0).indices(vec![3 * m + 1]));
    p
}

/// The built-in `brachistochrone-trapezoid`.
pub struct TrapezoidProblem;

impl BuiltinProblem for TrapezoidProblem {
    fn name(&self) -> &'static str {
        "brachistochrone-trapezoid"
    }
    fn description(&self) -> &'static str {
        "brachistochrone by trapezoidal collocation from plain components (banded NLP); t_f = 1.8016 s"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[("nodes", "number of nodes (default 100)")]
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let n: usize = opts.get("nodes", 100)?;
        solve_and_summarize(self.name(), problem(n), opts, t0, |p| {
            let x = p.get_val("X")?;
            let k = x.len() - 3;
            Ok(vec![
                ("t_f".into(), p.get_val("tf")?[0]),
                ("x_f".into(), x[k]),
                ("y_f".into(), x[k + 1]),
                ("v_f".into(), x[k + 2]),
            ])
        })
    }
}
