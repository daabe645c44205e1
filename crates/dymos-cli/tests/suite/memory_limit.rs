//! `DYMOS_MEMORY_LIMIT` through the binary (issue 14): a grid that cannot fit under the
//! limit is refused at once with the phase, grid, estimate, limit and fix; a malformed
//! limit is an error naming the variable; a small problem under a generous limit solves.

use std::process::{Command, Output};

fn dymos(limit: &str, args: &[&str]) -> Output {
    let cwd = std::env::temp_dir().join(format!("dymos-cli-memory-{}", std::process::id()));
    std::fs::create_dir_all(&cwd).expect("a scratch directory");
    Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(args)
        .env("DYMOS_MEMORY_LIMIT", limit)
        .current_dir(&cwd)
        .output()
        .expect("the dymos binary runs")
}

#[test]
fn a_200000_segment_run_is_refused_under_the_limit() {
    let o = dymos(
        "4G",
        &[
            "run",
            "brachistochrone",
            "--segments",
            "200000",
            "--no-files",
        ],
    );
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    for part in [
        "phase 'phase0'",
        "Radau, 200000 segments x order 3",
        "800000 nodes",
        "needs an estimated",
        "4.0 GiB (DYMOS_MEMORY_LIMIT=4G)",
        "fewer segments",
    ] {
        assert!(err.contains(part), "'{part}' missing from: {err}");
    }
}

#[test]
fn a_malformed_limit_is_named() {
    let o = dymos("lots", &["run", "brachistochrone", "--no-files"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(1), "{err}");
    assert!(
        err.contains("DYMOS_MEMORY_LIMIT") && err.contains("'lots'"),
        "{err}"
    );
}

#[test]
fn a_small_run_under_a_generous_limit_solves() {
    let o = dymos("64G", &["run", "brachistochrone", "--no-files", "-q"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
