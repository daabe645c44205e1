//! Options of a control: shape, units, bounds (everywhere or per element), scaling, fixed
//! ends, continuity across segment boundaries and the scaling of those constraints.

use super::setters::setters;

/// Options of a control.
///
/// The continuity constraints (value, rate, second rate) at segment boundaries are
/// multiplied by their `*_continuity_scaler` when given, else by the control's `scaler` or
/// `1 / ref`
/// (Dymos defaults to 1 there; with `ref = 1`, the default, both agree).
#[derive(Debug, Clone, PartialEq)]
pub struct ControlOptions {
    /// Per-node size (the product of `shape`).
    pub size: usize,
    /// Per-node shape (`[]` scalar, `[n]` vector, `[r, c]` matrix stored row-major).
    pub shape: Vec<usize>,
    /// Units.
    pub units: Option<String>,
    /// Optimized (true) or an input held at its value (false).
    pub opt: bool,
    /// Lower bound (every element).
    pub lower: f64,
    /// Upper bound (every element).
    pub upper: f64,
    /// Bounds per element, replacing `lower` and `upper`.
    pub bounds_per_element: Option<(Vec<f64>, Vec<f64>)>,
    /// Scaling reference.
    pub ref_: f64,
    /// Scaling offset (`ref0`). Default 0.
    pub ref0: f64,
    /// Scaler (`scaled = (value + adder) * scaler`), instead of `ref`/`ref0` (as in Dymos).
    pub scaler: Option<f64>,
    /// Adder (see `scaler`), instead of `ref`/`ref0`.
    pub adder: Option<f64>,
    /// Fix the initial value (to its guess).
    pub fix_initial: bool,
    /// Fix the final value (to its guess; Gauss-Lobatto only, where a control value sits
    /// at the last node).
    pub fix_final: bool,
    /// Value continuity at segment boundaries (default true).
    pub continuity: bool,
    /// Rate continuity at segment boundaries (default true).
    pub rate_continuity: bool,
    /// Second-rate continuity at segment boundaries (default false).
    pub rate2_continuity: bool,
    /// Multiplier of the value continuity constraints (default `1 / ref`).
    pub continuity_scaler: Option<f64>,
    /// Multiplier of the rate continuity constraints (default `1 / ref`).
    pub rate_continuity_scaler: Option<f64>,
    /// Multiplier of the second-rate continuity constraints (default `1 / ref`).
    pub rate2_continuity_scaler: Option<f64>,
    /// ODE inputs fed by the control (default its name).
    pub targets: Option<Vec<String>>,
    /// ODE inputs fed by the control's rate (default `<name>_rate`, if the ODE has it).
    pub rate_targets: Option<Vec<String>>,
}

impl Default for ControlOptions {
    fn default() -> Self {
        ControlOptions {
            size: 1,
            shape: Vec::new(),
            units: None,
            opt: true,
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            bounds_per_element: None,
            ref_: 1.0,
            ref0: 0.0,
            scaler: None,
            adder: None,
            fix_initial: false,
            fix_final: false,
            continuity: true,
            rate_continuity: true,
            rate2_continuity: false,
            continuity_scaler: None,
            rate_continuity_scaler: None,
            rate2_continuity_scaler: None,
            targets: None,
            rate_targets: None,
        }
    }
}

impl ControlOptions {
    /// A scalar optimized control with continuity and rate continuity.
    pub fn new() -> Self {
        Self::default()
    }
    setters! {
        /// Set the units.
        units;
        /// Bounds (every element).
        bounds;
        /// Bounds per element (as many as the control's size; infinities for none).
        bounds_per_element;
        /// Optimized or fixed.
        opt;
        /// Scaling reference.
        ref_;
        /// Scaling (`ref0`, `ref`).
        refs;
        /// Scaler: the optimizer sees `(value + adder) * scaler` (instead of `ref`/`ref0`);
        /// the continuity constraints are then multiplied by it unless they have their own.
        scaler;
        /// Adder: see [`scaler`](Self::scaler).
        adder;
        /// Per-node size (a vector control).
        size;
        /// Per-node shape, e.g. `&[2, 2]` for a matrix control (row-major: the ODE input has
        /// `r * c` entries per node and the timeseries columns are `u[0]`..`u[r*c-1]`).
        shape;
        /// Fix the initial value.
        fix_initial;
        /// Fix the final value (Gauss-Lobatto).
        fix_final;
        /// ODE inputs fed by the control.
        targets;
        /// ODE inputs fed by the control's rate.
        rate_targets;
        /// How the optimizer sees the control's values.
        scaling;
        /// The value before any guess is set: 0, or the bound nearest to it.
        default_guess;
        /// The bounds of element `e`.
        bounds_of;
    }
    /// Value and rate continuity.
    pub fn continuity(mut self, value: bool, rate: bool) -> Self {
        self.continuity = value;
        self.rate_continuity = rate;
        self
    }
    /// Multiplier of the value continuity constraints.
    pub fn continuity_scaler(mut self, s: f64) -> Self {
        self.continuity_scaler = Some(s);
        self
    }
    /// Multiplier of the rate continuity constraints.
    pub fn rate_continuity_scaler(mut self, s: f64) -> Self {
        self.rate_continuity_scaler = Some(s);
        self
    }
    /// Multiplier of the second-rate continuity constraints.
    pub fn rate2_continuity_scaler(mut self, s: f64) -> Self {
        self.rate2_continuity_scaler = Some(s);
        self
    }
    /// The default multiplier of the continuity constraints: `scaler`, else `1 / ref`.
    pub(crate) fn value_multiplier(&self) -> f64 {
        self.scaler.unwrap_or(1.0 / self.ref_)
    }
    /// Second-rate continuity at segment boundaries.
    pub fn rate2_continuity(mut self, b: bool) -> Self {
        self.rate2_continuity = b;
        self
    }
}
