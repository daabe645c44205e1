//! Total derivatives by the unified derivative equations, with coloring.
//!
//! With all outputs `u` and residuals `R`, `(dR/du) (du/dx) = I` on the design-variable
//! columns: one forward solve per column color gives `J s`, one transposed solve per row
//! color gives `w^T J`. The total Jacobian's sparsity is propagated structurally from the
//! declared partials (reachability in the graph of `dR/du`), computed once per setup.

use super::coloring_cache::{ColoringCache, ColoringSource};
use super::jacobian::Assembler;
use super::linear_rows::LinearRows;
use super::partials::linearize_comp;
use super::reach::{can_reach, reach_within};
use crate::model::Model;
use crate::solvers::SparseScratch;
use crate::solvers::linear::LinearSolver;
use dymos_sparse::{Coloring, ColoringMode, Pattern};
use std::time::Instant;

/// How total derivatives are computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum DerivMode {
    /// The colored mode with the fewest linear solves (forward, reverse or bidirectional).
    #[default]
    Auto,
    /// Forward mode, colored.
    Fwd,
    /// Reverse mode, colored.
    Rev,
    /// Forward mode, one solve per design variable.
    FwdUncolored,
    /// Reverse mode, one solve per response.
    RevUncolored,
    /// Bidirectional coloring (Coleman-Verma).
    Bidirectional,
}

impl DerivMode {
    /// Parse the CLI names `auto|fwd|rev|fwd-uncolored|rev-uncolored|bidirectional`.
    pub fn parse(s: &str) -> Option<Self> {
        Some(match s {
            "auto" => DerivMode::Auto,
            "fwd" | "forward" => DerivMode::Fwd,
            "rev" | "reverse" => DerivMode::Rev,
            "fwd-uncolored" => DerivMode::FwdUncolored,
            "rev-uncolored" => DerivMode::RevUncolored,
            "bidirectional" | "bidir" => DerivMode::Bidirectional,
            _ => return None,
        })
    }
    /// The CLI name.
    pub fn as_str(self) -> &'static str {
        match self {
            DerivMode::Auto => "auto",
            DerivMode::Fwd => "fwd",
            DerivMode::Rev => "rev",
            DerivMode::FwdUncolored => "fwd-uncolored",
            DerivMode::RevUncolored => "rev-uncolored",
            DerivMode::Bidirectional => "bidirectional",
        }
    }
}

/// Right-hand sides solved together.
const BATCH: usize = 32;

/// The total Jacobian `d(of)/d(wrt)` in unscaled units, with its structure and coloring.
pub(crate) struct TotalJac {
    pub wrt_u: Vec<usize>,
    pub of_u: Vec<usize>,
    pub pattern: Pattern,
    /// The coloring of the rows evaluated every time: all of `pattern`, or its nonlinear
    /// rows when some rows are linear (`linear`).
    pub coloring: Coloring,
    /// The rows declared linear and linear in fact, computed once.
    linear: Option<LinearRows>,
    pub values: Vec<f64>,
    pub asm: Assembler,
    pub lu: LinearSolver,
    /// Seconds spent on the structure (the pattern of `dR/du` and the reachability).
    pub sparsity_time_s: f64,
    /// Seconds spent on the coloring (or on reading it from the cache).
    pub coloring_time_s: f64,
    /// Where the coloring came from.
    pub coloring_source: ColoringSource,
    /// Why a coloring cache file was not used, if one was not.
    pub coloring_warning: Option<String>,
    /// Linear solves in the last evaluation.
    pub n_solves: usize,
    /// Buffers of the colored solves, kept between evaluations.
    scratch: SolveScratch,
}

/// The buffers of colored linear solves (right-hand sides and the products per color),
/// reused from one evaluation to the next so that an evaluation allocates nothing.
#[derive(Default)]
pub(crate) struct SolveScratch {
    pub rhs: Vec<f64>,
    pub fwd: Vec<Vec<f64>>,
    pub rev: Vec<Vec<f64>>,
}

impl SolveScratch {
    /// `k` zeroed right-hand sides of length `n`, column-major.
    pub(crate) fn rhs(&mut self, n: usize, k: usize) -> &mut [f64] {
        self.rhs.clear();
        self.rhs.resize(n * k, 0.0);
        &mut self.rhs
    }
}

/// Store `values` as product `slot` of `products`, reusing its buffer.
pub(crate) fn keep(products: &mut Vec<Vec<f64>>, slot: usize, values: impl Iterator<Item = f64>) {
    if products.len() <= slot {
        products.resize_with(slot + 1, Vec::new);
    }
    let y = &mut products[slot];
    y.clear();
    y.extend(values);
}

