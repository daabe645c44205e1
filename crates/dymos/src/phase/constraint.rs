//! Constraints and the objective of a phase as the user declares them: where they apply
//! ([`Loc`]), their bounds, entries and scaling ([`Bound`]), and the objective's entry and
//! scaling ([`ObjectiveOptions`]). Checked at transcription, so every builder stays chainable.

use dymos_model::Scaling;

/// Where a boundary constraint or objective applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Loc {
    /// The phase's first node.
    Initial,
    /// The phase's last node.
    Final,
}

/// How a constrained value, objective or design variable is scaled for the optimizer, as
/// the user gave it (checked before it becomes a [`Scaling`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Scale {
    /// OpenMDAO's `ref0` (maps to 0) and `ref` (maps to 1).
    Refs {
        /// The value scaled to 0.
        ref0: f64,
        /// The value scaled to 1.
        ref_: f64,
    },
    /// `scaled = (value + adder) * scaler`.
    Scaler {
        /// Multiplier.
        scaler: f64,
        /// Added before multiplying.
        adder: f64,
    },
}

impl Default for Scale {
    fn default() -> Self {
        Scale::Refs {
            ref0: 0.0,
            ref_: 1.0,
        }
    }
}

impl Scale {
    /// Why the scaling cannot be used (NaN, `ref == ref0`, a zero scaler), naming the
    /// builder that sets it (`what`, e.g. `Bound::refs`).
    pub(crate) fn check(&self, what: &str) -> Result<(), String> {
        match *self {
            Scale::Refs { ref0, ref_ } => {
                if !ref0.is_finite() || !ref_.is_finite() {
                    Err(format!(
                        "{what} has ref0 = {ref0}, ref = {ref_}; give finite numbers"
                    ))
                } else if ref0 == ref_ {
                    Err(format!(
                        "{what} has ref == ref0 = {ref_}, which scales every value to infinity; give ref != ref0 (ref is the value scaled to 1, ref0 the value scaled to 0)"
                    ))
                } else {
                    Ok(())
                }
            }
            Scale::Scaler { scaler, adder } => {
                if !scaler.is_finite() || !adder.is_finite() {
                    Err(format!(
                        "{what} has scaler = {scaler}, adder = {adder}; give finite numbers"
                    ))
                } else if scaler == 0.0 {
                    Err(format!(
                        "{what} has scaler 0, which scales every value to 0; give a nonzero scaler"
                    ))
                } else {
                    Ok(())
                }
            }
        }
    }

    /// The model-layer scaling.
    pub(crate) fn to_model(self) -> Scaling {
        match self {
            Scale::Refs { ref0, ref_ } => Scaling::from_refs(ref0, ref_),
            Scale::Scaler { scaler, adder } => Scaling { scaler, adder },
        }
    }
}

/// A bound on a constrained value: lower, upper, or equals; optionally on some entries of a
/// shaped variable only ([`indices`](Self::indices)), scaled ([`refs`](Self::refs),
/// [`scaler`](Self::scaler)) and declared [`linear`](Self::linear).
///
/// ```
/// # use dymos::Bound;
/// // Entry 1 of a vector state at most 0.5 at every node, scaled so that 0.5 maps to 1.
/// let b = Bound::upper(0.5).indices(&[1]).refs(0.0, 0.5);
/// # let _ = b;
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Bound {
    /// Lower bound (`-inf` for none).
    pub lower: f64,
    /// Upper bound (`inf` for none).
    pub upper: f64,
    pub(crate) scale: Scale,
    pub(crate) indices: Option<Vec<usize>>,
    pub(crate) linear: bool,
}

