//! Substitution recovery: fewer solves than any direct bicoloring, recovered accurately.

use crate::common;

use common::{max_col_count, max_row_count, round_trip, values_for};
use dymos_sparse::{Coloring, Pattern};

/// Whether one forward color on the columns `cset` and one reverse color on the rows `rset`
/// (bit masks) recover every nonzero directly: each must be alone in its forward product
/// entry (its column seeded, no other seeded column in its row) or in its reverse one.
fn direct_one_plus_one(p: &Pattern, cset: u32, rset: u32) -> bool {
    let seeded_col = |j: usize| cset >> j & 1 == 1;
    let seeded_row = |i: usize| rset >> i & 1 == 1;
    p.entries().all(|(i, j)| {
        let alone_fwd =
            seeded_col(j) && (0..p.ncols()).all(|l| l == j || !seeded_col(l) || !p.contains(i, l));
        let alone_rev =
            seeded_row(i) && (0..p.nrows()).all(|l| l == i || !seeded_row(l) || !p.contains(l, j));
        alone_fwd || alone_rev
    })
}

#[test]
fn substitution_beats_every_direct_bicoloring() {
    // . x . . .      Two solves suffice with substitution: columns {1, 4} forward and rows
    // . . . . x      {2, 3} in reverse. (2, 4) is alone in neither product entry, but the
    // . x x . x      reverse entry of column 4 is (2, 4) + (3, 4), and (3, 4) is alone in
    // x . . x x      the forward entry of row 3.
    // . x . . .
    let entries = [
        (3, 0),
        (0, 1),
        (2, 1),
        (4, 1),
        (2, 2),
        (3, 3),
        (1, 4),
        (2, 4),
        (3, 4),
    ];
    let p = Pattern::new(5, 5, entries).unwrap();
    // Direct with two solves: forward only needs a color per nonzero of row 2 (3), reverse
    // only one per nonzero of column 4 (3), and no 1 + 1 split works (exhaustive).
    assert_eq!(max_row_count(&p), 3);
    assert_eq!(max_col_count(&p), 3);
    let any_direct = (0..32u32).any(|c| (0..32u32).any(|r| direct_one_plus_one(&p, c, r)));
    assert!(!any_direct);
    let d = Coloring::bidirectional_direct(&p);
    assert!(d.is_direct());
    assert!(d.n_total() >= 3);
    let s = Coloring::bidirectional_substitution(&p);
    assert_eq!(s.n_total(), 2);
    assert!(!s.is_direct());
    assert!(s.n_substituted() >= 1);
    s.validate().unwrap();
    let b = Coloring::bidirectional(&p);
    assert_eq!(b.n_total(), 2);
    for seed in 0..20 {
        let values = values_for(&p, seed);
        let got = round_trip(&s, &values);
        for (a, b) in got.iter().zip(&values) {
            assert!((a - b).abs() <= 1e-12 * b.abs(), "{a} vs {b}");
        }
    }
    // With hand-made values the subtraction is exact.
    let values: Vec<f64> = (1..=9).map(f64::from).collect();
    assert_eq!(round_trip(&s, &values), values);
}

#[test]
fn substitution_never_costs_more_than_direct() {
    for n in [6, 12, 30] {
        let p = common::arrowhead(n, 3);
        let d = Coloring::bidirectional_direct(&p);
        let s = Coloring::bidirectional_substitution(&p);
        assert!(s.n_total() <= d.n_total());
        s.validate().unwrap();
    }
}
