//! Dymos' finite-burn two-burn orbit raise (a field problem of issue 14,
//! `dymos/examples/finite_burn_orbit_raise`), solved with the library's default settings
//! from Dymos' own guess on the grid of Dymos' test (Gauss-Lobatto 5x3, uncompressed).
//!
//! The expected answer is Dymos' test's: `test_ex_two_burn_orbit_raise.py` asserts the
//! final `deltav` = 0.3995 DU/TU with a relative tolerance of 2e-3; the same here. The
//! physics checks come from closed forms, not from our output:
//!
//! - the impulsive Hohmann transfer from r = 1 to r = 3 (mu = 1) is the cheapest transfer
//!   between these circles (radius ratio below 11.94), with
//!   `dv = (sqrt(2 * 3 / 4) - 1) + (sqrt(1 / 3) - sqrt(2 / 12)) = 0.2247449 + 0.1691020
//!   = 0.3938469`; a finite burn cannot do better;
//! - the final orbit is the circle r = 3: `vr = 0`, `vt = sqrt(1 / 3)`, specific energy
//!   `v^2 / 2 - 1 / r = -1 / 6` (vis-viva with a = 3);
//! - in the coast the engine is off, so the energy `v^2 / 2 - 1 / r` and the angular
//!   momentum `r vt` are constant (Kepler);
//! - with constant thrust and exhaust speed c = 1.5, `a' = a^2 / c` gives
//!   `a(t) = 1 / (1 / a_0 - t / c)` and `deltav(t) = -c ln(1 - a_0 t / c)` (the rocket
//!   equation) over each burn.
//!
//! The ignored `explore_backends` prints status, iterations and deltav per backend,
//! Hessian and barrier update without recovery (SOLVER_NOTES.md, finding 7):
//! `cargo test --release --workspace --test dymos_problems_suite two_burn_orbit_raise::explore -- --ignored --nocapture`.

use dymos::prelude::*;
use dymos::run::Recovery;
use dymos_nlp::OptionValue;
use dymos_problems::two_burn_orbit_raise::{
    EXHAUST_SPEED, INITIAL_ACCEL, R_TARGET, dymos_grid, problem,
};

/// Dymos' answer and its test tolerance (relative).
const DELTAV: f64 = 0.3995;
const TOL: f64 = 2e-3;
/// The impulsive Hohmann transfer r = 1 -> 3 (module docs).
const HOHMANN: f64 = 0.393_846_850_117_351_65;

fn solve(settings: &RunSettings) -> (OptimalControlProblem, RunResult) {
    solve_on(dymos_grid(), settings)
}

fn solve_on(grid: GridSpec, settings: &RunSettings) -> (OptimalControlProblem, RunResult) {
    let mut oc = problem(grid, DerivMode::Auto).unwrap();
    let r = run_problem(&mut oc, settings).unwrap();
    (oc, r)
}

fn describe(r: &RunResult) -> String {
    let attempts: Vec<String> = r
        .attempts
        .iter()
        .map(|a| {
            format!(
                "[{}: {} {} it. obj {:.6} inf {:.2e}]",
                a.describe(),
                a.status,
                a.iterations,
                a.objective,
                a.infeasibility
            )
        })
        .collect();
    format!(
        "{} in {} it., objective {:.6}; attempts {}",
        r.status,
        r.iterations,
        r.objective,
        attempts.join(" ")
    )
}

/// Posed with Dymos' time options (initial bounds and time linkages, no `fix_initial`),
/// the coast and the second burn start when the optimizer says, as in Dymos.
#[test]
fn the_coast_and_the_second_burn_start_at_optimized_times() {
    let oc = problem(dymos_grid(), DerivMode::Auto).unwrap();
    let dvs = oc.problem().design_vars();
    for phase in ["coast", "burn2"] {
        let name = format!("{phase}.t_initial");
        assert!(
            dvs.iter().any(|(n, _)| *n == name),
            "{name} is not optimized"
        );
    }
    assert!(!dvs.iter().any(|(n, _)| n == "burn1.t_initial"));
    assert!(oc.warnings().is_empty(), "{:?}", oc.warnings());
}

