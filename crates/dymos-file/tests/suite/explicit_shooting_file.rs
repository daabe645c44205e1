//! A problem file under `transcription = "explicit-shooting"`: the shipped brachistochrone,
//! with its final x and y as boundary constraints (a shooting phase's final state is
//! integrated, not a design value), reaches t_f = 1.801603 s (known-answers.md); the
//! shooting keys on a collocation phase are refused at their key.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

/// The shipped brachistochrone under explicit shooting.
fn shooting_text(method: &str) -> String {
    let text = std::fs::read_to_string(example("brachistochrone.toml")).unwrap();
    let text = text.replace(
        "transcription = \"radau\"",
        &format!("transcription = \"explicit-shooting\"\nsteps = 10\nmethod = \"{method}\""),
    );
    let text = text.replace("fix_final = true\n", "");
    let (head, objective) = text.split_at(text.find("[objective]").unwrap());
    format!(
        "{head}[[phase.boundary_constraints]]\nname = \"x\"\nloc = \"final\"\nequals = 10.0\n\n\
         [[phase.boundary_constraints]]\nname = \"y\"\nloc = \"final\"\nequals = 5.0\n\n{objective}"
    )
}

#[test]
fn brachistochrone_file_under_explicit_shooting() {
    let f = ProblemFile::parse(&shooting_text("rk4"), &example("brachistochrone.toml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    assert!(
        f.describe()[0].contains("explicit-shooting"),
        "{:?}",
        f.describe()
    );
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let r = dymos::run_problem(&mut oc, &f.run_settings().unwrap()).unwrap();
    assert!(r.status.is_success(), "{}", r.status);
    let tf = oc.final_value("phase0", "time").unwrap();
    assert!((tf - 1.801603).abs() < 1e-4, "t_f = {tf}");
    // 10 segments of 10 steps: 11 step points each.
    assert_eq!(oc.timeseries("phase0", "time").unwrap().len(), 110);
}

#[test]
fn shooting_keys_on_a_collocation_phase_are_refused() {
    let text = std::fs::read_to_string(example("brachistochrone.toml")).unwrap();
    for (key, line) in [("steps", "steps = 20"), ("method", "method = \"rk3\"")] {
        let bad = text.replace("segments = 10\n", &format!("segments = 10\n{line}\n"));
        let e = ProblemFile::parse(&bad, &example("brachistochrone.toml"), &[])
            .err()
            .unwrap_or_else(|| panic!("{key} under radau was accepted"))
            .to_string();
        assert!(e.contains(key) && e.contains("explicit-shooting"), "{e}");
    }
    let zero = shooting_text("rk4").replace("steps = 10", "steps = 0");
    let e = ProblemFile::parse(&zero, &example("brachistochrone.toml"), &[])
        .err()
        .expect("steps = 0 refused")
        .to_string();
    assert!(e.contains("steps") && e.contains("at least 1"), "{e}");
}
