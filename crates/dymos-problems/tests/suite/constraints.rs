//! Constraints and the objective: entries of shaped variables (`Bound::indices`,
//! `ObjectiveOptions::index`), scaling everywhere, the `linear` flag, one objective per
//! problem, and the set-up errors for bad bounds, scaling and indices. Expected values are
//! closed forms: a double integrator with a speed limit (`x_f = v_max (T - v_max / 2)`), and
//! the brachistochrone with a free final height, whose optimal wire is a cycloid ending
//! horizontally (`t_f = sqrt(pi x_f / g)`, or for a fixed time `T`, `x_f = g T^2 / pi` and a
//! drop of `2 g T^2 / pi^2`).

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, LinkageConstraint, Loc, ObjectiveOptions, Ode, OptimalControlProblem,
    ParameterOptions, Phase, ProblemBuilder, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, Constraint, DerivMode, Objective, Scalar, Scaling};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{BrachistochroneOde, phase as brachistochrone, problem_of};
use dymos_problems::brachistochrone_vector::BrachistochroneVectorOde;
use std::f64::consts::PI;

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];
const G: f64 = 9.80665;

fn solve(p: &mut OptimalControlProblem) {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
}

fn build_err<O: dymos::OdeSystem>(ph: Phase<O>) -> String {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .expect("the problem should be refused")
        .to_string()
}

fn constraint<'a>(p: &'a OptimalControlProblem, path: &str) -> &'a Constraint {
    &p.problem()
        .constraints()
        .iter()
        .find(|(n, _)| n == path)
        .unwrap_or_else(|| panic!("no constraint {path}"))
        .1
}

/// `s = (x, v)`, `s' = (v, u)`: the double integrator as one vector state.
#[derive(Clone)]
struct VectorDoubleIntegrator;

impl Ode for VectorDoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("s", 2);
        s.add_input("u", 1);
        s.add_output("sdot", 2);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let v = i["s"][1];
        let sd = &mut o["sdot"];
        sd[0] = v;
        sd[1] = i.scalar("u");
    }
}

