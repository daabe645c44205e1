//! The search for a bidirectional partition with direct recovery.
//!
//! Every nonzero is assigned to forward (F) or reverse (R) recovery; the columns are then
//! colored so that each F entry is alone in its row among the columns of its color, and the
//! rows so that each R entry is alone in its column among the rows of its color (see
//! [`SideGraph`]). Both colorings are exact-recovery conditions, so any split is correct;
//! the split only decides the cost `n_fwd + n_rev`.
//!
//! Splits come from *peeling*, in the spirit of the minimum-nonzero-count ordering of
//! Coleman & Verma (1998): repeatedly take the row or column with the most not-yet-assigned
//! nonzeros and assign them to its direction (a row's to R, a column's to F). Dense lines are
//! peeled first, so a dense row is recovered in reverse and a dense column forward. A
//! candidate split peels the first `k` lines and sends every remaining nonzero to F, or to R.
//! `k = 0` gives the plain forward and reverse colorings, so the result is never worse than
//! those. Candidates are tried in increasing order of a cheap bound (the densest line that the
//! rest leaves whole), skipped when their clique bound cannot beat the best total so far, and
//! a coloring aborts as soon as it cannot; this keeps dense lines and long bands cheap.

use super::greedy::{SideColoring, color_side, polish};
use super::side_graph::{Side, SideGraph};
use crate::Pattern;
use crate::buckets::Buckets;
use crate::row_index::RowIndex;

/// A bidirectional split and the colorings of both sides.
#[derive(Clone, Debug)]
pub(crate) struct BiSplit {
    /// Per CSC entry: recovered from a forward product.
    pub(crate) fwd: Vec<bool>,
    /// Column (forward) coloring.
    pub(crate) cols: SideColoring,
    /// Row (reverse) coloring.
    pub(crate) rows: SideColoring,
}

/// The peeling sequence: `step_of[k]` is the step that assigned entry `k`; step `s` peeled
/// `line[s]` (rows are `0..nrows`, columns `nrows..nrows + ncols`), which then had
/// `count_at[s]` unassigned nonzeros, and `line_is_col[s]` tells whether it was a column
/// (its nonzeros go forward) or a row (reverse).
struct Peeling {
    step_of: Vec<usize>,
    line: Vec<usize>,
    line_is_col: Vec<bool>,
    count_at: Vec<usize>,
}

fn peel(p: &Pattern, rows: &RowIndex) -> Peeling {
    let (m, n) = (p.nrows(), p.ncols());
    let mut count: Vec<usize> = p.row_counts();
    count.extend(p.col_counts());
    let max_count = count.iter().copied().max().unwrap_or(0);
    let mut buckets = Buckets::new(m + n, max_count);
    for line in (0..m + n).rev() {
        if count[line] > 0 {
            buckets.insert(line, count[line]);
        }
    }
    let mut step_of = vec![usize::MAX; p.nnz()];
    let (mut line_is_col, mut count_at, mut lines) = (Vec::new(), Vec::new(), Vec::new());
    let mut max = max_count;
    while max > 0 {
        let Some(line) = buckets.front(max) else {
            max -= 1;
            continue;
        };
        let s = line_is_col.len();
        buckets.remove(line);
        line_is_col.push(line >= m);
        lines.push(line);
        count_at.push(count[line]);
        count[line] = 0;
        if line < m {
            for q in rows.range(line) {
                let k = rows.entry[q];
                if step_of[k] == usize::MAX {
                    step_of[k] = s;
                    decrement(&mut buckets, &mut count, m + rows.col[q]);
                }
            }
        } else {
            let j = line - m;
            for k in p.col_range(j) {
                if step_of[k] == usize::MAX {
                    step_of[k] = s;
                    decrement(&mut buckets, &mut count, p.row_idx()[k]);
                }
            }
        }
    }
    Peeling {
        step_of,
        line: lines,
        line_is_col,
        count_at,
    }
}

/// Lowers the unassigned count of `line` by one, keeping the buckets in sync.
fn decrement(buckets: &mut Buckets, count: &mut [usize], line: usize) {
    count[line] -= 1;
    if count[line] == 0 {
        buckets.remove(line);
    } else {
        buckets.rekey(line, count[line]);
    }
}

