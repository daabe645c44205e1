//! Explicit (multiple) shooting: the brachistochrone reaches its known answer; the
//! integration is checked independently (the Runge-Kutta step of a linear ODE against the
//! closed form of each method's stability polynomial, the order of accuracy on a smooth
//! ODE, a control integrated exactly); the NLP's totals and Hessian match finite
//! differences at a random point; unsupported options are refused with a typed error.

use crate::common;
use common::move_to_random_point;
use dymos::grid::{GridSpec, RungeKutta, Transcription};
use dymos::refine::{RefineOptions, SolveInfo, refine};
use dymos::{
    Bound, ControlOptions, DymosError, GridError, Loc, Ode, OptimalControlProblem, Phase,
    PolynomialControlOptions, SimStatus, SimulateOptions, StateOptions, TimeOptions, Trajectory,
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

#[test]
fn brachistochrone_reaches_the_known_final_time() {
    let grid = GridSpec::explicit_shooting(10, 3).with_steps(10);
    let mut p = problem(grid.into(), DerivMode::Auto).unwrap();
    solve(&mut p);
    let t = p.timeseries("phase0", "time").unwrap();
    let tf = *t.last().unwrap();
    assert!((tf - T_F).abs() < 1e-4, "t_f = {tf}");
    // The integrated end point is the constrained (10, 5), and the segments join.
    let x = p.timeseries("phase0", "x").unwrap();
    let y = p.timeseries("phase0", "y").unwrap();
    assert!((x.last().unwrap() - 10.0).abs() < 1e-6);
    assert!((y.last().unwrap() - 5.0).abs() < 1e-6);
    assert_eq!(t.len(), 10 * 11, "the step points of every segment");
    for s in 1..10 {
        let (end, start) = (s * 11 - 1, s * 11);
        assert!((x[end] - x[start]).abs() < 1e-6, "x continuity at {s}");
        assert!((t[end] - t[start]).abs() < 1e-12, "time at {s}");
    }
}

/// A shooting problem warm-started from a Radau solution (`warm_start_from`: the states
/// at the segments' starts, the controls at the LGL control nodes, which are not grid
/// nodes): integrating that guess already lands near the end point (10, 5), and the solve
/// reaches the known t_f.
#[test]
fn warm_start_from_a_radau_solution() {
    let mut radau = problem(GridSpec::radau(10, 3), DerivMode::Auto).unwrap();
    solve(&mut radau);
    let grid = GridSpec::explicit_shooting(10, 3).with_steps(10);
    let mut p = problem(grid.into(), DerivMode::Auto).unwrap();
    p.warm_start_from(&radau).unwrap();
    p.problem_mut().run_model().unwrap();
    let x = *p.timeseries("phase0", "x").unwrap().last().unwrap();
    let y = *p.timeseries("phase0", "y").unwrap().last().unwrap();
    assert!(
        (x - 10.0).abs() < 1e-3 && (y - 5.0).abs() < 1e-3,
        "({x}, {y})"
    );
    solve(&mut p);
    let tf = *p.timeseries("phase0", "time").unwrap().last().unwrap();
    assert!((tf - T_F).abs() < 1e-4, "t_f = {tf}");
}

/// Simulating the shooting solution (Dormand-Prince from the solved initial state, with the
/// solved control) lands on the integrated states: the fixed-step RK4 solution is accurate
/// to the integrator's tolerance, an independent check of the whole chain.
#[test]
fn brachistochrone_simulation_confirms_the_shooting_solution() {
    let grid = GridSpec::explicit_shooting(10, 3).with_steps(10);
    let mut p = problem(grid.into(), DerivMode::Auto).unwrap();
    solve(&mut p);
    let sim = p.simulate(&SimulateOptions::default()).unwrap();
    assert_eq!(sim.phases[0].status, SimStatus::Completed);
    assert!(sim.max_error() < 1e-6, "{:?}", sim.phases[0].max_error);
}

/// The minimum-time climb (known-answers.md: accept 318-327 s) under explicit shooting, 15
/// segments of order 3, 10 RK4 steps each, as posed for the collocation grids (all its
/// final conditions are boundary constraints already).
#[test]
fn min_time_climb_under_explicit_shooting() {
    let grid = GridSpec::explicit_shooting(15, 3).with_steps(10);
    let mut p = dymos_problems::min_time_climb::problem(grid.into(), DerivMode::Auto).unwrap();
    solve(&mut p);
    let tf = *p.timeseries("phase0", "time").unwrap().last().unwrap();
    assert!((318.0..=327.0).contains(&tf), "t_f = {tf}");
    let h = *p.timeseries("phase0", "h").unwrap().last().unwrap();
    assert!((h - 20_000.0).abs() < 1e-3, "h_f = {h}");
    let sim = p.simulate(&SimulateOptions::default()).unwrap();
    assert_eq!(sim.phases[0].status, SimStatus::Completed);
    assert!(sim.max_error() < 1e-3, "{:?}", sim.phases[0].max_error);
}

/// The two-phase cannonball (known-answers.md: range 3183.25 m, 1e-2 relative) with both
/// flight phases under explicit shooting (5 segments of 10 RK4 steps; no controls), linked
/// in time and states and sized by the radius design variable: the linkage reads the
/// ascent's integrated final states.
#[test]
fn cannonball_flight_phases_under_explicit_shooting() {
    let grid = || -> GridSpec { GridSpec::explicit_shooting(5, 2).with_steps(10).into() };
    let mut p = dymos_problems::cannonball::problem(grid(), grid(), DerivMode::Auto).unwrap();
    solve(&mut p);
    let range = *p.timeseries("descent", "r").unwrap().last().unwrap();
    assert!((range / 3183.25 - 1.0).abs() < 1e-3, "range = {range}");
    for v in ["r", "h", "v", "gam", "time"] {
        let a = *p.timeseries("ascent", v).unwrap().last().unwrap();
        let d = p.timeseries("descent", v).unwrap()[0];
        assert!((a - d).abs() < 1e-6 * (1.0 + a.abs()), "{v}: {a} vs {d}");
    }
    let h = *p.timeseries("descent", "h").unwrap().last().unwrap();
    assert!(h.abs() < 1e-6, "h_f = {h}");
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

/// `x' = x cos t`: `x(t) = x0 exp(sin t)`, smooth and time-dependent (the stage times matter).
#[derive(Clone, Default)]
struct CosGrowth;

impl Ode for CosGrowth {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1);
        s.add_input("time", 1);
        s.add_output("xdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("x") * i.scalar("time").cos());
    }
}

/// The end state of a one-state phase on `grid`, integrated (no optimization) from
/// `x(0) = 1` over `[0, duration]`.
fn end_state<O: Ode>(ode: O, grid: GridSpec, duration: f64, setup: impl Fn(&mut Phase<O>)) -> f64 {
    let mut ph = Phase::new("p", ode, grid);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.1, 10.0),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    setup(&mut ph);
    ph.add_objective("x", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, duration).unwrap();
    p.set_linear_guess("p", "x", &[1.0], &[1.0]).unwrap();
    p.problem_mut().run_model().unwrap();
    *p.timeseries("p", "x").unwrap().last().unwrap()
}

