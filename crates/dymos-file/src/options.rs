//! A phase's variables from the file's tables to the phase API's option builders: time,
//! states, controls, polynomial controls, parameters and constraint bounds. Only the
//! builder methods are used, so every default is the phase API's own.

use crate::check::units;
use crate::flex::{NumOrVec, OneOrMany, OrTable};
use crate::schema::{
    ConstraintSpec, ControlSpec, ParameterSpec, PolySpec, StateSpec, TimeSpec, TimeValue,
};
use dymos::{Bound, ControlOptions, ParameterOptions, PolynomialControlOptions, StateOptions};
use dymos::{ObjectiveOptions, TimeOptions};

/// `&[String]` as the builders' `&[&str]`.
fn strs(v: &[String]) -> Vec<&str> {
    v.iter().map(String::as_str).collect()
}

/// The per-node size of a shape (`[]` scalar).
pub(crate) fn size_of(shape: &Option<Vec<usize>>) -> usize {
    shape.as_ref().map_or(1, |s| s.iter().product())
}

/// `initial = 0.0` or `initial = { value, lower, upper, ref, ref0 }` as one table.
fn time_value(v: &Option<OrTable<f64, TimeValue>>) -> TimeValue {
    match v {
        None => TimeValue::default(),
        Some(OrTable::Plain(x)) => TimeValue {
            value: Some(*x),
            ..TimeValue::default()
        },
        Some(OrTable::Table(t)) => t.clone(),
    }
}

/// The time options.
pub(crate) fn time(t: &TimeSpec) -> TimeOptions {
    let mut o = TimeOptions::new();
    if let Some(b) = t.fix_initial {
        o = o.fix_initial(b);
    }
    if let Some(b) = t.fix_duration {
        o = o.fix_duration(b);
    }
    let (i, d) = (time_value(&t.initial), time_value(&t.duration));
    if let Some(v) = i.value {
        o = o.initial(v);
    }
    if let Some(v) = d.value {
        o = o.duration(v);
    }
    if i.lower.is_some() || i.upper.is_some() {
        o = o.initial_bounds(
            i.lower.unwrap_or(f64::NEG_INFINITY),
            i.upper.unwrap_or(f64::INFINITY),
        );
    }
    if d.lower.is_some() || d.upper.is_some() {
        o = o.duration_bounds(
            d.lower.unwrap_or(f64::NEG_INFINITY),
            d.upper.unwrap_or(f64::INFINITY),
        );
    }
    if let Some(r) = i.ref_ {
        o = o.initial_ref(r);
    }
    if let Some(r) = i.ref0 {
        o = o.initial_ref0(r);
    }
    if let Some(r) = d.ref_ {
        o = o.duration_ref(r);
    }
    if let Some(r) = d.ref0 {
        o = o.duration_ref0(r);
    }
    if let Some(u) = t.units.as_deref() {
        o = match units(u) {
            Some(u) => o.units(u),
            None => o.unitless(),
        };
    }
    if let Some(n) = &t.name {
        o = o.target(n);
    }
    o
}

/// Bounds for every element (`lower`, `upper`), and one pair per element when either
/// is an array.
type Bounds = (f64, f64, Option<(Vec<f64>, Vec<f64>)>);

/// Lower and upper bounds for `size` elements: `None` when both are plain numbers.
fn per_element(lower: &Option<NumOrVec>, upper: &Option<NumOrVec>, size: usize) -> Bounds {
    let lo = lower.clone().unwrap_or(OneOrMany::One(f64::NEG_INFINITY));
    let hi = upper.clone().unwrap_or(OneOrMany::One(f64::INFINITY));
    match (&lo, &hi) {
        (OneOrMany::One(a), OneOrMany::One(b)) => (*a, *b, None),
        _ => (
            f64::NEG_INFINITY,
            f64::INFINITY,
            Some((lo.values(size), hi.values(size))),
        ),
    }
}

