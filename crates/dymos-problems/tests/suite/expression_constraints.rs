//! String expressions in the phase API (Dymos' `add_boundary_constraint("r = sqrt(x**2 +
//! y**2)", ...)`): quantities computed at every node from the phase's variables, constrained,
//! minimized and put in the timeseries, on both transcriptions. Expected values are closed
//! forms: the brachistochrone's cycloid (`x = R (phi - sin phi)`, `drop = R (1 - cos phi)`,
//! `t_f = phi_f sqrt(R / g)`, and Snell's law `v / sin(theta) = 2 sqrt(g R)` along it), and
//! the speed-limited double integrator (`x_f = v_max (T - v_max)`).

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, Loc, OptimalControlProblem, ParameterOptions, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::BrachistochroneOde;
use dymos_problems::double_integrator::phase as double_integrator;

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];
const G: f64 = 9.80665;

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b} (tolerance {tol})");
}

/// The cycloid from (0, 10) through (10, 5): `(phi_f, R)` with
/// `(phi - sin phi) / (1 - cos phi) = 10 / 5`, by bisection.
fn cycloid() -> (f64, f64) {
    let f = |p: f64| (p - p.sin()) / (1.0 - p.cos()) - 2.0;
    let (mut lo, mut hi) = (1e-3, 2.0 * std::f64::consts::PI - 1e-3);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if f(mid) > 0.0 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    let phi = 0.5 * (lo + hi);
    (phi, 5.0 / (1.0 - phi.cos()))
}

/// The brachistochrone of Dymos' example without an objective (`x_final` fixed or not).
fn brachistochrone(
    t: Transcription,
    segments: usize,
    fix_x_final: bool,
) -> Phase<BrachistochroneOde> {
    let mut p = Phase::new(
        "phase0",
        BrachistochroneOde::default(),
        GridSpec::new(t, segments, 3),
    );
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 10.0)
            .duration(2.0),
    );
    let end = |s: StateOptions, fix: bool| s.units("m").fix_initial(true).fix_final(fix);
    p.add_state("x", end(StateOptions::new("xdot"), fix_x_final));
    p.add_state("y", end(StateOptions::new("ydot"), true));
    p.add_state(
        "v",
        StateOptions::new("vdot").units("m/s").fix_initial(true),
    );
    p.add_control(
        "theta",
        ControlOptions::new()
            .units("deg")
            .bounds(0.01, 179.9)
            .continuity(true, true),
    );
    p.add_parameter("g", ParameterOptions::new(&[G]).units("m/s**2"));
    p
}

