//! `dymos run --auto-scale`, `--scaling-report`, `-v` and the report's scaling section: the
//! scaling chosen is printed per variable and constraint with where it came from, and an
//! unknown mode is refused by name.

use std::process::Output;

use crate::common;
use common::{dymos_in, scratch};

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The line of the scaling table that starts with `name`.
fn line<'a>(text: &'a str, name: &str) -> &'a str {
    text.lines()
        .find(|l| l.split_whitespace().next() == Some(name))
        .unwrap_or_else(|| panic!("no line for {name} in\n{text}"))
}

/// `--scaling-report` with `--auto-scale bounds` prints each group's source: theta's
/// finite bounds (0.01, 179.9 deg), x's guess (no bounds), and the defects from the
/// Jacobian; the brachistochrone as posed has nothing ill-scaled.
#[test]
fn scaling_report_names_each_source() {
    let dir = scratch("scaling-report");
    let o = dymos_in(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--no-files",
            "--auto-scale",
            "bounds",
            "--scaling-report",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("scaling (automatic: bounds)"), "{out}");
    assert!(
        line(&out, "phase0.controls:theta").contains(" bounds "),
        "{out}"
    );
    assert!(line(&out, "phase0.states:x").contains(" guess "), "{out}");
    assert!(
        line(&out, "phase0.collocation_v.defect").contains(" jacobian "),
        "{out}"
    );
    assert!(
        out.contains("no ill-scaled variable or constraint"),
        "{out}"
    );
}

/// `-v` prints the scaling table too, and with `--auto-scale off` every source is `-`
/// (nothing scaled: the brachistochrone gives no ref).
#[test]
fn verbose_prints_the_scaling_and_off_scales_nothing() {
    let dir = scratch("scaling-verbose");
    let o = dymos_in(
        &dir,
        &[
            "run",
            "brachistochrone",
            "--no-files",
            "--auto-scale",
            "off",
            "-v",
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("scaling (automatic: off)"), "{out}");
    for name in [
        "phase0.states:x",
        "phase0.controls:theta",
        "phase0.collocation_x.defect",
    ] {
        assert!(line(&out, name).contains(" - "), "{name}: {out}");
    }
}

/// The HTML report has a scaling section listing the design variables.
#[test]
fn report_has_a_scaling_section() {
    let dir = scratch("scaling-html");
    let report = dir.join("r.html");
    let o = dymos_in(
        &dir,
        &[
            "run",
            "brachistochrone",
            "-q",
            "--auto-scale",
            "bounds",
            "--report",
            report.to_str().unwrap(),
        ],
    );
    assert!(o.status.success(), "{}", stderr(&o));
    let html = std::fs::read_to_string(&report).unwrap();
    assert!(html.contains("<h2>Scaling</h2>"));
    assert!(html.contains("Automatic scaling: <b>bounds</b>"));
    assert!(html.contains("<td>phase0.states:v</td><td>phase0</td><td>desvar</td>"));
}

/// An unknown mode is refused, naming the value and the choices.
#[test]
fn unknown_auto_scale_is_refused() {
    let dir = scratch("scaling-bad");
    let o = dymos_in(
        &dir,
        &["run", "brachistochrone", "--auto-scale", "sometimes"],
    );
    assert!(!o.status.success());
    let e = stderr(&o);
    assert!(e.contains("sometimes") && e.contains("bounds"), "{e}");
}
