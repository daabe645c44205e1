//! Simulation of a stiff phase: x' = -k (x - sin t) + cos t with k = 1e4 and x(0) = 0,
//! whose solution is x = sin t (the slow manifold; every other solution decays to it with
//! time constant 1/k). An explicit Runge-Kutta method needs steps of about 3/k everywhere;
//! the implicit BDF method follows the smooth solution with far fewer evaluations.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    ControlOptions, Loc, Ode, OptimalControlProblem, Phase, SimMethod, SimStatus, SimulateOptions,
    StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};

const K: f64 = 1e4;

#[derive(Clone)]
struct Stiff;

impl Ode for Stiff {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("time", 1);
        s.add_input("x", 1);
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.add_output("Jdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (t, x, u) = (i.scalar("time"), i.scalar("x"), i.scalar("u"));
        o.set("xdot", (x - t.sin()) * (-K) + t.cos());
        o.set("Jdot", u * u);
    }
}

#[test]
fn bdf_simulates_a_stiff_phase_with_far_fewer_evaluations() {
    let mut ph = Phase::new("p", Stiff, GridSpec::new(Transcription::Radau, 10, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(2.0));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("J", StateOptions::new("Jdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new());
    ph.add_objective("J", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, 2.0).unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);

    let mut evals = Vec::new();
    for method in [SimMethod::Dopri5, SimMethod::Bdf] {
        let opts = SimulateOptions {
            rtol: 1e-8,
            atol: 1e-10,
            method,
        };
        let sim = p.simulate(&opts).unwrap();
        let ph = &sim.phases[0];
        assert_eq!(ph.status, SimStatus::Completed, "{method:?}");
        let x = &ph.states.iter().find(|s| s.0 == "x").unwrap().1;
        // Against the closed form, not against our collocation solution.
        let worst = ph
            .time
            .iter()
            .zip(x)
            .fold(0.0f64, |m, (t, x)| m.max((x - t.sin()).abs()));
        println!(
            "{method:?}: {} evaluations, largest error {worst:.2e}",
            ph.evaluations
        );
        assert!(worst < 1e-6, "{method:?}: error {worst:.3e}");
        evals.push(ph.evaluations);
    }
    assert!(
        evals[1] * 10 < evals[0],
        "Bdf {} vs Dopri5 {} evaluations",
        evals[1],
        evals[0]
    );
}
