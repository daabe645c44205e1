//! Color counts on patterns whose optimum can be derived by hand.

use crate::common;

use common::{
    arrowhead, banded, block_diagonal, max_col_count, max_row_count, round_trip, tridiagonal,
    values_for,
};
use dymos_sparse::{Coloring, ColoringMode, Direction, Pattern, SparseError};

fn check(c: &Coloring) {
    c.validate().unwrap();
    let values = values_for(c.pattern(), 7);
    assert_eq!(round_trip(c, &values), values);
}

#[test]
fn diagonal_needs_one_color() {
    let p = banded(10, 0, 0);
    for c in [
        Coloring::forward(&p),
        Coloring::reverse(&p),
        Coloring::bidirectional(&p),
    ] {
        assert_eq!(c.n_total(), 1);
        check(&c);
    }
    let best = Coloring::best(&p);
    assert_eq!(
        (best.mode(), best.n_fwd(), best.n_rev()),
        (ColoringMode::Forward, 1, 0)
    );
    assert_eq!(best.fwd_groups(), &[(0..10).collect::<Vec<_>>()]);
}

#[test]
fn tridiagonal_1000_needs_three_colors() {
    let p = tridiagonal(1000);
    let f = Coloring::forward(&p);
    assert_eq!(f.n_fwd(), 3);
    assert_eq!(f.n_rev(), 0);
    check(&f);
    let r = Coloring::reverse(&p);
    assert_eq!(r.n_rev(), 3);
    check(&r);
    let b = Coloring::bidirectional(&p);
    assert_eq!(b.n_total(), 3);
    check(&b);
    assert_eq!(Coloring::best(&p).mode(), ColoringMode::Forward);
}

#[test]
fn banded_reaches_the_row_count_bound() {
    // For a band, columns j and j + w (w = bandwidth) never share a row, so w colors suffice,
    // and the densest row needs w distinct colors.
    for lower in 0..4 {
        for upper in 0..4 {
            let p = banded(50, lower, upper);
            let f = Coloring::forward(&p);
            assert_eq!(f.n_fwd(), lower + upper + 1, "band ({lower}, {upper})");
            assert_eq!(f.n_fwd(), max_row_count(&p));
            check(&f);
            let r = Coloring::reverse(&p);
            assert_eq!(r.n_rev(), max_col_count(&p));
            check(&r);
            assert_eq!(Coloring::bidirectional(&p).n_total(), lower + upper + 1);
        }
    }
}

#[test]
fn dense_needs_every_column_or_row() {
    let p = Pattern::dense(5, 7);
    let f = Coloring::forward(&p);
    assert_eq!(f.n_fwd(), 7);
    check(&f);
    let r = Coloring::reverse(&p);
    assert_eq!(r.n_rev(), 5);
    check(&r);
    let b = Coloring::bidirectional(&p);
    assert_eq!(b.n_total(), 5);
    check(&b);
    let best = Coloring::best(&p);
    assert_eq!((best.mode(), best.n_total()), (ColoringMode::Reverse, 5));
}

#[test]
fn block_diagonal_needs_block_size() {
    let p = block_diagonal(30, 3);
    assert_eq!(Coloring::forward(&p).n_fwd(), 3);
    assert_eq!(Coloring::reverse(&p).n_rev(), 3);
    assert_eq!(Coloring::bidirectional(&p).n_total(), 3);
}

#[test]
fn dense_row_is_cheap_in_reverse() {
    // Diagonal plus a dense last row: forward needs n, reverse 2 (the dense row and the rest).
    let n = 40;
    let p = Pattern::new(n, n, (0..n).flat_map(|i| [(i, i), (n - 1, i)])).unwrap();
    let f = Coloring::forward(&p);
    assert_eq!(f.n_fwd(), n);
    check(&f);
    let r = Coloring::reverse(&p);
    assert_eq!(r.n_rev(), 2);
    check(&r);
    let b = Coloring::bidirectional(&p);
    assert_eq!(b.n_total(), 2);
    check(&b);
    let best = Coloring::best(&p);
    assert_eq!((best.mode(), best.n_total()), (ColoringMode::Reverse, 2));
}

