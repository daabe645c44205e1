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
    ///
    /// The entries are gathered block by block (each block's variables resolved once, not
    /// per entry), laid out by column with a counting sort, and each entry's position is
    /// known where it lands: linear in the entries, with no tuple sort and no search per
    /// entry (a dense block of `n^2` entries is most of a Birkhoff segment's set-up).
    pub fn new(model: &Model, comps: Range<usize>, u_range: Range<usize>) -> Self {
        let n = u_range.len();
        let u0 = u_range.start;
        let inside = |k: usize| u_range.contains(&k);
        // Every entry's (row, col) in block coordinates; the unit diagonals' and the rules'
        // entries are indices into these.
        let (mut rows, mut cols): (Vec<u32>, Vec<u32>) = (Vec::new(), Vec::new());
        let mut diag: Vec<u32> = Vec::new();
        let mut rules: Vec<Rule> = Vec::new();
        let push = |r: usize, c: usize, rows: &mut Vec<u32>, cols: &mut Vec<u32>| {
            rows.push((r - u0) as u32);
            cols.push((c - u0) as u32);
            (rows.len() - 1) as u32
        };
        for c in comps.clone() {
            let comp = &model.comps[c];
            let explicit = !matches!(comp.kind, CompKind::Implicit(_));
            if explicit {
                for k in comp.u_range.clone() {
                    diag.push(push(k, k, &mut rows, &mut cols));
                }
            }
            for (d, b) in comp.partials.iter().zip(&comp.blocks) {
                let ov = comp.out_layout.index_of(&d.of).expect("validated");
                let row0 = comp.u_range.start + comp.out_layout.range(ov).start;
                let wrt_in = comp.in_layout.index_of(&d.wrt);
                // The block's columns: `wrt` entry `cc` is `u` index `start + idx[cc]`.
                let (nwrt, start, idx) = match wrt_in {
                    Some(k) => {
                        let inv = &model.inputs[comp.inputs[k]];
                        let nwrt = comp.in_layout.range(k).len();
                        (
                            nwrt,
                            model.outputs[inv.src].start,
                            inv.src_indices.as_deref(),
                        )
                    }
                    None => {
                        let ov2 = comp.out_layout.index_of(&d.wrt).expect("validated");
                        let r = comp.out_layout.range(ov2);
                        (r.len(), comp.u_range.start + r.start, None)
                    }
                };
                let factor = match wrt_in {
                    Some(k) => {
                        let sign = if explicit { -1.0 } else { 1.0 };
                        sign * model.inputs[comp.inputs[k]].scale
                    }
                    None => 1.0,
                };
                for e in 0..b.len {
                    let (r, cc) = block_entry(&d.structure, nwrt, e);
                    let (row, col) = (row0 + r, start + idx.map_or(cc, |ix| ix[cc]));
                    if inside(row) && inside(col) {
                        let at = push(row, col, &mut rows, &mut cols);
                        rules.push(Rule {
                            comp: c as u32,
                            idx: (b.offset + e) as u32,
                            pos: at,
                            factor,
                        });
                    }
                }
            }
        }
        let (pattern, pos) = csc_positions(n, &rows, &cols);
        drop((rows, cols));
        let unit_diag = diag.iter().map(|&e| pos[e as usize] as usize).collect();
        for r in &mut rules {
            r.pos = pos[r.pos as usize];
        }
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

/// The `n x n` pattern of the entries `(rows[e], cols[e])` (duplicates merged) and each
/// entry's CSC position: a counting sort by column (stable), then each column's rows
/// sorted only when they are not in order already (a declared block's column usually is).
fn csc_positions(n: usize, rows: &[u32], cols: &[u32]) -> (Pattern, Vec<u32>) {
    let mut col_ptr = vec![0usize; n + 1];
    for &c in cols {
        col_ptr[c as usize + 1] += 1;
    }
    for j in 0..n {
        col_ptr[j + 1] += col_ptr[j];
    }
    let mut next = col_ptr.clone();
    let mut by_col = vec![0u32; rows.len()];
    for (e, &c) in cols.iter().enumerate() {
        by_col[next[c as usize]] = e as u32;
        next[c as usize] += 1;
    }
    drop(next);
    let mut pos = vec![0u32; rows.len()];
    let mut row_idx = Vec::with_capacity(rows.len());
    let mut ptr = Vec::with_capacity(n + 1);
    ptr.push(0);
    for j in 0..n {
        let seg = &mut by_col[col_ptr[j]..col_ptr[j + 1]];
        if seg
            .windows(2)
            .any(|w| rows[w[0] as usize] > rows[w[1] as usize])
        {
            seg.sort_by_key(|&e| rows[e as usize]);
        }
        let mut last = u32::MAX;
        for &e in seg.iter() {
            let r = rows[e as usize];
            if r != last {
                row_idx.push(r as usize);
                last = r;
            }
            pos[e as usize] = (row_idx.len() - 1) as u32;
        }
        ptr.push(row_idx.len());
    }
    let pattern = Pattern::from_csc(n, n, ptr, row_idx).expect("sorted, unique, in range");
    (pattern, pos)
}
