//! The length-constrained brachistochrone of the paper (section III.C, Table 2): Radau, 50
//! segments of order 3, plus a wire-length row `S` that reads every `x` and `theta` node.
//! Its total Jacobian has a dense row (`S`) and a dense column (`t_duration`), so neither
//! forward nor reverse coloring is cheap. The fixtures are our model's structure, written by
//! `cargo run --release -p dymos-problems --example dump_pattern [-- 500 3 <file>]`.

use crate::common;

use common::fixture::load;
use common::{max_col_count, max_row_count, round_trip, values_for};
use dymos_sparse::{Coloring, ColoringMode, Direction, Pattern};

/// Paper, Table 2: forward-colored needs 349 colors in Dymos.
const PAPER_FORWARD: usize = 349;
/// Dymos 1.15 needs 21 bidirectional colors; the paper reports 14.
const DYMOS_1_15_BIDIRECTIONAL: usize = 21;
const PAPER_BIDIRECTIONAL: usize = 14;

/// The dense row (the last one, `S`) and the dense column (`t_duration`).
fn dense_lines(p: &Pattern) -> (usize, usize) {
    let rows = p.row_counts();
    let cols = p.col_counts();
    let s = (0..p.nrows()).max_by_key(|&i| rows[i]).unwrap();
    let t = (0..p.ncols()).max_by_key(|&j| cols[j]).unwrap();
    (s, t)
}

fn assert_exact(c: &Coloring, seed: u64) {
    c.validate().unwrap();
    let values = values_for(c.pattern(), seed);
    let got = round_trip(c, &values);
    if c.is_direct() {
        assert!(
            got.iter()
                .zip(&values)
                .all(|(a, b)| a.to_bits() == b.to_bits())
        );
    } else {
        assert!(
            got.iter()
                .zip(&values)
                .all(|(a, b)| (a - b).abs() <= 1e-12 * b.abs())
        );
    }
}

#[test]
fn fixture_has_a_dense_row_and_a_dense_column() {
    let p = load("lcb_radau50x3.txt");
    assert_eq!((p.nrows(), p.ncols()), (550, 599));
    let (s, t) = dense_lines(&p);
    assert_eq!(s, p.nrows() - 1, "S is the last row");
    // S reads x (149 free nodes) and theta (150 nodes); t_duration touches the defects
    // (3 states x 150 collocation nodes), the rate continuity and the objective.
    assert_eq!(max_row_count(&p), 149 + 150);
    assert!(max_col_count(&p) >= 450);
    assert!(!p.contains(s, t), "S does not depend on the duration");
}

#[test]
fn forward_beats_the_paper() {
    let p = load("lcb_radau50x3.txt");
    let f = Coloring::forward(&p);
    println!("forward colors: {} (paper {PAPER_FORWARD})", f.n_fwd());
    assert!(f.n_fwd() <= PAPER_FORWARD);
    assert!(
        f.n_fwd() >= max_row_count(&p),
        "the S row needs one color per nonzero"
    );
    assert_exact(&f, 1);
    let r = Coloring::reverse(&p);
    println!("reverse colors: {}", r.n_rev());
    assert!(r.n_rev() >= max_col_count(&p));
    assert_exact(&r, 2);
}

#[test]
fn bidirectional_beats_dymos_and_the_paper() {
    let p = load("lcb_radau50x3.txt");
    for (name, c) in [
        ("direct", Coloring::bidirectional_direct(&p)),
        ("substitution", Coloring::bidirectional_substitution(&p)),
        ("default", Coloring::bidirectional(&p)),
    ] {
        println!(
            "bidirectional {name}: {} + {} (Dymos 1.15: {DYMOS_1_15_BIDIRECTIONAL}, paper: {PAPER_BIDIRECTIONAL})",
            c.n_fwd(),
            c.n_rev()
        );
        assert!(c.n_total() <= DYMOS_1_15_BIDIRECTIONAL);
        assert!(c.n_total() <= PAPER_BIDIRECTIONAL);
        // What we reliably reach: 11 forward (t_duration alone, 10 for the collocation
        // blocks) and 1 reverse (S).
        assert!(c.n_total() <= 12, "{name}: {} + {}", c.n_fwd(), c.n_rev());
        for seed in 0..4 {
            assert_exact(&c, seed);
        }
    }
    let c = Coloring::bidirectional_direct(&p);
    assert!(c.is_direct());
    let (s, t) = dense_lines(&p);
    let s_entries = p.entries().enumerate().filter(|&(_, (i, _))| i == s);
    assert!(
        s_entries
            .into_iter()
            .all(|(k, _)| c.entry_direction(k) == Direction::Reverse)
    );
    for k in p.col_range(t) {
        assert_eq!(c.entry_direction(k), Direction::Forward);
    }
    let best = Coloring::best(&p);
    assert_eq!(best.mode(), ColoringMode::Bidirectional);
    assert_eq!(best.n_total(), Coloring::bidirectional(&p).n_total());
}

#[test]
fn colors_do_not_grow_with_the_grid() {
    // Ten times the segments: the forward colors grow with the S row, the bidirectional
    // ones do not.
    let small = load("lcb_radau50x3.txt");
    let big = load("lcb_radau500x3.txt");
    assert_eq!((big.nrows(), big.ncols()), (5500, 5999));
    let f = Coloring::forward(&big);
    assert!(f.n_fwd() >= max_row_count(&big));
    let b = Coloring::bidirectional(&big);
    assert!(b.n_total() <= Coloring::bidirectional(&small).n_total());
    assert_exact(&b, 5);
}

#[test]
fn the_forward_part_meets_a_clique_bound() {
    // In segment 1, the x defects (rows 102-104 of this fixture) read theta (3 nodes), x (4
    // nodes), v at their own node and t_duration; the v defects read all the segment's v
    // nodes. So theta, x, the 3 v collocation nodes and t_duration pairwise share a row:
    // an 11-clique of the column intersection graph without S. A split that reads the
    // defects forward needs 11 forward colors, and S in reverse 1 more: 12, what we reach.
    let p = load("lcb_radau50x3.txt");
    let s = p.nrows() - 1;
    let mut clique: Vec<usize> = Vec::new();
    for (i, j) in p.entries() {
        if (102..=104).contains(&i) && !clique.contains(&j) {
            clique.push(j);
        }
    }
    assert_eq!(clique.len(), 11);
    let share_row = |a: usize, b: usize| p.col(a).iter().any(|&i| i != s && p.contains(i, b));
    for &a in &clique {
        for &b in &clique {
            assert!(a == b || share_row(a, b), "columns {a} and {b}");
        }
    }
    let without_s = p.select_rows(&(0..s).collect::<Vec<_>>());
    let f = Coloring::forward(&without_s);
    assert_eq!(
        f.n_fwd(),
        clique.len(),
        "forward without S reaches the clique bound"
    );
    let b = Coloring::bidirectional(&p);
    assert_eq!((b.n_fwd(), b.n_rev()), (clique.len(), 1));
}