/// Peeling depths tried: 0, 1, 2, ... growing by about 25% a step, up to the full depth.
fn candidate_depths(peeling: &Peeling) -> Vec<usize> {
    let total = peeling.line_is_col.len();
    let mut ks = vec![0];
    let mut k = 1;
    while k <= total {
        // Peeling a line that had a single unassigned entry left never helps.
        if peeling.count_at[k - 1] < 2 {
            break;
        }
        ks.push(k);
        k = (k + 1).max(k * 5 / 4);
    }
    ks
}

fn split_flags(peeling: &Peeling, k: usize, rest_fwd: bool) -> Vec<bool> {
    peeling
        .step_of
        .iter()
        .map(|&s| {
            if s < k {
                peeling.line_is_col[s]
            } else {
                rest_fwd
            }
        })
        .collect()
}

/// A cheap lower bound on the total colors of every candidate depth `k` for one rest
/// direction: a row (column) that is not among the first `k` peeled lines has all its
/// nonzeros forward (reverse) when the rest goes forward (reverse), so its full count
/// of nonzeros is a clique in the column (row) conflict graph. And once a row (column) is
/// peeled, the other direction needs at least one color.
fn quick_bounds(p: &Pattern, peeling: &Peeling, rest_fwd: bool) -> Vec<usize> {
    let m = p.nrows();
    // Lines of the rest's side: rows if the rest goes forward, else columns.
    let counts = if rest_fwd {
        p.row_counts()
    } else {
        p.col_counts()
    };
    let steps = peeling.line.len();
    let mut peeled = vec![false; counts.len()];
    // suffix[s]: max count over same-side lines peeled at step >= s.
    let mut suffix = vec![0usize; steps + 1];
    for s in (0..steps).rev() {
        let line = peeling.line[s];
        let same_side = (line < m) == rest_fwd;
        suffix[s] = suffix[s + 1];
        if same_side {
            let idx = if rest_fwd { line } else { line - m };
            peeled[idx] = true;
            suffix[s] = suffix[s].max(counts[idx]);
        }
    }
    let never = (0..counts.len())
        .filter(|&l| !peeled[l])
        .map(|l| counts[l])
        .max()
        .unwrap_or(0);
    let mut other_side_peeled = false;
    (0..=steps)
        .map(|k| {
            if k > 0 {
                other_side_peeled |= (peeling.line[k - 1] < m) != rest_fwd;
            }
            suffix[k].max(never) + usize::from(other_side_peeled)
        })
        .collect()
}

/// The candidate splits `(bound, k, rest_fwd)`, one per distinct split. A split depends on
/// `k` only through the peeled lines of the rest's opposite side (with the rest forward,
/// peeling a column sends its entries forward too), so a depth that peels no new such line
/// repeats an earlier candidate and is left out: on a banded collocation pattern whose
/// first peeled lines are all columns this removes every deeper rest-forward candidate.
fn distinct_candidates(peeling: &Peeling, bounds: &[Vec<usize>; 2]) -> Vec<(usize, usize, bool)> {
    let depths = candidate_depths(peeling);
    let mut candidates = Vec::new();
    for rest_fwd in [true, false] {
        let (mut opposite, mut steps, mut last) = (0, 0, None);
        for &k in &depths {
            while steps < k {
                opposite += usize::from(peeling.line_is_col[steps] != rest_fwd);
                steps += 1;
            }
            if last != Some(opposite) {
                last = Some(opposite);
                candidates.push((bounds[usize::from(!rest_fwd)][k], k, rest_fwd));
            }
        }
    }
    candidates
}

