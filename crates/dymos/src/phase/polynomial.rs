//! Polynomial controls: one polynomial of a given order across the whole phase (Dymos'
//! `add_polynomial_control`), whose values at its `order + 1` LGL nodes (in phase tau) are
//! the design variables. It is interpolated to every node of the phase, whatever the grid,
//! with its first and second time rates; it needs no continuity constraints (one polynomial
//! is smooth), and it has far fewer design values than a control when the control is known
//! to be smooth.

use super::setters::setters;
use super::{Phase, PhaseLayout};
use crate::error::DymosError;
use crate::grid::lgl;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::transcription::build::{Build, flat, rate_units};
use crate::transcription::{PolySpec, PolynomialControlInterp};
use dymos_model::{DesignVar, IndepVarComp};

/// Options of a polynomial control (see [`Phase::add_polynomial_control`]).
///
/// ```
/// # use dymos::PolynomialControlOptions;
/// let o = PolynomialControlOptions::new(3).units("deg").bounds(0.01, 179.9);
/// assert_eq!(o.order(), 3);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct PolynomialControlOptions {
    pub(crate) order: usize,
    pub(crate) size: usize,
    pub(crate) shape: Vec<usize>,
    pub(crate) units: Option<String>,
    pub(crate) opt: bool,
    pub(crate) lower: f64,
    pub(crate) upper: f64,
    pub(crate) ref0: f64,
    pub(crate) ref_: f64,
    pub(crate) fix_initial: bool,
    pub(crate) fix_final: bool,
    pub(crate) targets: Option<Vec<String>>,
    pub(crate) rate_targets: Option<Vec<String>>,
    pub(crate) rate2_targets: Option<Vec<String>>,
}

impl PolynomialControlOptions {
    /// A scalar polynomial control of this order (`order + 1` design values per entry),
    /// optimized, unbounded, unitless, feeding the ODE input of its name (and
    /// `<name>_rate`, `<name>_rate2` when the ODE has them).
    pub fn new(order: usize) -> Self {
        PolynomialControlOptions {
            order,
            size: 1,
            shape: Vec::new(),
            units: None,
            opt: true,
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            ref0: 0.0,
            ref_: 1.0,
            fix_initial: false,
            fix_final: false,
            targets: None,
            rate_targets: None,
            rate2_targets: None,
        }
    }
    /// The polynomial's order.
    pub fn order(&self) -> usize {
        self.order
    }
    setters! {
        /// Set the units (of the values; the rates are per unit of time).
        units;
        /// Set the per-node size (a vector control).
        size;
        /// Set the per-node shape (row-major; the ODE sees the product of the dimensions).
        shape;
        /// Bounds on the design values, i.e. at the polynomial's LGL nodes (as in Dymos): the
        /// polynomial may leave them between the nodes; add a path constraint to bound it
        /// everywhere.
        bounds;
        /// Optimize the values (default true); `false` holds them at their guess.
        opt;
        /// Fix the value at the phase's start (the polynomial's first node) at its guess.
        fix_initial;
        /// Fix the value at the phase's end (the polynomial's last node) at its guess.
        fix_final;
        /// Scaling of the design values (`ref0`, `ref`).
        refs;
        /// Scaling reference of the design values (`ref`; `ref0` stays).
        ref_;
        /// ODE inputs fed by the values (default: the input of the control's name).
        targets;
        /// ODE inputs fed by the first rate (default: the input `<name>_rate`).
        rate_targets;
        /// ODE inputs fed by the second rate (default: the input `<name>_rate2`).
        rate2_targets;
        /// The value before any guess: 0, or the bound nearest to it (as for controls).
        default_guess;
    }
}

