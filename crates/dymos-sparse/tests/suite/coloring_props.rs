//! Property tests: every mode recovers random Jacobians exactly on random patterns.

use crate::common;

use common::{max_col_count, max_row_count, round_trip, values_for};
use dymos_sparse::{Coloring, ColoringMode, Pattern, compress};
use proptest::prelude::*;

/// Random patterns up to 40x40 with densities 0.02 to 0.4.
fn pattern() -> impl Strategy<Value = Pattern> {
    (1usize..=40, 1usize..=40, 0.02f64..0.4)
        .prop_flat_map(|(m, n, d)| {
            (
                Just(m),
                Just(n),
                prop::collection::vec(prop::bool::weighted(d), m * n),
            )
        })
        .prop_map(|(m, n, bits)| {
            let entries = bits
                .iter()
                .enumerate()
                .filter(|(_, b)| **b)
                .map(|(k, _)| (k / n, k % n));
            Pattern::new(m, n, entries).unwrap()
        })
}

/// Patterns with a few dense rows and columns on a sparse background.
fn arrowish() -> impl Strategy<Value = Pattern> {
    (
        pattern(),
        prop::collection::vec(0usize..40, 0..3),
        prop::collection::vec(0usize..40, 0..3),
    )
        .prop_map(|(p, rows, cols)| {
            let (m, n) = (p.nrows(), p.ncols());
            let dense_rows = rows
                .into_iter()
                .map(|i| i % m)
                .flat_map(|i| (0..n).map(move |j| (i, j)));
            let dense_cols = cols
                .into_iter()
                .map(|j| j % n)
                .flat_map(|j| (0..m).map(move |i| (i, j)));
            let entries: Vec<_> = p.entries().chain(dense_rows).chain(dense_cols).collect();
            Pattern::new(m, n, entries).unwrap()
        })
}

/// An independent check of direct recovery for a one-sided coloring: in every group, each
/// row (forward) has at most one nonzero.
fn structurally_orthogonal(p: &Pattern, groups: &[Vec<usize>]) -> bool {
    groups.iter().all(|g| {
        let mut seen = vec![false; p.nrows()];
        g.iter()
            .flat_map(|&j| p.col(j))
            .all(|&i| !std::mem::replace(&mut seen[i], true))
    })
}

