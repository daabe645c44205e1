//! Trajectories of several phases and trajectories inside larger models: a brachistochrone
//! split into a Radau and a Gauss-Lobatto phase reaches the one-phase answer t_f = 1.8016 s
//! and is continuous across the linkage; a trajectory parameter reaches the phases (and,
//! optimized, its bound, where t_f scales as 1/sqrt(g)); the length-constrained
//! brachistochrone (a post-processing analysis outside the phase) reaches t_f = 1.8768 s with
//! S = 11.4 m (known-answers.md); bad linkages are clear errors.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    ControlOptions, LinkageConstraint, Loc, OptimalControlProblem, ParameterOptions, Phase,
    StateOptions, TimeOptions, Trajectory,
};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::BrachistochroneOde;
use dymos_problems::{RunOptions, by_name};

fn half(name: &str, t: Transcription, first: bool) -> Phase<BrachistochroneOde> {
    let mut p = Phase::new(name, BrachistochroneOde::default(), GridSpec::new(t, 6, 3));
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(first)
            .fix_duration(first)
            .initial(if first { 0.0 } else { 0.9 })
            .duration(0.9)
            .initial_bounds(0.0, 5.0)
            .duration_bounds(0.1, 5.0),
    );
    for (s, rate, u) in [("x", "xdot", "m"), ("y", "ydot", "m"), ("v", "vdot", "m/s")] {
        let mut o = StateOptions::new(rate).units(u);
        if first {
            o = o.fix_initial(true);
        } else if s != "v" {
            o = o.fix_final(true);
        }
        p.add_state(s, o);
    }
    p.add_control(
        "theta",
        ControlOptions::new().units("deg").bounds(0.01, 179.9),
    );
    p
}

fn two_phase(links: bool) -> Trajectory {
    let a = half("a", Transcription::Radau, true);
    let mut b = half("b", Transcription::GaussLobatto, false);
    b.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(a);
    traj.add_phase(b);
    traj.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    if links {
        traj.link_phases(&["a", "b"], &["*"]);
    }
    traj
}

fn guess(p: &mut OptimalControlProblem) {
    p.set_time("a", 0.0, 0.9).unwrap();
    p.set_time("b", 0.9, 0.9).unwrap();
    for (ph, x, y, v, th) in [
        ("a", [0.0, 4.0], [10.0, 8.0], [0.0, 6.0], [5.0, 50.0]),
        ("b", [4.0, 10.0], [8.0, 5.0], [6.0, 9.9], [50.0, 100.0]),
    ] {
        p.set_linear_guess(ph, "x", &x[..1], &x[1..]).unwrap();
        p.set_linear_guess(ph, "y", &y[..1], &y[1..]).unwrap();
        p.set_linear_guess(ph, "v", &v[..1], &v[1..]).unwrap();
        p.set_linear_guess(ph, "theta", &th[..1], &th[1..]).unwrap();
    }
}

fn solve(p: &mut OptimalControlProblem) {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
}

#[test]
fn two_phases_linked_reach_the_one_phase_answer() {
    let mut p = OptimalControlProblem::new(two_phase(true), DerivMode::Auto).unwrap();
    guess(&mut p);
    solve(&mut p);
    let t_f = p.final_value("b", "time").unwrap();
    assert!((t_f - 1.8016).abs() < 1e-3, "t_f = {t_f}");
    for v in ["time", "x", "y", "v"] {
        let a = p.final_value("a", v).unwrap();
        let b = p.timeseries("b", v).unwrap()[0];
        assert!((a - b).abs() < 1e-8, "{v}: {a} vs {b}");
    }
    // The linkage constraints are exact derivatives like the rest.
    let c = p.problem_mut().check_totals(1e-6).unwrap();
    assert!(c.max_rel_err < 1e-5, "{}", c.max_rel_err);
}

#[test]
fn optimized_trajectory_parameter_goes_to_its_bound() {
    // Minimum time falls as g grows: with g in [9, 10], g = 10 and t_f = 1.8016 sqrt(g0/10)
    // (the dynamics scale: t -> t / sqrt(g)).
    let mut traj = Trajectory::new();
    let ph = dymos_problems::brachistochrone::phase(GridSpec::new(Transcription::Radau, 10, 3));
    traj.add_phase(ph);
    traj.add_parameter(
        "g",
        ParameterOptions::new(&[9.5])
            .units("m/s**2")
            .optimize(9.0, 10.0),
    );
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("phase0", 0.0, 2.0).unwrap();
    p.set_linear_guess("phase0", "x", &[0.0], &[10.0]).unwrap();
    p.set_linear_guess("phase0", "y", &[10.0], &[5.0]).unwrap();
    p.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    p.set_linear_guess("phase0", "theta", &[5.0], &[100.5])
        .unwrap();
    solve(&mut p);
    let g = p.problem().get_val("traj.parameters:g").unwrap()[0];
    assert!((g - 10.0).abs() < 1e-6, "g = {g}");
    let t_f = p.final_value("phase0", "time").unwrap();
    let want = 1.8016 * (9.80665f64 / 10.0).sqrt();
    assert!((t_f - want).abs() < 1e-3, "t_f = {t_f}, want {want}");
}

