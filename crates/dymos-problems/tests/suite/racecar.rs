//! Dymos' race-car minimum-lap-time problem (issue 14), posed through the public API
//! (`dymos_problems::racecar`) with the options, scaling and guesses of Dymos'
//! `test_racecar.py`, which asserts a lap time of 22.2657 s with a relative tolerance of
//! 1e-2 (`assert_near_equal(..., 22.2657, tolerance=1.0E-2)`).
//!
//! The default solve does not converge in the KKT sense: the thrust's split into throttle
//! and brake by its sign makes the model non-differentiable where the optimal thrust
//! crosses zero, and every backend and Hessian cycles there (SOLVER_NOTES.md, finding 8).
//! With the default stall detection the solve stops at that point (status `stalled`)
//! instead of running to the iteration limit; the point is Dymos' answer. The checks
//! below recompute what they check from the states (the track's curvature from the track
//! definition, the lap time by quadrature of dt/ds), not from the model's outputs.
//!
//! Studies (ignored): `explore_settings` (backends x Hessians x barrier updates, no
//! recovery, no stall detection) and `probe_defaults` (one solve, its iterations), e.g.
//! `cargo test --release --workspace --test dymos_problems_suite racecar::explore_settings -- --ignored --nocapture`.

use dymos::grid::{GridSpec, Transcription};
use dymos::run::{Recovery, RunSettings};
use dymos_model::DerivMode;
use dymos_nlp::{HessianMode, OptionValue};
use dymos_problems::racecar::{self, PHASE, Track};

fn grid(segments: usize) -> GridSpec {
    GridSpec::new(Transcription::Radau, segments, 3)
}

/// The length of Dymos' oval by its `Track.get_total_length`: the straights plus
/// sweep x radius of the four quarter turns.
fn oval_length() -> f64 {
    150.0
        + 100.0
        + 300.0
        + 100.0
        + 155.0
        + std::f64::consts::FRAC_PI_2 * (50.0 + 90.0 + 50.0 + 90.0)
}

#[test]
fn the_oval_track_is_dymos_definition() {
    let track = Track::oval();
    assert!(
        (track.length() - oval_length()).abs() < 1e-9,
        "{}",
        track.length()
    );
    // The centreline turns through one full revolution over a lap: the integral of the
    // curvature (midpoint rule, 1 cm steps; exact but for the four joins it straddles).
    let n = (track.length() / 0.01).round() as usize;
    let h = track.length() / n as f64;
    let turn: f64 = (0..n)
        .map(|k| track.curvature((k as f64 + 0.5) * h) * h)
        .sum();
    assert!((turn - 2.0 * std::f64::consts::PI).abs() < 1e-3, "{turn}");
    // Straight, left turn of 50 m, straight, left turn of 90 m, ... at their middles.
    let mids = [(75.0, 0.0), (150.0 + 39.27, 1.0 / 50.0), (278.54, 0.0)];
    for (s, k) in mids {
        assert_eq!(track.curvature(s), k, "kappa({s})");
    }
    let second_corner = 150.0 + 25.0 * std::f64::consts::PI + 100.0 + 10.0;
    assert_eq!(track.curvature(second_corner), 1.0 / 90.0);
    // Past either end: the first and last segments (straights).
    assert_eq!(track.curvature(-5.0), 0.0);
    assert_eq!(track.curvature(track.length() + 5.0), 0.0);
}

/// What the checks need from a solved lap.
struct Lap {
    status: String,
    iterations: usize,
    attempts: usize,
    lap_time: f64,
    s: Vec<f64>,
    t: Vec<f64>,
    states: std::collections::HashMap<&'static str, Vec<f64>>,
    outputs: std::collections::HashMap<&'static str, Vec<f64>>,
}