/// Which output of a polynomial control's component feeds the ODE input `inp`, if any:
/// (model path relative to the phase, size per node).
pub(crate) fn ode_source<O: OdeSystem>(ph: &Phase<O>, inp: &str) -> Option<(String, usize)> {
    let hit = |t: &Option<Vec<String>>, own: String| {
        t.as_ref()
            .map_or(own == inp, |t| t.iter().any(|x| x == inp))
    };
    ph.polynomial_controls.iter().find_map(|(c, o)| {
        [
            (&o.targets, c.clone(), "u"),
            (&o.rate_targets, format!("{c}_rate"), "u_rate"),
            (&o.rate2_targets, format!("{c}_rate2"), "u_rate2"),
        ]
        .into_iter()
        .find(|(t, own, _)| hit(t, own.clone()))
        .map(|(_, _, out)| (format!("pc_{c}.{out}"), o.size))
    })
}

/// Where a polynomial control (`<c>`, `<c>_rate`, `<c>_rate2`) lives: (path at every node,
/// size per node).
pub(crate) fn locate<O: OdeSystem>(ph: &Phase<O>, name: &str) -> Option<(String, usize)> {
    ph.polynomial_controls.iter().find_map(|(c, o)| {
        let out = if name == c {
            "u"
        } else if name == format!("{c}_rate") {
            "u_rate"
        } else if name == format!("{c}_rate2") {
            "u_rate2"
        } else {
            return None;
        };
        Some((format!("pc_{c}.{out}"), o.size))
    })
}

/// The output holding a polynomial control's values at every node when it is the rate
/// source `rs` of a state of `size` entries.
pub(crate) fn rate_source<O: OdeSystem>(ph: &Phase<O>, rs: &str, size: usize) -> Option<String> {
    ph.polynomial_controls
        .iter()
        .any(|(c, o)| c == rs && o.size == size)
        .then(|| format!("pc_{rs}.u"))
}

/// Phase tau of the `order + 1` LGL nodes of a polynomial of this order.
pub(crate) fn poly_tau(order: usize) -> Result<Vec<f64>, crate::GridError> {
    Ok(lgl(order + 1)?.nodes)
}

impl<O: OdeSystem> Phase<O> {
    /// Add a polynomial control: one polynomial of `o.order()` across the whole phase, its
    /// values at the `order + 1` LGL nodes (phase tau) the design variables, interpolated to
    /// every node. The timeseries holds `<name>`, `<name>_rate` and `<name>_rate2`; each
    /// can feed the ODE, be a state's rate source (the values), and be constrained or be
    /// the objective. Without a guess its values start at 0, or the bound nearest to 0.
    pub fn add_polynomial_control(&mut self, name: &str, o: PolynomialControlOptions) -> &mut Self {
        self.polynomial_controls.push((name.into(), o));
        self
    }

    /// A polynomial control's options, to change them after
    /// [`add_polynomial_control`](Self::add_polynomial_control).
    pub fn polynomial_control_mut(&mut self, name: &str) -> Option<&mut PolynomialControlOptions> {
        self.polynomial_controls
            .iter_mut()
            .find(|c| c.0 == name)
            .map(|c| &mut c.1)
    }

