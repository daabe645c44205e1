//! Issue 16's acceptance for a boundary balance under `solve_segments`: the shipped
//! cannonball with its descent on Radau with `solve_segments = "forward"` (the descent's
//! states solved by Newton from its initial values, which then depend on the duration) ends
//! at h = 0 through a boundary balance on the duration, and reaches the range of the same
//! file ended by a final boundary constraint on h within 1e-6 relative (Dymos allows a
//! balance with solved segments; one Newton solver on the phase converges both).

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

/// The shipped cannonball with the descent on 5 Radau segments of order 3 with
/// `solve_segments = "forward"`, its final height not fixed (it is solved), and `landing`
/// appended to the descent.
fn solved_descent(landing: &str) -> String {
    let text = std::fs::read_to_string(example("cannonball.toml")).unwrap();
    let text = text.replace(
        "transcription = \"gauss-lobatto\"\nsegments = 5\norder = 3",
        "transcription = \"radau\"\nsegments = 5\norder = 3\nsolve_segments = \"forward\"",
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
// Failed (RestorationFailed, the balance form) until the phase Newton restored its last
// solution on a failed solve (NewtonOptions::restore_on_failure).
fn cannonball_landing_by_balance_under_solve_segments_matches_the_constraint() {
    let by_constraint = range(&solved_descent(
        "[[phase.boundary_constraints]]\nname = \"h\"\nloc = \"final\"\nequals = 0.0\nref = 1000.0",
    ));
    let by_balance = range(&solved_descent(
        "[[phase.boundary_balances]]\nparam = \"t_duration\"\nname = \"h\"\ntarget = 0.0\nloc = \"final\"",
    ));
    eprintln!("solve_segments descent: balance {by_balance} m, constraint {by_constraint} m");
    assert!(
        (by_balance / by_constraint - 1.0).abs() < 1e-6,
        "balance {by_balance}, constraint {by_constraint}"
    );
    // Near the known answer (known-answers.md: 3183.25 m at 1e-2).
    assert!((by_balance / 3183.25 - 1.0).abs() < 1e-2, "{by_balance}");
}
