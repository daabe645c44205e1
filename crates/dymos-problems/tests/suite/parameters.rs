//! Parameters as first-class variables: in path and boundary constraints, as the objective,
//! linked to another phase's state, as a state's rate source, optimized with scaling and no
//! bounds, in the timeseries, feeding a static ODE input, and read back after the solve.
//! Expected values are closed forms (double integrator: `t_f = 2 sqrt(d / a)` from rest to
//! rest over `d` with `|x''| <= a`; `a_min = 4 d / T^2` for a fixed time `T`) or the
//! brachistochrone's known `t_f = 1.8016 s`.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, LinkageConstraint, Loc, Ode, OdeModel, OptimalControlProblem,
    ParameterOptions, Phase, SimulateOptions, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{
    AdSetup, AdVals, AdValsMut, ComponentSetup, DerivMode, EvalError, ExplicitComponent, Group,
    Partials, Scalar, Scaling, Vals, ValsMut,
};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase_with, problem_of};

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

fn solve(p: &mut OptimalControlProblem) {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
}

fn last(p: &OptimalControlProblem, phase: &str, name: &str) -> f64 {
    p.final_value(phase, name).unwrap()
}

/// `x' = v`, `v' = a u`: a double integrator whose control authority is the parameter `a`.
#[derive(Clone)]
struct ScaledDoubleIntegrator;

impl Ode for ScaledDoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1);
        s.add_input("u", 1);
        s.add_input("a", 1);
        s.add_output("xdot", 1);
        s.add_output("vdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("v"));
        o.set("vdot", i.scalar("a") * i.scalar("u"));
    }
}

/// From rest at 0 to rest at 1 with the parameter `a`, `|u| <= 1` with value jumps allowed
/// (bang-bang), on an even number of segments so the switch at mid-time falls on a segment
/// boundary.
fn double_integrator(
    t: Transcription,
    time: TimeOptions,
    a: ParameterOptions,
) -> Phase<ScaledDoubleIntegrator> {
    let mut p = Phase::new("phase0", ScaledDoubleIntegrator, GridSpec::new(t, 10, 3));
    p.set_time_options(time);
    p.add_state(
        "x",
        StateOptions::new("xdot").fix_initial(true).fix_final(true),
    );
    p.add_state(
        "v",
        StateOptions::new("vdot").fix_initial(true).fix_final(true),
    );
    p.add_control(
        "u",
        ControlOptions::new()
            .bounds(-1.0, 1.0)
            .continuity(false, false),
    );
    p.add_parameter("a", a);
    p
}

/// Optimized, guess 1, no bounds.
fn free_a() -> ParameterOptions {
    ParameterOptions::new(&[1.0]).opt(true)
}

fn double_integrator_problem(ph: Phase<ScaledDoubleIntegrator>) -> OptimalControlProblem {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_linear_guess("phase0", "x", &[0.0], &[1.0]).unwrap();
    p.set_linear_guess("phase0", "v", &[0.0], &[0.0]).unwrap();
    p.set_linear_guess("phase0", "u", &[1.0], &[-1.0]).unwrap();
    p
}

fn free_time() -> TimeOptions {
    TimeOptions::new().duration(1.5).duration_bounds(0.1, 10.0)
}

#[test]
fn parameter_in_a_binding_path_constraint() {
    // Minimum time with the authority a <= 2 as a path constraint: t_f = 2 sqrt(1 / 2).
    for t in BOTH {
        let mut ph = double_integrator(t, free_time(), free_a());
        ph.add_path_constraint("a", Bound::between(0.0, 2.0));
        ph.add_objective("time", Loc::Final, 1.0);
        let mut p = double_integrator_problem(ph);
        solve(&mut p);
        let tf = last(&p, "phase0", "time");
        assert!((tf - 2.0 * 0.5f64.sqrt()).abs() < 1e-6, "{t:?}: t_f = {tf}");
        let a = p.parameter_value("phase0", "a").unwrap();
        assert!((a - 2.0).abs() < 1e-6, "{t:?}: a = {a}");
    }
}

