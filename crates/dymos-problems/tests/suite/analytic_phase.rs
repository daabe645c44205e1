//! Analytic phases (Dymos' `AnalyticPhase`): the states are outputs of a closed-form
//! solution of time and parameters, with the constraints, objective, timeseries and
//! boundary balances of any phase.
//!
//! Checked against Dymos' own example (`test_analytic_phase.py`: y = (t + 1)^2 - y0 e^t
//! solves y' = y - t^2 + 1), against the collocation solution of the same optimal control
//! problem posed as an ODE (a drag-free lob, maximum range from a height), against the closed
//! forms, against finite differences, and the refusals.

use dymos::grid::GridSpec;
use dymos::{
    Bound, BoundaryBalance, ControlOptions, DymosError, Loc, Ode, OptimalControlProblem,
    ParameterOptions, Phase, SimulateOptions, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};

const G: f64 = 9.80665;
const V0: f64 = 100.0;
const H0: f64 = 100.0;

/// Dymos' `SimpleIVPSolution`: `y = t^2 + 2 t + 1 - y0 e^t`.
#[derive(Clone, Default)]
struct SimpleIvp;

impl Ode for SimpleIvp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("t", 1);
        s.add_input("y0", 1);
        s.add_output("y", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (t, y0) = (i.scalar("t"), i.scalar("y0"));
        o.set("y", t * t + t * 2.0 + 1.0 - y0 * t.exp());
    }
}

/// Dymos' `test_simple_ivp`: 10 nodes on [0, 2] s, y0 = 0.5; the timeseries is the solution
/// at the LGL nodes, and the solution's initial value 1 - y0 and its ODE
/// y' = y - t^2 + 1 hold (checked by the closed form of y', not the component's formula).
#[test]
fn dymos_simple_ivp_matches_its_solution_at_the_nodes() {
    let mut ph = Phase::new("phase", SimpleIvp, GridSpec::analytic(10));
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .target("t")
            .units("s"),
    );
    ph.add_state("y", StateOptions::new("y"));
    // Free, so that the problem has a design variable; only the model is run here.
    ph.add_parameter("y0", ParameterOptions::new(&[0.5]).opt(true));
    ph.add_objective("y", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("phase", 0.0, 2.0).unwrap();
    p.problem_mut().run_model().unwrap();
    let t = p.timeseries("phase", "time").unwrap();
    let y = p.timeseries("phase", "y").unwrap();
    assert_eq!(t.len(), 10);
    assert!(t[0] == 0.0 && (t[9] - 2.0).abs() < 1e-15);
    // The nodes are the LGL nodes of [0, 2]: t = 1 + tau, with tau_1 = -0.9195339081664589
    // (the first interior root of P_9', a table value).
    assert!(
        (t[1] - (1.0 - 0.919_533_908_166_458_9)).abs() < 1e-14,
        "{}",
        t[1]
    );
    for (tk, yk) in t.iter().zip(&y) {
        let exact = (tk + 1.0).powi(2) - 0.5 * tk.exp();
        assert!((yk - exact).abs() < 1e-13, "y({tk}) = {yk}, {exact}");
    }
    assert!((y[0] - 0.5).abs() < 1e-15);
}

/// The lob as a closed form: `x = v0 cos(theta) t`, `y = H0 + v0 sin(theta) t - g t^2 / 2`.
#[derive(Clone, Default)]
struct LobSolution;

impl Ode for LobSolution {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("theta", 1);
        s.add_input("v0", 1);
        s.add_input("time", 1);
        s.add_output("x", 1);
        s.add_output("y", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (th, v, t) = (i.scalar("theta"), i.scalar("v0"), i.scalar("time"));
        o.set("x", v * th.cos() * t);
        o.set("y", v * th.sin() * t - t * t * (0.5 * G) + H0);
    }
}

/// The same lob as an ODE: `x' = v0 cos(theta)`, `y' = v0 sin(theta) - g t`.
#[derive(Clone, Default)]
struct LobOde;

impl Ode for LobOde {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("theta", 1);
        s.add_input("v0", 1);
        s.add_input("time", 1);
        s.add_output("xdot", 1);
        s.add_output("ydot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (th, v, t) = (i.scalar("theta"), i.scalar("v0"), i.scalar("time"));
        o.set("xdot", v * th.cos());
        o.set("ydot", v * th.sin() - t * G);
    }
}

fn time_options() -> TimeOptions {
    TimeOptions::new()
        .fix_initial(true)
        .duration_bounds(1.0, 100.0)
        .unitless()
}

/// Maximum range over the launch angle, landing (y = 0) by a final boundary constraint.
fn common<O: dymos::OdeSystem>(ph: &mut Phase<O>) {
    ph.set_time_options(time_options());
    ph.add_parameter("theta", ParameterOptions::new(&[0.3]).optimize(0.05, 1.5));
    ph.add_parameter("v0", ParameterOptions::new(&[V0]));
    ph.add_objective("x", Loc::Final, -0.01);
}

fn analytic_phase(nodes: usize) -> Phase<LobSolution> {
    let mut ph = Phase::new("lob", LobSolution, GridSpec::analytic(nodes));
    common(&mut ph);
    ph.add_state("x", StateOptions::new("x"));
    ph.add_state("y", StateOptions::new("y"));
    ph
}

/// Solve at tight tolerance; `guess` gives the collocation states their initial values
/// (fixed there: x(0) = 0, y(0) = H0); the analytic phase needs none.
fn solve<O: dymos::OdeSystem + 'static>(ph: Phase<O>, guess: bool) -> OptimalControlProblem {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("lob", 0.0, 10.0).unwrap();
    if guess {
        p.set_linear_guess("lob", "x", &[0.0], &[1000.0]).unwrap();
        p.set_linear_guess("lob", "y", &[H0], &[0.0]).unwrap();
    }
    let s = NlpSettings {
        tol: 1e-10,
        ..NlpSettings::default()
    };
    let r = p.run_driver(&*default_solver(), &s).unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    p
}

