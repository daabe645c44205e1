//! Polynomial controls (`Phase::add_polynomial_control`): the brachistochrone with theta as
//! one polynomial across the phase (Dymos' own test values), a polynomial control as a
//! state's rate source and ODE input with a closed-form optimum, a binding path constraint
//! on its rate with a closed-form optimum, exact partials and Hessian, simulation.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, Loc, Ode, OptimalControlProblem, ParameterOptions, Phase, PolynomialControlOptions,
    SimStatus, SimulateOptions, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::BrachistochroneOde;

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

fn solve(p: &mut OptimalControlProblem) {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
}

/// The brachistochrone of `dymos_problems::brachistochrone::phase` with theta a
/// polynomial control of this order.
fn brachistochrone(t: Transcription, order: usize) -> OptimalControlProblem {
    let mut p = Phase::new(
        "phase0",
        BrachistochroneOde::default(),
        GridSpec::new(t, 10, 3),
    );
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 10.0)
            .duration(2.0),
    );
    let st = |rate: &str, u: &str| StateOptions::new(rate).units(u).fix_initial(true);
    p.add_state("x", st("xdot", "m").fix_final(true));
    p.add_state("y", st("ydot", "m").fix_final(true));
    p.add_state("v", st("vdot", "m/s"));
    p.add_polynomial_control(
        "theta",
        PolynomialControlOptions::new(order)
            .units("deg")
            .bounds(0.01, 179.9),
    );
    p.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    p.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_time("phase0", 0.0, 2.0).unwrap();
    oc.set_linear_guess("phase0", "x", &[0.0], &[10.0]).unwrap();
    oc.set_linear_guess("phase0", "y", &[10.0], &[5.0]).unwrap();
    oc.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    oc.set_linear_guess("phase0", "theta", &[5.0], &[100.5])
        .unwrap();
    oc
}

#[test]
fn brachistochrone_with_a_polynomial_theta() {
    // Dymos' test_brachistochrone_polynomial_control: t_f = 1.8016 within 1e-3 (order 3)
    // and 1e-4 (order 5).
    for t in BOTH {
        for (order, tol) in [(3, 1e-3), (5, 1e-4)] {
            let mut p = brachistochrone(t, order);
            solve(&mut p);
            let tf = p.final_value("phase0", "time").unwrap();
            println!("{t:?} order {order}: t_f = {tf:.7}");
            assert!(
                ((tf - 1.8016) / 1.8016).abs() < tol,
                "{t:?} order {order}: t_f = {tf}"
            );
            // The end conditions hold and theta, its rates are in the timeseries.
            let xf = p.final_value("phase0", "x").unwrap();
            assert!((xf - 10.0).abs() < 1e-8, "{t:?}: x_f = {xf}");
            let th = p.timeseries("phase0", "theta").unwrap();
            let n = p.timeseries("phase0", "time").unwrap().len();
            assert_eq!(th.len(), n);
            let cols: Vec<String> = p
                .timeseries_table()
                .unwrap()
                .into_iter()
                .map(|c| c.0)
                .collect();
            for c in ["phase0.theta", "phase0.theta_rate", "phase0.theta_rate2"] {
                assert!(cols.iter().any(|x| x == c), "{c} missing from {cols:?}");
            }
            assert_eq!(
                p.timeseries_units("phase0", "theta_rate")
                    .unwrap()
                    .as_deref(),
                Some("deg/s")
            );
        }
    }
}

#[test]
fn polynomial_control_partials_and_hessian_are_exact() {
    for t in BOTH {
        let mut oc = brachistochrone(t, 4);
        // A duration and theta away from the guess's symmetry.
        oc.set_time("phase0", 0.0, 1.7).unwrap();
        oc.set_guess("phase0", "theta", &[0.0, 0.6, 1.7], &[3.0, 70.0, 110.0])
            .unwrap();
        let p = oc.problem_mut();
        p.run_model().unwrap();
        let c = p.check_partials(1e-6).unwrap();
        assert!(c.worst_rel() < 1e-6, "{t:?}: {c}");
        let m = p.nlp_size().unwrap().1;
        let lambda: Vec<f64> = (0..m).map(|k| ((k * 7 % 11) as f64 - 5.0) / 5.0).collect();
        let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
        assert!(h.max_rel_err < 1e-6, "{t:?}: {}", h.max_rel_err);
    }
}

