//! Resolving design variables and responses into `u` indices, scalings and bounds.

use super::options::{Constraint, DesignVar, Objective, Scaling};
use super::scaling::{AutoScale, ScaleSource};
use super::{input_source, unknown};
use crate::derivatives::{DerivMode, HessianPlan, TotalJac};
use crate::error::ModelError;
use crate::model::{CompKind, Model};

/// The NLP's view of the model, computed at setup.
pub(crate) struct Layout {
    pub x_u: Vec<usize>,
    pub x_scale: Vec<Scaling>,
    /// The scaling each NLP variable was given (before any automatic scaling).
    pub x_user: Vec<Scaling>,
    /// Unscaled bounds per NLP variable.
    pub x_raw: Vec<(f64, f64)>,
    /// Where each NLP variable's scaling in `x_scale` came from.
    pub x_source: Vec<ScaleSource>,
    pub x_lb: Vec<f64>,
    pub x_ub: Vec<f64>,
    /// (design variable name, flat index) per NLP variable.
    pub x_names: Vec<(String, usize)>,
    pub obj_u: usize,
    pub obj_scale: Scaling,
    pub g_u: Vec<usize>,
    pub g_scale: Vec<Scaling>,
    /// The scaling each NLP constraint was given (before any automatic scaling).
    pub g_user: Vec<Scaling>,
    /// Unscaled bounds per NLP constraint.
    pub g_raw: Vec<(f64, f64)>,
    /// Where each NLP constraint's scaling in `g_scale` came from.
    pub g_source: Vec<ScaleSource>,
    /// The automatic scaling applied last ([`AutoScale::Off`] until one is applied).
    pub auto_mode: AutoScale,
    pub g_lb: Vec<f64>,
    pub g_ub: Vec<f64>,
    /// (constraint name, flat index) per NLP constraint.
    pub g_names: Vec<(String, usize)>,
    pub tj: TotalJac,
    pub hess: Result<HessianPlan, String>,
    /// Constraint Jacobian: (position in the totals, row, col).
    pub jac_map: Vec<(usize, usize, usize)>,
    /// Objective gradient: (position in the totals, col).
    pub grad_map: Vec<(usize, usize)>,
    pub last_run: Memo,
    pub run_result: Result<(), String>,
    pub last_lin: Memo,
    pub lin_result: Result<(), String>,
    pub last_z: Memo,
    /// The Lagrangian's weights over `u` (a buffer of the Hessian callback).
    pub hess_c: Vec<f64>,
    /// Counters and times of derivative work.
    pub n_totals: usize,
    pub totals_time_s: f64,
    pub n_hess: usize,
    pub hess_time_s: f64,
    /// Seconds spent on the Hessian plan at set-up.
    pub hess_plan_time_s: f64,
}

