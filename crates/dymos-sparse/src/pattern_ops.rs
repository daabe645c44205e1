//! Pattern algebra: transpose, union, submatrix selection and conversions.

use crate::{Coo, Pattern, SparseError};

impl Pattern {
    /// The transposed pattern (`ncols x nrows`).
    pub fn transpose(&self) -> Pattern {
        let mut row_ptr = vec![0usize; self.nrows + 1];
        for &i in &self.row_idx {
            row_ptr[i + 1] += 1;
        }
        for i in 0..self.nrows {
            row_ptr[i + 1] += row_ptr[i];
        }
        let mut next = row_ptr.clone();
        let mut cols = vec![0usize; self.nnz()];
        // Columns are visited in increasing order, so each row's list comes out sorted.
        for (i, j) in self.entries() {
            cols[next[i]] = j;
            next[i] += 1;
        }
        Pattern {
            nrows: self.ncols,
            ncols: self.nrows,
            col_ptr: row_ptr,
            row_idx: cols,
        }
    }

    /// The pattern as COO triplets in CSC order.
    pub fn to_coo(&self) -> Coo {
        let (rows, cols) = self.entries().unzip();
        Coo {
            nrows: self.nrows,
            ncols: self.ncols,
            rows,
            cols,
        }
    }

    /// The union of two patterns of the same shape.
    ///
    /// Returns [`SparseError::ShapeMismatch`] if the shapes differ.
    pub fn union(&self, other: &Pattern) -> Result<Pattern, SparseError> {
        if self.nrows != other.nrows || self.ncols != other.ncols {
            return Err(SparseError::ShapeMismatch {
                op: "union",
                left_rows: self.nrows,
                left_cols: self.ncols,
                right_rows: other.nrows,
                right_cols: other.ncols,
            });
        }
        let mut col_ptr = Vec::with_capacity(self.ncols + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::with_capacity(self.nnz().max(other.nnz()));
        for j in 0..self.ncols {
            let (a, b) = (self.col(j), other.col(j));
            let (mut x, mut y) = (0, 0);
            while x < a.len() || y < b.len() {
                let next = match (a.get(x), b.get(y)) {
                    (Some(&r), Some(&s)) if r == s => {
                        x += 1;
                        y += 1;
                        r
                    }
                    (Some(&r), Some(&s)) if r < s => {
                        x += 1;
                        r
                    }
                    (Some(_), Some(&s)) | (None, Some(&s)) => {
                        y += 1;
                        s
                    }
                    (Some(&r), None) => {
                        x += 1;
                        r
                    }
                    (None, None) => unreachable!(),
                };
                row_idx.push(next);
            }
            col_ptr.push(row_idx.len());
        }
        Ok(Pattern {
            nrows: self.nrows,
            ncols: self.ncols,
            col_ptr,
            row_idx,
        })
    }

    /// The submatrix of the given rows (in the order given; repeats allowed), all columns.
    ///
    /// Row `r` of the result is row `rows[r]` of `self`.
    ///
    /// # Panics
    /// If an index is out of range; see [`Pattern::try_select_rows`].
    pub fn select_rows(&self, rows: &[usize]) -> Pattern {
        self.try_select_rows(rows).unwrap_or_else(|e| panic!("{e}"))
    }

    /// The submatrix of the given columns (in the order given; repeats allowed), all rows.
    ///
    /// Column `c` of the result is column `cols[c]` of `self`.
    ///
    /// # Panics
    /// If an index is out of range; see [`Pattern::try_select_cols`].
    pub fn select_cols(&self, cols: &[usize]) -> Pattern {
        self.try_select_cols(cols).unwrap_or_else(|e| panic!("{e}"))
    }

    /// Fallible [`Pattern::select_rows`]: [`SparseError::IndexOutOfRange`] on a bad index.
    pub fn try_select_rows(&self, rows: &[usize]) -> Result<Pattern, SparseError> {
        check_indices("row", rows, self.nrows)?;
        // new_of[new_ptr[i]..new_ptr[i + 1]] lists the new rows that copy old row i.
        let mut new_ptr = vec![0usize; self.nrows + 1];
        for &i in rows {
            new_ptr[i + 1] += 1;
        }
        for i in 0..self.nrows {
            new_ptr[i + 1] += new_ptr[i];
        }
        let mut next = new_ptr.clone();
        let mut new_of = vec![0usize; rows.len()];
        for (r, &i) in rows.iter().enumerate() {
            new_of[next[i]] = r;
            next[i] += 1;
        }
        let mut col_ptr = Vec::with_capacity(self.ncols + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::new();
        for j in 0..self.ncols {
            let start = row_idx.len();
            for &i in self.col(j) {
                row_idx.extend_from_slice(&new_of[new_ptr[i]..new_ptr[i + 1]]);
            }
            row_idx[start..].sort_unstable();
            col_ptr.push(row_idx.len());
        }
        Ok(Pattern {
            nrows: rows.len(),
            ncols: self.ncols,
            col_ptr,
            row_idx,
        })
    }

    /// Fallible [`Pattern::select_cols`]: [`SparseError::IndexOutOfRange`] on a bad index.
    pub fn try_select_cols(&self, cols: &[usize]) -> Result<Pattern, SparseError> {
        check_indices("column", cols, self.ncols)?;
        let mut col_ptr = Vec::with_capacity(cols.len() + 1);
        col_ptr.push(0);
        let mut row_idx = Vec::new();
        for &j in cols {
            row_idx.extend_from_slice(self.col(j));
            col_ptr.push(row_idx.len());
        }
        Ok(Pattern {
            nrows: self.nrows,
            ncols: cols.len(),
            col_ptr,
            row_idx,
        })
    }

    /// The pattern as a row-major boolean matrix (for tests and plots).
    pub fn to_dense_bool(&self) -> Vec<Vec<bool>> {
        let mut dense = vec![vec![false; self.ncols]; self.nrows];
        for (i, j) in self.entries() {
            dense[i][j] = true;
        }
        dense
    }
}

fn check_indices(axis: &'static str, indices: &[usize], len: usize) -> Result<(), SparseError> {
    match indices.iter().find(|&&k| k >= len) {
        Some(&index) => Err(SparseError::IndexOutOfRange { axis, index, len }),
        None => Ok(()),
    }
}
