//! Control values and rates at every node from the control design values.
//!
//! Within each segment the control is the Lagrange polynomial through its control nodes:
//! `u = L u_d`, `du/dt = (D u_d) / (dt/dstau)` (paper eq. 7).

use super::interp::SegmentMaps;
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// One control's interpolation.
pub(crate) struct ControlInterp {
    pub maps: SegmentMaps,
    /// Number of control design values (inputs) and of nodes.
    pub n_in: usize,
    pub n_nodes: usize,
    /// Design-value index of each control node (parallel to the maps' from-positions).
    pub input_of: Vec<usize>,
    /// Scalar size of the control.
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
    /// (rate row, value-input col) entries of D, and for each: (segment, local row, local col).
    entries: Vec<(usize, usize, f64)>,
}

impl ControlInterp {
    pub fn new(
        maps: SegmentMaps,
        n_in: usize,
        n_nodes: usize,
        input_of: Vec<usize>,
        size: usize,
        units: Option<String>,
        rate_units: Option<String>,
    ) -> Self {
        ControlInterp {
            maps,
            n_in,
            n_nodes,
            input_of,
            size,
            units,
            rate_units,
            entries: Vec::new(),
        }
    }

    /// `(node, input, L, D)` for every nonzero pair of the interpolation.
    fn pairs(&self) -> Vec<(usize, usize, f64, f64)> {
        let mut p = Vec::new();
        for sm in &self.maps.segs {
            for (r, &node) in sm.to.iter().enumerate() {
                for (c, &k) in sm.from.iter().enumerate() {
                    p.push((node, self.input_of[k], sm.l[(r, c)], sm.d[(r, c)]));
                }
            }
        }
        p
    }
}

impl ExplicitComponent for ControlInterp {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, sz) = (self.n_nodes, self.size);
        let v = s.add_input("u_in", self.n_in * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        s.add_input("dt_dstau", n);
        let v = s.add_output("u", n * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let v = s.add_output("u_rate", n * sz);
        if let Some(u) = &self.rate_units {
            v.units(u);
        }
        let pairs = self.pairs();
        let (mut rows, mut cols, mut lv) = (Vec::new(), Vec::new(), Vec::new());
        let (mut l_rows, mut l_cols) = (Vec::new(), Vec::new());
        self.entries.clear();
        for &(node, inp, l, d) in &pairs {
            for e in 0..sz {
                rows.push(node * sz + e);
                cols.push(inp * sz + e);
                self.entries.push((node * sz + e, inp * sz + e, d));
                // A node that is a control node has an exact unit row in L (no other
                // entries): the zeros are structural, and leaving them out keeps `u` local
                // where the control nodes are the nodes (Birkhoff, Radau collocation nodes).
                if l != 0.0 {
                    l_rows.push(node * sz + e);
                    l_cols.push(inp * sz + e);
                    lv.push(l);
                }
            }
        }
        s.declare_partials_sparse("u", "u_in", l_rows, l_cols)
            .val(&lv);
        s.declare_partials_sparse("u_rate", "u_in", rows, cols);
        let rr: Vec<usize> = (0..n * sz).collect();
        let rc: Vec<usize> = (0..n * sz).map(|k| k / sz).collect();
        s.declare_partials_sparse("u_rate", "dt_dstau", rr, rc);
        // Hessian over (u_in, dt_dstau): (dt_i, u_j) cross terms and (dt_i, dt_i).
        let off = self.n_in * sz;
        let mut h = Vec::new();
        for &(row, col, _) in &self.entries {
            h.push((off + row / sz, col));
        }
        for i in 0..n {
            h.push((off + i, off + i));
        }
        s.declare_hessian(h);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (sz, uin, dt) = (self.size, &i["u_in"], &i["dt_dstau"]);
        let mut u = vec![0.0; self.n_nodes * sz];
        let mut du = vec![0.0; self.n_nodes * sz];
        for (node, inp, l, d) in self.pairs() {
            for e in 0..sz {
                u[node * sz + e] += l * uin[inp * sz + e];
                du[node * sz + e] += d * uin[inp * sz + e];
            }
        }
        for k in 0..self.n_nodes * sz {
            du[k] /= dt[k / sz];
        }
        o.set("u", &u);
        o.set("u_rate", &du);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (sz, uin, dt) = (self.size, &i["u_in"], &i["dt_dstau"]);
        let mut du = vec![0.0; self.n_nodes * sz];
        let dr = p.get_mut("u_rate", "u_in").expect("declared");
        for (k, &(row, col, d)) in self.entries.iter().enumerate() {
            dr[k] = d / dt[row / sz];
            du[row] += d * uin[col];
        }
        let dd = p.get_mut("u_rate", "dt_dstau").expect("declared");
        for k in 0..self.n_nodes * sz {
            let t = dt[k / sz];
            dd[k] = -du[k] / (t * t);
        }
        Ok(())
    }

    fn compute_hessian(&mut self, i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let (sz, uin, dt, wr) = (self.size, &i["u_in"], &i["dt_dstau"], &w["u_rate"]);
        let mut du = vec![0.0; self.n_nodes * sz];
        for (k, &(row, col, d)) in self.entries.iter().enumerate() {
            let t = dt[row / sz];
            h[k] = -wr[row] * d / (t * t);
            du[row] += d * uin[col];
        }
        let m = self.entries.len();
        for node in 0..self.n_nodes {
            let t = dt[node];
            h[m + node] = (0..sz)
                .map(|e| 2.0 * wr[node * sz + e] * du[node * sz + e] / (t * t * t))
                .sum();
        }
        Ok(())
    }
}
