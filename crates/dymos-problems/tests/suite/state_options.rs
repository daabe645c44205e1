//! State options: bounds at the ends only (`initial_bounds`, `final_bounds`), bounds per
//! element that bind at different nodes, fixed ends per element, `scaler`/`adder` scaling
//! and `defect_scaler`. Expected values are closed forms (minimum-energy double
//! integrators, Bryson and Denham's state-constrained problem) or the brachistochrone's
//! known t_f = 1.8016 s.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    ControlOptions, Loc, Ode, OptimalControlProblem, Phase, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{Nlp, NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::{phase, problem_of};

const BOTH: [Transcription; 2] = [Transcription::Radau, Transcription::GaussLobatto];

/// `n` decoupled double integrators: `Jdot = sum(u^2) / 2`.
#[derive(Clone)]
struct Energy(usize);

impl Ode for Energy {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("u", self.0);
        s.add_output("Jdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let u = &i["u"];
        let mut j = u[0] * u[0];
        for &uk in u.iter().take(self.0).skip(1) {
            j += uk * uk;
        }
        o.set("Jdot", j * 0.5);
    }
}

fn solve(p: &mut OptimalControlProblem) {
    let settings = NlpSettings {
        tol: 1e-10,
        ..NlpSettings::default()
    };
    let r = p.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
}

/// A double integrator of `n` entries over `t in [0, 1]`, `J = int |u|^2 / 2`.
fn energy_phase(t: Transcription, segments: usize, n: usize) -> Phase<Energy> {
    let mut ph = Phase::new("phase0", Energy(n), GridSpec::new(t, segments, 3));
    ph.set_time_options(TimeOptions::new().fix_duration(true).duration(1.0));
    ph.add_state("J", StateOptions::new("Jdot").fix_initial(true));
    ph.add_objective("J", Loc::Final, 1.0);
    ph
}

fn build(ph: Phase<Energy>) -> OptimalControlProblem {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("phase0", 0.0, 1.0).unwrap();
    p
}

fn close(a: f64, b: f64, tol: f64, what: &str) {
    assert!((a - b).abs() <= tol, "{what}: {a} vs {b}");
}

/// The NLP's bounds of the entry `(name, index)`, as the optimizer sees them (scaled).
fn nlp_bounds(p: &mut OptimalControlProblem, name: &str, index: usize) -> Option<(f64, f64)> {
    let (xn, _) = p.problem().nlp_names().unwrap();
    let j = xn.iter().position(|(n, k)| n == name && *k == index)?;
    let nlp = p.problem_mut().nlp().unwrap();
    let (mut lo, mut hi) = (vec![0.0; nlp.n_vars()], vec![0.0; nlp.n_vars()]);
    nlp.var_bounds(&mut lo, &mut hi);
    Some((lo[j], hi[j]))
}

/// Rest to rest over a distance `d` in 1 s with minimum `int u^2 / 2`: `u = d (6 - 12 t)`,
/// `J = 6 d^2`. With `x(0)` free in `[0.2, 0.5]` and `x(1) = 1` the optimum moves least:
/// `x(0) = 0.5` (the upper initial bound), `J = 1.5`. With `x(0) = 0` and `x(1)` in
/// `[1, 2]`: `x(1) = 1` (the lower final bound), `J = 6`. Plain bounds `[0.2, 0.5]` would
/// make `x(1) = 1` infeasible, and no bounds would give `J = 0`.
#[test]
fn initial_and_final_bounds_bind() {
    for t in BOTH {
        for initial in [true, false] {
            let mut ph = energy_phase(t, 4, 1);
            let x = if initial {
                StateOptions::new("v")
                    .initial_bounds(0.2, 0.5)
                    .fix_final(true)
            } else {
                StateOptions::new("v")
                    .fix_initial(true)
                    .final_bounds(1.0, 2.0)
            };
            ph.add_state("x", x);
            ph.add_state(
                "v",
                StateOptions::new("u").fix_initial(true).fix_final(true),
            );
            ph.add_control("u", ControlOptions::new());
            let mut p = build(ph);
            p.set_linear_guess("phase0", "x", &[0.0], &[1.0]).unwrap();
            // The last state design value (the final node's).
            let (xn, _) = p.problem().nlp_names().unwrap();
            let last = xn
                .iter()
                .filter(|(n, _)| n == "phase0.states:x")
                .map(|(_, k)| *k)
                .max()
                .unwrap();
            // The end bounds reach the NLP at the end's entry only.
            if initial {
                assert_eq!(nlp_bounds(&mut p, "phase0.states:x", 0), Some((0.2, 0.5)));
                let mid = nlp_bounds(&mut p, "phase0.states:x", 1).unwrap();
                assert_eq!(mid, (f64::NEG_INFINITY, f64::INFINITY));
            } else {
                let end = nlp_bounds(&mut p, "phase0.states:x", last);
                assert_eq!(end, Some((1.0, 2.0)), "{t:?}");
            }
            solve(&mut p);
            let xs = p.timeseries("phase0", "x").unwrap();
            let j = p.final_value("phase0", "J").unwrap();
            let (x0, xf) = (xs[0], xs[xs.len() - 1]);
            // The active bound holds up to the interior-point solver's distance to it
            // (about 1e-8), which moves J by 12 d times that.
            if initial {
                close(x0, 0.5, 1e-7, "x(0)");
                close(xf, 1.0, 1e-12, "x(1)");
                close(j, 1.5, 1e-6, "J");
            } else {
                close(x0, 0.0, 1e-12, "x(0)");
                close(xf, 1.0, 1e-7, "x(1)");
                close(j, 6.0, 1e-6, "J");
            }
        }
    }
}

