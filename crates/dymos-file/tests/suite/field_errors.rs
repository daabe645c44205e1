//! Mistakes met while writing the field problems (`examples/problems/field/`) from the
//! documentation alone, whose errors pointed at the wrong place or named internal paths:
//! each now names the file, the line of the mistake and its key, with the fix.

use crate::common;
use common::*;

/// Put `to` in place of `from` in field problem `name`; the error names the file, the
/// line where `to` now is, and `parts`.
fn case(name: &str, from: &str, to: &str, parts: &[&str]) -> String {
    let name = format!("field/{name}");
    let text = mutate(&example_text(&name), from, to);
    let e = refused(&name, &text, &[]);
    names(&e, &name, line_of(&text, to), parts)
}

#[test]
fn a_linkage_of_a_variable_the_phase_lacks_is_refused_at_the_linkage() {
    // Was reported at `phases.coast` (the phase's first line), not at the linkage.
    case(
        "moon_lander_two_phase.toml",
        "a = \"coast.v@final\"",
        "a = \"coast.fuel@final\"",
        &["linkage[1].a", "'fuel'", "cannot be linked"],
    );
}

#[test]
fn a_phases_linkage_of_a_variable_one_phase_lacks_is_refused_at_its_vars() {
    case(
        "moon_lander_two_phase.toml",
        "vars = [\"time\", \"h\"]",
        "vars = [\"time\", \"h\", \"fuel\"]",
        &["linkage[0].vars", "'fuel'", "cannot be linked"],
    );
}

#[test]
fn an_input_in_units_its_variable_cannot_convert_to_is_refused_at_the_input() {
    // Was reported at 1:1 "(top level)" with the model's internal connection paths.
    let msg = case(
        "zermelo.toml",
        "inputs = { y = \"m\", theta = \"rad\" }",
        "inputs = { y = \"s\", theta = \"rad\" }",
        &[
            "phases.crossing.ode.inputs.y",
            "'s'",
            "'m'",
            "same dimensions",
        ],
    );
    assert!(!msg.contains("indep"), "internal path in: {msg}");
}

#[test]
fn a_vector_ode_output_says_outputs_are_scalar() {
    // Was "expected a number, a name, '(' or '-', found '['".
    case(
        "lq_riccati.toml",
        "expr = \"0.5 * (x1**2 + x2**2 + u**2)\"",
        "expr = \"[x2, u]\"",
        &[
            "phases.phase0.ode.outputs[0].expr",
            "one scalar expression",
            "rate_source",
        ],
    );
}
