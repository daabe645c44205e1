//! `solve_segments` in a problem file (Dymos' option of that name): the shipped
//! brachistochrone with the key on the phase (its final x and y then boundary constraints,
//! since forward solves the final values) or on one state reaches t_f = 1.801603 s
//! (known-answers.md) with fewer optimizer variables; a fixed final value under forward is
//! refused naming the state and the option.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

/// The shipped brachistochrone solved forward on the phase: `fix_final` on x and y becomes
/// final boundary constraints.
fn forward_text() -> String {
    let text = example_text("brachistochrone.toml");
    let text = text.replace("order = 3\n", "order = 3\nsolve_segments = \"forward\"\n");
    let text = text.replace("fix_final = true\n", "");
    let (head, objective) = text.split_at(text.find("[objective]").unwrap());
    format!(
        "{head}[[phase.boundary_constraints]]\nname = \"x\"\nloc = \"final\"\nequals = 10.0\n\n\
         [[phase.boundary_constraints]]\nname = \"y\"\nloc = \"final\"\nequals = 5.0\n\n{objective}"
    )
}

fn solve(text: &str) -> (f64, usize) {
    let f = ProblemFile::parse(text, &example("brachistochrone.toml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let n = oc.problem().nlp_size().unwrap().0;
    let r = dymos::run_problem(&mut oc, &f.run_settings().unwrap()).unwrap();
    assert!(r.status.is_success(), "{}", r.status);
    (oc.final_value("phase0", "time").unwrap(), n)
}

#[test]
fn brachistochrone_file_with_solve_segments() {
    // On the phase: the optimizer keeps the duration and the 30 control values only.
    let (tf, n) = solve(&forward_text());
    assert!((tf - 1.801603).abs() < 1e-6, "t_f = {tf}");
    assert_eq!(n, 31);
    // On one state (v): its 30 free values leave the optimizer (119 on the plain grid).
    let text = example_text("brachistochrone.toml").replace(
        "rate_source = \"vdot\"\n",
        "rate_source = \"vdot\"\nsolve_segments = \"forward\"\n",
    );
    let (tf, n) = solve(&text);
    assert!((tf - 1.801603).abs() < 1e-6, "t_f = {tf}");
    assert_eq!(n, 119 - 30);
}

#[test]
fn a_fixed_final_value_under_forward_is_refused() {
    let text = example_text("brachistochrone.toml")
        .replace("order = 3\n", "order = 3\nsolve_segments = \"forward\"\n");
    let f = ProblemFile::parse(&text, &example("brachistochrone.toml"), &[]).unwrap();
    let e = f.pose(DerivMode::Auto).err().expect("refused").to_string();
    assert!(
        e.contains("fix_final") && e.contains("'x'") && e.contains("solve_segments forward"),
        "{e}"
    );
    let bad = text.replace(
        "solve_segments = \"forward\"",
        "solve_segments = \"sideways\"",
    );
    let e = ProblemFile::parse(&bad, &example("brachistochrone.toml"), &[])
        .err()
        .expect("an unknown direction refused")
        .to_string();
    assert!(e.contains("solve_segments") && e.contains("forward"), "{e}");
}
