//! Radau defects: `defect = D x - (dt/dstau) f` at the collocation nodes (paper eqs. 6-7).

use super::interp::SegmentMaps;
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// The defects of one state.
pub(crate) struct RadauDefects {
    /// From all state nodes (positions into the `x` input) to the collocation nodes.
    pub maps: SegmentMaps,
    pub n_state_nodes: usize,
    /// Position of each collocation node's row in the output (node index -> row).
    pub col_row: Vec<usize>,
    pub n_col: usize,
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
    entries: Vec<(usize, usize, f64)>,
}

impl RadauDefects {
    pub fn new(
        maps: SegmentMaps,
        n_state_nodes: usize,
        col_row: Vec<usize>,
        n_col: usize,
        size: usize,
        units: Option<String>,
        rate_units: Option<String>,
    ) -> Self {
        RadauDefects {
            maps,
            n_state_nodes,
            col_row,
            n_col,
            size,
            units,
            rate_units,
            entries: Vec::new(),
        }
    }
}

impl ExplicitComponent for RadauDefects {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (nc, sz) = (self.n_col, self.size);
        let v = s.add_input("x", self.n_state_nodes * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let v = s.add_input("f", nc * sz);
        if let Some(u) = &self.rate_units {
            v.units(u);
        }
        s.add_input("dt_dstau", nc);
        let v = s.add_output("defect", nc * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        self.entries.clear();
        for sm in &self.maps.segs {
            for (r, &node) in sm.to.iter().enumerate() {
                let row = self.col_row[node];
                for (c, &k) in sm.from.iter().enumerate() {
                    for e in 0..sz {
                        self.entries.push((row * sz + e, k * sz + e, sm.d[(r, c)]));
                    }
                }
            }
        }
        let (r, c, v): (Vec<usize>, Vec<usize>, Vec<f64>) = self.entries.iter().fold(
            (Vec::new(), Vec::new(), Vec::new()),
            |(mut r, mut c, mut v), &(a, b, d)| {
                r.push(a);
                c.push(b);
                v.push(d);
                (r, c, v)
            },
        );
        s.declare_partials_sparse("defect", "x", r, c).val(&v);
        let diag: Vec<usize> = (0..nc * sz).collect();
        s.declare_partials_sparse("defect", "f", diag.clone(), diag.clone());
        let node: Vec<usize> = (0..nc * sz).map(|k| k / sz).collect();
        s.declare_partials_sparse("defect", "dt_dstau", diag, node);
        // Hessian: d2/(df_k d dt_k) = -1 per entry; local order (x, f, dt_dstau).
        let (f0, t0) = (self.n_state_nodes * sz, self.n_state_nodes * sz + nc * sz);
        s.declare_hessian((0..nc * sz).map(|k| (t0 + k / sz, f0 + k)).collect());
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (x, f, dt, sz) = (&i["x"], &i["f"], &i["dt_dstau"], self.size);
        let mut d = vec![0.0; self.n_col * sz];
        for &(r, c, v) in &self.entries {
            d[r] += v * x[c];
        }
        for k in 0..self.n_col * sz {
            d[k] -= dt[k / sz] * f[k];
        }
        o.set("defect", &d);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (f, dt, sz) = (&i["f"], &i["dt_dstau"], self.size);
        let n = self.n_col * sz;
        let df: Vec<f64> = (0..n).map(|k| -dt[k / sz]).collect();
        p.set("defect", "f", &df);
        let dd: Vec<f64> = (0..n).map(|k| -f[k]).collect();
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
