//! The library's restart from a recorded solution ([`dymos::run::apply_restart`]): the
//! recorded timeseries, interpolated by time onto the current grid, become the guess.

use dymos::run::{RestartGuess, apply_restart};
use dymos_problems::RunOptions;
use dymos_problems::brachistochrone::{grid_from, problem};

fn oc(segments: usize) -> dymos::OptimalControlProblem {
    let mut o = RunOptions::default();
    o.extra.insert("segments".into(), segments.to_string());
    problem(grid_from(&o).unwrap(), o.deriv_mode).unwrap()
}

#[test]
fn a_recorded_guess_lands_on_a_finer_grid_by_time() {
    // The 10-segment problem's own guess: straight lines over t in [0, 2].
    let mut coarse = oc(10);
    coarse.problem_mut().run_model().unwrap();
    let guess = RestartGuess {
        columns: coarse.timeseries_table().unwrap(),
    };
    let mut fine = oc(20);
    fine.set_time("phase0", 0.5, 7.0).unwrap();
    assert_eq!(apply_restart(&mut fine, &guess).unwrap(), 4);
    // The node times are computed by the model from the (restarted) time span.
    fine.problem_mut().run_model().unwrap();
    let t = fine.timeseries("phase0", "time").unwrap();
    let x = fine.timeseries("phase0", "x").unwrap();
    let th = fine.timeseries("phase0", "theta").unwrap();
    assert!(t.len() > guess.columns[0].1.len());
    assert!(t[0].abs() < 1e-12 && (t[t.len() - 1] - 2.0).abs() < 1e-12);
    for k in 0..t.len() {
        assert!((x[k] - 5.0 * t[k]).abs() < 1e-9, "x at t = {}", t[k]);
        let want = 5.0 + (100.5 - 5.0) * t[k] / 2.0;
        assert!((th[k] - want).abs() < 1e-9, "theta at t = {}", t[k]);
    }
}

#[test]
fn a_missing_column_is_an_error_naming_it() {
    let mut solved = oc(10);
    solved.problem_mut().run_model().unwrap();
    let mut cols = solved.timeseries_table().unwrap();
    cols.retain(|(n, _)| n != "phase0.v");
    let e = apply_restart(&mut oc(10), &RestartGuess { columns: cols }).unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("phase0") && msg.contains("'phase0.v'"),
        "{msg}"
    );
    let e = apply_restart(&mut oc(10), &RestartGuess::default()).unwrap_err();
    assert!(e.to_string().contains("no time column"), "{e}");
}