#[test]
fn parameter_in_a_boundary_constraint() {
    // The same with a <= 8 at the end of the phase: t_f = 2 sqrt(1 / 8).
    for t in BOTH {
        let mut ph = double_integrator(t, free_time(), free_a());
        ph.add_boundary_constraint("a", Loc::Final, Bound::between(0.0, 8.0), None);
        ph.add_objective("time", Loc::Final, 1.0);
        let mut p = double_integrator_problem(ph);
        solve(&mut p);
        let tf = last(&p, "phase0", "time");
        assert!(
            (tf - 2.0 * 0.125f64.sqrt()).abs() < 1e-6,
            "{t:?}: t_f = {tf}"
        );
        assert!((p.parameter_value("phase0", "a").unwrap() - 8.0).abs() < 1e-6);
    }
}

#[test]
fn parameter_as_the_objective() {
    // The least authority that moves the mass by 1 in T = 2 from rest to rest: 4 d / T^2 = 1.
    for t in BOTH {
        let time = TimeOptions::new().fix_duration(true).duration(2.0);
        // `optimize(lower, upper)` still works (here only a lower bound).
        let a = ParameterOptions::new(&[3.0]).optimize(0.0, f64::INFINITY);
        let mut ph = double_integrator(t, time, a);
        ph.add_objective("a", Loc::Final, 1.0);
        let mut p = double_integrator_problem(ph);
        solve(&mut p);
        let a = p.parameter_value("phase0", "a").unwrap();
        assert!((a - 1.0).abs() < 1e-6, "{t:?}: a = {a}");
        assert_eq!(p.parameter_values("phase0", "a").unwrap().len(), 1);
    }
}

/// An ODE that reads the state `x` (every ODE needs something); the rate of `x` is a
/// parameter, not an output of it.
#[derive(Clone)]
struct ReadsX;

impl Ode for ReadsX {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1).units("m");
        s.add_output("x2", 1).units("m**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("x2", i.scalar("x") * i.scalar("x"));
    }
}

/// `x' = p` from 0, free duration, `x(t_f) = 7.5`, minimum time.
fn rate_phase(t: Transcription) -> Phase<ReadsX> {
    let mut ph = Phase::new("phase0", ReadsX, GridSpec::new(t, 4, 3));
    ph.set_time_options(free_time());
    ph.add_state("x", StateOptions::new("p").units("m").fix_initial(true));
    ph.add_boundary_constraint("x", Loc::Final, Bound::equals(7.5), None);
    ph.add_objective("time", Loc::Final, 1.0);
    ph
}

#[test]
fn parameter_as_a_rate_source() {
    // x' = p = 2.5 m/s: x_f = p t_f (exact in both transcriptions), so reaching 7.5 m takes 3 s.
    for t in BOTH {
        let mut ph = rate_phase(t);
        ph.add_parameter("p", ParameterOptions::new(&[2.5]).units("m/s"));
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        solve(&mut p);
        let (tf, xf) = (last(&p, "phase0", "time"), last(&p, "phase0", "x"));
        assert!((tf - 3.0).abs() < 1e-9, "{t:?}: t_f = {tf}");
        assert!((xf - 2.5 * tf).abs() < 1e-9, "{t:?}: x_f = {xf}");
        // Simulation integrates the same rate.
        let sim = p.simulate(&SimulateOptions::default()).unwrap();
        let xs = &sim.phases[0].states[0].1;
        assert!((xs[xs.len() - 1] - 7.5).abs() < 1e-8, "{t:?}: {xs:?}");
    }
}

#[test]
fn trajectory_parameter_as_a_rate_source_only() {
    // No ODE input is named `p`: the phase takes the trajectory parameter for its rate.
    let mut traj = Trajectory::new();
    traj.add_phase(rate_phase(Transcription::Radau));
    traj.add_parameter("p", ParameterOptions::new(&[1.5]).units("m/s"));
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    solve(&mut p);
    assert!((last(&p, "phase0", "time") - 5.0).abs() < 1e-9);
    assert_eq!(p.trajectory_parameter_value("p").unwrap(), 1.5);
    assert_eq!(p.parameter_value("phase0", "p").unwrap(), 1.5);
}

