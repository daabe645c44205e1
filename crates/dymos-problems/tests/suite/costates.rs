//! Costate estimates from the defect multipliers, against the closed form of a
//! linear-quadratic problem: x' = u, minimize J = integral of (x^2 + u^2)/2 over [0, 1],
//! x(0) = 1. Pontryagin: H = (x^2 + u^2)/2 + lambda u, so u = -lambda and lambda' = -x.
//! - x(1) free: lambda(1) = 0, x = cosh(1 - t)/cosh(1), lambda = sinh(1 - t)/cosh(1).
//! - x(1) = 0: x = sinh(1 - t)/sinh(1), lambda = cosh(1 - t)/sinh(1).
//!
//! The cost is an integral state J (J' = (x^2 + u^2)/2, minimize J(1)), whose costate is 1.

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    ControlOptions, Loc, Ode, OptimalControlProblem, Phase, StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
use dymos_nlp::{NlpSettings, Status, default_solver};

#[derive(Clone)]
struct Lq;

impl Ode for Lq {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("x", 1);
        s.add_input("u", 1);
        s.add_output("xdot", 1);
        s.add_output("Jdot", 1);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (x, u) = (i.scalar("x"), i.scalar("u"));
        o.set("xdot", u);
        o.set("Jdot", (x * x + u * u) * 0.5);
    }
}