fn check_all_modes(p: &Pattern, seed: u64) -> Result<(), TestCaseError> {
    let values = values_for(p, seed);
    let strategies = ColoringMode::ALL
        .into_iter()
        .map(|mode| (mode, Coloring::compute(p, mode)))
        .chain([
            (
                ColoringMode::Bidirectional,
                Coloring::bidirectional_direct(p),
            ),
            (
                ColoringMode::Bidirectional,
                Coloring::bidirectional_substitution(p),
            ),
        ]);
    for (mode, c) in strategies {
        prop_assert_eq!(c.mode(), mode);
        prop_assert!(c.validate().is_ok(), "{:?}: {:?}", mode, c.validate());
        let recovered = round_trip(&c, &values);
        // Direct recovery is bit-exact; substitution to 1e-12 relative.
        let tol = if c.is_direct() { 0.0 } else { 1e-12 };
        prop_assert!(
            recovered
                .iter()
                .zip(&values)
                .all(|(a, b)| a.to_bits() == b.to_bits() || (a - b).abs() <= tol * b.abs()),
            "{:?} recovery differs",
            mode
        );
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn every_mode_recovers_exactly(p in pattern(), seed in any::<u64>()) {
        check_all_modes(&p, seed)?;
    }

    #[test]
    fn every_mode_recovers_exactly_with_dense_lines(p in arrowish(), seed in any::<u64>()) {
        check_all_modes(&p, seed)?;
    }

    #[test]
    fn color_counts_respect_bounds(p in arrowish()) {
        let f = Coloring::forward(&p);
        let r = Coloring::reverse(&p);
        let b = Coloring::bidirectional(&p);
        let best = Coloring::best(&p);
        prop_assert!(structurally_orthogonal(&p, f.fwd_groups()));
        prop_assert!(structurally_orthogonal(&p.transpose(), r.rev_groups()));
        prop_assert!(f.n_fwd() >= max_row_count(&p) && f.n_fwd() <= p.ncols());
        prop_assert!(r.n_rev() >= max_col_count(&p) && r.n_rev() <= p.nrows());
        prop_assert_eq!(f.n_rev(), 0);
        prop_assert_eq!(r.n_fwd(), 0);
        prop_assert!(b.n_total() <= f.n_fwd().min(r.n_rev()));
        let direct = Coloring::bidirectional_direct(&p);
        prop_assert!(direct.is_direct());
        prop_assert_eq!(direct.n_substituted(), 0);
        prop_assert!(b.n_total() <= direct.n_total());
        prop_assert!(b.is_direct() || b.n_total() < direct.n_total());
        prop_assert_eq!(best.n_total(), f.n_total().min(r.n_total()).min(b.n_total()));
        prop_assert_ne!(best.mode(), ColoringMode::ForwardUncolored);
    }

    #[test]
    fn compress_sums_group_members(p in pattern(), seed in any::<u64>()) {
        // Check compress against a dense matrix product for the bidirectional coloring.
        let c = Coloring::bidirectional(&p);
        let values = values_for(&p, seed);
        let mut dense = vec![vec![0.0; p.ncols()]; p.nrows()];
        for (k, (i, j)) in p.entries().enumerate() {
            dense[i][j] = values[k];
        }
        let (fwd, rev) = compress(&c, &values);
        for (g, y) in c.fwd_groups().iter().zip(&fwd) {
            for i in 0..p.nrows() {
                let expect: f64 = g.iter().map(|&j| dense[i][j]).sum();
                prop_assert!((expect - y[i]).abs() <= 1e-12 * (1.0 + expect.abs()));
            }
        }
        for (g, z) in c.rev_groups().iter().zip(&rev) {
            for j in 0..p.ncols() {
                let expect: f64 = g.iter().map(|&i| dense[i][j]).sum();
                prop_assert!((expect - z[j]).abs() <= 1e-12 * (1.0 + expect.abs()));
            }
        }
    }

    #[test]
    fn one_color_is_valid_iff_rows_have_one_nonzero(p in pattern()) {
        let dirs = vec![dymos_sparse::Direction::Forward; p.nnz()];
        let colors: Vec<Option<usize>> =
            (0..p.ncols()).map(|j| (!p.col(j).is_empty()).then_some(0)).collect();
        let no_rows = vec![None; p.nrows()];
        let c = Coloring::from_parts(ColoringMode::Forward, p.clone(), colors, no_rows, &dirs);
        prop_assert_eq!(c.is_ok(), p.nnz() == 0 || max_row_count(&p) <= 1);
    }

    #[test]
    fn transpose_is_an_involution(p in pattern()) {
        let t = p.transpose();
        prop_assert_eq!(t.nnz(), p.nnz());
        prop_assert!(t.entries().all(|(j, i)| p.contains(i, j)));
        prop_assert_eq!(t.transpose(), p);
    }

    #[test]
    fn union_contains_both(a in pattern(), bits in prop::collection::vec(any::<bool>(), 1600)) {
        let (m, n) = (a.nrows(), a.ncols());
        let picked = (0..m * n).filter(|&k| bits[k] && k % 7 == 0);
        let b = Pattern::new(m, n, picked.map(|k| (k / n, k % n))).unwrap();
        let u = a.union(&b).unwrap();
        prop_assert_eq!(&u, &b.union(&a).unwrap());
        let in_either = u.entries().filter(|&(i, j)| a.contains(i, j) || b.contains(i, j));
        prop_assert_eq!(u.nnz(), in_either.count());
        prop_assert!(a.entries().chain(b.entries()).all(|(i, j)| u.contains(i, j)));
        prop_assert_eq!(u, Pattern::new(m, n, a.entries().chain(b.entries())).unwrap());
    }

    #[test]
    fn select_matches_dense(p in pattern(), picks in prop::collection::vec(0usize..40, 0..50)) {
        let rows: Vec<usize> = picks.iter().map(|&i| i % p.nrows()).collect();
        let cols: Vec<usize> = picks.iter().map(|&j| j % p.ncols()).collect();
        let dense = p.to_dense_bool();
        let sr = p.select_rows(&rows).to_dense_bool();
        prop_assert!(rows.iter().enumerate().all(|(r, &i)| sr[r] == dense[i]));
        let sc = p.select_cols(&cols).to_dense_bool();
        let same = |i: usize| cols.iter().enumerate().all(|(c, &j)| sc[i][c] == dense[i][j]);
        prop_assert!((0..p.nrows()).all(same));
    }
}
