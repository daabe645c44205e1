//! Computing a component's partial derivatives: exact, or by finite differences.

use crate::component::{PartialMethod, Partials, Vals, ValsMut};
use crate::model::{CompKind, Model, catch};

/// The `(row, col)` of entry `e` of a declared block with `nwrt` columns.
pub(crate) fn block_entry(
    structure: &Option<(Vec<usize>, Vec<usize>)>,
    nwrt: usize,
    e: usize,
) -> (usize, usize) {
    match structure {
        None => (e / nwrt, e % nwrt),
        Some((r, c)) => (r[e], c[e]),
    }
}

/// Compute component `c`'s partials at the current point (inputs are gathered here).
pub(crate) fn linearize_comp(model: &mut Model, c: usize) -> Result<(), String> {
    model.gather(c);
    let comp = &mut model.comps[c];
    let r = comp.u_range.clone();
    let inputs = Vals::new(&comp.in_layout, &comp.in_buf);
    let mut partials = Partials::new(&comp.blocks, &mut comp.partial_vals);
    let res = match &mut comp.kind {
        CompKind::Ivc => Ok(()),
        CompKind::Explicit(e) => catch(|| e.compute_partials(&inputs, &mut partials)),
        CompKind::Implicit(im) => {
            let outs = Vals::new(&comp.out_layout, &model.u[r.clone()]);
            catch(|| im.linearize(&inputs, &outs, &mut partials))
        }
    };
    res.map_err(|m| format!("component '{}' partials: {m}", comp.path))?;
    if comp
        .partials
        .iter()
        .any(|d| !matches!(d.method, PartialMethod::Exact))
    {
        fd_partials(model, c)?;
    }
    let comp = &model.comps[c];
    if let Some(k) = comp.partial_vals.iter().position(|v| !v.is_finite()) {
        let b = comp
            .blocks
            .iter()
            .find(|b| k >= b.offset && k < b.offset + b.len)
            .expect("in a block");
        return Err(format!(
            "component '{}': partial d {}/d {} is not finite",
            comp.path, b.of, b.wrt
        ));
    }
    Ok(())
}

/// Finite-difference the blocks declared with an FD method.
fn fd_partials(model: &mut Model, c: usize) -> Result<(), String> {
    let implicit = matches!(model.comps[c].kind, CompKind::Implicit(_));
    let nout = model.comps[c].u_range.len();
    let mut base = vec![0.0; nout];
    eval(model, c, &mut base)?;
    let mut pert = vec![0.0; nout];
    let fd_blocks: Vec<usize> = (0..model.comps[c].partials.len())
        .filter(|&k| !matches!(model.comps[c].partials[k].method, PartialMethod::Exact))
        .collect();
    // Distinct wrt variables.
    let mut wrts: Vec<String> = fd_blocks
        .iter()
        .map(|&k| model.comps[c].partials[k].wrt.clone())
        .collect();
    wrts.dedup();
    wrts.sort();
    wrts.dedup();
    for wrt in wrts {
        let comp = &model.comps[c];
        let (is_input, range) = match comp.in_layout.index_of(&wrt) {
            Some(k) => (true, comp.in_layout.range(k)),
            None => (
                false,
                comp.out_layout
                    .range(comp.out_layout.index_of(&wrt).expect("validated")),
            ),
        };
        let nwrt = range.len();
        let blocks: Vec<usize> = fd_blocks
            .iter()
            .copied()
            .filter(|&k| comp.partials[k].wrt == wrt)
            .collect();
        let (step, central) = match comp.partials[blocks[0]].method {
            PartialMethod::Fd { step } => (step, false),
            PartialMethod::CentralFd { step } => (step, true),
            PartialMethod::Exact => unreachable!("filtered"),
        };
        for j in 0..nwrt {
            let x0 = read(model, c, is_input, range.start + j);
            let h = step * x0.abs().max(1.0);
            write(model, c, is_input, range.start + j, x0 + h);
            eval(model, c, &mut pert)?;
            let mut back = None;
            if central {
                let mut m = vec![0.0; nout];
                write(model, c, is_input, range.start + j, x0 - h);
                eval(model, c, &mut m)?;
                back = Some(m);
            }
            write(model, c, is_input, range.start + j, x0);
            let comp = &mut model.comps[c];
            for &k in &blocks {
                let d = &comp.partials[k];
                let ofr = comp
                    .out_layout
                    .range(comp.out_layout.index_of(&d.of).expect("validated"));
                let b = &comp.blocks[k];
                for e in 0..b.len {
                    let (row, col) = block_entry(&d.structure, nwrt, e);
                    if col == j {
                        let i = ofr.start + row;
                        let v = match &back {
                            Some(m) => (pert[i] - m[i]) / (2.0 * h),
                            None => (pert[i] - base[i]) / h,
                        };
                        comp.partial_vals[b.offset + e] = v;
                    }
                }
            }
        }
    }
    let _ = implicit;
    Ok(())
}

/// Explicit: f(inputs) into `out`; implicit: residuals into `out`. Inputs are taken from
/// `in_buf` as they stand (not re-gathered), so perturbations there are seen.
pub(crate) fn eval(model: &mut Model, c: usize, out: &mut [f64]) -> Result<(), String> {
    let comp = &mut model.comps[c];
    let r = comp.u_range.clone();
    let inputs = Vals::new(&comp.in_layout, &comp.in_buf);
    let res = match &mut comp.kind {
        CompKind::Ivc => Ok(()),
        CompKind::Explicit(e) => {
            out.copy_from_slice(&model.u[r]);
            let mut o = ValsMut::new(&comp.out_layout, out);
            catch(|| e.compute(&inputs, &mut o))
        }
        CompKind::Implicit(im) => {
            let outs = Vals::new(&comp.out_layout, &model.u[r]);
            let mut o = ValsMut::new(&comp.out_layout, out);
            catch(|| im.apply_nonlinear(&inputs, &outs, &mut o))
        }
    };
    res.map_err(|m| format!("component '{}' (finite differences): {m}", comp.path))
}

fn read(model: &Model, c: usize, is_input: bool, k: usize) -> f64 {
    let comp = &model.comps[c];
    if is_input {
        comp.in_buf[k]
    } else {
        model.u[comp.u_range.start + k]
    }
}

fn write(model: &mut Model, c: usize, is_input: bool, k: usize, v: f64) {
    let start = model.comps[c].u_range.start;
    if is_input {
        model.comps[c].in_buf[k] = v;
    } else {
        model.u[start + k] = v;
    }
}
