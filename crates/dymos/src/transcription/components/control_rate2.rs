//! A control's second rate at every node: `d2u/dt2 = (D2 u_d) / (dt/dstau)^2`, where
//! `D2 = D(x -> y) D(x -> x)` differentiates the segment's Lagrange polynomial twice (the
//! first derivative is a polynomial of lower degree, so its values at the control nodes
//! represent it exactly).

use crate::GridError;
use crate::grid::{GridData, differentiation_matrix};
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// What a second-rate component needs to know.
pub(crate) struct Rate2Spec<'a> {
    pub grid: &'a GridData,
    /// Global node index of every control node, in order.
    pub from_nodes: &'a [usize],
    /// Design-value index of every control node.
    pub input_of: Vec<usize>,
    /// Number of control design values.
    pub n_in: usize,
    /// Entries per node.
    pub size: usize,
    pub units: Option<String>,
    pub rate2_units: Option<String>,
}

/// One control's second rate.
pub(crate) struct ControlRate2 {
    n_in: usize,
    n_nodes: usize,
    size: usize,
    units: Option<String>,
    rate2_units: Option<String>,
    /// (row = node * size + e, col = input * size + e, D2 entry).
    entries: Vec<(usize, usize, f64)>,
}

impl ControlRate2 {
    pub fn new(spec: Rate2Spec<'_>) -> Result<Self, GridError> {
        let grid = spec.grid;
        let (stau, seg) = (grid.node_stau(), grid.node_segment());
        let sz = spec.size;
        let mut entries = Vec::new();
        // The input nodes of each segment, bucketed in one pass (a scan of every input
        // per segment was quadratic in the segments).
        let mut from_of = vec![Vec::new(); grid.num_segments()];
        for (k, &node) in spec.from_nodes.iter().enumerate() {
            from_of[seg[node]].push(k);
        }
        for (s, from) in from_of.into_iter().enumerate() {
            let to: Vec<usize> = grid.segment_nodes(s).collect();
            let x: Vec<f64> = from.iter().map(|&k| stau[spec.from_nodes[k]]).collect();
            let y: Vec<f64> = to.iter().map(|&n| stau[n]).collect();
            let d_xy = differentiation_matrix(&x, &y)?;
            let d_xx = differentiation_matrix(&x, &x)?;
            for (r, &node) in to.iter().enumerate() {
                for (c, &k) in from.iter().enumerate() {
                    let v: f64 = (0..x.len()).map(|m| d_xy.row(r)[m] * d_xx.row(m)[c]).sum();
                    for e in 0..sz {
                        entries.push((node * sz + e, spec.input_of[k] * sz + e, v));
                    }
                }
            }
        }
        Ok(ControlRate2 {
            n_in: spec.n_in,
            n_nodes: grid.num_nodes(),
            size: sz,
            units: spec.units,
            rate2_units: spec.rate2_units,
            entries,
        })
    }

    fn d2u(&self, uin: &[f64]) -> Vec<f64> {
        let mut a = vec![0.0; self.n_nodes * self.size];
        for &(row, col, d) in &self.entries {
            a[row] += d * uin[col];
        }
        a
    }
}

impl ExplicitComponent for ControlRate2 {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, sz) = (self.n_nodes, self.size);
        let v = s.add_input("u_in", self.n_in * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        s.add_input("dt_dstau", n);
        let v = s.add_output("u_rate2", n * sz);
        if let Some(u) = &self.rate2_units {
            v.units(u);
        }
        let rows = self.entries.iter().map(|e| e.0).collect();
        let cols = self.entries.iter().map(|e| e.1).collect();
        s.declare_partials_sparse("u_rate2", "u_in", rows, cols);
        let rr: Vec<usize> = (0..n * sz).collect();
        let rc: Vec<usize> = (0..n * sz).map(|k| k / sz).collect();
        s.declare_partials_sparse("u_rate2", "dt_dstau", rr, rc);
        // Hessian over (u_in, dt_dstau): (dt_i, u_j) cross terms and (dt_i, dt_i).
        let off = self.n_in * sz;
        let mut h: Vec<(usize, usize)> = self
            .entries
            .iter()
            .map(|&(row, col, _)| (off + row / sz, col))
            .collect();
        h.extend((0..n).map(|i| (off + i, off + i)));
        s.declare_hessian(h);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (sz, dt) = (self.size, &i["dt_dstau"]);
        let mut a = self.d2u(&i["u_in"]);
        for (k, v) in a.iter_mut().enumerate() {
            let t = dt[k / sz];
            *v /= t * t;
        }
        o.set("u_rate2", &a);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (sz, dt) = (self.size, &i["dt_dstau"]);
        let a = self.d2u(&i["u_in"]);
        let du = p.get_mut("u_rate2", "u_in").expect("declared");
        for (k, &(row, _, d)) in self.entries.iter().enumerate() {
            let t = dt[row / sz];
            du[k] = d / (t * t);
        }
        let dd = p.get_mut("u_rate2", "dt_dstau").expect("declared");
        for (k, v) in dd.iter_mut().enumerate() {
            let t = dt[k / sz];
            *v = -2.0 * a[k] / (t * t * t);
        }
        Ok(())
    }

    fn compute_hessian(&mut self, i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let (sz, dt, wr) = (self.size, &i["dt_dstau"], &w["u_rate2"]);
        let a = self.d2u(&i["u_in"]);
        for (k, &(row, _, d)) in self.entries.iter().enumerate() {
            let t = dt[row / sz];
            h[k] = -2.0 * wr[row] * d / (t * t * t);
        }
        let m = self.entries.len();
        for node in 0..self.n_nodes {
            let t = dt[node];
            h[m + node] = (0..sz)
                .map(|e| 6.0 * wr[node * sz + e] * a[node * sz + e] / (t * t * t * t))
                .sum();
        }
        Ok(())
    }
}
