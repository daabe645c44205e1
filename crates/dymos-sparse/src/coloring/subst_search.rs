//! The search for a bidirectional coloring with substitution recovery: starting from a
//! direct one, eliminate color classes by moving their members into other classes (or out
//! of the seeding altogether) as long as a substitution order still recovers every nonzero.
//!
//! Each trial move is checked by building the whole recovery order ([`plan`], linear in the
//! number of nonzeros), so the search is bounded by a work budget and simply stops early on
//! large patterns, keeping the best coloring found so far.

use super::substitution::{SubstPlan, plan};
use crate::Pattern;
use crate::row_index::RowIndex;

/// Work budget, in nonzeros visited by trial plans.
const BUDGET: usize = 100_000_000;

/// A substitution coloring: the colors of both sides and its recovery order.
pub(crate) struct SubstColoring {
    pub(crate) col_color: Vec<Option<usize>>,
    pub(crate) row_color: Vec<Option<usize>>,
    pub(crate) plan: SubstPlan,
}

struct Search<'a> {
    p: &'a Pattern,
    rows: &'a RowIndex,
    colors: [Vec<Option<usize>>; 2],
    spent: usize,
}

impl Search<'_> {
    /// A necessary condition, checked before building a plan: the nonzeros of vertex `v`
    /// (a column if `side == 0`, else a row) in lines of the other side that are not seeded
    /// can only be read from `v`'s product, so `v`'s class `t` must have no other nonzero
    /// there (and `v` must stay seeded).
    fn may_be_feasible(&self, side: usize, v: usize, t: Option<usize>) -> bool {
        let other = &self.colors[1 - side];
        let mine = &self.colors[side];
        if side == 0 {
            self.p.col(v).iter().all(|&i| {
                other[i].is_some()
                    || t.is_some_and(|t| {
                        self.rows.range(i).all(|q| {
                            let j = self.rows.col[q];
                            j == v || mine[j] != Some(t)
                        })
                    })
            })
        } else {
            let rows_of = |j: usize| self.p.col(j);
            let cols_of_v: Vec<usize> = self.rows.range(v).map(|q| self.rows.col[q]).collect();
            cols_of_v.iter().all(|&j| {
                other[j].is_some()
                    || t.is_some_and(|t| rows_of(j).iter().all(|&i| i == v || mine[i] != Some(t)))
            })
        }
    }

    fn feasible(&mut self) -> bool {
        self.spent += 2 * self.p.nnz() + self.p.nrows() + self.p.ncols();
        plan(self.p, self.rows, &self.colors[0], &self.colors[1]).is_some()
    }

    fn n_colors(&self, side: usize) -> usize {
        let c = self.colors[side].iter().flatten().map(|&c| c + 1).max();
        c.unwrap_or(0)
    }

    /// Tries to empty class `c` of `side`; on success the classes above are renumbered.
    fn eliminate(&mut self, side: usize, c: usize) -> bool {
        let saved = self.colors[side].clone();
        let n = self.n_colors(side);
        let mut sizes = vec![0usize; n];
        for &k in self.colors[side].iter().flatten() {
            sizes[k] += 1;
        }
        // Fuller classes first: they are the likeliest to absorb a member.
        let mut targets: Vec<Option<usize>> = (0..n).filter(|&d| d != c).map(Some).collect();
        targets.sort_by_key(|t| std::cmp::Reverse(t.map_or(0, |d| sizes[d])));
        targets.insert(0, None);
        let members: Vec<usize> = (0..saved.len()).filter(|&v| saved[v] == Some(c)).collect();
        for v in members {
            let mut moved = false;
            for &t in &targets {
                if self.spent > BUDGET {
                    break;
                }
                if !self.may_be_feasible(side, v, t) {
                    continue;
                }
                self.colors[side][v] = t;
                if self.feasible() {
                    moved = true;
                    break;
                }
            }
            if !moved {
                self.colors[side] = saved;
                return false;
            }
        }
        for col in self.colors[side].iter_mut().flatten() {
            if *col > c {
                *col -= 1;
            }
        }
        true
    }
}

/// Improves a direct bidirectional coloring by class elimination under substitution;
/// `None` if no class could be eliminated.
pub(crate) fn improve(
    p: &Pattern,
    col_color: &[Option<usize>],
    row_color: &[Option<usize>],
) -> Option<SubstColoring> {
    let rows = RowIndex::new(p);
    let mut s = Search {
        p,
        rows: &rows,
        colors: [col_color.to_vec(), row_color.to_vec()],
        spent: 0,
    };
    let mut improved = false;
    loop {
        // Smallest classes first, either side.
        let mut classes = Vec::new();
        for side in 0..2 {
            let mut sizes = vec![0usize; s.n_colors(side)];
            for &k in s.colors[side].iter().flatten() {
                sizes[k] += 1;
            }
            classes.extend(sizes.iter().enumerate().map(|(c, &n)| (n, side, c)));
        }
        classes.sort_unstable();
        let mut progress = false;
        for (_, side, c) in classes {
            if s.spent > BUDGET {
                break;
            }
            if s.eliminate(side, c) {
                progress = true;
                improved = true;
                break;
            }
        }
        if !progress || s.spent > BUDGET {
            break;
        }
    }
    if !improved {
        return None;
    }
    let [col_color, row_color] = s.colors;
    let plan = plan(p, &rows, &col_color, &row_color)?;
    Some(SubstColoring {
        col_color,
        row_color,
        plan,
    })
}
