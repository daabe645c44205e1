//! A faulty ODE named (issue 14): an ODE whose `compute` returns NaN or an infinity at one
//! node, or panics there, ends in a failed status whose result names the phase, the ODE
//! variable, the node and its time, and keeps the failed solve's point.
//!
//! The faulty node is chosen by its time on the grid (the duration is fixed, so every
//! iterate has the same node times): the expected node index is where that time sits in
//! the phase's timeseries, read before the solve.

use dymos::prelude::*;
use dymos::run::{OdeFault, Recovery};
use dymos_model::{FaultKind, FaultVar};

/// What goes wrong at the node whose time is `at`.
#[derive(Clone, Copy, Debug)]
enum Fault {
    Nan,
    Inf,
    Panic,
}

/// The double integrator `x' = v`, `v' = u` with `vdot` faulty at time `at`.
#[derive(Clone)]
struct Faulty {
    fault: Fault,
    at: f64,
}

impl Ode for Faulty {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1).units("m/s");
        s.add_input("u", 1).units("m/s**2");
        // Not a node time at the set-up's trial evaluation (at the declared defaults).
        s.add_input("time", 1).units("s").val(&[-1.0]);
        s.add_output("xdot", 1).units("m/s");
        s.add_output("vdot", 1).units("m/s**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i["v"][0]);
        let hit = (i["time"][0].re() - self.at).abs() < 1e-12;
        let vdot = match (hit, self.fault) {
            (false, _) => i["u"][0],
            (true, Fault::Nan) => i["u"][0] * D::from(f64::NAN),
            (true, Fault::Inf) => i["u"][0] + D::from(f64::INFINITY),
            (true, Fault::Panic) => panic!("the user's compute failed at t = {}", self.at),
        };
        o.set("vdot", vdot);
    }
}

/// Phase `go` over a fixed second from t = 0 on `grid`, with the fault at the time of
/// `node`: the problem and that time, `(1 + tau) / 2` of the node's phase tau on the grid.
fn problem(grid: GridSpec, fault: Fault, node: usize) -> (OptimalControlProblem, f64) {
    let at = 0.5 * (1.0 + grid.build().unwrap().node_ptau()[node]);
    let build = |at: f64| {
        let mut ph = Phase::new("go", Faulty { fault, at }, grid.clone());
        ph.set_time_options(
            TimeOptions::new()
                .fix_initial(true)
                .fix_duration(true)
                .duration(1.0)
                .units("s"),
        );
        ph.add_state("x", StateOptions::new("xdot").units("m").fix_initial(true));
        ph.add_state(
            "v",
            StateOptions::new("vdot").units("m/s").fix_initial(true),
        );
        ph.add_control("u", ControlOptions::new().units("m/s**2").bounds(-1.0, 1.0));
        ph.add_objective("x", Loc::Final, -1.0);
        ph.set_linear_guess("x", &[0.0], &[0.5]);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        OptimalControlProblem::new(traj, DerivMode::Auto)
    };
    (build(at).expect("set up"), at)
}

/// Solve once (recovery would only repeat the failure) and return the result.
fn solve(oc: &mut OptimalControlProblem) -> RunResult {
    let settings = RunSettings::new().recovery(Recovery::Off);
    dymos::run_problem(oc, &settings).expect("a failed solve is a status, not an error")
}

/// The fault of `r`, checked against the expected phase, node, time and variable.
fn check(r: &RunResult, node: usize, t: f64, var: FaultVar) -> &OdeFault {
    assert!(!r.is_success(), "a faulty ODE solved to {}", r.status);
    let f = r.fault.as_ref().unwrap_or_else(|| {
        panic!(
            "status {} without a fault; message: {}",
            r.status, r.message
        )
    });
    assert_eq!(f.phase, "go");
    assert_eq!(f.node, node, "{f}");
    assert_eq!(f.var, var, "{f}");
    let ft = f.time.unwrap_or_else(|| panic!("no time in {f}"));
    assert!((ft - t).abs() < 1e-12, "t = {ft}, expected {t}");
    f
}

#[test]
fn a_nan_output_names_the_phase_the_output_the_node_and_its_time() {
    let node = 5;
    let (mut oc, t) = problem(GridSpec::radau(3, 3), Fault::Nan, node);
    let guess = oc.timeseries("go", "x").unwrap();
    let r = solve(&mut oc);
    let f = check(&r, node, t, FaultVar::Output("vdot".into()));
    assert_eq!(f.kind, FaultKind::NaN);
    let text = f.to_string();
    assert!(
        text.starts_with(&format!(
            "phase 'go': ODE output 'vdot' is NaN at node {node} (t = "
        )) && text.ends_with(" s)"),
        "{text}"
    );
    // The failed solve's status and its best point: no point could be evaluated, so the
    // guess itself.
    assert_eq!(r.status, Status::EvaluationError);
    assert_eq!(r.column("go.x").unwrap(), guess.as_slice());
}

#[test]
fn an_infinite_output_at_a_gauss_lobatto_collocation_node_names_the_phase_node() {
    // Gauss-Lobatto 3x3: nodes 3, 4, 5 are the second segment; node 4 is its collocation
    // node, evaluated by the second ODE instance (its node 1).
    let node = 4;
    let (mut oc, t) = problem(GridSpec::gauss_lobatto(3, 3), Fault::Inf, node);
    let r = solve(&mut oc);
    let f = check(&r, node, t, FaultVar::Output("vdot".into()));
    assert_eq!(f.kind, FaultKind::Infinite(f64::INFINITY));
    assert!(
        f.to_string().contains("ODE output 'vdot' is inf at node 4"),
        "{f}"
    );
}

#[test]
fn a_panic_in_compute_names_the_node_and_the_panic() {
    let node = 2;
    let (mut oc, t) = problem(GridSpec::radau(3, 3), Fault::Panic, node);
    let r = solve(&mut oc);
    let f = check(&r, node, t, FaultVar::Function);
    let FaultKind::Panic(msg) = &f.kind else {
        panic!("not a panic: {f}");
    };
    assert!(msg.contains("the user's compute failed"), "{msg}");
    let text = f.to_string();
    assert!(
        text.starts_with("phase 'go': the ODE's compute panicked at node 2 (t = "),
        "{text}"
    );
}

#[test]
fn a_healthy_solve_has_no_fault() {
    // The same ODE with the fault at a time no node has: u = 1 throughout, x(1) = 1/2.
    let mut ph = Phase::new(
        "go",
        Faulty {
            fault: Fault::Nan,
            at: -1.0,
        },
        GridSpec::radau(3, 3),
    );
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(1.0),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
    ph.add_objective("x", Loc::Final, -1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    let r = solve(&mut oc);
    assert!(r.is_success(), "{}", r.status);
    assert!(r.fault.is_none());
    assert!((r.objective - 0.5).abs() < 1e-7, "x(1) = {}", r.objective);
}
