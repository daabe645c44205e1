//! The Betts shuttle reentry (a field problem of issue 14, Dymos'
//! `dymos/examples/shuttle_reentry`), solved with the library's default settings from
//! Dymos' own guess on the grid of Dymos' test (Radau 50x3). The known answers are
//! Betts' (2010, section 6.1), which Dymos' `test_reentry.py` asserts to 1e-2 relative:
//! the same tolerance here.
//!
//! The ignored `explore_settings` prints status, iterations, t_f and theta_f for the
//! barrier update x Hessian x recovery combinations (SOLVER_NOTES.md, finding 4):
//! `cargo test --release --workspace --test dymos_problems_suite shuttle_reentry::explore_settings -- --ignored --nocapture`.

use dymos::grid::{GridSpec, Transcription};
use dymos::run::{Recovery, RunSettings};
use dymos_model::DerivMode;
use dymos_nlp::{HessianMode, OptionValue};
use dymos_problems::shuttle_reentry::problem;

/// Betts' answers: (t_f in s, theta_f in deg), without and with the heating limit.
const UNCONSTRAINED: (f64, f64) = (2008.59, 34.1412);
const CONSTRAINED: (f64, f64) = (2198.67, 30.6255);
/// Dymos' test tolerance (relative).
const TOL: f64 = 1e-2;

fn grid() -> GridSpec {
    GridSpec::new(Transcription::Radau, 50, 3)
}

/// Solve with `settings`; (status, iterations, attempts, t_f, theta_f in deg).
fn solve(heating_limit: bool, settings: &RunSettings) -> (String, usize, usize, f64, f64) {
    let mut oc = problem(grid(), heating_limit, DerivMode::Auto).unwrap();
    let r = dymos::run_problem(&mut oc, settings).unwrap();
    let t_f = oc.final_value("phase0", "time").unwrap();
    let theta_f = oc.final_value("phase0", "theta").unwrap().to_degrees();
    (
        r.status.to_string(),
        r.iterations,
        r.attempts.len(),
        t_f,
        theta_f,
    )
}

fn check(what: &str, got: (String, usize, usize, f64, f64), known: (f64, f64)) {
    let (status, it, attempts, t_f, theta_f) = got;
    println!(
        "{what}: {status}, {it} iterations, {attempts} attempts, t_f {t_f:.3} s, theta_f {theta_f:.4} deg"
    );
    assert!(
        status == "optimal" || status == "acceptable",
        "{what}: {status}"
    );
    assert!(
        (t_f - known.0).abs() <= TOL * known.0,
        "{what}: t_f = {t_f} s, Betts {} s",
        known.0
    );
    assert!(
        (theta_f - known.1).abs() <= TOL * known.1,
        "{what}: theta_f = {theta_f} deg, Betts {} deg",
        known.1
    );
}

#[test]
fn maximum_cross_range_reaches_betts_answer_with_the_defaults() {
    check(
        "reentry, no heating limit",
        solve(false, &RunSettings::new()),
        UNCONSTRAINED,
    );
}

#[test]
fn heating_limited_cross_range_reaches_betts_answer_with_the_defaults() {
    check(
        "reentry, q <= 70",
        solve(true, &RunSettings::new()),
        CONSTRAINED,
    );
}

/// Status and iterations for every combination of barrier update, Hessian and recovery,
/// both variants (SOLVER_NOTES.md).
#[test]
#[ignore = "a study, run by hand (minutes)"]
fn explore_settings() {
    for heating_limit in [false, true] {
        let known = if heating_limit {
            CONSTRAINED
        } else {
            UNCONSTRAINED
        };
        for hessian in [HessianMode::Exact, HessianMode::LimitedMemory] {
            for barrier in ["monotone", "adaptive"] {
                for recovery in [Recovery::Off, Recovery::Default] {
                    let mut s = RunSettings::new().recovery(recovery.clone());
                    s.nlp.hessian = hessian;
                    s.nlp
                        .options
                        .push(("mu_strategy".into(), OptionValue::Str(barrier.into())));
                    let t = std::time::Instant::now();
                    let (status, it, att, t_f, th) = solve(heating_limit, &s);
                    let ok = (t_f - known.0).abs() <= TOL * known.0
                        && (th - known.1).abs() <= TOL * known.1;
                    println!(
                        "| {} | {hessian:?} | {barrier} | {recovery:?} | {status} | {it} | {att} | {t_f:.2} | {th:.4} | {} | {:.1} |",
                        if heating_limit { "q <= 70" } else { "free" },
                        if ok { "yes" } else { "no" },
                        t.elapsed().as_secs_f64()
                    );
                }
            }
        }
    }
}
