//! The coordinate (triplet) form of a pattern.

use crate::{Pattern, SparseError};

/// A sparsity pattern in coordinate form: nonzero `k` is `(rows[k], cols[k])`.
///
/// Entries may come in any order and may repeat; [`Coo::to_pattern`] sorts and merges them.
///
/// # Example
/// ```
/// use dymos_sparse::Coo;
/// let coo = Coo { nrows: 2, ncols: 2, rows: vec![1, 0, 1], cols: vec![0, 1, 0] };
/// let p = coo.to_pattern().unwrap();
/// assert_eq!(p.nnz(), 2);
/// assert_eq!(p.to_coo().to_pattern().unwrap(), p);
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash, Default)]
pub struct Coo {
    /// Number of rows.
    pub nrows: usize,
    /// Number of columns.
    pub ncols: usize,
    /// Row index of each nonzero.
    pub rows: Vec<usize>,
    /// Column index of each nonzero.
    pub cols: Vec<usize>,
}

impl Coo {
    /// Converts to a CSC [`Pattern`], merging duplicates.
    ///
    /// Returns [`SparseError::LengthMismatch`] if `rows` and `cols` differ in length and
    /// [`SparseError::EntryOutOfRange`] for an entry outside `nrows x ncols`.
    pub fn to_pattern(&self) -> Result<Pattern, SparseError> {
        if self.rows.len() != self.cols.len() {
            return Err(SparseError::LengthMismatch {
                what: "Coo::cols".to_string(),
                expected: self.rows.len(),
                got: self.cols.len(),
            });
        }
        Pattern::new(
            self.nrows,
            self.ncols,
            self.rows.iter().copied().zip(self.cols.iter().copied()),
        )
    }
}
