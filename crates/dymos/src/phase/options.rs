//! Options of a phase's time, states and controls (parameters: `parameter.rs`;
//! constraints: `constraint.rs`).

/// Time options of a phase.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeOptions {
    /// Fix the initial time (default true).
    pub fix_initial: bool,
    /// Fix the duration (default false).
    pub fix_duration: bool,
    /// Initial time value (guess or fixed value).
    pub initial: f64,
    /// Duration value (guess or fixed value).
    pub duration: f64,
    /// Bounds of the initial time when it is optimized.
    pub initial_bounds: (f64, f64),
    /// Bounds of the duration when it is optimized.
    pub duration_bounds: (f64, f64),
    /// Scaling reference of the duration (`ref`), default 1.
    pub duration_ref: f64,
    /// Units of time (default `s`).
    pub units: Option<String>,
    /// ODE input that receives time (default `time`, if the ODE has it).
    pub target: String,
    /// The initial time comes from a connection (`tin.val` of the phase), e.g. the end of
    /// the previous phase; it is then not a design variable.
    pub input_initial: bool,
}

impl Default for TimeOptions {
    fn default() -> Self {
        TimeOptions {
            fix_initial: true,
            fix_duration: false,
            initial: 0.0,
            duration: 1.0,
            initial_bounds: (f64::NEG_INFINITY, f64::INFINITY),
            duration_bounds: (f64::NEG_INFINITY, f64::INFINITY),
            duration_ref: 1.0,
            units: Some("s".into()),
            target: "time".into(),
            input_initial: false,
        }
    }
}

/// Options of a state.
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
    /// Fix the initial value (to its guess).
    pub fix_initial: bool,
    /// Fix the final value (to its guess).
    pub fix_final: bool,
    /// Lower bound at every node.
    pub lower: f64,
    /// Upper bound at every node.
    pub upper: f64,
    /// Scaling reference (`ref`): design values are divided by it. Default 1.
    pub ref_: f64,
    /// Scaling offset (`ref0`). Default 0.
    pub ref0: f64,
    /// Defect scaling reference (default: `ref_`).
    pub defect_ref: Option<f64>,
    /// ODE inputs that receive the state (default: the state's name, if the ODE has it).
    pub targets: Option<Vec<String>>,
    /// The initial value comes from a connection (`sx_<name>.initial` of the phase), e.g.
    /// the end of the previous phase; it is then not a design variable.
    pub input_initial: bool,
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
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            ref_: 1.0,
            ref0: 0.0,
            defect_ref: None,
            targets: None,
            input_initial: false,
        }
    }
    /// Set the units.
    pub fn units(mut self, u: &str) -> Self {
        self.units = Some(u.into());
        self
    }
    /// Set the per-node size (a vector state).
    pub fn size(mut self, n: usize) -> Self {
        self.size = n;
        self.shape = vec![n];
        self
    }
    /// Set the per-node shape, e.g. `&[3, 3]` for a matrix state (row-major; the ODE sees
    /// `r * c` entries per node).
    pub fn shape(mut self, shape: &[usize]) -> Self {
        self.size = shape.iter().product();
        self.shape = shape.to_vec();
        self
    }
    /// Fix the initial value.
    pub fn fix_initial(mut self, b: bool) -> Self {
        self.fix_initial = b;
        self
    }
    /// Fix the final value.
    pub fn fix_final(mut self, b: bool) -> Self {
        self.fix_final = b;
        self
    }
    /// Bounds at every node.
    pub fn bounds(mut self, lower: f64, upper: f64) -> Self {
        self.lower = lower;
        self.upper = upper;
        self
    }
    /// Scaling (`ref0`, `ref`).
    pub fn refs(mut self, ref0: f64, ref_: f64) -> Self {
        self.ref0 = ref0;
        self.ref_ = ref_;
        self
    }
    /// Defect scaling.
    pub fn defect_ref(mut self, r: f64) -> Self {
        self.defect_ref = Some(r);
        self
    }
    /// ODE inputs fed by this state.
    pub fn targets(mut self, t: &[&str]) -> Self {
        self.targets = Some(t.iter().map(|s| s.to_string()).collect());
        self
    }
    /// Take the initial value from a connection.
    pub fn input_initial(mut self, b: bool) -> Self {
        self.input_initial = b;
        self
    }
    /// The value before any guess is set: 0, or the bound nearest to it.
    pub(crate) fn default_guess(&self) -> f64 {
        default_guess(self.lower, self.upper)
    }
}