/// The bidirectional split with the fewest total colors among the peeling candidates.
pub(crate) fn bidirectional_split(p: &Pattern) -> BiSplit {
    let rows = RowIndex::new(p);
    let peeling = peel(p, &rows);
    let bounds = [
        quick_bounds(p, &peeling, true),
        quick_bounds(p, &peeling, false),
    ];
    let mut candidates = distinct_candidates(&peeling, &bounds);
    // Most promising first, so that the bound prunes the rest early.
    candidates.sort_by_key(|&(lb, k, rest_fwd)| (lb, k, !rest_fwd));
    let mut best: Option<(BiSplit, SideGraph, SideGraph)> = None;
    let mut best_total = usize::MAX;
    for (lb, k, rest_fwd) in candidates {
        if lb >= best_total {
            break;
        }
        let fwd = split_flags(&peeling, k, rest_fwd);
        // The bounds first (from the pattern); a graph is built only to be colored.
        let lb_rows = SideGraph::lower_bound_of(p, &rows, &fwd, Side::Rows);
        if SideGraph::lower_bound_of(p, &rows, &fwd, Side::Columns) + lb_rows >= best_total {
            continue;
        }
        let gc = SideGraph::new(p, &rows, &fwd, Side::Columns);
        let Some(cols) = color_side(&gc, best_total.saturating_sub(lb_rows)) else {
            continue;
        };
        let gr = SideGraph::new(p, &rows, &fwd, Side::Rows);
        let Some(row_col) = color_side(&gr, best_total.saturating_sub(cols.n_colors)) else {
            continue;
        };
        best_total = cols.n_colors + row_col.n_colors;
        best = Some((
            BiSplit {
                fwd,
                cols,
                rows: row_col,
            },
            gc,
            gr,
        ));
    }
    let (best, gc, gr) = best.expect("the first candidate is colored without a limit");
    BiSplit {
        cols: polish(&gc, best.cols),
        rows: polish(&gr, best.rows),
        fwd: best.fwd,
    }
}

#[cfg(test)]
mod tests {
    use super::{
        bidirectional_split, candidate_depths, distinct_candidates, peel, quick_bounds, split_flags,
    };
    use crate::Pattern;
    use crate::row_index::RowIndex;

    #[test]
    fn peeling_takes_dense_lines_first() {
        // Diagonal plus dense row 5 and dense column 2 of a 6x6.
        let n = 6;
        let p = Pattern::new(n, n, (0..n).flat_map(|i| [(i, i), (5, i), (i, 2)])).unwrap();
        let peeling = peel(&p, &RowIndex::new(&p));
        assert_eq!(peeling.line[0], 5, "dense row first");
        assert_eq!(peeling.line[1], n + 2, "then dense column");
        assert_eq!(&peeling.line_is_col[..2], &[false, true]);
        assert!(peeling.step_of.iter().all(|&s| s < peeling.line.len()));
        let split = bidirectional_split(&p);
        assert_eq!(split.cols.n_colors + split.rows.n_colors, 3);
    }

    /// The candidates are pairwise distinct splits and cover every split of the depth list.
    #[test]
    fn candidates_are_the_distinct_splits() {
        // A band of width 3, a dense column 0 and a dense last row, 40 x 40.
        let n: usize = 40;
        let entries = (0..n).flat_map(|i| {
            let band = (i.saturating_sub(1)..(i + 2).min(n)).map(move |j| (i, j));
            band.chain([(i, 0), (n - 1, i)])
        });
        let p = Pattern::new(n, n, entries).unwrap();
        let peeling = peel(&p, &RowIndex::new(&p));
        let bounds = [
            quick_bounds(&p, &peeling, true),
            quick_bounds(&p, &peeling, false),
        ];
        let kept: Vec<Vec<bool>> = distinct_candidates(&peeling, &bounds)
            .iter()
            .map(|&(_, k, rest_fwd)| split_flags(&peeling, k, rest_fwd))
            .collect();
        for (a, x) in kept.iter().enumerate() {
            assert!(
                kept[..a].iter().all(|y| y != x),
                "candidate {a} repeats a split"
            );
        }
        for k in candidate_depths(&peeling) {
            for rest_fwd in [true, false] {
                let split = split_flags(&peeling, k, rest_fwd);
                assert!(kept.contains(&split), "depth {k}, rest_fwd {rest_fwd} lost");
            }
        }
        assert!(kept.len() < 2 * candidate_depths(&peeling).len());
    }
}
