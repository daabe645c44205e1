//! Phase options beyond the brachistochrone's defaults: guesses from (time, value) points,
//! matrix-shaped states, time as a rate source, control second rates and their continuity,
//! fixed and non-optimized controls, rate sources from states and controls under
//! Gauss-Lobatto, and a problem with nothing to optimize. Expected values are closed forms.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, Loc, Ode, OptimalControlProblem, Phase, StateOptions, TimeOptions,
    Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase, problem, problem_of};
use dymos_problems::{RunOptions, by_name};

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

fn solve(p: &mut OptimalControlProblem) -> dymos_model::DriverResult {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    r
}

fn piecewise_linear(ts: &[f64], vs: &[f64], t: f64) -> f64 {
    // Independent of the library's: search every interval, extrapolate from the end ones.
    let k = (1..ts.len()).find(|&k| t <= ts[k]).unwrap_or(ts.len() - 1);
    vs[k - 1] + (vs[k] - vs[k - 1]) * (t - ts[k - 1]) / (ts[k] - ts[k - 1])
}

#[test]
fn guesses_from_time_value_points() {
    for t in BOTH {
        let mut p = problem(GridSpec::new(t, 5, 3), DerivMode::Auto).unwrap();
        p.set_time("phase0", 0.0, 2.0).unwrap();
        let (ts, xs) = ([0.5, 1.0, 1.5], [1.0, 4.0, 9.0]);
        p.set_guess("phase0", "x", &ts, &xs).unwrap();
        let (tt, ths) = ([0.0, 2.0], [10.0, 90.0]);
        p.set_guess("phase0", "theta", &tt, &ths).unwrap();
        p.problem_mut().run_model().unwrap();
        let time = p.timeseries("phase0", "time").unwrap();
        let x = p.timeseries("phase0", "x").unwrap();
        let th = p.timeseries("phase0", "theta").unwrap();
        let (n_x, mut exact) = (x.len(), 0);
        for (k, &tk) in time.iter().enumerate() {
            // Gauss-Lobatto states at collocation nodes are interpolated, not guessed.
            let e = piecewise_linear(&ts, &xs, tk);
            if (x[k] - e).abs() < 1e-12 {
                exact += 1;
            }
            assert!(
                (th[k] - piecewise_linear(&tt, &ths, tk)).abs() < 1e-9,
                "{t:?}"
            );
        }
        assert_eq!(n_x, time.len());
        // Every Radau node and every Gauss-Lobatto discretization node (two per segment)
        // holds the guess.
        let want = if t == Transcription::Radau { n_x } else { 10 };
        assert!(exact >= want, "{t:?}: {exact} of {n_x}");
        // Bad guesses say what is wrong.
        let e = p
            .set_guess("phase0", "x", &[1.0, 0.5], &[0.0, 1.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("increasing") && e.contains("'x'"), "{e}");
        let e = p
            .set_guess("phase0", "x", &[0.0, 1.0], &[0.0])
            .unwrap_err()
            .to_string();
        assert!(e.contains("per time point"), "{e}");
        let e = p
            .set_guess("phase0", "nope", &[0.0], &[0.0])
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("'nope'") && e.contains("not a state or control"),
            "{e}"
        );
    }
}

/// `X' = A X` with `A = [[0, 1], [-1, 0]]` and `X(0) = I`: `X(t) = [[cos t, sin t],
/// [-sin t, cos t]]`; also `s' = time`, so `s(t) = t^2 / 2`.
#[derive(Clone)]
struct Rotation;

impl Ode for Rotation {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("X", 4);
        s.add_output("Xdot", 4);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let x = &i["X"];
        let (a, b, c, d) = (x[0], x[1], x[2], x[3]);
        let out = &mut o["Xdot"];
        // A X row-major: [[c, d], [-a, -b]].
        out[0] = c;
        out[1] = d;
        out[2] = -a;
        out[3] = -b;
    }
}