impl Layout {
    pub fn new(
        model: &Model,
        dvs: &[(String, DesignVar)],
        objective: &Option<(String, Objective)>,
        cons: &[(String, Constraint)],
        mode: DerivMode,
    ) -> Result<Self, ModelError> {
        if dvs.is_empty() {
            return Err(ModelError::BadProblem(
                "no design variables; add one with Problem::add_design_var".into(),
            ));
        }
        let (obj_name, obj) = objective.as_ref().ok_or_else(|| {
            ModelError::BadProblem("no objective; set one with Problem::add_objective".into())
        })?;
        let (mut x_u, mut x_scale, mut x_lb, mut x_ub, mut x_names) =
            (vec![], vec![], vec![], vec![], vec![]);
        let mut x_raw = vec![];
        // Which outputs are design variables already (a set, not a scan of `x_u`: the
        // check is linear in the number of design variables).
        let mut taken = std::collections::HashSet::new();
        for (name, dv) in dvs {
            let o = match model.out_names.get(name.as_str()) {
                Some(&o) => o,
                None => input_source(model, name)?,
            };
            let out = &model.outputs[o];
            if !matches!(model.comps[out.comp].kind, CompKind::Ivc) {
                return Err(ModelError::BadProblem(format!(
                    "design variable '{name}' is computed by component '{}'; use an independent output or an unconnected (promoted) input",
                    model.comps[out.comp].path
                )));
            }
            let idx: Vec<usize> = dv
                .indices
                .clone()
                .unwrap_or_else(|| (0..out.size).collect());
            check_dv_bounds(name, dv, idx.len())?;
            for (pos, &k) in idx.iter().enumerate() {
                if k >= out.size {
                    return Err(ModelError::BadProblem(format!(
                        "design variable '{name}' index {k} is out of range (size {})",
                        out.size
                    )));
                }
                let u = out.start + k;
                if !taken.insert(u) {
                    return Err(ModelError::BadProblem(format!(
                        "design variable '{name}' entry {k} is already a design variable (added twice?)"
                    )));
                }
                let (lo, hi) = dv.bounds_of(pos);
                x_raw.push((lo, hi));
                let (lo, hi) = dv.scaling.bounds(lo, hi);
                x_u.push(u);
                x_scale.push(dv.scaling);
                x_lb.push(lo);
                x_ub.push(hi);
                x_names.push((name.clone(), k));
            }
        }
        let (obj_out, obj_map) = response(model, obj_name)?;
        if obj.index >= obj_map.len() {
            return Err(ModelError::BadProblem(format!(
                "objective '{obj_name}' index {} is out of range (size {})",
                obj.index,
                obj_map.len()
            )));
        }
        let obj_u = model.outputs[obj_out].start + obj_map[obj.index];
        let (mut g_u, mut g_scale, mut g_lb, mut g_ub, mut g_names) =
            (vec![], vec![], vec![], vec![], vec![]);
        let mut g_raw = vec![];
        let mut g_linear = vec![];
        for (name, c) in cons {
            if c.lower > c.upper {
                return Err(ModelError::BadProblem(format!(
                    "constraint '{name}' has lower {} > upper {}; swap them",
                    c.lower, c.upper
                )));
            }
            if c.lower == f64::NEG_INFINITY && c.upper == f64::INFINITY {
                return Err(ModelError::BadProblem(format!(
                    "constraint '{name}' has no bounds; give lower, upper or equals"
                )));
            }
            let (o, map) = response(model, name)?;
            let idx: Vec<usize> = c
                .indices
                .clone()
                .unwrap_or_else(|| (0..map.len()).collect());
            for &k in &idx {
                if k >= map.len() {
                    return Err(ModelError::BadProblem(format!(
                        "constraint '{name}' index {k} is out of range (size {})",
                        map.len()
                    )));
                }
                let (lo, hi) = c.scaling.bounds(c.lower, c.upper);
                g_raw.push((c.lower, c.upper));
                g_linear.push(c.linear);
                g_u.push(model.outputs[o].start + map[k]);
                g_scale.push(c.scaling);
                g_lb.push(lo);
                g_ub.push(hi);
                g_names.push((name.clone(), k));
            }
        }
        let mut of_u = vec![obj_u];
        of_u.extend(&g_u);
        let mut declared_linear = vec![false];
        declared_linear.extend(&g_linear);
        let tj = TotalJac::new(model, x_u.clone(), of_u, &declared_linear, mode);
        let mut jac_map = Vec::with_capacity(tj.pattern.nnz());
        let mut grad_map = Vec::new();
        for (pos, (r, c)) in tj.pattern.entries().enumerate() {
            if r == 0 {
                grad_map.push((pos, c));
            } else {
                jac_map.push((pos, r - 1, c));
            }
        }
        let t_hess = std::time::Instant::now();
        let hess = HessianPlan::new(model, &tj);
        let hess_plan_time_s = t_hess.elapsed().as_secs_f64();
        let x_source = x_scale.iter().map(ScaleSource::given).collect();
        let g_source = g_scale.iter().map(ScaleSource::given).collect();
        Ok(Layout {
            x_u,
            x_user: x_scale.clone(),
            x_raw,
            x_source,
            x_scale,
            x_lb,
            x_ub,
            x_names,
            obj_u,
            obj_scale: obj.scaling,
            g_u,
            g_user: g_scale.clone(),
            g_raw,
            g_source,
            auto_mode: AutoScale::Off,
            g_scale,
            g_lb,
            g_ub,
            g_names,
            tj,
            hess,
            jac_map,
            grad_map,
            last_run: Memo::default(),
            run_result: Ok(()),
            last_lin: Memo::default(),
            lin_result: Ok(()),
            last_z: Memo::default(),
            hess_c: Vec::new(),
            n_totals: 0,
            totals_time_s: 0.0,
            n_hess: 0,
            hess_time_s: 0.0,
            hess_plan_time_s,
        })
    }

