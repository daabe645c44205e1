//! Helpers shared by the CLI's integration tests (each test file uses a subset of them).

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// A fresh, empty directory for one test, unique to this process.
#[allow(dead_code)]
pub fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dymos-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

/// Run the binary in `cwd`.
#[allow(dead_code)]
pub fn dymos_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(args)
        .current_dir(cwd)
        .output()
        .expect("the dymos binary runs")
}

/// Run `dymos args` in `cwd`, expect misuse (exit 1) with no panic, and check that stderr
/// names each of `parts`; returns stderr.
#[allow(dead_code)]
pub fn refused_naming(cwd: &Path, args: &[&str], parts: &[&str]) -> String {
    let o = dymos_in(cwd, args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(1), "dymos {args:?}: {err}");
    assert!(!err.contains("panicked"), "dymos {args:?}: {err}");
    for p in parts {
        assert!(err.contains(p), "dymos {args:?}: '{err}' lacks '{p}'");
    }
    err
}
