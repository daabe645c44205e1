//! Block-triangular solves of `dR/du`.
//!
//! Outputs are laid out in execution order, so for a model without coupling `dR/du` is
//! lower triangular with a unit diagonal, and with coupled groups or implicit components it
//! is block lower triangular with their strongly connected blocks on the diagonal. Forward
//! and transposed substitution then cost one pass over the nonzeros, with a small dense LU
//! per coupled block; no global factorization is needed.

mod sparse_transpose;

use crate::graph::order::tarjan;
use dymos_sparse::Pattern;
pub(crate) use sparse_transpose::SparseScratch;

/// A diagonal block that is not the identity: its range and dense LU.
struct DiagBlock {
    start: usize,
    len: usize,
    /// Positions of the block's entries in the matrix values: (local row, local col, pos).
    entries: Vec<(usize, usize, usize)>,
    lu: Vec<f64>,
    piv: Vec<usize>,
}

/// Block forward/back substitution for a block lower-triangular matrix.
pub(crate) struct BlockTriangular {
    n: usize,
    /// The entries outside the diagonal blocks, by column (CSC): only these take part in
    /// the substitutions, so the solves need not test each entry's block.
    off_ptr: Vec<usize>,
    /// Row of each off-block entry.
    off_row: Vec<usize>,
    /// Position of each off-block entry in the matrix values.
    off_pos: Vec<usize>,
    /// The value of each off-block entry (taken at [`Self::factor`]).
    off_val: Vec<f64>,
    /// What each diagonal block is.
    kind: Vec<BlockKind>,
    starts: Vec<usize>,
    diag: Vec<DiagBlock>,
    /// Per block: a singleton's diagonal value at the last factorization.
    scalar: Vec<f64>,
    /// Per block: whether the substitutions must solve with it (a coupled block, or a
    /// singleton whose diagonal at the last factorization is not 1; the unit diagonal of
    /// explicit outputs is skipped).
    active: Vec<bool>,
}

/// A diagonal block: a single row (the usual case: one per explicit output), kept without a
/// dense factorization of its own, or a coupled block with its dense LU.
#[derive(Debug, Clone, Copy)]
enum BlockKind {
    /// One row; the position of its diagonal entry in the matrix values (`None`: no
    /// diagonal entry, a singular block).
    Scalar(Option<usize>),
    /// A coupled block: index into `diag`.
    Dense(usize),
}

/// Blocks larger than this use the global sparse LU instead.
const MAX_DENSE_BLOCK: usize = 400;

impl BlockTriangular {
    /// The block structure of `p`, or `None` if the matrix is not block lower triangular in
    /// its given order (or a block is too large for a dense factorization).
    pub fn new(p: &Pattern) -> Option<Self> {
        let n = p.ncols();
        // A lower-triangular pattern (a model without coupling, in execution order) has one
        // singleton component per row; only otherwise are the components searched.
        let lower = (0..n).all(|j| p.col(j).iter().all(|&i| i >= j));
        let scc: Vec<usize> = if lower {
            (0..n).collect()
        } else {
            let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
            for j in 0..n {
                for &i in p.col(j) {
                    if i != j {
                        adj[j].push(i);
                    }
                }
            }
            tarjan(&adj)
        };
        // Blocks must be contiguous and appear in increasing order.
        let mut block_of = vec![0usize; n];
        let mut starts = Vec::new();
        // Component ids are below `n`: whether each was seen as a block already.
        let mut seen = vec![false; n];
        for k in 0..n {
            if k == 0 || scc[k] != scc[k - 1] {
                if std::mem::replace(&mut seen[scc[k]], true) {
                    return None;
                }
                starts.push(k);
            }
            block_of[k] = starts.len() - 1;
        }
        starts.push(n);
        // Every off-diagonal-block entry must be below the diagonal.
        for j in 0..n {
            for &i in p.col(j) {
                if block_of[i] < block_of[j] {
                    return None;
                }
            }
        }
        let mut kind = Vec::with_capacity(starts.len() - 1);
        let mut diag = Vec::new();
        for b in 0..starts.len() - 1 {
            let (s, e) = (starts[b], starts[b + 1]);
            let len = e - s;
            if len > MAX_DENSE_BLOCK {
                return None;
            }
            if len == 1 {
                kind.push(BlockKind::Scalar(p.position(s, s)));
                continue;
            }
            let mut entries = Vec::new();
            for j in s..e {
                for (k, &i) in p.col(j).iter().enumerate() {
                    if (s..e).contains(&i) {
                        entries.push((i - s, j - s, p.col_ptr()[j] + k));
                    }
                }
            }
            kind.push(BlockKind::Dense(diag.len()));
            diag.push(DiagBlock {
                start: s,
                len,
                entries,
                lu: vec![0.0; len * len],
                piv: vec![0; len],
            });
        }
        // The off-block entries in CSC order (the order the substitutions visit them).
        let (mut off_ptr, mut off_row, mut off_pos) = (vec![0], Vec::new(), Vec::new());
        for j in 0..n {
            for (k, &i) in p.col(j).iter().enumerate() {
                if block_of[i] != block_of[j] {
                    off_row.push(i);
                    off_pos.push(p.col_ptr()[j] + k);
                }
            }
            off_ptr.push(off_row.len());
        }
        Some(BlockTriangular {
            n,
            off_val: vec![0.0; off_pos.len()],
            off_ptr,
            off_row,
            off_pos,
            scalar: vec![1.0; kind.len()],
            active: vec![true; kind.len()],
            kind,
            starts,
            diag,
        })
    }

