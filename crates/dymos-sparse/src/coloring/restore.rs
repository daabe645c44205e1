//! Rebuilding a [`Coloring`] from its colors alone (for a coloring read back from a cache).

use super::mode::ColoringMode;
use super::partition::{Coloring, check_len};
use super::substitution::plan;
use crate::row_index::RowIndex;
use crate::{Pattern, SparseError};

impl Coloring {
    /// The coloring of `pattern` with these column and row colors (`None`: not seeded),
    /// its recovery recipe rebuilt and the whole checked with [`Coloring::validate`].
    ///
    /// Every nonzero that is alone in one of its product entries is read directly; the
    /// others (bidirectional colorings only) by substitution, in an order found by
    /// propagation. This is how a cached coloring is trusted again: the colors alone are
    /// stored, and they must recover `pattern` exactly, else an error is returned.
    ///
    /// ```
    /// use dymos_sparse::{Coloring, ColoringMode, Pattern};
    /// let p = Pattern::new(3, 3, (0..3).flat_map(|i| [(i, i), (2, i)])).unwrap();
    /// let c = Coloring::bidirectional(&p);
    /// let again = Coloring::from_colors(c.mode(), p.clone(), c.col_colors().to_vec(),
    ///     c.row_colors().to_vec()).unwrap();
    /// assert_eq!((again.n_fwd(), again.n_rev()), (c.n_fwd(), c.n_rev()));
    /// // Colors that leave two nonzeros in one product entry are refused.
    /// assert!(Coloring::from_colors(ColoringMode::Forward, p, vec![Some(0); 3], vec![None; 3]).is_err());
    /// ```
    pub fn from_colors(
        mode: ColoringMode,
        pattern: Pattern,
        col_colors: Vec<Option<usize>>,
        row_colors: Vec<Option<usize>>,
    ) -> Result<Coloring, SparseError> {
        check_len("col_colors", pattern.ncols(), col_colors.len())?;
        check_len("row_colors", pattern.nrows(), row_colors.len())?;
        let max_col = col_colors.iter().flatten().max().copied();
        let max_row = row_colors.iter().flatten().max().copied();
        if max_col.is_some_and(|c| c >= pattern.ncols())
            || max_row.is_some_and(|c| c >= pattern.nrows())
        {
            return Err(SparseError::InvalidColoring(
                "a color is larger than the number of columns or rows".into(),
            ));
        }
        let rows = RowIndex::new(&pattern);
        let Some(order) = plan(&pattern, &rows, &col_colors, &row_colors) else {
            return Err(SparseError::InvalidColoring(
                "these colors do not recover every nonzero".into(),
            ));
        };
        let fwd_entry = order.fwd.clone();
        let mut c = Coloring::assemble(mode, pattern, col_colors, row_colors, fwd_entry);
        if order.n_indirect > 0 {
            c.subst = Some(order);
        }
        c.validate()?;
        Ok(c)
    }
}