#[test]
fn optimized_parameter_with_refs_and_no_bounds() {
    // x' = p over a fixed 2 s with x_f = 5: p = 2.5, whatever the scaling.
    for (opts, want) in [
        (
            ParameterOptions::new(&[400.0])
                .opt(true)
                .refs(100.0, 1000.0),
            Scaling::from_refs(100.0, 1000.0),
        ),
        (
            ParameterOptions::new(&[400.0]).opt(true).scaler(0.5, 1.0),
            Scaling {
                scaler: 0.5,
                adder: 1.0,
            },
        ),
    ] {
        let mut ph = Phase::new("phase0", ReadsX, GridSpec::new(Transcription::Radau, 3, 3));
        ph.set_time_options(TimeOptions::new().fix_duration(true).duration(2.0));
        ph.add_state("x", StateOptions::new("p").units("m").fix_initial(true));
        ph.add_boundary_constraint("x", Loc::Final, Bound::equals(5.0), None);
        ph.add_parameter("p", opts.units("m/s"));
        ph.add_objective("p", Loc::Initial, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        let (_, dv) = p
            .problem()
            .design_vars()
            .iter()
            .find(|(n, _)| n == "phase0.parameters:p")
            .unwrap()
            .clone();
        assert_eq!(dv.scaling, want);
        assert_eq!((dv.lower, dv.upper), (f64::NEG_INFINITY, f64::INFINITY));
        solve(&mut p);
        let v = p.parameter_value("phase0", "p").unwrap();
        assert!((v - 2.5).abs() < 1e-9, "p = {v}");
    }
}

/// `x' = u`, `J' = u^2`.
#[derive(Clone)]
struct Energy;

impl Ode for Energy {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.add_output("jdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let u = i.scalar("u");
        o.set("xdot", u);
        o.set("jdot", u * u);
    }
}

#[test]
fn parameter_linked_to_a_state_of_another_phase() {
    // phase1: y' = q over 1 s from 0 to y_f = 3, so q = 3; linked to x_f of phase0, where
    // x' = u over 1 s from 0 at least energy: u = 3 throughout, J = 9.
    for t in BOTH {
        let fixed = || TimeOptions::new().fix_duration(true).duration(1.0);
        let mut p0 = Phase::new("phase0", Energy, GridSpec::new(t, 4, 3));
        p0.set_time_options(fixed());
        p0.add_state("x", StateOptions::new("xdot").fix_initial(true));
        p0.add_state("J", StateOptions::new("jdot").fix_initial(true));
        p0.add_control("u", ControlOptions::new());
        p0.add_objective("J", Loc::Final, 1.0);
        let mut p1 = Phase::new("phase1", ReadsX, GridSpec::new(t, 4, 3));
        p1.set_time_options(fixed());
        p1.add_state("x", StateOptions::new("q").fix_initial(true));
        p1.add_parameter("q", ParameterOptions::new(&[0.0]).opt(true));
        p1.add_boundary_constraint("x", Loc::Final, Bound::equals(3.0), None);
        let mut traj = Trajectory::new();
        traj.add_phase(p0);
        traj.add_phase(p1);
        traj.add_linkage_constraint(LinkageConstraint::continuity("phase0", "x", "phase1", "q"));
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        solve(&mut p);
        let q = p.parameter_value("phase1", "q").unwrap();
        assert!((q - 3.0).abs() < 1e-8, "{t:?}: q = {q}");
        assert!((last(&p, "phase0", "x") - 3.0).abs() < 1e-8);
        assert!((last(&p, "phase0", "J") - 9.0).abs() < 1e-7);
    }
}

#[test]
fn linkage_to_a_fixed_parameter_against_a_fixed_state_is_refused() {
    // A fixed parameter and a fixed state end cannot be made equal by the optimizer.
    let mut p0 = Phase::new("phase0", ReadsX, GridSpec::new(Transcription::Radau, 2, 3));
    p0.add_state("x", StateOptions::new("q").fix_initial(true));
    p0.add_parameter("q", ParameterOptions::new(&[1.0]));
    p0.add_objective("time", Loc::Final, 1.0);
    let mut p1 = Phase::new("phase1", ReadsX, GridSpec::new(Transcription::Radau, 2, 3));
    p1.add_state("x", StateOptions::new("q").fix_initial(true));
    p1.add_parameter("q", ParameterOptions::new(&[1.0]));
    let mut traj = Trajectory::new();
    traj.add_phase(p0);
    traj.add_phase(p1);
    traj.add_linkage_constraint(
        LinkageConstraint::continuity("phase0", "q", "phase1", "x").at(Loc::Final, Loc::Initial),
    );
    let e = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("'phase1'") && e.contains("'x'") && e.contains("free one"),
        "{e}"
    );
}