/// The state options.
pub(crate) fn state(s: &StateSpec) -> StateOptions {
    let mut o = StateOptions::new(&s.rate_source);
    if let Some(u) = s.units.as_deref().and_then(units) {
        o = o.units(u);
    }
    if let Some(shape) = &s.shape {
        o = o.shape(shape);
    }
    let size = size_of(&s.shape);
    match &s.fix_initial {
        Some(OneOrMany::One(b)) => o = o.fix_initial(*b),
        Some(OneOrMany::Many(v)) => o = o.fix_initial_elements(v),
        None => {}
    }
    match &s.fix_final {
        Some(OneOrMany::One(b)) => o = o.fix_final(*b),
        Some(OneOrMany::Many(v)) => o = o.fix_final_elements(v),
        None => {}
    }
    let (lo, hi, per) = per_element(&s.lower, &s.upper, size);
    o = match per {
        Some((l, h)) => o.bounds_per_element(&l, &h),
        None => o.bounds(lo, hi),
    };
    if let Some([l, h]) = &s.initial_bounds {
        o = match (l, h) {
            (OneOrMany::One(a), OneOrMany::One(b)) => o.initial_bounds(*a, *b),
            _ => o.initial_bounds_per_element(&l.values(size), &h.values(size)),
        };
    }
    if let Some([l, h]) = &s.final_bounds {
        o = match (l, h) {
            (OneOrMany::One(a), OneOrMany::One(b)) => o.final_bounds(*a, *b),
            _ => o.final_bounds_per_element(&l.values(size), &h.values(size)),
        };
    }
    if s.ref_.is_some() || s.ref0.is_some() {
        o = o.refs(s.ref0.unwrap_or(0.0), s.ref_.unwrap_or(1.0));
    }
    if let Some(v) = s.scaler {
        o = o.scaler(v);
    }
    if let Some(v) = s.adder {
        o = o.adder(v);
    }
    if let Some(v) = s.solve_segments {
        o = o.solve_segments(v.option());
    }
    if let Some(v) = s.defect_ref {
        o = o.defect_ref(v);
    }
    if let Some(v) = s.defect_scaler {
        o = o.defect_scaler(v);
    }
    if let Some(t) = &s.targets {
        o = o.targets(&strs(t));
    }
    o
}

/// The control options.
pub(crate) fn control(c: &ControlSpec) -> ControlOptions {
    let mut o = ControlOptions::new();
    if let Some(u) = c.units.as_deref().and_then(units) {
        o = o.units(u);
    }
    if let Some(shape) = &c.shape {
        o = o.shape(shape);
    }
    let (lo, hi, per) = per_element(&c.lower, &c.upper, size_of(&c.shape));
    o = match per {
        Some((l, h)) => o.bounds_per_element(&l, &h),
        None => o.bounds(lo, hi),
    };
    if let Some(b) = c.opt {
        o = o.opt(b);
    }
    if c.ref_.is_some() || c.ref0.is_some() {
        o = o.refs(c.ref0.unwrap_or(0.0), c.ref_.unwrap_or(1.0));
    }
    if let Some(v) = c.scaler {
        o = o.scaler(v);
    }
    if let Some(v) = c.adder {
        o = o.adder(v);
    }
    if let Some(b) = c.fix_initial {
        o = o.fix_initial(b);
    }
    if let Some(b) = c.fix_final {
        o = o.fix_final(b);
    }
    let defaults = ControlOptions::new();
    o = o.continuity(
        c.continuity.unwrap_or(defaults.continuity),
        c.rate_continuity.unwrap_or(defaults.rate_continuity),
    );
    if let Some(b) = c.rate2_continuity {
        o = o.rate2_continuity(b);
    }
    if let Some(v) = c.continuity_scaler {
        o = o.continuity_scaler(v);
    }
    if let Some(v) = c.rate_continuity_scaler {
        o = o.rate_continuity_scaler(v);
    }
    if let Some(v) = c.rate2_continuity_scaler {
        o = o.rate2_continuity_scaler(v);
    }
    if let Some(t) = &c.targets {
        o = o.targets(&strs(t));
    }
    if let Some(t) = &c.rate_targets {
        o = o.rate_targets(&strs(t));
    }
    o
}

