//! The Birkhoff transcription (Dymos' `Birkhoff(num_nodes, grid_type)`) on the known answers of
//! /work/shared/reference/known-answers.md: the brachistochrone's t_f = 1.801603 s (Dymos'
//! documented value, 1.8016 to the four digits the acceptance asks), on LGL and CGL nodes;
//! the minimum-time climb's 318-327 s (Dymos' documented range for its 100-node Birkhoff run
//! lies inside it); and the coloring of the total Jacobian, whose number of colors does not
//! grow with the number of nodes.

use dymos::grid::{BirkhoffNodes, GridSpec};
use dymos::{DymosError, OptimalControlProblem, SimStatus, SimulateOptions};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone::problem;

fn solve(p: &mut OptimalControlProblem) -> f64 {
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    p.final_value("phase0", "time").unwrap()
}

fn brachistochrone(grid: GridSpec) -> f64 {
    let mut p = problem(grid, DerivMode::Auto).unwrap();
    solve(&mut p)
}

#[test]
fn brachistochrone_on_25_50_and_100_lgl_nodes() {
    for n in [25, 50, 100] {
        let t_f = brachistochrone(GridSpec::birkhoff(n));
        eprintln!("Birkhoff LGL {n} nodes: t_f = {t_f:.9}");
        assert!((t_f - 1.801603).abs() < 1e-6, "{n} nodes: t_f = {t_f}");
    }
}

#[test]
fn brachistochrone_on_cgl_nodes() {
    for n in [25, 50] {
        let t_f = brachistochrone(GridSpec::birkhoff(n).with_birkhoff_nodes(BirkhoffNodes::Cgl));
        eprintln!("Birkhoff CGL {n} nodes: t_f = {t_f:.9}");
        assert!((t_f - 1.801603).abs() < 1e-6, "{n} nodes: t_f = {t_f}");
    }
}

#[test]
fn colors_do_not_grow_with_the_number_of_nodes() {
    let mut counts = Vec::new();
    for n in [25, 50, 100, 200, 400] {
        let p = problem(GridSpec::birkhoff(n), DerivMode::Auto).unwrap();
        let (fwd, rev) = p.problem().colors().unwrap();
        eprintln!("Birkhoff {n} nodes: {fwd} forward + {rev} reverse colors");
        counts.push(fwd + rev);
    }
    assert!(counts.iter().all(|&c| c == counts[0]), "colors {counts:?}");
}

/// Several Birkhoff segments (each integrating from its own first node, states continuous
/// across the boundaries): 2 x 20, 3 x 15 and 4 x 12 LGL nodes, compressed (one shared state
/// value per boundary) and uncompressed (a continuity constraint per boundary), and CGL.
#[test]
fn brachistochrone_on_several_segments() {
    for (segs, k, compressed, nodes) in [
        (2, 20, true, BirkhoffNodes::Lgl),
        (3, 15, true, BirkhoffNodes::Lgl),
        (4, 12, true, BirkhoffNodes::Lgl),
        (3, 15, false, BirkhoffNodes::Lgl),
        (4, 12, true, BirkhoffNodes::Cgl),
    ] {
        let g = GridSpec::birkhoff_segments(segs, k)
            .with_birkhoff_nodes(nodes)
            .with_compressed(compressed);
        let mut p = problem(g, DerivMode::Auto).unwrap();
        let t_f = solve(&mut p);
        // the states at the two nodes of every boundary agree
        for s in ["x", "y", "v"] {
            let x = p.timeseries("phase0", s).unwrap();
            for b in 1..segs {
                let (end, start) = (b * k - 1, b * k);
                assert!(
                    (x[end] - x[start]).abs() <= 1e-9 * x[end].abs().max(1.0),
                    "{s} at boundary {b}: {} vs {}",
                    x[end],
                    x[start]
                );
            }
        }
        eprintln!("Birkhoff {segs} x {k} {nodes:?} compressed={compressed}: t_f = {t_f:.9}");
        assert!((t_f - 1.801603).abs() < 1e-5, "{segs} x {k}: t_f = {t_f}");
    }
}

/// The colors of the total Jacobian stop growing as segments are added: the same at 40 and
/// 160 segments of 10 nodes (400 and 1,600 nodes), no more at 10 (the greedy coloring finds
/// fewer on few segments: 5 colors at 4 segments, 6 at 10, 7 at 16, 40, 64 and 160).
#[test]
fn colors_do_not_grow_with_the_number_of_segments() {
    let mut counts = Vec::new();
    for segs in [10, 40, 160] {
        let p = problem(GridSpec::birkhoff_segments(segs, 10), DerivMode::Auto).unwrap();
        let (fwd, rev) = p.problem().colors().unwrap();
        eprintln!("Birkhoff {segs} x 10 nodes: {fwd} forward + {rev} reverse colors");
        counts.push(fwd + rev);
    }
    assert!(
        counts[1] == counts[2] && counts[0] <= counts[1],
        "colors {counts:?}"
    );
}