fn solve(segments: usize, settings: &RunSettings) -> Lap {
    let mut oc = racecar::problem(Track::oval(), grid(segments), DerivMode::Auto).unwrap();
    let r = dymos::run_problem(&mut oc, settings).unwrap();
    let ts = |n: &str| oc.timeseries(PHASE, n).unwrap();
    let states = ["V", "n", "alpha", "lambda", "omega", "ax", "ay"]
        .into_iter()
        .map(|n| (n, ts(n)))
        .collect();
    let outputs = ["power", "c_fl", "c_fr", "c_rl", "c_rr"]
        .into_iter()
        .map(|n| (n, ts(n)))
        .collect();
    Lap {
        status: r.status.to_string(),
        iterations: r.iterations,
        attempts: r.attempts.len(),
        lap_time: oc.final_value(PHASE, "t").unwrap(),
        s: ts("time"),
        t: ts("t"),
        states,
        outputs,
    }
}

/// The checks of a lap solved on a grid of `segments` Radau segments of order 3: the lap
/// time within `tol` (relative) of Dymos' 22.2657 s, the constraints, the track width, the
/// closed lap, and the time state against a quadrature of dt/ds.
fn check(what: &str, lap: &Lap, tol: f64) {
    println!(
        "{what}: {}, {} iterations, {} attempts, lap {:.4} s",
        lap.status, lap.iterations, lap.attempts, lap.lap_time
    );
    assert!(
        (lap.lap_time - racecar::DYMOS_LAP_TIME).abs() <= tol * racecar::DYMOS_LAP_TIME,
        "{what}: lap {} s, Dymos {} s",
        lap.lap_time,
        racecar::DYMOS_LAP_TIME
    );
    // A stall or an optimum: never a failure of another kind.
    assert!(
        ["optimal", "acceptable", "stalled"].contains(&lap.status.as_str()),
        "{what}: {}",
        lap.status
    );
    // The friction ellipses and the engine power (the solver's feasibility is 1e-8 scaled,
    // the stall's 1e-2 at worst; ask for 1e-3).
    for c in ["c_fl", "c_fr", "c_rl", "c_rr"] {
        let worst = lap.outputs[c].iter().copied().fold(f64::MIN, f64::max);
        assert!(worst <= 1.0 + 1e-3, "{what}: {c} reaches {worst}");
    }
    let p = lap.outputs["power"]
        .iter()
        .copied()
        .fold(f64::MIN, f64::max);
    assert!(
        p <= racecar::MAX_POWER * (1.0 + 1e-3),
        "{what}: power {p} W"
    );
    // The car stays on the track (|n| <= 4 m) and drives forwards.
    assert!(
        lap.states["n"].iter().all(|n| n.abs() <= 4.0 + 1e-9),
        "{what}"
    );
    assert!(lap.states["V"].iter().all(|&v| v > 0.0), "{what}");
    // A closed lap: every linked state ends where it started.
    for (name, v) in &lap.states {
        let (a, b) = (v[0], v[v.len() - 1]);
        assert!(
            (a - b).abs() <= 1e-5 * (1.0 + a.abs()),
            "{what}: {name} {a} -> {b}"
        );
    }
    // The time state against the lap time by quadrature of dt/ds = (1 - n kappa) /
    // (V cos(alpha - lambda)), recomputed from the states and the track definition
    // (trapezoid rule on the timeseries nodes).
    let track = Track::oval();
    let dt_ds: Vec<f64> = (0..lap.s.len())
        .map(|k| {
            let st = |n: &str| lap.states[n][k];
            (1.0 - st("n") * track.curvature(lap.s[k]))
                / (st("V") * (st("alpha") - st("lambda")).cos())
        })
        .collect();
    let quad: f64 = (1..lap.s.len())
        .map(|k| 0.5 * (dt_ds[k] + dt_ds[k - 1]) * (lap.s[k] - lap.s[k - 1]))
        .sum();
    assert!(
        (lap.s[lap.s.len() - 1] - oval_length()).abs() < 1e-9,
        "{what}: one lap"
    );
    assert_eq!(lap.t[0], 0.0);
    assert!(
        (quad - lap.lap_time).abs() <= 2e-3 * lap.lap_time,
        "{what}: t_f {} s, quadrature {quad} s",
        lap.lap_time
    );
}

