//! A polynomial control's values and rates at every node of a phase.
//!
//! One polynomial of order `p` spans the whole phase; its design values sit at the `p + 1`
//! LGL nodes in phase tau. With `L`, `D` and `D2` the Lagrange interpolation, first- and
//! second-derivative matrices from those nodes to the phase's nodes (all in phase tau), and
//! `dtau/dt = 2 / t_duration`:
//!
//! `u = L u_d`, `du/dt = (2 / t_d) D u_d`, `d2u/dt2 = (4 / t_d^2) D2 u_d`.
//!
//! The values are linear in the design values; the rates depend on the duration too, so
//! the component declares the `(t_d, u_d)` cross terms and the `(t_d, t_d)` term of the
//! Hessian.

use crate::GridError;
use crate::grid::{differentiation_matrix, interpolation_matrix};
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// One polynomial control's interpolation to the phase's nodes.
pub(crate) struct PolynomialControlInterp {
    /// Number of polynomial nodes (order + 1) and of phase nodes.
    n_in: usize,
    n_nodes: usize,
    size: usize,
    units: Option<String>,
    rate_units: Option<String>,
    rate2_units: Option<String>,
    time_units: Option<String>,
    /// Dense `n_nodes x n_in` matrices, row-major: L, D and D2 (phase tau).
    l: Vec<f64>,
    d: Vec<f64>,
    d2: Vec<f64>,
}

/// What a polynomial control's interpolation needs.
pub(crate) struct PolySpec {
    /// Phase tau of the polynomial's nodes (the LGL nodes of its order).
    pub poly_tau: Vec<f64>,
    /// Phase tau of every node of the phase.
    pub node_tau: Vec<f64>,
    /// Entries per node.
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
    pub rate2_units: Option<String>,
    /// Units of time (of the duration input).
    pub time_units: Option<String>,
}

impl PolynomialControlInterp {
    pub fn new(spec: PolySpec) -> Result<Self, GridError> {
        let (x, y) = (&spec.poly_tau, &spec.node_tau);
        let l = interpolation_matrix(x, y)?;
        let d = differentiation_matrix(x, y)?;
        // The first derivative has lower degree, so its values at the polynomial's own
        // nodes represent it exactly: D2 = D(x -> y) D(x -> x).
        let dxx = differentiation_matrix(x, x)?;
        let m = x.len();
        let mut d2 = vec![0.0; y.len() * m];
        for r in 0..y.len() {
            for c in 0..m {
                d2[r * m + c] = (0..m).map(|k| d.row(r)[k] * dxx.row(k)[c]).sum();
            }
        }
        Ok(PolynomialControlInterp {
            n_in: m,
            n_nodes: y.len(),
            size: spec.size,
            units: spec.units,
            rate_units: spec.rate_units,
            rate2_units: spec.rate2_units,
            time_units: spec.time_units,
            l: l.as_slice().to_vec(),
            d: d.as_slice().to_vec(),
            d2,
        })
    }

    /// `a[node * size + e] = sum_k m[node, k] u[k * size + e]`.
    fn apply(&self, m: &[f64], u: &[f64]) -> Vec<f64> {
        let (ni, sz) = (self.n_in, self.size);
        let mut a = vec![0.0; self.n_nodes * sz];
        for r in 0..self.n_nodes {
            for k in 0..ni {
                let w = m[r * ni + k];
                for e in 0..sz {
                    a[r * sz + e] += w * u[k * sz + e];
                }
            }
        }
        a
    }

    /// Rows and columns of a dense (node, poly node) matrix expanded over the entries.
    fn pattern(&self) -> (Vec<usize>, Vec<usize>) {
        let (ni, sz) = (self.n_in, self.size);
        let (mut rows, mut cols) = (Vec::new(), Vec::new());
        for r in 0..self.n_nodes {
            for k in 0..ni {
                for e in 0..sz {
                    rows.push(r * sz + e);
                    cols.push(k * sz + e);
                }
            }
        }
        (rows, cols)
    }

    /// The values of a matrix in [`pattern`](Self::pattern)'s order, times `f`.
    fn expanded(&self, m: &[f64], f: f64) -> Vec<f64> {
        let (ni, sz) = (self.n_in, self.size);
        let mut v = Vec::with_capacity(self.n_nodes * ni * sz);
        for r in 0..self.n_nodes {
            for k in 0..ni {
                v.extend(std::iter::repeat_n(f * m[r * ni + k], sz));
            }
        }
        v
    }
}

