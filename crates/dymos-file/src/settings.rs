//! `[solver]`, `[refine]` and `[simulate]` as run settings: what the file asks for, each
//! setting `None` when the file leaves it to the caller (the command line's flags, or the
//! library's defaults).

use crate::error::FileError;
use crate::flex::OptValue;
use crate::locate::KeyPath;
use crate::parse::Parsed;
use crate::path;
use crate::schema::{DerivSpec, HessianSpec, SimMethodSpec};
use dymos::RunSettings;
use dymos::refine::{RefineMethod, RefineOptions};
use dymos::run::Recovery;
use dymos::{SimMethod, SimulateOptions};
use dymos_model::{AutoScale, DerivMode};
use dymos_nlp::{HessianMode, OptionValue};

/// The run settings a problem file gives. `None` (or empty) is "not given": the caller's
/// value stays.
#[derive(Debug, Clone, Default)]
pub struct FileSettings {
    /// `solver.backend`.
    pub backend: Option<String>,
    /// `solver.tol`.
    pub tol: Option<f64>,
    /// `solver.max_iter`.
    pub max_iter: Option<usize>,
    /// `solver.hessian`.
    pub hessian: Option<HessianMode>,
    /// `solver.derivatives`.
    pub derivatives: Option<DerivMode>,
    /// `solver.print_level`.
    pub print_level: Option<i32>,
    /// `solver.max_wall_time` (seconds).
    pub max_wall_time: Option<f64>,
    /// `solver.recovery`.
    pub recovery: Option<Recovery>,
    /// `solver.auto_scale`.
    pub auto_scale: Option<AutoScale>,
    /// `[solver.options]`: backend options by the backend's own names.
    pub options: Vec<(String, OptionValue)>,
    /// `[refine]` (present and not `enabled = false`).
    pub refine: Option<RefineOptions>,
    /// `[simulate]` (present and not `enabled = false`).
    pub simulate: Option<SimulateOptions>,
}

impl FileSettings {
    /// `base` with every setting the file gives put in (backend options added after the
    /// base's, so the file's win).
    pub fn apply(&self, mut base: RunSettings) -> RunSettings {
        if let Some(b) = &self.backend {
            base.solver = b.clone();
        }
        if let Some(v) = self.tol {
            base.nlp.tol = v;
        }
        if let Some(v) = self.max_iter {
            base.nlp.max_iter = v;
        }
        if let Some(v) = self.hessian {
            base.nlp.hessian = v;
        }
        if let Some(v) = self.print_level {
            base.nlp.print_level = v;
        }
        if let Some(v) = self.max_wall_time {
            base.nlp.max_wall_time_s = Some(v);
        }
        if let Some(v) = &self.recovery {
            base.recovery = v.clone();
        }
        if let Some(v) = self.auto_scale {
            base.auto_scale = v;
        }
        base.nlp.options.extend(self.options.iter().cloned());
        if self.refine.is_some() {
            base.refine = self.refine.clone();
        }
        if self.simulate.is_some() {
            base.simulate = self.simulate;
        }
        base
    }
}

/// The settings of the parsed file.
pub(crate) fn settings(p: &Parsed) -> Result<FileSettings, FileError> {
    let s = &p.spec.solver;
    let bad = |path: KeyPath, message: String| FileError::Invalid {
        at: p.at(&path),
        key: p.key(&path),
        message,
    };
    let positive = |v: Option<f64>, key: &str, table: &str| match v {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(bad(
            path![table, key],
            format!("is {x}; give a positive number"),
        )),
        _ => Ok(v),
    };
    let mut out = FileSettings {
        backend: s.backend.clone(),
        tol: positive(s.tol, "tol", "solver")?,
        max_iter: s.max_iter,
        hessian: s.hessian.map(|h| match h {
            HessianSpec::Exact => HessianMode::Exact,
            HessianSpec::Lbfgs => HessianMode::LimitedMemory,
        }),
        derivatives: s.derivatives.map(|d| match d {
            DerivSpec::Auto => DerivMode::Auto,
            DerivSpec::Fwd => DerivMode::Fwd,
            DerivSpec::Rev => DerivMode::Rev,
            DerivSpec::FwdUncolored => DerivMode::FwdUncolored,
            DerivSpec::RevUncolored => DerivMode::RevUncolored,
            DerivSpec::Bidirectional => DerivMode::Bidirectional,
        }),
        print_level: s.print_level,
        max_wall_time: positive(s.max_wall_time, "max_wall_time", "solver")?,
        options: s
            .options
            .iter()
            .map(|(k, v)| {
                let v = match v {
                    OptValue::Int(i) => OptionValue::Int(*i),
                    OptValue::Num(x) => OptionValue::Num(*x),
                    OptValue::Str(t) => OptionValue::Str(t.clone()),
                };
                (k.clone(), v)
            })
            .collect(),
        ..FileSettings::default()
    };
    if let Some(b) = &s.backend
        && let Err(e) = dymos_nlp::solver_by_name(b)
    {
        return Err(bad(path!["solver", "backend"], e.to_string()));
    }
    if let Some(r) = &s.recovery {
        out.recovery = Some(
            r.parse::<Recovery>()
                .map_err(|e| bad(path!["solver", "recovery"], e))?,
        );
    }
    if let Some(a) = &s.auto_scale {
        out.auto_scale = Some(
            a.parse::<AutoScale>()
                .map_err(|e| bad(path!["solver", "auto_scale"], e.to_string()))?,
        );
    }
    if let Some(r) = p.spec.refine.as_ref().filter(|r| r.enabled != Some(false)) {
        let mut o = RefineOptions::default();
        if let Some(v) = positive(r.tol, "tol", "refine")? {
            o.tol = v;
        }
        if let Some(m) = &r.method {
            o.method = m
                .parse::<RefineMethod>()
                .map_err(|e| bad(path!["refine", "method"], e))?;
        }
        o.max_passes = r.max_passes.unwrap_or(o.max_passes);
        o.min_order = r.min_order.unwrap_or(o.min_order);
        o.max_order = r.max_order.unwrap_or(o.max_order);
        o.max_segments = r.max_segments.unwrap_or(o.max_segments);
        out.refine = Some(o);
    }
    if let Some(m) = p
        .spec
        .simulate
        .as_ref()
        .filter(|m| m.enabled != Some(false))
    {
        let mut o = SimulateOptions::default();
        if let Some(v) = positive(m.rtol, "rtol", "simulate")? {
            o.rtol = v;
        }
        if let Some(v) = positive(m.atol, "atol", "simulate")? {
            o.atol = v;
        }
        if let Some(k) = m.method {
            o.method = match k {
                SimMethodSpec::Dopri5 => SimMethod::Dopri5,
                SimMethodSpec::Bdf => SimMethod::Bdf,
            };
        }
        out.simulate = Some(o);
    }
    Ok(out)
}
