//! Transposed substitutions with a sparse right-hand side, at the cost of what they reach.
//!
//! The dense [`BlockTriangular::solve_transpose`] visits every off-block entry of `dR/du`
//! once per right-hand side. Seeding the rows of a total Jacobian one reverse solve each
//! (the linear rows of a dense Birkhoff block, which no coloring can share) then costs
//! `rows x nnz(dR/du)`: cubic in the nodes of one Birkhoff segment. A seed `e_i` of a
//! transposed lower-triangular solve only reaches the outputs `i` depends on, so this solve
//! visits only those (a graph search over the rows of `dR/du`) and the entries of their
//! rows: a Birkhoff defect row costs its own `n` entries, not the matrix's `n^2`.
//!
//! Each reached value sees the dense solve's operations in the dense solve's order (its
//! off-block terms in increasing row, then its diagonal), skipping only terms whose factor
//! is exactly zero, so the result has the dense solve's bits.

use super::{BlockKind, BlockTriangular, finite};
use crate::solvers::linear::LinearSolver;

/// The off-block entries of `dR/du` by row, for [`BlockTriangular::solve_transpose_sparse`]
/// (built once per pattern; the values are read from the solver at each solve).
pub(crate) struct TransposeReach {
    /// Row `i`'s entries are `row_ptr[i]..row_ptr[i + 1]` of the two arrays below.
    row_ptr: Vec<usize>,
    /// The column of each entry.
    row_col: Vec<usize>,
    /// The index of each entry in the solver's off-block (CSC) arrays.
    row_off: Vec<usize>,
}

/// Buffers of the sparse solves, kept between solves: a dense result that is zero outside
/// the reached set after each use.
#[derive(Default)]
pub(crate) struct SparseScratch {
    /// The solution (zero where not reached).
    pub y: Vec<f64>,
    /// The reached outputs, in decreasing order after a solve.
    pub reached: Vec<usize>,
    mark: Vec<bool>,
    /// Per output, the head of its list of terms (`usize::MAX`: none).
    head: Vec<usize>,
    /// The terms: (next in the list, the term's value).
    terms: Vec<(usize, f64)>,
}

impl SparseScratch {
    /// Zero what the last solve reached, ready for the next one.
    pub fn clear(&mut self) {
        for &j in &self.reached {
            self.y[j] = 0.0;
            self.mark[j] = false;
            self.head[j] = usize::MAX;
        }
        self.reached.clear();
        self.terms.clear();
    }
}

impl BlockTriangular {
    /// The row structure of the sparse transposed solves, or `None` when the matrix has a
    /// coupled (dense) diagonal block: those solves then take the dense path.
    pub(crate) fn transpose_reach(&self) -> Option<TransposeReach> {
        if !self.diag.is_empty() {
            return None;
        }
        let n = self.n;
        let mut count = vec![0usize; n + 1];
        for &i in &self.off_row {
            count[i + 1] += 1;
        }
        for i in 0..n {
            count[i + 1] += count[i];
        }
        let row_ptr = count.clone();
        let (mut row_col, mut row_off) = (vec![0; self.off_row.len()], vec![0; self.off_row.len()]);
        for j in 0..n {
            for k in self.off_ptr[j]..self.off_ptr[j + 1] {
                let i = self.off_row[k];
                row_col[count[i]] = j;
                row_off[count[i]] = k;
                count[i] += 1;
            }
        }
        Some(TransposeReach {
            row_ptr,
            row_col,
            row_off,
        })
    }

    /// Solve `A^T y = sum of e_s over seeds s` into `sc.y` (zero outside `sc.reached`; call
    /// [`SparseScratch::clear`] before the next solve), with the bits of the dense
    /// [`BlockTriangular::solve_transpose`] of the same right-hand side.
    pub(crate) fn solve_transpose_sparse(
        &self,
        r: &TransposeReach,
        seeds: &[usize],
        sc: &mut SparseScratch,
    ) -> Result<(), String> {
        let n = self.n;
        if sc.y.len() != n {
            sc.y = vec![0.0; n];
            sc.mark = vec![false; n];
            sc.head = vec![usize::MAX; n];
        }
        for &s in seeds {
            sc.y[s] += 1.0;
            if !std::mem::replace(&mut sc.mark[s], true) {
                sc.reached.push(s);
            }
        }
        // Everything the seeds depend on: y_j != 0 only if row i of a reached i has j.
        let mut k = 0;
        while k < sc.reached.len() {
            let i = sc.reached[k];
            for &j in &r.row_col[r.row_ptr[i]..r.row_ptr[i + 1]] {
                if !std::mem::replace(&mut sc.mark[j], true) {
                    sc.reached.push(j);
                }
            }
            k += 1;
        }
        sc.reached.sort_unstable_by(|a, b| b.cmp(a));
        // Decreasing order: when `j` comes, every `i > j` it depends on is final, and its
        // terms were prepended in decreasing `i`, so its list runs in increasing `i`, the
        // order of the dense solve's column.
        for &j in &sc.reached {
            let mut acc = sc.y[j];
            let mut t = sc.head[j];
            while t != usize::MAX {
                let (next, term) = sc.terms[t];
                acc -= term;
                t = next;
            }
            // Every block is a singleton here (no dense blocks): block `j` is output `j`.
            debug_assert!(matches!(self.kind[j], BlockKind::Scalar(_)));
            if self.active[j] {
                acc /= self.scalar[j];
            }
            sc.y[j] = acc;
            for e in r.row_ptr[j]..r.row_ptr[j + 1] {
                let c = r.row_col[e];
                let term = self.off_val[r.row_off[e]] * acc;
                sc.terms.push((sc.head[c], term));
                sc.head[c] = sc.terms.len() - 1;
            }
        }
        // Only reached values can be non-finite.
        match sc.reached.iter().find(|&&j| !sc.y[j].is_finite()) {
            Some(&j) => finite(&[sc.y[j]]),
            None => Ok(()),
        }
    }
}

