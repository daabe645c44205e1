//! The brachistochrone on Gauss-Lobatto grids: Dymos' problem sizes, the known answer
//! t_f = 1.8016 s, and exact derivatives of the Gauss-Lobatto components.

use dymos::OptimalControlProblem;
use dymos::grid::{GridSpec, Transcription};
use dymos_model::HessianSource;
use dymos_nlp::{NlpSettings, Status};

use crate::common;
use common::brachistochrone::{self, BrachistochroneOde};

fn problem(grid: GridSpec) -> OptimalControlProblem {
    let p = brachistochrone::phase(
        BrachistochroneOde,
        grid,
        brachistochrone::min_time().duration(2.0),
    );
    brachistochrone::problem(p, 2.0, (5.0, 100.5))
}

fn gl(segments: usize, order: usize, compressed: bool) -> GridSpec {
    GridSpec::new(Transcription::GaussLobatto, segments, order).with_compressed(compressed)
}

/// Solve and check the known answer; returns the iteration count.
fn solve(grid: GridSpec, label: &str) -> usize {
    let mut oc = problem(grid);
    let r = oc
        .run_driver(
            dymos_nlp::default_solver().as_ref(),
            &NlpSettings::default(),
        )
        .unwrap();
    assert_eq!(r.status(), Status::Optimal, "{label}");
    assert_eq!(r.hessian, HessianSource::Exact, "{label}");
    let f = |n: &str| oc.final_value("phase0", n).unwrap();
    let tf = f("time");
    assert!((tf - 1.8016).abs() < 1e-3, "{label}: t_f = {tf}");
    assert!((f("x") - 10.0).abs() < 1e-9 && (f("y") - 5.0).abs() < 1e-9);
    assert!(
        (f("v") - 9.902).abs() < 1e-3 * 9.902,
        "{label}: v_f = {}",
        f("v")
    );
    let it = r.solution.iterations;
    assert!(it <= 20, "{label}: {it} iterations");
    eprintln!("{label}: t_f = {tf:.6}, {it} iterations");
    it
}

#[test]
fn counts_match_dymos() {
    // Dymos: Gauss-Lobatto 10x3 compressed has 50 design variables and 39 constraints
    // (30 defects + 9 control-rate continuity).
    let oc = problem(gl(10, 3, true));
    assert_eq!(oc.problem().nlp_size(), Some((50, 39)));
    // Uncompressed: 20 state values and 30 control values per variable, plus value and
    // state continuity at the 9 boundaries.
    let oc = problem(gl(10, 3, false));
    assert_eq!(
        oc.problem().nlp_size(),
        Some((18 + 18 + 19 + 30 + 1, 30 + 9 + 9 + 3 * 9))
    );
}

#[test]
fn partials_and_hessian_are_exact() {
    let mut oc = problem(gl(4, 5, true));
    let p = oc.problem_mut();
    p.run_model().unwrap();
    let c = p.check_partials(1e-6).unwrap();
    assert!(c.worst_rel() < 1e-5, "{c}");
    let (_, m) = p.nlp_size().unwrap();
    let lambda: Vec<f64> = (0..m).map(|k| 0.3 + 0.1 * (k % 7) as f64).collect();
    let h = p.check_hessian(1.0, &lambda, 1e-5).unwrap();
    assert!(h.max_rel_err < 1e-5, "Hessian error {}", h.max_rel_err);
}

#[test]
fn brachistochrone_10x3_compressed() {
    solve(gl(10, 3, true), "GL 10x3");
}

#[test]
fn brachistochrone_20x3_compressed() {
    solve(gl(20, 3, true), "GL 20x3");
}

#[test]
fn brachistochrone_5x5_compressed() {
    solve(gl(5, 5, true), "GL 5x5");
}

#[test]
fn brachistochrone_10x3_uncompressed() {
    solve(gl(10, 3, false), "GL 10x3 uncompressed");
}

#[test]
fn timeseries_has_every_node() {
    let mut oc = problem(gl(10, 3, true));
    oc.run_driver(
        dymos_nlp::default_solver().as_ref(),
        &NlpSettings::default(),
    )
    .unwrap();
    let t = oc.timeseries("phase0", "time").unwrap();
    assert_eq!(t.len(), 30);
    for name in ["x", "y", "v", "theta", "xdot", "vdot"] {
        assert_eq!(oc.timeseries("phase0", name).unwrap().len(), 30, "{name}");
    }
    // x is increasing along the optimal path, collocation nodes included.
    let x = oc.timeseries("phase0", "x").unwrap();
    assert!(x.windows(2).all(|w| w[1] >= w[0] - 1e-9), "{x:?}");
    // The collocation nodes (the middle of each 3-node segment) carry interpolated values
    // strictly between their segment's ends.
    for s in 0..10 {
        let k = 3 * s + 1;
        assert!(x[k] > x[k - 1] + 1e-6 && x[k] < x[k + 1] - 1e-6, "{x:?}");
    }
}
