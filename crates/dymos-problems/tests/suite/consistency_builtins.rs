//! The consistency check after a successful solve (`RunSettings::consistency_check`, on
//! by default, issue 14) passes on every built-in optimal-control problem solved with its
//! defaults (the `dymos run <name>` path): their solutions are the ODE's, so no warning.
//! The check's own failing case (a coarse grid the ODE does not follow, from a numpy and
//! scipy calculation) is in crates/dymos/tests/suite/consistency.rs.
//!
//! The test prints each problem's largest simulation error and what the check cost
//! against the whole run (BENCHMARKS.md, "the consistency check").

use dymos_problems::{RunOptions, by_name};

/// Run `name` with the defaults; the check must have run and passed, without a warning.
fn passes(name: &str) {
    let s = by_name(name)
        .expect("a built-in")
        .run(&RunOptions::default())
        .expect("run");
    assert!(s.is_success(), "{name}: {}", s.status);
    let c = s
        .consistency
        .as_ref()
        .expect("the check ran after the success");
    let worst = c.worst().expect("a state");
    println!(
        "{name}: worst {}.{} {:.3e} at t = {:.4}; check {:.4} s ({} evaluations), run {:.4} s ({:.1}%), {} iterations, objective {}",
        worst.phase,
        worst.state,
        worst.error,
        worst.time,
        c.seconds,
        c.evaluations,
        s.time.total,
        100.0 * c.seconds / s.time.total,
        s.iterations,
        s.objective
    );
    assert!(c.passed(), "{name}: {c:?}");
    assert!(s.is_verified_success());
    assert!(
        !s.warnings.iter().any(|w| w.contains("explicit simulation")),
        "{name}: {:?}",
        s.warnings
    );
}

#[test]
fn brachistochrones_pass() {
    for name in [
        "brachistochrone",
        "brachistochrone-vector",
        "length-constrained-brachistochrone",
    ] {
        passes(name);
    }
}

#[test]
fn cannonballs_double_integrator_and_hyper_sensitive_pass() {
    for name in [
        "cannonball",
        "cannonball-matrix",
        "double-integrator",
        "hyper-sensitive",
    ] {
        passes(name);
    }
}

#[test]
fn min_time_climb_passes() {
    passes("min-time-climb");
}

#[test]
fn energy_climb_passes() {
    passes("energy-climb");
}
