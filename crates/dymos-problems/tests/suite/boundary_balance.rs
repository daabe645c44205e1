//! Boundary balances (Dymos' `add_boundary_balance`): the duration or a parameter found by
//! Newton inside the model so that a quantity takes a target at the phase's boundary.
//!
//! Checked against closed forms (a drag-free ballistic arc integrated exactly by RK4: its
//! rates are at most linear in time, which Simpson's rule integrates exactly), against the
//! boundary-constraint formulation of the cannonball on the same transcription, against
//! finite differences (totals and Hessian through the implicit duration), and the refusals.

use dymos::grid::GridSpec;
use dymos::{
    BoundaryBalance, DymosError, Loc, OptimalControlProblem, ParameterOptions, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};

use crate::lob;
use lob::{G, H0, Lob, V0, flight_time, last};

/// Three segments: their continuity is the optimizer's (multiple shooting).
fn shooting() -> GridSpec {
    GridSpec::explicit_shooting(3, 3).with_steps(4).into()
}

/// One segment, for the runs without the optimizer: nothing but the balance to converge
/// (with several segments the later ones start from their guessed values until the
/// optimizer closes the continuity constraints).
fn single_shooting() -> GridSpec {
    GridSpec::explicit_shooting(1, 3).with_steps(6).into()
}

/// The lob from (0, H0) with `theta` fixed or optimized, maximizing the range. The tests
/// that run the model without the optimizer free `v0` (`run_only`) only so that the
/// problem has a design variable, as a problem must.
fn lob_phase_with(grid: GridSpec, theta: f64, opt: bool, run_only: bool) -> Phase<Lob> {
    let mut ph = Phase::new("lob", Lob, grid);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(1.0, 100.0)
            .unitless(),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    ph.add_state("y", StateOptions::new("ydot").fix_initial(true));
    let th = ParameterOptions::new(&[theta]);
    ph.add_parameter("theta", if opt { th.optimize(0.05, 1.5) } else { th });
    ph.add_parameter("v0", ParameterOptions::new(&[V0]).opt(run_only));
    ph.add_objective("x", Loc::Final, -0.01);
    ph
}

fn lob_phase(grid: GridSpec, theta: f64, opt: bool) -> Phase<Lob> {
    lob_phase_with(grid, theta, opt, false)
}

fn lob_problem(ph: Phase<Lob>) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    p.set_time("lob", 0.0, 10.0)?;
    p.set_linear_guess("lob", "x", &[0.0], &[500.0])?;
    p.set_linear_guess("lob", "y", &[H0], &[H0])?;
    Ok(p)
}

/// No optimizer: running the model converges the duration so that y = 0 at the end, the
/// closed-form time of flight, and the range `v0 cos(theta) T`, to round-off.
#[test]
fn duration_balance_lands_on_the_closed_form_time_of_flight() {
    let theta = 0.5;
    let mut ph = lob_phase_with(single_shooting(), theta, false, true);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y").target(0.0));
    let mut p = lob_problem(ph).unwrap();
    p.problem_mut().run_model().unwrap();
    let t = flight_time(theta);
    let tf = last(&p, "time");
    assert!((tf - t).abs() < 1e-10 * t, "t_f = {tf}, closed form {t}");
    assert!(last(&p, "y").abs() < 1e-9, "y_f = {}", last(&p, "y"));
    let x = V0 * theta.cos() * t;
    assert!(
        (last(&p, "x") - x).abs() < 1e-10 * x,
        "x_f = {}",
        last(&p, "x")
    );
}

/// A parameter balanced (Dymos' `param='theta_rate'` in its brachistochrone example): with
/// the duration fixed at T, the angle that lands at y = 0 at T has
/// `sin(theta) = (g T^2 / 2 - H0) / (v0 T)`.
#[test]
fn parameter_balance_lands_on_the_closed_form_angle() {
    let t = 5.0;
    let mut ph = lob_phase_with(single_shooting(), 0.3, false, true);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .unitless(),
    );
    ph.add_boundary_balance(
        BoundaryBalance::new("theta", "y")
            .loc(Loc::Final)
            .bounds(-1.5, 1.5),
    );
    let mut p = lob_problem(ph).unwrap();
    p.set_time("lob", 0.0, t).unwrap();
    p.problem_mut().run_model().unwrap();
    let theta = ((0.5 * G * t * t - H0) / (V0 * t)).asin();
    let got = p.problem().get_val("lob.parameters:theta").unwrap()[0];
    assert!(
        (got - theta).abs() < 1e-10,
        "theta = {got}, closed form {theta}"
    );
    assert!(last(&p, "y").abs() < 1e-9);
}

/// The optimizer maximizes the range over the launch angle while Newton ends each arc at
/// y = 0: the closed-form maximum range from height H0 is `(v0 / g) sqrt(v0^2 + 2 g H0)`,
/// at `sin(theta) = v0 / sqrt(2 v0^2 + 2 g H0)`.
#[test]
fn maximum_range_with_the_landing_balanced_matches_the_closed_form() {
    let mut ph = lob_phase(shooting(), 0.3, true);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y"));
    let mut p = lob_problem(ph).unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    let range = V0 / G * (V0 * V0 + 2.0 * G * H0).sqrt();
    let theta = (V0 / (2.0 * V0 * V0 + 2.0 * G * H0).sqrt()).asin();
    let x = last(&p, "x");
    assert!(
        (x / range - 1.0).abs() < 1e-9,
        "range {x}, closed form {range}"
    );
    let got = p.problem().get_val("lob.parameters:theta").unwrap()[0];
    assert!(
        (got - theta).abs() < 1e-5,
        "theta {got}, closed form {theta}"
    );
    assert!(last(&p, "y").abs() < 1e-9);
}

