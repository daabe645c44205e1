//! Sparse direct linear solves with faer's LU: symbolic once, numeric per linearization.

use faer::linalg::solvers::SolveCore;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Conj, MatMut};

/// An LU factorization of a square sparse matrix with a fixed pattern.
pub(crate) struct SparseLu {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    symbolic: Option<SymbolicLu<usize>>,
    lu: Option<Lu<usize, f64>>,
}

impl SparseLu {
    /// A solver for matrices with this CSC pattern (rows sorted within columns).
    pub fn new(n: usize, col_ptr: Vec<usize>, row_idx: Vec<usize>) -> Self {
        SparseLu {
            n,
            col_ptr,
            row_idx,
            symbolic: None,
            lu: None,
        }
    }

    /// Factorize the matrix with these values (in the pattern's CSC order).
    pub fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        if values.iter().any(|v| !v.is_finite()) {
            return Err("the partial-derivative matrix has non-finite entries".into());
        }
        let sym = SymbolicSparseColMatRef::new_checked(
            self.n,
            self.n,
            &self.col_ptr,
            None,
            &self.row_idx,
        );
        if self.symbolic.is_none() {
            self.symbolic =
                Some(SymbolicLu::try_new(sym).map_err(|e| format!("symbolic LU failed: {e:?}"))?);
        }
        let mat = SparseColMatRef::new(sym, values);
        let symbolic = self.symbolic.clone().expect("set above");
        let lu = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            Lu::try_new_with_symbolic(symbolic, mat)
        }))
        .map_err(|_| "LU factorization panicked".to_string())?
        .map_err(|e| format!("the partial-derivative matrix is singular ({e:?})"))?;
        self.lu = Some(lu);
        Ok(())
    }

    /// Solve `A X = B` in place for `k` right-hand sides stored column-major in `rhs`.
    pub fn solve(&self, rhs: &mut [f64], k: usize) -> Result<(), String> {
        self.solve_impl(rhs, k, false)
    }

    /// Solve `A^T X = B` in place.
    pub fn solve_transpose(&self, rhs: &mut [f64], k: usize) -> Result<(), String> {
        self.solve_impl(rhs, k, true)
    }

    fn solve_impl(&self, rhs: &mut [f64], k: usize, transpose: bool) -> Result<(), String> {
        let lu = self.lu.as_ref().ok_or("solve before factor")?;
        if self.n == 0 || k == 0 {
            return Ok(());
        }
        let m = MatMut::from_column_major_slice_mut(rhs, self.n, k);
        if transpose {
            lu.solve_transpose_in_place_with_conj(Conj::No, m);
        } else {
            lu.solve_in_place_with_conj(Conj::No, m);
        }
        if rhs.iter().any(|v| !v.is_finite()) {
            return Err(
                "linear solve produced non-finite values (singular partial-derivative matrix)"
                    .into(),
            );
        }
        Ok(())
    }
}

/// The solver of `dR/du` used for total derivatives: block substitution when the matrix is
/// block lower triangular in execution order (the usual case), else a global sparse LU.
pub(crate) enum LinearSolver {
    /// Block forward and back substitution.
    Block(Box<super::block::BlockTriangular>),
    /// Global sparse LU.
    Lu(Box<SparseLu>),
}

impl LinearSolver {
    /// Choose the solver for this pattern.
    pub fn new(p: &dymos_sparse::Pattern) -> Self {
        match super::block::BlockTriangular::new(p) {
            Some(b) => LinearSolver::Block(Box::new(b)),
            None => LinearSolver::Lu(Box::new(SparseLu::new(
                p.ncols(),
                p.col_ptr().to_vec(),
                p.row_idx().to_vec(),
            ))),
        }
    }
    /// Factorize with these values.
    pub fn factor(&mut self, values: &[f64]) -> Result<(), String> {
        match self {
            LinearSolver::Block(b) => b.factor(values),
            LinearSolver::Lu(l) => l.factor(values),
        }
    }
    /// Solve `A X = B`.
    pub fn solve(&self, rhs: &mut [f64], k: usize) -> Result<(), String> {
        match self {
            LinearSolver::Block(b) => b.solve(rhs, k),
            LinearSolver::Lu(l) => l.solve(rhs, k),
        }
    }
    /// Solve `A^T X = B`.
    pub fn solve_transpose(&self, rhs: &mut [f64], k: usize) -> Result<(), String> {
        match self {
            LinearSolver::Block(b) => b.solve_transpose(rhs, k),
            LinearSolver::Lu(l) => l.solve_transpose(rhs, k),
        }
    }
}

impl LinearSolver {
    /// [`solve`](Self::solve) (or [`solve_transpose`](Self::solve_transpose)) of `k`
    /// right-hand sides, split into groups of columns over threads when the system is
    /// large (see [`crate::parallel`]): every column sees the operations of its serial
    /// solve, so the result is bit-identical; the error is the first group's.
    pub fn solve_columns(&self, rhs: &mut [f64], k: usize, transpose: bool) -> Result<(), String> {
        let run = |x: &mut [f64], k: usize| {
            if transpose {
                self.solve_transpose(x, k)
            } else {
                self.solve(x, k)
            }
        };
        let n = rhs.len().checked_div(k).unwrap_or(0);
        let Some(split) = crate::parallel::split_columns(n, k) else {
            return run(rhs, k);
        };
        let errors: std::sync::Mutex<Vec<(usize, String)>> = Default::default();
        split.for_each_mut(rhs, n, |cols, x| {
            if let Err(e) = run(x, cols.len()) {
                errors
                    .lock()
                    .expect("no panic holds it")
                    .push((cols.start, e));
            }
        });
        let mut errors = errors.into_inner().expect("no panic holds it");
        errors.sort_by_key(|(c, _)| *c);
        errors.into_iter().next().map_or(Ok(()), |(_, e)| Err(e))
    }
}