fn shooting(segments: usize, steps: usize, method: RungeKutta) -> GridSpec {
    GridSpec::explicit_shooting(segments, 2)
        .with_steps(steps)
        .with_method(method)
        .into()
}

const METHODS: [RungeKutta; 5] = [
    RungeKutta::Euler,
    RungeKutta::Midpoint,
    RungeKutta::Ralston,
    RungeKutta::Rk3,
    RungeKutta::Rk4,
];

/// Every explicit s-stage method of order s <= 4 has the stability polynomial
/// `R(z) = sum_{k <= s} z^k / k!` (the truncated exponential), so `n` steps of `h = T / n`
/// on `x' = a x` give `x(T) = R(a T / n)^n` exactly: a check of the tableaus and of the
/// chained stages independent of our integration code.
#[test]
fn linear_ode_steps_match_the_stability_polynomial() {
    let (a, duration) = (-0.7, 1.3);
    for method in METHODS {
        for (segments, steps) in [(1, 1), (1, 3), (2, 2)] {
            let got = end_state(Linear, shooting(segments, steps, method), duration, |ph| {
                ph.add_parameter("a", dymos::ParameterOptions::new(&[a]));
            });
            let z = a * duration / (segments * steps) as f64;
            let (mut r, mut term) = (1.0, 1.0);
            for k in 1..=method.order() {
                term *= z / k as f64;
                r += term;
            }
            // Segments are chained through the (here unsolved) continuity: each segment
            // starts from its own design value, which the linear guess sets to 1.
            let want = r.powi(steps as i32);
            assert!(
                (got - want).abs() < 1e-14,
                "{method:?} {segments}x{steps}: {got} vs {want}"
            );
        }
    }
}

/// Halving the step divides the global error by `2^order`: ~2 (Euler), ~4 (midpoint,
/// Ralston), ~8 (RK3), ~16 (RK4), on `x' = x cos t` over `[0, 2]` (exact `exp(sin 2)`),
/// from 40 to 80 steps (at 20 steps the midpoint rule is not yet asymptotic: 1.84). The end
/// values also match an independent application of each tableau by hand
/// (`explicit_shooting_order.py` beside this file, whose output is quoted here).
#[test]
fn halving_the_step_divides_the_error_by_two_to_the_order() {
    let exact = 2f64.sin().exp();
    let reference = [
        (2.520036896461684, 2.5013358349575188),
        (2.4827533292372976, 2.4826240314128825),
        (2.4823047744375177, 2.4825118514482685),
        (2.48258521064218, 2.4825786780968393),
        (2.4825776629119263, 2.4825777239807665),
    ];
    for (method, (r40, r80)) in METHODS.into_iter().zip(reference) {
        let end = |steps| end_state(CosGrowth, shooting(1, steps, method), 2.0, |_| {});
        let (x40, x80) = (end(40), end(80));
        assert!(
            (x40 - r40).abs() < 1e-12 && (x80 - r80).abs() < 1e-12,
            "{method:?}"
        );
        let (coarse, fine) = ((x40 - exact).abs(), (x80 - exact).abs());
        let observed = (coarse / fine).log2();
        let p = method.order() as f64;
        assert!(
            (observed - p).abs() < 0.1,
            "{method:?}: observed order {observed} (errors {coarse:e}, {fine:e}), expected {p}"
        );
    }
}

