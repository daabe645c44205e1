//! The malformed-file suite, part 1: mistakes of form (TOML syntax, unknown keys, wrong
//! types, misspelt choices, missing keys, NaN, bad units) put into the shipped
//! brachistochrone. Each is refused with an error that names the file, the line of the
//! mistake and the offending key, with the fix (the nearest valid key or choice) where
//! there is one. 17 cases.

use crate::common;
use common::*;

const B: &str = "brachistochrone.toml";

/// Put `to` in place of `from` in the brachistochrone; the error names the file, the line
/// where `to` now is, and `parts`.
fn case(from: &str, to: &str, parts: &[&str]) -> String {
    let text = mutate(&example_text(B), from, to);
    let needle = to.lines().find(|l| !l.trim().is_empty()).unwrap_or(to);
    let e = refused(B, &text, &[]);
    names(&e, B, line_of(&text, needle.trim()), parts)
}

#[test]
fn unknown_key_names_the_nearest_valid_key() {
    case(
        "fix_initial = true\nfix_final = true\nguess = [0.0, 10.0]",
        "fix_intial = true\nfix_final = true\nguess = [0.0, 10.0]",
        &[
            "phases.phase0.states.x",
            "fix_intial",
            "did you mean 'fix_initial'",
        ],
    );
}

#[test]
fn misspelt_transcription_lists_the_choices() {
    case(
        "transcription = \"radau\"",
        "transcription = \"radu\"",
        &[
            "phases.phase0.transcription",
            "did you mean 'radau'",
            "gauss-lobatto",
        ],
    );
}

#[test]
fn a_string_where_a_number_goes_is_a_type_error() {
    case(
        "segments = 10",
        "segments = \"ten\"",
        &["phases.phase0.segments", "ten"],
    );
}

#[test]
fn negative_segments_are_refused() {
    case(
        "segments = 10",
        "segments = -3",
        &["phases.phase0.segments", "-3", "whole number"],
    );
}

#[test]
fn zero_segments_are_refused() {
    case(
        "segments = 10",
        "segments = 0",
        &["phases.phase0.segments", "at least 1"],
    );
}

#[test]
fn a_missing_rate_source_is_named() {
    let text = mutate(&example_text(B), "rate_source = \"xdot\"\n", "");
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "[phase.states.x]"),
        &[
            "phases.phase0.states.x.rate_source",
            "missing key 'rate_source'",
        ],
    );
}

#[test]
fn nan_is_refused_at_its_key() {
    case(
        "lower = 0.01",
        "lower = nan",
        &["phases.phase0.controls.theta.lower", "NaN"],
    );
}

#[test]
fn units_that_do_not_parse_are_refused() {
    case(
        "units = \"m/s\"\nfix_initial = true",
        "units = \"meters per sec\"\nfix_initial = true",
        &[
            "phases.phase0.states.v.units",
            "meters per sec",
            "do not parse",
        ],
    );
}

#[test]
fn ode_input_units_are_checked_too() {
    case(
        "inputs = { v = \"m/s\"",
        "inputs = { v = \"m/sx\"",
        &["phases.phase0.ode.inputs.v", "m/sx"],
    );
}

#[test]
fn a_toml_syntax_error_gives_its_line() {
    let e = case("segments = 10", "segments = ", &["not valid TOML"]);
    assert!(!e.is_empty());
}

#[test]
fn a_state_declared_twice_is_a_duplicate_key() {
    let text = mutate(
        &example_text(B),
        "[phase.states.y]",
        "[phase.states.x]\nrate_source = \"ydot\"\n\n[phase.states.y]",
    );
    let e = refused(B, &text, &[]);
    let second = text
        .match_indices("[phase.states.x]")
        .nth(1)
        .expect("twice")
        .0;
    let line = text[..second].matches('\n').count() + 1;
    names(&e, B, line, &["duplicate", "x"]);
}

#[test]
fn an_unknown_top_level_table_is_named() {
    let text = example_text(B) + "\n[solvr]\ntol = 1e-6\n";
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "[solvr]"),
        &["solvr", "did you mean 'solver'"],
    );
}

#[test]
fn an_unknown_phase_key_is_named() {
    case(
        "order = 3",
        "ordr = 3",
        &["phases.phase0.ordr", "did you mean 'order'"],
    );
}

#[test]
fn a_flag_must_be_true_or_false() {
    case(
        "continuity = true",
        "continuity = \"yes\"",
        &["phases.phase0.controls.theta.continuity", "yes"],
    );
}

#[test]
fn a_misspelt_objective_sense_lists_the_choices() {
    case(
        "sense = \"minimize\"",
        "sense = \"minimise\"",
        &["objective.sense", "did you mean 'minimize'"],
    );
}

#[test]
fn a_misspelt_hessian_lists_the_choices() {
    let text = example_text(B) + "\n[solver]\nhessian = \"exakt\"\n";
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "hessian = \"exakt\""),
        &["solver.hessian", "did you mean 'exact'"],
    );
}

#[test]
fn the_time_table_refuses_unknown_keys() {
    case(
        "duration = { value = 2.0,",
        "duration = { valeu = 2.0,",
        &[
            "phases.phase0.time.duration",
            "valeu",
            "did you mean 'value'",
        ],
    );
}
