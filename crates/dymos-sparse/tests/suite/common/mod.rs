//! Pattern builders and round-trip helpers shared by the integration tests.
#![allow(dead_code)]

pub mod fixture;

use dymos_sparse::{Coloring, Pattern, compress};

/// `n x n` band with `lower` sub- and `upper` super-diagonals.
pub fn banded(n: usize, lower: usize, upper: usize) -> Pattern {
    let entries =
        (0..n).flat_map(|j| (j.saturating_sub(upper)..(j + lower + 1).min(n)).map(move |i| (i, j)));
    Pattern::new(n, n, entries).unwrap()
}

/// `n x n` tridiagonal pattern.
pub fn tridiagonal(n: usize) -> Pattern {
    banded(n, 1, 1)
}

/// `n x n` block diagonal with `b x b` dense blocks (the last block may be smaller).
pub fn block_diagonal(n: usize, b: usize) -> Pattern {
    let entries = (0..n).flat_map(|i| {
        let start = i / b * b;
        (start..(start + b).min(n)).map(move |j| (i, j))
    });
    Pattern::new(n, n, entries).unwrap()
}

/// Block diagonal (`b x b` blocks) plus a dense last row and a dense last column.
pub fn arrowhead(n: usize, b: usize) -> Pattern {
    let dense = (0..n).flat_map(|k| [(n - 1, k), (k, n - 1)]);
    let p = block_diagonal(n, b);
    let entries: Vec<_> = p.entries().chain(dense).collect();
    Pattern::new(n, n, entries).unwrap()
}

/// Deterministic pseudo-random values, one per nonzero, all distinct and nonzero.
pub fn values_for(p: &Pattern, seed: u64) -> Vec<f64> {
    let mut s = seed
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    (0..p.nnz())
        .map(|k| {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let frac = (s >> 11) as f64 / (1u64 << 53) as f64;
            (k as f64 + 1.0) * (if s & 1 == 0 { 1.0 } else { -1.0 }) * (1.0 + frac)
        })
        .collect()
}

/// Compresses `values`, recovers them and returns the recovered values.
pub fn round_trip(c: &Coloring, values: &[f64]) -> Vec<f64> {
    let (fwd, rev) = compress(c, values);
    assert_eq!(fwd.len(), c.n_fwd());
    assert_eq!(rev.len(), c.n_rev());
    let mut out = vec![f64::NAN; values.len()];
    c.recover(&fwd, &rev, &mut out).unwrap();
    out
}

/// The largest number of nonzeros in any row (a lower bound on forward colors).
pub fn max_row_count(p: &Pattern) -> usize {
    p.row_counts().into_iter().max().unwrap_or(0)
}

/// The largest number of nonzeros in any column (a lower bound on reverse colors).
pub fn max_col_count(p: &Pattern) -> usize {
    p.col_counts().into_iter().max().unwrap_or(0)
}
