//! A row-wise (CSR) view of a pattern that remembers each entry's CSC index.

use crate::Pattern;

/// Row-major index of a [`Pattern`]: row `i` holds the columns `col[row_ptr[i]..row_ptr[i + 1]]`
/// (sorted), and `entry[p]` is the CSC index of the entry stored at CSR position `p`.
#[derive(Clone, Debug)]
pub(crate) struct RowIndex {
    pub(crate) row_ptr: Vec<usize>,
    pub(crate) col: Vec<usize>,
    pub(crate) entry: Vec<usize>,
}

impl RowIndex {
    /// Builds the row index in `O(nnz + nrows + ncols)`.
    pub(crate) fn new(p: &Pattern) -> RowIndex {
        let mut row_ptr = vec![0usize; p.nrows() + 1];
        for &i in p.row_idx() {
            row_ptr[i + 1] += 1;
        }
        for i in 0..p.nrows() {
            row_ptr[i + 1] += row_ptr[i];
        }
        let mut next = row_ptr.clone();
        let mut col = vec![0usize; p.nnz()];
        let mut entry = vec![0usize; p.nnz()];
        for j in 0..p.ncols() {
            for k in p.col_range(j) {
                let i = p.row_idx()[k];
                col[next[i]] = j;
                entry[next[i]] = k;
                next[i] += 1;
            }
        }
        RowIndex {
            row_ptr,
            col,
            entry,
        }
    }

    /// CSR positions of row `i`.
    pub(crate) fn range(&self, i: usize) -> std::ops::Range<usize> {
        self.row_ptr[i]..self.row_ptr[i + 1]
    }
}