#[test]
fn length_constrained_brachistochrone() {
    let s = by_name("length-constrained-brachistochrone")
        .unwrap()
        .run(&RunOptions::default())
        .unwrap();
    assert_eq!(s.status, Status::Optimal, "{}", s.status);
    let v = |k: &str| s.values.iter().find(|(n, _)| n == k).unwrap().1;
    assert!((v("t_f") - 1.8768).abs() < 2e-3, "t_f = {}", v("t_f"));
    assert!((v("S") - 11.4).abs() < 1e-6, "S = {}", v("S"));
    // Uncompressed Radau 50x3, as in the paper: 746 design variables (Table 2).
    assert_eq!(s.n_vars, 746);
}

#[test]
fn bad_linkages_are_clear_errors() {
    let err = |traj: Trajectory| {
        OptimalControlProblem::new(traj, DerivMode::Auto)
            .err()
            .expect("an error")
            .to_string()
    };
    let mut t = two_phase(false);
    t.link_phases(&["a", "nope"], &["*"]);
    let e = err(t);
    assert!(e.contains("nope"), "{e}");
    let mut t = two_phase(false);
    t.add_linkage_constraint(LinkageConstraint::continuity("a", "speed", "b", "v"));
    let e = err(t);
    assert!(e.contains("'speed'") && e.contains("'a'"), "{e}");
    // x is fixed at the start of a and at the end of b: linking those ends is unsatisfiable.
    let mut t = two_phase(false);
    t.add_linkage_constraint(
        LinkageConstraint::continuity("a", "x", "b", "x").at(Loc::Initial, Loc::Final),
    );
    let e = err(t);
    assert!(e.contains("fixed") && e.contains("'x'"), "{e}");
    let mut t = two_phase(false);
    t.add_parameter("mass", ParameterOptions::new(&[1.0]));
    let e = err(t);
    assert!(e.contains("'mass'") && e.contains("no phase"), "{e}");
}

#[test]
fn wire_length_partials_and_hessian_are_exact() {
    let grid = GridSpec::new(Transcription::Radau, 5, 3).with_compressed(false);
    let mut p = dymos_problems::length_constrained::problem(grid, DerivMode::Auto).unwrap();
    let m = p.problem_mut();
    m.run_model().unwrap();
    let pc = m.check_partials(1e-6).unwrap();
    assert!(pc.worst_rel() < 1e-5, "{:?}", pc.mismatches(1e-5));
    let (_, n_g) = m.nlp_size().unwrap();
    let lambda: Vec<f64> = (0..n_g).map(|k| 1.0 - 0.01 * k as f64).collect();
    let hc = m.check_hessian(1.0, &lambda, 1e-6).unwrap();
    assert!(hc.max_rel_err < 1e-5, "{}", hc.max_rel_err);
    // S of the straight chord from (0, 10) to (10, 5) is its length, sqrt(125).
    let theta = 10f64.atan2(5.0).to_degrees();
    p.set_linear_guess("phase0", "x", &[0.0], &[10.0]).unwrap();
    p.set_linear_guess("phase0", "theta", &[theta], &[theta])
        .unwrap();
    p.problem_mut().run_model().unwrap();
    let s = p.problem().get_val("length.S").unwrap()[0];
    assert!((s - 125f64.sqrt()).abs() < 1e-9, "S = {s}");
}

#[test]
fn connected_linkages_give_the_same_optimum_with_fewer_variables() {
    let mut linked = OptimalControlProblem::new(two_phase(true), DerivMode::Auto).unwrap();
    let mut t = two_phase(false);
    t.link_phases_connected(&["a", "b"], &["*"]).unwrap();
    let mut connected = OptimalControlProblem::new(t, DerivMode::Auto).unwrap();
    let (n1, m1) = linked.problem().nlp_size().unwrap();
    let (n2, m2) = connected.problem().nlp_size().unwrap();
    // t_initial and the three initial states of b leave the design, their linkages too.
    assert_eq!((n1 - n2, m1 - m2), (4, 4));
    for p in [&mut linked, &mut connected] {
        guess(p);
        solve(p);
    }
    let tf = |p: &OptimalControlProblem| p.final_value("b", "time").unwrap();
    assert!((tf(&linked) - tf(&connected)).abs() < 1e-6);
    assert!((tf(&connected) - 1.8016).abs() < 1e-3);
    for v in ["time", "x", "y", "v"] {
        let a = connected.final_value("a", v).unwrap();
        let b = connected.timeseries("b", v).unwrap()[0];
        assert!((a - b).abs() < 1e-12, "{v}: {a} vs {b}");
    }
    let c = connected.problem_mut().check_totals(1e-6).unwrap();
    assert!(c.max_rel_err < 1e-5, "{}", c.max_rel_err);
    // A cycle of connected phases, and a fixed start, are refused.
    let mut t = Trajectory::new();
    t.add_phase(half("c", Transcription::Radau, false));
    t.add_phase(half("d", Transcription::Radau, false));
    t.link_phases_connected(&["c", "d"], &["x"]).unwrap();
    let e = t
        .link_phases_connected(&["d", "c"], &["y"])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("cycle"), "{e}");
    let mut t = two_phase(false);
    let e = t
        .link_phases_connected(&["b", "a"], &["x"])
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("'a'") && e.contains("fix_initial"), "{e}");
}

