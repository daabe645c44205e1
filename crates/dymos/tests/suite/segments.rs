//! Segment grids: node counts, roles, input maps, the brachistochrone design-variable and
//! constraint counts of Dymos, and every error case.

use dymos::GridError;
use dymos::grid::{GridData, GridSpec, Transcription, lgl, lgr};

const GL: Transcription = Transcription::GaussLobatto;
const RADAU: Transcription = Transcription::Radau;

fn build(t: Transcription, n: usize, k: usize, compressed: bool) -> GridData {
    GridSpec::new(t, n, k)
        .with_compressed(compressed)
        .build()
        .unwrap()
}

/// The NLP sizes of Dymos' brachistochrone example on a grid: states x, y (fixed at both ends)
/// and v (fixed initially), one control theta with value and rate continuity, and t_duration.
fn brachistochrone_counts(g: &GridData) -> (usize, usize) {
    let states = 3;
    let fixed_state_values = 2 + 2 + 1;
    let design = states * g.num_state_inputs() - fixed_state_values + g.num_control_inputs() + 1;
    let defects = states * g.num_col_nodes();
    let state_continuity = states * g.num_state_continuity_constraints();
    let control_value_continuity = g.num_control_value_continuity_constraints();
    let control_rate_continuity = g.num_segment_boundaries();
    let constraints =
        defects + state_continuity + control_value_continuity + control_rate_continuity;
    (design, constraints)
}

#[test]
fn brachistochrone_matches_dymos_counts() {
    // Dymos 1.15.1: Radau 10x3 has 119 design variables and 108 constraints,
    // Gauss-Lobatto 10x3 has 50 and 39 (compressed, the default).
    assert_eq!(
        brachistochrone_counts(&build(RADAU, 10, 3, true)),
        (119, 108)
    );
    assert_eq!(brachistochrone_counts(&build(GL, 10, 3, true)), (50, 39));
    // uncompressed: 3 x 9 more state values, matched by 3 x 9 state continuity constraints
    // (and for GL 9 more control values matched by 9 control value continuity constraints)
    assert_eq!(
        brachistochrone_counts(&build(RADAU, 10, 3, false)),
        (146, 135)
    );
    assert_eq!(brachistochrone_counts(&build(GL, 10, 3, false)), (86, 75));
}

#[test]
fn gauss_lobatto_compressed_layout() {
    let g = build(GL, 4, 3, true);
    assert_eq!(g.num_nodes(), 12);
    assert_eq!(g.num_state_disc_nodes(), 8);
    assert_eq!(g.state_disc_indices(), &[0, 2, 3, 5, 6, 8, 9, 11]);
    assert_eq!(g.col_indices(), &[1, 4, 7, 10]);
    assert_eq!(g.state_input_map(), &[0, 1, 1, 2, 2, 3, 3, 4]);
    assert_eq!(g.num_state_inputs(), 5);
    assert_eq!(
        g.control_disc_indices(),
        (0..12).collect::<Vec<_>>().as_slice()
    );
    assert_eq!(g.control_input_map(), &[0, 1, 2, 2, 3, 4, 4, 5, 6, 6, 7, 8]);
    assert_eq!(g.num_control_inputs(), 9);
    assert_eq!(g.node_segment(), &[0, 0, 0, 1, 1, 1, 2, 2, 2, 3, 3, 3]);
    assert_eq!(
        g.node_ptau(),
        &[
            -1.0, -0.75, -0.5, -0.5, -0.25, 0.0, 0.0, 0.25, 0.5, 0.5, 0.75, 1.0
        ]
    );
    assert_eq!(g.node_stau()[..3], [-1.0, 0.0, 1.0]);
    assert_eq!(g.dptau_dstau(), vec![0.25; 4]);
    assert_eq!(g.segment_nodes(2), 6..9);
    assert_eq!(g.num_state_continuity_constraints(), 0);
    assert_eq!(g.num_control_value_continuity_constraints(), 0);
}

