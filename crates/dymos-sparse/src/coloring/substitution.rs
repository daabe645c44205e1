//! Substitution (indirect) recovery of a bidirectional coloring.
//!
//! Every entry of a compressed product is an *equation*: forward color `c` at row `i` sums
//! the nonzeros `(i, j)` of the columns `j` colored `c`; reverse color `r` at column `j` sums
//! the nonzeros `(i, j)` of the rows `i` colored `r`. Direct recovery needs each nonzero to
//! be alone in one of its (at most two) equations. Substitution only needs an *order*: a
//! nonzero may be read from an equation whose other members were all recovered before, by
//! subtracting them. [`plan`] finds such an order by propagation (an equation with one
//! unknown left gives it), taking the directly readable nonzeros first.
//!
//! Substitution is not bit-exact: a recovered value carries the rounding of the
//! subtractions along its chain, about `eps` times the sum of the magnitudes of the values
//! subtracted. With nonzeros of similar magnitude this is far below `1e-12` relative.

use crate::Pattern;
use crate::row_index::RowIndex;

/// A recovery order: step `s` recovers nonzero `order[s]` (CSC index) from the equation
/// it shares with `others[ptr[s]..ptr[s + 1]]`, all recovered at earlier steps; `fwd[k]`
/// tells whether nonzero `k`'s equation is the forward one.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct SubstPlan {
    pub(crate) order: Vec<usize>,
    pub(crate) ptr: Vec<usize>,
    pub(crate) others: Vec<usize>,
    pub(crate) fwd: Vec<bool>,
    /// Number of steps that subtract something.
    pub(crate) n_indirect: usize,
}

/// The equations of a coloring: `eq_f[k]` / `eq_r[k]` is the forward / reverse equation of
/// nonzero `k` (`usize::MAX`: its column / row is not seeded), members in CSR form.
pub(crate) struct Equations {
    pub(crate) eq_f: Vec<usize>,
    pub(crate) eq_r: Vec<usize>,
    pub(crate) ptr: Vec<usize>,
    pub(crate) members: Vec<usize>,
    pub(crate) n_fwd_eqs: usize,
}

const NONE: usize = usize::MAX;

impl Equations {
    pub(crate) fn new(
        p: &Pattern,
        rows: &RowIndex,
        col_color: &[Option<usize>],
        row_color: &[Option<usize>],
    ) -> Equations {
        let nnz = p.nnz();
        let (mut eq_f, mut eq_r) = (vec![NONE; nnz], vec![NONE; nnz]);
        let n_col_colors = col_color
            .iter()
            .flatten()
            .map(|&c| c + 1)
            .max()
            .unwrap_or(0);
        let n_row_colors = row_color
            .iter()
            .flatten()
            .map(|&c| c + 1)
            .max()
            .unwrap_or(0);
        let mut n_eqs = 0;
        // slot[c] = (line stamp, equation id) for the line being scanned.
        let mut slot = vec![(NONE, 0); n_col_colors];
        for i in 0..p.nrows() {
            for q in rows.range(i) {
                if let Some(c) = col_color[rows.col[q]] {
                    if slot[c].0 != i {
                        slot[c] = (i, n_eqs);
                        n_eqs += 1;
                    }
                    eq_f[rows.entry[q]] = slot[c].1;
                }
            }
        }
        let n_fwd_eqs = n_eqs;
        let mut slot = vec![(NONE, 0); n_row_colors];
        for j in 0..p.ncols() {
            for k in p.col_range(j) {
                if let Some(r) = row_color[p.row_idx()[k]] {
                    if slot[r].0 != j {
                        slot[r] = (j, n_eqs);
                        n_eqs += 1;
                    }
                    eq_r[k] = slot[r].1;
                }
            }
        }
        let mut ptr = vec![0usize; n_eqs + 1];
        for &e in eq_f.iter().chain(&eq_r).filter(|&&e| e != NONE) {
            ptr[e + 1] += 1;
        }
        for e in 0..n_eqs {
            ptr[e + 1] += ptr[e];
        }
        let mut next = ptr.clone();
        let mut members = vec![0usize; ptr[n_eqs]];
        for k in 0..nnz {
            for e in [eq_f[k], eq_r[k]] {
                if e != NONE {
                    members[next[e]] = k;
                    next[e] += 1;
                }
            }
        }
        Equations {
            eq_f,
            eq_r,
            ptr,
            members,
            n_fwd_eqs,
        }
    }

    pub(crate) fn n_eqs(&self) -> usize {
        self.ptr.len() - 1
    }

    pub(crate) fn members(&self, e: usize) -> &[usize] {
        &self.members[self.ptr[e]..self.ptr[e + 1]]
    }
}

/// A substitution order for the coloring, or `None` if some nonzero cannot be recovered.
pub(crate) fn plan(
    p: &Pattern,
    rows: &RowIndex,
    col_color: &[Option<usize>],
    row_color: &[Option<usize>],
) -> Option<SubstPlan> {
    let eqs = Equations::new(p, rows, col_color, row_color);
    let nnz = p.nnz();
    let mut unknown: Vec<usize> = (0..eqs.n_eqs()).map(|e| eqs.members(e).len()).collect();
    let mut queue: std::collections::VecDeque<usize> =
        (0..eqs.n_eqs()).filter(|&e| unknown[e] == 1).collect();
    let mut known = vec![false; nnz];
    let mut plan = SubstPlan {
        order: Vec::with_capacity(nnz),
        ptr: vec![0],
        others: Vec::new(),
        fwd: vec![true; nnz],
        n_indirect: 0,
    };
    while let Some(e) = queue.pop_front() {
        if unknown[e] != 1 {
            continue;
        }
        let members = eqs.members(e);
        let &k = members.iter().find(|&&k| !known[k]).expect("one unknown");
        known[k] = true;
        unknown[e] = 0;
        plan.order.push(k);
        plan.fwd[k] = e < eqs.n_fwd_eqs;
        plan.others.extend(members.iter().filter(|&&m| m != k));
        plan.ptr.push(plan.others.len());
        if members.len() > 1 {
            plan.n_indirect += 1;
        }
        let other = if plan.fwd[k] {
            eqs.eq_r[k]
        } else {
            eqs.eq_f[k]
        };
        if other != NONE && unknown[other] > 0 {
            unknown[other] -= 1;
            if unknown[other] == 1 {
                queue.push_back(other);
            }
        }
    }
    (plan.order.len() == nnz).then_some(plan)
}

/// Recovers the values from the products by following `plan`.
pub(crate) fn recover_by_plan(
    p: &Pattern,
    plan: &SubstPlan,
    col_color: &[Option<usize>],
    row_color: &[Option<usize>],
    fwd: &[Vec<f64>],
    rev: &[Vec<f64>],
    values: &mut [f64],
) {
    // Row of every CSC entry.
    let mut col_of = vec![0usize; p.nnz()];
    for j in 0..p.ncols() {
        for k in p.col_range(j) {
            col_of[k] = j;
        }
    }
    for (s, &k) in plan.order.iter().enumerate() {
        let (i, j) = (p.row_idx()[k], col_of[k]);
        let product = if plan.fwd[k] {
            fwd[col_color[j].expect("forward equations have a colored column")][i]
        } else {
            rev[row_color[i].expect("reverse equations have a colored row")][j]
        };
        let subtracted: f64 = plan.others[plan.ptr[s]..plan.ptr[s + 1]]
            .iter()
            .map(|&m| values[m])
            .sum();
        values[k] = product - subtracted;
    }
}
