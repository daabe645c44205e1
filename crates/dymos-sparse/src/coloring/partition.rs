//! The [`Coloring`] type: how a Jacobian pattern is seeded and how its nonzeros are recovered.

use super::bidirectional::bidirectional_split;
use super::greedy::{SideColoring, color_side_polished};
use super::mode::{ColoringMode, Direction};
use super::side_graph::{Side, SideGraph};
use super::subst_search;
use super::substitution::SubstPlan;
use crate::row_index::RowIndex;
use crate::{Pattern, SparseError};

/// A coloring of a Jacobian pattern `J` (`nrows x ncols`) together with the recipe that
/// recovers `J`'s nonzeros from the compressed products.
///
/// Forward color `c` seeds the columns [`fwd_groups()[c]`](Coloring::fwd_groups) together:
/// the product `J * sum(e_j)` has length `nrows`. Reverse color `c` seeds the rows
/// [`rev_groups()[c]`](Coloring::rev_groups): the product `sum(e_i)^T * J` has length
/// `ncols`. Every nonzero is read directly (no arithmetic) from exactly one product entry,
/// so [`Coloring::recover`] is exact.
///
/// In the colored modes, a column (row) is seeded only if at least one nonzero is recovered
/// from it, so all-zero columns (rows) belong to no group. The uncolored modes seed every
/// column (row) on its own.
///
/// # Example
/// ```
/// use dymos_sparse::{Coloring, ColoringMode, Pattern};
/// // A dense last row on a diagonal: forward needs 4 colors, reverse needs 2.
/// let n = 4;
/// let p = Pattern::new(n, n, (0..n).flat_map(|i| [(i, i), (n - 1, i)])).unwrap();
/// assert_eq!(Coloring::forward(&p).n_fwd(), 4);
/// assert_eq!(Coloring::reverse(&p).n_rev(), 2);
/// let best = Coloring::best(&p);
/// assert!(best.n_total() <= 2);
/// best.validate().unwrap();
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Coloring {
    pub(crate) mode: ColoringMode,
    pub(crate) pattern: Pattern,
    pub(crate) fwd_groups: Vec<Vec<usize>>,
    pub(crate) rev_groups: Vec<Vec<usize>>,
    pub(crate) col_color: Vec<Option<usize>>,
    pub(crate) row_color: Vec<Option<usize>>,
    /// Per CSC entry: recovered from the forward product (else from the reverse one).
    pub(crate) fwd_entry: Vec<bool>,
    /// The substitution order, for a coloring that is not recovered directly.
    pub(crate) subst: Option<SubstPlan>,
}

impl Coloring {
    /// Column partition: structurally orthogonal columns share a color.
    ///
    /// Greedy distance-2 coloring of the column intersection graph, trying the
    /// largest-first, smallest-last and incidence-degree orderings (Coleman & Moré 1983)
    /// and keeping the fewest colors, then iterated greedy recoloring (bounded passes). The
    /// work is `O(sum over rows of nnz(row)^2)` per pass.
    pub fn forward(p: &Pattern) -> Coloring {
        Coloring::one_sided(p, Side::Columns, usize::MAX).expect("no limit")
    }

    /// Row partition: structurally orthogonal rows share a color (forward of the transpose).
    pub fn reverse(p: &Pattern) -> Coloring {
        Coloring::one_sided(p, Side::Rows, usize::MAX).expect("no limit")
    }

    /// One forward color per column.
    pub fn forward_uncolored(p: &Pattern) -> Coloring {
        let col_color = (0..p.ncols()).map(Some).collect();
        Coloring::assemble(
            ColoringMode::ForwardUncolored,
            p.clone(),
            col_color,
            vec![None; p.nrows()],
            vec![true; p.nnz()],
        )
    }

    /// One reverse color per row.
    pub fn reverse_uncolored(p: &Pattern) -> Coloring {
        let row_color = (0..p.nrows()).map(Some).collect();
        Coloring::assemble(
            ColoringMode::ReverseUncolored,
            p.clone(),
            vec![None; p.ncols()],
            row_color,
            vec![false; p.nnz()],
        )
    }

    /// Bidirectional partition (Coleman & Verma 1998): the fewer solves of
    /// [`Coloring::bidirectional_direct`] and [`Coloring::bidirectional_substitution`],
    /// preferring direct recovery on a tie.
    ///
    /// The total `n_fwd + n_rev` is never more than that of [`Coloring::forward`] or
    /// [`Coloring::reverse`]. [`Coloring::is_direct`] tells which recovery was kept.
    pub fn bidirectional(p: &Pattern) -> Coloring {
        let b = Coloring::bidirectional_substitution(p);
        let limit = b.n_total();
        let (f, r) = (
            Coloring::one_sided_below(p, Side::Columns, limit),
            Coloring::one_sided_below(p, Side::Rows, limit),
        );
        Coloring::bidirectional_given(p, b, f.as_ref(), r.as_ref())
    }