#[test]
fn gauss_lobatto_uncompressed_layout() {
    let g = build(GL, 4, 3, false);
    assert_eq!(g.state_input_map(), &[0, 1, 2, 3, 4, 5, 6, 7]);
    assert_eq!(g.num_state_inputs(), 8);
    assert_eq!(g.num_control_inputs(), 12);
    assert_eq!(g.num_state_continuity_constraints(), 3);
    assert_eq!(g.num_control_value_continuity_constraints(), 3);
}

#[test]
fn radau_compressed_layout() {
    let g = build(RADAU, 3, 2, true);
    // each segment: 2 LGR nodes plus the segment end
    assert_eq!(g.num_nodes(), 9);
    assert_eq!(
        g.state_disc_indices(),
        (0..9).collect::<Vec<_>>().as_slice()
    );
    assert_eq!(g.col_indices(), &[0, 1, 3, 4, 6, 7]);
    assert_eq!(g.control_disc_indices(), g.col_indices());
    assert_eq!(g.state_input_map(), &[0, 1, 2, 2, 3, 4, 4, 5, 6]);
    assert_eq!(g.num_state_inputs(), 7);
    assert_eq!(g.control_input_map(), &[0, 1, 2, 3, 4, 5]);
    assert_eq!(g.num_control_inputs(), 6);
    assert_eq!(g.num_control_value_continuity_constraints(), 2);
    let r = lgr(2).unwrap().nodes;
    assert_eq!(g.node_stau()[..3], [r[0], r[1], 1.0]);
    let e = [-1.0, -1.0 / 3.0];
    assert!((g.node_ptau()[1] - (e[0] + (r[1] + 1.0) * (e[1] - e[0]) / 2.0)).abs() < 1e-15);
    assert_eq!(g.node_ptau()[2], g.node_ptau()[3]);
}

#[test]
fn radau_uncompressed_layout() {
    let g = build(RADAU, 3, 2, false);
    assert_eq!(g.state_input_map(), (0..9).collect::<Vec<_>>().as_slice());
    assert_eq!(g.num_state_inputs(), 9);
    assert_eq!(g.num_control_inputs(), 6);
    assert_eq!(g.num_state_continuity_constraints(), 2);
}

#[test]
fn non_uniform_ends_and_mixed_orders() {
    let ends = vec![-1.0, -0.2, 0.1, 1.0];
    let g = GridSpec::new(GL, 3, 3)
        .with_orders(vec![3, 5, 3])
        .with_segment_ends(ends.clone())
        .build()
        .unwrap();
    assert_eq!(g.orders(), &[3, 5, 3]);
    assert_eq!(g.segment_ends(), ends.as_slice());
    assert_eq!(g.num_nodes(), 11);
    assert_eq!(g.state_disc_indices(), &[0, 2, 3, 5, 7, 8, 10]);
    assert_eq!(g.col_indices(), &[1, 4, 6, 9]);
    assert_eq!(g.num_state_inputs(), 5);
    let d = g.dptau_dstau();
    assert!(
        (d[0] - 0.4).abs() < 1e-15 && (d[1] - 0.15).abs() < 1e-15 && (d[2] - 0.45).abs() < 1e-15
    );
    // ptau of the middle segment's nodes
    let l5 = lgl(5).unwrap().nodes;
    for (local, node) in g.segment_nodes(1).enumerate() {
        let want = -0.2 + (l5[local] + 1.0) * 0.15;
        assert!((g.node_ptau()[node] - want).abs() < 1e-15);
        assert_eq!(g.node_stau()[node], l5[local]);
    }
    // ptau is non-decreasing and the boundary nodes are exact
    assert!(g.node_ptau().windows(2).all(|w| w[1] >= w[0]));
    assert_eq!(g.node_ptau()[2], -0.2);
    assert_eq!(g.node_ptau()[3], -0.2);

    let r = GridSpec::new(RADAU, 2, 1)
        .with_orders(vec![1, 4])
        .with_segment_ends(vec![-1.0, 0.5, 1.0])
        .build()
        .unwrap();
    assert_eq!(r.num_nodes(), 2 + 5);
    assert_eq!(r.col_indices(), &[0, 2, 3, 4, 5]);
    assert_eq!(r.num_state_inputs(), 6);
    assert_eq!(r.node_ptau()[..3], [-1.0, 0.5, 0.5]);
}