#[test]
fn dense_column_is_cheap_forward() {
    let n = 40;
    let p = Pattern::new(n, n, (0..n).flat_map(|i| [(i, i), (i, n - 1)])).unwrap();
    assert_eq!(Coloring::forward(&p).n_fwd(), 2);
    assert_eq!(Coloring::reverse(&p).n_rev(), n);
    assert_eq!(Coloring::bidirectional(&p).n_total(), 2);
    let best = Coloring::best(&p);
    assert_eq!((best.mode(), best.n_total()), (ColoringMode::Forward, 2));
}

#[test]
fn arrowhead_is_cheap_bidirectionally() {
    // 3x3 blocks plus a dense last row and column. The dense row forces n forward colors
    // and the dense column n reverse colors. Bidirectionally: dense row in reverse (1 row
    // color), dense column forward (it shares a row with every column: its own color),
    // blocks forward (3 colors) -> 4 + 1.
    for n in [12, 30, 99] {
        let p = arrowhead(n, 3);
        let f = Coloring::forward(&p);
        assert_eq!(f.n_fwd(), n);
        assert_eq!(max_row_count(&p), n);
        let r = Coloring::reverse(&p);
        assert_eq!(r.n_rev(), n);
        let b = Coloring::bidirectional(&p);
        check(&b);
        assert_eq!(b.mode(), ColoringMode::Bidirectional);
        assert!(b.n_total() <= 5, "n = {n}: {} + {}", b.n_fwd(), b.n_rev());
        assert!(b.n_total() >= 3, "a dense 3x3 block alone needs 3");
        // The dense row is read in reverse and the dense column forward.
        let last = n - 1;
        for j in 0..last {
            let k = p.position(last, j).unwrap();
            assert_eq!(b.entry_direction(k), Direction::Reverse, "({last}, {j})");
            let k = p.position(j, last).unwrap();
            assert_eq!(b.entry_direction(k), Direction::Forward, "({j}, {last})");
        }
        let best = Coloring::best(&p);
        assert_eq!(best.mode(), ColoringMode::Bidirectional);
        assert_eq!(best.n_total(), b.n_total());
    }
}

#[test]
fn empty_pattern_needs_no_solves() {
    let p = Pattern::empty(4, 3);
    for mode in [
        ColoringMode::Forward,
        ColoringMode::Reverse,
        ColoringMode::Bidirectional,
    ] {
        let c = Coloring::compute(&p, mode);
        assert_eq!(c.n_total(), 0, "{mode:?}");
        check(&c);
    }
    assert_eq!(Coloring::forward_uncolored(&p).n_fwd(), 3);
    assert_eq!(Coloring::reverse_uncolored(&p).n_rev(), 4);
    assert_eq!(Coloring::best(&p).n_total(), 0);
}

#[test]
fn empty_columns_are_not_seeded() {
    let p = Pattern::new(3, 4, [(0, 0), (1, 2)]).unwrap();
    let f = Coloring::forward(&p);
    assert_eq!(f.fwd_groups(), &[vec![0, 2]]);
    assert_eq!(f.col_colors(), &[Some(0), None, Some(0), None]);
    check(&f);
}

#[test]
fn uncolored_modes_seed_every_line() {
    let p = tridiagonal(5);
    let f = Coloring::compute(&p, ColoringMode::ForwardUncolored);
    assert_eq!(f.mode(), ColoringMode::ForwardUncolored);
    assert_eq!(f.n_fwd(), 5);
    assert_eq!(f.fwd_groups()[3], vec![3]);
    check(&f);
    let r = Coloring::compute(&p, ColoringMode::ReverseUncolored);
    assert_eq!((r.n_fwd(), r.n_rev()), (0, 5));
    check(&r);
}

#[test]
fn recover_rejects_wrong_lengths() {
    let p = tridiagonal(4);
    let c = Coloring::forward(&p);
    let fwd = vec![vec![0.0; 4]; 3];
    let mut values = vec![0.0; p.nnz()];
    assert!(c.recover(&fwd, &[], &mut values).is_ok());
    let err = c.recover(&fwd[..2], &[], &mut values).unwrap_err();
    assert!(matches!(
        err,
        SparseError::LengthMismatch {
            expected: 3,
            got: 2,
            ..
        }
    ));
    let short = vec![vec![0.0; 4], vec![0.0; 3], vec![0.0; 4]];
    let err = c.recover(&short, &[], &mut values).unwrap_err();
    assert_eq!(err.to_string(), "fwd[1] has length 3, expected 4");
    assert!(c.recover(&fwd, &[vec![0.0; 4]], &mut values).is_err());
    assert!(c.recover(&fwd, &[], &mut values[1..]).is_err());
}

