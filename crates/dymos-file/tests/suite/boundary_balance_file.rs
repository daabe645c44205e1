//! `[[phase.boundary_balances]]`: the shipped cannonball with its descent under explicit
//! shooting ends at h = 0 through a boundary balance on the duration, and reaches the
//! range of the same file with a final boundary constraint on h (within 1e-6); a balance
//! under a collocation transcription is refused.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

/// The shipped cannonball with the descent under explicit shooting (5 segments of 2 LGL
/// control nodes, 10 RK4 steps), its final height not fixed, and `landing` appended to the
/// descent.
fn shooting_descent(landing: &str) -> String {
    let text = std::fs::read_to_string(example("cannonball.toml")).unwrap();
    let text = text.replace(
        "transcription = \"gauss-lobatto\"\nsegments = 5\norder = 3",
        "transcription = \"explicit-shooting\"\nsegments = 5\norder = 2\nsteps = 10",
    );
    let text = text.replace(
        "fix_final = true\nref = 1000.0\nguess = [100.0, 0.0]",
        "ref = 1000.0\nguess = [100.0, 0.0]",
    );
    let (head, tail) = text.split_at(text.find("# The descent starts").unwrap());
    format!("{head}{landing}\n\n{tail}")
}

fn range(text: &str) -> f64 {
    let f = ProblemFile::parse(text, &example("cannonball.toml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let mut settings = f.run_settings().unwrap();
    settings.nlp.tol = 1e-10;
    let r = dymos::run_problem(&mut oc, &settings).unwrap();
    assert!(r.status.is_success(), "{}", r.status);
    let h = oc.final_value("descent", "h").unwrap();
    assert!(h.abs() < 1e-7, "h_f = {h}");
    oc.final_value("descent", "r").unwrap()
}

#[test]
fn cannonball_file_landing_by_balance_matches_the_constraint() {
    let by_constraint = range(&shooting_descent(
        "[[phase.boundary_constraints]]\nname = \"h\"\nloc = \"final\"\nequals = 0.0\nref = 1000.0",
    ));
    let by_balance = range(&shooting_descent(
        "[[phase.boundary_balances]]\nparam = \"t_duration\"\nname = \"h\"\ntarget = 0.0\nloc = \"final\"",
    ));
    assert!(
        (by_balance / by_constraint - 1.0).abs() < 1e-6,
        "balance {by_balance}, constraint {by_constraint}"
    );
    assert!((by_balance / 3183.25 - 1.0).abs() < 1e-2, "{by_balance}");
}

#[test]
fn a_balance_under_collocation_is_refused() {
    let text = std::fs::read_to_string(example("cannonball.toml")).unwrap();
    let (head, tail) = text.split_at(text.find("# The descent starts").unwrap());
    let text = format!(
        "{head}[[phase.boundary_balances]]\nparam = \"t_duration\"\nname = \"h\"\n\n{tail}"
    );
    let f = ProblemFile::parse(&text, &example("cannonball.toml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let e = f.pose(DerivMode::Auto).err().expect("refused").to_string();
    assert!(
        e.contains("boundary balance") && e.contains("Gauss-Lobatto") && e.contains("descent"),
        "{e}"
    );
}
