//! The option dicts of one call each (`set_time_options`, `add_state`, `add_control`, ...)
//! as the phase API's builders: one [`Opts::apply`] line per Dymos keyword.

use crate::opts::Opts;
use dymos::{
    Bound as Limit, ControlOptions, ObjectiveOptions, ParameterOptions, PolynomialControlOptions,
    StateOptions, TimeOptions,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The names as the builders take them.
pub(crate) fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// `ref0`/`ref` as the `(ref0, ref)` pair of a `refs` builder (defaults 0 and 1).
fn refs(o: &mut Opts) -> PyResult<Option<(f64, f64)>> {
    let (ref0, ref_) = (o.f64("ref0")?, o.f64("ref")?);
    Ok((ref0.is_some() || ref_.is_some()).then(|| (ref0.unwrap_or(0.0), ref_.unwrap_or(1.0))))
}

/// `scaler`/`adder` as one pair (defaults 1 and 0), for the builders that take both.
fn scaler_adder(o: &mut Opts) -> PyResult<Option<(f64, f64)>> {
    let (scaler, adder) = (o.f64("scaler")?, o.f64("adder")?);
    Ok(
        (scaler.is_some() || adder.is_some())
            .then(|| (scaler.unwrap_or(1.0), adder.unwrap_or(0.0))),
    )
}

/// `lower`/`upper` (each a number or one per element) as one pair, or per element.
type Bounds = (Option<(f64, f64)>, Option<(Vec<f64>, Vec<f64>)>);

fn bounds(o: &mut Opts) -> PyResult<Bounds> {
    let lo = o.num_or_list("lower")?;
    let hi = o.num_or_list("upper")?;
    Ok(match (lo, hi) {
        (None, None) => (None, None),
        (Some(l), Some(h)) if l.len() == 1 && h.len() == 1 => (Some((l[0], h[0])), None),
        (Some(l), None) if l.len() == 1 => (Some((l[0], f64::INFINITY)), None),
        (None, Some(h)) if h.len() == 1 => (Some((f64::NEG_INFINITY, h[0])), None),
        (l, h) => {
            let n = l.as_ref().or(h.as_ref()).map_or(0, Vec::len);
            let fill = |v: Option<Vec<f64>>, inf: f64| match v {
                Some(v) if v.len() == 1 => vec![v[0]; n],
                Some(v) => v,
                None => vec![inf; n],
            };
            (
                None,
                Some((fill(l, f64::NEG_INFINITY), fill(h, f64::INFINITY))),
            )
        }
    })
}

/// `set_time_options`.
pub fn time_options(o: &mut Opts) -> PyResult<TimeOptions> {
    let mut t = TimeOptions::new();
    t = o.apply(t, "fix_initial", TimeOptions::fix_initial)?;
    t = o.apply(t, "fix_duration", TimeOptions::fix_duration)?;
    t = o.apply(t, "initial_val", TimeOptions::initial)?;
    t = o.apply(t, "duration_val", TimeOptions::duration)?;
    t = o.apply(t, "initial_bounds", |t, (lo, hi)| t.initial_bounds(lo, hi))?;
    t = o.apply(t, "duration_bounds", |t, (lo, hi)| {
        t.duration_bounds(lo, hi)
    })?;
    t = o.apply(t, "initial_ref", TimeOptions::initial_ref)?;
    t = o.apply(t, "initial_ref0", TimeOptions::initial_ref0)?;
    t = o.apply(t, "duration_ref", TimeOptions::duration_ref)?;
    t = o.apply(t, "duration_ref0", TimeOptions::duration_ref0)?;
    t = o.apply(t, "units", |t, u: String| t.units(&u))?;
    if let Some(targets) = o.take::<Vec<String>>("targets")? {
        match targets.as_slice() {
            [] => {}
            [one] => t = t.target(one),
            _ => {
                return Err(PyValueError::new_err(
                    "set_time_options: time feeds one ODE input in dymos_rs; give one target",
                ));
            }
        }
    }
    o.apply(t, "input_initial", TimeOptions::input_initial)
}

/// `add_state`.
pub fn state_options(o: &mut Opts) -> PyResult<StateOptions> {
    let rate = o.string("rate_source")?.unwrap_or_default();
    let mut s = StateOptions::new(&rate);
    s = o.apply(s, "units", |s, u: String| s.units(&u))?;
    s = o.apply(s, "shape", |s, v: Vec<usize>| s.shape(&v))?;
    s = o.apply(s, "targets", |s, t: Vec<String>| s.targets(&strs(&t)))?;
    for (key, one, each) in [
        (
            "fix_initial",
            StateOptions::fix_initial as fn(StateOptions, bool) -> StateOptions,
            StateOptions::fix_initial_elements as fn(StateOptions, &[bool]) -> StateOptions,
        ),
        (
            "fix_final",
            StateOptions::fix_final,
            StateOptions::fix_final_elements,
        ),
    ] {
        match o.flag_or_list(key)? {
            Some(Ok(b)) => s = one(s, b),
            Some(Err(v)) => s = each(s, &v),
            None => {}
        }
    }
    match bounds(o)? {
        (Some((lo, hi)), _) => s = s.bounds(lo, hi),
        (_, Some((lo, hi))) => s = s.bounds_per_element(&lo, &hi),
        _ => {}
    }
    if let Some((r0, r)) = refs(o)? {
        s = s.refs(r0, r);
    }
    s = o.apply(s, "scaler", StateOptions::scaler)?;
    s = o.apply(s, "adder", StateOptions::adder)?;
    s = o.apply(s, "defect_ref", StateOptions::defect_ref)?;
    s = o.apply(s, "defect_scaler", StateOptions::defect_scaler)?;
    s = o.apply(s, "initial_bounds", |s, (lo, hi)| s.initial_bounds(lo, hi))?;
    s = o.apply(s, "final_bounds", |s, (lo, hi)| s.final_bounds(lo, hi))?;
    o.apply(s, "input_initial", StateOptions::input_initial)
}

/// `add_control`.
pub fn control_options(o: &mut Opts) -> PyResult<ControlOptions> {
    let mut c = ControlOptions::new();
    c = o.apply(c, "units", |c, u: String| c.units(&u))?;
    c = o.apply(c, "shape", |c, v: Vec<usize>| c.shape(&v))?;
    c = o.apply(c, "opt", ControlOptions::opt)?;
    c = o.apply(c, "fix_initial", ControlOptions::fix_initial)?;
    c = o.apply(c, "fix_final", ControlOptions::fix_final)?;
    match bounds(o)? {
        (Some((lo, hi)), _) => c = c.bounds(lo, hi),
        (_, Some((lo, hi))) => c = c.bounds_per_element(&lo, &hi),
        _ => {}
    }
    if let Some((r0, r)) = refs(o)? {
        c = c.refs(r0, r);
    }
    c = o.apply(c, "scaler", ControlOptions::scaler)?;
    c = o.apply(c, "adder", ControlOptions::adder)?;
    c = o.apply(c, "targets", |c, t: Vec<String>| c.targets(&strs(&t)))?;
    c = o.apply(c, "rate_targets", |c, t: Vec<String>| {
        c.rate_targets(&strs(&t))
    })?;
    let value = o.bool("continuity")?.unwrap_or(c.continuity);
    let rate = o.bool("rate_continuity")?.unwrap_or(c.rate_continuity);
    c = c.continuity(value, rate);
    c = o.apply(c, "rate2_continuity", ControlOptions::rate2_continuity)?;
    c = o.apply(c, "continuity_scaler", ControlOptions::continuity_scaler)?;
    c = o.apply(
        c,
        "rate_continuity_scaler",
        ControlOptions::rate_continuity_scaler,
    )?;
    o.apply(
        c,
        "rate2_continuity_scaler",
        ControlOptions::rate2_continuity_scaler,
    )
}

/// `add_polynomial_control` (or `add_control(control_type='polynomial')`).
pub fn polynomial_options(o: &mut Opts) -> PyResult<PolynomialControlOptions> {
    let order = o.usize("order")?.unwrap_or(1);
    let mut c = PolynomialControlOptions::new(order);
    c = o.apply(c, "units", |c, u: String| c.units(&u))?;
    c = o.apply(c, "shape", |c, v: Vec<usize>| c.shape(&v))?;
    c = o.apply(c, "opt", PolynomialControlOptions::opt)?;
    c = o.apply(c, "fix_initial", PolynomialControlOptions::fix_initial)?;
    c = o.apply(c, "fix_final", PolynomialControlOptions::fix_final)?;
    match bounds(o)? {
        (Some((lo, hi)), _) => c = c.bounds(lo, hi),
        (_, Some(_)) => {
            return Err(PyValueError::new_err(format!(
                "{}: per-element bounds are not supported on polynomial controls",
                o.what
            )));
        }
        _ => {}
    }
    if let Some((r0, r)) = refs(o)? {
        c = c.refs(r0, r);
    }
    c = o.apply(c, "targets", |c, t: Vec<String>| c.targets(&strs(&t)))?;
    c = o.apply(c, "rate_targets", |c, t: Vec<String>| {
        c.rate_targets(&strs(&t))
    })?;
    o.apply(c, "rate2_targets", |c, t: Vec<String>| {
        c.rate2_targets(&strs(&t))
    })
}

/// `add_parameter` (phase or trajectory).
pub fn parameter_options(o: &mut Opts) -> PyResult<ParameterOptions> {
    let val = o.take::<Vec<f64>>("val")?.unwrap_or_else(|| vec![0.0]);
    let mut p = ParameterOptions::new(&val);
    p = o.apply(p, "units", |p, u: String| p.units(&u))?;
    p = o.apply(p, "opt", ParameterOptions::opt)?;
    let (lo, hi) = (o.f64("lower")?, o.f64("upper")?);
    if lo.is_some() || hi.is_some() {
        p = p.bounds(lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY));
    }
    if let Some((r0, r)) = refs(o)? {
        p = p.refs(r0, r);
    }
    if let Some((s, a)) = scaler_adder(o)? {
        p = p.scaler(s, a);
    }
    p = o.apply(p, "targets", |p, t: Vec<String>| p.targets(&strs(&t)))?;
    p = o.apply(p, "static_target", ParameterOptions::static_target)?;
    o.apply(
        p,
        "include_timeseries",
        ParameterOptions::include_timeseries,
    )
}

