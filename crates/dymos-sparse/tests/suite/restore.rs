//! A coloring rebuilt from its colors alone (how a cached coloring is trusted again):
//! same counts and recovery for every mode, and colors that do not recover are refused.

use crate::common;

use common::{arrowhead, round_trip, tridiagonal, values_for};
use dymos_sparse::{Coloring, ColoringMode, Pattern};

fn restored(c: &Coloring) -> Coloring {
    Coloring::from_colors(
        c.mode(),
        c.pattern().clone(),
        c.col_colors().to_vec(),
        c.row_colors().to_vec(),
    )
    .expect("the colors of a valid coloring restore")
}

#[test]
fn every_mode_restores_with_the_same_counts_and_recovers() {
    for p in [tridiagonal(12), arrowhead(20, 3)] {
        for mode in ColoringMode::ALL {
            let c = Coloring::compute(&p, mode);
            let r = restored(&c);
            assert_eq!((r.n_fwd(), r.n_rev()), (c.n_fwd(), c.n_rev()), "{mode:?}");
            assert_eq!(r.mode(), mode);
            let v = values_for(&p, 7);
            assert_eq!(round_trip(&r, &v), v, "{mode:?}");
        }
    }
}

#[test]
fn a_substitution_coloring_restores_with_substitution() {
    // The pattern of tests/suite/substitution.rs where 1 + 1 solves need substitution.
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
    let c = Coloring::bidirectional(&p);
    assert!(!c.is_direct());
    let r = restored(&c);
    assert!(!r.is_direct());
    assert_eq!(r.n_total(), c.n_total());
    let v = values_for(&p, 3);
    let got = round_trip(&r, &v);
    for (a, b) in got.iter().zip(&v) {
        assert!((a - b).abs() <= 1e-12 * b.abs().max(1.0), "{a} vs {b}");
    }
}

#[test]
fn colors_that_do_not_recover_are_refused() {
    let p = tridiagonal(6);
    // Adjacent columns in one forward color share rows.
    let all_one = vec![Some(0); 6];
    assert!(
        Coloring::from_colors(ColoringMode::Forward, p.clone(), all_one, vec![None; 6]).is_err()
    );
    // Wrong lengths, colors out of range, and unseeded nonzeros.
    assert!(
        Coloring::from_colors(
            ColoringMode::Forward,
            p.clone(),
            vec![Some(0); 5],
            vec![None; 6]
        )
        .is_err()
    );
    assert!(
        Coloring::from_colors(
            ColoringMode::Forward,
            p.clone(),
            vec![Some(99); 6],
            vec![None; 6]
        )
        .is_err()
    );
    assert!(Coloring::from_colors(ColoringMode::Forward, p, vec![None; 6], vec![None; 6]).is_err());
}
