//! The malformed-file suite, part 2: files of the right form that mean something
//! impossible (a rate source naming nothing, unknown names and syntax errors in
//! expressions, tables that cannot be read, linkages to phases that do not exist, names
//! declared twice, wrong guesses, bad overrides, ...), put into the shipped examples. Each
//! error names the file, the line of the mistake and the offending key or name. 23 cases.

use crate::common;
use common::*;

const B: &str = "brachistochrone.toml";
const C: &str = "cannonball.toml";

/// Put `to` in place of `from` in example `name`; the error names the file, the line
/// where `to` now is, and `parts`.
fn case_in(name: &str, from: &str, to: &str, parts: &[&str]) -> String {
    let text = mutate(&example_text(name), from, to);
    let e = refused(name, &text, &[]);
    names(&e, name, line_of(&text, to.trim()), parts)
}

#[test]
fn a_rate_source_naming_nothing_gets_the_nearest_output() {
    case_in(
        B,
        "rate_source = \"xdot\"",
        "rate_source = \"xdto\"",
        &[
            "phases.phase0.states.x.rate_source",
            "xdto",
            "did you mean 'xdot'",
        ],
    );
}

#[test]
fn an_unknown_name_in_an_expression_points_at_it() {
    let text = mutate(&example_text(B), "v * sin(theta)", "v * sin(thetta)");
    let e = refused(B, &text, &[]);
    let line = line_of(&text, "thetta");
    let msg = names(
        &e,
        B,
        line,
        &["phases.phase0.ode.outputs[0].expr", "thetta"],
    );
    // The column is the name's own, in the file.
    let row = text.lines().nth(line - 1).expect("the line");
    let col = row[..row.find("thetta").expect("on the line")]
        .chars()
        .count()
        + 1;
    assert!(msg.contains(&format!("{B}:{line}:{col}:")), "{msg}");
}

#[test]
fn a_syntax_error_in_an_expression_is_positioned() {
    case_in(
        B,
        "\"-v * cos(theta)\"",
        "\"-v * cos(theta\"",
        &["phases.phase0.ode.outputs[1].expr"],
    );
}

#[test]
fn a_function_with_the_wrong_number_of_arguments_is_named() {
    case_in(
        B,
        "\"g * cos(theta)\"",
        "\"g * cos(theta, v)\"",
        &["phases.phase0.ode.outputs[2].expr", "cos"],
    );
}

#[test]
fn a_missing_table_file_is_named() {
    case_in(
        C,
        "us1976_atmosphere_dymos.csv\"",
        "no_such_atmosphere.csv\"",
        &["tables.rho_table.file", "no_such_atmosphere.csv"],
    );
}

#[test]
fn a_bad_csv_is_named_with_its_cell() {
    let dir = std::env::temp_dir().join(format!("dymos-file-csv-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch");
    let csv = dir.join("bad.csv");
    std::fs::write(&csv, "alt_ft,rho\n0,1.2\n1000,abc\n2000,1.0\n").expect("write");
    let text = mutate(
        &example_text(C),
        "file = \"../../crates/dymos-components/data/us1976_atmosphere_dymos.csv\"\ninputs = [\"alt_ft\"]\noutput = \"rho_slug_per_ft3\"",
        &format!(
            "file = \"{}\"\ninputs = [\"alt_ft\"]\noutput = \"rho\"",
            csv.display()
        ),
    );
    let e = refused(C, &text, &[]);
    names(
        &e,
        C,
        line_of(&text, "bad.csv"),
        &["tables.rho_table.file", "abc", "line 3"],
    );
}

#[test]
fn a_table_column_that_does_not_exist_is_named() {
    case_in(
        C,
        "output = \"rho_slug_per_ft3\"",
        "output = \"rho_slug_per_ft\"",
        &[
            "tables.rho_table",
            "rho_slug_per_ft",
            "did you mean 'rho_slug_per_ft3'",
        ],
    );
}

#[test]
fn a_linkage_to_an_unknown_phase_is_named() {
    case_in(
        C,
        "phases = [\"ascent\", \"descent\"]",
        "phases = [\"ascent\", \"decent\"]",
        &["linkage[0].phases[1]", "decent", "did you mean 'descent'"],
    );
}

#[test]
fn a_linkage_end_that_is_not_phase_dot_variable_is_refused() {
    case_in(
        C,
        "phases = [\"ascent\", \"descent\"]\nvars = [\"*\"]",
        "a = \"ascent\"\nb = \"descent.h@initial\"",
        &["linkage[0].a", "PHASE.VARIABLE"],
    );
}

#[test]
fn two_phases_of_one_name_are_refused() {
    let text = mutate(&example_text(C), "name = \"descent\"", "name = \"ascent\"");
    let e = refused(C, &text, &[]);
    let second = text
        .match_indices("name = \"ascent\"")
        .nth(1)
        .expect("twice")
        .0;
    let line = text[..second].matches('\n').count() + 1;
    names(&e, C, line, &["phases.ascent.name", "declared twice"]);
}

#[test]
fn a_name_used_as_state_and_control_is_refused() {
    let text = mutate(
        &example_text(B),
        "[phase.parameters.g]",
        "[phase.controls.x]\nunits = \"m\"\n\n[phase.parameters.g]",
    );
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "[phase.controls.x]"),
        &["phases.phase0.controls.x", "declared twice"],
    );
}

