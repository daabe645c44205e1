//! Warm start of a batch (`Batch::warm_start`, `dymos::run::apply_warm_start`): a case
//! starts from its nearest solved neighbour's solution as the initial guess only, and
//! every value the case fixes stays the case's.
//!
//! Two double integrators `x'' = u`, `|u| <= 1`, from rest to rest, with closed forms
//! (bang-bang, the switch at the middle, which falls on a segment boundary of the 4-segment
//! Radau grid, so the polynomials hold the solution exactly):
//! - the fixed duration `T`, as far as possible: `x(T) = T^2 / 4`;
//! - the fixed distance `D` (a fixed final state), in minimum time: `t_f = 2 sqrt(D)`.
//!
//! A restart that took the neighbour's values (Dymos' `restart`, [`apply_restart`]) would
//! solve `T = 1.5` as `T = 1` (the fixed duration is not a design value) and `D = 2.25`
//! as `D = 1`; the tests fail under it.

use dymos::batch::{Batch, Case, CaseResult, SinkError};
use dymos::prelude::*;
use dymos::run::{RestartGuess, apply_restart, apply_warm_start};

#[derive(Clone, Default)]
struct DoubleIntegrator {
    u: In,
    u_sq: Out,
}

impl Ode for DoubleIntegrator {
    fn setup(&mut self, s: &mut AdSetup) {
        self.u = s.input("u", "m/s**2");
        self.u_sq = s.output("u_sq", "m**2/s**4");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        o[self.u_sq] = i[self.u] * i[self.u];
    }
}

fn phase() -> Phase<DoubleIntegrator> {
    Phase::new("phase0", DoubleIntegrator::default(), GridSpec::radau(4, 3))
}

fn bang_bang(phase: &mut Phase<DoubleIntegrator>) {
    phase.add_control(
        "u",
        ControlOptions::new()
            .bounds(-1.0, 1.0)
            .continuity(false, false),
    );
}

/// The fixed-duration problem of a case (`T`).
fn fixed_time(case: &Case) -> Result<OptimalControlProblem, Box<dyn std::error::Error>> {
    let t = case.value("T")?;
    let mut p = phase();
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(t),
    );
    p.add_state("x", StateOptions::new("v").fix_initial(true));
    p.add_state(
        "v",
        StateOptions::new("u").fix_initial(true).fix_final(true),
    );
    bang_bang(&mut p);
    p.add_objective("x", Loc::Final, -1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    oc.set_time("phase0", 0.0, t)?;
    oc.set_linear_guess("phase0", "u", &[1.0], &[-1.0])?;
    Ok(oc)
}

/// The fixed-distance, minimum-time problem of a case (`D`).
fn fixed_distance(case: &Case) -> Result<OptimalControlProblem, Box<dyn std::error::Error>> {
    let d = case.value("D")?;
    let mut p = phase();
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 20.0),
    );
    let rest = |rate: &str| StateOptions::new(rate).fix_initial(true).fix_final(true);
    p.add_state("x", rest("v"));
    p.add_state("v", rest("u"));
    bang_bang(&mut p);
    p.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(p);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    oc.set_time("phase0", 0.0, 3.0)?;
    oc.set_linear_guess("phase0", "x", &[0.0], &[d])?;
    oc.set_linear_guess("phase0", "u", &[1.0], &[-1.0])?;
    Ok(oc)
}

type Build = fn(&Case) -> Result<OptimalControlProblem, Box<dyn std::error::Error>>;

fn run(batch: &Batch, build: Build) -> Vec<CaseResult> {
    let mut results = Vec::new();
    let summary = batch
        .run(build, &mut |r: CaseResult| -> Result<(), SinkError> {
            results.push(r);
            Ok(())
        })
        .unwrap();
    assert_eq!(summary.failed, 0, "{results:?}");
    results.sort_by_key(|r| r.index);
    results
}

