//! Automatic scaling (issue 14) and the scaling report. Expected values: the
//! brachistochrone's known t_f = 1.801603 s at tight tolerance (known-answers.md), the same
//! whatever the units of its states; the report's flags follow from the scaling given
//! (a state ref of 1e-6 makes its scaled values ~1e7).

use dymos::grid::{GridSpec, Transcription};
use dymos::{OptimalControlProblem, RunSettings, StateOptions};
use dymos_model::{AutoScale, DerivMode, ScaleKind, ScaleSource, ScalingFlag};
use dymos_nlp::{HessianMode, NlpSettings};
use dymos_problems::brachistochrone::{phase, problem_of};

const T_F: f64 = 1.801603;

fn settings(mode: AutoScale, hessian: HessianMode) -> RunSettings {
    RunSettings::new()
        .nlp(NlpSettings {
            tol: 1e-10,
            max_iter: 300,
            hessian,
            ..NlpSettings::default()
        })
        .auto_scale(mode)
        .scaling_report(true)
}

fn brach() -> OptimalControlProblem {
    problem_of(
        phase(GridSpec::new(Transcription::Radau, 10, 3)),
        DerivMode::Auto,
    )
    .unwrap()
}

/// The brachistochrone with x and y in micrometres: the same problem, its positions
/// 1e6 times larger in the NLP (guesses up to 1e7) and its rates given in m/s.
fn brach_micrometres() -> OptimalControlProblem {
    let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
    for (s, rate) in [("x", "xdot"), ("y", "ydot")] {
        *ph.state_mut(s).unwrap() = StateOptions::new(rate)
            .units("um")
            .fix_initial(true)
            .fix_final(true);
    }
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    p.set_linear_guess("phase0", "x", &[0.0], &[10e6]).unwrap();
    p.set_linear_guess("phase0", "y", &[10e6], &[5e6]).unwrap();
    p
}

fn t_f(p: &OptimalControlProblem) -> f64 {
    p.final_value("phase0", "time").unwrap()
}

/// Every automatic scaling, with the exact and the L-BFGS Hessian, reaches the known t_f
/// to 1e-6 (the scaling changes the path, not the answer).
#[test]
fn auto_scaling_keeps_the_brachistochrone_answer() {
    for hessian in [HessianMode::Exact, HessianMode::LimitedMemory] {
        for mode in [AutoScale::Off, AutoScale::Bounds, AutoScale::Jacobian] {
            let mut p = brach();
            let r = dymos::run_problem(&mut p, &settings(mode, hessian)).unwrap();
            assert!(r.is_success(), "{hessian:?} {mode}: {}", r.status);
            assert!(
                (t_f(&p) - T_F).abs() < 1e-6,
                "{hessian:?} {mode}: {}",
                t_f(&p)
            );
            assert_eq!(r.scaling.as_ref().unwrap().mode, mode);
        }
    }
}

/// The brachistochrone in micrometres converges to the same t_f with automatic scaling
/// (bounds and guess), with either Hessian. Measured (pounce, Radau 10x3): without it the
/// L-BFGS solve hits the 300-iteration limit at t_f = 2.25; with it, 23 iterations (the
/// exact Hessian copes either way: 14 and 14).
#[test]
fn auto_scaling_solves_the_brachistochrone_in_micrometres() {
    for hessian in [HessianMode::Exact, HessianMode::LimitedMemory] {
        let mut p = brach_micrometres();
        let r = dymos::run_problem(&mut p, &settings(AutoScale::Bounds, hessian)).unwrap();
        assert!(r.is_success(), "{hessian:?}: {}", r.status);
        assert!((t_f(&p) - T_F).abs() < 1e-6, "{hessian:?}: {}", t_f(&p));
        let x = r
            .scaling
            .as_ref()
            .unwrap()
            .group("phase0.states:x")
            .unwrap();
        assert_eq!(x.source, ScaleSource::Guess);
        assert!(x.flags.is_empty(), "{:?}", x.flags);
    }
}