    /// The bidirectional coloring given the split search's result `b` and those one-sided
    /// colorings of `p` that might beat it: a one-sided coloring is also a bidirectional
    /// one (all forward, or all reverse), kept when it needs fewer solves than `b`. The
    /// one-sided searches are skipped when the clique bound (the densest row or column)
    /// rules them out, as a dense row and a dense column do.
    fn bidirectional_given(
        p: &Pattern,
        b: Coloring,
        f: Option<&Coloring>,
        r: Option<&Coloring>,
    ) -> Coloring {
        let best_one_sided = match (f, r) {
            (Some(f), Some(r)) => Some(if r.n_total() < f.n_total() { r } else { f }),
            (f, r) => f.or(r),
        };
        match best_one_sided {
            Some(c) if c.n_total() < b.n_total() => Coloring::assemble(
                ColoringMode::Bidirectional,
                p.clone(),
                c.col_color.clone(),
                c.row_color.clone(),
                c.fwd_entry.clone(),
            ),
            _ => b,
        }
    }

    /// Bidirectional partition with direct recovery: each nonzero is read from its column's
    /// forward product or from its row's reverse product, bit-exactly. Dense rows end up
    /// reverse and dense columns forward.
    pub fn bidirectional_direct(p: &Pattern) -> Coloring {
        let split = bidirectional_split(p);
        Coloring::assemble(
            ColoringMode::Bidirectional,
            p.clone(),
            split.cols.colors,
            split.rows.colors,
            split.fwd,
        )
    }

    /// Bidirectional partition with substitution recovery where it saves solves: starting
    /// from [`Coloring::bidirectional_direct`], color classes are eliminated as long as every
    /// nonzero can still be recovered, some by subtracting already recovered ones from a
    /// product entry (see [`Coloring::recover`] for the accuracy). Returns the direct
    /// coloring when no class can be eliminated. The search stops after a fixed work budget
    /// on large patterns.
    pub fn bidirectional_substitution(p: &Pattern) -> Coloring {
        let direct = Coloring::bidirectional_direct(p);
        match subst_search::improve(p, &direct.col_color, &direct.row_color) {
            Some(s) => {
                let fwd_entry = s.plan.fwd.clone();
                let mut c = Coloring::assemble(
                    ColoringMode::Bidirectional,
                    p.clone(),
                    s.col_color,
                    s.row_color,
                    fwd_entry,
                );
                if s.plan.n_indirect > 0 {
                    c.subst = Some(s.plan);
                }
                c
            }
            None => direct,
        }
    }

    /// Whether every nonzero is read directly from one product entry (bit-exact recovery).
    /// `false` only for a bidirectional coloring with substitution.
    pub fn is_direct(&self) -> bool {
        self.subst.is_none()
    }

    /// Number of nonzeros recovered by substitution (0 for direct recovery).
    pub fn n_substituted(&self) -> usize {
        self.subst.as_ref().map_or(0, |s| s.n_indirect)
    }

    /// The coloring of `p` in `mode`.
    pub fn compute(p: &Pattern, mode: ColoringMode) -> Coloring {
        match mode {
            ColoringMode::ForwardUncolored => Coloring::forward_uncolored(p),
            ColoringMode::ReverseUncolored => Coloring::reverse_uncolored(p),
            ColoringMode::Forward => Coloring::forward(p),
            ColoringMode::Reverse => Coloring::reverse(p),
            ColoringMode::Bidirectional => Coloring::bidirectional(p),
        }
    }

    /// The colored mode (forward, reverse or bidirectional) with the fewest total solves;
    /// ties prefer forward, then reverse.
    pub fn best(p: &Pattern) -> Coloring {
        // The one-sided colorings are searched once, only when their clique bound does not
        // exceed the split search's count (none that needs more can be chosen), and shared
        // with the bidirectional choice.
        let b = Coloring::bidirectional_substitution(p);
        let limit = b.n_total() + 1;
        let fwd = Coloring::one_sided_below(p, Side::Columns, limit);
        let rev = Coloring::one_sided_below(p, Side::Rows, limit);
        let bi = Coloring::bidirectional_given(p, b, fwd.as_ref(), rev.as_ref());
        let mut best_total = bi.n_total();
        let mut best = bi;
        // Allow a tie with the bidirectional result, but reverse must beat forward.
        if let Some(fwd) = fwd.filter(|f| f.n_total() <= best_total) {
            best_total = fwd.n_total();
            best = fwd;
        }
        let rev_limit = if best.mode == ColoringMode::Forward {
            best_total
        } else {
            best_total + 1
        };
        if let Some(rev) = rev.filter(|r| r.n_total() < rev_limit) {
            best = rev;
        }
        best
    }

