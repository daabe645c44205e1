//! Assembly of the partial-derivative matrix `dR/du` of the unified derivative equations.
//!
//! Every output `u` has a residual: `u - value` for independent variables, `u - f(inputs)`
//! for explicit components, and the user's residual for implicit ones. Inputs are replaced
//! by their sources (`input = (source + offset) * scale`), so the matrix is square over `u`.

use super::partials::block_entry;
use crate::model::{CompKind, Model};
use dymos_sparse::Pattern;
use std::ops::Range;

#[derive(Debug, Clone, Copy)]
struct Rule {
    comp: u32,
    idx: u32,
    pos: u32,
    factor: f64,
}

/// The sparse matrix `dR/du` restricted to a range of components and of `u`.
pub(crate) struct Assembler {
    /// Rows and columns of this block are `u_range` shifted to 0.
    pub u_range: Range<usize>,
    pub pattern: Pattern,
    pub values: Vec<f64>,
    unit_diag: Vec<usize>,
    rules: Vec<Rule>,
}

impl Assembler {
    /// Build the structure once from the declared partials.
    pub fn new(model: &Model, comps: Range<usize>, u_range: Range<usize>) -> Self {
        let n = u_range.len();
        let u0 = u_range.start;
        let inside = |k: usize| u_range.contains(&k);
        let mut entries: Vec<(usize, usize)> = Vec::new();
        let mut diag = Vec::new();
        // (comp, value index, row, col, factor) before positions are known.
        let mut raw: Vec<(usize, usize, usize, usize, f64)> = Vec::new();
        for c in comps.clone() {
            let comp = &model.comps[c];
            let explicit = !matches!(comp.kind, CompKind::Implicit(_));
            if explicit {
                for k in comp.u_range.clone() {
                    diag.push(k - u0);
                    entries.push((k - u0, k - u0));
                }
            }
            for (d, b) in comp.partials.iter().zip(&comp.blocks) {
                let ov = comp.out_layout.index_of(&d.of).expect("validated");
                let row0 = comp.u_range.start + comp.out_layout.range(ov).start;
                let wrt_in = comp.in_layout.index_of(&d.wrt);
                let nwrt = match wrt_in {
                    Some(k) => comp.in_layout.range(k).len(),
                    None => comp
                        .out_layout
                        .range(comp.out_layout.index_of(&d.wrt).expect("validated"))
                        .len(),
                };
                for e in 0..b.len {
                    let (r, cc) = block_entry(&d.structure, nwrt, e);
                    let row = row0 + r;
                    let (col, factor) = match wrt_in {
                        Some(k) => {
                            let inv = &model.inputs[comp.inputs[k]];
                            let sign = if explicit { -1.0 } else { 1.0 };
                            (inv.src_u(&model.outputs, cc), sign * inv.scale)
                        }
                        None => {
                            let ov2 = comp.out_layout.index_of(&d.wrt).expect("validated");
                            (
                                comp.u_range.start + comp.out_layout.range(ov2).start + cc,
                                1.0,
                            )
                        }
                    };
                    if inside(row) && inside(col) {
                        entries.push((row - u0, col - u0));
                        raw.push((c, b.offset + e, row - u0, col - u0, factor));
                    }
                }
            }
        }
        let pattern = Pattern::new(n, n, entries).expect("entries are in range");
        let unit_diag = diag
            .iter()
            .map(|&k| pattern.position(k, k).expect("present"))
            .collect();
        let rules = raw
            .into_iter()
            .map(|(comp, idx, r, c, factor)| Rule {
                comp: comp as u32,
                idx: idx as u32,
                pos: pattern.position(r, c).expect("present") as u32,
                factor,
            })
            .collect();
        let values = vec![0.0; pattern.nnz()];
        Assembler {
            u_range,
            pattern,
            values,
            unit_diag,
            rules,
        }
    }

    /// Fill the values from the components' current partials.
    pub fn assemble(&mut self, model: &Model) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
        for &p in &self.unit_diag {
            self.values[p] += 1.0;
        }
        for r in &self.rules {
            self.values[r.pos as usize] +=
                r.factor * model.comps[r.comp as usize].partial_vals[r.idx as usize];
        }
    }
}
