//! `[[linkage]] expr = "..."`: a constraint on an expression of the phases' boundary
//! values. The shipped cannonball with its plain linkage (`phases`, `vars = ["*"]`)
//! replaced by expressions that say the same (some nonlinear: equal kinetic energy per unit
//! mass, equal sines of a flight-path angle near 0) reaches the literature range 3183.25 m
//! within 1% (known-answers.md) with the phases joined; and mistakes in an expression are
//! refused at `linkage[i].expr`, naming the phase or variable with the nearest names.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

const C: &str = "cannonball.toml";
const PLAIN: &str = "phases = [\"ascent\", \"descent\"]\nvars = [\"*\"]";

/// The cannonball with its plain linkage replaced by `linkages` (TOML of `[[linkage]]`
/// bodies after the first header).
fn cannonball_with(linkages: &str) -> String {
    mutate(&example_text(C), PLAIN, linkages)
}

#[test]
fn cannonball_linked_by_expressions_reaches_the_known_range() {
    let text = cannonball_with(
        r#"expr = "descent.time@initial - ascent.time@final"

[[linkage]]
expr = "descent.r@initial - ascent.r@final"
ref = 1000.0

[[linkage]]
expr = "descent.h@initial - ascent.h@final"
ref = 1000.0

[[linkage]]
expr = "sin(descent.gam@initial) - sin(ascent.gam@final)"

[[linkage]]
expr = "0.5 * descent.v@initial**2 - 0.5 * ascent.v@final**2"
ref = 1e4"#,
    );
    let f = ProblemFile::parse(&text, &example(C), &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let r = dymos::run_problem(&mut oc, &f.run_settings().expect("settings")).expect("runs");
    assert!(r.status.is_success(), "{}", r.status);
    let range = oc.final_value("descent", "r").unwrap();
    assert!((range / 3183.25 - 1.0).abs() < 0.01, "range = {range}");
    for v in ["time", "r", "h", "gam", "v"] {
        let (a, d) = (
            oc.final_value("ascent", v).unwrap(),
            oc.initial_value("descent", v).unwrap(),
        );
        assert!((a - d).abs() < 1e-6 * (1.0 + a.abs()), "{v}: {a} vs {d}");
    }
}

#[test]
fn a_linkage_expression_bounds_its_value() {
    // Time, r, h and gam linked plainly; the speed only by 1 <= descent.v / ascent.v <=
    // 1.5 at the switch. Speed gained at the switch is free range, so the upper bound is
    // active and the range exceeds the plainly linked cannonball's.
    let text = cannonball_with(
        r#"phases = ["ascent", "descent"]
vars = ["time", "r", "h", "gam"]

[[linkage]]
expr = "descent.v@initial / ascent.v@final"
lower = 1.0
upper = 1.5"#,
    );
    let f = ProblemFile::parse(&text, &example(C), &[]).unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let r = dymos::run_problem(&mut oc, &f.run_settings().expect("settings")).expect("runs");
    assert!(r.status.is_success(), "{}", r.status);
    let ratio = oc.initial_value("descent", "v").unwrap() / oc.final_value("ascent", "v").unwrap();
    // A faster start of the descent only adds range: the upper bound is active.
    assert!((ratio - 1.5).abs() < 1e-6, "ratio = {ratio}");
    let range = oc.final_value("descent", "r").unwrap();
    assert!(range > 3183.25 * 1.01, "range = {range}");
}

/// The cannonball with one expression linkage `to` in place of the plain one; the error
/// names the line of `to` and `parts`.
fn refused_with(to: &str, parts: &[&str]) -> String {
    refused_at(to, to, parts)
}

/// As [`refused_with`], the error at the line of `at`.
fn refused_at(to: &str, at: &str, parts: &[&str]) -> String {
    let text = cannonball_with(to);
    let e = refused(C, &text, &[]);
    names(&e, C, line_of(&text, at), parts)
}

#[test]
fn an_unknown_phase_in_a_linkage_expression_is_named() {
    refused_with(
        "expr = \"decent.h@initial - ascent.h@final\"",
        &["linkage[0].expr", "'decent'", "nearest: 'descent'"],
    );
}

#[test]
fn an_unknown_variable_in_a_linkage_expression_gets_the_nearest_names() {
    refused_with(
        "expr = \"descent.hh@initial - ascent.h@final\"",
        &[
            "linkage[0].expr",
            "phase 'descent' has no variable 'hh'",
            "'h'",
        ],
    );
}

#[test]
fn a_location_other_than_initial_or_final_is_refused() {
    refused_with(
        "expr = \"descent.h@start - ascent.h@final\"",
        &["linkage[0].expr", "'@start'", "'@initial' or '@final'"],
    );
}

#[test]
fn a_reference_without_a_location_is_refused() {
    refused_with(
        "expr = \"descent.h - ascent.h@final\"",
        &[
            "linkage[0].expr",
            "'descent.h@initial' or 'descent.h@final'",
        ],
    );
}

#[test]
fn a_name_that_is_no_reference_is_refused() {
    refused_with(
        "expr = \"descent.h@initial - hf\"",
        &["linkage[0].expr", "reads 'hf', which is not a reference"],
    );
}

#[test]
fn a_syntax_error_in_a_linkage_expression_gives_its_column() {
    // The '*' is the 21st character of the expression.
    refused_with(
        "expr = \"descent.h@initial - * ascent.h@final\"",
        &["linkage[0].expr", "column 21"],
    );
}

#[test]
fn a_linkage_expression_with_a_and_b_is_refused() {
    refused_at(
        "expr = \"descent.h@initial - ascent.h@final\"\na = \"ascent.h\"",
        "a = \"ascent.h\"",
        &["linkage[0].a", "does not go with 'expr'"],
    );
}
