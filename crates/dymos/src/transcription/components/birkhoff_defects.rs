//! Birkhoff defects of one state (Dymos' `BirkhoffDefectComp`, split in its linear and its
//! nonlinear part).
//!
//! With state values $X$ and state rates in phase tau $V$ at the $n$ nodes, the initial and
//! final values $x_a$, $x_b$, the Birkhoff matrix $B$ and the quadrature weights $w$:
//! * the state defect $X_i - x_a - \sum_j B_{ij} V_j$ ($n$ rows) and the final-state defect
//!   $x_b - x_a - w^T V$ (one row): linear in the design values, with constant partials;
//! * the rate defect $V_i - (dt/d\tau)_i\, f_i$ ($n$ rows), $f$ the ODE's rate.
//!
//! On several segments (an extension of Dymos, whose Birkhoff grid is one segment) each
//! segment integrates from its own first node: see [`BirkhoffStateDefects`].

use crate::grid::Matrix;
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};
use std::ops::Range;

/// One segment of a Birkhoff phase: its node range and its Birkhoff matrix and weights.
pub(crate) struct BirkhoffSegment {
    /// The node indices of the segment (its first node starts the integration).
    pub nodes: Range<usize>,
    /// The segment's Birkhoff matrix (`k` by `k`, row 0 zero).
    pub b: Matrix,
    /// The segment's quadrature weights (the last row of `b`).
    pub weights: Vec<f64>,
}

/// The state defects of one state over the segments $s = 0, \dots, S-1$, with $X^s_0$ the
/// segment's start value ($x_a$ for the first segment, the state at its first node after):
/// * $X^s_i - X^s_0 - (B_s V^s)_i$ for every node $i$ of segment $s$ (for $s \ge 1$ from
///   $i = 1$: the row $i = 0$ would be $0 = 0$), which for $s = 0$ starts with
///   $X_0 - x_a = 0$;
/// * $x_b - X^{S-1}_0 - w_{S-1}^T V^{S-1}$ (one row).
///
/// On one segment this is Dymos' `[X - x_a - B V; x_b - x_a - w V]`. On several, each block
/// is one segment's (the Jacobian is block diagonal, `sum k_s^2` entries instead of `n^2`),
/// and the segments are chained through the shared (compressed grid) or constrained equal
/// (uncompressed) state values at their boundaries.
pub(crate) struct BirkhoffStateDefects {
    /// The segments, in order, covering nodes `0..n`.
    pub segments: Vec<BirkhoffSegment>,
    /// Entries of the state per node.
    pub size: usize,
    /// The state's units.
    pub units: Option<String>,
}

impl BirkhoffStateDefects {
    fn num_nodes(&self) -> usize {
        self.segments.last().map_or(0, |s| s.nodes.end)
    }

    /// Per row block: (segment, local node `i` or `None` for the final row).
    fn rows(&self) -> Vec<(usize, Option<usize>)> {
        let mut r = Vec::new();
        for (s, seg) in self.segments.iter().enumerate() {
            let first = usize::from(s > 0);
            r.extend((first..seg.nodes.len()).map(|i| (s, Some(i))));
        }
        r.push((self.segments.len() - 1, None));
        r
    }
}

