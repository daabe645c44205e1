//! Control and time options: a (2, 2) matrix control, bounds per element that bind, the
//! continuity scalers as the optimizer sees them, and the time builder's scaling
//! (`initial_ref`, `initial_ref0`, `duration_ref`, `duration_ref0`). Expected values are
//! closed forms or the brachistochrone's known t_f = 1.8016 s.

use dymos::grid::{GridSpec, Transcription};
use dymos::{ControlOptions, Loc, Ode, OptimalControlProblem, Phase, StateOptions, TimeOptions};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{Nlp, NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase, problem_of};

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

fn solve(p: &mut OptimalControlProblem) {
    let settings = NlpSettings {
        tol: 1e-10,
        ..NlpSettings::default()
    };
    let r = p.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

fn build<O: dymos::OdeSystem + 'static>(ph: Phase<O>) -> OptimalControlProblem {
    let mut traj = dymos::Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("phase0", 0.0, 1.0).unwrap();
    p
}

/// `X' = U` for a (2, 2) matrix state and control, `Jdot = sum(U^2) / 2`.
#[derive(Clone)]
struct MatrixEnergy;

impl Ode for MatrixEnergy {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("U", 4);
        s.add_output("Jdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let u = &i["U"];
        let j = u[0] * u[0] + u[1] * u[1] + u[2] * u[2] + u[3] * u[3];
        o.set("Jdot", j * 0.5);
    }
}

/// From `X(0) = 0` to `X(1) = [[1, 2], [3, 4]]` with minimum `int |U|^2 / 2`: each entry
/// moves at constant speed, `U = X(1)` and `J = (1 + 4 + 9 + 16) / 2 = 15`; the timeseries
/// has the columns `U[0]`..`U[3]` (row-major).
#[test]
fn matrix_control() {
    let target = [1.0, 2.0, 3.0, 4.0];
    for t in BOTH {
        let mut ph = Phase::new("phase0", MatrixEnergy, GridSpec::new(t, 4, 3));
        ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
        ph.add_state(
            "X",
            StateOptions::new("U")
                .shape(&[2, 2])
                .fix_initial(true)
                .fix_final(true),
        );
        ph.add_state("J", StateOptions::new("Jdot").fix_initial(true));
        ph.add_control("U", ControlOptions::new().shape(&[2, 2]));
        ph.add_objective("J", Loc::Final, 1.0);
        let mut p = build(ph);
        p.set_linear_guess("phase0", "X", &[0.0; 4], &target)
            .unwrap();
        solve(&mut p);
        close(p.final_value("phase0", "J").unwrap(), 15.0, 1e-8, "J");
        let table = p.timeseries_table().unwrap();
        for (e, want) in target.iter().enumerate() {
            let col = &table
                .iter()
                .find(|(n, _)| n == &format!("phase0.U[{e}]"))
                .unwrap()
                .1;
            for u in col {
                close(*u, *want, 1e-7, &format!("{t:?} U[{e}]"));
            }
        }
        assert!(!table.iter().any(|(n, _)| n == "phase0.U[4]"));
    }
}

/// Two double integrators `x'' = u` in one vector, from and to rest in 1 s, reporting
/// `total = x0 + x1`.
#[derive(Clone)]
struct Reach;

impl Ode for Reach {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 2);
        s.add_output("total", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let x = &i["x"];
        o.set("total", x[0] + x[1]);
    }
}

/// Maximum `x0(1) + x1(1)` with `|u0| <= 1`, `|u1| <= 2`: each is bang-bang switching at
/// `t = 1/2` (Dymos' double integrator, x_f = a / 4 for `|u| <= a`), so the total is
/// `0.25 + 0.5 = 0.75` and each control sits on its own bound (1e-4, known-answers.md).
/// One bound of 1 for both would give 0.5.
#[test]
fn per_element_control_bounds_bind() {
    for t in BOTH {
        let mut ph = Phase::new("phase0", Reach, GridSpec::new(t, 20, 3));
        ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
        ph.add_state("x", StateOptions::new("v").size(2).fix_initial(true));
        ph.add_state(
            "v",
            StateOptions::new("u")
                .size(2)
                .fix_initial(true)
                .fix_final(true),
        );
        ph.add_control(
            "u",
            ControlOptions::new()
                .size(2)
                .bounds_per_element(&[-1.0, -2.0], &[1.0, 2.0])
                .continuity(false, false),
        );
        ph.add_objective("total", Loc::Final, -1.0);
        let mut p = build(ph);
        p.set_linear_guess("phase0", "u", &[1.0, 1.0], &[-1.0, -1.0])
            .unwrap();
        solve(&mut p);
        let total = p.final_value("phase0", "total").unwrap();
        close(total, 0.75, 1e-4, &format!("{t:?} total"));
        let x = p.final_values("phase0", "x").unwrap();
        close(x[0], 0.25, 1e-4, "x0(1)");
        close(x[1], 0.5, 1e-4, "x1(1)");
        let time = p.timeseries("phase0", "time").unwrap();
        let u = p.timeseries("phase0", "u").unwrap();
        for (k, &tk) in time.iter().enumerate() {
            let s = if tk < 0.45 {
                1.0
            } else if tk > 0.55 {
                -1.0
            } else {
                continue;
            };
            close(u[2 * k], s, 1e-6, &format!("u0({tk})"));
            close(u[2 * k + 1], 2.0 * s, 1e-6, &format!("u1({tk})"));
        }
    }
}

