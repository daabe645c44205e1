//! The trajectory the Python layer recorded (`Trajectory._spec()`: plain dicts, lists and
//! tuples of Dymos' option names), posed through the phase API with the builder methods.
//!
//! The Python layer has already refused unknown keywords; here every key of an option dict
//! is consumed, and one left over is an error naming it (a mismatch between the two layers
//! is never ignored).

use crate::opts::Opts;
use crate::pyode::{self, Abort, PyOdeSpec, Var};
use dymos::OdeSystem;
use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound as Limit, ControlOptions, ExprOde, Loc, ObjectiveOptions, ParameterOptions, Phase,
    PolynomialControlOptions, StateOptions, TimeOptions, Trajectory,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};
use std::sync::Arc;

fn refs(ref0: Option<f64>, ref_: Option<f64>) -> Option<(f64, f64)> {
    (ref0.is_some() || ref_.is_some()).then(|| (ref0.unwrap_or(0.0), ref_.unwrap_or(1.0)))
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

fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

fn time_options(o: &mut Opts) -> PyResult<TimeOptions> {
    let mut t = TimeOptions::new();
    if let Some(b) = o.bool("fix_initial")? {
        t = t.fix_initial(b);
    }
    if let Some(b) = o.bool("fix_duration")? {
        t = t.fix_duration(b);
    }
    if let Some(v) = o.f64("initial_val")? {
        t = t.initial(v);
    }
    if let Some(v) = o.f64("duration_val")? {
        t = t.duration(v);
    }
    if let Some((lo, hi)) = o.pair("initial_bounds")? {
        t = t.initial_bounds(lo, hi);
    }
    if let Some((lo, hi)) = o.pair("duration_bounds")? {
        t = t.duration_bounds(lo, hi);
    }
    if let Some(v) = o.f64("initial_ref")? {
        t = t.initial_ref(v);
    }
    if let Some(v) = o.f64("initial_ref0")? {
        t = t.initial_ref0(v);
    }
    if let Some(v) = o.f64("duration_ref")? {
        t = t.duration_ref(v);
    }
    if let Some(v) = o.f64("duration_ref0")? {
        t = t.duration_ref0(v);
    }
    if let Some(u) = o.string("units")? {
        t = t.units(&u);
    }
    if let Some(targets) = o.strings("targets")? {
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
    if let Some(b) = o.bool("input_initial")? {
        t = t.input_initial(b);
    }
    Ok(t)
}

fn state_options(o: &mut Opts) -> PyResult<StateOptions> {
    let rate = o.string("rate_source")?.unwrap_or_default();
    let mut s = StateOptions::new(&rate);
    if let Some(u) = o.string("units")? {
        s = s.units(&u);
    }
    if let Some(shape) = o.usizes("shape")? {
        s = s.shape(&shape);
    }
    if let Some(t) = o.strings("targets")? {
        s = s.targets(&strs(&t));
    }
    match o.flag_or_list("fix_initial")? {
        Some(Ok(b)) => s = s.fix_initial(b),
        Some(Err(v)) => s = s.fix_initial_elements(&v),
        None => {}
    }
    match o.flag_or_list("fix_final")? {
        Some(Ok(b)) => s = s.fix_final(b),
        Some(Err(v)) => s = s.fix_final_elements(&v),
        None => {}
    }
    match bounds(o)? {
        (Some((lo, hi)), _) => s = s.bounds(lo, hi),
        (_, Some((lo, hi))) => s = s.bounds_per_element(&lo, &hi),
        _ => {}
    }
    if let Some((r0, r)) = refs(o.f64("ref0")?, o.f64("ref")?) {
        s = s.refs(r0, r);
    }
    if let Some(v) = o.f64("scaler")? {
        s = s.scaler(v);
    }
    if let Some(v) = o.f64("adder")? {
        s = s.adder(v);
    }
    if let Some(v) = o.f64("defect_ref")? {
        s = s.defect_ref(v);
    }
    if let Some(v) = o.f64("defect_scaler")? {
        s = s.defect_scaler(v);
    }
    if let Some((lo, hi)) = o.pair("initial_bounds")? {
        s = s.initial_bounds(lo, hi);
    }
    if let Some((lo, hi)) = o.pair("final_bounds")? {
        s = s.final_bounds(lo, hi);
    }
    if let Some(b) = o.bool("input_initial")? {
        s = s.input_initial(b);
    }
    Ok(s)
}

fn control_options(o: &mut Opts) -> PyResult<ControlOptions> {
    let mut c = ControlOptions::new();
    if let Some(u) = o.string("units")? {
        c = c.units(&u);
    }
    if let Some(shape) = o.usizes("shape")? {
        c = c.shape(&shape);
    }
    if let Some(b) = o.bool("opt")? {
        c = c.opt(b);
    }
    if let Some(b) = o.bool("fix_initial")? {
        c = c.fix_initial(b);
    }
    if let Some(b) = o.bool("fix_final")? {
        c = c.fix_final(b);
    }
    match bounds(o)? {
        (Some((lo, hi)), _) => c = c.bounds(lo, hi),
        (_, Some((lo, hi))) => c = c.bounds_per_element(&lo, &hi),
        _ => {}
    }
    if let Some((r0, r)) = refs(o.f64("ref0")?, o.f64("ref")?) {
        c = c.refs(r0, r);
    }
    if let Some(v) = o.f64("scaler")? {
        c = c.scaler(v);
    }
    if let Some(v) = o.f64("adder")? {
        c = c.adder(v);
    }
    if let Some(t) = o.strings("targets")? {
        c = c.targets(&strs(&t));
    }
    if let Some(t) = o.strings("rate_targets")? {
        c = c.rate_targets(&strs(&t));
    }
    let value = o.bool("continuity")?.unwrap_or(c.continuity);
    let rate = o.bool("rate_continuity")?.unwrap_or(c.rate_continuity);
    c = c.continuity(value, rate);
    if let Some(b) = o.bool("rate2_continuity")? {
        c = c.rate2_continuity(b);
    }
    if let Some(v) = o.f64("continuity_scaler")? {
        c = c.continuity_scaler(v);
    }
    if let Some(v) = o.f64("rate_continuity_scaler")? {
        c = c.rate_continuity_scaler(v);
    }
    if let Some(v) = o.f64("rate2_continuity_scaler")? {
        c = c.rate2_continuity_scaler(v);
    }
    Ok(c)
}

fn polynomial_options(o: &mut Opts) -> PyResult<PolynomialControlOptions> {
    let order = o.usize("order")?.unwrap_or(1);
    let mut c = PolynomialControlOptions::new(order);
    if let Some(u) = o.string("units")? {
        c = c.units(&u);
    }
    if let Some(shape) = o.usizes("shape")? {
        c = c.shape(&shape);
    }
    if let Some(b) = o.bool("opt")? {
        c = c.opt(b);
    }
    if let Some(b) = o.bool("fix_initial")? {
        c = c.fix_initial(b);
    }
    if let Some(b) = o.bool("fix_final")? {
        c = c.fix_final(b);
    }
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
    if let Some((r0, r)) = refs(o.f64("ref0")?, o.f64("ref")?) {
        c = c.refs(r0, r);
    }
    if let Some(t) = o.strings("targets")? {
        c = c.targets(&strs(&t));
    }
    if let Some(t) = o.strings("rate_targets")? {
        c = c.rate_targets(&strs(&t));
    }
    if let Some(t) = o.strings("rate2_targets")? {
        c = c.rate2_targets(&strs(&t));
    }
    Ok(c)
}

/// Parameter options (phase or trajectory).
pub fn parameter_options(o: &mut Opts) -> PyResult<ParameterOptions> {
    let val = o.floats("val")?.unwrap_or_else(|| vec![0.0]);
    let mut p = ParameterOptions::new(&val);
    if let Some(u) = o.string("units")? {
        p = p.units(&u);
    }
    if let Some(b) = o.bool("opt")? {
        p = p.opt(b);
    }
    let lo = o.f64("lower")?;
    let hi = o.f64("upper")?;
    if lo.is_some() || hi.is_some() {
        p = p.bounds(lo.unwrap_or(f64::NEG_INFINITY), hi.unwrap_or(f64::INFINITY));
    }
    if let Some((r0, r)) = refs(o.f64("ref0")?, o.f64("ref")?) {
        p = p.refs(r0, r);
    }
    let scaler = o.f64("scaler")?;
    let adder = o.f64("adder")?;
    if scaler.is_some() || adder.is_some() {
        p = p.scaler(scaler.unwrap_or(1.0), adder.unwrap_or(0.0));
    }
    if let Some(t) = o.strings("targets")? {
        p = p.targets(&strs(&t));
    }
    if let Some(b) = o.bool("static_target")? {
        p = p.static_target(b);
    }
    if let Some(b) = o.bool("include_timeseries")? {
        p = p.include_timeseries(b);
    }
    Ok(p)
}

fn bound(o: &mut Opts) -> PyResult<Limit> {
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
    if let Some(idx) = o.usizes("indices")? {
        b = b.indices(&idx);
    }
    if let Some((r0, r)) = refs(o.f64("ref0")?, o.f64("ref")?) {
        b = b.refs(r0, r);
    }
    let scaler = o.f64("scaler")?;
    let adder = o.f64("adder")?;
    if scaler.is_some() || adder.is_some() {
        b = b.scaler(scaler.unwrap_or(1.0), adder.unwrap_or(0.0));
    }
    if o.bool("linear")?.unwrap_or(false) {
        b = b.linear();
    }
    Ok(b)
}

fn objective_options(o: &mut Opts) -> PyResult<ObjectiveOptions> {
    let mut obj = ObjectiveOptions::new();
    if let Some(k) = o.usize("index")? {
        obj = obj.index(k);
    }
    if let Some((r0, r)) = refs(o.f64("ref0")?, o.f64("ref")?) {
        obj = obj.refs(r0, r);
    }
    let scaler = o.f64("scaler")?;
    let adder = o.f64("adder")?;
    if scaler.is_some() || adder.is_some() {
        obj = obj.scaler(scaler.unwrap_or(1.0), adder.unwrap_or(0.0));
    }
    Ok(obj)
}

fn loc(s: &str) -> PyResult<Loc> {
    match s {
        "initial" => Ok(Loc::Initial),
        "final" => Ok(Loc::Final),
        other => Err(PyValueError::new_err(format!(
            "loc must be 'initial' or 'final', got '{other}'"
        ))),
    }
}

fn get<'py>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Bound<'py, PyAny>> {
    d.get_item(key)?
        .ok_or_else(|| PyValueError::new_err(format!("phase spec lacks '{key}'")))
}

fn list<'py>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Vec<Bound<'py, PyAny>>> {
    Ok(get(d, key)?.cast_into::<PyList>()?.iter().collect())
}

/// Apply the recorded options of a phase to `phase`.
fn fill<O: OdeSystem>(phase: &mut Phase<O>, d: &Bound<PyDict>, name: &str) -> PyResult<()> {
    let mut t = Opts::new(format!("phase '{name}' set_time_options"), &get(d, "time")?)?;
    phase.set_time_options(time_options(&mut t)?);
    t.finish()?;
    for item in list(d, "states")? {
        let (s, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_state('{s}')"), &opts)?;
        phase.add_state(&s, state_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "controls")? {
        let (c, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_control('{c}')"), &opts)?;
        phase.add_control(&c, control_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "polynomial_controls")? {
        let (c, opts): (String, Bound<PyAny>) = item.extract()?;
        let what = format!("phase '{name}' add_polynomial_control('{c}')");
        let mut o = Opts::new(what, &opts)?;
        phase.add_polynomial_control(&c, polynomial_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "parameters")? {
        let (p, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_parameter('{p}')"), &opts)?;
        phase.add_parameter(&p, parameter_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "boundary")? {
        let (v, l, opts): (String, String, Bound<PyAny>) = item.extract()?;
        let what = format!("phase '{name}' add_boundary_constraint('{v}')");
        let mut o = Opts::new(what, &opts)?;
        phase.add_boundary_constraint(&v, loc(&l)?, bound(&mut o)?, None);
        o.finish()?;
    }
    for item in list(d, "path")? {
        let (v, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_path_constraint('{v}')"), &opts)?;
        phase.add_path_constraint(&v, bound(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "objectives")? {
        let (v, l, opts): (String, String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_objective('{v}')"), &opts)?;
        phase.add_objective_with(&v, loc(&l)?, objective_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "timeseries")? {
        let v: String = item.extract()?;
        phase.add_timeseries_output(&v, None);
    }
    Ok(())
}

fn grid(d: &Bound<PyDict>) -> PyResult<GridSpec> {
    let (kind, segments, order, compressed): (String, usize, usize, bool) =
        get(d, "transcription")?.extract()?;
    let t = match kind.as_str() {
        "radau" => Transcription::Radau,
        "gauss-lobatto" => Transcription::GaussLobatto,
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown transcription '{other}'"
            )));
        }
    };
    Ok(GridSpec::new(t, segments, order).with_compressed(compressed))
}

fn expr_ode(spec: &Bound<PyAny>) -> PyResult<ExprOde> {
    type ExprSpec = (
        String,
        Vec<(String, Option<String>, usize)>,
        Vec<(String, String, Option<String>)>,
        Vec<(String, f64)>,
    );
    let (_, inputs, outputs, constants): ExprSpec = spec.extract()?;
    let mut ode = ExprOde::new();
    for (name, value) in &constants {
        ode = ode.constant(name, *value);
    }
    for (name, units, size) in &inputs {
        ode = if *size == 1 {
            ode.input(name, units.as_deref())
        } else {
            ode.input_array(name, *size, units.as_deref())
        };
    }
    for (name, expr, units) in &outputs {
        ode = ode.output(name, expr, units.as_deref());
    }
    ode.build().map_err(crate::dymos_err)
}

fn py_ode(spec: &Bound<PyAny>, abort: &Abort) -> PyResult<dymos::OdeModel> {
    type PySpec<'py> = (
        String,
        Bound<'py, PyAny>,
        Vec<(String, usize, Option<String>)>,
        Vec<(String, usize, Option<String>)>,
        Vec<(String, String)>,
    );
    let (_, factory, inputs, outputs, pairs): PySpec = spec.extract()?;
    let vars = |v: Vec<(String, usize, Option<String>)>| {
        v.into_iter()
            .map(|(name, size, units)| Var { name, size, units })
            .collect()
    };
    let spec = PyOdeSpec {
        factory: Arc::new(factory.unbind()),
        inputs: vars(inputs),
        outputs: vars(outputs),
        pairs,
    };
    Ok(pyode::ode_model(spec, abort.clone()))
}

/// Pose the trajectory of `spec` (the Python `Trajectory._spec()`).
pub fn trajectory(spec: &Bound<PyAny>, abort: &Abort) -> PyResult<Trajectory> {
    let spec = spec.cast::<PyDict>()?;
    let mut traj = Trajectory::new();
    for ph in list(spec, "phases")? {
        let d = ph.cast::<PyDict>()?;
        let name: String = get(d, "name")?.extract()?;
        let ode = get(d, "ode")?;
        let kind: String = ode.get_item(0)?.extract()?;
        match kind.as_str() {
            "expr" => {
                let mut phase = Phase::new(&name, expr_ode(&ode)?, grid(d)?);
                fill(&mut phase, d, &name)?;
                traj.add_phase(phase);
            }
            "python" => {
                let mut phase = Phase::new(&name, py_ode(&ode, abort)?, grid(d)?);
                fill(&mut phase, d, &name)?;
                traj.add_phase(phase);
            }
            other => return Err(PyValueError::new_err(format!("unknown ODE kind '{other}'"))),
        }
    }
    for item in list(spec, "links")? {
        let (phases, vars, connected): (Vec<String>, Vec<String>, bool) = item.extract()?;
        if connected {
            traj.link_phases_connected(&strs(&phases), &strs(&vars))
                .map_err(crate::dymos_err)?;
        } else {
            traj.link_phases(&strs(&phases), &strs(&vars));
        }
    }
    for item in list(spec, "parameters")? {
        let (p, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("trajectory add_parameter('{p}')"), &opts)?;
        traj.add_parameter(&p, parameter_options(&mut o)?);
        o.finish()?;
    }
    Ok(traj)
}
