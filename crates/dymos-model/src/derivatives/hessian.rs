//! The exact Hessian of the Lagrangian through the model.
//!
//! With the Lagrangian `L = c^T u` (objective and constraints are outputs, `c` holds the
//! objective factor and multipliers), the adjoint `psi` from one transposed solve
//! `(dR/du)^T psi = -c`, the second-derivative blocks `W = sum_k psi_k d2 R_k / du2`
//! of the components, and `Z = du/dx` from colored forward solves, the reduced Hessian is
//! `H = Z^T W Z`. Every product has its structure planned once; each evaluation only
//! refreshes values.

use super::reach::{can_reach, reach_within};
use super::totals::{SolveScratch, TotalJac, keep};
use crate::component::{Vals, ValsMut};
use crate::model::{CompKind, Model, catch};
use dymos_sparse::{Coloring, Pattern};
use rustc_hash::FxHashMap as HashMap;

/// One component's contribution to `W`.
struct CompHess {
    comp: usize,
    /// Per local Hessian entry: (W value index, factor).
    map: Vec<(u32, f64)>,
    buf: Vec<f64>,
}

/// The symbolic plan of `H = Z^T W Z` over the design variables.
pub(crate) struct HessianPlan {
    comps: Vec<CompHess>,
    w_vals: Vec<f64>,
    /// `u` index of each support row of `Z`.
    support: Vec<usize>,
    z_coloring: Coloring,
    z_vals: Vec<f64>,
    /// T = W Z: (t index, w index, z index).
    t_plan: Vec<(u32, u32, u32)>,
    t_len: usize,
    /// H (lower): (h index, z index, t index).
    h_plan: Vec<(u32, u32, u32)>,
    /// Lower-triangle entries `(row, col)` of `H` over the design variables.
    pub structure: Vec<(usize, usize)>,
    pub values: Vec<f64>,
    psi: Vec<f64>,
    /// Buffers kept between evaluations: the solves of `Z`, a component's output weights
    /// and `T = W Z`.
    scratch: SolveScratch,
    w_buf: Vec<f64>,
    t_vals: Vec<f64>,
}

