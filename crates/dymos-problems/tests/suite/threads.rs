//! Threads inside one solve (issue 19, "inside one large solve"): the same problem solved
//! with its evaluations split over two threads and serially gives the same bits, the
//! objective, the iteration count and every entry of the solution; and the split did
//! happen (the process's split counter moved), so the comparison is not of two serial runs.
//!
//! The grids are mid-size, with the split threshold lowered by the option
//! (`Parallelism::min_nodes`) so that the dual-number ODE, its partials and Hessian and the
//! colored solves of the totals and of `Z` all split.

use dymos::grid::{GridSpec, Transcription};
use dymos_model::{DerivMode, DriverResult, Parallelism, Threads, parallel};
use dymos_nlp::{NlpSettings, Status, default_solver};

fn solve(mut oc: dymos::OptimalControlProblem, p: Parallelism) -> DriverResult {
    oc.problem_mut().set_parallelism(p);
    let r = oc
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal, "{}", r.solution.message);
    r
}

/// Serial and on two threads (threshold `min_nodes`): the same bits, and threads used.
fn same_bits(build: impl Fn() -> dymos::OptimalControlProblem, min_nodes: usize) {
    let serial = solve(build(), Parallelism::serial());
    let before = parallel::split_count();
    let two = Parallelism::new()
        .threads(Threads::from_count(2))
        .min_nodes(min_nodes);
    let threaded = solve(build(), two);
    assert!(
        parallel::split_count() > before,
        "the threaded solve split nothing (threshold {min_nodes})"
    );
    assert_eq!(
        threaded.solution.iterations, serial.solution.iterations,
        "iterations"
    );
    assert_eq!(
        threaded.objective.to_bits(),
        serial.objective.to_bits(),
        "objective {} vs {}",
        threaded.objective,
        serial.objective
    );
    assert_eq!(threaded.solution.x.len(), serial.solution.x.len());
    for (k, (a, b)) in threaded
        .solution
        .x
        .iter()
        .zip(&serial.solution.x)
        .enumerate()
    {
        assert_eq!(a.to_bits(), b.to_bits(), "x[{k}]: {a} vs {b}");
    }
    for (k, (a, b)) in threaded
        .solution
        .lambda
        .iter()
        .zip(&serial.solution.lambda)
        .enumerate()
    {
        assert_eq!(a.to_bits(), b.to_bits(), "lambda[{k}]: {a} vs {b}");
    }
}

/// The minimum-time climb (tables, atmosphere, a heavy ODE), Gauss-Lobatto 30x3: its two
/// ODE components (61 state-discretization and 30 collocation nodes) split from 20 nodes.
#[test]
fn min_time_climb_on_two_threads_is_bit_identical_to_serial() {
    let build = || {
        dymos_problems::min_time_climb::problem(
            GridSpec::new(Transcription::GaussLobatto, 30, 3),
            DerivMode::Auto,
        )
        .unwrap()
    };
    same_bits(build, 20);
}

/// The brachistochrone, Radau 100x3 (400 nodes), split from 50 nodes.
#[test]
fn brachistochrone_on_two_threads_is_bit_identical_to_serial() {
    let build = || {
        dymos_problems::brachistochrone::problem(
            GridSpec::new(Transcription::Radau, 100, 3),
            DerivMode::Auto,
        )
        .unwrap()
    };
    same_bits(build, 50);
}
