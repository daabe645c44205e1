//! The error type of this crate.

/// Errors raised by pattern construction, pattern algebra and Jacobian recovery.
#[derive(thiserror::Error, Debug, Clone, PartialEq, Eq)]
#[non_exhaustive]
pub enum SparseError {
    /// A `(row, col)` entry lies outside the pattern's shape.
    #[error("entry ({row}, {col}) is out of range for a {nrows}x{ncols} pattern")]
    EntryOutOfRange {
        /// Row index of the offending entry.
        row: usize,
        /// Column index of the offending entry.
        col: usize,
        /// Number of rows of the pattern.
        nrows: usize,
        /// Number of columns of the pattern.
        ncols: usize,
    },
    /// A row or column index passed to a selection lies outside the pattern.
    #[error("{axis} index {index} is out of range for a pattern with {len} {axis}s")]
    IndexOutOfRange {
        /// `"row"` or `"column"`.
        axis: &'static str,
        /// The offending index.
        index: usize,
        /// The number of rows or columns available.
        len: usize,
    },
    /// Two patterns that must have the same shape do not.
    #[error("shape mismatch in {op}: {left_rows}x{left_cols} vs {right_rows}x{right_cols}")]
    ShapeMismatch {
        /// The operation that needed equal shapes.
        op: &'static str,
        /// Rows of the left operand.
        left_rows: usize,
        /// Columns of the left operand.
        left_cols: usize,
        /// Rows of the right operand.
        right_rows: usize,
        /// Columns of the right operand.
        right_cols: usize,
    },
    /// A slice argument has the wrong length.
    #[error("{what} has length {got}, expected {expected}")]
    LengthMismatch {
        /// Which argument (for example `"values"` or `"fwd[2]"`).
        what: String,
        /// The length required.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// Raw CSC arrays do not describe a valid pattern.
    #[error("invalid CSC structure: {0}")]
    InvalidCsc(String),
    /// A coloring does not allow exact direct recovery of every nonzero.
    #[error("invalid coloring: {0}")]
    InvalidColoring(String),
}