impl HessianPlan {
    /// Plan the Hessian, or explain which component cannot give second derivatives.
    ///
    /// Linear in the declared second derivatives and the entries of `dR/du`: the entries
    /// of `W` and of `T = W Z` are numbered by counting sorts, not hash maps (a dense
    /// interpolation declares `n^2` of them), and `Z`'s search enters only the outputs
    /// from which a second derivative is reachable. The numbering of `W`'s and `T`'s
    /// entries is internal; the order of every sum, and the Hessian's structure and its
    /// order, are those of the plain plan.
    pub fn new(model: &Model, tj: &TotalJac) -> Result<Self, String> {
        // Every declared second derivative's `W` entry (larger u, smaller u), numbered
        // below by the rank of its key.
        let mut keys: Vec<(usize, usize)> = Vec::new();
        let mut comps = Vec::new();
        for (c, comp) in model.comps.iter().enumerate() {
            let Some(h) = &comp.hessian else {
                let linear = comp.partials.iter().all(|d| d.constant.is_some());
                if matches!(comp.kind, CompKind::Ivc) || linear {
                    continue;
                }
                return Err(format!(
                    "component '{}' provides no second derivatives",
                    comp.path
                ));
            };
            let n_in = comp.in_layout.size();
            let local_u = |a: usize| -> (usize, f64) {
                if a < n_in {
                    let k = comp.in_layout.offsets.partition_point(|&o| o <= a) - 1;
                    let inv = &model.inputs[comp.inputs[k]];
                    (
                        inv.src_u(&model.outputs, a - comp.in_layout.offsets[k]),
                        inv.scale,
                    )
                } else {
                    (comp.u_range.start + a - n_in, 1.0)
                }
            };
            let mut map = Vec::with_capacity(h.len());
            for &(a, b) in h {
                let ((ua, fa), (ub, fb)) = (local_u(a), local_u(b));
                let mult = if a != b && ua == ub { 2.0 } else { 1.0 };
                map.push((keys.len() as u32, mult * fa * fb));
                keys.push((ua.max(ub), ua.min(ub)));
            }
            comps.push(CompHess {
                comp: c,
                map,
                buf: vec![0.0; h.len()],
            });
        }
        let n = model.n_u();
        // W's entries in key order; `wi` is the rank.
        let (w_entries, w_rank) = rank_pairs(&keys, n, n);
        drop(keys);
        for ch in &mut comps {
            ch.map.iter_mut().for_each(|m| m.0 = w_rank[m.0 as usize]);
        }
        let mut in_support = vec![false; n];
        for &(p, q) in &w_entries {
            in_support[p] = true;
            in_support[q] = true;
        }
        let support: Vec<usize> = (0..n).filter(|&u| in_support[u]).collect();
        let mut sup_row = vec![usize::MAX; n];
        for (r, &u) in support.iter().enumerate() {
            sup_row[u] = r;
        }
        // Z pattern: support rows reachable from each design variable, column by column.
        let a = &tj.asm.pattern;
        let wanted = can_reach(a, support.iter().copied());
        let (mut stamp, mut seen) = (vec![usize::MAX; n], Vec::new());
        let nx = tj.wrt_u.len();
        let (mut col_ptr, mut row_idx) = (Vec::with_capacity(nx + 1), Vec::new());
        col_ptr.push(0);
        for (j, &w) in tj.wrt_u.iter().enumerate() {
            reach_within(a, w, &wanted, &mut stamp, j, &mut seen);
            let start = row_idx.len();
            row_idx.extend(
                seen.iter()
                    .filter(|&&u| sup_row[u] != usize::MAX)
                    .map(|&u| sup_row[u]),
            );
            row_idx[start..].sort_unstable();
            col_ptr.push(row_idx.len());
        }
        let z_pattern =
            Pattern::from_csc(support.len(), nx, col_ptr, row_idx).map_err(|e| e.to_string())?;
        let z_coloring = Coloring::forward(&z_pattern);
        // Z rows as (col, z index).
        let mut z_rows: Vec<Vec<(usize, usize)>> = vec![Vec::new(); support.len()];
        for (k, (r, c)) in z_pattern.entries().enumerate() {
            z_rows[r].push((c, k));
        }
        // T = W Z with W symmetric: the products in the order they are summed, each with
        // its T entry (row, col), numbered by rank below.
        let (mut t_keys, mut t_plan) = (Vec::new(), Vec::new());
        for (wi, &(p, q)) in w_entries.iter().enumerate() {
            let (rp, rq) = (sup_row[p], sup_row[q]);
            let mut add = |row: usize, col_src: usize| {
                for &(b, zk) in &z_rows[col_src] {
                    t_keys.push((row, b));
                    t_plan.push((0, wi as u32, zk as u32));
                }
            };
            add(rp, rq);
            if rp != rq {
                add(rq, rp);
            }
        }
        let (t_entries, t_rank) = rank_pairs(&t_keys, support.len(), nx);
        drop(t_keys);
        for (e, t) in t_plan.iter_mut().enumerate() {
            t.0 = t_rank[e];
        }
        // Each T row's (col, t index), in column order (the ranks follow the keys).
        let mut t_rows: Vec<Vec<(usize, u32)>> = vec![Vec::new(); support.len()];
        for (ti, &(r, b)) in t_entries.iter().enumerate() {
            t_rows[r].push((b, ti as u32));
        }
        // H = Z^T T, lower triangle.
        let mut h_index: HashMap<(usize, usize), u32> = HashMap::default();
        let mut h_plan = Vec::new();
        for p in 0..support.len() {
            for &(a_, zk) in &z_rows[p] {
                for &(b, ti) in &t_rows[p] {
                    if a_ >= b {
                        let next = h_index.len() as u32;
                        let hi = *h_index.entry((a_, b)).or_insert(next);
                        h_plan.push((hi, zk as u32, ti));
                    }
                }
            }
        }
        let mut structure = vec![(0, 0); h_index.len()];
        for (&rc, &hi) in &h_index {
            structure[hi as usize] = rc;
        }
        Ok(HessianPlan {
            comps,
            w_vals: vec![0.0; w_entries.len()],
            support,
            z_vals: vec![0.0; z_pattern.nnz()],
            z_coloring,
            t_plan,
            t_len: t_entries.len(),
            values: vec![0.0; structure.len()],
            h_plan,
            structure,
            psi: vec![0.0; n],
            scratch: SolveScratch::default(),
            w_buf: Vec::new(),
            t_vals: Vec::new(),
        })
    }