fn run_builtin(name: &str, extra: &[(&str, &str)]) -> dymos_problems::RunSummary {
    let mut o = RunOptions::default();
    for (k, v) in extra {
        o.extra.insert(k.to_string(), v.to_string());
    }
    by_name(name).unwrap().run(&o).unwrap()
}

fn value(s: &dymos_problems::RunSummary, k: &str) -> f64 {
    s.values.iter().find(|(n, _)| n == k).unwrap().1
}

#[test]
fn cannonball_two_phases_with_sizing() {
    let s = run_builtin("cannonball", &[]);
    assert_eq!(s.status, Status::Optimal, "{}", s.status);
    let range = value(&s, "range");
    assert!((range / 3183.25 - 1.0).abs() < 1e-2, "range = {range}");
    let r = value(&s, "radius");
    assert!((0.01..=0.10).contains(&r), "radius = {r}");
    // Continuity across the linkage, from the timeseries.
    let col = |n: &str| &s.timeseries.iter().find(|(c, _)| c == n).unwrap().1;
    for v in ["time", "r", "h", "gam", "v"] {
        let a = *col(&format!("ascent.{v}")).last().unwrap();
        let b = col(&format!("descent.{v}"))[0];
        assert!((a - b).abs() < 1e-8, "{v}: {a} vs {b}");
    }
    // The initial kinetic energy constraint is active: 0.5 m v0^2 = 400 kJ.
    let ke0 = col("ascent.ke")[0];
    assert!((ke0 / 4e5 - 1.0).abs() < 1e-7, "ke0 = {ke0}");
}

#[test]
fn cannonball_matrix_state() {
    for t in ["radau", "gauss-lobatto"] {
        let s = run_builtin("cannonball-matrix", &[("transcription", t)]);
        assert_eq!(s.status, Status::Optimal, "{t}: {}", s.status);
        let want = 2.0 * 10.0 / 9.81;
        let t_f = value(&s, "t_f");
        assert!((t_f / want - 1.0).abs() < 1e-5, "{t}: t_f = {t_f}");
        assert!((value(&s, "x_f") / (10.0 * want) - 1.0).abs() < 1e-5, "{t}");
        assert!(value(&s, "y_f").abs() < 1e-6, "{t}");
    }
}

#[test]
fn branching_one_phase_feeds_two() {
    let a = half("a", Transcription::Radau, true);
    let mut b1 = half("b1", Transcription::GaussLobatto, false);
    b1.add_objective("time", Loc::Final, 1.0);
    let b2 = half("b2", Transcription::Radau, false);
    let mut traj = Trajectory::new();
    traj.add_phase(a);
    traj.add_phase(b1);
    traj.add_phase(b2);
    traj.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    traj.link_phases(&["a", "b1"], &["*"]);
    traj.link_phases(&["a", "b2"], &["*"]);
    // The second branch must arrive when the first does: the same (unique) optimal path.
    traj.add_linkage_constraint(
        LinkageConstraint::continuity("b1", "time", "b2", "time").at(Loc::Final, Loc::Final),
    );
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("a", 0.0, 0.9).unwrap();
    for (v, s, e) in [
        ("x", 0.0, 4.0),
        ("y", 10.0, 8.0),
        ("v", 0.0, 6.0),
        ("theta", 5.0, 50.0),
    ] {
        p.set_linear_guess("a", v, &[s], &[e]).unwrap();
    }
    for b in ["b1", "b2"] {
        p.set_time(b, 0.9, 0.9).unwrap();
        for (v, s, e) in [
            ("x", 4.0, 10.0),
            ("y", 8.0, 5.0),
            ("v", 6.0, 9.9),
            ("theta", 50.0, 100.0),
        ] {
            p.set_linear_guess(b, v, &[s], &[e]).unwrap();
        }
    }
    solve(&mut p);
    for b in ["b1", "b2"] {
        let t_f = p.final_value(b, "time").unwrap();
        assert!((t_f - 1.8016).abs() < 1e-3, "{b}: t_f = {t_f}");
        for v in ["time", "x", "y", "v"] {
            let end = p.final_value("a", v).unwrap();
            let start = p.timeseries(b, v).unwrap()[0];
            assert!((end - start).abs() < 1e-8, "{b} {v}: {end} vs {start}");
        }
    }
}

#[test]
fn linkage_of_incompatible_units_is_an_error() {
    let mut t = two_phase(false);
    t.add_linkage_constraint(LinkageConstraint::continuity("a", "x", "b", "theta"));
    let e = OptimalControlProblem::new(t, DerivMode::Auto)
        .err()
        .expect("an error")
        .to_string();
    assert!(e.contains("deg") && e.contains('m'), "{e}");
}
