//! Nonlinear block Gauss-Seidel with Aitken acceleration.

use super::NlbgsOptions;
use super::run::{norm, run_children};
use crate::model::Model;

pub(crate) fn solve(model: &mut Model, g: usize, o: &NlbgsOptions) -> Result<(), String> {
    let range = model.groups[g].u_range.clone();
    let mut delta_prev: Option<Vec<f64>> = None;
    let mut theta = 1.0;
    let mut norm0 = None;
    let mut last = f64::INFINITY;
    for it in 0..o.max_iter {
        let prev = model.u[range.clone()].to_vec();
        run_children(model, g)?;
        let mut delta: Vec<f64> = model.u[range.clone()]
            .iter()
            .zip(&prev)
            .map(|(a, b)| a - b)
            .collect();
        if o.aitken
            && let Some(dp) = &delta_prev
        {
            let diff: Vec<f64> = delta.iter().zip(dp).map(|(a, b)| a - b).collect();
            let dd: f64 = diff.iter().map(|x| x * x).sum();
            if dd > 0.0 {
                let dot: f64 = diff.iter().zip(&delta).map(|(a, b)| a * b).sum();
                theta = (theta * (1.0 - dot / dd)).clamp(0.1, 2.0);
            }
            for (k, d) in delta.iter_mut().enumerate() {
                *d *= theta;
                model.u[range.start + k] = prev[k] + *d;
            }
        }
        let n = norm(&delta);
        last = n;
        let n0 = *norm0.get_or_insert(n.max(f64::MIN_POSITIVE));
        if o.iprint {
            eprintln!("NLBGS '{}' iter {it}: |du| = {n:.3e}", model.groups[g].path);
        }
        if !n.is_finite() {
            return Err(format!(
                "NLBGS in group '{}' diverged (non-finite outputs)",
                model.groups[g].path
            ));
        }
        if n < o.atol || (it > 0 && n / n0 < o.rtol) {
            return Ok(());
        }
        delta_prev = Some(delta);
    }
    if o.err_on_non_converge {
        Err(format!(
            "NLBGS in group '{}' did not converge in {} iterations (last change {last:.3e}); raise max_iter or use Newton",
            model.groups[g].path, o.max_iter
        ))
    } else {
        Ok(())
    }
}
