//! Pattern construction and algebra.

use crate::common;

use common::tridiagonal;
use dymos_sparse::{Coo, Pattern, SparseError};

#[test]
fn new_merges_duplicates_and_sorts() {
    let p = Pattern::new(3, 3, [(2, 1), (0, 1), (2, 1), (1, 0), (0, 1)]).unwrap();
    assert_eq!(p.nnz(), 3);
    assert_eq!(p.col_ptr(), &[0, 1, 3, 3]);
    assert_eq!(p.row_idx(), &[1, 0, 2]);
    assert_eq!(p.col(1), &[0, 2]);
    assert!(p.col(2).is_empty());
    assert_eq!(
        p.entries().collect::<Vec<_>>(),
        vec![(1, 0), (0, 1), (2, 1)]
    );
}

#[test]
fn new_rejects_out_of_range() {
    let err = Pattern::new(2, 3, [(0, 0), (2, 1)]).unwrap_err();
    assert_eq!(
        err,
        SparseError::EntryOutOfRange {
            row: 2,
            col: 1,
            nrows: 2,
            ncols: 3
        }
    );
    assert!(err.to_string().contains("(2, 1)"));
    assert!(Pattern::new(2, 3, [(0, 3)]).is_err());
}

#[test]
fn empty_and_dense() {
    let e = Pattern::empty(3, 4);
    assert_eq!((e.nrows(), e.ncols(), e.nnz()), (3, 4, 0));
    assert_eq!(e.col_ptr(), &[0; 5]);
    let d = Pattern::dense(2, 3);
    assert_eq!(d.nnz(), 6);
    assert_eq!(d.to_dense_bool(), vec![vec![true; 3]; 2]);
    assert_eq!(
        d,
        Pattern::new(2, 3, (0..2).flat_map(|i| (0..3).map(move |j| (i, j)))).unwrap()
    );
    assert_eq!(Pattern::dense(0, 3).nnz(), 0);
}

#[test]
fn position_and_contains() {
    let p = tridiagonal(5);
    for (k, (i, j)) in p.entries().enumerate() {
        assert_eq!(p.position(i, j), Some(k));
    }
    assert_eq!(p.position(0, 2), None);
    assert_eq!(p.position(9, 0), None);
    assert_eq!(p.position(0, 9), None);
    assert!(p.contains(1, 2));
    assert!(!p.contains(4, 0));
}

#[test]
fn transpose_twice_is_identity() {
    let p = Pattern::new(3, 5, [(0, 4), (2, 0), (1, 1), (2, 4), (0, 0)]).unwrap();
    let t = p.transpose();
    assert_eq!((t.nrows(), t.ncols()), (5, 3));
    assert_eq!(t.col(2), &[0, 4]);
    assert!(t.entries().all(|(j, i)| p.contains(i, j)));
    assert_eq!(t.nnz(), p.nnz());
    assert_eq!(t.transpose(), p);
}

#[test]
fn union_merges_and_checks_shape() {
    let a = Pattern::new(3, 2, [(0, 0), (2, 1)]).unwrap();
    let b = Pattern::new(3, 2, [(1, 0), (2, 1), (0, 1)]).unwrap();
    let u = a.union(&b).unwrap();
    assert_eq!(
        u,
        Pattern::new(3, 2, [(0, 0), (1, 0), (0, 1), (2, 1)]).unwrap()
    );
    assert_eq!(a.union(&Pattern::empty(3, 2)).unwrap(), a);
    let err = a.union(&Pattern::empty(2, 3)).unwrap_err();
    assert!(matches!(
        err,
        SparseError::ShapeMismatch { op: "union", .. }
    ));
}

#[test]
fn select_rows_renumbers_in_given_order() {
    // 3x3 with rows 0: {0}, 1: {1, 2}, 2: {0, 2}
    let p = Pattern::new(3, 3, [(0, 0), (1, 1), (1, 2), (2, 0), (2, 2)]).unwrap();
    let s = p.select_rows(&[2, 0]);
    assert_eq!((s.nrows(), s.ncols()), (2, 3));
    assert_eq!(
        s.to_dense_bool(),
        vec![vec![true, false, true], vec![true, false, false]]
    );
    let rep = p.select_rows(&[1, 1]);
    assert_eq!(rep.to_dense_bool(), vec![vec![false, true, true]; 2]);
    assert_eq!(p.select_rows(&[0, 1, 2]), p);
    assert!(p.select_rows(&[]).nnz() == 0);
}

#[test]
fn select_cols_renumbers_in_given_order() {
    let p = Pattern::new(3, 3, [(0, 0), (1, 1), (1, 2), (2, 0), (2, 2)]).unwrap();
    let s = p.select_cols(&[2, 0]);
    assert_eq!((s.nrows(), s.ncols()), (3, 2));
    assert_eq!(s.col(0), &[1, 2]);
    assert_eq!(s.col(1), &[0, 2]);
    // Selecting columns equals selecting rows of the transpose.
    assert_eq!(s.transpose(), p.transpose().select_rows(&[2, 0]));
}

#[test]
fn select_out_of_range_is_an_error() {
    let p = tridiagonal(4);
    assert_eq!(
        p.try_select_rows(&[0, 4]).unwrap_err(),
        SparseError::IndexOutOfRange {
            axis: "row",
            index: 4,
            len: 4
        }
    );
    assert!(p.try_select_cols(&[7]).is_err());
}

#[test]
#[should_panic(expected = "out of range")]
fn select_rows_panics_out_of_range() {
    tridiagonal(4).select_rows(&[5]);
}

#[test]
fn coo_round_trip_and_errors() {
    let p = tridiagonal(4);
    let coo = p.to_coo();
    assert_eq!(coo.rows.len(), p.nnz());
    assert_eq!(coo.to_pattern().unwrap(), p);
    let bad = Coo {
        nrows: 2,
        ncols: 2,
        rows: vec![0, 1],
        cols: vec![0],
    };
    assert!(matches!(
        bad.to_pattern(),
        Err(SparseError::LengthMismatch { .. })
    ));
    let out = Coo {
        nrows: 2,
        ncols: 2,
        rows: vec![0, 2],
        cols: vec![0, 0],
    };
    assert!(matches!(
        out.to_pattern(),
        Err(SparseError::EntryOutOfRange { .. })
    ));
}

#[test]
fn from_csc_checks_invariants() {
    let p = tridiagonal(3);
    let q = Pattern::from_csc(3, 3, p.col_ptr().to_vec(), p.row_idx().to_vec()).unwrap();
    assert_eq!(p, q);
    assert!(Pattern::from_csc(3, 3, vec![0, 1], vec![0]).is_err());
    assert!(Pattern::from_csc(2, 1, vec![0, 2], vec![1, 0]).is_err());
    assert!(Pattern::from_csc(2, 1, vec![0, 2], vec![0, 0]).is_err());
    assert!(Pattern::from_csc(2, 1, vec![0, 1], vec![2]).is_err());
    assert!(Pattern::from_csc(2, 2, vec![0, 2, 1], vec![0, 1]).is_err());
    assert!(Pattern::from_csc(2, 1, vec![1, 1], vec![0]).is_err());
}

#[test]
fn counts() {
    let p = Pattern::new(2, 3, [(0, 0), (0, 1), (0, 2), (1, 2)]).unwrap();
    assert_eq!(p.row_counts(), vec![3, 1]);
    assert_eq!(p.col_counts(), vec![1, 1, 2]);
}
