//! Newton's method on a group, with an Armijo line search that enforces output bounds.

use super::NewtonOptions;
use super::linear::SparseLu;
use super::run::{group_residual, norm, run_children};
use crate::derivatives::{Assembler, linearize_comp};
use crate::model::Model;

pub(crate) fn solve(model: &mut Model, g: usize, o: &NewtonOptions) -> Result<(), String> {
    let range = model.groups[g].u_range.clone();
    let comps = model.groups[g].comps.clone();
    let n = range.len();
    if o.initial_run {
        // Children may fail before they are converged; Newton starts from wherever they got.
        let _ = run_children(model, g);
    }
    let (mut asm, mut lu) = match model.newton_cache.remove(&g) {
        Some(c) => c,
        None => {
            let asm = Assembler::new(model, comps.clone(), range.clone());
            let p = &asm.pattern;
            let lu = SparseLu::new(n, p.col_ptr().to_vec(), p.row_idx().to_vec());
            (asm, lu)
        }
    };
    let result = iterate(model, g, o, &mut asm, &mut lu);
    model.newton_cache.insert(g, (asm, lu));
    if o.restore_on_failure {
        match (&result, model.newton_last_good.get(&g)) {
            (Ok(()), _) => {
                model.newton_last_good.insert(g, model.u[range].to_vec());
            }
            // Back to the last solution: the next solve starts there, not from where this
            // one stopped (at an output bound, on its way to another root).
            (Err(_), Some(good)) if good.len() == n => {
                model.u[range].copy_from_slice(good);
            }
            (Err(_), _) => {}
        }
    }
    result
}

fn iterate(
    model: &mut Model,
    g: usize,
    o: &NewtonOptions,
    asm: &mut Assembler,
    lu: &mut SparseLu,
) -> Result<(), String> {
    let range = model.groups[g].u_range.clone();
    let comps = model.groups[g].comps.clone();
    let n = range.len();
    let path = model.groups[g].path.clone();
    let mut r = vec![0.0; n];
    group_residual(model, g, &mut r)?;
    let mut fnorm = norm(&r);
    let norm0 = fnorm.max(f64::MIN_POSITIVE);
    let bounds: Vec<(f64, f64)> = bounds_of(model, &range);
    for it in 0..o.max_iter {
        if o.iprint {
            eprintln!("Newton '{path}' iter {it}: |R| = {fnorm:.3e}");
        }
        if fnorm < o.atol || fnorm / norm0 < o.rtol {
            return Ok(());
        }
        for c in comps.clone() {
            linearize_comp(model, c)?;
        }
        asm.assemble(model);
        lu.factor(&asm.values)
            .map_err(|e| format!("Newton in group '{path}': {e}"))?;
        let mut du: Vec<f64> = r.iter().map(|v| -v).collect();
        lu.solve(&mut du, 1)
            .map_err(|e| format!("Newton in group '{path}': {e}"))?;
        let u_old = model.u[range.clone()].to_vec();
        let mut alpha = 1.0;
        let mut accepted = false;
        for _ in 0..=o.max_backtracks {
            for k in 0..n {
                let (lo, hi) = bounds[k];
                model.u[range.start + k] = (u_old[k] + alpha * du[k]).clamp(lo, hi);
            }
            let new_norm = match group_residual(model, g, &mut r) {
                Ok(()) => norm(&r),
                Err(_) => f64::INFINITY,
            };
            if !o.line_search && new_norm.is_finite() {
                fnorm = new_norm;
                accepted = true;
                break;
            }
            if new_norm.is_finite() && new_norm <= (1.0 - 1e-4 * alpha) * fnorm {
                fnorm = new_norm;
                accepted = true;
                break;
            }
            alpha *= 0.5;
        }
        if !accepted && o.sweep_on_failed_line_search {
            // A fixed-point sweep from the last iterate, kept if it reduces the residual.
            model.u[range.clone()].copy_from_slice(&u_old);
            let swept = run_children(model, g).is_ok();
            let new_norm = match (swept, group_residual(model, g, &mut r)) {
                (true, Ok(())) => norm(&r),
                _ => f64::INFINITY,
            };
            if new_norm.is_finite() && new_norm < fnorm {
                if o.iprint {
                    eprintln!(
                        "Newton '{path}' iter {it}: line search failed; a sweep reduced |R| to {new_norm:.3e}"
                    );
                }
                fnorm = new_norm;
                continue;
            }
            // Back to the smallest step tried (`alpha` was halved once more after it).
            for k in 0..n {
                let (lo, hi) = bounds[k];
                model.u[range.start + k] = (u_old[k] + 2.0 * alpha * du[k]).clamp(lo, hi);
            }
        }
        if !accepted {
            // Take the smallest step anyway if it is finite, else stop.
            match group_residual(model, g, &mut r) {
                Ok(()) if norm(&r).is_finite() => fnorm = norm(&r),
                _ => {
                    model.u[range.clone()].copy_from_slice(&u_old);
                    group_residual(model, g, &mut r)?;
                    return Err(format!(
                        "Newton in group '{path}': line search failed at iteration {it} (|R| = {fnorm:.3e})"
                    ));
                }
            }
        }
    }
    if fnorm < o.atol || fnorm / norm0 < o.rtol || !o.err_on_non_converge {
        Ok(())
    } else {
        Err(format!(
            "Newton in group '{path}' did not converge in {} iterations (|R| = {fnorm:.3e}); raise max_iter, improve the initial guess, or check the partials",
            o.max_iter
        ))
    }
}

fn bounds_of(model: &Model, range: &std::ops::Range<usize>) -> Vec<(f64, f64)> {
    let mut b = vec![(f64::NEG_INFINITY, f64::INFINITY); range.len()];
    for o in &model.outputs {
        if o.start >= range.start && o.start < range.end && (o.lower.is_some() || o.upper.is_some())
        {
            for k in 0..o.size {
                b[o.start - range.start + k] = (
                    o.lower.unwrap_or(f64::NEG_INFINITY),
                    o.upper.unwrap_or(f64::INFINITY),
                );
            }
        }
    }
    b
}
