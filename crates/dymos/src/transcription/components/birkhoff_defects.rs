//! Birkhoff defects of one state (Dymos' `BirkhoffDefectComp`, split in its linear and its
//! nonlinear part).
//!
//! With state values $X$ and state rates in phase tau $V$ at the $n$ nodes, the initial and
//! final values $x_a$, $x_b$, the Birkhoff matrix $B$ and the quadrature weights $w$:
//! * the state defect $X_i - x_a - \sum_j B_{ij} V_j$ ($n$ rows) and the final-state defect
//!   $x_b - x_a - w^T V$ (one row): linear in the design values, with constant partials;
//! * the rate defect $V_i - (dt/d\tau)_i\, f_i$ ($n$ rows), $f$ the ODE's rate.

use crate::grid::Matrix;
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// `defect = [X - x_a - B V; x_b - x_a - w V]` for one state of `size` entries per node.
pub(crate) struct BirkhoffStateDefects {
    pub b: Matrix,
    pub weights: Vec<f64>,
    pub size: usize,
    pub units: Option<String>,
}

impl ExplicitComponent for BirkhoffStateDefects {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, sz) = (self.weights.len(), self.size);
        for (name, len) in [("x", n * sz), ("v", n * sz), ("x_a", sz), ("x_b", sz)] {
            let v = s.add_input(name, len);
            if let Some(u) = &self.units {
                v.units(u);
            }
        }
        let v = s.add_output("defect", (n + 1) * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let diag: Vec<usize> = (0..n * sz).collect();
        s.declare_partials_sparse("defect", "x", diag.clone(), diag)
            .val(&vec![1.0; n * sz]);
        let (mut r, mut c, mut val) = (Vec::new(), Vec::new(), Vec::new());
        for i in 0..=n {
            let row = if i < n { self.b.row(i) } else { &self.weights };
            for (j, &bij) in row.iter().enumerate() {
                if bij != 0.0 {
                    for e in 0..sz {
                        r.push(i * sz + e);
                        c.push(j * sz + e);
                        val.push(-bij);
                    }
                }
            }
        }
        s.declare_partials_sparse("defect", "v", r, c).val(&val);
        let rows: Vec<usize> = (0..(n + 1) * sz).collect();
        let cols: Vec<usize> = rows.iter().map(|k| k % sz).collect();
        s.declare_partials_sparse("defect", "x_a", rows, cols)
            .val(&vec![-1.0; (n + 1) * sz]);
        let last: Vec<usize> = (n * sz..(n + 1) * sz).collect();
        s.declare_partials_sparse("defect", "x_b", last, (0..sz).collect())
            .val(&vec![1.0; sz]);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (x, v, xa, xb) = (&i["x"], &i["v"], &i["x_a"], &i["x_b"]);
        let (n, sz) = (self.weights.len(), self.size);
        let mut d = vec![0.0; (n + 1) * sz];
        for k in 0..=n {
            let row = if k < n { self.b.row(k) } else { &self.weights };
            for e in 0..sz {
                let bv: f64 = row.iter().enumerate().map(|(j, b)| b * v[j * sz + e]).sum();
                let lhs = if k < n { x[k * sz + e] } else { xb[e] };
                d[k * sz + e] = lhs - xa[e] - bv;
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