/// Bryson and Denham's problem (Bryson & Ho 1975, sec. 3.11), twice in one vector state:
/// `x'' = u`, `x(0) = x(1) = 0`, `v(0) = -v(1) = 1`, minimum `int u^2 / 2`.
/// Element 0 with `x <= 1/9` (<= 1/6) rides the bound on `[3l, 1 - 3l] = [1/3, 2/3]`,
/// `J_0 = 4 / (9 l) = 4`. Element 1 is mirrored (`v(0) = -1`, `x >= -0.2`): with
/// `1/6 <= l <= 1/4` the bound touches only at `t = 1/2`, where the cubic `x = t + a t^2 +
/// b t^3` with `b = 4 - 16 l`, `a = 12 l - 4` gives `J_1 = 2 a^2 + 3 a b + 1.5 b^2 = 2.24`.
#[test]
fn per_element_bounds_bind_at_different_nodes() {
    for t in BOTH {
        let mut ph = energy_phase(t, 24, 2);
        let inf = f64::INFINITY;
        ph.add_state(
            "x",
            StateOptions::new("v")
                .size(2)
                .fix_initial(true)
                .fix_final(true)
                .bounds_per_element(&[-inf, -0.2], &[1.0 / 9.0, inf]),
        );
        ph.add_state(
            "v",
            StateOptions::new("u")
                .size(2)
                .fix_initial(true)
                .fix_final(true),
        );
        // The optimal u is continuous but its rate jumps where the bounds start to bind.
        ph.add_control("u", ControlOptions::new().size(2).continuity(true, false));
        let mut p = build(ph);
        p.set_linear_guess("phase0", "x", &[0.0, 0.0], &[0.0, 0.0])
            .unwrap();
        p.set_linear_guess("phase0", "v", &[1.0, -1.0], &[-1.0, 1.0])
            .unwrap();
        solve(&mut p);
        let j = p.final_value("phase0", "J").unwrap();
        // Bounds hold at the nodes only, so the discrete optimum sits slightly below.
        close(j, 4.0 + 2.24, 2e-3, &format!("{t:?} J"));
        let time = p.timeseries("phase0", "time").unwrap();
        let x = p.timeseries("phase0", "x").unwrap();
        let at = |tk: f64| time.iter().position(|&s| (s - tk).abs() < 1e-9).unwrap();
        // t = 0.375: element 0 on its bound, element 1 (closed form -0.1922) off its bound.
        let k = at(0.375);
        // On a bound up to the interior-point solver's distance to it.
        close(x[2 * k], 1.0 / 9.0, 1e-6, "x0(0.375)");
        let want = -(0.375 - 1.6 * 0.375f64.powi(2) + 0.8 * 0.375f64.powi(3));
        close(x[2 * k + 1], want, 2e-3, "x1(0.375)");
        assert!(x[2 * k + 1] > -0.2 + 1e-3);
        // t = 0.5: both on their bounds; t = 0.25: neither (x0 = l (1 - (1 - t/3l)^3)).
        let k = at(0.5);
        close(x[2 * k], 1.0 / 9.0, 1e-6, "x0(0.5)");
        close(x[2 * k + 1], -0.2, 1e-6, "x1(0.5)");
        let k = at(0.25);
        let want0 = (1.0 - (1.0 - 0.75f64).powi(3)) / 9.0;
        close(x[2 * k], want0, 2e-3, "x0(0.25)");
        assert!(x[2 * k] < 1.0 / 9.0 - 1e-4);
    }
}