fn with_units(v: &mut dymos_model::VarSpec, u: &Option<String>) {
    if let Some(u) = u {
        v.units(u);
    }
}

impl ExplicitComponent for PolynomialControlInterp {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, ni, sz) = (self.n_nodes, self.n_in, self.size);
        with_units(s.add_input("u_in", ni * sz), &self.units);
        with_units(s.add_input("t_duration", 1), &self.time_units);
        with_units(s.add_output("u", n * sz), &self.units);
        with_units(s.add_output("u_rate", n * sz), &self.rate_units);
        with_units(s.add_output("u_rate2", n * sz), &self.rate2_units);
        let (rows, cols) = self.pattern();
        let lv = self.expanded(&self.l, 1.0);
        s.declare_partials_sparse("u", "u_in", rows.clone(), cols.clone())
            .val(&lv);
        s.declare_partials_sparse("u_rate", "u_in", rows.clone(), cols.clone());
        s.declare_partials_sparse("u_rate2", "u_in", rows, cols);
        let all: Vec<usize> = (0..n * sz).collect();
        s.declare_partials_sparse("u_rate", "t_duration", all.clone(), vec![0; n * sz]);
        s.declare_partials_sparse("u_rate2", "t_duration", all, vec![0; n * sz]);
        // Hessian over (u_in, t_duration): the (t_d, u_j) cross terms and (t_d, t_d).
        let off = ni * sz;
        let mut h: Vec<(usize, usize)> = (0..off).map(|j| (off, j)).collect();
        h.push((off, off));
        s.declare_hessian(h);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (u, td) = (&i["u_in"], i.scalar("t_duration"));
        let a = 2.0 / td;
        let rate: Vec<f64> = self.apply(&self.d, u).iter().map(|v| a * v).collect();
        let rate2: Vec<f64> = self.apply(&self.d2, u).iter().map(|v| a * a * v).collect();
        o.set("u", &self.apply(&self.l, u));
        o.set("u_rate", &rate);
        o.set("u_rate2", &rate2);
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let (u, td) = (&i["u_in"], i.scalar("t_duration"));
        let a = 2.0 / td;
        let dr = self.expanded(&self.d, a);
        p.get_mut("u_rate", "u_in")
            .expect("declared")
            .copy_from_slice(&dr);
        let dr2 = self.expanded(&self.d2, a * a);
        p.get_mut("u_rate2", "u_in")
            .expect("declared")
            .copy_from_slice(&dr2);
        // d(2/t)/dt = -(2/t^2), d(4/t^2)/dt = -(8/t^3).
        let du: Vec<f64> = self
            .apply(&self.d, u)
            .iter()
            .map(|v| -2.0 * v / (td * td))
            .collect();
        p.get_mut("u_rate", "t_duration")
            .expect("declared")
            .copy_from_slice(&du);
        let du2: Vec<f64> = self
            .apply(&self.d2, u)
            .iter()
            .map(|v| -8.0 * v / (td * td * td))
            .collect();
        p.get_mut("u_rate2", "t_duration")
            .expect("declared")
            .copy_from_slice(&du2);
        Ok(())
    }

    fn compute_hessian(&mut self, i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let (u, td) = (&i["u_in"], i.scalar("t_duration"));
        let (w1, w2) = (&w["u_rate"], &w["u_rate2"]);
        let (ni, sz) = (self.n_in, self.size);
        let (t2, t3, t4) = (td * td, td * td * td, td * td * td * td);
        // Cross terms: sum_r w1_r (-2/t^2) D[r, k] + w2_r (-8/t^3) D2[r, k], per entry e.
        for k in 0..ni {
            for e in 0..sz {
                let mut s = 0.0;
                for r in 0..self.n_nodes {
                    let row = r * sz + e;
                    s += w1[row] * (-2.0 / t2) * self.d[r * ni + k]
                        + w2[row] * (-8.0 / t3) * self.d2[r * ni + k];
                }
                h[k * sz + e] = s;
            }
        }
        let (a1, a2) = (self.apply(&self.d, u), self.apply(&self.d2, u));
        h[ni * sz] = (0..self.n_nodes * sz)
            .map(|r| w1[r] * 4.0 * a1[r] / t3 + w2[r] * 24.0 * a2[r] / t4)
            .sum();
        Ok(())
    }
}