    /// Compute `Z = du/dx` (after the totals' linearization at the same point).
    pub fn compute_z(&mut self, tj: &TotalJac) -> Result<(), String> {
        let n = tj.asm.u_range.len();
        let groups = self.z_coloring.fwd_groups();
        let sc = &mut self.scratch;
        for (b, chunk) in groups.chunks(32).enumerate() {
            let rhs = sc.rhs(n, chunk.len());
            for (c, g) in chunk.iter().enumerate() {
                for &j in g {
                    rhs[c * n + tj.wrt_u[j]] += 1.0;
                }
            }
            tj.lu.solve_columns(rhs, chunk.len(), false)?;
            for c in 0..chunk.len() {
                let y = self.support.iter().map(|&u| sc.rhs[c * n + u]);
                keep(&mut sc.fwd, b * 32 + c, y);
            }
        }
        self.z_coloring
            .recover(&sc.fwd[..groups.len()], &[], &mut self.z_vals)
            .map_err(|e| e.to_string())
    }

    /// The Hessian values for the Lagrangian weights `c` over `u` (after [`Self::compute_z`]).
    pub fn compute(&mut self, model: &mut Model, tj: &TotalJac, c: &[f64]) -> Result<(), String> {
        self.psi.iter_mut().zip(c).for_each(|(p, &ci)| *p = -ci);
        tj.lu.solve_transpose(&mut self.psi, 1)?;
        self.w_vals.iter_mut().for_each(|v| *v = 0.0);
        for ch in &mut self.comps {
            model.gather(ch.comp);
            let comp = &mut model.comps[ch.comp];
            let r = comp.u_range.clone();
            let inputs = Vals::new(&comp.in_layout, &comp.in_buf);
            let w = &mut self.w_buf;
            w.clear();
            let res = match &mut comp.kind {
                CompKind::Explicit(e) => {
                    w.extend(self.psi[r].iter().map(|p| -p));
                    let wv = ValsMut::new(&comp.out_layout, w);
                    catch(|| e.compute_hessian(&inputs, &wv.as_vals(), &mut ch.buf))
                }
                CompKind::Implicit(im) => {
                    w.extend_from_slice(&self.psi[r.clone()]);
                    let outs = Vals::new(&comp.out_layout, &model.u[r]);
                    let wv = ValsMut::new(&comp.out_layout, w);
                    catch(|| im.compute_hessian(&inputs, &outs, &wv.as_vals(), &mut ch.buf))
                }
                CompKind::Ivc => Ok(()),
            };
            res.map_err(|m| format!("component '{}' second derivatives: {m}", comp.path))?;
            for (k, &(wi, f)) in ch.map.iter().enumerate() {
                self.w_vals[wi as usize] += f * ch.buf[k];
            }
        }
        let t = &mut self.t_vals;
        t.clear();
        t.resize(self.t_len, 0.0);
        for &(ti, wi, zk) in &self.t_plan {
            t[ti as usize] += self.w_vals[wi as usize] * self.z_vals[zk as usize];
        }
        self.values.iter_mut().for_each(|v| *v = 0.0);
        for &(hi, zk, ti) in &self.h_plan {
            self.values[hi as usize] += self.z_vals[zk as usize] * t[ti as usize];
        }
        if self.values.iter().any(|v| !v.is_finite()) {
            return Err("the Hessian of the Lagrangian has non-finite entries".into());
        }
        Ok(())
    }
}

/// The distinct pairs of `keys` (first `< n0`, second `< n1`) in increasing order, and
/// each key's rank among them: two stable counting sorts (by the second, then by the
/// first), linear in the keys and the ranges.
fn rank_pairs(keys: &[(usize, usize)], n0: usize, n1: usize) -> (Vec<(usize, usize)>, Vec<u32>) {
    let all: Vec<u32> = (0..keys.len() as u32).collect();
    let by_second = counting_sort(&all, n1, |e| keys[e as usize].1);
    drop(all);
    let order = counting_sort(&by_second, n0, |e| keys[e as usize].0);
    drop(by_second);
    let mut unique = Vec::new();
    let mut rank = vec![0u32; keys.len()];
    for &e in &order {
        let k = keys[e as usize];
        if unique.last() != Some(&k) {
            unique.push(k);
        }
        rank[e as usize] = (unique.len() - 1) as u32;
    }
    (unique, rank)
}

/// `items` stably sorted by `key` (each `< n`).
fn counting_sort(items: &[u32], n: usize, key: impl Fn(u32) -> usize) -> Vec<u32> {
    let mut next = vec![0usize; n + 1];
    for &e in items {
        next[key(e) + 1] += 1;
    }
    for k in 0..n {
        next[k + 1] += next[k];
    }
    let mut out = vec![0u32; items.len()];
    for &e in items {
        let k = key(e);
        out[next[k]] = e;
        next[k] += 1;
    }
    out
}