    pub fn n_x(&self) -> usize {
        self.x_u.len()
    }

    pub fn n_g(&self) -> usize {
        self.g_u.len()
    }

    /// Forget cached evaluations (the model's values changed outside the NLP).
    pub fn invalidate(&mut self) {
        self.last_run.clear();
        self.last_lin.clear();
        self.last_z.clear();
    }
}

/// The point an evaluation was last done at, in one buffer kept between iterations (an
/// evaluation at a new point copies it there instead of allocating).
#[derive(Debug, Default)]
pub(crate) struct Memo {
    x: Vec<f64>,
    valid: bool,
}

impl Memo {
    /// Whether the evaluation was done at exactly `x`.
    pub fn is_at(&self, x: &[f64]) -> bool {
        self.valid && self.x == x
    }

    /// Whether any evaluation is remembered.
    pub fn is_set(&self) -> bool {
        self.valid
    }

    /// Remember `x`.
    pub fn set(&mut self, x: &[f64]) {
        self.x.clear();
        self.x.extend_from_slice(x);
        self.valid = true;
    }

    /// Forget the point.
    pub fn clear(&mut self) {
        self.valid = false;
    }
}

/// A design variable's bounds: not NaN, lower <= upper, and as many per-index bounds as
/// optimized entries (`n`).
fn check_dv_bounds(name: &str, dv: &DesignVar, n: usize) -> Result<(), ModelError> {
    let bad = |what: String| {
        Err(ModelError::BadProblem(format!(
            "design variable '{name}' {what}"
        )))
    };
    let pairs: Vec<(f64, f64)> = match &dv.bounds_per_index {
        Some(b) if b.len() != n => {
            return bad(format!(
                "has {} per-index bounds for {n} optimized entries; give one (lower, upper) per entry",
                b.len()
            ));
        }
        Some(b) => b.clone(),
        None => vec![(dv.lower, dv.upper)],
    };
    let sc = dv.scaling;
    if sc.scaler == 0.0 || !sc.scaler.is_finite() || !sc.adder.is_finite() {
        return bad(format!(
            "has scaler {} and adder {} (ref equal to ref0, or a zero or non-finite scaling); give ref != ref0 or a finite non-zero scaler",
            sc.scaler, sc.adder
        ));
    }
    for (k, &(lo, hi)) in pairs.iter().enumerate() {
        let at = if dv.bounds_per_index.is_some() {
            format!(" at optimized entry {k}")
        } else {
            String::new()
        };
        if lo.is_nan() || hi.is_nan() {
            return bad(format!("has a NaN bound{at}; give a number or an infinity"));
        }
        if lo > hi {
            return bad(format!("has lower {lo} > upper {hi}{at}; swap them"));
        }
    }
    Ok(())
}

/// A response's source output and the map from its flat entries to the output's entries.
fn response(model: &Model, name: &str) -> Result<(usize, Vec<usize>), ModelError> {
    if let Some(&o) = model.out_names.get(name) {
        return Ok((o, (0..model.outputs[o].size).collect()));
    }
    let ids = model
        .in_names
        .get(name)
        .ok_or_else(|| unknown(model, name))?;
    let inv = &model.inputs[ids[0]];
    let map = (0..inv.size)
        .map(|k| inv.src_indices.as_ref().map_or(k, |ix| ix[k]))
        .collect();
    Ok((inv.src, map))
}