impl LinearSolver {
    /// The row structure of sparse transposed solves, when this solver can do them (block
    /// substitution without coupled blocks); `None` otherwise.
    pub(crate) fn transpose_reach(&self) -> Option<TransposeReach> {
        match self {
            LinearSolver::Block(b) => b.transpose_reach(),
            LinearSolver::Lu(_) => None,
        }
    }

    /// [`BlockTriangular::solve_transpose_sparse`], for a `reach` from
    /// [`Self::transpose_reach`].
    pub(crate) fn solve_transpose_sparse(
        &self,
        reach: &TransposeReach,
        seeds: &[usize],
        sc: &mut SparseScratch,
    ) -> Result<(), String> {
        match self {
            LinearSolver::Block(b) => b.solve_transpose_sparse(reach, seeds, sc),
            LinearSolver::Lu(_) => Err("a sparse transposed solve needs block substitution".into()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dymos_sparse::Pattern;

    /// A lower-triangular matrix with a chain, a fan-in and diagonals other than 1, and
    /// seeds of one and of several rows: the sparse solve gives the dense solve's bits, and
    /// it is the solution (checked against `A^T y = b` by multiplication).
    #[test]
    fn sparse_transposed_solve_has_the_dense_bits() {
        let n = 9;
        let mut entries: Vec<(usize, usize, f64)> =
            (0..n).map(|i| (i, i, 1.0 + (i % 3) as f64)).collect();
        // Row 8 depends on 0..=5 (a dense row), 6 on 2 and 3, 7 on 6 and 1, 4 on 0.
        for j in 0..6 {
            entries.push((8, j, 0.1 * (j as f64 + 1.0) - 0.3));
        }
        entries.extend([
            (6, 2, 1.5),
            (6, 3, -2.25),
            (7, 6, 0.7),
            (7, 1, 3.0),
            (4, 0, -1.1),
        ]);
        let p = Pattern::new(n, n, entries.iter().map(|e| (e.0, e.1))).unwrap();
        let mut vals = vec![0.0; p.nnz()];
        for e in &entries {
            vals[p.position(e.0, e.1).unwrap()] = e.2;
        }
        let mut bt = BlockTriangular::new(&p).unwrap();
        bt.factor(&vals).unwrap();
        let reach = bt.transpose_reach().unwrap();
        let mut sc = SparseScratch::default();
        for seeds in [vec![8], vec![7], vec![7, 8], vec![4, 6], vec![0]] {
            let mut dense = vec![0.0; n];
            for &s in &seeds {
                dense[s] += 1.0;
            }
            let b = dense.clone();
            bt.solve_transpose(&mut dense, 1).unwrap();
            bt.solve_transpose_sparse(&reach, &seeds, &mut sc).unwrap();
            for j in 0..n {
                assert_eq!(sc.y[j].to_bits(), dense[j].to_bits(), "{seeds:?} at {j}");
            }
            // A^T y = b
            let mut aty = vec![0.0; n];
            for e in &entries {
                aty[e.1] += e.2 * sc.y[e.0];
            }
            for j in 0..n {
                assert!((aty[j] - b[j]).abs() < 1e-14, "{seeds:?}: {aty:?}");
            }
            sc.clear();
            assert!(sc.y.iter().all(|&v| v == 0.0));
        }
    }

    /// A coupled block leaves the sparse path to the dense solve.
    #[test]
    fn coupled_blocks_have_no_sparse_path() {
        let entries = [(0, 0), (0, 1), (1, 0), (1, 1), (2, 1), (2, 2)];
        let p = Pattern::new(3, 3, entries).unwrap();
        let bt = BlockTriangular::new(&p).unwrap();
        assert!(bt.transpose_reach().is_none());
    }
}
