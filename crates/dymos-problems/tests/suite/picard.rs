//! Picard shooting: the brachistochrone reaches its known answer forward and backward, on
//! CGL and LGL nodes; a free-final-time problem with a closed-form answer; the integral form
//! against closed forms; the NLP's totals and Hessian against finite differences; the
//! simulation lands on the solution; options the transcription cannot honour are refused
//! with a typed error.

use crate::common;
use common::move_to_random_point;
use dymos::grid::{BirkhoffNodes, GridSpec, PicardDirection, PicardSolver};
use dymos::refine::{RefineOptions, SolveInfo, refine};
use dymos::{
    Bound, ControlOptions, DymosError, GridError, Loc, Ode, OptimalControlProblem,
    ParameterOptions, Phase, PolynomialControlOptions, SimStatus, SimulateOptions, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase, problem, problem_of};

/// The known answer (known-answers.md: IPOPT at tight tolerance).
const T_F: f64 = 1.801603;

fn solve(p: &mut OptimalControlProblem) -> usize {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    r.solution.iterations
}

fn last(p: &OptimalControlProblem, name: &str) -> f64 {
    *p.timeseries("phase0", name).unwrap().last().unwrap()
}

fn picard(segments: usize, nodes: usize, kind: BirkhoffNodes, dir: PicardDirection) -> GridSpec {
    GridSpec::picard_shooting(segments, nodes)
        .with_grid_type(kind)
        .with_direction(dir)
        .into()
}

/// The brachistochrone solved on `grid`: t_f within `tol` of the known answer, the end
/// point (10, 5) reached, and the segments joined (a segment's first node is the previous
/// segment's last, by construction).
fn brachistochrone(grid: GridSpec, tol: f64) -> OptimalControlProblem {
    let mut p = problem(grid, DerivMode::Auto).unwrap();
    solve(&mut p);
    let tf = last(&p, "time");
    assert!((tf - T_F).abs() < tol, "t_f = {tf}");
    assert!((last(&p, "x") - 10.0).abs() < 1e-6);
    assert!((last(&p, "y") - 5.0).abs() < 1e-6);
    let (x, y) = (
        p.timeseries("phase0", "x").unwrap(),
        p.timeseries("phase0", "y").unwrap(),
    );
    assert!(x[0].abs() < 1e-9 && (y[0] - 10.0).abs() < 1e-9);
    p
}

/// Dymos' own test (test_brachistochrone_callable_ode_class.py: `PicardShooting(nodes_per_seg=5,
/// num_segments=8, grid_type)` on both node families, t_f = 1.8016, v_f = 9.902 and
/// theta_f = 100.12 deg within 1e-2 relative), and a finer grid within 1e-4 of the tight answer.
#[test]
fn brachistochrone_forward_on_dymos_grid_and_a_fine_grid() {
    for kind in [BirkhoffNodes::Cgl, BirkhoffNodes::Lgl] {
        let p = brachistochrone(picard(8, 5, kind, PicardDirection::Forward), 1e-2 * T_F);
        let (v, th) = (last(&p, "v"), last(&p, "theta"));
        assert!((v / 9.902 - 1.0).abs() < 1e-2, "{kind:?}: v_f = {v}");
        assert!((th / 100.12 - 1.0).abs() < 1e-2, "{kind:?}: theta_f = {th}");
    }
    brachistochrone(
        picard(10, 10, BirkhoffNodes::Cgl, PicardDirection::Forward),
        1e-4,
    );
}

/// Solved backward from the final state (x and y fixed there, the initial point as initial
/// boundary constraints): the same answer.
#[test]
fn brachistochrone_backward() {
    let p = brachistochrone(
        picard(10, 10, BirkhoffNodes::Lgl, PicardDirection::Backward),
        1e-4,
    );
    let v = p.timeseries("phase0", "v").unwrap();
    assert!(v[0].abs() < 1e-7, "v_0 = {}", v[0]);
}

/// `x' = a x`, with `a` a fixed parameter.
#[derive(Clone, Default)]
struct Linear;

impl Ode for Linear {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1);
        s.add_input("a", 1);
        s.add_output("xdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("a") * i.scalar("x"));
    }
}

/// The states of `x' = a x` over `[0, T]` from the design value 1 at the start (forward) or
/// the end (backward), solved by the model alone (no optimization).
fn linear_states(grid: GridSpec, a: f64, duration: f64, forward: bool) -> (Vec<f64>, Vec<f64>) {
    let mut ph = Phase::new("p", Linear, grid);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.1, 10.0),
    );
    let x = StateOptions::new("xdot");
    ph.add_state(
        "x",
        if forward {
            x.fix_initial(true)
        } else {
            x.fix_final(true)
        },
    );
    ph.add_parameter("a", ParameterOptions::new(&[a]));
    ph.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, duration).unwrap();
    p.set_linear_guess("p", "x", &[1.0], &[1.0]).unwrap();
    p.problem_mut().run_model().unwrap();
    (
        p.timeseries("p", "time").unwrap(),
        p.timeseries("p", "x").unwrap(),
    )
}

