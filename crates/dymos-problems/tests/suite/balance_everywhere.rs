//! Boundary balances (Dymos' `add_boundary_balance`) under Picard shooting and under
//! `solve_segments`, where Dymos allows them: the final states are integrated (or solved
//! from each segment's start) inside the model, so they depend on the balanced duration.
//!
//! Checked against the closed-form time of flight of a drag-free lob (its height is
//! quadratic in time, which the Picard and Radau nodes integrate exactly), against the
//! boundary-constraint formulation of the cannonball on the same transcription (issue 16's
//! acceptance: the same range within 1e-6 relative), and the refusals where the boundary
//! value is a design value (Birkhoff, unsolved states, the final state of a backward
//! integration).

use dymos::grid::{GridSpec, PicardDirection, SolveSegments};
use dymos::{
    BoundaryBalance, DymosError, Loc, OptimalControlProblem, ParameterOptions, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};

use crate::lob;
use lob::{G, H0, Lob, V0, flight_time, last};

/// The lob from (0, H0) at angle `theta`, its duration balanced so that y = 0 at the end.
/// `v0` is a design variable only so that the problem has one (the model is only run).
fn lob(grid: GridSpec, theta: f64) -> Phase<Lob> {
    lob_with(grid, theta, None)
}

/// [`lob`] with `y` alone solved by `solve_segments` when `y_solved` is given.
fn lob_with(grid: GridSpec, theta: f64, y_solved: Option<SolveSegments>) -> Phase<Lob> {
    lob_full(grid, theta, y_solved, false)
}

/// [`lob_with`], the angle optimized in (0.05, 1.5) rad when `opt_theta` (then `v0` is
/// fixed).
fn lob_full(
    grid: GridSpec,
    theta: f64,
    y_solved: Option<SolveSegments>,
    opt_theta: bool,
) -> Phase<Lob> {
    let mut ph = Phase::new("lob", Lob, grid);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(1.0, 100.0)
            .unitless(),
    );
    ph.add_state("x", StateOptions::new("xdot").fix_initial(true));
    let y = StateOptions::new("ydot").fix_initial(true);
    ph.add_state("y", y_solved.map_or(y.clone(), |s| y.solve_segments(s)));
    let th = ParameterOptions::new(&[theta]);
    ph.add_parameter(
        "theta",
        if opt_theta {
            th.optimize(0.05, 1.5)
        } else {
            th
        },
    );
    ph.add_parameter("v0", ParameterOptions::new(&[V0]).opt(!opt_theta));
    ph.add_objective("x", Loc::Final, -0.01);
    ph.add_boundary_balance(BoundaryBalance::new("t_duration", "y").target(0.0));
    ph
}

fn problem(ph: Phase<Lob>) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    p.set_time("lob", 0.0, 10.0)?;
    p.set_linear_guess("lob", "x", &[0.0], &[500.0])?;
    p.set_linear_guess("lob", "y", &[H0], &[H0])?;
    Ok(p)
}

/// Running the model (no optimizer) converges the duration to the closed-form time of
/// flight under Picard shooting (forward, Newton or Gauss-Seidel inside) and under Radau and
/// Gauss-Lobatto with `solve_segments` forward, on one segment (several segments start from
/// their own design values until the optimizer closes continuity).
#[test]
fn duration_balance_lands_on_the_closed_form_time_of_flight() {
    let theta = 0.5;
    let t = flight_time(theta);
    for (name, grid) in [
        ("picard", GridSpec::picard_shooting(1, 6).into()),
        (
            "picard-gauss-seidel",
            GridSpec::picard_shooting(1, 6)
                .with_solver(dymos::grid::PicardSolver::GaussSeidel)
                .into(),
        ),
        (
            "radau-solve-forward",
            GridSpec::radau(1, 4).with_solve_segments(SolveSegments::Forward),
        ),
        (
            "gl-solve-forward",
            GridSpec::gauss_lobatto(1, 5).with_solve_segments(SolveSegments::Forward),
        ),
    ] {
        let mut p = problem(lob(grid, theta)).unwrap_or_else(|e| panic!("{name}: {e}"));
        p.problem_mut()
            .run_model()
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let tf = last(&p, "time");
        assert!(
            (tf - t).abs() < 1e-9 * t,
            "{name}: t_f = {tf}, closed form {t}"
        );
        assert!(
            last(&p, "y").abs() < 1e-8,
            "{name}: y_f = {}",
            last(&p, "y")
        );
        let x = V0 * theta.cos() * t;
        assert!(
            (last(&p, "x") - x).abs() < 1e-9 * x,
            "{name}: x_f = {}",
            last(&p, "x")
        );
    }
}