#[test]
fn min_time_climb_on_100_lgl_nodes() {
    let mut oc =
        dymos_problems::min_time_climb::problem(GridSpec::birkhoff(100), DerivMode::Auto).unwrap();
    let r = oc
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.status(), Status::Optimal, "{:?}", r.solution.message);
    let f = |n: &str| oc.final_value("phase0", n).unwrap();
    let t_f = f("time");
    eprintln!(
        "min time climb, Birkhoff 100 LGL nodes: t_f = {t_f:.3} s, {} iterations",
        r.solution.iterations
    );
    // known-answers.md: accept 318-327 s (Dymos 1.15.1 on this data: 325.26 s GL, 324.65 s Radau)
    assert!(t_f > 318.0 && t_f < 327.0, "t_f = {t_f}");
    assert!((f("h") - 20_000.0).abs() <= 1e-6 * 20_000.0);
    assert!((f("mach") - 1.0).abs() <= 1e-6);
    assert!(f("gam").abs() <= 1e-6);
}

/// The explicit simulation integrates the ODE with the Birkhoff solution's controls (the
/// Lagrange interpolant through the 50 LGL nodes; on 4 segments of 15 nodes, each
/// segment's) and lands on its final states: to 1e-6 relative with the integrator at
/// rtol = atol = 1e-8 (the grid's own error is far smaller).
#[test]
fn simulation_of_the_birkhoff_brachistochrone_matches_the_solution() {
    for grid in [GridSpec::birkhoff(50), GridSpec::birkhoff_segments(4, 15)] {
        simulation_matches(grid);
    }
}

fn simulation_matches(grid: GridSpec) {
    let mut p = problem(grid, DerivMode::Auto).unwrap();
    solve(&mut p);
    let opts = SimulateOptions {
        rtol: 1e-8,
        atol: 1e-8,
        ..SimulateOptions::default()
    };
    let sim = p.simulate(&opts).unwrap();
    let ph = &sim.phases[0];
    assert_eq!(ph.status, SimStatus::Completed);
    eprintln!("simulation max error {:e}", sim.max_error());
    assert!(sim.max_error() < 1e-6, "{:?}", ph.max_error);
    let x = &ph.states.iter().find(|s| s.0 == "x").unwrap().1;
    assert!((x.last().unwrap() - 10.0).abs() < 1e-6);
}

/// Options the Birkhoff transcription does not implement are refused by name.
#[test]
fn unsupported_options_are_refused_naming_the_phase_the_option_and_birkhoff() {
    let mut ph = dymos_problems::brachistochrone::phase(GridSpec::birkhoff(20));
    ph.add_polynomial_control("k", dymos::PolynomialControlOptions::new(2));
    let mut traj = dymos::Trajectory::new();
    traj.add_phase(ph);
    let e = OptimalControlProblem::new(traj, DerivMode::Auto)
        .err()
        .expect("refused");
    let msg = e.to_string();
    assert!(
        matches!(e, DymosError::UnsupportedByTranscription { .. }),
        "{msg}"
    );
    assert!(
        msg.contains("phase0")
            && msg.contains("polynomial control 'k'")
            && msg.contains("Birkhoff"),
        "{msg}"
    );

    let mut p = problem(GridSpec::birkhoff(20), DerivMode::Auto).unwrap();
    solve(&mut p);
    let Err(e) = p.costates("phase0") else {
        panic!("costates under Birkhoff must be refused")
    };
    assert!(
        matches!(e, DymosError::UnsupportedByTranscription { .. }),
        "{e}"
    );
    assert!(
        e.to_string().contains("costate") && e.to_string().contains("Birkhoff"),
        "{e}"
    );
    let Err(e) = dymos::refine::refine(
        &mut p,
        |q| {
            q.run_driver(&*default_solver(), &NlpSettings::default())
                .map(|r| (&r).into())
        },
        &dymos::refine::RefineOptions::default(),
    ) else {
        panic!("refinement under Birkhoff must be refused")
    };
    assert!(
        matches!(e, DymosError::UnsupportedByTranscription { .. }),
        "{e}"
    );
    assert!(
        e.to_string().contains("refine") && e.to_string().contains("Birkhoff"),
        "{e}"
    );
}
