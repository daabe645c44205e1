//! Gauss-Lobatto state interpolation (paper eq. 2) and node interleaving.
//!
//! In each segment the state is the Hermite interpolant through its values and rates at the
//! discretization nodes: `x_c = A_i x_d + (dt/dstau) B_i f_d` at the collocation nodes.

use crate::GridError;
use crate::grid::{GridData, HermiteMatrices};
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// One segment of a Gauss-Lobatto grid: positions of its discretization nodes (into the
/// disc-node arrays), of its collocation nodes (rows of the col-node arrays) and the Hermite
/// matrices between them.
pub(crate) struct GlSeg {
    pub disc: Vec<usize>,
    pub col: Vec<usize>,
    pub h: HermiteMatrices,
}

/// The per-segment Hermite plans of a Gauss-Lobatto grid.
pub(crate) fn gl_segments(grid: &GridData) -> Result<Vec<GlSeg>, GridError> {
    let (stau, seg) = (grid.node_stau(), grid.node_segment());
    let (disc, col) = (grid.state_disc_indices(), grid.col_indices());
    // The discretization and collocation nodes of each segment, bucketed in one pass
    // each (a scan of every node per segment was quadratic in the segments).
    let bucket = |nodes: &[usize]| {
        let mut by_seg = vec![Vec::new(); grid.num_segments()];
        for (k, &node) in nodes.iter().enumerate() {
            by_seg[seg[node]].push(k);
        }
        by_seg
    };
    let (disc_of, col_of) = (bucket(disc), bucket(col));
    disc_of
        .into_iter()
        .zip(col_of)
        .map(|(d, c)| {
            let dt: Vec<f64> = d.iter().map(|&k| stau[disc[k]]).collect();
            let ct: Vec<f64> = c.iter().map(|&k| stau[col[k]]).collect();
            Ok(GlSeg {
                disc: d,
                col: c,
                h: HermiteMatrices::new(&dt, &ct)?,
            })
        })
        .collect()
}

/// `(out row, in col, segment, local row, local col)` of every entry of a per-segment
/// matrix expanded to `size`-sized entries.
pub(crate) fn seg_entries(segs: &[GlSeg], size: usize) -> Vec<(usize, usize, usize, usize, usize)> {
    let mut v = Vec::new();
    for (s, sg) in segs.iter().enumerate() {
        for (r, &row) in sg.col.iter().enumerate() {
            for (c, &col) in sg.disc.iter().enumerate() {
                for e in 0..size {
                    v.push((row * size + e, col * size + e, s, r, c));
                }
            }
        }
    }
    v
}

fn unzip3(v: impl Iterator<Item = (usize, usize, f64)>) -> (Vec<usize>, Vec<usize>, Vec<f64>) {
    let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
    for (x, y, z) in v {
        a.push(x);
        b.push(y);
        c.push(z);
    }
    (a, b, c)
}

/// One state's values at the collocation nodes.
pub(crate) struct GlStateInterp {
    pub segs: Vec<GlSeg>,
    pub n_disc: usize,
    pub n_col: usize,
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
    entries: Vec<(usize, usize, usize, usize, usize)>,
}