/// The continuity constraints the optimizer sees, at a control guess that jumps at the
/// segment boundaries: each kind is multiplied by its scaler, against the default
/// `1 / ref` (here `ref = 2`, so 0.5).
#[test]
fn continuity_scalers_scale_the_constraints() {
    let rows = |c: ControlOptions| {
        let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
        *ph.control_mut("theta").unwrap() = c
            .units("deg")
            .bounds(0.01, 179.9)
            .refs(0.0, 2.0)
            .rate2_continuity(true);
        let mut p = problem_of(ph, DerivMode::Auto).unwrap();
        let vals: Vec<f64> = (0..30)
            .map(|k| 90.0 + 40.0 * (1.3 * k as f64).sin())
            .collect();
        p.problem_mut()
            .set_val("phase0.controls:theta", &vals)
            .unwrap();
        let (_, gn) = p.problem().nlp_names().unwrap();
        let gn = gn.to_vec();
        let mut nlp = p.problem_mut().nlp().unwrap();
        let mut x0 = vec![0.0; nlp.n_vars()];
        nlp.initial_point(&mut x0);
        let mut g = vec![0.0; nlp.n_cons()];
        nlp.constraints(&x0, &mut g).unwrap();
        ["cont", "rate_cont", "rate2_cont"].map(|k| {
            let name = format!("phase0.{k}_theta.diff");
            gn.iter()
                .zip(&g)
                .filter(|((n, _), _)| n == &name)
                .map(|(_, v)| *v)
                .collect::<Vec<f64>>()
        })
    };
    let plain = rows(ControlOptions::new());
    let scaled = rows(
        ControlOptions::new()
            .continuity_scaler(3.0)
            .rate_continuity_scaler(7.0)
            .rate2_continuity_scaler(11.0),
    );
    for (k, s) in [3.0, 7.0, 11.0].iter().enumerate() {
        assert_eq!(plain[k].len(), 9, "{k}: one row per segment boundary");
        assert!(plain[k].iter().any(|v| v.abs() > 1e-3));
        for (a, b) in scaled[k].iter().zip(&plain[k]) {
            // The default multiplies by 1 / ref = 0.5.
            close(
                *a,
                s / 0.5 * b,
                1e-9 * b.abs().max(1.0),
                "scaled continuity",
            );
        }
    }
}

/// The time builder's scaling reaches the optimizer: with `initial_ref0 = -1`,
/// `initial_ref = 2`, the initial time's bounds `[-1, 1]` are `[0, 2/3]` and its guess 0 is
/// 1/3; with `duration_ref0 = 0.5`, `duration_ref = 2.5`, the duration's bounds `[0.5, 10]`
/// are `[0, 4.75]` and its guess 2 is 0.75. The brachistochrone does not depend on time,
/// so it starts as early as allowed: t0 = -1, duration 1.801603.
#[test]
fn time_builder_scaling() {
    let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(false)
            .initial_bounds(-1.0, 1.0)
            .initial_ref0(-1.0)
            .initial_ref(2.0)
            .duration(2.0)
            .duration_bounds(0.5, 10.0)
            .duration_ref0(0.5)
            .duration_ref(2.5),
    );
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    let (xn, _) = p.problem().nlp_names().unwrap();
    let xn = xn.to_vec();
    let at = |name: &str| xn.iter().position(|(n, _)| n == name).unwrap();
    let (i0, id) = (at("phase0.t_initial"), at("phase0.t_duration"));
    let nlp = p.problem_mut().nlp().unwrap();
    let n = nlp.n_vars();
    let (mut lo, mut hi, mut x0) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    nlp.var_bounds(&mut lo, &mut hi);
    nlp.initial_point(&mut x0);
    drop(nlp);
    close(lo[i0], 0.0, 1e-15, "t_initial lower");
    close(hi[i0], 2.0 / 3.0, 1e-15, "t_initial upper");
    close(x0[i0], 1.0 / 3.0, 1e-15, "t_initial guess");
    close(lo[id], 0.0, 1e-15, "t_duration lower");
    close(hi[id], 4.75, 1e-15, "t_duration upper");
    close(x0[id], 0.75, 1e-15, "t_duration guess");
    solve(&mut p);
    let time = p.timeseries("phase0", "time").unwrap();
    // On its lower bound up to the interior-point solver's distance to it.
    close(time[0], -1.0, 1e-7, "t0");
    close(time[time.len() - 1] - time[0], 1.801603, 2e-6, "duration");
}