#[test]
fn parameters_in_the_timeseries_when_asked() {
    let mut ph = rate_phase(Transcription::GaussLobatto);
    ph.add_parameter(
        "p",
        ParameterOptions::new(&[2.5])
            .units("m/s")
            .include_timeseries(true),
    );
    ph.add_parameter("k", ParameterOptions::new(&[4.0, 5.0]).targets(&[]));
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    solve(&mut p);
    let n = p.timeseries("phase0", "time").unwrap().len();
    let table = p.timeseries_table().unwrap();
    let col = table
        .iter()
        .find(|c| c.0 == "phase0.p")
        .expect("column phase0.p");
    assert_eq!(col.1, vec![2.5; n]);
    // Not asked for (Dymos' default): no column, and `timeseries` says how to get it.
    assert!(table.iter().all(|c| !c.0.starts_with("phase0.k")));
    let e = p.timeseries("phase0", "k").unwrap_err().to_string();
    assert!(e.contains("'k'") && e.contains("include_timeseries"), "{e}");
    let units = p.timeseries_table_units().unwrap();
    let u = units.iter().find(|c| c.0 == "phase0.p").unwrap();
    assert_eq!(u.1.as_deref(), Some("m/s"));
    // A vector parameter reads back whole, and refuses the scalar getter.
    assert_eq!(p.parameter_values("phase0", "k").unwrap(), vec![4.0, 5.0]);
    let e = p.parameter_value("phase0", "k").unwrap_err().to_string();
    assert!(
        e.contains("2 entries") && e.contains("parameter_values"),
        "{e}"
    );
    let e = p.parameter_value("phase0", "nope").unwrap_err().to_string();
    assert!(e.contains("'nope'") && e.contains("not a parameter"), "{e}");
}

/// The brachistochrone's equations at `n` nodes with gravity read once: `g` has one entry,
/// not one per node (hand-written partials; the NLP uses a quasi-Newton Hessian).
struct StaticGravityEom {
    n: usize,
}

impl ExplicitComponent for StaticGravityEom {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        s.add_input("v", n).units("m/s");
        s.add_input("theta", n).units("rad");
        s.add_input("g", 1).units("m/s**2");
        s.add_output("xdot", n).units("m/s");
        s.add_output("ydot", n).units("m/s");
        s.add_output("vdot", n).units("m/s**2");
        let d: Vec<usize> = (0..n).collect();
        for (of, wrt) in [
            ("xdot", "v"),
            ("xdot", "theta"),
            ("ydot", "v"),
            ("ydot", "theta"),
            ("vdot", "theta"),
        ] {
            s.declare_partials_sparse(of, wrt, d.clone(), d.clone());
        }
        s.declare_partials_sparse("vdot", "g", d, vec![0; n]);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (v, th, g) = (&i["v"], &i["theta"], i["g"][0]);
        let n = self.n;
        o.set(
            "xdot",
            &(0..n).map(|k| v[k] * th[k].sin()).collect::<Vec<_>>(),
        );
        o.set(
            "ydot",
            &(0..n).map(|k| -v[k] * th[k].cos()).collect::<Vec<_>>(),
        );
        o.set("vdot", &(0..n).map(|k| g * th[k].cos()).collect::<Vec<_>>());
        Ok(())
    }
    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (v, th, g) = (&i["v"], &i["theta"], i["g"][0]);
        let n = self.n;
        let f = |h: &dyn Fn(usize) -> f64| (0..n).map(h).collect::<Vec<_>>();
        p.set("xdot", "v", &f(&|k| th[k].sin()));
        p.set("xdot", "theta", &f(&|k| v[k] * th[k].cos()));
        p.set("ydot", "v", &f(&|k| -th[k].cos()));
        p.set("ydot", "theta", &f(&|k| v[k] * th[k].sin()));
        p.set("vdot", "theta", &f(&|k| -g * th[k].sin()));
        p.set("vdot", "g", &f(&|k| th[k].cos()));
        Ok(())
    }
}

