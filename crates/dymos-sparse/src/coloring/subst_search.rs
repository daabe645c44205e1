//! The search for a bidirectional coloring with substitution recovery: starting from a
//! direct one, eliminate color classes by moving their members into other classes (or out
//! of the seeding altogether) as long as a substitution order still recovers every nonzero.
//! A move that leaves a nonzero readable only from a shared product entry may seed the
//! blocking lines of the other side in one of its existing classes.
//!
//! Each trial move is checked by building the whole recovery order ([`plan`], linear in the
//! number of nonzeros) after a cheap necessary test, so the search is bounded by a number of
//! trial plans and simply stops there, keeping the best coloring found so far.

use super::substitution::{SubstPlan, plan};
use crate::Pattern;
use crate::row_index::RowIndex;

/// Most lines of the other side seeded to make one move possible.
const MAX_BLOCKERS: usize = 16;

/// Work budget: nonzeros visited by trial plans (at least [`MIN_PLANS`] plans).
const BUDGET: usize = 1_000_000;

/// Trial plans allowed whatever the size.
const MIN_PLANS: usize = 10;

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
    /// Budget units charged per trial plan.
    plan_cost: usize,
}

impl Search<'_> {
    /// The lines of the other side that block moving vertex `v` (a column if `side == 0`,
    /// else a row) into class `t`: those not seeded, where `v`'s nonzero could then only be
    /// read from `v`'s product but shares it with another member of `t` (or, for `t = None`,
    /// where it could not be read at all). A move with blockers left is never feasible.
    fn blockers(&self, side: usize, v: usize, t: Option<usize>) -> Vec<usize> {
        let other = &self.colors[1 - side];
        let mine = &self.colors[side];
        let lines: Vec<usize> = if side == 0 {
            self.p.col(v).to_vec()
        } else {
            self.rows.range(v).map(|q| self.rows.col[q]).collect()
        };
        lines
            .into_iter()
            .filter(|&o| {
                other[o].is_none()
                    && t.is_none_or(|t| {
                        let shared = |u: usize| u != v && mine[u] == Some(t);
                        if side == 0 {
                            self.rows.range(o).any(|q| shared(self.rows.col[q]))
                        } else {
                            self.p.col(o).iter().any(|&i| shared(i))
                        }
                    })
            })
            .collect()
    }

    /// Moves `v` into `t`, seeding its blockers in an existing class of the other side if
    /// needed, when a recovery order still exists; otherwise changes nothing.
    fn try_move(&mut self, side: usize, v: usize, t: Option<usize>) -> bool {
        let blockers = self.blockers(side, v, t);
        let old = self.colors[side][v];
        self.colors[side][v] = t;
        if blockers.is_empty() {
            if self.feasible() {
                return true;
            }
        } else if blockers.len() <= MAX_BLOCKERS {
            for r in 0..self.n_colors(1 - side) {
                for &b in &blockers {
                    self.colors[1 - side][b] = Some(r);
                }
                if self.feasible() {
                    return true;
                }
            }
            for &b in &blockers {
                self.colors[1 - side][b] = None;
            }
        }
        self.colors[side][v] = old;
        false
    }

    fn feasible(&mut self) -> bool {
        self.spent += self.plan_cost;
        plan(self.p, self.rows, &self.colors[0], &self.colors[1]).is_some()
    }

    fn n_colors(&self, side: usize) -> usize {
        let c = self.colors[side].iter().flatten().map(|&c| c + 1).max();
        c.unwrap_or(0)
    }

    /// Tries to empty class `c` of `side`; on success the classes above are renumbered.
    fn eliminate(&mut self, side: usize, c: usize) -> bool {
        let saved = self.colors.clone();
        let n = self.n_colors(side);
        let mut sizes = vec![0usize; n];
        for &k in self.colors[side].iter().flatten() {
            sizes[k] += 1;
        }
        // Fuller classes first: they are the likeliest to absorb a member.
        let mut targets: Vec<Option<usize>> = (0..n).filter(|&d| d != c).map(Some).collect();
        targets.sort_by_key(|t| std::cmp::Reverse(t.map_or(0, |d| sizes[d])));
        targets.insert(0, None);
        let members: Vec<usize> = (0..saved[side].len())
            .filter(|&v| saved[side][v] == Some(c))
            .collect();
        for v in members {
            let mut moved = false;
            for &t in &targets {
                if self.spent > BUDGET {
                    break;
                }
                if self.try_move(side, v, t) {
                    moved = true;
                    break;
                }
            }
            if !moved {
                self.colors = saved;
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
        plan_cost: (2 * p.nnz() + p.nrows() + p.ncols()).min(BUDGET / MIN_PLANS),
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