#[test]
fn the_default_solve_reaches_dymos_deltav() {
    let (oc, r) = solve(&RunSettings::new());
    println!("{}", describe(&r));
    assert!(r.is_success(), "{}", describe(&r));
    let dv = oc.final_value("burn2", "deltav").unwrap();
    assert!(
        (dv - DELTAV).abs() <= TOL * DELTAV,
        "deltav = {dv}, Dymos {DELTAV}: {}",
        describe(&r)
    );
    // The objective is the final deltav itself (its scaler only scales it for the solver).
    assert!(
        (r.objective - dv).abs() <= 1e-9 * dv,
        "{} vs {dv}",
        r.objective
    );
    // No finite-burn transfer beats the impulsive Hohmann transfer.
    assert!(dv > HOHMANN, "deltav {dv} below Hohmann's {HOHMANN}");

    // The final orbit: the circle of radius 3.
    let f = |ph: &str, v: &str| oc.final_value(ph, v).unwrap();
    let (r_f, vr_f, vt_f) = (f("burn2", "r"), f("burn2", "vr"), f("burn2", "vt"));
    assert!((r_f - R_TARGET).abs() < 1e-9, "r_f = {r_f}");
    assert!(vr_f.abs() < 1e-9, "vr_f = {vr_f}");
    assert!(
        (vt_f - (1.0 / R_TARGET).sqrt()).abs() < 1e-9,
        "vt_f = {vt_f}"
    );
    assert!((energy(r_f, vr_f, vt_f) + 1.0 / 6.0).abs() < 1e-9);

    // The coast is Keplerian: energy and angular momentum constant at every node, to the
    // accuracy of 5 segments of order 3.
    let (de, dh) = coast_drift(&oc);
    println!("coast: max relative drift of E {de:.2e}, of h {dh:.2e}");
    // Measured 7.7e-3 and 1.4e-3 (3 nodes per segment over a third of an orbit); the
    // finer grid of the next test shows the drift is the discretization's, shrinking with it.
    assert!(
        de < 1e-2 && dh < 2e-3,
        "coast drift: E {de:.2e}, h {dh:.2e}"
    );

    // The rocket equation over each burn, from its duration alone.
    let c = EXHAUST_SPEED;
    let d1 = oc.final_value("burn1", "time").unwrap();
    let a1 = 1.0 / (1.0 / INITIAL_ACCEL - d1 / c);
    assert!((f("burn1", "accel") - a1).abs() < 1e-4 * a1);
    let dv1 = -c * (1.0 - INITIAL_ACCEL * d1 / c).ln();
    assert!((f("burn1", "deltav") - dv1).abs() < 1e-4 * dv1);
    let t2 = oc.timeseries("burn2", "time").unwrap();
    let d2 = t2[t2.len() - 1] - t2[0];
    let a2 = 1.0 / (1.0 / a1 - d2 / c);
    assert!((f("burn2", "accel") - a2).abs() < 1e-4 * a2);
    let dv2 = -c * (1.0 - a1 * d2 / c).ln();
    assert!((dv - dv1 - dv2).abs() < 1e-4 * dv, "{dv} vs {dv1} + {dv2}");
}

fn energy(r: f64, vr: f64, vt: f64) -> f64 {
    (vr * vr + vt * vt) / 2.0 - 1.0 / r
}

/// The largest relative drift of the coast's energy and angular momentum over its nodes
/// (both are constant in an unpowered Kepler orbit).
fn coast_drift(oc: &OptimalControlProblem) -> (f64, f64) {
    let ts = |v: &str| oc.timeseries("coast", v).unwrap();
    let (r, vr, vt) = (ts("r"), ts("vr"), ts("vt"));
    let (e0, h0) = (energy(r[0], vr[0], vt[0]), r[0] * vt[0]);
    (0..r.len()).fold((0.0_f64, 0.0_f64), |(de, dh), k| {
        let (e, h) = (energy(r[k], vr[k], vt[k]), r[k] * vt[k]);
        (de.max((e / e0 - 1.0).abs()), dh.max((h / h0 - 1.0).abs()))
    })
}

/// On 20 segments per phase instead of 5 the coast's Kepler invariants drift far less, and
/// deltav stays within Dymos' tolerance of its answer.
#[test]
fn a_finer_grid_keeps_the_answer_and_conserves_the_coast_orbit() {
    let grid = GridSpec::new(Transcription::GaussLobatto, 20, 3).with_compressed(false);
    let (oc, r) = solve_on(grid, &RunSettings::new());
    println!("{}", describe(&r));
    assert!(r.is_success(), "{}", describe(&r));
    let dv = oc.final_value("burn2", "deltav").unwrap();
    assert!((dv - DELTAV).abs() <= TOL * DELTAV, "deltav = {dv}");
    let (de, dh) = coast_drift(&oc);
    println!("20 segments: deltav {dv:.6}, coast drift E {de:.2e}, h {dh:.2e}");
    assert!(
        de < 2e-4 && dh < 5e-5,
        "coast drift: E {de:.2e}, h {dh:.2e}"
    );
}