impl GlStateInterp {
    pub fn new(
        segs: Vec<GlSeg>,
        n_disc: usize,
        n_col: usize,
        size: usize,
        units: Option<String>,
        rate_units: Option<String>,
    ) -> Self {
        GlStateInterp {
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

impl ExplicitComponent for GlStateInterp {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (nd, nc, sz) = (self.n_disc, self.n_col, self.size);
        let v = s.add_input("x_d", nd * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let v = s.add_input("f_d", nd * sz);
        if let Some(u) = &self.rate_units {
            v.units(u);
        }
        s.add_input("dt_dstau", nc);
        let v = s.add_output("x_c", nc * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        self.entries = seg_entries(&self.segs, sz);
        let segs = &self.segs;
        let (r, c, a) = unzip3(
            self.entries
                .iter()
                .map(|&(row, col, sg, lr, lc)| (row, col, segs[sg].h.a_i[(lr, lc)])),
        );
        s.declare_partials_sparse("x_c", "x_d", r.clone(), c.clone())
            .val(&a);
        s.declare_partials_sparse("x_c", "f_d", r, c);
        let diag: Vec<usize> = (0..nc * sz).collect();
        let node: Vec<usize> = (0..nc * sz).map(|k| k / sz).collect();
        s.declare_partials_sparse("x_c", "dt_dstau", diag, node);
        // Hessian over (x_d, f_d, dt_dstau): d2 x_c[row] / (d dt_r d f_d[col]) = B_i.
        let (f0, t0) = (nd * sz, 2 * nd * sz);
        s.declare_hessian(
            self.entries
                .iter()
                .map(|&(row, col, ..)| (t0 + row / sz, f0 + col))
                .collect(),
        );
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (x, f, dt, sz) = (&i["x_d"], &i["f_d"], &i["dt_dstau"], self.size);
        let mut xc = vec![0.0; self.n_col * sz];
        for &(row, col, sg, lr, lc) in &self.entries {
            let h = &self.segs[sg].h;
            xc[row] += h.a_i[(lr, lc)] * x[col] + dt[row / sz] * h.b_i[(lr, lc)] * f[col];
        }
        o.set("x_c", &xc);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (f, dt, sz) = (&i["f_d"], &i["dt_dstau"], self.size);
        let mut bf = vec![0.0; self.n_col * sz];
        let df = p.get_mut("x_c", "f_d").expect("declared");
        for (k, &(row, col, sg, lr, lc)) in self.entries.iter().enumerate() {
            let b = self.segs[sg].h.b_i[(lr, lc)];
            df[k] = dt[row / sz] * b;
            bf[row] += b * f[col];
        }
        p.set("x_c", "dt_dstau", &bf);
        Ok(())
    }

    fn compute_hessian(&mut self, _i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let wx = &w["x_c"];
        for (k, &(row, _, sg, lr, lc)) in self.entries.iter().enumerate() {
            h[k] = wx[row] * self.segs[sg].h.b_i[(lr, lc)];
        }
        Ok(())
    }
}

/// Values at every node from values at the discretization nodes and at the collocation
/// nodes: for each variable `v`, `v[disc[k]] = disc:v[k]` and `v[col[k]] = col:v[k]` (linear).
pub(crate) struct Interleave {
    pub n: usize,
    pub disc: Vec<usize>,
    pub col: Vec<usize>,
    /// (name, size, units).
    pub vars: Vec<(String, usize, Option<String>)>,
}

impl ExplicitComponent for Interleave {
    fn setup(&mut self, s: &mut ComponentSetup) {
        for (name, sz, units) in &self.vars {
            let sz = *sz;
            for (part, nodes) in [("disc", &self.disc), ("col", &self.col)] {
                let v = s.add_input(&format!("{part}:{name}"), nodes.len() * sz);
                if let Some(u) = units {
                    v.units(u);
                }
            }
            let v = s.add_output(name, self.n * sz);
            if let Some(u) = units {
                v.units(u);
            }
            for (part, nodes) in [("disc", &self.disc), ("col", &self.col)] {
                let rows: Vec<usize> = nodes
                    .iter()
                    .flat_map(|&node| (0..sz).map(move |e| node * sz + e))
                    .collect();
                let cols: Vec<usize> = (0..rows.len()).collect();
                let ones = vec![1.0; rows.len()];
                s.declare_partials_sparse(name, &format!("{part}:{name}"), rows, cols)
                    .val(&ones);
            }
        }
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        for (name, sz, _) in &self.vars {
            let sz = *sz;
            let mut out = vec![0.0; self.n * sz];
            for (part, nodes) in [("disc", &self.disc), ("col", &self.col)] {
                let v = &i[format!("{part}:{name}").as_str()];
                for (k, &node) in nodes.iter().enumerate() {
                    out[node * sz..(node + 1) * sz].copy_from_slice(&v[k * sz..(k + 1) * sz]);
                }
            }
            o.set(name, &out);
        }
        Ok(())
    }
}