fn last(p: &OptimalControlProblem, name: &str) -> f64 {
    *p.timeseries("lob", name).unwrap().last().unwrap()
}

/// The analytic phase and the Radau collocation of the same problem reach the same range
/// (within 1e-6; both within 1e-8 of the closed form `(v0 / g) sqrt(v0^2 + 2 g H0)`) and
/// the same flight time.
#[test]
fn maximum_range_matches_the_collocation_solution() {
    let mut a = analytic_phase(10);
    a.add_boundary_constraint("y", Loc::Final, Bound::equals(0.0), None);
    let a = solve(a, false);
    let mut c = Phase::new("lob", LobOde, GridSpec::radau(5, 3));
    common(&mut c);
    c.add_state("x", StateOptions::new("xdot").fix_initial(true));
    c.add_state("y", StateOptions::new("ydot").fix_initial(true));
    c.add_boundary_constraint("y", Loc::Final, Bound::equals(0.0), None);
    let c = solve(c, true);
    let (ra, rc) = (last(&a, "x"), last(&c, "x"));
    assert!((ra / rc - 1.0).abs() < 1e-6, "analytic {ra}, Radau {rc}");
    let range = V0 / G * (V0 * V0 + 2.0 * G * H0).sqrt();
    assert!(
        (ra / range - 1.0).abs() < 1e-8,
        "analytic {ra}, closed form {range}"
    );
    assert!(
        (rc / range - 1.0).abs() < 1e-8,
        "Radau {rc}, closed form {range}"
    );
    let (ta, tc) = (last(&a, "time"), last(&c, "time"));
    assert!((ta - tc).abs() < 1e-6 * tc, "t_f {ta} vs {tc}");
    assert!(last(&a, "y").abs() < 1e-8);
}

/// A boundary balance on an analytic phase (Dymos lists Analytic among the transcriptions
/// that support it): Newton finds the duration of the arc to y = 0, the closed-form root.
#[test]
fn boundary_balance_on_an_analytic_phase() {
    let theta: f64 = 0.5;
    let mut ph = analytic_phase(5);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y"));
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("lob", 0.0, 10.0).unwrap();
    p.set_parameter("lob", "theta", &[theta]).unwrap();
    p.problem_mut().run_model().unwrap();
    let vy = V0 * theta.sin();
    let t = (vy + (vy * vy + 2.0 * G * H0).sqrt()) / G;
    assert!((last(&p, "time") - t).abs() < 1e-10 * t);
}

/// The totals (range and landing height against the angle and the duration) match
/// central finite differences, and so does the Hessian of the Lagrangian.
#[test]
fn totals_and_hessian_match_finite_differences() {
    let mut ph = analytic_phase(6);
    ph.add_boundary_constraint("y", Loc::Final, Bound::equals(0.0), None);
    ph.add_path_constraint("y", Bound::lower(-1e3));
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_time("lob", 0.0, 7.0).unwrap();
    let p = oc.problem_mut();
    p.run_model().unwrap();
    let c = p.check_totals(1e-6).unwrap();
    assert!(c.max_rel_err < 1e-6, "totals: {}", c.max_rel_err);
    assert!(
        c.computed[0].iter().all(|v| v.abs() > 1e-3),
        "{:?}",
        c.computed[0]
    );
    let m = p.nlp_size().unwrap().1;
    let lambda: Vec<f64> = (0..m).map(|k| 1.0 - 0.3 * k as f64).collect();
    let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
    assert!(h.max_rel_err < 1e-5, "Hessian: {}", h.max_rel_err);
}

fn refused(e: DymosError, what: &str) {
    match &e {
        DymosError::UnsupportedByTranscription {
            phase,
            option,
            transcription,
            ..
        } => {
            assert_eq!(phase, "lob");
            assert_eq!(*transcription, "analytic");
            assert!(option.contains(what), "{option}");
        }
        other => panic!("expected UnsupportedByTranscription, got {other:?}"),
    }
}

fn build(ph: Phase<LobSolution>) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    OptimalControlProblem::new(traj, DerivMode::Auto)
}

#[test]
fn what_an_analytic_phase_cannot_have_is_refused() {
    let mut ph = analytic_phase(5);
    ph.add_control("u", ControlOptions::new());
    refused(build(ph).err().unwrap(), "control 'u'");
    let mut ph = analytic_phase(5);
    ph.add_state("z", StateOptions::new("x").fix_initial(true));
    refused(build(ph).err().unwrap(), "state 'z'");
    let mut ph = Phase::new("lob", LobSolution, GridSpec::analytic(5));
    ph.set_time_options(time_options());
    ph.add_parameter("theta", ParameterOptions::new(&[0.3]).opt(true));
    ph.add_parameter("v0", ParameterOptions::new(&[V0]).targets(&[]));
    ph.add_state("x", StateOptions::new("x"));
    ph.add_state("v0s", StateOptions::new("x").targets(&["v0"]));
    ph.add_objective("x", Loc::Final, -0.01);
    refused(
        build(ph).err().unwrap(),
        "feeding the solution's input 'v0'",
    );
    let mut ph = analytic_phase(5);
    ph.add_state("w", StateOptions::new("time"));
    refused(build(ph).err().unwrap(), "state 'w' with source 'time'");
    // No rates to integrate, no defects to refine or to estimate costates from.
    let p = build(analytic_phase(5)).unwrap();
    refused(
        p.simulate(&SimulateOptions::default()).err().unwrap(),
        "simulation",
    );
    refused(p.costates("lob").err().unwrap(), "costate");
}