/// Status and iterations for the backends x Hessians x barrier updates, without recovery.
#[test]
#[ignore = "a study, run by hand (minutes)"]
fn explore_settings() {
    let segs: usize = std::env::var("RACECAR_SEGMENTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    let backends = std::env::var("EXPLORE_BACKENDS").unwrap_or_else(|_| "pounce,ripopt".into());
    let rec = std::env::var("RACECAR_RECOVERY").is_ok();
    for backend in backends.split(',') {
        for hessian in [HessianMode::Exact, HessianMode::LimitedMemory] {
            for barrier in ["adaptive", "monotone"] {
                let mut oc = racecar::problem(Track::oval(), grid(segs), DerivMode::Auto).unwrap();
                let mut s = RunSettings::new()
                    .solver(backend)
                    .recovery(if rec {
                        Recovery::Default
                    } else {
                        Recovery::Off
                    })
                    .stall_detection(None);
                s.nlp.hessian = hessian;
                s.nlp
                    .options
                    .push(("mu_strategy".into(), OptionValue::Str(barrier.into())));
                let t = std::time::Instant::now();
                let r = dymos::run_problem(&mut oc, &s).unwrap();
                let lap = oc.final_value(PHASE, "t").unwrap();
                println!(
                    "| {backend} | {hessian:?} | {barrier} | {} | {} | {} | {lap:.4} | {:.1} |",
                    r.status,
                    r.iterations,
                    r.attempts.len(),
                    t.elapsed().as_secs_f64()
                );
            }
        }
    }
}

/// The default solve with its history and attempts printed.
#[test]
#[ignore = "a study, run by hand"]
fn probe_defaults() {
    let segs: usize = std::env::var("RACECAR_SEGMENTS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(50);
    let mut oc = racecar::problem(Track::oval(), grid(segs), DerivMode::Auto).unwrap();
    if let Some(b) = std::env::var("RACECAR_BETA")
        .ok()
        .and_then(|b| b.parse().ok())
    {
        oc.set_parameter(PHASE, "beta", &[b]).unwrap();
    }
    let t = std::time::Instant::now();
    let r = dymos::run_problem(&mut oc, &probe_settings()).unwrap();
    let thrust = oc.timeseries(PHASE, "thrust").unwrap();
    let near: Vec<String> = thrust
        .iter()
        .filter(|u| u.abs() < 1e-2)
        .map(|u| format!("{u:.1e}"))
        .collect();
    println!(
        "thrust near 0 at {} of {} nodes: {near:?}",
        near.len(),
        thrust.len()
    );
    if let Some(rep) = &r.scaling {
        println!("{}", rep.table());
    }
    let every: usize = std::env::var("RACECAR_EVERY")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1);
    for (k, st) in r
        .history
        .iter()
        .enumerate()
        .filter(|(k, _)| k % every == 0 || *k < 12)
    {
        println!(
            "{k:4} f {:.6e} inf_pr {:.2e} inf_du {:.2e} mu {:.1e} alpha_pr {:.2e}",
            st.objective, st.inf_pr, st.inf_du, st.mu, st.alpha_pr
        );
    }
    for a in &r.attempts {
        println!(
            "{}: {} {} it, obj {:.4}, inf {:.2e}, {:.1} s",
            a.describe(),
            a.status,
            a.iterations,
            a.objective,
            a.infeasibility,
            a.time_s
        );
    }
    println!(
        "{} {} iterations, lap {:.4} s, {:.1} s",
        r.status,
        r.iterations,
        oc.final_value(PHASE, "t").unwrap(),
        t.elapsed().as_secs_f64()
    );
}

/// Settings from the environment: RACECAR_SOLVER, RACECAR_HESSIAN=lbfgs, RACECAR_TOL,
/// RACECAR_RECOVERY=off, RACECAR_OPTS="name=value,..." (numbers as numbers, integers as
/// integers), RACECAR_NO_DEFAULTS (no collocation defaults).
fn probe_settings() -> RunSettings {
    let env = |k: &str| std::env::var(k).ok();
    let mut s = RunSettings::new();
    if let Some(b) = env("RACECAR_SOLVER") {
        s = s.solver(&b);
    }
    if env("RACECAR_HESSIAN").as_deref() == Some("lbfgs") {
        s.nlp.hessian = HessianMode::LimitedMemory;
    }
    if let Some(t) = env("RACECAR_TOL") {
        s.nlp.tol = t.parse().unwrap();
    }
    if env("RACECAR_RECOVERY").as_deref() == Some("off") {
        s = s.recovery(Recovery::Off);
    }
    if env("RACECAR_NO_DEFAULTS").is_some() {
        s = s.collocation_defaults(false);
    }
    if env("RACECAR_NO_STALL").is_some() {
        s = s.stall_detection(None);
    }
    if env("RACECAR_REPORT").is_some() {
        s = s.scaling_report(true);
    }
    for kv in env("RACECAR_OPTS")
        .unwrap_or_default()
        .split(',')
        .filter(|x| !x.is_empty())
    {
        let (k, v) = kv.split_once('=').unwrap();
        let v = if let Ok(i) = v.parse::<i64>() {
            OptionValue::Int(i)
        } else if let Ok(x) = v.parse::<f64>() {
            OptionValue::Num(x)
        } else {
            OptionValue::Str(v.into())
        };
        s.nlp.options.push((k.into(), v));
    }
    s
}

/// The default solve on the grid of Dymos' test (Radau, 50 segments of order 3).
#[test]
#[ignore = "over 7 minutes under load: every recovery retry (barrier, Hessian, ripopt) stalls too, ripopt slowly; run by hand"]
fn dymos_grid_default_solve_reaches_dymos_lap_time() {
    let lap = solve(50, &RunSettings::new());
    check("Radau 50x3, defaults", &lap, racecar::DYMOS_TOLERANCE);
}

/// The default solve on Dymos' grid, without recovery: the first attempt alone.
#[test]
fn dymos_grid_first_attempt_stalls_at_dymos_lap_time() {
    let lap = solve(50, &RunSettings::new().recovery(Recovery::Off));
    check(
        "Radau 50x3, defaults, no recovery",
        &lap,
        racecar::DYMOS_TOLERANCE,
    );
    // The cycling of every backend (finding 8) is cut short by the stall detection.
    assert_eq!(lap.status, "stalled");
    assert!(lap.iterations < 500, "{}", lap.iterations);
}

/// Without the kink (a brake bias of 0: the brakes act on the rear wheels only, so the
/// longitudinal forces are linear in the thrust on both sides of zero) the same problem
/// converges to an optimum with the defaults: the cycling is the non-differentiable split.
#[test]
fn without_the_brake_split_kink_the_default_solve_is_optimal() {
    let mut oc = racecar::problem(Track::oval(), grid(50), DerivMode::Auto).unwrap();
    oc.set_parameter(PHASE, "beta", &[0.0]).unwrap();
    let r = dymos::run_problem(&mut oc, &RunSettings::new().recovery(Recovery::Off)).unwrap();
    // The car's lateral offset is unstable forward in time: an explicit simulation drifts
    // away from the collocated lap on every grid (n: 2.5 m collocated, -36.5 m simulated),
    // refinement does not shrink that, and the check says it cannot tell.
    assert!(
        r.warnings.iter().any(|w| w.contains("inconclusive")),
        "{:?}",
        r.warnings
    );
    assert_eq!(r.status.to_string(), "optimal");
    // Braking with the rear wheels only is slower than Dymos' 62% front bias.
    let lap = oc.final_value(PHASE, "t").unwrap();
    assert!(lap > racecar::DYMOS_LAP_TIME, "{lap}");
}
