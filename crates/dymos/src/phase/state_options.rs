//! Options of a state: its rate, shape, units, bounds (everywhere, per element, at the
//! ends), which ends are fixed, and the scaling of its values and defects.

use super::setters::setters;
use crate::grid::SolveSegments;
use dymos_model::Scaling;

/// Bounds of a shaped variable: the same pair for every element, or one per element
/// (row-major for a matrix).
#[derive(Debug, Clone, PartialEq)]
pub enum ElementBounds {
    /// The same `(lower, upper)` for every element.
    All(f64, f64),
    /// One lower and one upper bound per element.
    PerElement(Vec<f64>, Vec<f64>),
}

impl ElementBounds {
    /// The bounds of element `e` (`PerElement` must have been checked for length).
    pub(crate) fn at(&self, e: usize) -> (f64, f64) {
        match self {
            ElementBounds::All(lo, hi) => (*lo, *hi),
            ElementBounds::PerElement(lo, hi) => (lo[e], hi[e]),
        }
    }
    /// The number of per-element entries (`None` for `All`).
    pub(crate) fn len(&self) -> Option<(usize, usize)> {
        match self {
            ElementBounds::All(..) => None,
            ElementBounds::PerElement(lo, hi) => Some((lo.len(), hi.len())),
        }
    }
    /// Every `(lower, upper)` pair it holds.
    pub(crate) fn pairs(&self) -> Vec<(f64, f64)> {
        match self {
            ElementBounds::All(lo, hi) => vec![(*lo, *hi)],
            ElementBounds::PerElement(lo, hi) => {
                lo.iter().copied().zip(hi.iter().copied()).collect()
            }
        }
    }
}

/// Options of a state.
///
/// Bounds: [`bounds`](Self::bounds) at every node for every element, or
/// [`bounds_per_element`](Self::bounds_per_element); [`initial_bounds`](Self::initial_bounds)
/// and [`final_bounds`](Self::final_bounds) replace them at the first and last node (as in
/// Dymos). Scaling: `ref`/`ref0` ([`refs`](Self::refs)) or `scaler`/`adder`
/// ([`scaler`](Self::scaler), [`adder`](Self::adder)), not both.
#[derive(Debug, Clone, PartialEq)]
pub struct StateOptions {
    /// The ODE output (or `state:<name>`, `control:<name>`, `time`) that is this state's rate.
    pub rate_source: String,
    /// Entries per node (1 for a scalar state; the product of `shape`).
    pub size: usize,
    /// Per-node shape (`[]` scalar, `[n]` vector, `[r, c]` matrix stored row-major).
    pub shape: Vec<usize>,
    /// Units.
    pub units: Option<String>,
    /// Fix the initial value (to its guess), every element.
    pub fix_initial: bool,
    /// Fix the final value (to its guess), every element.
    pub fix_final: bool,
    /// Fix the initial value of these elements only (one flag per element); an element is
    /// fixed when this flag or `fix_initial` is set.
    pub fix_initial_elements: Option<Vec<bool>>,
    /// Fix the final value of these elements only (one flag per element).
    pub fix_final_elements: Option<Vec<bool>>,
    /// Lower bound at every node, every element.
    pub lower: f64,
    /// Upper bound at every node, every element.
    pub upper: f64,
    /// Bounds per element at every node, replacing `lower` and `upper`.
    pub bounds_per_element: Option<(Vec<f64>, Vec<f64>)>,
    /// Bounds at the first node, replacing the others there.
    pub initial_bounds: Option<ElementBounds>,
    /// Bounds at the last node, replacing the others there.
    pub final_bounds: Option<ElementBounds>,
    /// Scaling reference (`ref`): this value is 1 to the optimizer. Default 1.
    pub ref_: f64,
    /// Scaling offset (`ref0`): this value is 0 to the optimizer. Default 0.
    pub ref0: f64,
    /// Scaler (`scaled = (value + adder) * scaler`), instead of `ref`/`ref0`.
    pub scaler: Option<f64>,
    /// Adder (see `scaler`), instead of `ref`/`ref0`.
    pub adder: Option<f64>,
    /// Defect scaling reference: the defects are divided by it. Takes precedence over
    /// `defect_scaler` (as in Dymos).
    pub defect_ref: Option<f64>,
    /// Defect scaler: the defects are multiplied by it. With neither `defect_ref` nor
    /// `defect_scaler` the defects are scaled like the state (`scaler`, else `1 / ref`).
    pub defect_scaler: Option<f64>,
    /// ODE inputs that receive the state (default: the state's name, if the ODE has it).
    pub targets: Option<Vec<String>>,
    /// The initial value comes from a connection (`sx_<name>.initial` of the phase), e.g.
    /// the end of the previous phase; it is then not a design variable.
    pub input_initial: bool,
    /// Solve this state inside each segment by Newton from one end (Dymos' per-state
    /// `solve_segments`); `None` takes the grid's
    /// [`GridSpec::solve_segments`](crate::grid::GridSpec::solve_segments).
    pub solve_segments: Option<SolveSegments>,
}