    /// Check the polynomial controls' options and the ODE inputs they feed.
    pub(crate) fn validate_polynomial_controls(
        &self,
        sig: &OdeSignature,
    ) -> Result<(), DymosError> {
        let err = |variable: &str, reason: String| DymosError::Phase {
            phase: self.name.clone(),
            variable: variable.to_string(),
            reason,
        };
        for (c, o) in &self.polynomial_controls {
            if o.order == 0 {
                return Err(err(
                    c,
                    "polynomial control has order 0; give an order of at least 1 (a constant is a parameter)".into(),
                ));
            }
            if o.size == 0 {
                return Err(err(c, "has size 0; give a size of at least 1".into()));
            }
            if o.lower.is_nan() || o.upper.is_nan() || o.lower > o.upper {
                return Err(err(
                    c,
                    format!(
                        "has bounds ({}, {}): lower > upper or NaN; give lower <= upper",
                        o.lower, o.upper
                    ),
                ));
            }
            if !(o.ref_.is_finite() && o.ref0.is_finite()) || o.ref_ == o.ref0 {
                return Err(err(
                    c,
                    format!(
                        "has ref {} and ref0 {}: they must be finite and differ; set refs(ref0, ref) with ref != ref0",
                        o.ref_, o.ref0
                    ),
                ));
            }
        }
        for v in &sig.inputs {
            let Some((path, size)) = ode_source(self, &v.name) else {
                continue;
            };
            if size != v.size {
                // `pc_<c>.<output>`: name the polynomial control.
                let c = path
                    .strip_prefix("pc_")
                    .and_then(|r| r.rsplit_once('.'))
                    .map_or(path.as_str(), |r| r.0);
                return Err(err(
                    c,
                    format!(
                        "has size {size} but the ODE input '{}' it feeds has size {} per node; make the shapes agree",
                        v.name, v.size
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl<O: OdeSystem> Build<'_, O> {
    /// Polynomial controls: their design values (an independent variable
    /// `polynomial_controls:<c>`), their interpolation `pc_<c>` to every node, and their
    /// design variables (without fixed ends).
    pub fn polynomial_controls(&mut self) -> Result<(), DymosError> {
        let ph = self.ph;
        if ph.polynomial_controls.is_empty() {
            return Ok(());
        }
        let tu = &ph.time.units;
        let mut ivc = IndepVarComp::new();
        for (c, o) in &ph.polynomial_controls {
            let v = ivc
                .add_output(&paths::polynomial_control(c), (o.order + 1) * o.size)
                .val(&[o.default_guess()]);
            if let Some(u) = &o.units {
                v.units(u);
            }
        }
        self.g.add_ivc("poly_indep", ivc, &["*"]);
        for (c, o) in &ph.polynomial_controls {
            let spec = PolySpec {
                poly_tau: poly_tau(o.order).map_err(|e| self.grid_err(e))?,
                node_tau: self.grid.node_ptau().to_vec(),
                size: o.size,
                units: o.units.clone(),
                rate_units: rate_units(&o.units, tu),
                rate2_units: crate::transcription::build::rate2_units(&o.units, tu),
                time_units: tu.clone(),
            };
            let comp = PolynomialControlInterp::new(spec).map_err(|e| self.grid_err(e))?;
            let name = format!("pc_{c}");
            self.g.add_explicit(&name, comp, &[]);
            self.g
                .connect(&paths::polynomial_control(c), &format!("{name}.u_in"));
            self.g
                .connect(paths::T_DURATION, &format!("{name}.t_duration"));
            if o.opt {
                let keep = (0..=o.order)
                    .filter(|&k| !((o.fix_initial && k == 0) || (o.fix_final && k == o.order)));
                let idx = flat(keep, o.size);
                if !idx.is_empty() {
                    self.dvs.push((
                        paths::polynomial_control(c),
                        DesignVar::new()
                            .bounds(o.lower, o.upper)
                            .refs(o.ref0, o.ref_)
                            .indices(idx),
                    ));
                }
            }
        }
        Ok(())
    }
}

/// A polynomial control as the layout knows it.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PolyLayout {
    pub name: String,
    pub size: usize,
    pub units: Option<String>,
    /// Phase tau of its design values.
    pub tau: Vec<f64>,
}

/// The polynomial controls of a phase, for its layout.
pub(crate) fn layouts<O: OdeSystem>(ph: &Phase<O>) -> Vec<PolyLayout> {
    ph.polynomial_controls
        .iter()
        .map(|(c, o)| PolyLayout {
            name: c.clone(),
            size: o.size,
            units: o.units.clone(),
            tau: poly_tau(o.order).unwrap_or_default(),
        })
        .collect()
}

impl PhaseLayout {
    /// A polynomial control's value, rate or second rate: (path relative to the phase,
    /// size per node).
    pub(crate) fn polynomial(&self, name: &str) -> Option<(String, usize)> {
        self.polynomial_controls.iter().find_map(|p| {
            let c = &p.name;
            let out = if name == c {
                "u"
            } else if name == format!("{c}_rate") {
                "u_rate"
            } else if name == format!("{c}_rate2") {
                "u_rate2"
            } else {
                return None;
            };
            Some((format!("pc_{c}.{out}"), p.size))
        })
    }
}