impl TotalJac {
    /// Structure and coloring for these design-variable and response `u` indices;
    /// `declared_linear` (parallel to `of_u`) marks the rows declared linear.
    pub fn new(
        model: &Model,
        wrt_u: Vec<usize>,
        of_u: Vec<usize>,
        declared_linear: &[bool],
        mode: DerivMode,
    ) -> Self {
        let t0 = Instant::now();
        let n = model.n_u();
        let asm = Assembler::new(model, 0..model.comps.len(), 0..n);
        let a = &asm.pattern;
        let mut rows_of_u: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (i, &u) in of_u.iter().enumerate() {
            rows_of_u[u].push(i);
        }
        // Column by column: the rows reached from each design variable (each `u` is
        // reached once and each row belongs to one `u`, so the rows are unique), sorted
        // only where the search did not meet them in order. The search does not enter the
        // outputs from which no response can be reached (the control rates feed nothing
        // in most phases, and a dense interpolation reaches all of them).
        let wanted = can_reach(a, of_u.iter().copied());
        let (mut col_ptr, mut row_idx) = (Vec::with_capacity(wrt_u.len() + 1), Vec::new());
        col_ptr.push(0);
        let mut stamp = vec![usize::MAX; n];
        let mut seen = Vec::new();
        for (j, &w) in wrt_u.iter().enumerate() {
            reach_within(a, w, &wanted, &mut stamp, j, &mut seen);
            let start = row_idx.len();
            for &u in &seen {
                row_idx.extend_from_slice(&rows_of_u[u]);
            }
            let col = &mut row_idx[start..];
            if !col.is_sorted() {
                col.sort_unstable();
            }
            col_ptr.push(row_idx.len());
        }
        let pattern = Pattern::from_csc(of_u.len(), wrt_u.len(), col_ptr, row_idx)
            .expect("unique rows in range");
        let sparsity_time_s = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        let m = coloring_mode(mode);
        let linear = LinearRows::new(model, a, &pattern, &of_u, declared_linear);
        let colored = linear.as_ref().map_or(&pattern, |l| &l.nl_pattern);
        let cached = ColoringCache::get_or_compute(colored, m, || match m {
            Some(m) => Coloring::compute(colored, m),
            None => Coloring::best(colored),
        });
        let coloring_time_s = t1.elapsed().as_secs_f64();
        let coloring = cached.coloring;
        let lu = LinearSolver::new(a);
        let values = vec![0.0; pattern.nnz()];
        TotalJac {
            wrt_u,
            of_u,
            pattern,
            coloring,
            linear,
            values,
            asm,
            lu,
            sparsity_time_s,
            coloring_time_s,
            coloring_source: cached.source,
            coloring_warning: cached.warning,
            n_solves: 0,
            scratch: SolveScratch::default(),
        }
    }

    /// Linearize every component and factorize `dR/du` at the current point.
    pub fn linearize(&mut self, model: &mut Model) -> Result<(), String> {
        for c in 0..model.comps.len() {
            linearize_comp(model, c)?;
        }
        self.asm.assemble(model);
        self.lu.factor(&self.asm.values)
    }

    /// Compute the totals (after [`TotalJac::linearize`]); linear rows only the first time.
    pub fn compute(&mut self) -> Result<(), String> {
        let mut sc = std::mem::take(&mut self.scratch);
        let r = match self.linear.take() {
            None => {
                let mut values = std::mem::take(&mut self.values);
                let r = self.colored(&mut sc, &self.coloring, &self.of_u, &mut values);
                self.values = values;
                r.map(|n| self.n_solves = n)
            }
            Some(mut lin) => {
                let r = self.compute_split(&mut sc, &mut lin);
                self.linear = Some(lin);
                r
            }
        };
        self.scratch = sc;
        r
    }

    /// [`compute`](Self::compute) with the linear rows apart.
    fn compute_split(&mut self, sc: &mut SolveScratch, lin: &mut LinearRows) -> Result<(), String> {
        let mut solves = 0;
        if lin.lin_values.is_none() {
            let mut v = vec![0.0; lin.lin_pos.len()];
            solves += self.reverse_scattered(sc, lin, &mut v)?;
            lin.lin_values = Some(v);
        }
        let mut v = std::mem::take(&mut lin.nl_values);
        v.resize(lin.nl_pos.len(), 0.0);
        let r = self.colored(sc, &self.coloring, &lin.nl_u, &mut v);
        if r.is_ok() {
            for (&p, &x) in lin.nl_pos.iter().zip(&v) {
                self.values[p] = x;
            }
        }
        lin.nl_values = v;
        solves += r?;
        for (&p, &x) in lin.lin_pos.iter().zip(lin.lin_values.iter().flatten()) {
            self.values[p] = x;
        }
        self.n_solves = solves;
        Ok(())
    }