/// The solved states match the closed form `exp(a (t - t_d))` at every node (to the
/// spectral accuracy of 8 nodes per segment on segments of length 0.5), forward and
/// backward, on both node families and with both solvers.
#[test]
fn integral_form_matches_the_exponential() {
    let (a, duration) = (-1.3, 2.0);
    for kind in [BirkhoffNodes::Cgl, BirkhoffNodes::Lgl] {
        for forward in [true, false] {
            for solver in [PicardSolver::Newton, PicardSolver::GaussSeidel] {
                let dir = if forward {
                    PicardDirection::Forward
                } else {
                    PicardDirection::Backward
                };
                let grid: GridSpec = GridSpec::picard_shooting(4, 8)
                    .with_grid_type(kind)
                    .with_direction(dir)
                    .with_solver(solver)
                    .into();
                let (t, x) = linear_states(grid, a, duration, forward);
                let td = if forward { 0.0 } else { duration };
                for (tk, xk) in t.iter().zip(&x) {
                    let want = (a * (tk - td)).exp();
                    assert!(
                        (xk - want).abs() < 1e-9,
                        "{kind:?} forward={forward} {solver:?}: x({tk}) = {xk}, want {want}"
                    );
                }
            }
        }
    }
}

/// `x'' = u` with the running cost `J' = u^2 / 2`.
#[derive(Clone, Default)]
struct DoubleIntegrator;

impl Ode for DoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1);
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.add_output("vdot", 1);
        s.add_output("jdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let u = i.scalar("u");
        o.set("xdot", i.scalar("v"));
        o.set("vdot", u);
        o.set("jdot", u * u * 0.5);
    }
}

/// Rest to rest over a distance 1 with a free final time, minimizing `T + J(T)`: for a
/// given `T` the least `J` is `6 / T^3` (`u = 6/T^2 - 12 t/T^3`), so the optimum is
/// `T^4 = 18` and the cost `4 T / 3` (the closed form). The optimal states are cubics, but
/// the discrete cost is a quadrature of `u^2` at the nodes, which a control of higher degree
/// and the integral of a rate of higher degree than the nodes carry are not exact, which the
/// optimizer exploits on few nodes (3 segments of 4 nodes: t_f = 2.0558); on 3 segments of
/// 10 nodes the discrete optimum is within 1e-5 of the closed form in t_f and in the cost
/// (measured 2.2e-6 and 3.0e-6, below the closed form as a discretization that can be
/// exploited is).
#[test]
fn free_final_time_double_integrator_reaches_the_closed_form() {
    let t_opt = 18f64.powf(0.25);
    for dir in [PicardDirection::Forward, PicardDirection::Backward] {
        let grid: GridSpec = GridSpec::picard_shooting(3, 10).with_direction(dir).into();
        let mut ph = Phase::new("p", DoubleIntegrator, grid);
        ph.set_time_options(
            TimeOptions::new()
                .fix_initial(true)
                .duration_bounds(0.5, 5.0),
        );
        let forward = dir == PicardDirection::Forward;
        // The end that is a design value is fixed at its guess, the other constrained.
        for (s, rate) in [("x", "xdot"), ("v", "vdot")] {
            let o = StateOptions::new(rate);
            ph.add_state(
                s,
                if forward {
                    o.fix_initial(true)
                } else {
                    o.fix_final(true)
                },
            );
        }
        let (loc, x_end) = if forward {
            (Loc::Final, 1.0)
        } else {
            (Loc::Initial, 0.0)
        };
        ph.add_boundary_constraint("x", loc, Bound::equals(x_end), None);
        ph.add_boundary_constraint("v", loc, Bound::equals(0.0), None);
        let j = StateOptions::new("jdot");
        if forward {
            ph.add_state("J", j.fix_initial(true));
        } else {
            ph.add_state("J", j);
            ph.add_boundary_constraint("J", Loc::Initial, Bound::equals(0.0), None);
        }
        ph.add_control("u", ControlOptions::new());
        ph.add_objective("cost = time + J", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        p.set_time("p", 0.0, 3.0).unwrap();
        p.set_linear_guess("p", "x", &[0.0], &[1.0]).unwrap();
        p.set_linear_guess("p", "v", &[0.0], &[0.0]).unwrap();
        p.set_linear_guess("p", "J", &[0.0], &[0.0]).unwrap();
        p.set_linear_guess("p", "u", &[1.0], &[-1.0]).unwrap();
        let r = p
            .run_driver(&*default_solver(), &NlpSettings::default())
            .unwrap();
        assert_eq!(r.solution.status, Status::Optimal, "{dir:?}");
        let t = p.timeseries("p", "time").unwrap();
        let tf = *t.last().unwrap();
        assert!(
            (tf - t_opt).abs() < 1e-5,
            "{dir:?}: t_f = {tf}, want {t_opt}"
        );
        let cost = tf + p.timeseries("p", "J").unwrap().last().unwrap();
        assert!(
            (cost - 4.0 * t_opt / 3.0).abs() < 1e-5,
            "{dir:?}: cost = {cost}"
        );
        // (The control is not checked node by node: at the segment ends it departs from
        // the linear optimum by 1%, the known end-point inaccuracy of controls under
        // Lobatto-node pseudospectral discretizations.)
    }
}

/// The totals and the Hessian of the Lagrangian through the solved group (implicit-function
/// derivatives of the Newton-converged states) match finite differences of re-solved
/// models, forward and backward.
#[test]
fn totals_and_hessian_match_finite_differences_at_a_random_point() {
    for dir in [PicardDirection::Forward, PicardDirection::Backward] {
        let mut oc = problem(picard(3, 4, BirkhoffNodes::Cgl, dir), DerivMode::Auto).unwrap();
        move_to_random_point(&mut oc);
        let p = oc.problem_mut();
        p.run_model().unwrap();
        let c = p.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-5, "{dir:?} totals: {}", c.max_rel_err);
        let m = p.nlp_size().unwrap().1;
        let lambda: Vec<f64> = (0..m).map(|k| ((k * 7 % 11) as f64 - 5.0) / 5.0).collect();
        let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
        assert!(h.max_rel_err < 1e-5, "{dir:?} Hessian: {}", h.max_rel_err);
        let parts = p.check_partials(1e-6).unwrap();
        assert!(parts.worst_rel() < 1e-6, "{dir:?} partials: {parts}");
    }
}