fn static_gravity_ode() -> OdeModel {
    OdeModel::new(|n| {
        let mut g = Group::new();
        g.add_explicit("eom", StaticGravityEom { n }, &["*"]);
        g
    })
    .input("v", 1, Some("m/s"))
    .input("theta", 1, Some("rad"))
    .static_input("g", 1, Some("m/s**2"))
    .output("xdot", 1, Some("m/s"))
    .output("ydot", 1, Some("m/s"))
    .output("vdot", 1, Some("m/s**2"))
}

#[test]
fn parameter_feeds_a_static_ode_input_once() {
    // The brachistochrone with g read once per ODE evaluation: t_f = 1.8016 s.
    for t in BOTH {
        let ph = phase_with(static_gravity_ode(), GridSpec::new(t, 10, 3));
        let mut p = problem_of(ph, DerivMode::Auto).unwrap();
        let settings = NlpSettings {
            max_iter: 300,
            ..Default::default()
        };
        let r = p.run_driver(&*default_solver(), &settings).unwrap();
        assert_eq!(r.solution.status, Status::Optimal, "{t:?}");
        let tf = last(&p, "phase0", "time");
        assert!((tf - 1.8016).abs() < 1e-3, "{t:?}: t_f = {tf}");
    }
}

#[test]
fn static_target_errors() {
    // `static_target` on a per-node input (every input of an `Ode` is per node).
    let mut ph = Phase::new(
        "phase0",
        ScaledDoubleIntegrator,
        GridSpec::new(Transcription::Radau, 2, 3),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("v", StateOptions::new("vdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new());
    ph.add_parameter("a", ParameterOptions::new(&[1.0]).static_target(true));
    ph.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let e = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("phase 'phase0'")
            && e.contains("'a'")
            && e.contains("static_target")
            && e.contains("OdeModel::static_input"),
        "{e}"
    );
    // A static input fed by something that varies along the phase.
    let ode = OdeModel::new(|n| {
        let mut g = Group::new();
        g.add_explicit("eom", StaticGravityEom { n }, &["*"]);
        g
    })
    .input("v", 1, Some("m/s"))
    .static_input("theta", 1, Some("rad"))
    .input("g", 1, Some("m/s**2"))
    .output("xdot", 1, Some("m/s"))
    .output("ydot", 1, Some("m/s"))
    .output("vdot", 1, Some("m/s**2"));
    let e = problem_of(
        phase_with(ode, GridSpec::new(Transcription::Radau, 2, 3)),
        DerivMode::Auto,
    )
    .err()
    .unwrap()
    .to_string();
    assert!(
        e.contains("'theta'") && e.contains("static ODE input") && e.contains("parameter"),
        "{e}"
    );
}

#[test]
fn parameter_option_errors() {
    let check = |opts: ParameterOptions, words: &[&str]| {
        let mut ph = rate_phase(Transcription::Radau);
        ph.add_parameter("p", opts);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let e = OptimalControlProblem::new(traj, DerivMode::Auto)
            .err()
            .unwrap()
            .to_string();
        assert!(e.contains("phase 'phase0', variable 'p'"), "{e}");
        for w in words {
            assert!(e.contains(w), "{w}: {e}");
        }
    };
    check(ParameterOptions::new(&[f64::NAN]), &["value NaN", "finite"]);
    check(
        ParameterOptions::new(&[1.0]).opt(true).refs(2.0, 2.0),
        &["ref == ref0", "ParameterOptions::refs"],
    );
    check(
        ParameterOptions::new(&[1.0]).opt(true).scaler(0.0, 0.0),
        &["scaler 0", "nonzero"],
    );
    check(
        ParameterOptions::new(&[1.0]).optimize(3.0, 1.0),
        &["lower bound 3 > upper bound 1", "swap"],
    );
    check(
        ParameterOptions::new(&[1.0]).optimize(f64::NAN, 1.0),
        &["NaN bound"],
    );
    // The same checks on a trajectory parameter.
    let mut traj = Trajectory::new();
    traj.add_phase(rate_phase(Transcription::Radau));
    traj.add_parameter("p", ParameterOptions::new(&[1.0]).opt(true).refs(1.0, 1.0));
    let e = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("(trajectory)") && e.contains("'p'") && e.contains("ref == ref0"),
        "{e}"
    );
}
