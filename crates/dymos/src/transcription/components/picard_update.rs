//! Picard shooting's components (Dymos' `PicardUpdateComp` and `MultipleShootingUpdateComp`).
//!
//! On segment $s$ with nodes $\sigma_0 = -1 < \dots < \sigma_{m-1} = 1$, the integral form of
//! $\dot x = f$ is $X_i = x_0 + \sum_j A_{ij}\,(dt/d\sigma)_j f_j$:
//! * forward, $x_0$ is the segment's initial value and $A = B$, the Birkhoff matrix
//!   ($B_{ij} = \int_{-1}^{\sigma_i} \ell_j$);
//! * backward, $x_0$ is the segment's final value and $A = B - \mathbf{1} w^T$
//!   ($A_{ij} = -\int_{\sigma_i}^{1} \ell_j$, with $w$ the last row of $B$).
//!
//! [`PicardUpdate`] evaluates the right-hand side from the rates `f` (an ODE evaluated at
//! the current states); fed back to the ODE inside a group with a nonlinear solver, its
//! fixed point is the solution of the integral equations (Gauss-Seidel on that loop is the
//! Picard iteration itself). [`SegmentStarts`] gives every segment its $x_0$: the phase's
//! design value for the first segment (forward) or the last (backward), the neighbouring
//! segment's end value for the others.

use crate::grid::Matrix;
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};
use std::ops::Range;

/// One state of the Picard components: name, size per node, units of the state and of its
/// rate.
pub(crate) struct PicardVar {
    pub name: String,
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
}

/// `<s>[i] = x0:<s>[seg(i)] + sum_j A_ij dt_dstau_j f:<s>[j]` over the nodes of each segment.
pub(crate) struct PicardUpdate {
    /// The node range of every segment.
    pub segments: Vec<Range<usize>>,
    /// The integration matrix of every segment (`m x m` for `m` nodes).
    pub mats: Vec<Matrix>,
    pub vars: Vec<PicardVar>,
}

impl PicardUpdate {
    /// The input holding the rates of state `s` at every node.
    pub fn rate_input(s: &str) -> String {
        format!("f:{s}")
    }
    /// The input holding every segment's starting value of state `s`.
    pub fn start_input(s: &str) -> String {
        format!("x0:{s}")
    }
    fn n(&self) -> usize {
        self.segments.last().map_or(0, |r| r.end)
    }
    /// The nonzero `(i, j, A_ij)` of every segment, in phase node indices.
    fn entries(&self) -> impl Iterator<Item = (usize, usize, f64)> + '_ {
        self.segments.iter().zip(&self.mats).flat_map(|(r, a)| {
            let r0 = r.start;
            (0..r.len()).flat_map(move |i| {
                a.row(i)
                    .iter()
                    .enumerate()
                    .filter(|(_, v)| **v != 0.0)
                    .map(move |(j, &v)| (r0 + i, r0 + j, v))
            })
        })
    }
}

fn unit(v: &mut dymos_model::VarSpec, u: &Option<String>) {
    if let Some(u) = u {
        v.units(u);
    }
}

