//! The memory estimate and the refusal of a problem that cannot fit (issue 14): a problem
//! above the limit is refused at build, before transcription, with the phase, its grid,
//! the estimate, the limit and the fix; a normal problem is not refused.

use dymos::grid::GridSpec;
use dymos::memory::{self, MemoryLimit, parse_bytes};
use dymos::{DymosError, ProblemBuilder, Trajectory};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, Status, default_solver};
use dymos_problems::brachistochrone;

fn trajectory(grid: GridSpec) -> Trajectory {
    let mut traj = Trajectory::new();
    traj.add_phase(brachistochrone::phase(grid));
    traj
}

fn build(grid: GridSpec, limit: MemoryLimit) -> Result<dymos::OptimalControlProblem, DymosError> {
    let mut b = ProblemBuilder::new(trajectory(grid));
    b.memory_limit(limit);
    b.build(DerivMode::Auto)
}

#[test]
fn a_problem_above_the_limit_is_refused_naming_phase_grid_estimate_limit_and_fix() {
    // The 10 x 3 brachistochrone needs far more than 1 MiB (the process alone does).
    let err = build(GridSpec::radau(10, 3), MemoryLimit::Bytes(1 << 20))
        .err()
        .expect("refused");
    let DymosError::TooLarge {
        phase, grid, nodes, ..
    } = &err
    else {
        panic!("expected TooLarge, got {err}");
    };
    assert_eq!(phase, "phase0");
    assert_eq!(grid, "Radau, 10 segments x order 3");
    // Radau order 3: 3 LGR nodes and the segment's end, per segment.
    assert_eq!(*nodes, 40);
    let msg = err.to_string();
    for part in [
        "phase 'phase0'",
        "Radau, 10 segments x order 3",
        "needs an estimated",
        "1 MiB (the limit set by ProblemBuilder::memory_limit)",
        "fewer segments",
        "lower order",
        "refinement",
        "DYMOS_MEMORY_LIMIT",
    ] {
        assert!(msg.contains(part), "'{part}' missing from: {msg}");
    }
}

#[test]
fn a_200000_segment_grid_is_refused_before_it_is_transcribed() {
    // 800,000 nodes: the estimate is many GiB, so a 2 GiB limit refuses it. Transcribing
    // and setting it up would take minutes and more than the limit; the refusal comes from
    // the grid alone (BENCHMARKS.md: 0.45 s through the CLI).
    let err = build(GridSpec::radau(200_000, 3), MemoryLimit::Bytes(2 << 30))
        .err()
        .expect("refused");
    assert!(
        matches!(&err, DymosError::TooLarge { phase, nodes: 800_000, .. } if phase == "phase0"),
        "{err}"
    );
    assert!(
        err.to_string().contains("Radau, 200000 segments x order 3"),
        "{err}"
    );
}

#[test]
fn a_normal_problem_is_not_refused() {
    // The default limit (DYMOS_MEMORY_LIMIT, else the memory available now) and an
    // explicit generous one both let the 10 x 3 problem through, and it solves.
    let mut p = build(GridSpec::radau(10, 3), MemoryLimit::Default).expect("not refused");
    build(GridSpec::radau(10, 3), MemoryLimit::Bytes(1 << 40)).expect("not refused");
    p.set_time("phase0", 0.0, 2.0).unwrap();
    p.set_linear_guess("phase0", "x", &[0.0], &[10.0]).unwrap();
    p.set_linear_guess("phase0", "y", &[10.0], &[5.0]).unwrap();
    p.set_linear_guess("phase0", "v", &[0.0], &[9.9]).unwrap();
    p.set_linear_guess("phase0", "theta", &[5.0], &[100.5])
        .unwrap();
    let r = p
        .run_driver(&*default_solver(), &NlpSettings::default())
        .unwrap();
    assert_eq!(r.solution.status, Status::Optimal);
    let t_f = p.final_value("phase0", "time").unwrap();
    assert!((t_f - 1.8016).abs() < 1e-3, "t_f = {t_f}");
}

#[test]
fn the_estimate_grows_linearly_with_the_segments() {
    // Twice the segments, twice the nodes: the per-phase estimate doubles exactly (the
    // model is linear in nodes at a fixed order), and a higher order at the same nodes
    // costs more (denser segment blocks).
    let e = |g: GridSpec| memory::estimate(&trajectory(g)).unwrap().phases[0].clone();
    let (a, b) = (e(GridSpec::radau(1000, 3)), e(GridSpec::radau(2000, 3)));
    assert_eq!((a.nodes, b.nodes), (4000, 8000));
    assert_eq!(b.bytes, 2 * a.bytes);
    let high = e(GridSpec::radau(400, 9));
    assert_eq!(high.nodes, 4000);
    assert!(high.bytes > a.bytes, "{} <= {}", high.bytes, a.bytes);
    // How close the estimate comes to measured peaks is a benchmark, not a test
    // (BENCHMARKS.md, "Set-up at scale").
}

#[test]
fn limits_are_read_as_sizes() {
    assert_eq!(parse_bytes("8G"), Some(Some(8 << 30)));
    assert_eq!(parse_bytes("512MiB"), Some(Some(512 << 20)));
    assert_eq!(parse_bytes("64kb"), Some(Some(64 << 10)));
    assert_eq!(parse_bytes("1048576"), Some(Some(1 << 20)));
    assert_eq!(parse_bytes("1.5G"), Some(Some(3 << 29)));
    assert_eq!(parse_bytes("none"), Some(None));
    for bad in ["", "lots", "-1G", "G", "1X"] {
        assert_eq!(parse_bytes(bad), None, "'{bad}'");
    }
}