/// Solve the problem on `grid` (x(1) = 0 when `pinned`) with the objective scaled by
/// `obj_scaler` and x's defects by `x_defect_ref`, and return (time, lambda_x, lambda_J).
fn solve(
    grid: GridSpec,
    pinned: bool,
    obj_scaler: f64,
    x_defect_ref: f64,
) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
    let mut ph = Phase::new("p", Lq, grid);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(1.0),
    );
    ph.add_state(
        "x",
        StateOptions::new("xdot")
            .fix_initial(true)
            .fix_final(pinned)
            .defect_ref(x_defect_ref),
    );
    ph.add_state("J", StateOptions::new("Jdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new().continuity(true, false));
    ph.add_objective("J", Loc::Final, obj_scaler);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    p.set_time("p", 0.0, 1.0).unwrap();
    p.set_linear_guess("p", "x", &[1.0], &[if pinned { 0.0 } else { 0.5 }])
        .unwrap();
    let settings = NlpSettings {
        tol: 1e-10,
        ..NlpSettings::default()
    };
    let r = p.run_driver(&*default_solver(), &settings).unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    let t = p.timeseries("p", "time").unwrap();
    let lam = p.costates("p").unwrap();
    let get = |s: &str| lam.iter().find(|c| c.0 == s).unwrap().1.clone();
    (t, get("x"), get("J"))
}

fn check(label: &str, t: &[f64], lx: &[f64], lj: &[f64], exact: impl Fn(f64) -> f64, tol: f64) {
    let mut worst = 0.0f64;
    for (k, &tk) in t.iter().enumerate() {
        if std::env::var("DBG").is_ok() {
            println!("{k} {tk:.4} {:.3e}", lx[k] - exact(tk));
        }
        worst = worst.max((lx[k] - exact(tk)).abs());
        assert!(
            (lj[k] - 1.0).abs() < tol,
            "{label}: lambda_J = {} at t = {tk}",
            lj[k]
        );
    }
    println!(
        "{label}: largest costate error {worst:.2e} over {} nodes",
        t.len()
    );
    assert!(worst < tol, "{label}: largest costate error {worst:.3e}");
}

/// On each grid of transcription `tr` (`label` in the messages), the free-end and the
/// pinned-end problems' costates match their closed forms within 1e-4.
fn check_both_ends(tr: Transcription, label: &str, grids: &[(usize, usize)]) {
    let (c1, s1) = (1f64.cosh(), 1f64.sinh());
    for &(segs, order) in grids {
        let (t, lx, lj) = solve(GridSpec::new(tr, segs, order), false, 1.0, 1.0);
        check(
            &format!("{label} {segs}x{order} free end"),
            &t,
            &lx,
            &lj,
            |t| (1.0 - t).sinh() / c1,
            1e-4,
        );
        let (t, lx, lj) = solve(GridSpec::new(tr, segs, order), true, 1.0, 1.0);
        check(
            &format!("{label} {segs}x{order} pinned end"),
            &t,
            &lx,
            &lj,
            |t| (1.0 - t).cosh() / s1,
            1e-4,
        );
    }
}

#[test]
fn radau_costates_match_the_closed_form() {
    check_both_ends(Transcription::Radau, "Radau", &[(10, 3), (4, 5)]);
}

#[test]
fn gauss_lobatto_costates_match_the_closed_form() {
    check_both_ends(Transcription::GaussLobatto, "GL", &[(30, 3), (6, 5)]);
}

#[test]
fn costates_do_not_depend_on_scaling() {
    for tr in [Transcription::Radau, Transcription::GaussLobatto] {
        let g = GridSpec::new(tr, 10, 3);
        let (t, lx, lj) = solve(g.clone(), false, 1.0, 1.0);
        let (_, lx2, lj2) = solve(g, false, 0.01, 50.0);
        for k in 0..t.len() {
            assert!(
                (lx[k] - lx2[k]).abs() < 1e-6,
                "{tr:?}: {} vs {}",
                lx[k],
                lx2[k]
            );
            assert!((lj[k] - lj2[k]).abs() < 1e-6, "{tr:?}");
        }
    }
}

#[test]
fn costates_before_a_solve_are_a_clear_error() {
    let mut ph = Phase::new("p", Lq, GridSpec::new(Transcription::Radau, 3, 3));
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("J", StateOptions::new("Jdot").fix_initial(true));
    ph.add_control("u", ControlOptions::new());
    ph.add_objective("J", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let p = OptimalControlProblem::new(traj, DerivMode::Auto).unwrap();
    let e = p.costates("p").unwrap_err().to_string();
    assert!(e.contains("solve"), "{e}");
    let e = p.costates("nope").unwrap_err().to_string();
    assert!(e.contains("nope"), "{e}");
}

#[test]
fn brachistochrone_hamiltonian_is_minus_one_everywhere() {
    // Minimum time with free final time: H = lambda . f is constant along the optimal
    // path and equals -dJ/dt_f = -1; x does not enter f, so lambda_x is constant.
    for tr in [Transcription::Radau, Transcription::GaussLobatto] {
        let mut p =
            dymos_problems::brachistochrone::problem(GridSpec::new(tr, 20, 3), DerivMode::Auto)
                .unwrap();
        let r = p
            .run_driver(&*default_solver(), &NlpSettings::default())
            .unwrap();
        assert_eq!(r.solution.status, Status::Optimal);
        let lam = p.costates("phase0").unwrap();
        let get = |s: &str| lam.iter().find(|c| c.0 == s).unwrap().1.clone();
        let ts = |s: &str| p.timeseries("phase0", s).unwrap();
        let (lx, ly, lv) = (get("x"), get("y"), get("v"));
        let (fx, fy, fv) = (ts("xdot"), ts("ydot"), ts("vdot"));
        let mut worst = 0.0f64;
        for k in 0..lx.len() {
            let h = lx[k] * fx[k] + ly[k] * fy[k] + lv[k] * fv[k];
            worst = worst.max((h + 1.0).abs());
            assert!((lx[k] - lx[0]).abs() < 1e-4, "{tr:?}: lambda_x varies");
        }
        println!("{tr:?} 20x3: largest |H + 1| = {worst:.2e}");
        // Order-3 Gauss-Lobatto (Hermite-Simpson) costates are second-order accurate.
        let tol = if tr == Transcription::Radau {
            1e-4
        } else {
            1e-3
        };
        assert!(worst < tol, "{tr:?}: |H + 1| up to {worst:.3e}");
    }
}