/// The totals and the Hessian of the Lagrangian through the implicit duration match central
/// finite differences of the converged model (a balance without the implicit-function
/// derivative, or with a wrong sign, fails this).
#[test]
fn totals_and_hessian_through_the_balance_match_finite_differences() {
    let mut ph = lob_phase(shooting(), 0.4, true);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y"));
    ph.add_boundary_constraint("ydot", Loc::Final, dymos::Bound::upper(0.0), None);
    let mut oc = lob_problem(ph).unwrap();
    let p = oc.problem_mut();
    p.run_model().unwrap();
    let c = p.check_totals(1e-6).unwrap();
    assert!(c.max_rel_err < 1e-6, "totals: {}", c.max_rel_err);
    // d x_f / d theta is not zero away from the optimum: the check is not vacuous.
    assert!(
        c.computed[0].iter().any(|v| v.abs() > 1e-3),
        "{:?}",
        c.computed
    );
    let m = p.nlp_size().unwrap().1;
    let lambda: Vec<f64> = (0..m).map(|k| 0.5 + k as f64).collect();
    let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
    assert!(h.max_rel_err < 1e-5, "Hessian: {}", h.max_rel_err);
}

/// The cannonball's descent ended by h = 0 through a boundary balance (Dymos'
/// `test_cannonball_implicit_duration`) reaches the range of the boundary-constraint
/// formulation on the same transcription (the descent under explicit shooting, the ascent
/// under Radau), within 1e-6 relative, and lands at h = 0.
#[test]
fn cannonball_landing_balance_matches_the_boundary_constraint() {
    let descent = || -> GridSpec { GridSpec::explicit_shooting(5, 2).with_steps(10).into() };
    let range = |mut p: OptimalControlProblem| {
        let s = NlpSettings {
            tol: 1e-10,
            ..NlpSettings::default()
        };
        let r = p.run_driver(&*default_solver(), &s).unwrap();
        assert_eq!(r.solution.status, Status::Optimal);
        let h = *p.timeseries("descent", "h").unwrap().last().unwrap();
        assert!(h.abs() < 1e-7, "h_f = {h}");
        *p.timeseries("descent", "r").unwrap().last().unwrap()
    };
    let by_constraint = range(
        dymos_problems::cannonball::problem(GridSpec::radau(5, 3), descent(), DerivMode::Auto)
            .unwrap(),
    );
    let by_balance = range(
        dymos_problems::cannonball::problem_with_landing_balance(
            GridSpec::radau(5, 3),
            descent(),
            DerivMode::Auto,
        )
        .unwrap(),
    );
    eprintln!("cannonball range: balance {by_balance} m, constraint {by_constraint} m");
    assert!(
        (by_balance / by_constraint - 1.0).abs() < 1e-6,
        "balance {by_balance}, constraint {by_constraint}"
    );
    // Both near the known answer (known-answers.md: 3183.25 m at 1e-2).
    assert!((by_balance / 3183.25 - 1.0).abs() < 1e-2, "{by_balance}");
}

fn balance_error(e: DymosError, what: &str) {
    match &e {
        DymosError::BoundaryBalance { phase, reason, .. } => {
            assert_eq!(phase, "lob");
            assert!(reason.contains(what), "{reason}");
        }
        other => panic!("expected DymosError::BoundaryBalance, got {other:?}"),
    }
}

#[test]
fn unsolvable_balances_are_refused_with_typed_errors() {
    // Under collocation the final states are design values: refused, naming the transcription.
    let mut ph = lob_phase(GridSpec::radau(4, 3), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y"));
    match lob_problem(ph).err().unwrap() {
        DymosError::UnsupportedByTranscription {
            phase,
            option,
            transcription,
            fix,
        } => {
            assert_eq!(phase, "lob");
            assert!(
                option.contains("boundary balance of 't_duration' on 'y'"),
                "{option}"
            );
            assert_eq!(transcription, "Radau");
            assert!(fix.contains("explicit_shooting"), "{fix}");
        }
        other => panic!("expected UnsupportedByTranscription, got {other:?}"),
    }
    // The duration cannot move anything at the initial node.
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y").loc(Loc::Initial));
    balance_error(lob_problem(ph).err().unwrap(), "initial node");
    // Nor a parameter an initial state.
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("theta", "y").loc(Loc::Initial));
    balance_error(lob_problem(ph).err().unwrap(), "singular");
    // One residual per variable.
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y"));
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "x").target(1.0));
    balance_error(lob_problem(ph).err().unwrap(), "balanced twice");
    // Only the duration and the phase's parameters can be balanced.
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_initial", "y"));
    balance_error(lob_problem(ph).err().unwrap(), "theta, v0");
    // Bad numbers.
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y").res_ref(0.0));
    balance_error(lob_problem(ph).err().unwrap(), "res_ref");
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y").bounds(5.0, 1.0));
    balance_error(lob_problem(ph).err().unwrap(), "lower <= upper");
    // An unknown quantity is the usual unknown-name error.
    let mut ph = lob_phase(shooting(), 0.5, false);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "z"));
    assert!(lob_problem(ph).is_err());
}
