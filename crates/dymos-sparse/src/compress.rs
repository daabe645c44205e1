//! Compression of a known Jacobian into the seed products of a coloring.

use crate::Coloring;

/// Compresses a Jacobian with known nonzeros (in the CSC order of `c.pattern()`) into the
/// forward and reverse seed products that [`Coloring::recover`] expects.
///
/// Returns `(fwd, rev)`: `fwd[c]` (length `nrows`) is `J` times the sum of the unit vectors
/// of `c.fwd_groups()[c]`, and `rev[c]` (length `ncols`) is the sum of the unit row vectors of
/// `c.rev_groups()[c]` times `J`. Meant for tests and benchmarks.
///
/// # Panics
/// If `values.len() != c.pattern().nnz()`.
///
/// # Example
/// ```
/// use dymos_sparse::{compress, Coloring, Pattern};
/// let p = Pattern::new(2, 2, [(0, 0), (1, 1)]).unwrap();
/// let c = Coloring::forward(&p);
/// let (fwd, rev) = compress(&c, &[3.0, 4.0]);
/// assert_eq!(fwd, vec![vec![3.0, 4.0]]);
/// assert!(rev.is_empty());
/// ```
pub fn compress(c: &Coloring, values: &[f64]) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let p = c.pattern();
    assert_eq!(
        values.len(),
        p.nnz(),
        "compress: values has length {}, expected nnz = {}",
        values.len(),
        p.nnz()
    );
    let mut fwd = vec![vec![0.0; p.nrows()]; c.n_fwd()];
    let mut rev = vec![vec![0.0; p.ncols()]; c.n_rev()];
    for (j, &col_color) in c.col_colors().iter().enumerate() {
        for k in p.col_range(j) {
            let i = p.row_idx()[k];
            if let Some(cc) = col_color {
                fwd[cc][i] += values[k];
            }
            if let Some(rc) = c.row_colors()[i] {
                rev[rc][j] += values[k];
            }
        }
    }
    (fwd, rev)
}