/// A boundary or path constraint's bound and scaling.
pub fn bound(o: &mut Opts) -> PyResult<Limit> {
    let (lo, hi, eq) = (o.f64("lower")?, o.f64("upper")?, o.f64("equals")?);
    let mut b = match (eq, lo, hi) {
        (Some(v), _, _) => Limit::equals(v),
        (None, Some(l), Some(h)) => Limit::between(l, h),
        (None, Some(l), None) => Limit::lower(l),
        (None, None, Some(h)) => Limit::upper(h),
        (None, None, None) => {
            return Err(PyValueError::new_err(format!(
                "{}: give equals, lower or upper",
                o.what
            )));
        }
    };
    b = o.apply(b, "indices", |b, i: Vec<usize>| b.indices(&i))?;
    if let Some((r0, r)) = refs(o)? {
        b = b.refs(r0, r);
    }
    if let Some((s, a)) = scaler_adder(o)? {
        b = b.scaler(s, a);
    }
    if o.bool("linear")?.unwrap_or(false) {
        b = b.linear();
    }
    Ok(b)
}

/// `add_objective`'s index and scaling.
pub fn objective_options(o: &mut Opts) -> PyResult<ObjectiveOptions> {
    let mut obj = ObjectiveOptions::new();
    obj = o.apply(obj, "index", ObjectiveOptions::index)?;
    if let Some((r0, r)) = refs(o)? {
        obj = obj.refs(r0, r);
    }
    if let Some((s, a)) = scaler_adder(o)? {
        obj = obj.scaler(s, a);
    }
    Ok(obj)
}