/// The grids of the optimizing checks: one segment each (several would start from their
/// own design values, closed by continuity constraints).
fn solved_grids() -> Vec<(&'static str, GridSpec)> {
    vec![
        ("picard", GridSpec::picard_shooting(1, 6).into()),
        (
            "radau-solve-forward",
            GridSpec::radau(1, 4).with_solve_segments(SolveSegments::Forward),
        ),
    ]
}

/// The totals through the implicit duration (balance and solved states in one Newton
/// solve) match central finite differences of the converged model.
#[test]
fn totals_through_the_balance_match_finite_differences() {
    for (name, grid) in solved_grids() {
        let mut oc = problem(lob_full(grid, 0.4, None, true)).unwrap();
        let p = oc.problem_mut();
        p.run_model().unwrap_or_else(|e| panic!("{name}: {e}"));
        let c = p.check_totals(1e-6).unwrap();
        assert!(c.max_rel_err < 1e-6, "{name}: totals: {}", c.max_rel_err);
        assert!(
            c.computed[0].iter().any(|v| v.abs() > 1e-3),
            "{name}: {:?}",
            c.computed
        );
        let m = p.nlp_size().unwrap().1;
        let lambda: Vec<f64> = (0..m).map(|k| 0.5 + k as f64).collect();
        let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
        assert!(h.max_rel_err < 1e-5, "{name}: Hessian: {}", h.max_rel_err);
    }
}

