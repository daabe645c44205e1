//! Rows of the total Jacobian that are declared linear and are linear in fact: computed once,
//! left out of the coloring.
//!
//! A pseudospectral defect with a dense constant block (the Birkhoff state defect
//! `X - x_a - B V` has every `V` in every row) needs as many colors as nodes, forward or
//! reverse. Its Jacobian never changes, so, as OpenMDAO does for linear constraints, those
//! rows are computed once (colored among themselves) and every later evaluation colors only
//! the nonlinear rows. A row counts as linear only when it is declared so
//! ([`Constraint::linear`](crate::Constraint::linear)) *and* no component on a path from the
//! design variables to it has a partial that is not constant: a wrong declaration costs
//! colors, never a stale derivative.

use crate::model::{CompKind, Model};
use dymos_sparse::{Coloring, ColoringMode, Pattern};

/// The split of the total-Jacobian rows into linear (computed once) and nonlinear ones.
pub(crate) struct LinearRows {
    /// The `u` index of each row of the nonlinear sub-pattern.
    pub nl_u: Vec<usize>,
    /// The rows of the full pattern that are nonlinear, as a sub-pattern (same columns).
    pub nl_pattern: Pattern,
    /// For each entry of `nl_pattern` (CSC order), its position in the full pattern.
    pub nl_pos: Vec<usize>,
    /// The `u` index of each linear row.
    pub lin_u: Vec<usize>,
    /// The reverse seeding of the linear rows' sub-pattern: a reverse coloring where one is
    /// cheap to find ([`reverse_coloring_is_cheap`]), else one row per solve.
    pub lin_coloring: Coloring,
    /// For each entry of the linear sub-pattern (CSC order), its position in the full pattern.
    pub lin_pos: Vec<usize>,
    /// Per linear row `i`, its entries `lin_row_ptr[i]..lin_row_ptr[i + 1]` of
    /// `lin_row_entries` as (column, position in the linear sub-pattern's CSC order): each
    /// reverse product is scattered into the values as soon as it is solved, so only one
    /// batch of products is ever held (not one `ncols` vector per row).
    lin_row_ptr: Vec<usize>,
    lin_row_entries: Vec<(u32, u32)>,
    /// The linear rows' values, once computed.
    pub lin_values: Option<Vec<f64>>,
    /// The nonlinear rows' values of the last evaluation (a buffer kept between them).
    pub nl_values: Vec<f64>,
}

/// The rows (of `of_u`) declared linear whose output depends on the design variables only
/// through components with constant partials.
fn linear_in_fact(model: &Model, dr_du: &Pattern, of_u: &[usize], declared: &[bool]) -> Vec<bool> {
    let n = model.n_u();
    let mut tainted = vec![false; n];
    let mut stack = Vec::new();
    for comp in &model.comps {
        let constant = matches!(comp.kind, CompKind::Ivc)
            || comp.partials.iter().all(|d| d.constant.is_some());
        if !constant {
            for u in comp.u_range.clone() {
                if !tainted[u] {
                    tainted[u] = true;
                    stack.push(u);
                }
            }
        }
    }
    // Everything downstream of a nonconstant component is nonlinear.
    while let Some(j) = stack.pop() {
        for &i in dr_du.col(j) {
            if !tainted[i] {
                tainted[i] = true;
                stack.push(i);
            }
        }
    }
    of_u.iter()
        .zip(declared)
        .map(|(&u, &d)| d && !tainted[u])
        .collect()
}

/// The largest mean column count for which the linear rows are colored: a greedy reverse
/// coloring costs `O(sum over columns of nnz(col)^2)` per pass, so this bounds it by a
/// constant times the pattern's size.
const MAX_MEAN_COLUMN_COUNT_COLORED: usize = 64;

/// Whether a reverse coloring of `p` costs at most a constant times its size: the sum over
/// columns of the squared column counts is at most `MAX_MEAN_COLUMN_COUNT_COLORED` times
/// the number of nonzeros (true for block-diagonal blocks of bounded size, false for one
/// dense block of a hundred rows or more).
fn reverse_coloring_is_cheap(p: &Pattern) -> bool {
    let work: usize = (0..p.ncols()).map(|j| p.col(j).len().pow(2)).sum();
    work <= MAX_MEAN_COLUMN_COUNT_COLORED * p.nnz().max(1)
}