#[test]
fn uniform_ends_are_exact_at_the_phase_ends() {
    let g = build(RADAU, 7, 3, true);
    assert_eq!(g.segment_ends()[0], -1.0);
    assert_eq!(g.segment_ends()[7], 1.0);
    assert_eq!(*g.node_ptau().last().unwrap(), 1.0);
    assert_eq!(g.transcription(), RADAU);
    assert!(g.compressed());
    assert_eq!(g.num_segments(), 7);
}

#[test]
fn error_cases() {
    let err = |spec: GridSpec| spec.build().unwrap_err();
    assert_eq!(err(GridSpec::new(GL, 0, 3)), GridError::ZeroSegments);
    assert_eq!(
        err(GridSpec::new(GL, 2, 4)),
        GridError::EvenGaussLobattoOrder {
            segment: 0,
            order: 4,
            suggestion: 5
        }
    );
    assert_eq!(
        err(GridSpec::new(GL, 2, 3).with_orders(vec![3, 6])),
        GridError::EvenGaussLobattoOrder {
            segment: 1,
            order: 6,
            suggestion: 7
        }
    );
    assert!(matches!(
        err(GridSpec::new(GL, 2, 1)),
        GridError::OrderTooLow {
            order: 1,
            min: 3,
            ..
        }
    ));
    assert!(matches!(
        err(GridSpec::new(GL, 2, 2)),
        GridError::OrderTooLow {
            order: 2,
            min: 3,
            ..
        }
    ));
    assert!(matches!(
        err(GridSpec::new(RADAU, 2, 0)),
        GridError::OrderTooLow {
            order: 0,
            min: 1,
            transcription: "Radau",
            ..
        }
    ));
    assert_eq!(
        err(GridSpec::new(RADAU, 3, 3).with_orders(vec![3, 3])),
        GridError::OrdersLength {
            expected: 3,
            found: 2
        }
    );
    assert_eq!(
        err(GridSpec::new(RADAU, 2, 3).with_segment_ends(vec![-1.0, 1.0])),
        GridError::SegmentEndsLength {
            segments: 2,
            expected: 3,
            found: 2
        }
    );
    assert!(matches!(
        err(GridSpec::new(RADAU, 2, 3).with_segment_ends(vec![-1.0, 0.5, 0.9])),
        GridError::SegmentEndsNotSpanning { .. }
    ));
    assert!(matches!(
        err(GridSpec::new(RADAU, 2, 3).with_segment_ends(vec![0.0, 0.5, 1.0])),
        GridError::SegmentEndsNotSpanning { .. }
    ));
    assert!(matches!(
        err(GridSpec::new(RADAU, 2, 3).with_segment_ends(vec![-1.0, -1.0, 1.0])),
        GridError::SegmentEndsNotIncreasing { index: 1, .. }
    ));
    assert!(matches!(
        err(GridSpec::new(RADAU, 3, 3).with_segment_ends(vec![-1.0, 0.5, 0.2, 1.0])),
        GridError::SegmentEndsNotIncreasing { index: 2, .. }
    ));
    assert!(matches!(
        err(GridSpec::new(RADAU, 2, 3).with_segment_ends(vec![-1.0, f64::NAN, 1.0])),
        GridError::SegmentEndsNotIncreasing { index: 1, .. }
    ));
}

#[test]
fn error_messages_name_problem_and_fix() {
    let m = GridSpec::new(GL, 2, 4).build().unwrap_err().to_string();
    assert!(m.contains("even") && m.contains("use 5"), "{m}");
    let m = GridSpec::new(GL, 0, 3).build().unwrap_err().to_string();
    assert!(m.contains("num_segments >= 1"), "{m}");
    let m = GridSpec::new(RADAU, 3, 3)
        .with_orders(vec![3])
        .build()
        .unwrap_err()
        .to_string();
    assert!(
        m.contains("1 segment orders were given for 3 segments"),
        "{m}"
    );
}
