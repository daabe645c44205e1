//! Running a group: its children in order, or under its nonlinear solver.

use super::NonlinearSolver;
use crate::model::{ChildRef, Model};

/// Converge group `g` (recursively).
pub(crate) fn run_group(model: &mut Model, g: usize) -> Result<(), String> {
    match model.groups[g].solver.clone() {
        None => run_children(model, g),
        Some(NonlinearSolver::Newton(o)) => super::newton::solve(model, g, &o),
        Some(NonlinearSolver::Nlbgs(o)) => super::nlbgs::solve(model, g, &o),
    }
}

/// Run each child of `g` once, in execution order.
pub(crate) fn run_children(model: &mut Model, g: usize) -> Result<(), String> {
    for k in 0..model.groups[g].children.len() {
        match model.groups[g].children[k] {
            ChildRef::Comp(c) => model.run_comp(c)?,
            ChildRef::Group(s) => run_group(model, s)?,
        }
    }
    Ok(())
}

/// The residuals of all components of group `g`, over its `u` range; `Err` if any fails.
pub(crate) fn group_residual(model: &mut Model, g: usize, res: &mut [f64]) -> Result<(), String> {
    let comps = model.groups[g].comps.clone();
    let u0 = model.groups[g].u_range.start;
    for c in comps {
        let r = model.comps[c].u_range.clone();
        model.residual_comp(c, &mut res[r.start - u0..r.end - u0])?;
    }
    Ok(())
}

pub(crate) fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}
