//! The compressed sparse column (CSC) sparsity pattern: construction and queries.

use crate::SparseError;

/// A sparsity pattern in compressed sparse column (CSC) form.
///
/// Column `j` holds the row indices `row_idx()[col_ptr()[j]..col_ptr()[j + 1]]`, which are
/// sorted and unique. The position of an entry in this order (its *CSC index*) is how the
/// values of a matrix with this pattern are laid out everywhere in this crate.
///
/// # Example
/// ```
/// use dymos_sparse::Pattern;
/// let p = Pattern::new(3, 2, [(2, 0), (0, 0), (1, 1), (2, 0)]).unwrap();
/// assert_eq!(p.nnz(), 3); // the duplicate (2, 0) is merged
/// assert_eq!(p.col(0), &[0, 2]);
/// assert_eq!(p.position(1, 1), Some(2));
/// ```
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub struct Pattern {
    pub(crate) nrows: usize,
    pub(crate) ncols: usize,
    pub(crate) col_ptr: Vec<usize>,
    pub(crate) row_idx: Vec<usize>,
}

impl Pattern {
    /// Builds a pattern from `(row, col)` pairs given in any order; duplicates are merged.
    ///
    /// Returns [`SparseError::EntryOutOfRange`] if a pair lies outside `nrows x ncols`.
    pub fn new(
        nrows: usize,
        ncols: usize,
        entries: impl IntoIterator<Item = (usize, usize)>,
    ) -> Result<Pattern, SparseError> {
        let entries: Vec<(usize, usize)> = entries.into_iter().collect();
        let mut counts = vec![0usize; ncols + 1];
        for &(row, col) in &entries {
            if row >= nrows || col >= ncols {
                return Err(SparseError::EntryOutOfRange {
                    row,
                    col,
                    nrows,
                    ncols,
                });
            }
            counts[col + 1] += 1;
        }
        for j in 0..ncols {
            counts[j + 1] += counts[j];
        }
        let mut next = counts.clone();
        let mut rows = vec![0usize; entries.len()];
        for &(row, col) in &entries {
            rows[next[col]] = row;
            next[col] += 1;
        }
        // Sort and deduplicate each column, compacting in place.
        let mut col_ptr = Vec::with_capacity(ncols + 1);
        col_ptr.push(0);
        let mut write = 0;
        for j in 0..ncols {
            let (start, end) = (counts[j], counts[j + 1]);
            rows[start..end].sort_unstable();
            let mut last = None;
            for read in start..end {
                let r = rows[read];
                if last != Some(r) {
                    rows[write] = r;
                    write += 1;
                    last = Some(r);
                }
            }
            col_ptr.push(write);
        }
        rows.truncate(write);
        Ok(Pattern {
            nrows,
            ncols,
            col_ptr,
            row_idx: rows,
        })
    }

    /// Builds a pattern from raw CSC arrays, checking every invariant.
    ///
    /// `col_ptr` must have length `ncols + 1`, start at 0, be non-decreasing and end at
    /// `row_idx.len()`; the rows of each column must be strictly increasing and `< nrows`.
    pub fn from_csc(
        nrows: usize,
        ncols: usize,
        col_ptr: Vec<usize>,
        row_idx: Vec<usize>,
    ) -> Result<Pattern, SparseError> {
        if col_ptr.len() != ncols + 1 {
            return Err(SparseError::InvalidCsc(format!(
                "col_ptr has length {}, expected ncols + 1 = {}",
                col_ptr.len(),
                ncols + 1
            )));
        }
        if col_ptr[0] != 0 || col_ptr[ncols] != row_idx.len() {
            return Err(SparseError::InvalidCsc(format!(
                "col_ptr must start at 0 and end at row_idx.len() = {}",
                row_idx.len()
            )));
        }
        for j in 0..ncols {
            if col_ptr[j] > col_ptr[j + 1] {
                return Err(SparseError::InvalidCsc(format!(
                    "col_ptr decreases at column {j}"
                )));
            }
            let rows = &row_idx[col_ptr[j]..col_ptr[j + 1]];
            if let Some(&r) = rows.iter().find(|&&r| r >= nrows) {
                return Err(SparseError::EntryOutOfRange {
                    row: r,
                    col: j,
                    nrows,
                    ncols,
                });
            }
            if rows.windows(2).any(|w| w[0] >= w[1]) {
                return Err(SparseError::InvalidCsc(format!(
                    "row indices of column {j} are not strictly increasing"
                )));
            }
        }
        Ok(Pattern {
            nrows,
            ncols,
            col_ptr,
            row_idx,
        })
    }

    /// The pattern with no nonzeros.
    pub fn empty(nrows: usize, ncols: usize) -> Pattern {
        Pattern {
            nrows,
            ncols,
            col_ptr: vec![0; ncols + 1],
            row_idx: Vec::new(),
        }
    }

    /// The pattern in which every entry is a nonzero.
    pub fn dense(nrows: usize, ncols: usize) -> Pattern {
        Pattern {
            nrows,
            ncols,
            col_ptr: (0..=ncols).map(|j| j * nrows).collect(),
            row_idx: (0..ncols).flat_map(|_| 0..nrows).collect(),
        }
    }

    /// Number of rows.
    pub fn nrows(&self) -> usize {
        self.nrows
    }

    /// Number of columns.
    pub fn ncols(&self) -> usize {
        self.ncols
    }

    /// Number of structural nonzeros.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Column pointers: column `j` occupies `col_ptr()[j]..col_ptr()[j + 1]`.
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// Row indices of all nonzeros, column by column.
    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    /// The sorted row indices of column `j`.
    ///
    /// # Panics
    /// If `j >= ncols()`.
    pub fn col(&self, j: usize) -> &[usize] {
        &self.row_idx[self.col_ptr[j]..self.col_ptr[j + 1]]
    }

    /// The CSC indices of column `j`'s nonzeros, `col_ptr()[j]..col_ptr()[j + 1]`.
    ///
    /// # Panics
    /// If `j >= ncols()`.
    pub fn col_range(&self, j: usize) -> std::ops::Range<usize> {
        self.col_ptr[j]..self.col_ptr[j + 1]
    }

    /// All nonzeros as `(row, col)` pairs in CSC order.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.ncols).flat_map(move |j| self.col(j).iter().map(move |&i| (i, j)))
    }

    /// The CSC index of entry `(row, col)`, or `None` if it is not a nonzero (or out of range).
    pub fn position(&self, row: usize, col: usize) -> Option<usize> {
        if col >= self.ncols {
            return None;
        }
        self.col(col)
            .binary_search(&row)
            .ok()
            .map(|k| self.col_ptr[col] + k)
    }

    /// Whether `(row, col)` is a structural nonzero.
    pub fn contains(&self, row: usize, col: usize) -> bool {
        self.position(row, col).is_some()
    }

    /// Number of nonzeros in each row.
    pub fn row_counts(&self) -> Vec<usize> {
        let mut counts = vec![0; self.nrows];
        for &i in &self.row_idx {
            counts[i] += 1;
        }
        counts
    }

    /// Number of nonzeros in each column.
    pub fn col_counts(&self) -> Vec<usize> {
        self.col_ptr.windows(2).map(|w| w[1] - w[0]).collect()
    }
}