/// `x' = v`, `v' = u` (the polynomial control as v's rate source), `J' = u^2` (the ODE
/// reading the polynomial control).
#[derive(Clone)]
struct DoubleIntegrator;

impl Ode for DoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1);
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.add_output("jdot", 1);
        s.depends("xdot", &["v"]).depends("jdot", &["u"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, u) = (i.scalar("v"), i.scalar("u"));
        o.set("xdot", v);
        o.set("jdot", u * u);
    }
}

fn double_integrator(t: Transcription, u: PolynomialControlOptions) -> Phase<DoubleIntegrator> {
    let mut p = Phase::new("p", DoubleIntegrator, GridSpec::new(t, 4, 3));
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(1.0)
            .unitless(),
    );
    p.add_state("x", StateOptions::new("xdot").fix_initial(true));
    p.add_state("v", StateOptions::new("u").fix_initial(true));
    p.add_state("J", StateOptions::new("jdot").fix_initial(true));
    p.add_polynomial_control("u", u);
    p
}

#[test]
fn polynomial_control_as_a_rate_source_minimum_energy() {
    // Rest-to-rest in unit time, x(1) = 1, v(1) = 0, minimizing the integral of u^2: the
    // optimum is u = 6 - 12 t, J = 12 (a cubic x, which every grid here represents).
    for (t, order, tol) in [
        (Transcription::Radau, 1, 1e-8),
        (Transcription::GaussLobatto, 1, 1e-8),
        (Transcription::Radau, 3, 1e-8),
    ] {
        let mut p = double_integrator(t, PolynomialControlOptions::new(order));
        p.add_boundary_constraint("x", Loc::Final, Bound::equals(1.0), None);
        p.add_boundary_constraint("v", Loc::Final, Bound::equals(0.0), None);
        p.add_objective("J", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(p);
        let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        solve(&mut oc);
        let j = oc.final_value("p", "J").unwrap();
        assert!((j - 12.0).abs() < tol, "{t:?} order {order}: J = {j}");
        let time = oc.timeseries("p", "time").unwrap();
        let u = oc.timeseries("p", "u").unwrap();
        let du = oc.timeseries("p", "u_rate").unwrap();
        let d2u = oc.timeseries("p", "u_rate2").unwrap();
        for k in 0..time.len() {
            assert!((u[k] - (6.0 - 12.0 * time[k])).abs() < 1e-7, "{t:?}");
            assert!((du[k] + 12.0).abs() < 1e-6, "{t:?}: {}", du[k]);
            assert!(d2u[k].abs() < 1e-5, "{t:?}: {}", d2u[k]);
        }
        // The simulation integrates with the same polynomial: v and x follow the
        // collocation solution.
        let sim = oc.simulate(&SimulateOptions::default()).unwrap();
        assert_eq!(sim.phases[0].status, SimStatus::Completed);
        assert!(sim.max_error() < 1e-8, "{t:?}: {}", sim.max_error());
    }
}

#[test]
fn path_constraint_on_a_polynomial_control_rate_binds() {
    // Minimum time rest to rest (x from 0 to 1) with a linear u (order 1): v(T) = 0 makes
    // u = a (1 - 2 t / T), x(T) = a T^2 / 6 = 1, so du/dt = -12 / T^3. With du/dt >= -1
    // the fastest is T = 12^(1/3), where the constraint holds with equality everywhere.
    for t in BOTH {
        let mut p = double_integrator(t, PolynomialControlOptions::new(1));
        p.set_time_options(
            TimeOptions::new()
                .fix_initial(true)
                .duration(3.0)
                .duration_bounds(0.5, 10.0)
                .unitless(),
        );
        p.add_boundary_constraint("x", Loc::Final, Bound::equals(1.0), None);
        p.add_boundary_constraint("v", Loc::Final, Bound::equals(0.0), None);
        p.add_path_constraint("u_rate", Bound::lower(-1.0));
        p.add_objective("time", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(p);
        let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        oc.set_linear_guess("p", "u", &[1.0], &[-1.0]).unwrap();
        solve(&mut oc);
        let tf = oc.final_value("p", "time").unwrap();
        let want = 12f64.cbrt();
        assert!((tf - want).abs() < 1e-7, "{t:?}: T = {tf}, want {want}");
        for r in oc.timeseries("p", "u_rate").unwrap() {
            assert!((r + 1.0).abs() < 1e-7, "{t:?}: du/dt = {r}");
        }
    }
}

#[test]
fn fixed_and_held_polynomial_controls() {
    // opt = false holds the values at the guess: v' = u with u = 2 t (order 2, guessed by
    // a line) gives v(1) = 1 and J(1) = integral of 4 t^2 = 4/3.
    let held = PolynomialControlOptions::new(2).opt(false);
    let mut p = double_integrator(Transcription::GaussLobatto, held);
    p.add_objective("J", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_linear_guess("p", "u", &[0.0], &[2.0]).unwrap();
    solve(&mut oc);
    let v = oc.final_value("p", "v").unwrap();
    let j = oc.final_value("p", "J").unwrap();
    assert!((v - 1.0).abs() < 1e-9, "v(1) = {v}");
    assert!((j - 4.0 / 3.0).abs() < 1e-9, "J(1) = {j}");

    // fix_initial and fix_final keep the ends at their guess while the middle moves: with
    // u(0) = u(1) = 1 and order 2, u = 1 + c t (1 - t) and the integral of u^2 is
    // 1 + c/3 + c^2/30, least at c = -5: J = 1/6, u(1/2) = -1/4. (Radau integrates the
    // quartic u^2 exactly.)
    let ends = PolynomialControlOptions::new(2)
        .fix_initial(true)
        .fix_final(true);
    let mut p = double_integrator(Transcription::Radau, ends);
    p.add_objective("J", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    oc.set_guess("p", "u", &[0.0, 0.5, 1.0], &[1.0, 5.0, 1.0])
        .unwrap();
    solve(&mut oc);
    let j = oc.final_value("p", "J").unwrap();
    assert!((j - 1.0 / 6.0).abs() < 1e-9, "J = {j}");
    let u = oc.timeseries("p", "u").unwrap();
    assert!((u[0] - 1.0).abs() < 1e-12 && (u[u.len() - 1] - 1.0).abs() < 1e-12);
    let time = oc.timeseries("p", "time").unwrap();
    for (k, &tk) in time.iter().enumerate() {
        let want = 1.0 - 5.0 * tk * (1.0 - tk);
        assert!(
            (u[k] - want).abs() < 1e-7,
            "u({tk}) = {}, want {want}",
            u[k]
        );
    }
}

#[test]
fn bad_polynomial_control_options_are_refused() {
    let build = |o: PolynomialControlOptions| {
        let mut p = double_integrator(Transcription::Radau, o);
        p.add_objective("J", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(p);
        OptimalControlProblem::new(traj, DerivMode::Auto)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default()
    };
    let e = build(PolynomialControlOptions::new(0));
    assert!(e.contains("'u'") && e.contains("order 0"), "{e}");
    let e = build(PolynomialControlOptions::new(2).bounds(1.0, -1.0));
    assert!(e.contains("'u'") && e.contains("lower > upper"), "{e}");
    let e = build(PolynomialControlOptions::new(2).refs(1.0, 1.0));
    assert!(e.contains("'u'") && e.contains("ref"), "{e}");
    let e = build(PolynomialControlOptions::new(2).size(2));
    assert!(e.contains("'u'") && e.contains("size"), "{e}");
}