impl ExplicitComponent for BirkhoffStateDefects {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, sz) = (self.num_nodes(), self.size);
        for (name, len) in [("x", n * sz), ("v", n * sz), ("x_a", sz), ("x_b", sz)] {
            let v = s.add_input(name, len);
            if let Some(u) = &self.units {
                v.units(u);
            }
        }
        let rows = self.rows();
        let v = s.add_output("defect", rows.len() * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let mut dx = (Vec::new(), Vec::new(), Vec::new());
        let mut dv = (Vec::new(), Vec::new(), Vec::new());
        let mut dxa = (Vec::new(), Vec::new());
        let mut dxb = (Vec::new(), Vec::new());
        for (r, &(seg_idx, local)) in rows.iter().enumerate() {
            let seg = &self.segments[seg_idx];
            let start = seg.nodes.start;
            let brow = local.map_or(&seg.weights[..], |i| seg.b.row(i));
            for e in 0..sz {
                let row = r * sz + e;
                match local {
                    Some(i) => {
                        dx.0.push(row);
                        dx.1.push((start + i) * sz + e);
                        dx.2.push(1.0);
                    }
                    None => {
                        dxb.0.push(row);
                        dxb.1.push(e);
                    }
                }
                if seg_idx == 0 {
                    dxa.0.push(row);
                    dxa.1.push(e);
                } else {
                    dx.0.push(row);
                    dx.1.push(start * sz + e);
                    dx.2.push(-1.0);
                }
                for (j, &bij) in brow.iter().enumerate() {
                    if bij != 0.0 {
                        dv.0.push(row);
                        dv.1.push((start + j) * sz + e);
                        dv.2.push(-bij);
                    }
                }
            }
        }
        s.declare_partials_sparse("defect", "x", dx.0, dx.1)
            .val(&dx.2);
        s.declare_partials_sparse("defect", "v", dv.0, dv.1)
            .val(&dv.2);
        let k = dxa.0.len();
        s.declare_partials_sparse("defect", "x_a", dxa.0, dxa.1)
            .val(&vec![-1.0; k]);
        s.declare_partials_sparse("defect", "x_b", dxb.0, dxb.1)
            .val(&vec![1.0; sz]);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (x, v, xa, xb) = (&i["x"], &i["v"], &i["x_a"], &i["x_b"]);
        let sz = self.size;
        let rows = self.rows();
        let mut d = vec![0.0; rows.len() * sz];
        for (r, &(seg_idx, local)) in rows.iter().enumerate() {
            let seg = &self.segments[seg_idx];
            let start = seg.nodes.start;
            let brow = local.map_or(&seg.weights[..], |i| seg.b.row(i));
            for e in 0..sz {
                let bv: f64 = brow
                    .iter()
                    .enumerate()
                    .map(|(j, b)| b * v[(start + j) * sz + e])
                    .sum();
                let lhs = local.map_or(xb[e], |i| x[(start + i) * sz + e]);
                let x0 = if seg_idx == 0 {
                    xa[e]
                } else {
                    x[start * sz + e]
                };
                d[r * sz + e] = lhs - x0 - bv;
            }
        }
        o.set("defect", &d);
        Ok(())
    }
}

/// `defect = V - (dt/dtau) f` at every node, for one state of `size` entries per node.
pub(crate) struct BirkhoffRateDefects {
    pub n: usize,
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
}

impl ExplicitComponent for BirkhoffRateDefects {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let m = self.n * self.size;
        let v = s.add_input("v", m);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let v = s.add_input("f", m);
        if let Some(u) = &self.rate_units {
            v.units(u);
        }
        s.add_input("dt_dstau", self.n);
        let v = s.add_output("defect", m);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let diag: Vec<usize> = (0..m).collect();
        s.declare_partials_sparse("defect", "v", diag.clone(), diag.clone())
            .val(&vec![1.0; m]);
        s.declare_partials_sparse("defect", "f", diag.clone(), diag.clone());
        let node: Vec<usize> = (0..m).map(|k| k / self.size).collect();
        s.declare_partials_sparse("defect", "dt_dstau", diag, node);
        // Hessian: d2/(df_k d dt_k) = -1 per entry; local order (v, f, dt_dstau).
        let (f0, t0) = (m, 2 * m);
        s.declare_hessian((0..m).map(|k| (t0 + k / self.size, f0 + k)).collect());
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (v, f, dt, sz) = (&i["v"], &i["f"], &i["dt_dstau"], self.size);
        let d: Vec<f64> = (0..self.n * sz).map(|k| v[k] - dt[k / sz] * f[k]).collect();
        o.set("defect", &d);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (f, dt, sz) = (&i["f"], &i["dt_dstau"], self.size);
        let df: Vec<f64> = (0..self.n * sz).map(|k| -dt[k / sz]).collect();
        p.set("defect", "f", &df);
        let dd: Vec<f64> = f.iter().map(|v| -v).collect();
        p.set("defect", "dt_dstau", &dd);
        Ok(())
    }

    fn compute_hessian(&mut self, _i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        for (k, hk) in h.iter_mut().enumerate() {
            *hk = -w["defect"][k];
        }
        Ok(())
    }
}