fn cases(name: &str, values: &[f64]) -> Vec<Case> {
    values
        .iter()
        .enumerate()
        .map(|(i, v)| Case::new(i, [(name, v)]))
        .collect()
}

/// Warm and cold on one thread: each warm case but the first starts from the one before
/// (the nearest solved) and both reach the closed form and each other within the solver's
/// tolerance.
#[test]
fn a_warm_sweep_keeps_each_case_fixed_duration_and_fixed_final_state() {
    let ts = [1.0, 1.5, 2.0, 2.5, 3.0];
    let ds = [1.0, 2.25, 4.0, 6.25];
    for (name, values, build, exact) in [
        (
            "T",
            &ts[..],
            fixed_time as Build,
            (|t: f64| t * t / 4.0) as fn(f64) -> f64,
        ),
        ("D", &ds[..], fixed_distance as Build, |d: f64| {
            2.0 * d.sqrt()
        }),
    ] {
        let warm = run(
            &Batch::new(cases(name, values)).jobs(1).warm_start(true),
            build,
        );
        let cold = run(&Batch::new(cases(name, values)).jobs(1), build);
        for (k, ((w, c), v)) in warm.iter().zip(&cold).zip(values).enumerate() {
            assert_eq!(w.warm_from, k.checked_sub(1), "{w:?}");
            assert_eq!(c.warm_from, None);
            let (ow, oc) = (w.objective.unwrap(), c.objective.unwrap());
            assert!((ow - exact(*v)).abs() < 1e-6, "{name} = {v}: warm {ow}");
            assert!((ow - oc).abs() < 1e-6, "{name} = {v}: warm {ow}, cold {oc}");
        }
    }
}

/// The guess itself: the neighbour's solution (D = 1) applied to the case D = 2.25 keeps
/// the case's fixed final x = 2.25 and fixed initial time, shifts the interior to meet it,
/// and takes the neighbour's free duration; a restart (Dymos' semantics) takes x = 1.
#[test]
fn the_warm_guess_keeps_what_the_case_fixes_and_a_restart_does_not() {
    let mut near = fixed_distance(&Case::new(0, [("D", 1.0)])).unwrap();
    let solved = run_problem(&mut near, &RunSettings::new()).unwrap();
    assert!(solved.is_success());
    let guess = RestartGuess {
        columns: solved.timeseries.clone(),
    };
    let case = Case::new(1, [("D", 2.25)]);
    let mut warm = fixed_distance(&case).unwrap();
    apply_warm_start(&mut warm, &guess).unwrap();
    warm.problem_mut().run_model().unwrap();
    let x = warm.timeseries("phase0", "x").unwrap();
    let t = warm.timeseries("phase0", "time").unwrap();
    assert_eq!((x[0], x[x.len() - 1]), (0.0, 2.25));
    assert_eq!(t[0], 0.0);
    // The neighbour's free duration (2) is the guess.
    assert!((t[t.len() - 1] - 2.0).abs() < 1e-6, "{t:?}");
    // The interior moved toward the case: x grows monotonically from 0 to 2.25.
    assert!(x.windows(2).all(|w| w[1] >= w[0] - 1e-12), "{x:?}");
    let mut restarted = fixed_distance(&case).unwrap();
    apply_restart(&mut restarted, &guess).unwrap();
    restarted.problem_mut().run_model().unwrap();
    let x = restarted.timeseries("phase0", "x").unwrap();
    assert!((x[x.len() - 1] - 1.0).abs() < 1e-9, "{x:?}");
}

/// A restart and a warm start together are refused, naming both.
#[test]
fn a_restart_and_a_warm_start_together_are_refused() {
    let mut oc = fixed_time(&Case::new(0, [("T", 1.0)])).unwrap();
    let g = RestartGuess::default();
    let s = RunSettings::new().restart(g.clone()).warm_start(g);
    let e = run_problem(&mut oc, &s).unwrap_err().to_string();
    assert!(e.contains("restart") && e.contains("warm start"), "{e}");
}
