//! The library's batch API (`dymos::batch`): every case solved, results to the sink,
//! failures recorded without stopping the batch, results independent of the threads.
//!
//! The problem is the double integrator `x'' = u`, `|u| <= 1`, from rest to rest in `T`
//! seconds, going as far as it can: bang-bang with the switch at `T/2`, so the maximum
//! distance is `T^2/4` (closed form). On a Radau grid of 4 segments the switch falls on a
//! segment boundary and the polynomials hold the solution exactly, so each case matches
//! the closed form to the solver's tolerance.

use dymos::batch::{Batch, BatchError, Case, CaseResult, SinkError};
use dymos::prelude::*;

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

/// The problem of a case: duration `T` from the case; `T = 99` panics (a faulty builder).
fn build(case: &Case) -> Result<OptimalControlProblem, Box<dyn std::error::Error>> {
    let t = case.value("T")?;
    if t == 99.0 {
        panic!("a builder bug");
    }
    let mut phase = Phase::new("phase0", DoubleIntegrator::default(), GridSpec::radau(4, 3));
    phase.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .fix_duration(true)
            .duration(t),
    );
    phase.add_state("x", StateOptions::new("v").fix_initial(true));
    phase.add_state(
        "v",
        StateOptions::new("u").fix_initial(true).fix_final(true),
    );
    phase.add_control(
        "u",
        ControlOptions::new()
            .bounds(-1.0, 1.0)
            .continuity(false, false),
    );
    phase.add_objective("x", Loc::Final, -1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(phase);
    let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    oc.set_time("phase0", 0.0, t)?;
    oc.set_linear_guess("phase0", "u", &[1.0], &[-1.0])?;
    Ok(oc)
}

fn cases(values: &[&str]) -> Vec<Case> {
    values
        .iter()
        .enumerate()
        .map(|(i, t)| Case::new(i, [("T", t)]))
        .collect()
}

/// Run `batch` with `build`, the results sorted by case.
fn run(batch: &Batch) -> (dymos::batch::BatchSummary, Vec<CaseResult>) {
    let mut results = Vec::new();
    let summary = batch
        .run(build, &mut |r: CaseResult| -> Result<(), SinkError> {
            results.push(r);
            Ok(())
        })
        .unwrap();
    results.sort_by_key(|r| r.index);
    (summary, results)
}

const TS: [&str; 6] = ["1", "1.5", "2", "2.5", "3", "4"];

#[test]
fn every_case_reaches_its_closed_form() {
    let (summary, results) = run(&Batch::new(cases(&TS)).jobs(2));
    assert_eq!(
        (summary.cases, summary.succeeded, summary.failed),
        (6, 6, 0)
    );
    for (r, t) in results.iter().zip(TS) {
        let t: f64 = t.parse().unwrap();
        assert_eq!(r.status, "optimal", "{r:?}");
        assert!((r.objective.unwrap() - t * t / 4.0).abs() < 1e-6, "{r:?}");
        // The outputs are the final values of the timeseries: x(T) and the time T.
        let out = |n: &str| r.outputs.iter().find(|(m, _)| m == n).unwrap().1;
        assert!((out("phase0.x") - t * t / 4.0).abs() < 1e-6);
        assert!((out("phase0.time") - t).abs() < 1e-12 * t);
        assert!(r.timeseries.is_empty(), "not kept unless asked for");
    }
}

#[test]
fn the_results_do_not_depend_on_the_number_of_threads() {
    let key = |rs: &[CaseResult]| -> Vec<(usize, String, Option<u64>, Option<usize>)> {
        rs.iter()
            .map(|r| {
                let obj = r.objective.map(f64::to_bits);
                (r.index, r.status.clone(), obj, r.iterations)
            })
            .collect()
    };
    let (_, one) = run(&Batch::new(cases(&TS)).jobs(1));
    let (_, two) = run(&Batch::new(cases(&TS)).jobs(2));
    assert_eq!(key(&one), key(&two));
}

#[test]
fn a_failed_case_is_recorded_and_the_batch_goes_on() {
    // "x" is not a number (the builder's error), 99 panics inside the builder.
    let (summary, results) = run(&Batch::new(cases(&["1", "x", "99", "2"])).jobs(2));
    assert_eq!((summary.succeeded, summary.failed), (2, 2));
    assert_eq!(results[1].status, "error");
    assert!(
        results[1]
            .message
            .contains("'T' = 'x' is not a finite number"),
        "{}",
        results[1].message
    );
    assert_eq!(results[2].status, "panic");
    assert!(results[2].message.contains("a builder bug"));
    assert!((results[3].objective.unwrap() - 1.0).abs() < 1e-6);
}

#[test]
fn a_failing_sink_stops_the_batch_with_its_error() {
    let many: Vec<String> = (0..40)
        .map(|k| format!("{}", 1.0 + k as f64 * 0.05))
        .collect();
    let many: Vec<&str> = many.iter().map(String::as_str).collect();
    let mut seen = 0;
    let e = Batch::new(cases(&many))
        .jobs(1)
        .run(build, &mut |_r: CaseResult| -> Result<(), SinkError> {
            seen += 1;
            Err("disk full".into())
        })
        .unwrap_err();
    assert!(matches!(e, BatchError::Sink { .. }), "{e}");
    assert!(e.to_string().contains("disk full"), "{e}");
    // One thread: the case being solved when the sink failed may finish, no more start.
    assert!(seen == 1, "{seen}");
}

#[test]
fn two_cases_of_one_index_are_refused() {
    let twice = vec![Case::new(0, [("T", 1.0)]), Case::new(0, [("T", 2.0)])];
    let e = Batch::new(twice)
        .run(build, &mut |_r: CaseResult| -> Result<(), SinkError> {
            Ok(())
        })
        .unwrap_err();
    assert!(matches!(e, BatchError::DuplicateIndex { index: 0 }), "{e}");
}