/// The sub-pattern of `rows` (increasing) of `full`, and the full position of each of its
/// entries. The rows keep their order, so the sub-pattern's CSC order is the full
/// pattern's order restricted to them: it is built column by column, already sorted, and
/// the positions are those of the kept entries (no sort and no search per entry).
fn sub_pattern(full: &Pattern, rows: &[usize]) -> (Pattern, Vec<usize>) {
    debug_assert!(rows.windows(2).all(|w| w[0] < w[1]));
    let mut new_row = vec![usize::MAX; full.nrows()];
    for (k, &r) in rows.iter().enumerate() {
        new_row[r] = k;
    }
    let (mut row_idx, mut pos) = (Vec::new(), Vec::new());
    let mut col_ptr = Vec::with_capacity(full.ncols() + 1);
    col_ptr.push(0);
    for j in 0..full.ncols() {
        for (p, &r) in full.col_range(j).zip(full.col(j)) {
            if new_row[r] != usize::MAX {
                row_idx.push(new_row[r]);
                pos.push(p);
            }
        }
        col_ptr.push(row_idx.len());
    }
    let sub = Pattern::from_csc(rows.len(), full.ncols(), col_ptr, row_idx)
        .expect("rows of a valid pattern, in order");
    debug_assert!(
        sub.entries()
            .zip(&pos)
            .all(|((r, c), &p)| full.position(rows[r], c) == Some(p))
    );
    (sub, pos)
}

/// The entries of `p` row by row, as (column, CSC position): the row pointers and the
/// entries (a counting sort by row; columns increase within a row).
fn by_rows(p: &Pattern) -> (Vec<usize>, Vec<(u32, u32)>) {
    let mut ptr = vec![0usize; p.nrows() + 1];
    for &r in p.row_idx() {
        ptr[r + 1] += 1;
    }
    for i in 0..p.nrows() {
        ptr[i + 1] += ptr[i];
    }
    let mut next = ptr.clone();
    let mut entries = vec![(0u32, 0u32); p.nnz()];
    for j in 0..p.ncols() {
        for (k, &r) in p.col_range(j).zip(p.col(j)) {
            entries[next[r]] = (j as u32, k as u32);
            next[r] += 1;
        }
    }
    (ptr, entries)
}

impl LinearRows {
    /// The split of `full` (rows parallel to `of_u`), or `None` when no row is linear in fact
    /// (then the whole pattern is colored, as before).
    pub fn new(
        model: &Model,
        dr_du: &Pattern,
        full: &Pattern,
        of_u: &[usize],
        declared: &[bool],
    ) -> Option<Self> {
        let lin = linear_in_fact(model, dr_du, of_u, declared);
        if !lin.iter().any(|&l| l) {
            return None;
        }
        let (lin_rows, nl_rows): (Vec<usize>, Vec<usize>) = (0..of_u.len()).partition(|&r| lin[r]);
        let (nl_pattern, nl_pos) = sub_pattern(full, &nl_rows);
        let (lin_pattern, lin_pos) = sub_pattern(full, &lin_rows);
        let (lin_row_ptr, lin_row_entries) = by_rows(&lin_pattern);
        // Rows that share no column share a reverse solve. Each segment's block of a
        // segmented pseudospectral defect touches only its own columns, so its rows color
        // in a number of colors independent of the number of segments (the solves, once,
        // are then linear in the nodes, not quadratic). A single dense block needs a color
        // per row whatever the coloring, and coloring it would cost more than the solves it
        // saves: seeded one row per solve.
        let lin_coloring = if reverse_coloring_is_cheap(&lin_pattern) {
            Coloring::compute(&lin_pattern, ColoringMode::Reverse)
        } else {
            Coloring::compute(&lin_pattern, ColoringMode::ReverseUncolored)
        };
        Some(LinearRows {
            nl_u: nl_rows.iter().map(|&r| of_u[r]).collect(),
            nl_pattern,
            nl_pos,
            lin_u: lin_rows.iter().map(|&r| of_u[r]).collect(),
            lin_coloring,
            lin_pos,
            lin_row_ptr,
            lin_row_entries,
            lin_values: None,
            nl_values: Vec::new(),
        })
    }

    /// Linear row `i`'s entries as (column, position in the linear sub-pattern's values).
    pub fn row_entries(&self, i: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.lin_row_entries[self.lin_row_ptr[i]..self.lin_row_ptr[i + 1]]
            .iter()
            .map(|&(j, k)| (j as usize, k as usize))
    }
}