fn brachistochrone_problem(p: Phase<BrachistochroneOde>) -> OptimalControlProblem {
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

/// Solve; the objective's unscaled value.
fn solve(p: &mut OptimalControlProblem) -> f64 {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    r.objective
}

/// The final point unfixed in x but held on the circle `r = sqrt(x**2 + y**2) = sqrt(125)`
/// (with y_f = 5, x_f = 10 is its only point with x > 0): the same cycloid, t_f from the
/// closed form; without the expression's constraint x_f would be free.
#[test]
fn final_radius_replaces_the_fixed_end() {
    let (phi, r) = cycloid();
    let t_f = phi * (r / G).sqrt();
    close(t_f, 1.801603, 1e-6, "the closed form itself");
    for t in BOTH {
        let mut ph = brachistochrone(t, 10, false);
        ph.add_boundary_constraint(
            "r = sqrt(x**2 + y**2)",
            Loc::Final,
            Bound::equals(125f64.sqrt()),
            None,
        );
        ph.add_objective("time", Loc::Final, 1.0);
        let mut p = brachistochrone_problem(ph);
        solve(&mut p);
        close(p.final_value("phase0", "time").unwrap(), t_f, 2e-6, "t_f");
        close(p.final_value("phase0", "x").unwrap(), 10.0, 1e-7, "x_f");
        let rs = p.timeseries("phase0", "r").unwrap();
        close(*rs.last().unwrap(), 125f64.sqrt(), 1e-8, "r at the end");
        close(rs[0], 10.0, 1e-12, "r at the start (0, 10)");
    }
}

/// Minimizing `t2 = 2 * time` at the end: the same wire, the objective twice the
/// cycloid's time, and `t2` in the timeseries at every node.
#[test]
fn objective_on_an_expression() {
    let (phi, r) = cycloid();
    let t_f = phi * (r / G).sqrt();
    let mut ph = brachistochrone(Transcription::Radau, 10, true);
    ph.add_objective("t2 = 2 * time", Loc::Final, 1.0);
    let mut p = brachistochrone_problem(ph);
    let obj = solve(&mut p);
    close(obj, 2.0 * t_f, 4e-6, "objective");
    close(p.final_value("phase0", "time").unwrap(), t_f, 2e-6, "t_f");
    let time = p.timeseries("phase0", "time").unwrap();
    let t2 = p.timeseries("phase0", "t2").unwrap();
    assert_eq!(time.len(), t2.len());
    for (a, b) in t2.iter().zip(&time) {
        close(*a, 2.0 * b, 1e-12, "t2 = 2 time");
    }
}

/// Timeseries outputs: `q = 0.5 * v**2` in the units given, against the timeseries of v;
/// Snell's law along the solved wire, `v / sin(theta) = 2 sqrt(g R)` (the cycloid's
/// constant) away from the start, where both go to zero.
#[test]
fn timeseries_expressions_against_closed_forms() {
    let (_, r) = cycloid();
    let snell = 2.0 * (G * r).sqrt();
    for t in BOTH {
        let mut ph = brachistochrone(t, 10, true);
        ph.add_objective("time", Loc::Final, 1.0);
        ph.add_timeseries_output("q = 0.5 * v**2", Some("m**2/s**2"));
        // theta is a control in degrees, and an expression reads it in the phase's units.
        ph.add_timeseries_output("snell = v / sin(theta * pi / 180)", None);
        // A plain name already in the timeseries is accepted as it is.
        ph.add_timeseries_output("xdot", None);
        let mut p = brachistochrone_problem(ph);
        solve(&mut p);
        let v = p.timeseries("phase0", "v").unwrap();
        let q = p.timeseries("phase0", "q").unwrap();
        assert_eq!(v.len(), q.len());
        for (qk, vk) in q.iter().zip(&v) {
            close(*qk, 0.5 * vk * vk, 1e-12 * vk.abs().max(1.0).powi(2), "q");
        }
        assert_eq!(
            p.timeseries_units("phase0", "q").unwrap().as_deref(),
            Some("m**2/s**2")
        );
        let time = p.timeseries("phase0", "time").unwrap();
        let s = p.timeseries("phase0", "snell").unwrap();
        for (k, sk) in s.iter().enumerate().filter(|(k, _)| time[*k] > 0.3) {
            // The collocation's error in theta, largest near the start (5e-5 measured).
            close(
                *sk,
                snell,
                1e-4 * snell,
                &format!("{t:?}: Snell at node {k}"),
            );
        }
        let table = p.timeseries_table().unwrap();
        for col in ["phase0.q", "phase0.snell"] {
            assert!(table.iter().any(|(n, _)| n == col), "no column {col}");
        }
    }
}

/// The double integrator (T = 1, from rest to rest, maximum distance) with its speed
/// limited by a path constraint on `ke = 0.5 * v**2 <= 0.5 v_max**2`: accelerate to
/// `v_max`, cruise, brake, so `x_f = v_max (T - v_max)` (0.25 without the limit). The
/// switches at 0.25 and 0.75 are on segment boundaries, so the collocation is exact.
#[test]
fn path_constraint_limits_the_speed() {
    let vmax = 0.25;
    for t in BOTH {
        // Uncompressed, so that a Gauss-Lobatto control may jump at a segment boundary.
        let mut ph = double_integrator(GridSpec::new(t, 20, 3).with_compressed(false));
        ph.add_path_constraint(
            "ke = 0.5 * v**2",
            Bound::upper(0.5 * vmax * vmax).scaled(0.05),
        );
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        p.set_time("phase0", 0.0, 1.0).unwrap();
        p.set_linear_guess("phase0", "x", &[0.0], &[0.2]).unwrap();
        p.set_linear_guess("phase0", "u", &[1.0], &[-1.0]).unwrap();
        solve(&mut p);
        let x_f = p.final_value("phase0", "x").unwrap();
        close(x_f, vmax * (1.0 - vmax), 1e-6, &format!("{t:?}: x_f"));
        let ke = p.timeseries("phase0", "ke").unwrap();
        let top = ke.iter().cloned().fold(f64::MIN, f64::max);
        close(top, 0.5 * vmax * vmax, 1e-7, "the limit is reached");
    }
}

/// What an expression reads: `time_phase` (time since the start), `t_duration`, a
/// parameter and a control rate, at a point that is not a solution (no solve: the model
/// is run once at the guess).
#[test]
fn expressions_read_every_kind_of_variable() {
    for t in BOTH {
        let mut ph = brachistochrone(t, 4, true);
        ph.add_objective("time", Loc::Final, 1.0);
        ph.add_timeseries_output("tp = time_phase / t_duration", None);
        ph.add_timeseries_output("w = g * theta_rate", None);
        ph.add_timeseries_output("w2 = 2 * w + x", None);
        let mut p = brachistochrone_problem(ph);
        p.set_time("phase0", 1.5, 2.0).unwrap();
        p.problem_mut().run_model().unwrap();
        let time = p.timeseries("phase0", "time").unwrap();
        let tp = p.timeseries("phase0", "tp").unwrap();
        for (a, b) in tp.iter().zip(&time) {
            close(*a, (b - 1.5) / 2.0, 1e-12, "tp");
        }
        close(tp[0], 0.0, 1e-15, "tp at the start");
        close(*tp.last().unwrap(), 1.0, 1e-12, "tp at the end");
        let rate = p.timeseries("phase0", "theta_rate").unwrap();
        let x = p.timeseries("phase0", "x").unwrap();
        let w = p.timeseries("phase0", "w").unwrap();
        let w2 = p.timeseries("phase0", "w2").unwrap();
        assert!(!rate.is_empty() && w.len() == rate.len() && w2.len() == rate.len());
        for ((r, x), (w, w2)) in rate.iter().zip(&x).zip(w.iter().zip(&w2)) {
            close(*w, G * r, 1e-9 * r.abs().max(1.0), "w");
            close(*w2, 2.0 * w + x, 1e-9 * w.abs().max(1.0), "w2");
        }
    }
}