    /// A coloring assembled from its parts, checked with [`Coloring::validate`].
    ///
    /// `col_colors[j]` is the forward color of column `j` (`None`: not seeded forward),
    /// `row_colors[i]` the reverse color of row `i`, and `directions[k]` tells where the
    /// nonzero with CSC index `k` is recovered from. Colors must be `0..n` with none unused.
    pub fn from_parts(
        mode: ColoringMode,
        pattern: Pattern,
        col_colors: Vec<Option<usize>>,
        row_colors: Vec<Option<usize>>,
        directions: &[Direction],
    ) -> Result<Coloring, SparseError> {
        check_len("col_colors", pattern.ncols(), col_colors.len())?;
        check_len("row_colors", pattern.nrows(), row_colors.len())?;
        check_len("directions", pattern.nnz(), directions.len())?;
        let fwd_entry = directions
            .iter()
            .map(|&d| d == Direction::Forward)
            .collect();
        let c = Coloring::assemble(mode, pattern, col_colors, row_colors, fwd_entry);
        c.validate()?;
        Ok(c)
    }

    /// The forward (reverse) coloring if it needs fewer than `limit` colors; `None` at once
    /// when the densest row (column) already needs `limit` or more. Otherwise the coloring
    /// is the unbounded one (polishing can bring a greedy count above `limit` below it).
    fn one_sided_below(p: &Pattern, side: Side, limit: usize) -> Option<Coloring> {
        let counts = match side {
            Side::Columns => p.row_counts(),
            Side::Rows => p.col_counts(),
        };
        if counts.into_iter().max().unwrap_or(0) >= limit {
            return None;
        }
        Coloring::one_sided(p, side, usize::MAX).filter(|c| c.n_total() < limit)
    }

    /// The forward or reverse coloring if it needs fewer than `limit` colors.
    fn one_sided(p: &Pattern, side: Side, limit: usize) -> Option<Coloring> {
        let fwd = vec![side == Side::Columns; p.nnz()];
        let rows = RowIndex::new(p);
        let colored = color_side_polished(&SideGraph::new(p, &rows, &fwd, side), limit)?;
        let none = |n| SideColoring {
            colors: vec![None; n],
            n_colors: 0,
        };
        let (cols, rws, mode) = match side {
            Side::Columns => (colored, none(p.nrows()), ColoringMode::Forward),
            Side::Rows => (none(p.ncols()), colored, ColoringMode::Reverse),
        };
        Some(Coloring::assemble(
            mode,
            p.clone(),
            cols.colors,
            rws.colors,
            fwd,
        ))
    }

    /// Builds the groups from the colors (no checks).
    pub(crate) fn assemble(
        mode: ColoringMode,
        pattern: Pattern,
        col_color: Vec<Option<usize>>,
        row_color: Vec<Option<usize>>,
        fwd_entry: Vec<bool>,
    ) -> Coloring {
        Coloring {
            mode,
            fwd_groups: groups(&col_color),
            rev_groups: groups(&row_color),
            pattern,
            col_color,
            row_color,
            fwd_entry,
            subst: None,
        }
    }

    /// The mode this coloring was computed for.
    pub fn mode(&self) -> ColoringMode {
        self.mode
    }

    /// Number of forward solves (column colors).
    pub fn n_fwd(&self) -> usize {
        self.fwd_groups.len()
    }

    /// Number of reverse solves (row colors).
    pub fn n_rev(&self) -> usize {
        self.rev_groups.len()
    }

    /// Total number of solves, `n_fwd() + n_rev()`.
    pub fn n_total(&self) -> usize {
        self.n_fwd() + self.n_rev()
    }

    /// Per forward color: the column indices seeded together (increasing).
    pub fn fwd_groups(&self) -> &[Vec<usize>] {
        &self.fwd_groups
    }

    /// Per reverse color: the row indices seeded together (increasing).
    pub fn rev_groups(&self) -> &[Vec<usize>] {
        &self.rev_groups
    }

    /// The forward color of each column (`None`: not seeded forward).
    pub fn col_colors(&self) -> &[Option<usize>] {
        &self.col_color
    }

    /// The reverse color of each row (`None`: not seeded in reverse).
    pub fn row_colors(&self) -> &[Option<usize>] {
        &self.row_color
    }

    /// Where the nonzero with CSC index `k` is recovered from.
    ///
    /// # Panics
    /// If `k >= pattern().nnz()`.
    pub fn entry_direction(&self, k: usize) -> Direction {
        if self.fwd_entry[k] {
            Direction::Forward
        } else {
            Direction::Reverse
        }
    }

    /// The Jacobian pattern that was colored.
    pub fn pattern(&self) -> &Pattern {
        &self.pattern
    }
}

/// `groups[c]` lists, in increasing order, the indices whose color is `c`.
fn groups(colors: &[Option<usize>]) -> Vec<Vec<usize>> {
    let n = colors.iter().flatten().map(|&c| c + 1).max().unwrap_or(0);
    let mut groups = vec![Vec::new(); n];
    for (v, c) in colors.iter().enumerate() {
        if let Some(c) = *c {
            groups[c].push(v);
        }
    }
    groups
}

pub(crate) fn check_len(what: &str, expected: usize, got: usize) -> Result<(), SparseError> {
    if expected == got {
        Ok(())
    } else {
        Err(SparseError::LengthMismatch {
            what: what.to_string(),
            expected,
            got,
        })
    }
}