impl StateOptions {
    /// A scalar state whose rate is the ODE output `rate_source`.
    pub fn new(rate_source: &str) -> Self {
        StateOptions {
            rate_source: rate_source.into(),
            size: 1,
            shape: Vec::new(),
            units: None,
            fix_initial: false,
            fix_final: false,
            fix_initial_elements: None,
            fix_final_elements: None,
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            bounds_per_element: None,
            initial_bounds: None,
            final_bounds: None,
            ref_: 1.0,
            ref0: 0.0,
            scaler: None,
            adder: None,
            defect_ref: None,
            defect_scaler: None,
            targets: None,
            input_initial: false,
            solve_segments: None,
        }
    }
    setters! {
        /// Set the units.
        units;
        /// Set the per-node size (a vector state).
        size;
        /// Set the per-node shape, e.g. `&[3, 3]` for a matrix state (row-major; the ODE sees
        /// `r * c` entries per node).
        shape;
        /// Fix the initial value (every element).
        fix_initial;
        /// Fix the final value (every element).
        fix_final;
        /// Bounds at every node, every element.
        bounds;
        /// Bounds at every node, one pair per element (as many as the state's size; use
        /// infinities for an unbounded side).
        bounds_per_element;
        /// Scaling (`ref0`, `ref`): `ref0` is 0 and `ref` is 1 to the optimizer.
        refs;
        /// Scaler: the optimizer sees `(value + adder) * scaler` (instead of `ref`/`ref0`).
        scaler;
        /// Adder: see [`scaler`](Self::scaler).
        adder;
        /// ODE inputs fed by this state.
        targets;
        /// The value before any guess is set: 0, or the bound nearest to it.
        default_guess;
        /// How the optimizer sees the state's values.
        scaling;
        /// The bounds of element `e` at an interior node.
        bounds_of;
    }
    /// Fix the initial value of the elements flagged true (one flag per element), e.g.
    /// `&[true, false]` fixes the first entry of a 2-vector and leaves the second free.
    pub fn fix_initial_elements(mut self, fixed: &[bool]) -> Self {
        self.fix_initial_elements = Some(fixed.to_vec());
        self
    }
    /// Fix the final value of the elements flagged true (one flag per element).
    pub fn fix_final_elements(mut self, fixed: &[bool]) -> Self {
        self.fix_final_elements = Some(fixed.to_vec());
        self
    }
    /// Bounds at the first node only (every element), replacing the others there; not
    /// with `fix_initial`.
    pub fn initial_bounds(mut self, lower: f64, upper: f64) -> Self {
        self.initial_bounds = Some(ElementBounds::All(lower, upper));
        self
    }
    /// Bounds at the first node only, one pair per element.
    pub fn initial_bounds_per_element(mut self, lower: &[f64], upper: &[f64]) -> Self {
        self.initial_bounds = Some(ElementBounds::PerElement(lower.to_vec(), upper.to_vec()));
        self
    }
    /// Bounds at the last node only (every element), replacing the others there; not with
    /// `fix_final`.
    pub fn final_bounds(mut self, lower: f64, upper: f64) -> Self {
        self.final_bounds = Some(ElementBounds::All(lower, upper));
        self
    }
    /// Bounds at the last node only, one pair per element.
    pub fn final_bounds_per_element(mut self, lower: &[f64], upper: &[f64]) -> Self {
        self.final_bounds = Some(ElementBounds::PerElement(lower.to_vec(), upper.to_vec()));
        self
    }
    /// Defect scaling reference: the defects are divided by it.
    pub fn defect_ref(mut self, r: f64) -> Self {
        self.defect_ref = Some(r);
        self
    }
    /// Defect scaler: the defects are multiplied by it.
    pub fn defect_scaler(mut self, s: f64) -> Self {
        self.defect_scaler = Some(s);
        self
    }
    /// Take the initial value from a connection.
    pub fn input_initial(mut self, b: bool) -> Self {
        self.input_initial = b;
        self
    }
    /// Solve this state's values inside each segment by Newton from the segment's first
    /// (`Forward`) or last (`Backward`) value, whatever the grid says; `SolveSegments::Off`
    /// keeps it a design variable at every node even when the grid solves the others.
    ///
    /// ```
    /// use dymos::StateOptions;
    /// use dymos::grid::SolveSegments;
    /// let o = StateOptions::new("xdot").fix_initial(true).solve_segments(SolveSegments::Forward);
    /// assert_eq!(o.solve_segments, Some(SolveSegments::Forward));
    /// ```
    pub fn solve_segments(mut self, solve: SolveSegments) -> Self {
        self.solve_segments = Some(solve);
        self
    }
    /// The multiplier of the state's defects (and continuity constraints): `1 /
    /// defect_ref`, else `defect_scaler`, else the state's `scaler`, else `1 / ref`.
    pub(crate) fn defect_multiplier(&self) -> f64 {
        match (self.defect_ref, self.defect_scaler, self.scaler) {
            (Some(r), _, _) => 1.0 / r,
            (None, Some(s), _) => s,
            (None, None, Some(s)) => s,
            (None, None, None) => 1.0 / self.ref_,
        }
    }
    /// The multiplier of the state's continuity constraints: the state's `scaler`, else
    /// `1 / ref`.
    pub(crate) fn continuity_multiplier(&self) -> f64 {
        self.scaler.unwrap_or(1.0 / self.ref_)
    }
    /// Whether element `e` of the initial value is fixed.
    pub(crate) fn initial_fixed(&self, e: usize) -> bool {
        self.fix_initial
            || self
                .fix_initial_elements
                .as_ref()
                .is_some_and(|f| f.get(e).copied().unwrap_or(false))
    }
    /// Whether element `e` of the final value is fixed.
    pub(crate) fn final_fixed(&self, e: usize) -> bool {
        self.fix_final
            || self
                .fix_final_elements
                .as_ref()
                .is_some_and(|f| f.get(e).copied().unwrap_or(false))
    }
    /// Whether every element of the initial (`initial`) or final value is fixed.
    pub(crate) fn all_fixed(&self, initial: bool) -> bool {
        (0..self.size).all(|e| {
            if initial {
                self.initial_fixed(e)
            } else {
                self.final_fixed(e)
            }
        })
    }
}

/// The scaling of a variable given either `scaler`/`adder` (Dymos' alternative, used when
/// either is set) or `ref0`/`ref`.
pub(super) fn scaling_of(scaler: Option<f64>, adder: Option<f64>, ref0: f64, ref_: f64) -> Scaling {
    if scaler.is_some() || adder.is_some() {
        Scaling {
            scaler: scaler.unwrap_or(1.0),
            adder: adder.unwrap_or(0.0),
        }
    } else {
        Scaling::from_refs(ref0, ref_)
    }
}

/// 0 when it is within the bounds, else the nearest bound.
pub(super) fn default_guess(lower: f64, upper: f64) -> f64 {
    if lower > 0.0 {
        lower
    } else if upper < 0.0 {
        upper
    } else {
        0.0
    }
}