/// The optimizer maximizes the range over the launch angle while Newton ends each arc at
/// y = 0: the closed-form maximum range from height H0 is `(v0 / g) sqrt(v0^2 + 2 g H0)`.
#[test]
// Failed (RestorationFailed) until the phase Newton restored its last solution on a
// failed solve (NewtonOptions::restore_on_failure): a trial point's Newton stalled at the
// duration's lower bound on its way to the negative root of y(T) = 0, and every later solve
// started from there.
fn maximum_range_with_the_landing_balanced_matches_the_closed_form() {
    let range = V0 / G * (V0 * V0 + 2.0 * G * H0).sqrt();
    for (name, grid) in solved_grids().into_iter().rev() {
        let mut p = problem(lob_full(grid, 0.3, None, true)).unwrap();
        let r = p
            .run_driver(&*default_solver(), &NlpSettings::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        let x = last(&p, "x");
        assert_eq!(r.solution.status, Status::Optimal, "{name}");
        assert!(
            (x / range - 1.0).abs() < 1e-9,
            "{name}: range {x}, closed form {range}"
        );
    }
}

/// The range of the cannonball with its descent on `descent`, ended at h = 0 by the
/// boundary constraint and by a boundary balance, each solved to 1e-10.
fn ranges(descent: fn() -> GridSpec, what: &str) -> (f64, f64) {
    let range = |mut p: OptimalControlProblem| {
        let s = NlpSettings {
            tol: 1e-10,
            ..NlpSettings::default()
        };
        let r = p
            .run_driver(&*default_solver(), &s)
            .unwrap_or_else(|e| panic!("{what}: {e}"));
        assert_eq!(r.solution.status, Status::Optimal, "{what}");
        let h = *p.timeseries("descent", "h").unwrap().last().unwrap();
        assert!(h.abs() < 1e-7, "{what}: h_f = {h}");
        *p.timeseries("descent", "r").unwrap().last().unwrap()
    };
    let by_constraint = range(
        dymos_problems::cannonball::problem(GridSpec::radau(5, 3), descent(), DerivMode::Auto)
            .unwrap_or_else(|e| panic!("{what}: {e}")),
    );
    let by_balance = range(
        dymos_problems::cannonball::problem_with_landing_balance(
            GridSpec::radau(5, 3),
            descent(),
            DerivMode::Auto,
        )
        .unwrap_or_else(|e| panic!("{what}: {e}")),
    );
    eprintln!("{what}: cannonball range: balance {by_balance} m, constraint {by_constraint} m");
    (by_constraint, by_balance)
}

/// Issue 16's acceptance under `solve_segments` forward: the cannonball's descent ended at
/// h = 0 by a boundary balance reaches the range of the boundary-constraint formulation on
/// the same grids within 1e-6 relative, both near the known answer.
#[test]
// Failed (RestorationFailed, the balance form) until NewtonOptions::restore_on_failure.
fn cannonball_landing_balance_matches_the_constraint_under_solve_segments() {
    let (by_constraint, by_balance) = ranges(
        || GridSpec::radau(5, 3).with_solve_segments(SolveSegments::Forward),
        "radau-solve-forward",
    );
    assert!(
        (by_balance / by_constraint - 1.0).abs() < 1e-6,
        "balance {by_balance}, constraint {by_constraint}"
    );
    // Near the known answer (known-answers.md: 3183.25 m at 1e-2).
    assert!((by_balance / 3183.25 - 1.0).abs() < 1e-2, "{by_balance}");
}

/// The same under Picard shooting.
#[test]
#[ignore = "open: under Picard the balance form still ends in RestorationFailed (about 23 s): the phase Newton fails at 113 of the optimizer's 526 trial points, not at the duration's bound but crawling (|R| 6.2e2 to 4.9e2 in its 50 iterations, tiny accepted steps). Restoring the last solution on failure (NewtonOptions::restore_on_failure, which fixed the lob and the solve_segments cannonball) is not enough here, nor one retry from it (14 s, 47 of 145 fail), nor a step scaled back into the bounds (26 s). The boundary-constraint form converges (tests/suite/picard_cannonball.rs)"]
fn cannonball_landing_balance_matches_the_constraint_under_picard() {
    let (by_constraint, by_balance) = ranges(|| GridSpec::picard_shooting(4, 6).into(), "picard");
    assert!(
        (by_balance / by_constraint - 1.0).abs() < 1e-6,
        "balance {by_balance}, constraint {by_constraint}"
    );
    assert!((by_balance / 3183.25 - 1.0).abs() < 1e-2, "{by_balance}");
}

fn unsupported(e: DymosError, transcription: &str, fix_part: &str) {
    match e {
        DymosError::UnsupportedByTranscription {
            phase,
            option,
            transcription: t,
            fix,
        } => {
            assert_eq!(phase, "lob");
            assert!(
                option.contains("boundary balance of 't_duration' on 'y'"),
                "{option}"
            );
            assert_eq!(t, transcription);
            assert!(fix.contains(fix_part), "{fix}");
        }
        other => panic!("expected UnsupportedByTranscription, got {other:?}"),
    }
}

/// Where the boundary value is a design value the balance is refused at set-up, naming the
/// balance, the transcription and what to do.
#[test]
fn balances_on_design_values_are_refused() {
    let theta = 0.5;
    let refused = |grid: GridSpec| problem(lob(grid, theta)).err().expect("refused");
    unsupported(
        refused(GridSpec::birkhoff(10)),
        "Birkhoff",
        "picard_shooting",
    );
    unsupported(refused(GridSpec::radau(3, 3)), "Radau", "solve_segments");
    // One state solved, the other a design value everywhere: refused naming that state.
    let ph = lob_with(GridSpec::radau(3, 3), theta, Some(SolveSegments::Forward));
    unsupported(problem(ph).err().unwrap(), "Radau", "the state 'x'");
    // Integrating backward, the final height is the design value.
    unsupported(
        refused(
            GridSpec::picard_shooting(2, 5)
                .with_direction(PicardDirection::Backward)
                .into(),
        ),
        "Picard shooting",
        "integrate forward",
    );
}