/// `x' = u` with the control `u = t^2` given at the LGL control nodes: the control
/// polynomial of order 3 reproduces `t^2` at the stage times, and RK4 integrates the cubic
/// `x(t) = t^3 / 3` exactly (Simpson's rule), across two segments.
#[derive(Clone, Default)]
struct Integrate;

impl Ode for Integrate {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("xdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("u"));
    }
}

#[test]
fn controls_are_interpolated_to_the_stage_times() {
    let duration = 1.5;
    let mut ph = Phase::new(
        "p",
        Integrate,
        GridSpec::explicit_shooting(2, 3).with_steps(3),
    );
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.1, 10.0),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new());
    ph.add_objective("x", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, duration).unwrap();
    // Compressed: the LGL nodes (-1, 0, 1) of the two segments share the middle value,
    // at phase tau -1, -0.5, 0, 0.5, 1; the second segment starts at x(0.75).
    let u: Vec<f64> = [0.0, 0.25, 0.5, 0.75, 1.0]
        .iter()
        .map(|f| (f * duration) * (f * duration))
        .collect();
    p.problem_mut().set_val("p.controls:u", &u).unwrap();
    let start = [0.0, (0.5 * duration).powi(3) / 3.0];
    p.problem_mut().set_val("p.states:x", &start).unwrap();
    p.problem_mut().run_model().unwrap();
    let t = p.timeseries("p", "time").unwrap();
    let x = p.timeseries("p", "x").unwrap();
    let uu = p.timeseries("p", "u").unwrap();
    for k in 0..t.len() {
        assert!(
            (x[k] - t[k].powi(3) / 3.0).abs() < 1e-14,
            "x at t = {}",
            t[k]
        );
        assert!((uu[k] - t[k] * t[k]).abs() < 1e-13, "u at t = {}", t[k]);
    }
}

#[test]
fn totals_and_hessian_match_finite_differences_at_a_random_point() {
    for method in [RungeKutta::Rk4, RungeKutta::Rk3] {
        let grid = GridSpec::explicit_shooting(3, 3)
            .with_steps(4)
            .with_method(method)
            .with_compressed(false);
        let mut oc = problem(grid.into(), DerivMode::Auto).unwrap();
        move_to_random_point(&mut oc);
        let p = oc.problem_mut();
        p.run_model().unwrap();
        let c = p.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-5, "{method:?} totals: {}", c.max_rel_err);
        let m = p.nlp_size().unwrap().1;
        let lambda: Vec<f64> = (0..m).map(|k| ((k * 7 % 11) as f64 - 5.0) / 5.0).collect();
        let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
        assert!(
            h.max_rel_err < 1e-6,
            "{method:?} Hessian: {}",
            h.max_rel_err
        );
        let parts = p.check_partials(1e-6).unwrap();
        assert!(parts.worst_rel() < 1e-6, "{method:?} partials: {parts}");
    }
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
            assert_eq!(*transcription, "explicit shooting");
        }
        other => panic!("expected UnsupportedByTranscription, got {other:?}"),
    }
    let msg = e.to_string();
    assert!(
        msg.contains("explicit shooting") && msg.contains("phase0"),
        "{msg}"
    );
}

fn shooting_grid() -> GridSpec {
    GridSpec::explicit_shooting(4, 3).with_steps(4).into()
}

#[test]
fn unsupported_options_are_refused_with_a_typed_error() {
    // fix_final: the final state is integrated, not a design value.
    let mut ph = phase(shooting_grid());
    let v = ph.state_mut("v").unwrap();
    *v = v.clone().fix_final(true);
    let e = problem_of(ph, DerivMode::Auto).err().unwrap();
    assert_refused(e, "fix_final on state 'v'");

    let mut ph = phase(shooting_grid());
    ph.add_state("w", StateOptions::new("vdot").final_bounds(0.0, 1.0));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "final_bounds",
    );

    let mut ph = phase(shooting_grid());
    ph.add_polynomial_control("k", PolynomialControlOptions::new(2));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "polynomial control 'k'",
    );

    let mut ph = phase(shooting_grid());
    ph.add_path_constraint("theta_rate2", Bound::upper(100.0));
    assert_refused(
        problem_of(ph, DerivMode::Auto).err().unwrap(),
        "second rate of control 'theta'",
    );

    // Costates and refinement need collocation defects.
    let mut p = problem(shooting_grid(), DerivMode::Auto).unwrap();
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

    // Zero steps is a grid error.
    let zero: GridSpec = GridSpec::explicit_shooting(4, 3).with_steps(0).into();
    assert_eq!(zero.build().err(), Some(GridError::ZeroShootingSteps));
    assert!(matches!(
        zero.transcription,
        Transcription::ExplicitShooting(_)
    ));
}