#[test]
fn a_guess_of_three_ends_is_refused() {
    case_in(
        B,
        "guess = [0.0, 10.0]",
        "guess = [0.0, 5.0, 10.0]",
        &["phases.phase0.states.x.guess", "two end values"],
    );
}

#[test]
fn a_constraint_on_an_unknown_name_gets_the_nearest() {
    case_in(
        C,
        "name = \"ke\"\nloc",
        "name = \"kee\"\nloc",
        &[
            "phases.ascent.boundary_constraints[0].name",
            "did you mean 'ke'",
        ],
    );
}

#[test]
fn a_boundary_constraint_without_loc_is_refused() {
    let text = mutate(&example_text(C), "loc = \"initial\"\n", "");
    let e = refused(C, &text, &[]);
    names(
        &e,
        C,
        line_of(&text, "[[phase.boundary_constraints]]"),
        &["phases.ascent.boundary_constraints[0]", "loc"],
    );
}

#[test]
fn equals_with_bounds_is_refused() {
    case_in(
        C,
        "lower = 0.0\nupper = 4e5",
        "equals = 1.0\nupper = 4e5",
        &[
            "phases.ascent.boundary_constraints[0].equals",
            "either equals or lower/upper",
        ],
    );
}

#[test]
fn an_objective_of_an_unknown_phase_is_refused() {
    case_in(
        B,
        "name = \"phase0.time\"",
        "name = \"phase1.time\"",
        &["objective.name", "phase1.time"],
    );
}

#[test]
fn an_unknown_design_source_gets_the_nearest_output() {
    case_in(
        C,
        "source = \"mass\"",
        "source = \"mas\"",
        &["trajectory.parameters.m.source", "did you mean 'mass'"],
    );
}

#[test]
fn an_unknown_backend_is_named() {
    let text = example_text(B) + "\n[solver]\nbackend = \"ipopz\"\n";
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "backend = \"ipopz\""),
        &["solver.backend", "ipopz"],
    );
}

#[test]
fn an_unknown_refinement_method_is_named() {
    let text = example_text(B) + "\n[refine]\nmethod = \"hq\"\n";
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "method = \"hq\""),
        &["refine.method", "hq"],
    );
}

#[test]
fn a_fixed_parameter_with_a_path_constraint_is_refused_by_the_phase_api_at_its_key() {
    let text = example_text(B).replace(
        "[objective]",
        "[[phase.path_constraints]]\nname = \"g\"\nupper = 10.0\n\n[objective]",
    );
    let e = refused(B, &text, &[]);
    names(
        &e,
        B,
        line_of(&text, "[phase.parameters.g]"),
        &["phases.phase0.parameters.g", "fixed parameter"],
    );
}

#[test]
fn an_override_of_an_unknown_key_is_named() {
    let e = refused(B, &example_text(B), &["phases.phase0.segmnts=5"]);
    let msg = e.to_string();
    assert!(
        msg.contains(B)
            && msg.contains("--set phases.phase0.segmnts=5")
            && msg.contains("did you mean 'segments'"),
        "{msg}"
    );
}

#[test]
fn an_override_of_an_unknown_phase_is_named() {
    let e = refused(B, &example_text(B), &["phases.phase9.segments=5"]);
    let msg = e.to_string();
    assert!(
        msg.contains("phase9") && msg.contains("did you mean 'phase0'"),
        "{msg}"
    );
}

#[test]
fn per_phase_targets_on_a_phase_parameter_are_refused() {
    case_in(
        B,
        "opt = false",
        "targets = { phase0 = [\"g\"] }\nopt = false",
        &["phases.phase0.parameters.g.targets", "trajectory parameter"],
    );
}