    /// Take the values and factorize the diagonal blocks that are not the identity.
    pub fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        if values.iter().any(|v| !v.is_finite()) {
            return Err("the partial-derivative matrix has non-finite entries".into());
        }
        for (v, &p) in self.off_val.iter_mut().zip(&self.off_pos) {
            *v = values[p];
        }
        for b in 0..self.kind.len() {
            let k = match self.kind[b] {
                BlockKind::Scalar(pos) => {
                    let d = pos.map_or(0.0, |p| values[p]);
                    if d == 0.0 {
                        let s = self.starts[b];
                        return Err(format!(
                            "the partial-derivative matrix is singular in the block of outputs {s}..{}",
                            s + 1
                        ));
                    }
                    self.scalar[b] = d;
                    self.active[b] = d != 1.0;
                    continue;
                }
                BlockKind::Dense(k) => k,
            };
            let blk = &mut self.diag[k];
            let m = blk.len;
            blk.lu.iter_mut().for_each(|v| *v = 0.0);
            for &(r, c, pos) in &blk.entries {
                blk.lu[r * m + c] += values[pos];
            }
            dense_lu(&mut blk.lu, &mut blk.piv, m).map_err(|_| {
                format!(
                    "the partial-derivative matrix is singular in the block of outputs {}..{}",
                    blk.start,
                    blk.start + m
                )
            })?;
        }
        Ok(())
    }

    /// Solve `A X = B` in place for `k` right-hand sides (column-major).
    ///
    /// All right-hand sides go through the substitution together, block by block and
    /// column by column of `A`, so the block structure and each column's off-block entries
    /// are read once per solve rather than once per right-hand side. Each right-hand side
    /// still sees exactly the operations of a solve of its own, in the same order (the
    /// right-hand sides do not interact), so the result is bit-identical to `k` single
    /// solves.
    pub fn solve(&self, rhs: &mut [f64], k: usize) -> Result<(), String> {
        let n = self.n;
        for b in 0..self.kind.len() {
            let (s, e) = (self.starts[b], self.starts[b + 1]);
            if self.active[b] {
                for c in 0..k {
                    self.solve_block(b, &mut rhs[c * n + s..c * n + e], false);
                }
            }
            for j in s..e {
                let (lo, hi) = (self.off_ptr[j], self.off_ptr[j + 1]);
                if lo == hi {
                    continue;
                }
                let (rows, vals) = (&self.off_row[lo..hi], &self.off_val[lo..hi]);
                for x in rhs.chunks_exact_mut(n).take(k) {
                    let xj = x[j];
                    if xj == 0.0 {
                        continue;
                    }
                    for (&r, &v) in rows.iter().zip(vals) {
                        x[r] -= v * xj;
                    }
                }
            }
        }
        finite(rhs)
    }

    /// Solve `A^T X = B` in place for `k` right-hand sides (column-major); all together, as
    /// in [`Self::solve`], and bit-identical to `k` single solves.
    pub fn solve_transpose(&self, rhs: &mut [f64], k: usize) -> Result<(), String> {
        let n = self.n;
        for b in (0..self.kind.len()).rev() {
            let (s, e) = (self.starts[b], self.starts[b + 1]);
            for j in s..e {
                let (lo, hi) = (self.off_ptr[j], self.off_ptr[j + 1]);
                if lo == hi {
                    continue;
                }
                let (rows, vals) = (&self.off_row[lo..hi], &self.off_val[lo..hi]);
                for y in rhs.chunks_exact_mut(n).take(k) {
                    let mut acc = y[j];
                    for (&r, &v) in rows.iter().zip(vals) {
                        acc -= v * y[r];
                    }
                    y[j] = acc;
                }
            }
            if self.active[b] {
                for c in 0..k {
                    self.solve_block(b, &mut rhs[c * n + s..c * n + e], true);
                }
            }
        }
        finite(rhs)
    }

    /// Solve with diagonal block `b` in place (its transpose when `transpose`); only for
    /// an active block (dividing by a unit diagonal would change nothing).
    #[inline]
    fn solve_block(&self, b: usize, x: &mut [f64], transpose: bool) {
        match self.kind[b] {
            BlockKind::Scalar(_) => x[0] /= self.scalar[b],
            BlockKind::Dense(k) => {
                let blk = &self.diag[k];
                dense_solve(&blk.lu, &blk.piv, blk.len, x, transpose);
            }
        }
    }
}