#[test]
fn matrix_state_and_time_rate_source() {
    for t in BOTH {
        let mut ph = Phase::new("phase0", Rotation, GridSpec::new(t, 10, 3));
        ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
        ph.add_state(
            "X",
            StateOptions::new("Xdot").shape(&[2, 2]).fix_initial(true),
        );
        ph.add_state("s", StateOptions::new("time").fix_initial(true));
        ph.add_objective("s", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        p.set_linear_guess("phase0", "X", &[1.0, 0.0, 0.0, 1.0], &[1.0, 0.0, 0.0, 1.0])
            .unwrap();
        p.set_linear_guess("phase0", "s", &[0.0], &[0.0]).unwrap();
        solve(&mut p);
        let xf = p.final_values("phase0", "X").unwrap();
        let (c, s) = (1f64.cos(), 1f64.sin());
        for (got, want) in xf.iter().zip([c, s, -s, c]) {
            assert!((got - want).abs() < 1e-6, "{t:?}: {xf:?}");
        }
        let sf = p.final_value("phase0", "s").unwrap();
        assert!((sf - 0.5).abs() < 1e-9, "{t:?}: s_f = {sf}");
        let table = p.timeseries_table().unwrap();
        assert!(table.iter().any(|(n, _)| n == "phase0.X[3]"));
    }
}

/// `xdot = u`: a phase whose control rates can be checked on a polynomial.
#[derive(Clone)]
struct Integrator;

impl Ode for Integrator {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", 1);
        s.add_output("xdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o.set("xdot", i.scalar("u"));
    }
}

#[test]
fn control_rates_of_a_quadratic() {
    for t in BOTH {
        let mut ph = Phase::new("phase0", Integrator, GridSpec::new(t, 4, 3));
        ph.set_time_options(
            TimeOptions::new()
                .fix_duration(true)
                .initial(0.5)
                .duration(2.0),
        );
        ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
        ph.add_control("u", ControlOptions::new().rate2_continuity(true));
        ph.add_objective("x", Loc::Final, 1.0);
        let mut traj = Trajectory::new();
        traj.add_phase(ph);
        let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
        p.set_time("phase0", 0.5, 2.0).unwrap();
        p.problem_mut().run_model().unwrap();
        let time = p.timeseries("phase0", "time").unwrap();
        // u = 3 t^2 - t at every node (the control nodes are among them).
        let u: Vec<f64> = time.iter().map(|t| 3.0 * t * t - t).collect();
        p.set_guess("phase0", "u", &time_dedup(&time), &values_dedup(&time, &u))
            .unwrap();
        p.problem_mut().run_model().unwrap();
        let r1 = p.timeseries("phase0", "u_rate").unwrap();
        let r2 = p.timeseries("phase0", "u_rate2").unwrap();
        for (k, &tk) in time.iter().enumerate() {
            assert!(
                (r1[k] - (6.0 * tk - 1.0)).abs() < 1e-9,
                "{t:?} rate at {tk}"
            );
            assert!((r2[k] - 6.0).abs() < 1e-8, "{t:?} rate2 at {tk}: {}", r2[k]);
        }
        // Exact partials and second derivatives of the second-rate component.
        let m = p.problem_mut();
        let pc = m.check_partials(1e-6).unwrap();
        assert!(pc.worst_rel() < 1e-5, "{t:?}: {:?}", pc.mismatches(1e-5));
        let (_, n_g) = m.nlp_size().unwrap();
        let lambda: Vec<f64> = (0..n_g).map(|k| 0.3 + 0.1 * k as f64).collect();
        let hc = m.check_hessian(1.0, &lambda, 1e-6).unwrap();
        assert!(hc.max_rel_err < 1e-5, "{t:?}: {}", hc.max_rel_err);
        assert!(
            p.timeseries_table()
                .unwrap()
                .iter()
                .any(|(n, _)| n == "phase0.u_rate2")
        );
    }
}

fn time_dedup(t: &[f64]) -> Vec<f64> {
    let mut v: Vec<f64> = Vec::new();
    for &x in t {
        if v.last().is_none_or(|&l| x > l) {
            v.push(x);
        }
    }
    v
}

fn values_dedup(t: &[f64], u: &[f64]) -> Vec<f64> {
    let mut out: Vec<f64> = Vec::new();
    let mut last: Option<f64> = None;
    for (&x, &y) in t.iter().zip(u) {
        if last.is_none_or(|l| x > l) {
            out.push(y);
            last = Some(x);
        }
    }
    out
}

#[test]
fn brachistochrone_with_second_rate_continuity() {
    for t in BOTH {
        let mut ph = phase(GridSpec::new(t, 10, 3));
        ph.control_mut("theta").unwrap().rate2_continuity = true;
        let mut p = problem_of(ph, DerivMode::Auto).unwrap();
        solve(&mut p);
        let t_f = p.final_value("phase0", "time").unwrap();
        assert!((t_f - 1.8016).abs() < 1e-3, "{t:?}: {t_f}");
    }
}

#[test]
fn fixed_and_non_optimized_controls() {
    let base = problem(GridSpec::new(Transcription::Radau, 10, 3), DerivMode::Auto)
        .unwrap()
        .problem()
        .nlp_size()
        .unwrap()
        .0;
    assert_eq!(base, 119);
    let with = |f: &dyn Fn(ControlOptions) -> ControlOptions, t: Transcription| {
        let mut ph = phase(GridSpec::new(t, 10, 3));
        let c = ph.control_mut("theta").unwrap();
        *c = f(c.clone());
        problem_of(ph, DerivMode::Auto)
    };
    let fixed = with(&|c| c.fix_initial(true), Transcription::Radau).unwrap();
    assert_eq!(fixed.problem().nlp_size().unwrap().0, base - 1);
    // Gauss-Lobatto has a control value at the last node; Radau does not.
    let gl = with(
        &|c| c.fix_initial(true).fix_final(true),
        Transcription::GaussLobatto,
    )
    .unwrap();
    let gl_base = problem(
        GridSpec::new(Transcription::GaussLobatto, 10, 3),
        DerivMode::Auto,
    )
    .unwrap()
    .problem()
    .nlp_size()
    .unwrap()
    .0;
    assert_eq!(gl.problem().nlp_size().unwrap().0, gl_base - 2);
    let e = with(&|c| c.fix_final(true), Transcription::Radau)
        .err()
        .unwrap()
        .to_string();
    assert!(
        e.contains("'theta'") && e.contains("boundary constraint"),
        "{e}"
    );
    // A control held at the chord's angle makes a straight wire: t_f is the time to slide
    // the chord from (0, 10) to (10, 5) from rest, sqrt(2 L / (g cos(theta))). With theta
    // held, x_f = 10 alone fixes t_f (fixing y_f too would overdetermine the problem).
    let theta = 10f64.atan2(5.0);
    let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
    *ph.control_mut("theta").unwrap() = ControlOptions::new().units("deg").opt(false);
    ph.state_mut("y").unwrap().fix_final = false;
    let mut held = problem_of(ph, DerivMode::Auto).unwrap();
    // Radau's 30 control values (3 LGR nodes x 10 segments) leave the design; y_f joins.
    assert_eq!(held.problem().nlp_size().unwrap().0, base - 30 + 1);
    let deg = theta.to_degrees();
    held.set_linear_guess("phase0", "theta", &[deg], &[deg])
        .unwrap();
    solve(&mut held);
    let th = held.timeseries("phase0", "theta").unwrap();
    assert!(th.iter().all(|v| (v - deg).abs() < 1e-9), "{th:?}");
    let chord = 125f64.sqrt();
    let want = (2.0 * chord / (9.80665 * theta.cos())).sqrt();
    let t_f = held.final_value("phase0", "time").unwrap();
    assert!(
        (t_f - want).abs() < 1e-4,
        "t_f = {t_f}, straight wire {want}"
    );
    let y_f = held.final_value("phase0", "y").unwrap();
    assert!((y_f - 5.0).abs() < 1e-6, "y_f = {y_f}");
    // Fixing y_f as well leaves fewer unknowns than equations: an error, not a failed solve.
    let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
    *ph.control_mut("theta").unwrap() = ControlOptions::new().units("deg").opt(false);
    let e = problem_of(ph, DerivMode::Auto).err().unwrap().to_string();
    assert!(e.contains("degrees of freedom") && e.contains("89"), "{e}");
}

#[test]
fn nothing_to_optimize_is_an_error() {
    let mut ph = Phase::new("p", Integrator, GridSpec::new(Transcription::Radau, 3, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true));
    ph.add_state(
        "x",
        StateOptions::new("xdot").fix_initial(true).fix_final(true),
    );
    ph.add_control("u", ControlOptions::new().opt(false));
    ph.add_objective("x", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let e = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("'p'") && e.contains("degrees of freedom"), "{e}");
}

#[test]
fn path_constraint_lower_above_upper() {
    let mut ph = phase(GridSpec::new(Transcription::Radau, 3, 3));
    ph.add_path_constraint("theta", Bound::between(2.0, 1.0));
    let e = problem_of(ph, DerivMode::Auto).err().unwrap().to_string();
    assert!(e.contains("'theta'") && e.contains("swap"), "{e}");
}

#[test]
fn double_integrator_gauss_lobatto_rates_from_state_and_control() {
    let mut o = RunOptions::default();
    o.extra
        .insert("transcription".into(), "gauss-lobatto".into());
    let s = by_name("double-integrator").unwrap().run(&o).unwrap();
    assert_eq!(s.status, Status::Optimal);
    let x_f = s.values.iter().find(|(n, _)| n == "x_f").unwrap().1;
    assert!((x_f - 0.25).abs() < 1e-4, "x_f = {x_f}");
}

#[test]
fn timeseries_units_follow_the_declarations() {
    let p = problem(GridSpec::new(Transcription::Radau, 3, 3), DerivMode::Auto).unwrap();
    let u = |n: &str| p.timeseries_units("phase0", n).unwrap();
    assert_eq!(u("time").as_deref(), Some("s"));
    assert_eq!(u("x").as_deref(), Some("m"));
    assert_eq!(u("theta").as_deref(), Some("deg"));
    assert_eq!(u("theta_rate").as_deref(), Some("deg/s"));
    assert_eq!(u("vdot").as_deref(), Some("m/s**2"));
    let table = p.timeseries_table_units().unwrap();
    assert!(
        table
            .iter()
            .any(|(l, u)| l == "phase0.v" && u.as_deref() == Some("m/s"))
    );
    assert!(p.timeseries_units("nope", "x").is_err());
}