/// A state's `ref` wins over the automatic choice: reported with source user and the
/// user's scaler, while the unscaled states get an automatic one; and the defects of the
/// user-scaled state follow the state (Dymos' `defect_ref` default).
#[test]
fn user_ref_wins_over_auto_scaling() {
    let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
    *ph.state_mut("v").unwrap() = StateOptions::new("vdot")
        .units("m/s")
        .fix_initial(true)
        .refs(0.0, 20.0);
    let mut p = problem_of(ph, DerivMode::Auto).unwrap();
    let r = dymos::run_problem(&mut p, &settings(AutoScale::Bounds, HessianMode::Exact)).unwrap();
    assert!(r.is_success(), "{}", r.status);
    assert!((t_f(&p) - T_F).abs() < 1e-6, "{}", t_f(&p));
    let s = r.scaling.unwrap();
    let v = s.group("phase0.states:v").unwrap();
    assert_eq!(
        (v.source, v.kind),
        (ScaleSource::User, ScaleKind::DesignVar)
    );
    assert!((v.scaler - 1.0 / 20.0).abs() < 1e-15 && v.ref_() == 20.0);
    assert_eq!(v.phase.as_deref(), Some("phase0"));
    let x = s.group("phase0.states:x").unwrap();
    assert_eq!(x.source, ScaleSource::Guess);
    // x has no bounds: divided by its largest guess, which then scales to 1.
    assert!((x.value_max - 1.0).abs() < 1e-12, "{}", x.value_max);
    let theta = s.group("phase0.controls:theta").unwrap();
    assert_eq!(theta.source, ScaleSource::Bounds);
    // theta in [0.01, 179.9] deg maps to [-0.5, 0.5].
    assert!((theta.scaler * (179.9 - 0.01) - 1.0).abs() < 1e-12);
    assert!((theta.adder + 0.5 * (179.9 + 0.01)).abs() < 1e-12);
    let dv = s.group("phase0.collocation_v.defect").unwrap();
    assert_eq!(dv.kind, ScaleKind::Constraint);
    assert_eq!(dv.source, ScaleSource::User);
    assert!((dv.scaler - 1.0 / 20.0).abs() < 1e-15);
}

/// The scaling report is built only on request (it costs a model evaluation and a total
/// Jacobian per solve): without `scaling_report` a run has none, with it the run's report
/// is the one `scaling_report` computes at the same initial point with the same scaling.
#[test]
fn the_scaling_report_is_built_only_on_request() {
    for mode in [AutoScale::Off, AutoScale::Bounds] {
        let mut p = brach();
        let off = settings(mode, HessianMode::Exact).scaling_report(false);
        let r = dymos::run_problem(&mut p, &off).unwrap();
        assert!(r.is_success(), "{mode}: {}", r.status);
        assert!(r.scaling.is_none(), "{mode}: a report nobody asked for");

        let mut p = brach();
        p.problem_mut().auto_scale(mode).unwrap();
        let expected = dymos::scaling::scaling_report(&mut p).unwrap();
        let r = dymos::run_problem(&mut p, &settings(mode, HessianMode::Exact)).unwrap();
        assert!(r.is_success(), "{mode}: {}", r.status);
        assert_eq!(r.scaling.as_ref(), Some(&expected), "{mode}");
    }
}

/// The scaling report flags a state whose ref is 1e-6 by name (its scaled values reach
/// 1e7), and nothing in the brachistochrone as Dymos poses it.
#[test]
fn scaling_report_flags_a_badly_scaled_state() {
    let mut good = brach();
    let report = dymos::scaling::scaling_report(&mut good).unwrap();
    eprintln!("{}", report.table());
    assert_eq!(report.flagged().count(), 0, "{}", report.table());

    let mut ph = phase(GridSpec::new(Transcription::Radau, 10, 3));
    *ph.state_mut("v").unwrap() = StateOptions::new("vdot")
        .units("m/s")
        .fix_initial(true)
        .refs(0.0, 1e-6);
    let mut bad = problem_of(ph, DerivMode::Auto).unwrap();
    let report = dymos::scaling::scaling_report(&mut bad).unwrap();
    eprintln!("{}", report.table());
    let v = report.group("phase0.states:v").unwrap();
    assert!(v.flags.contains(&ScalingFlag::LargeValue), "{:?}", v.flags);
    assert!(v.value_max > 9e6, "{}", v.value_max);
    assert_eq!(v.phase.as_deref(), Some("phase0"));
    // v's defects follow its scaling and are flagged too; x and y, which v does not
    // touch, are not.
    let dv = report.group("phase0.collocation_v.defect").unwrap();
    assert!(
        dv.flags.contains(&ScalingFlag::LargeJacobian),
        "{:?}",
        dv.flags
    );
    for name in [
        "phase0.states:x",
        "phase0.states:y",
        "phase0.collocation_x.defect",
    ] {
        assert!(report.group(name).unwrap().flags.is_empty(), "{name}");
    }
}
