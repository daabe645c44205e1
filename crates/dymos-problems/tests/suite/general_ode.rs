//! The general ODE path: the brachistochrone ODE as a model group sized by the number of
//! nodes — kinematics with hand-written partials, the acceleration as an implicit component
//! converged by Newton (or with finite-difference partials) — reaches the known answer
//! t_f = 1.8016 s (known-answers.md) on both transcriptions, and its totals through the
//! Newton solver match finite differences of the converged model.

use dymos::OdeModel;
use dymos::grid::{GridSpec, Transcription};
use dymos_model::{
    ComponentSetup, DerivMode, EvalError, ExplicitComponent, Group, ImplicitComponent,
    NonlinearSolver, Partials, Vals, ValsMut,
};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase_with, problem_of};

/// `xdot = v sin(theta)`, `ydot = -v cos(theta)` at `n` nodes, with hand-written diagonal
/// partials (no second derivatives: the NLP falls back to a quasi-Newton Hessian).
struct Kinematics {
    n: usize,
}

impl ExplicitComponent for Kinematics {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        s.add_input("v", n).units("m/s");
        s.add_input("theta", n).units("rad");
        s.add_output("xdot", n).units("m/s");
        s.add_output("ydot", n).units("m/s");
        let d: Vec<usize> = (0..n).collect();
        for of in ["xdot", "ydot"] {
            for wrt in ["v", "theta"] {
                s.declare_partials_sparse(of, wrt, d.clone(), d.clone());
            }
        }
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (v, th) = (&i["v"], &i["theta"]);
        let xd: Vec<f64> = (0..self.n).map(|k| v[k] * th[k].sin()).collect();
        let yd: Vec<f64> = (0..self.n).map(|k| -v[k] * th[k].cos()).collect();
        o.set("xdot", &xd);
        o.set("ydot", &yd);
        Ok(())
    }
    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (v, th) = (&i["v"], &i["theta"]);
        let n = self.n;
        p.set(
            "xdot",
            "v",
            &(0..n).map(|k| th[k].sin()).collect::<Vec<_>>(),
        );
        p.set(
            "xdot",
            "theta",
            &(0..n).map(|k| v[k] * th[k].cos()).collect::<Vec<_>>(),
        );
        p.set(
            "ydot",
            "v",
            &(0..n).map(|k| -th[k].cos()).collect::<Vec<_>>(),
        );
        p.set(
            "ydot",
            "theta",
            &(0..n).map(|k| v[k] * th[k].sin()).collect::<Vec<_>>(),
        );
        Ok(())
    }
}

/// The acceleration as the root of `R = vdot - g cos(theta)`, left to a Newton solver.
struct Acceleration {
    n: usize,
}

impl ImplicitComponent for Acceleration {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        s.add_input("theta", n).units("rad");
        s.add_input("g", n).units("m/s**2");
        s.add_output("vdot", n).units("m/s**2").val(&[1.0]);
        let d: Vec<usize> = (0..n).collect();
        for wrt in ["vdot", "theta", "g"] {
            s.declare_partials_sparse("vdot", wrt, d.clone(), d.clone());
        }
    }
    fn apply_nonlinear(&mut self, i: &Vals, o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        let (th, g, a) = (&i["theta"], &i["g"], &o["vdot"]);
        for k in 0..self.n {
            r["vdot"][k] = a[k] - g[k] * th[k].cos();
        }
        Ok(())
    }
    fn linearize(&mut self, i: &Vals, _o: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (th, g, n) = (&i["theta"], &i["g"], self.n);
        p.set("vdot", "vdot", &vec![1.0; n]);
        p.set(
            "vdot",
            "theta",
            &(0..n).map(|k| g[k] * th[k].sin()).collect::<Vec<_>>(),
        );
        p.set(
            "vdot",
            "g",
            &(0..n).map(|k| -th[k].cos()).collect::<Vec<_>>(),
        );
        Ok(())
    }
}

/// `vdot = g cos(theta)` with partials by finite differences.
struct AccelerationFd {
    n: usize,
}

impl ExplicitComponent for AccelerationFd {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        s.add_input("theta", n).units("rad");
        s.add_input("g", n).units("m/s**2");
        s.add_output("vdot", n).units("m/s**2");
        s.declare_partials_fd("vdot", "theta", 1e-7);
        s.declare_partials_fd("vdot", "g", 1e-7);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (th, g) = (&i["theta"], &i["g"]);
        let a: Vec<f64> = (0..self.n).map(|k| g[k] * th[k].cos()).collect();
        o.set("vdot", &a);
        Ok(())
    }
}

fn ode(implicit: bool) -> OdeModel {
    OdeModel::new(move |n| {
        let mut g = Group::new();
        g.add_explicit("kin", Kinematics { n }, &["*"]);
        if implicit {
            g.add_implicit("acc", Acceleration { n }, &["*"]);
            g.nonlinear_solver(NonlinearSolver::newton());
        } else {
            g.add_explicit("acc", AccelerationFd { n }, &["*"]);
        }
        g
    })
    .input("v", 1, Some("m/s"))
    .input("theta", 1, Some("rad"))
    .input("g", 1, Some("m/s**2"))
    .output("xdot", 1, Some("m/s"))
    .output("ydot", 1, Some("m/s"))
    .output("vdot", 1, Some("m/s**2"))
}

fn solve(t: Transcription, implicit: bool) -> f64 {
    let grid = GridSpec::new(t, 10, 3);
    let mut p = problem_of(phase_with(ode(implicit), grid), DerivMode::Auto).unwrap();
    let settings = NlpSettings {
        max_iter: 300,
        ..Default::default()
    };
    let r = p.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(
        r.solution.status,
        Status::Optimal,
        "{t:?} implicit={implicit}"
    );
    let t_f = p.final_value("phase0", "time").unwrap();
    assert!(
        (t_f - 1.8016).abs() < 1e-3,
        "{t:?} implicit={implicit}: t_f = {t_f}"
    );
    // The end point is where the phase fixed it.
    let x = p.final_value("phase0", "x").unwrap();
    let y = p.final_value("phase0", "y").unwrap();
    assert!(
        (x - 10.0).abs() < 1e-6 && (y - 5.0).abs() < 1e-6,
        "({x}, {y})"
    );
    t_f
}

#[test]
fn group_ode_with_newton_radau() {
    solve(Transcription::Radau, true);
}

#[test]
fn group_ode_with_newton_gauss_lobatto() {
    solve(Transcription::GaussLobatto, true);
}

#[test]
fn group_ode_with_fd_partials() {
    solve(Transcription::Radau, false);
}

#[test]
fn totals_through_newton_match_finite_differences() {
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        let grid = GridSpec::new(t, 4, 3);
        let mut p = problem_of(phase_with(ode(true), grid), DerivMode::Auto).unwrap();
        let m = p.problem_mut();
        m.run_model().unwrap();
        let c = m.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-5, "{t:?}: {}", c.max_rel_err);
        let pc = m.check_partials(1e-6).unwrap();
        assert!(pc.worst_rel() < 1e-5, "{t:?}: {:?}", pc.mismatches(1e-5));
    }
}