fn speed_limited(t: Transcription) -> Phase<VectorDoubleIntegrator> {
    let mut ph = Phase::new("phase0", VectorDoubleIntegrator, GridSpec::new(t, 8, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(2.0));
    ph.add_state("s", StateOptions::new("sdot").size(2).fix_initial(true));
    ph.add_control(
        "u",
        ControlOptions::new()
            .bounds(-1.0, 1.0)
            .continuity(false, false),
    );
    ph
}

#[test]
fn path_constraint_on_one_entry_of_a_vector_state() {
    // Maximize x(2) from rest with |u| <= 1 and the speed (entry 1) at most 0.5: accelerate
    // until t = 0.5, then cruise: x_f = 0.5 (2 - 0.25) = 0.875. Constraining both entries
    // would cap x at 0.5 instead.
    for t in BOTH {
        let mut ph = speed_limited(t);
        ph.add_path_constraint("s", Bound::upper(0.5).indices(&[1]).scaler(2.0, 0.0));
        ph.add_objective("s", Loc::Final, -1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        p.set_linear_guess("phase0", "s", &[0.0, 0.0], &[0.8, 0.5])
            .unwrap();
        solve(&mut p);
        let s = p.final_values("phase0", "s").unwrap();
        assert!((s[0] - 0.875).abs() < 1e-6, "{t:?}: x_f = {}", s[0]);
        // The speed rides its limit (the final speed itself does not reach x_f under
        // Radau, so it is checked inside the phase).
        let (time, ts) = (
            p.timeseries("phase0", "time").unwrap(),
            p.timeseries("phase0", "s").unwrap(),
        );
        let k = time
            .iter()
            .position(|&tk| (tk - 1.0).abs() < 1e-12)
            .unwrap();
        assert!(
            (ts[2 * k + 1] - 0.5).abs() < 1e-6,
            "{t:?}: v(1) = {}",
            ts[2 * k + 1]
        );
        assert!(
            ts.iter().skip(1).step_by(2).all(|&v| v <= 0.5 + 1e-8),
            "{t:?}"
        );
        let path = if t == Transcription::Radau {
            "phase0.states:s"
        } else {
            "phase0.state_all.s"
        };
        let c = constraint(&p, path);
        assert_eq!(
            c.scaling,
            Scaling {
                scaler: 2.0,
                adder: 0.0
            }
        );
        // Only entry 1, once per node.
        let idx = c.indices.as_ref().unwrap();
        assert!(idx.iter().all(|k| k % 2 == 1), "{idx:?}");
        // Reports and plots show the limit on that entry's column only.
        let lim = p.timeseries_limits().unwrap();
        let of = |c: &str| lim.iter().find(|l| l.column == c).unwrap().limits.clone();
        assert_eq!(of("phase0.s[1]").len(), 1);
        assert_eq!(of("phase0.s[1]")[0].upper, 0.5);
        assert!(of("phase0.s[0]").is_empty());
    }
}

/// The brachistochrone with `pos = (y, x)`: the depth first, so the horizontal distance is
/// entry 1.
#[derive(Clone)]
struct BrachistochroneYx;

impl Ode for BrachistochroneYx {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("v", 1).units("m/s");
        s.add_input("theta", 1).units("rad");
        s.add_output("pos_dot", 2).units("m/s");
        s.add_output("vdot", 1).units("m/s**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, th) = (i.scalar("v"), i.scalar("theta"));
        let pd = &mut o["pos_dot"];
        pd[0] = -v * th.cos();
        pd[1] = v * th.sin();
        o.set("vdot", th.cos() * G);
    }
}

#[test]
fn objective_on_an_entry_of_a_vector_state() {
    // Maximize the distance (entry 1) reached in T = 2 s with the height free: the cycloid
    // that ends horizontally, x_f = g T^2 / pi, a drop of 2 g T^2 / pi^2.
    for t in BOTH {
        let mut ph = Phase::new("phase0", BrachistochroneYx, GridSpec::new(t, 20, 3));
        ph.set_time_options(TimeOptions::new().fix_duration(true).duration(2.0));
        ph.add_state(
            "pos",
            StateOptions::new("pos_dot")
                .size(2)
                .units("m")
                .fix_initial(true),
        );
        ph.add_state(
            "v",
            StateOptions::new("vdot").units("m/s").fix_initial(true),
        );
        ph.add_control(
            "theta",
            ControlOptions::new().units("deg").bounds(0.01, 179.9),
        );
        ph.add_objective_with(
            "pos",
            Loc::Final,
            ObjectiveOptions::new().index(1).refs(0.0, -10.0),
        );
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        p.set_linear_guess("phase0", "pos", &[10.0, 0.0], &[5.0, 10.0])
            .unwrap();
        p.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
        p.set_linear_guess("phase0", "theta", &[5.0], &[90.0])
            .unwrap();
        let (_, obj) = p.problem().objective().unwrap().clone();
        assert_eq!(obj.scaling, Scaling::from_refs(0.0, -10.0));
        solve(&mut p);
        let pos = p.final_values("phase0", "pos").unwrap();
        let x_f = G * 4.0 / PI;
        let drop = 2.0 * G * 4.0 / (PI * PI);
        assert!(
            (pos[1] - x_f).abs() < 1e-4,
            "{t:?}: x_f = {} vs {x_f}",
            pos[1]
        );
        assert!(
            (10.0 - pos[0] - drop).abs() < 1e-4,
            "{t:?}: drop {} vs {drop}",
            10.0 - pos[0]
        );
        let th = p.final_value("phase0", "theta").unwrap();
        assert!((th - 90.0).abs() < 0.5, "{t:?}: theta_f = {th}");
    }
}

fn free_height(t: Transcription) -> Phase<BrachistochroneVectorOde> {
    let mut ph = Phase::new(
        "phase0",
        BrachistochroneVectorOde::default(),
        GridSpec::new(t, 20, 3),
    );
    ph.set_time_options(TimeOptions::new().duration(2.0).duration_bounds(0.5, 10.0));
    ph.add_state(
        "pos",
        StateOptions::new("pos_dot")
            .size(2)
            .units("m")
            .fix_initial(true),
    );
    ph.add_state(
        "v",
        StateOptions::new("vdot").units("m/s").fix_initial(true),
    );
    ph.add_control(
        "theta",
        ControlOptions::new().units("deg").bounds(0.01, 179.9),
    );
    ph.add_parameter("g", ParameterOptions::new(&[G]).units("m/s**2"));
    ph.add_objective("time", Loc::Final, 1.0);
    ph
}

fn free_height_solved(ph: Phase<BrachistochroneVectorOde>) -> OptimalControlProblem {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_linear_guess("phase0", "pos", &[0.0, 10.0], &[10.0, 5.0])
        .unwrap();
    p.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    p.set_linear_guess("phase0", "theta", &[5.0], &[90.0])
        .unwrap();
    solve(&mut p);
    p
}

#[test]
fn boundary_constraint_on_one_entry_of_a_vector_state() {
    // x_f = 10 (entry 0), y_f free: t_f = sqrt(pi x_f / g). Through Bound::indices (scaled)
    // and through the index argument.
    let want = (PI * 10.0 / G).sqrt();
    for t in BOTH {
        let mut ph = free_height(t);
        ph.add_boundary_constraint(
            "pos",
            Loc::Final,
            Bound::equals(10.0).indices(&[0]).refs(5.0, 15.0),
            None,
        );
        let p = free_height_solved(ph);
        let tf = p.final_value("phase0", "time").unwrap();
        assert!((tf - want).abs() < 1e-4, "{t:?}: t_f = {tf} vs {want}");
        let c = constraint(&p, "phase0.states:pos");
        assert_eq!(c.scaling, Scaling::from_refs(5.0, 15.0));
        assert_eq!(c.indices.as_ref().unwrap().len(), 1);
    }
    let mut ph = free_height(Transcription::Radau);
    ph.add_boundary_constraint("pos", Loc::Final, Bound::equals(10.0), Some(0));
    let p = free_height_solved(ph);
    assert!((p.final_value("phase0", "time").unwrap() - want).abs() < 1e-4);
}

/// The brachistochrone with the final x free (for a boundary constraint on it).
fn brachistochrone_free_x(grid: GridSpec) -> Phase<BrachistochroneOde> {
    let mut p = Phase::new("phase0", BrachistochroneOde::default(), grid);
    p.set_time_options(TimeOptions::new().duration_bounds(0.5, 10.0).duration(2.0));
    p.add_state("x", StateOptions::new("xdot").units("m").fix_initial(true));
    p.add_state(
        "y",
        StateOptions::new("ydot")
            .units("m")
            .fix_initial(true)
            .fix_final(true),
    );
    p.add_state(
        "v",
        StateOptions::new("vdot").units("m/s").fix_initial(true),
    );
    p.add_control(
        "theta",
        ControlOptions::new().units("deg").bounds(0.01, 179.9),
    );
    p.add_parameter("g", ParameterOptions::new(&[G]).units("m/s**2"));
    p.add_objective("time", Loc::Final, 1.0);
    p
}

#[test]
fn linear_boundary_constraint() {
    // The brachistochrone with x_f = 10 as a boundary constraint declared linear (a state
    // is its design values): the same t_f = 1.8016 s, and the model constraint is linear.
    for t in BOTH {
        let mut ph = brachistochrone_free_x(GridSpec::new(t, 10, 3));
        ph.add_boundary_constraint("x", Loc::Final, Bound::equals(10.0).linear(), None);
        let mut p = problem_of(ph, DerivMode::Auto).unwrap();
        assert!(constraint(&p, "phase0.states:x").linear);
        solve(&mut p);
        let tf = p.final_value("phase0", "time").unwrap();
        assert!((tf - 1.8016).abs() < 1e-3, "{t:?}: t_f = {tf}");
        assert!((p.final_value("phase0", "x").unwrap() - 10.0).abs() < 1e-8);
    }
    // An ODE output is no linear function of the design variables.
    let mut ph = brachistochrone(GridSpec::new(Transcription::Radau, 3, 3));
    ph.add_boundary_constraint("vdot", Loc::Final, Bound::lower(0.0).linear(), None);
    let e = build_err(ph);
    assert!(
        e.contains("'vdot'") && e.contains("linear") && e.contains("drop Bound::linear"),
        "{e}"
    );
}

#[test]
fn a_second_objective_is_refused_naming_both() {
    let mut ph = brachistochrone(GridSpec::new(Transcription::Radau, 3, 3));
    ph.add_objective("v", Loc::Final, -1.0);
    let e = build_err(ph);
    assert!(
        e.contains("phase 'phase0'")
            && e.contains("'time'")
            && e.contains("'v'")
            && e.contains("second objective"),
        "{e}"
    );
    // A phase objective and a problem objective.
    let mut traj = Trajectory::new();
    traj.add_phase(brachistochrone(GridSpec::new(Transcription::Radau, 3, 3)));
    let mut b = ProblemBuilder::new(traj);
    b.add_objective("phase0.t_duration", Objective::new());
    let e = b.build(DerivMode::Auto).err().unwrap().to_string();
    assert!(
        e.contains("'phase0.t_duration'") && e.contains("'time'") && e.contains("second objective"),
        "{e}"
    );
    // Two problem objectives (the phase has none).
    let mut traj = Trajectory::new();
    traj.add_phase(speed_limited(Transcription::Radau));
    let mut b = ProblemBuilder::new(traj);
    b.add_objective("phase0.states:s", Objective::new())
        .add_objective("phase0.t_duration", Objective::new());
    let e = b.build(DerivMode::Auto).err().unwrap().to_string();
    assert!(
        e.contains("'phase0.states:s'")
            && e.contains("'phase0.t_duration'")
            && e.contains("second objective"),
        "{e}"
    );
}

#[test]
fn constraint_and_objective_errors() {
    // Each error names the phase, the variable, the option and the fix.
    let check = |f: &dyn Fn(&mut Phase<BrachistochroneOde>), words: &[&str]| {
        let mut ph = brachistochrone_free_x(GridSpec::new(Transcription::Radau, 3, 3));
        f(&mut ph);
        let e = build_err(ph);
        assert!(e.contains("phase 'phase0'"), "{e}");
        for w in words {
            assert!(e.contains(w), "{w}: {e}");
        }
    };
    check(
        &|p| {
            p.add_boundary_constraint("x", Loc::Final, Bound::equals(f64::NAN), None);
        },
        &["'x'", "boundary constraint", "NaN bound"],
    );
    check(
        &|p| {
            p.add_path_constraint("v", Bound::between(3.0, 1.0));
        },
        &["'v'", "path constraint", "lower 3 > upper 1", "swap"],
    );
    check(
        &|p| {
            p.add_path_constraint("v", Bound::upper(20.0).refs(2.0, 2.0));
        },
        &["'v'", "ref == ref0", "Bound::refs"],
    );
    check(
        &|p| {
            p.add_path_constraint("v", Bound::upper(20.0).refs(0.0, f64::NAN));
        },
        &["'v'", "finite"],
    );
    check(
        &|p| {
            p.add_boundary_constraint("x", Loc::Final, Bound::equals(10.0).scaler(0.0, 1.0), None);
        },
        &["'x'", "scaler 0", "nonzero"],
    );
    check(
        &|p| {
            p.add_boundary_constraint("x", Loc::Final, Bound::equals(10.0).indices(&[1]), None);
        },
        &[
            "'x'",
            "boundary constraint indices",
            "index 1",
            "1 entries per node",
        ],
    );
    check(
        &|p| {
            p.add_path_constraint("theta", Bound::upper(1.0).indices(&[3]));
        },
        &["'theta'", "path constraint indices", "index 3"],
    );
    check(
        &|p| {
            p.add_path_constraint("theta", Bound::upper(1.0).indices(&[]));
        },
        &["'theta'", "empty"],
    );
    check(
        &|p| {
            p.add_boundary_constraint("x", Loc::Final, Bound::equals(10.0).indices(&[0]), Some(0));
        },
        &["'x'", "both an index argument and Bound::indices"],
    );
    check(
        &|p| {
            p.add_boundary_constraint("g", Loc::Final, Bound::upper(10.0), None);
        },
        &["'g'", "fixed parameter", "ParameterOptions::opt"],
    );
    check(
        &|p| {
            p.add_path_constraint("nope", Bound::upper(1.0));
        },
        &["'nope'", "is not a state, control"],
    );
    // The objective: one per phase, a valid entry, a usable scaling.
    let objective = |o: ObjectiveOptions, words: &[&str]| {
        let mut ph = speed_limited(Transcription::Radau);
        ph.add_objective_with("s", Loc::Final, o);
        let e = build_err(ph);
        assert!(e.contains("phase 'phase0', variable 's'"), "{e}");
        for w in words {
            assert!(e.contains(w), "{w}: {e}");
        }
    };
    objective(
        ObjectiveOptions::new().index(2),
        &["objective's index", "index 2", "2 entries"],
    );
    objective(
        ObjectiveOptions::new().refs(1.0, 1.0),
        &["objective's scaling", "ref == ref0"],
    );
    objective(ObjectiveOptions::new().scaler(0.0, 0.0), &["scaler 0"]);
    objective(
        ObjectiveOptions::maximize().scaler(f64::NAN, 0.0),
        &["finite"],
    );
}

#[test]
fn linkage_scaling_and_errors() {
    // Two speed-limited phases, the second starting where the first ends: x and v linked,
    // each linkage scaled; bad linkage bounds are refused naming both sides.
    let two = |bound: Bound| {
        let mut traj = Trajectory::new();
        let mut a = speed_limited(Transcription::Radau);
        a.add_path_constraint("s", Bound::upper(0.5).indices(&[1]));
        let grid = GridSpec::new(Transcription::Radau, 8, 3);
        let mut b2 = Phase::new("phase1", VectorDoubleIntegrator, grid);
        b2.set_time_options(
            TimeOptions::new()
                .fix_initial(false)
                .initial(2.0)
                .fix_duration(true)
                .duration(2.0),
        );
        b2.add_state("s", StateOptions::new("sdot").size(2));
        b2.add_control(
            "u",
            ControlOptions::new()
                .bounds(-1.0, 1.0)
                .continuity(false, false),
        );
        b2.add_path_constraint("s", Bound::upper(0.5).indices(&[1]));
        b2.add_objective("s", Loc::Final, -1.0);
        traj.add_phase(a);
        traj.add_phase(b2);
        traj.link_phases(&["phase0", "phase1"], &["time"]);
        traj.add_linkage_constraint(
            LinkageConstraint::continuity("phase0", "s", "phase1", "s").bound(bound),
        );
        OptimalControlProblem::new(traj, DerivMode::Auto)
    };
    let mut p = two(Bound::equals(0.0).scaler(4.0, 0.0)).unwrap();
    assert_eq!(
        constraint(&p, "link_1.out").scaling,
        Scaling {
            scaler: 4.0,
            adder: 0.0
        }
    );
    p.set_linear_guess("phase0", "s", &[0.0, 0.0], &[0.8, 0.5])
        .unwrap();
    p.set_linear_guess("phase1", "s", &[0.8, 0.5], &[1.8, 0.5])
        .unwrap();
    solve(&mut p);
    // Over 4 s with v <= 0.5: x_f = 0.5 (4 - 0.25) = 1.875.
    let s = p.final_values("phase1", "s").unwrap();
    assert!((s[0] - 1.875).abs() < 1e-6, "x_f = {}", s[0]);
    for (bound, words) in [
        (Bound::between(1.0, 0.0), &["lower 1 > upper 0", "swap"][..]),
        (Bound::equals(0.0).refs(3.0, 3.0), &["ref == ref0"][..]),
        (
            Bound::equals(0.0).indices(&[2]),
            &["index 2", "Bound::indices"][..],
        ),
    ] {
        let e = two(bound).err().unwrap().to_string();
        assert!(
            e.contains("phase 'phase1', variable 's'") && e.contains("'s' of phase 'phase0'"),
            "{e}"
        );
        for w in words {
            assert!(e.contains(w), "{w}: {e}");
        }
    }
}