/// A control's `scaler`/`adder` reach the optimizer: theta in deg with bounds [0.01, 179.9],
/// `adder = -90`, `scaler = 1/90` is seen as `(theta - 90) / 90`, so its bounds are
/// `[-0.99989, 0.99889]` and a guess of 45 deg is -0.5; the value-continuity rows are
/// multiplied by the scaler (1/90) instead of `1 / ref`; the answer is t_f = 1.801603.
/// Both `scaler` and `ref` at once, or a zero scaler, are refused naming the option.
#[test]
fn control_scaler_and_adder() {
    let with = |c: ControlOptions| {
        let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
        *ph.control_mut("theta").unwrap() = c.units("deg").bounds(0.01, 179.9);
        problem_of(ph, DerivMode::Auto)
    };
    let mut p = with(ControlOptions::new().scaler(1.0 / 90.0).adder(-90.0)).unwrap();
    p.problem_mut()
        .set_val("phase0.controls:theta", &[45.0; 30])
        .unwrap();
    let (xn, gn) = p.problem().nlp_names().unwrap();
    let (xn, gn) = (xn.to_vec(), gn.to_vec());
    let k = xn
        .iter()
        .position(|(n, _)| n == "phase0.controls:theta")
        .unwrap();
    let nlp = p.problem_mut().nlp().unwrap();
    let n = nlp.n_vars();
    let (mut lo, mut hi, mut x0) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    nlp.var_bounds(&mut lo, &mut hi);
    nlp.initial_point(&mut x0);
    drop(nlp);
    close(lo[k], (0.01 - 90.0) / 90.0, 1e-14, "theta lower");
    close(hi[k], (179.9 - 90.0) / 90.0, 1e-14, "theta upper");
    close(x0[k], -0.5, 1e-14, "theta guess");
    // A continuity row at a jump of 9 deg between two segments' values is 9 / 90.
    let mut vals: Vec<f64> = vec![45.0; 30];
    vals[3..].iter_mut().for_each(|v| *v = 54.0);
    p.problem_mut()
        .set_val("phase0.controls:theta", &vals)
        .unwrap();
    let mut nlp = p.problem_mut().nlp().unwrap();
    nlp.initial_point(&mut x0);
    let mut g = vec![0.0; nlp.n_cons()];
    nlp.constraints(&x0, &mut g).unwrap();
    drop(nlp);
    let cont: Vec<f64> = gn
        .iter()
        .zip(&g)
        .filter(|((n, _), _)| n == "phase0.cont_theta.diff")
        .map(|(_, v)| v.abs())
        .collect();
    let largest = cont.iter().cloned().fold(0.0, f64::max);
    close(largest, 9.0 / 90.0, 1e-12, "value continuity at the jump");
    p.set_time("phase0", 0.0, 2.0).unwrap();
    p.set_linear_guess("phase0", "theta", &[5.0], &[100.5])
        .unwrap();
    solve(&mut p);
    let t = p.final_value("phase0", "time").unwrap();
    close(t, 1.801603, 2e-6, "t_f");
    for (c, option) in [
        (
            ControlOptions::new().scaler(0.5).ref_(2.0),
            "'scaler'/'adder' and 'ref'/'ref0'",
        ),
        (ControlOptions::new().scaler(0.0), "'scaler' is 0"),
        (ControlOptions::new().adder(f64::NAN), "adder"),
    ] {
        let msg = with(c).err().expect("refused").to_string();
        for word in ["phase0", "theta", option] {
            assert!(msg.contains(word), "'{word}' not in: {msg}");
        }
    }
}