fn finite(v: &[f64]) -> Result<(), String> {
    if v.iter().all(|x| x.is_finite()) {
        Ok(())
    } else {
        Err("linear solve produced non-finite values (singular partial-derivative matrix)".into())
    }
}

/// In-place LU with partial pivoting of a row-major `m x m` matrix.
fn dense_lu(a: &mut [f64], piv: &mut [usize], m: usize) -> Result<(), ()> {
    for k in 0..m {
        let (mut p, mut best) = (k, a[k * m + k].abs());
        for i in k + 1..m {
            if a[i * m + k].abs() > best {
                best = a[i * m + k].abs();
                p = i;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return Err(());
        }
        piv[k] = p;
        if p != k {
            for c in 0..m {
                a.swap(k * m + c, p * m + c);
            }
        }
        let d = a[k * m + k];
        for i in k + 1..m {
            let l = a[i * m + k] / d;
            a[i * m + k] = l;
            if l != 0.0 {
                for c in k + 1..m {
                    a[i * m + c] -= l * a[k * m + c];
                }
            }
        }
    }
    Ok(())
}

/// Solve with the factors of [`dense_lu`]: `A x = b`, or `A^T x = b` when `transpose`.
fn dense_solve(lu: &[f64], piv: &[usize], m: usize, x: &mut [f64], transpose: bool) {
    if !transpose {
        for k in 0..m {
            x.swap(k, piv[k]);
        }
        for i in 0..m {
            let mut s = x[i];
            for c in 0..i {
                s -= lu[i * m + c] * x[c];
            }
            x[i] = s;
        }
        for i in (0..m).rev() {
            let mut s = x[i];
            for c in i + 1..m {
                s -= lu[i * m + c] * x[c];
            }
            x[i] = s / lu[i * m + i];
        }
    } else {
        // (P^T L U)^T = U^T L^T P: solve U^T z = b, L^T w = z, x = P^T w.
        for i in 0..m {
            let mut s = x[i];
            for r in 0..i {
                s -= lu[r * m + i] * x[r];
            }
            x[i] = s / lu[i * m + i];
        }
        for i in (0..m).rev() {
            let mut s = x[i];
            for r in i + 1..m {
                s -= lu[r * m + i] * x[r];
            }
            x[i] = s;
        }
        for k in (0..m).rev() {
            x.swap(k, piv[k]);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coupled_block_and_transpose() {
        // [1 0 0 0; 2 3 1 0; 0 1 4 0; 5 0 6 1]: a 2x2 coupled block in the middle.
        let entries = [
            (0, 0, 1.0),
            (1, 0, 2.0),
            (1, 1, 3.0),
            (1, 2, 1.0),
            (2, 1, 1.0),
            (2, 2, 4.0),
            (3, 0, 5.0),
            (3, 2, 6.0),
            (3, 3, 1.0),
        ];
        let p = Pattern::new(4, 4, entries.iter().map(|e| (e.0, e.1))).unwrap();
        let mut vals = vec![0.0; p.nnz()];
        for e in &entries {
            vals[p.position(e.0, e.1).unwrap()] = e.2;
        }
        let mut bt = BlockTriangular::new(&p).unwrap();
        bt.factor(&vals).unwrap();
        let dense = |x: &[f64], t: bool| -> Vec<f64> {
            let mut y = vec![0.0; 4];
            for e in &entries {
                if t {
                    y[e.1] += e.2 * x[e.0]
                } else {
                    y[e.0] += e.2 * x[e.1]
                }
            }
            y
        };
        let x_true = [1.0, -2.0, 0.5, 3.0];
        for t in [false, true] {
            let mut b = dense(&x_true, t);
            if t {
                bt.solve_transpose(&mut b, 1).unwrap()
            } else {
                bt.solve(&mut b, 1).unwrap()
            }
            for k in 0..4 {
                assert!((b[k] - x_true[k]).abs() < 1e-14, "{t}: {b:?}");
            }
        }
    }

    #[test]
    fn singleton_diagonal_is_read_at_every_factorization() {
        // [d0 0; 2 d1], lower triangular (the fast path without the component search).
        // A singleton whose diagonal is 1 at the first factorization and 4 at the next
        // must be divided by 4 then: x = A^-1 b by hand for b = (4, 10), d0 = 4, d1 = 1:
        // x0 = 1, x1 = 10 - 2 = 8; and A^T x = b: x1 = 10, x0 = (4 - 2 * 10) / 4 = -4.
        let p = Pattern::new(2, 2, [(0, 0), (1, 0), (1, 1)]).unwrap();
        let at = |d0: f64, d1: f64| {
            let mut v = vec![0.0; p.nnz()];
            v[p.position(0, 0).unwrap()] = d0;
            v[p.position(1, 0).unwrap()] = 2.0;
            v[p.position(1, 1).unwrap()] = d1;
            v
        };
        let mut bt = BlockTriangular::new(&p).unwrap();
        bt.factor(&at(1.0, 1.0)).unwrap();
        bt.factor(&at(4.0, 1.0)).unwrap();
        let mut b = vec![4.0, 10.0];
        bt.solve(&mut b, 1).unwrap();
        assert_eq!(b, [1.0, 8.0]);
        let mut b = vec![4.0, 10.0];
        bt.solve_transpose(&mut b, 1).unwrap();
        assert_eq!(b, [-4.0, 10.0]);
        // A zero singleton diagonal is a singular matrix, named by its outputs.
        let e = bt.factor(&at(0.0, 1.0)).unwrap_err();
        assert!(e.contains("block of outputs 0..1"), "{e}");
    }

    /// `k` right-hand sides solved together give bit for bit the `k` single solves, with
    /// and without transposition, on a matrix with unit and non-unit singletons, a coupled
    /// block, columns without off-block entries and right-hand sides with zeros.
    #[test]
    fn several_right_hand_sides_equal_single_solves_bit_for_bit() {
        // 6x6: rows 2 and 3 form a coupled block; columns 1 and 5 have no entry below.
        let entries = [
            (0, 0, 2.0),
            (1, 1, 1.0),
            (2, 0, 0.3),
            (2, 2, 3.0),
            (2, 3, 1.0),
            (3, 2, -1.0),
            (3, 3, 5.0),
            (4, 0, 0.7),
            (4, 3, -2.5),
            (4, 4, 1.0),
            (5, 2, 1.1),
            (5, 4, 0.9),
            (5, 5, 7.0),
        ];
        let p = Pattern::new(6, 6, entries.iter().map(|e| (e.0, e.1))).unwrap();
        let mut vals = vec![0.0; p.nnz()];
        for e in &entries {
            vals[p.position(e.0, e.1).unwrap()] = e.2;
        }
        let mut bt = BlockTriangular::new(&p).unwrap();
        bt.factor(&vals).unwrap();
        let k = 4;
        let b: Vec<f64> = (0..6 * k)
            .map(|i| {
                if i % 3 == 1 {
                    0.0
                } else {
                    (i as f64 * 0.37).sin()
                }
            })
            .collect();
        for transpose in [false, true] {
            let run = |x: &mut [f64], k: usize| {
                if transpose {
                    bt.solve_transpose(x, k).unwrap()
                } else {
                    bt.solve(x, k).unwrap()
                }
            };
            let mut together = b.clone();
            run(&mut together, k);
            for c in 0..k {
                let mut one = b[c * 6..(c + 1) * 6].to_vec();
                run(&mut one, 1);
                let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
                assert_eq!(
                    bits(&together[c * 6..(c + 1) * 6]),
                    bits(&one),
                    "{transpose} {c}"
                );
            }
        }
    }

    #[test]
    fn upper_entries_outside_blocks_are_rejected() {
        let p = Pattern::new(2, 2, [(0, 0), (0, 1), (1, 1)]).unwrap();
        // 0 -> 1 only from above: not lower triangular and not one block.
        assert!(BlockTriangular::new(&p).is_none());
    }
}
