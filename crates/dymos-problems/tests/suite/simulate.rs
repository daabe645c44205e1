//! Explicit simulation confirms the collocation solutions: integrating each solved ODE with
//! Dormand-Prince 5(4) from the solved initial states, with the solved controls, lands on the solution
//! at every node to the transcription's accuracy; a failing ODE returns the partial
//! trajectory and a status.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Loc, Ode, OptimalControlProblem, Phase, SimStatus, SimulateOptions, StateOptions, TimeOptions,
    Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::problem;

/// Segments (of order 5) of a grid on which the brachistochrone is accurate to 1e-6.
const GRID: usize = 10;

fn solved(mut p: OptimalControlProblem) -> OptimalControlProblem {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    p
}

#[test]
fn brachistochrone_simulation_matches_the_solution() {
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        let p = solved(problem(GridSpec::new(t, 10, 3), DerivMode::Auto).unwrap());
        let sim = p.simulate(&SimulateOptions::default()).unwrap();
        let ph = &sim.phases[0];
        assert_eq!(ph.status, SimStatus::Completed, "{t:?}");
        assert_eq!(ph.time.len(), p.timeseries("phase0", "time").unwrap().len());
        let err = sim.max_error();
        assert!(err < 1e-4, "{t:?}: {:?}", ph.max_error);
        // The simulated end point is the problem's (10, 5).
        let x = &ph.states.iter().find(|s| s.0 == "x").unwrap().1;
        assert!((x.last().unwrap() - 10.0).abs() < 1e-3, "{t:?}");
    }
}

/// Issue 6's acceptance: with the integrator given a relative tolerance of 1e-6, the
/// simulation lands on the solution's final states within relative 1e-6, on a grid whose
/// own discretization error is below that (Radau and Gauss-Lobatto, `GRID` segments of
/// order 5; the test above asserts the 10x3 grid only to 1e-4). Relative to the state's
/// magnitude, at least 1, as `PhaseSimulation::max_error` measures it. Measured: 1e-10
/// (Radau) and 8e-10 (Gauss-Lobatto).
#[test]
fn brachistochrone_final_states_within_the_integrator_tolerance() {
    let opts = SimulateOptions {
        rtol: 1e-6,
        atol: 1e-6,
        ..SimulateOptions::default()
    };
    for t in [Transcription::Radau, Transcription::GaussLobatto] {
        let p = solved(problem(GridSpec::new(t, GRID, 5), DerivMode::Auto).unwrap());
        let sim = p.simulate(&opts).unwrap();
        let ph = &sim.phases[0];
        assert_eq!(ph.status, SimStatus::Completed, "{t:?}");
        for (name, sim_values) in &ph.states {
            let sol = p.timeseries("phase0", name).unwrap();
            let (a, b) = (*sim_values.last().unwrap(), *sol.last().unwrap());
            let rel = (a - b).abs() / b.abs().max(1.0);
            println!("{t:?} {name}: simulated {a}, solution {b}, relative {rel:.2e}");
            assert!(rel <= 1e-6, "{t:?} {name}: simulated {a}, solution {b}");
        }
    }
}

/// The cannonball's simulated states converge to the solution as the grid is refined (the
/// drag-dominated start of the ascent is what a coarse grid gets wrong).
#[test]
fn cannonball_simulation_converges_with_the_grid() {
    let err = |n: usize| {
        let p = solved(
            dymos_problems::cannonball::problem(
                GridSpec::new(Transcription::Radau, n, 3),
                GridSpec::new(Transcription::GaussLobatto, n, 3),
                DerivMode::Auto,
            )
            .unwrap(),
        );
        let sim = p.simulate(&SimulateOptions::default()).unwrap();
        assert_eq!(sim.phases.len(), 2);
        for ph in &sim.phases {
            assert_eq!(ph.status, SimStatus::Completed, "{}", ph.phase);
        }
        sim.max_error()
    };
    let (coarse, fine) = (err(5), err(20));
    assert!(coarse < 1e-2, "{coarse}");
    assert!(
        fine < 1e-4 && fine < coarse / 20.0,
        "5 segments {coarse}, 20 segments {fine}"
    );
}

/// `x' = 1 / (1 - t)`: finite on [0, 1), not at t = 1.
#[derive(Clone)]
struct Blowup;

impl Ode for Blowup {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("time", 1);
        s.add_output("xdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let t = i.scalar("time");
        o.set(
            "xdot",
            (-t + 1.0).recip() * (-t + 1.0).signum() / (-t + 1.0).signum(),
        );
    }
}

#[test]
fn a_failing_ode_returns_a_status_and_the_nodes_reached() {
    let mut ph = Phase::new("p", Blowup, GridSpec::new(Transcription::Radau, 4, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(2.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_objective("x", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, 2.0).unwrap();
    p.problem_mut().run_model().ok();
    let sim = p.simulate(&SimulateOptions::default()).unwrap();
    let s = &sim.phases[0];
    assert!(matches!(s.status, SimStatus::Failed(_)), "{:?}", s.status);
    assert!(
        !s.time.is_empty() && *s.time.last().unwrap() <= 1.0,
        "{:?}",
        s.time
    );
    assert!(sim.max_error().is_infinite());
}

/// A phase whose time runs backward (a negative duration, which Dymos allows when the
/// duration's bounds do) is not simulated into the initial states held constant: the
/// status says why, and the comparison with the solution does not pass.
#[test]
fn a_phase_running_backward_in_time_is_a_failed_simulation_not_constant_states() {
    let mut ph = Phase::new("p", Blowup, GridSpec::new(Transcription::Radau, 4, 3));
    ph.set_time_options(
        TimeOptions::new()
            .fix_duration(true)
            .duration_bounds(-1.0, -0.1)
            .duration(-0.5),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_objective("x", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, -0.5).unwrap();
    p.problem_mut().run_model().unwrap();
    let sim = p.simulate(&SimulateOptions::default()).unwrap();
    let s = &sim.phases[0];
    match &s.status {
        SimStatus::Failed(m) => assert!(m.contains("backward"), "{m}"),
        other => panic!("a backward phase simulated as {other:?}"),
    }
    assert!(sim.max_error().is_infinite());
}