/// 0 when it is within the bounds, else the nearest bound.
fn default_guess(lower: f64, upper: f64) -> f64 {
    if lower > 0.0 {
        lower
    } else if upper < 0.0 {
        upper
    } else {
        0.0
    }
}

/// Options of a control.
#[derive(Debug, Clone, PartialEq)]
pub struct ControlOptions {
    /// Per-node size.
    pub size: usize,
    /// Units.
    pub units: Option<String>,
    /// Optimized (true) or an input held at its value (false).
    pub opt: bool,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Scaling reference.
    pub ref_: f64,
    /// Scaling offset (`ref0`). Default 0.
    pub ref0: f64,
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
    /// ODE inputs fed by the control (default its name).
    pub targets: Option<Vec<String>>,
    /// ODE inputs fed by the control's rate (default `<name>_rate`, if the ODE has it).
    pub rate_targets: Option<Vec<String>>,
}

impl Default for ControlOptions {
    fn default() -> Self {
        ControlOptions {
            size: 1,
            units: None,
            opt: true,
            lower: f64::NEG_INFINITY,
            upper: f64::INFINITY,
            ref_: 1.0,
            ref0: 0.0,
            fix_initial: false,
            fix_final: false,
            continuity: true,
            rate_continuity: true,
            rate2_continuity: false,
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
    /// Set the units.
    pub fn units(mut self, u: &str) -> Self {
        self.units = Some(u.into());
        self
    }
    /// Bounds.
    pub fn bounds(mut self, lower: f64, upper: f64) -> Self {
        self.lower = lower;
        self.upper = upper;
        self
    }
    /// Optimized or fixed.
    pub fn opt(mut self, b: bool) -> Self {
        self.opt = b;
        self
    }
    /// Value and rate continuity.
    pub fn continuity(mut self, value: bool, rate: bool) -> Self {
        self.continuity = value;
        self.rate_continuity = rate;
        self
    }
    /// Scaling reference.
    pub fn ref_(mut self, r: f64) -> Self {
        self.ref_ = r;
        self
    }
    /// Scaling (`ref0`, `ref`).
    pub fn refs(mut self, ref0: f64, ref_: f64) -> Self {
        self.ref0 = ref0;
        self.ref_ = ref_;
        self
    }
    /// Per-node size (a vector control).
    pub fn size(mut self, n: usize) -> Self {
        self.size = n;
        self
    }
    /// Fix the initial value.
    pub fn fix_initial(mut self, b: bool) -> Self {
        self.fix_initial = b;
        self
    }
    /// Fix the final value (Gauss-Lobatto).
    pub fn fix_final(mut self, b: bool) -> Self {
        self.fix_final = b;
        self
    }
    /// Second-rate continuity at segment boundaries.
    pub fn rate2_continuity(mut self, b: bool) -> Self {
        self.rate2_continuity = b;
        self
    }
    /// ODE inputs fed by the control.
    pub fn targets(mut self, t: &[&str]) -> Self {
        self.targets = Some(t.iter().map(|s| s.to_string()).collect());
        self
    }
    /// ODE inputs fed by the control's rate.
    pub fn rate_targets(mut self, t: &[&str]) -> Self {
        self.rate_targets = Some(t.iter().map(|s| s.to_string()).collect());
        self
    }
    /// The value before any guess is set: 0, or the bound nearest to it.
    pub(crate) fn default_guess(&self) -> f64 {
        default_guess(self.lower, self.upper)
    }
}
