//! Gauss-Lobatto defects (paper eq. 5): `defect = A_d x_d + (dt/dstau) (B_d f_d - f_c)` at the
//! collocation nodes, in segment tau.

use super::gl_interp::{GlSeg, seg_entries};
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// The defects of one state.
pub(crate) struct GlDefects {
    pub segs: Vec<GlSeg>,
    pub n_disc: usize,
    pub n_col: usize,
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
    entries: Vec<(usize, usize, usize, usize, usize)>,
}

impl GlDefects {
    pub fn new(
        segs: Vec<GlSeg>,
        n_disc: usize,
        n_col: usize,
        size: usize,
        units: Option<String>,
        rate_units: Option<String>,
    ) -> Self {
        GlDefects {
            segs,
            n_disc,
            n_col,
            size,
            units,
            rate_units,
            entries: Vec::new(),
        }
    }
}

impl ExplicitComponent for GlDefects {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (nd, nc, sz) = (self.n_disc, self.n_col, self.size);
        let v = s.add_input("x_d", nd * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        for (name, n) in [("f_d", nd), ("f_c", nc)] {
            let v = s.add_input(name, n * sz);
            if let Some(u) = &self.rate_units {
                v.units(u);
            }
        }
        s.add_input("dt_dstau", nc);
        let v = s.add_output("defect", nc * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        self.entries = seg_entries(&self.segs, sz);
        let segs = &self.segs;
        let (mut r, mut c, mut a) = (Vec::new(), Vec::new(), Vec::new());
        for &(row, col, sg, lr, lc) in &self.entries {
            r.push(row);
            c.push(col);
            a.push(segs[sg].h.a_d[(lr, lc)]);
        }
        s.declare_partials_sparse("defect", "x_d", r.clone(), c.clone())
            .val(&a);
        s.declare_partials_sparse("defect", "f_d", r, c);
        let diag: Vec<usize> = (0..nc * sz).collect();
        let node: Vec<usize> = (0..nc * sz).map(|k| k / sz).collect();
        s.declare_partials_sparse("defect", "f_c", diag.clone(), diag.clone());
        s.declare_partials_sparse("defect", "dt_dstau", diag, node);
        // Hessian over (x_d, f_d, f_c, dt_dstau): (dt_r, f_d) = B_d and (dt_r, f_c[r]) = -1.
        let (fd0, fc0, t0) = (nd * sz, 2 * nd * sz, 2 * nd * sz + nc * sz);
        let mut h: Vec<(usize, usize)> = self
            .entries
            .iter()
            .map(|&(row, col, ..)| (t0 + row / sz, fd0 + col))
            .collect();
        h.extend((0..nc * sz).map(|k| (t0 + k / sz, fc0 + k)));
        s.declare_hessian(h);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (x, fd, fc, dt) = (&i["x_d"], &i["f_d"], &i["f_c"], &i["dt_dstau"]);
        let sz = self.size;
        let mut d = vec![0.0; self.n_col * sz];
        for &(row, col, sg, lr, lc) in &self.entries {
            let h = &self.segs[sg].h;
            d[row] += h.a_d[(lr, lc)] * x[col] + dt[row / sz] * h.b_d[(lr, lc)] * fd[col];
        }
        for (k, dk) in d.iter_mut().enumerate() {
            *dk -= dt[k / sz] * fc[k];
        }
        o.set("defect", &d);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (fd, fc, dt, sz) = (&i["f_d"], &i["f_c"], &i["dt_dstau"], self.size);
        let n = self.n_col * sz;
        let mut g: Vec<f64> = (0..n).map(|k| -fc[k]).collect();
        let dfd = p.get_mut("defect", "f_d").expect("declared");
        for (k, &(row, col, sg, lr, lc)) in self.entries.iter().enumerate() {
            let b = self.segs[sg].h.b_d[(lr, lc)];
            dfd[k] = dt[row / sz] * b;
            g[row] += b * fd[col];
        }
        p.set("defect", "dt_dstau", &g);
        let dfc: Vec<f64> = (0..n).map(|k| -dt[k / sz]).collect();
        p.set("defect", "f_c", &dfc);
        Ok(())
    }

    fn compute_hessian(&mut self, _i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let wd = &w["defect"];
        let m = self.entries.len();
        for (k, &(row, _, sg, lr, lc)) in self.entries.iter().enumerate() {
            h[k] = wd[row] * self.segs[sg].h.b_d[(lr, lc)];
        }
        for k in 0..self.n_col * self.size {
            h[m + k] = -wd[k];
        }
        Ok(())
    }
}