/// On Radau 5x3 the default first attempt (exact Hessian, adaptive barrier) runs to the
/// iteration limit; the first retry (monotone) ends "optimal" at a worse local optimum
/// (deltav 0.8065), the confirming one (L-BFGS) at Dymos' answer, which recovery keeps
/// (SOLVER_NOTES.md, finding 7). Stopping at the first successful retry returned 0.8065.
#[test]
fn recovery_keeps_the_better_of_two_successful_retries_on_radau() {
    let grid = GridSpec::new(Transcription::Radau, 5, 3).with_compressed(false);
    let (oc, r) = solve_on(grid, &RunSettings::new());
    println!("{}", describe(&r));
    assert!(r.is_success(), "{}", describe(&r));
    assert!(!r.attempts[0].status.is_success(), "{}", describe(&r));
    let dv = oc.final_value("burn2", "deltav").unwrap();
    assert!(
        (dv - DELTAV).abs() <= TOL * DELTAV,
        "deltav = {dv}: {}",
        describe(&r)
    );
    assert!((r.objective - dv).abs() <= 1e-9 * dv);
    let successes = r.attempts.iter().filter(|a| a.status.is_success()).count();
    assert!(successes >= 2, "{}", describe(&r));
}

/// The grid of the study: `EXPLORE_GRID` = `gl<N>` or `radau<N>` (N segments of order 3,
/// uncompressed), default Dymos' `gl5`.
fn explore_grid() -> GridSpec {
    let g = std::env::var("EXPLORE_GRID").unwrap_or_else(|_| "gl5".into());
    let (t, n) = match g.strip_prefix("radau") {
        Some(n) => (Transcription::Radau, n),
        None => (Transcription::GaussLobatto, g.trim_start_matches("gl")),
    };
    GridSpec::new(t, n.parse().expect("EXPLORE_GRID: gl<N> or radau<N>"), 3).with_compressed(false)
}

/// Backend options of the study: `EXPLORE_OPTIONS` = `name=value,...` (numbers as numbers).
fn extra_options() -> Vec<(String, OptionValue)> {
    let v = std::env::var("EXPLORE_OPTIONS").unwrap_or_default();
    v.split(',')
        .filter_map(|kv| kv.split_once('='))
        .map(|(k, v)| {
            let val = match (v.parse::<i64>(), v.parse::<f64>()) {
                (Ok(i), _) => OptionValue::Int(i),
                (_, Ok(x)) => OptionValue::Num(x),
                _ => OptionValue::Str(v.into()),
            };
            (k.to_string(), val)
        })
        .collect()
}

/// Status, iterations and deltav per backend, Hessian and barrier update, without
/// recovery (SOLVER_NOTES.md, finding 7); `EXPLORE_BACKENDS`, `EXPLORE_GRID`,
/// `EXPLORE_PRINT` (the backends' print level), `EXPLORE_OPTIONS`, `EXPLORE_DEFAULTS=off`
/// (without the collocation defaults).
#[test]
#[ignore = "a study, run by hand"]
fn explore_backends() {
    let backends = std::env::var("EXPLORE_BACKENDS").unwrap_or_else(|_| "pounce,ripopt".into());
    let print_level: i32 = std::env::var("EXPLORE_PRINT")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(0);
    for backend in backends.split(',') {
        for hessian in [HessianMode::Exact, HessianMode::LimitedMemory] {
            for barrier in ["default", "monotone", "adaptive"] {
                let mut s = RunSettings::new()
                    .solver(backend)
                    .recovery(Recovery::Off)
                    .collocation_defaults(
                        std::env::var("EXPLORE_DEFAULTS").as_deref() != Ok("off"),
                    );
                s.nlp.options.extend(extra_options());
                s.nlp.hessian = hessian;
                s.nlp.print_level = print_level;
                if barrier != "default" {
                    s.nlp
                        .options
                        .push(("mu_strategy".into(), OptionValue::Str(barrier.into())));
                }
                let t = std::time::Instant::now();
                let (oc, r) = solve_on(explore_grid(), &s);
                let dv = oc.final_value("burn2", "deltav").unwrap();
                println!(
                    "| {backend} | {hessian:?} | {barrier} | {} | {} | {dv:.6} | {:.1} s |",
                    r.status,
                    r.iterations,
                    t.elapsed().as_secs_f64()
                );
            }
        }
    }
}