#[test]
fn from_parts_rejects_interfering_colors() {
    let p = tridiagonal(4);
    let fwd = vec![Direction::Forward; p.nnz()];
    let all_same = vec![Some(0); 4];
    let err = Coloring::from_parts(
        ColoringMode::Forward,
        p.clone(),
        all_same,
        vec![None; 4],
        &fwd,
    )
    .unwrap_err();
    assert!(matches!(err, SparseError::InvalidColoring(_)), "{err}");
    // Columns 0 and 3 share no row: colors [0, 1, 2, 0] are fine.
    let good = vec![Some(0), Some(1), Some(2), Some(0)];
    let c =
        Coloring::from_parts(ColoringMode::Forward, p.clone(), good, vec![None; 4], &fwd).unwrap();
    assert_eq!(c.fwd_groups(), &[vec![0, 3], vec![1], vec![2]]);
    // A forward entry in an unseeded column is rejected.
    let missing = vec![Some(0), Some(1), Some(2), None];
    assert!(
        Coloring::from_parts(
            ColoringMode::Forward,
            p.clone(),
            missing,
            vec![None; 4],
            &fwd
        )
        .is_err()
    );
    // A skipped color index is rejected.
    let gap = vec![Some(0), Some(1), Some(3), Some(0)];
    assert!(
        Coloring::from_parts(ColoringMode::Forward, p.clone(), gap, vec![None; 4], &fwd).is_err()
    );
    // Reverse entries under forward mode are rejected.
    let rev = vec![Direction::Reverse; p.nnz()];
    let rows = vec![Some(0), Some(1), Some(2), Some(0)];
    assert!(
        Coloring::from_parts(
            ColoringMode::Forward,
            p.clone(),
            vec![None; 4],
            rows.clone(),
            &rev
        )
        .is_err()
    );
    assert!(Coloring::from_parts(ColoringMode::Reverse, p, vec![None; 4], rows, &rev).is_ok());
}

#[test]
fn from_parts_accepts_a_hand_made_bidirectional_split() {
    // [x x]
    // [x 0]   row 0 dense, column 0 dense: (0, 0) and (1, 0) forward, (0, 1) reverse.
    let p = Pattern::new(2, 2, [(0, 0), (1, 0), (0, 1)]).unwrap();
    let dirs = [Direction::Forward, Direction::Forward, Direction::Reverse];
    let c = Coloring::from_parts(
        ColoringMode::Bidirectional,
        p.clone(),
        vec![Some(0), None],
        vec![Some(0), None],
        &dirs,
    )
    .unwrap();
    assert_eq!((c.n_fwd(), c.n_rev()), (1, 1));
    let values = [2.0, 3.0, 5.0];
    assert_eq!(round_trip(&c, &values), values);
    // Reading (0, 0) forward while column 1 is seeded with it would interfere.
    let bad = Coloring::from_parts(
        ColoringMode::Bidirectional,
        p,
        vec![Some(0), Some(0)],
        vec![Some(0), None],
        &dirs,
    );
    assert!(bad.is_err());
}

#[test]
fn band_with_several_dense_lines() {
    // Tridiagonal plus dense rows {0, 20} and dense columns {10, 39}: forward and reverse
    // need n colors; bidirectionally the dense rows take 2 reverse colors (they share
    // columns), each dense column its own forward color and the band 3 more.
    let n = 40;
    let band = tridiagonal(n);
    let dense = [0, 20]
        .into_iter()
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .chain(
            [10, 39]
                .into_iter()
                .flat_map(|j| (0..n).map(move |i| (i, j))),
        );
    let p = Pattern::new(n, n, band.entries().chain(dense)).unwrap();
    assert_eq!(Coloring::forward(&p).n_fwd(), n);
    assert_eq!(Coloring::reverse(&p).n_rev(), n);
    let b = Coloring::bidirectional(&p);
    check(&b);
    assert!(b.n_total() <= 7, "{} + {}", b.n_fwd(), b.n_rev());
}