impl Bound {
    fn new(lower: f64, upper: f64) -> Self {
        Bound {
            lower,
            upper,
            scale: Scale::default(),
            indices: None,
            linear: false,
        }
    }
    /// `value == v`.
    pub fn equals(v: f64) -> Self {
        Self::new(v, v)
    }
    /// `lower <= value <= upper`.
    pub fn between(lower: f64, upper: f64) -> Self {
        Self::new(lower, upper)
    }
    /// `value >= lower`.
    pub fn lower(lower: f64) -> Self {
        Self::new(lower, f64::INFINITY)
    }
    /// `value <= upper`.
    pub fn upper(upper: f64) -> Self {
        Self::new(f64::NEG_INFINITY, upper)
    }
    /// Scale so that `ref_` maps to 1 (and 0 to 0): the same as `refs(0.0, ref_)`.
    pub fn scaled(self, ref_: f64) -> Self {
        self.refs(0.0, ref_)
    }
    /// Scale with OpenMDAO's `ref0` (the value the optimizer sees as 0) and `ref` (seen as 1).
    pub fn refs(mut self, ref0: f64, ref_: f64) -> Self {
        self.scale = Scale::Refs { ref0, ref_ };
        self
    }
    /// Scale as `(value + adder) * scaler` (the alternative to [`refs`](Self::refs)).
    pub fn scaler(mut self, scaler: f64, adder: f64) -> Self {
        self.scale = Scale::Scaler { scaler, adder };
        self
    }
    /// Constrain only these entries of a shaped variable: flat row-major indices into one
    /// node's value (for a path constraint they apply at every node). Without it every entry
    /// is constrained.
    pub fn indices(mut self, idx: &[usize]) -> Self {
        self.indices = Some(idx.to_vec());
        self
    }
    /// Declare the constraint linear in the design variables, which an optimizer may exploit
    /// (Dymos' `linear=True`). Allowed on boundary constraints of time, states, controls and
    /// parameters (each a linear function of the design values in both transcriptions); a
    /// constraint on an ODE output or a control rate is refused at set-up, since declaring a
    /// nonlinear constraint linear solves the wrong problem.
    pub fn linear(mut self) -> Self {
        self.linear = true;
        self
    }
    /// Why the bound cannot be used (NaN, lower > upper, bad scaling); `kind` names the
    /// constraint (`boundary constraint`, `path constraint`, `linkage`).
    pub(crate) fn check(&self, kind: &str) -> Result<(), String> {
        if self.lower.is_nan() || self.upper.is_nan() {
            return Err(format!(
                "{kind} has a NaN bound (lower {}, upper {}); give a number or an infinity",
                self.lower, self.upper
            ));
        }
        if self.lower > self.upper {
            return Err(format!(
                "{kind} has lower {} > upper {}; swap them",
                self.lower, self.upper
            ));
        }
        self.scale.check(&format!(
            "the {kind}'s scaling (Bound::refs / Bound::scaler)"
        ))
    }
    /// The model-layer constraint on the given flat entries.
    pub(crate) fn constraint(&self, idx: Vec<usize>) -> dymos_model::Constraint {
        let s = self.scale.to_model();
        let c = dymos_model::Constraint::new()
            .lower(self.lower)
            .upper(self.upper)
            .scaler(s.scaler, s.adder)
            .indices(idx);
        if self.linear { c.linear() } else { c }
    }
}

/// The objective's entry and scaling (see [`Phase::add_objective_with`](crate::Phase::add_objective_with)).
///
/// ```
/// # use dymos::ObjectiveOptions;
/// // Maximize entry 1 of a vector state, seen by the optimizer in units of 10.
/// let o = ObjectiveOptions::new().index(1).refs(0.0, -10.0);
/// # let _ = o;
/// ```
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ObjectiveOptions {
    pub(crate) index: usize,
    pub(crate) scale: Scale,
}

impl ObjectiveOptions {
    /// Minimize entry 0, unscaled.
    pub fn new() -> Self {
        Self::default()
    }
    /// Maximize entry 0 (scaler -1).
    pub fn maximize() -> Self {
        Self::new().scaler(-1.0, 0.0)
    }
    /// The entry of a shaped variable (flat row-major index into one node's value).
    pub fn index(mut self, index: usize) -> Self {
        self.index = index;
        self
    }
    /// Scale with `ref0` (seen as 0) and `ref` (seen as 1); a `ref` below `ref0` maximizes.
    pub fn refs(mut self, ref0: f64, ref_: f64) -> Self {
        self.scale = Scale::Refs { ref0, ref_ };
        self
    }
    /// Scale as `(value + adder) * scaler`; a negative scaler maximizes.
    pub fn scaler(mut self, scaler: f64, adder: f64) -> Self {
        self.scale = Scale::Scaler { scaler, adder };
        self
    }
}

/// A boundary constraint.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct BoundaryCon {
    pub name: String,
    pub loc: Loc,
    pub bound: Bound,
    /// The entry given as `add_boundary_constraint`'s `index` argument.
    pub index: Option<usize>,
}

/// The objective of a phase.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct PhaseObjective {
    pub name: String,
    pub loc: Loc,
    pub opts: ObjectiveOptions,
}

impl PhaseObjective {
    /// How the objective is named in messages: `'x' at the Final node, entry 1`.
    pub(crate) fn describe(&self) -> String {
        format!(
            "'{}' at the {:?} node, entry {}",
            self.name, self.loc, self.opts.index
        )
    }
}