/// Simulating the solution (Dormand-Prince from the solved initial state, with the solved
/// control) lands on the solved states: an independent check of the whole chain.
#[test]
fn simulation_confirms_the_picard_solution() {
    let grid = picard(10, 10, BirkhoffNodes::Cgl, PicardDirection::Forward);
    let mut p = problem(grid, DerivMode::Auto).unwrap();
    solve(&mut p);
    let sim = p.simulate(&SimulateOptions::default()).unwrap();
    assert_eq!(sim.phases[0].status, SimStatus::Completed);
    assert!(sim.max_error() < 1e-6, "{:?}", sim.phases[0].max_error);
}

/// The typed refusal: the phase, the option and the transcription named.
fn assert_refused(e: DymosError, option: &str) {
    match &e {
        DymosError::UnsupportedByTranscription {
            phase,
            option: o,
            transcription,
            ..
        } => {
            assert_eq!(phase, "phase0");
            assert!(o.contains(option), "{o}");
            assert_eq!(*transcription, "Picard shooting");
        }
        other => panic!("expected UnsupportedByTranscription, got {other:?}"),
    }
    let msg = e.to_string();
    assert!(
        msg.contains("Picard shooting") && msg.contains("phase0"),
        "{msg}"
    );
}

#[test]
fn unsupported_options_are_refused_with_a_typed_error() {
    let fwd = || picard(4, 5, BirkhoffNodes::Cgl, PicardDirection::Forward);
    // Forward, the final state is solved, not a design value.
    let mut ph = phase(fwd());
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().fix_final(true);
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "fix_final on state 'v'",
    );
    let mut ph = phase(fwd());
    ph.add_state("w", StateOptions::new("vdot").final_bounds(0.0, 1.0));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "final_bounds",
    );
    // Backward, the initial state is.
    let mut ph = phase(picard(4, 5, BirkhoffNodes::Cgl, PicardDirection::Backward));
    ph.add_state("w", StateOptions::new("vdot").fix_initial(true));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "fix_initial on state 'w'",
    );

    let mut ph = phase(fwd());
    ph.add_polynomial_control("k", PolynomialControlOptions::new(2));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "polynomial control 'k'",
    );
    let mut ph = phase(fwd());
    ph.add_path_constraint("theta_rate2", Bound::upper(100.0));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "second rate of control 'theta'",
    );

    // Costates and refinement need collocation defects.
    let mut p = problem(fwd(), DerivMode::Auto).unwrap();
    assert_refused(p.costates("phase0").err().unwrap(), "costate");
    let e = refine(
        &mut p,
        |p| {
            let r = p.run_driver(&*default_solver(), &NlpSettings::default())?;
            Ok(SolveInfo::from(&r))
        },
        &RefineOptions::default(),
    )
    .err()
    .unwrap();
    assert_refused(e, "grid refinement");

    // One node per segment is no grid.
    let one: GridSpec = GridSpec::picard_shooting(4, 1).into();
    assert!(matches!(
        one.build().err(),
        Some(GridError::OrderTooLow { min: 2, .. })
    ));
}