impl ExplicitComponent for PicardUpdate {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, nseg) = (self.n(), self.segments.len());
        let entries: Vec<(usize, usize, f64)> = self.entries().collect();
        let seg_of: Vec<usize> = self
            .segments
            .iter()
            .enumerate()
            .flat_map(|(k, r)| r.clone().map(move |_| k))
            .collect();
        // Inputs in this order: per state x0 then f; dt_dstau last.
        let mut off = 0;
        let mut f_offsets = Vec::new();
        for v in &self.vars {
            unit(
                s.add_input(&Self::start_input(&v.name), nseg * v.size),
                &v.units,
            );
            off += nseg * v.size;
            unit(
                s.add_input(&Self::rate_input(&v.name), n * v.size),
                &v.rate_units,
            );
            f_offsets.push(off);
            off += n * v.size;
        }
        s.add_input("dt_dstau", n);
        let dt_off = off;
        let mut hess = Vec::new();
        for (v, &f_off) in self.vars.iter().zip(&f_offsets) {
            let sz = v.size;
            unit(s.add_output(&v.name, n * sz), &v.units);
            let rows: Vec<usize> = (0..n * sz).collect();
            let cols: Vec<usize> = rows.iter().map(|&k| seg_of[k / sz] * sz + k % sz).collect();
            s.declare_partials_sparse(&v.name, &Self::start_input(&v.name), rows, cols)
                .val(&vec![1.0; n * sz]);
            let (mut r, mut cf, mut ct) = (Vec::new(), Vec::new(), Vec::new());
            for &(i, j, _) in &entries {
                for e in 0..sz {
                    r.push(i * sz + e);
                    cf.push(j * sz + e);
                    ct.push(j);
                }
            }
            s.declare_partials_sparse(&v.name, &Self::rate_input(&v.name), r.clone(), cf);
            s.declare_partials_sparse(&v.name, "dt_dstau", r, ct);
            // The only second derivatives: d2 X_i / (d dt_j d f_j) = A_ij, one entry per
            // (node, element) pair.
            for j in 0..n {
                for e in 0..sz {
                    hess.push((dt_off + j, f_off + j * sz + e));
                }
            }
        }
        s.declare_hessian(hess);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let dt = &i["dt_dstau"];
        for v in &self.vars {
            let (x0, f, sz) = (
                &i[Self::start_input(&v.name).as_str()],
                &i[Self::rate_input(&v.name).as_str()],
                v.size,
            );
            let mut x = vec![0.0; self.n() * sz];
            for (k, r) in self.segments.iter().enumerate() {
                for node in r.clone() {
                    x[node * sz..(node + 1) * sz].copy_from_slice(&x0[k * sz..(k + 1) * sz]);
                }
            }
            for (a, b, val) in self.entries() {
                for e in 0..sz {
                    x[a * sz + e] += val * dt[b] * f[b * sz + e];
                }
            }
            o.set(&v.name, &x);
        }
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let dt = &i["dt_dstau"];
        let entries: Vec<(usize, usize, f64)> = self.entries().collect();
        for v in &self.vars {
            let (f, sz) = (&i[Self::rate_input(&v.name).as_str()], v.size);
            let (mut df, mut dd) = (Vec::new(), Vec::new());
            for &(_, j, val) in &entries {
                for e in 0..sz {
                    df.push(val * dt[j]);
                    dd.push(val * f[j * sz + e]);
                }
            }
            p.set(&v.name, &Self::rate_input(&v.name), &df);
            p.set(&v.name, "dt_dstau", &dd);
        }
        Ok(())
    }

    fn compute_hessian(&mut self, _i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let n = self.n();
        let entries: Vec<(usize, usize, f64)> = self.entries().collect();
        let mut q = 0;
        for v in &self.vars {
            let (wv, sz) = (&w[v.name.as_str()], v.size);
            let mut acc = vec![0.0; n * sz];
            for &(a, b, val) in &entries {
                for e in 0..sz {
                    acc[b * sz + e] += val * wv[a * sz + e];
                }
            }
            h[q..q + n * sz].copy_from_slice(&acc);
            q += n * sz;
        }
        Ok(())
    }
}

/// Every segment's starting value: forward, `x_d` for segment 0 and the last node of
/// segment `k - 1` for segment `k`; backward, `x_d` for the last segment and the first node
/// of segment `k + 1` for segment `k` (linear, constant partials).
pub(crate) struct SegmentStarts {
    pub segments: Vec<Range<usize>>,
    pub forward: bool,
    /// (name, size, units) of every state.
    pub vars: Vec<(String, usize, Option<String>)>,
}

impl SegmentStarts {
    /// The input holding the phase's design value of state `s`.
    pub fn design_input(s: &str) -> String {
        format!("x_d:{s}")
    }
    /// The input holding state `s` at every node.
    pub fn nodes_input(s: &str) -> String {
        format!("x:{s}")
    }
    /// For every segment, `None` (the design value) or the node it starts from.
    fn sources(&self) -> Vec<Option<usize>> {
        let nseg = self.segments.len();
        (0..nseg)
            .map(|k| {
                if self.forward {
                    (k > 0).then(|| self.segments[k - 1].end - 1)
                } else {
                    (k + 1 < nseg).then(|| self.segments[k + 1].start)
                }
            })
            .collect()
    }
}

impl ExplicitComponent for SegmentStarts {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let nseg = self.segments.len();
        let n = self.segments.last().map_or(0, |r| r.end);
        let src = self.sources();
        for (name, sz, units) in &self.vars {
            let sz = *sz;
            unit(s.add_output(name, nseg * sz), units);
            unit(s.add_input(&Self::design_input(name), sz), units);
            let design_seg = if self.forward { 0 } else { nseg - 1 };
            let rows: Vec<usize> = (0..sz).map(|e| design_seg * sz + e).collect();
            s.declare_partials_sparse(name, &Self::design_input(name), rows, (0..sz).collect())
                .val(&vec![1.0; sz]);
            if nseg > 1 {
                unit(s.add_input(&Self::nodes_input(name), n * sz), units);
                let (mut r, mut c) = (Vec::new(), Vec::new());
                for (k, node) in src.iter().enumerate() {
                    if let Some(node) = node {
                        for e in 0..sz {
                            r.push(k * sz + e);
                            c.push(node * sz + e);
                        }
                    }
                }
                let m = r.len();
                s.declare_partials_sparse(name, &Self::nodes_input(name), r, c)
                    .val(&vec![1.0; m]);
            }
        }
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let nseg = self.segments.len();
        let src = self.sources();
        for (name, sz, _) in &self.vars {
            let sz = *sz;
            let xd = &i[Self::design_input(name).as_str()];
            let mut out = vec![0.0; nseg * sz];
            for (k, node) in src.iter().enumerate() {
                let v = match node {
                    None => xd,
                    Some(node) => &i[Self::nodes_input(name).as_str()][node * sz..(node + 1) * sz],
                };
                out[k * sz..(k + 1) * sz].copy_from_slice(v);
            }
            o.set(name, &out);
        }
        Ok(())
    }
}