    /// The linear rows' entries into `values` (the linear sub-pattern's CSC order) by their
    /// reverse coloring, one batch of transposed solves at a time, each batch scattered at
    /// once: the memory is one batch of products (`BATCH x n`), whatever the number of
    /// rows; the number of linear solves.
    fn reverse_scattered(
        &self,
        sc: &mut SolveScratch,
        lin: &LinearRows,
        values: &mut [f64],
    ) -> Result<usize, String> {
        let n = self.asm.u_range.len();
        let groups = lin.lin_coloring.rev_groups();
        if let Some(reach) = self.lu.transpose_reach() {
            // Each seed reaches only what its rows depend on: a dense block's row costs its
            // own entries, not a pass over all of `dR/du` (same bits as the dense solves).
            let mut ssc = SparseScratch::default();
            let mut seeds = Vec::new();
            for g in groups {
                seeds.clear();
                seeds.extend(g.iter().map(|&i| lin.lin_u[i]));
                self.lu.solve_transpose_sparse(&reach, &seeds, &mut ssc)?;
                for &i in g {
                    for (j, k) in lin.row_entries(i) {
                        values[k] = ssc.y[self.wrt_u[j]];
                    }
                }
                ssc.clear();
            }
            return Ok(groups.len());
        }
        for chunk in groups.chunks(BATCH) {
            let rhs = sc.rhs(n, chunk.len());
            for (c, g) in chunk.iter().enumerate() {
                for &i in g {
                    rhs[c * n + lin.lin_u[i]] += 1.0;
                }
            }
            self.lu.solve_columns(rhs, chunk.len(), true)?;
            for (c, g) in chunk.iter().enumerate() {
                for &i in g {
                    for (j, k) in lin.row_entries(i) {
                        values[k] = sc.rhs[c * n + self.wrt_u[j]];
                    }
                }
            }
        }
        Ok(groups.len())
    }

    /// The entries of a colored pattern whose rows are the outputs `rows_u`, into `values`
    /// (its CSC order); the number of linear solves.
    fn colored(
        &self,
        sc: &mut SolveScratch,
        coloring: &Coloring,
        rows_u: &[usize],
        values: &mut [f64],
    ) -> Result<usize, String> {
        let n = self.asm.u_range.len();
        let groups = coloring.fwd_groups();
        let n_fwd = groups.len();
        for (b, chunk) in groups.chunks(BATCH).enumerate() {
            let rhs = sc.rhs(n, chunk.len());
            for (c, g) in chunk.iter().enumerate() {
                for &j in g {
                    rhs[c * n + self.wrt_u[j]] += 1.0;
                }
            }
            self.lu.solve_columns(rhs, chunk.len(), false)?;
            for c in 0..chunk.len() {
                let y = rows_u.iter().map(|&u| sc.rhs[c * n + u]);
                keep(&mut sc.fwd, b * BATCH + c, y);
            }
        }
        let groups = coloring.rev_groups();
        let n_rev = groups.len();
        for (b, chunk) in groups.chunks(BATCH).enumerate() {
            let rhs = sc.rhs(n, chunk.len());
            for (c, g) in chunk.iter().enumerate() {
                for &i in g {
                    rhs[c * n + rows_u[i]] += 1.0;
                }
            }
            self.lu.solve_columns(rhs, chunk.len(), true)?;
            for c in 0..chunk.len() {
                let z = self.wrt_u.iter().map(|&u| sc.rhs[c * n + u]);
                keep(&mut sc.rev, b * BATCH + c, z);
            }
        }
        coloring
            .recover(&sc.fwd[..n_fwd], &sc.rev[..n_rev], values)
            .map_err(|e| e.to_string())?;
        Ok(n_fwd + n_rev)
    }
}

/// The coloring for a mode; `None` for automatic (the fewest solves).
fn coloring_mode(mode: DerivMode) -> Option<ColoringMode> {
    Some(match mode {
        DerivMode::Fwd => ColoringMode::Forward,
        DerivMode::Rev => ColoringMode::Reverse,
        DerivMode::FwdUncolored => ColoringMode::ForwardUncolored,
        DerivMode::RevUncolored => ColoringMode::ReverseUncolored,
        DerivMode::Bidirectional => ColoringMode::Bidirectional,
        DerivMode::Auto => return None,
    })
}