/// Rest to rest, `x(1) = [1, 1]`: fixing only element 0 at `x(0) = 0` leaves element 1
/// free to start at 1 and not move, so `J = 6 * 1^2 + 0 = 6` and `x(0) = [0, 1]`; fixing
/// only element 1 at the end (start fixed at `[0, 0]`) gives `x(1) = [0, 1]`, `J = 6`.
/// Fixing both elements would give 12, fixing neither 0.
#[test]
fn fixed_ends_per_element() {
    for t in BOTH {
        for initial in [true, false] {
            let mut ph = energy_phase(t, 4, 2);
            let x = StateOptions::new("v").size(2);
            let x = if initial {
                x.fix_initial_elements(&[true, false]).fix_final(true)
            } else {
                x.fix_initial(true).fix_final_elements(&[false, true])
            };
            ph.add_state("x", x);
            ph.add_state(
                "v",
                StateOptions::new("u")
                    .size(2)
                    .fix_initial(true)
                    .fix_final(true),
            );
            ph.add_control("u", ControlOptions::new().size(2));
            let mut p = build(ph);
            p.set_linear_guess("phase0", "x", &[0.0, 0.0], &[1.0, 1.0])
                .unwrap();
            p.set_linear_guess("phase0", "v", &[0.0, 0.0], &[0.0, 0.0])
                .unwrap();
            // Element 0 at the start is not a design variable, element 1 is.
            if initial {
                assert!(nlp_bounds(&mut p, "phase0.states:x", 0).is_none());
                assert!(nlp_bounds(&mut p, "phase0.states:x", 1).is_some());
            }
            solve(&mut p);
            let x = p.timeseries("phase0", "x").unwrap();
            let n = x.len();
            let j = p.final_value("phase0", "J").unwrap();
            close(j, 6.0, 1e-7, "J");
            if initial {
                close(x[0], 0.0, 1e-12, "x0(0)");
                close(x[1], 1.0, 1e-7, "x1(0)");
            } else {
                close(x[n - 2], 0.0, 1e-7, "x0(1)");
                close(x[n - 1], 1.0, 1e-12, "x1(1)");
            }
        }
    }
}

/// `scaler`/`adder` equal to `ref0 = 1`, `ref = 11` (`scaler = 1/10`, `adder = -1`) give
/// the same NLP and t_f; the optimizer sees `v in [0, 20]` as `[-0.1, 1.9]`.
#[test]
fn scaler_and_adder_match_refs() {
    let with = |scaled: bool| {
        let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
        let v = StateOptions::new("vdot")
            .units("m/s")
            .fix_initial(true)
            .bounds(0.0, 20.0);
        let v = if scaled {
            v.scaler(0.1).adder(-1.0)
        } else {
            v.refs(1.0, 11.0)
        };
        *ph.state_mut("v").unwrap() = v;
        problem_of(ph, DerivMode::Auto).unwrap()
    };
    let (mut a, mut b) = (with(true), with(false));
    for p in [&mut a, &mut b] {
        let (lo, hi) = nlp_bounds(p, "phase0.states:v", 1).unwrap();
        close(lo, -0.1, 1e-15, "scaled lower");
        close(hi, 1.9, 1e-15, "scaled upper");
        solve(p);
        let tf = p.final_value("phase0", "time").unwrap();
        close(tf, 1.801603, 2e-6, "t_f");
    }
}

/// The scaled defects the optimizer sees at the first point: `defect_scaler` multiplies
/// them, `defect_ref` divides them, and a state `scaler` scales them when neither is given
/// (Dymos' rule). The solve still reaches t_f = 1.8016.
#[test]
fn defect_scaler_scales_the_defects() {
    let defects = |f: &dyn Fn(StateOptions) -> StateOptions| {
        let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
        let v = f(StateOptions::new("vdot").units("m/s").fix_initial(true));
        *ph.state_mut("v").unwrap() = v;
        let mut p = problem_of(ph, DerivMode::Auto).unwrap();
        let (_, gn) = p.problem().nlp_names().unwrap();
        let rows: Vec<usize> = (0..gn.len())
            .filter(|&i| gn[i].0 == "phase0.collocation_v.defect")
            .collect();
        let mut nlp = p.problem_mut().nlp().unwrap();
        let mut x0 = vec![0.0; nlp.n_vars()];
        nlp.initial_point(&mut x0);
        let mut g = vec![0.0; nlp.n_cons()];
        nlp.constraints(&x0, &mut g).unwrap();
        drop(nlp);
        (rows.iter().map(|&i| g[i]).collect::<Vec<f64>>(), p)
    };
    let (plain, _) = defects(&|o| o);
    assert!(plain.iter().any(|g| g.abs() > 1e-3));
    let ratio = |d: &[f64], want: f64| {
        for (a, b) in d.iter().zip(&plain) {
            close(*a, want * b, 1e-12 * b.abs().max(1.0), "scaled defect");
        }
    };
    let (d, mut p) = defects(&|o| o.defect_scaler(5.0));
    ratio(&d, 5.0);
    solve(&mut p);
    close(
        p.final_value("phase0", "time").unwrap(),
        1.801603,
        2e-6,
        "t_f",
    );
    ratio(&defects(&|o| o.defect_ref(4.0)).0, 0.25);
    ratio(&defects(&|o| o.scaler(0.1)).0, 0.1);
    ratio(&defects(&|o| o.scaler(0.1).defect_scaler(2.0)).0, 2.0);
}