/// The polynomial control options.
pub(crate) fn polynomial(c: &PolySpec) -> PolynomialControlOptions {
    let mut o = PolynomialControlOptions::new(c.order);
    if let Some(u) = c.units.as_deref().and_then(units) {
        o = o.units(u);
    }
    if let Some(shape) = &c.shape {
        o = o.shape(shape);
    }
    if c.lower.is_some() || c.upper.is_some() {
        o = o.bounds(
            c.lower.unwrap_or(f64::NEG_INFINITY),
            c.upper.unwrap_or(f64::INFINITY),
        );
    }
    if let Some(b) = c.opt {
        o = o.opt(b);
    }
    if c.ref_.is_some() || c.ref0.is_some() {
        o = o.refs(c.ref0.unwrap_or(0.0), c.ref_.unwrap_or(1.0));
    }
    if let Some(b) = c.fix_initial {
        o = o.fix_initial(b);
    }
    if let Some(b) = c.fix_final {
        o = o.fix_final(b);
    }
    if let Some(t) = &c.targets {
        o = o.targets(&strs(t));
    }
    if let Some(t) = &c.rate_targets {
        o = o.rate_targets(&strs(t));
    }
    if let Some(t) = &c.rate2_targets {
        o = o.rate2_targets(&strs(t));
    }
    o
}

/// The parameter options; `targets` are the ODE inputs it feeds (per phase for a
/// trajectory parameter, chosen by the caller).
pub(crate) fn parameter(p: &ParameterSpec, targets: Option<&[String]>) -> ParameterOptions {
    let val = p.value.as_ref().map_or_else(|| vec![0.0], NumOrVec::all);
    let mut o = ParameterOptions::new(&val);
    if let Some(u) = p.units.as_deref().and_then(units) {
        o = o.units(u);
    }
    if let Some(b) = p.opt {
        o = o.opt(b);
    }
    if p.lower.is_some() || p.upper.is_some() {
        o = o.bounds(
            p.lower.unwrap_or(f64::NEG_INFINITY),
            p.upper.unwrap_or(f64::INFINITY),
        );
    }
    if p.scaler.is_some() || p.adder.is_some() {
        o = o.scaler(p.scaler.unwrap_or(1.0), p.adder.unwrap_or(0.0));
    } else if p.ref_.is_some() || p.ref0.is_some() {
        o = o.refs(p.ref0.unwrap_or(0.0), p.ref_.unwrap_or(1.0));
    }
    if let Some(t) = targets {
        o = o.targets(&strs(t));
    }
    if let Some(b) = p.static_target {
        o = o.static_target(b);
    }
    if let Some(b) = p.include_timeseries {
        o = o.include_timeseries(b);
    }
    if p.source.is_some() {
        o = o.connected();
    }
    o
}

/// A constraint's bound: `equals`, else `lower`/`upper`; scaled by `scaler`/`adder` or
/// `ref`/`ref0`; on `indices`; `linear`.
pub(crate) fn bound(c: &ConstraintSpec) -> Bound {
    let mut b = match c.equals {
        Some(v) => Bound::equals(v),
        None => Bound::between(
            c.lower.unwrap_or(f64::NEG_INFINITY),
            c.upper.unwrap_or(f64::INFINITY),
        ),
    };
    if c.scaler.is_some() || c.adder.is_some() {
        b = b.scaler(c.scaler.unwrap_or(1.0), c.adder.unwrap_or(0.0));
    } else if c.ref_.is_some() || c.ref0.is_some() {
        b = b.refs(c.ref0.unwrap_or(0.0), c.ref_.unwrap_or(1.0));
    }
    if let Some(i) = &c.indices {
        b = b.indices(i);
    }
    if c.linear == Some(true) {
        b = b.linear();
    }
    b
}

/// `(scaler, adder)` of `scaler`/`adder` or `ref`/`ref0` (OpenMDAO: `scaler = 1 / (ref -
/// ref0)`, `adder = -ref0`), times -1 when maximizing.
pub(crate) fn objective_scaling(
    scaler: Option<f64>,
    adder: Option<f64>,
    ref_: Option<f64>,
    ref0: Option<f64>,
    maximize: bool,
) -> (f64, f64) {
    let (s, a) = if scaler.is_some() || adder.is_some() {
        (scaler.unwrap_or(1.0), adder.unwrap_or(0.0))
    } else if ref_.is_some() || ref0.is_some() {
        let (r, r0) = (ref_.unwrap_or(1.0), ref0.unwrap_or(0.0));
        (1.0 / (r - r0), -r0)
    } else {
        (1.0, 0.0)
    };
    (if maximize { -s } else { s }, a)
}

/// The objective's options on the phase.
pub(crate) fn objective(scaling: (f64, f64), index: Option<usize>) -> ObjectiveOptions {
    ObjectiveOptions::new()
        .scaler(scaling.0, scaling.1)
        .index(index.unwrap_or(0))
}
