//! Options of a phase's parameters, and its constraints.

/// Options of a parameter (a static value fed to every node).
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterOptions {
    /// Value (or guess when optimized).
    pub val: Vec<f64>,
    /// Units.
    pub units: Option<String>,
    /// Optimized (default false).
    pub opt: bool,
    /// Bounds when optimized.
    pub bounds: (f64, f64),
    /// ODE inputs fed by the parameter (default its name).
    pub targets: Option<Vec<String>>,
    /// The value comes from a connection (a trajectory parameter or another system of the
    /// model) instead of the phase; `val` then only sizes it.
    pub connected: bool,
}

impl ParameterOptions {
    /// A fixed parameter with this value.
    pub fn new(val: &[f64]) -> Self {
        ParameterOptions {
            val: val.to_vec(),
            units: None,
            opt: false,
            bounds: (f64::NEG_INFINITY, f64::INFINITY),
            targets: None,
            connected: false,
        }
    }
    /// Take the value from a connection (see [`connected`](Self::connected)).
    pub fn connected(mut self) -> Self {
        self.connected = true;
        self
    }
    /// Set the units.
    pub fn units(mut self, u: &str) -> Self {
        self.units = Some(u.into());
        self
    }
    /// ODE inputs fed by the parameter.
    pub fn targets(mut self, t: &[&str]) -> Self {
        self.targets = Some(t.iter().map(|s| s.to_string()).collect());
        self
    }
    /// Optimize it between bounds.
    pub fn optimize(mut self, lower: f64, upper: f64) -> Self {
        self.opt = true;
        self.bounds = (lower, upper);
        self
    }
}

/// Where a boundary constraint or objective applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Loc {
    /// The phase's first node.
    Initial,
    /// The phase's last node.
    Final,
}

/// A bound: lower, upper, or equals.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bound {
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Scaling reference for the constraint (default 1).
    pub ref_: f64,
}

impl Bound {
    /// `value == v`.
    pub fn equals(v: f64) -> Self {
        Bound {
            lower: v,
            upper: v,
            ref_: 1.0,
        }
    }
    /// `lower <= value <= upper`.
    pub fn between(lower: f64, upper: f64) -> Self {
        Bound {
            lower,
            upper,
            ref_: 1.0,
        }
    }
    /// `value >= lower`.
    pub fn lower(lower: f64) -> Self {
        Bound {
            lower,
            upper: f64::INFINITY,
            ref_: 1.0,
        }
    }
    /// `value <= upper`.
    pub fn upper(upper: f64) -> Self {
        Bound {
            lower: f64::NEG_INFINITY,
            upper,
            ref_: 1.0,
        }
    }
    /// Scale by `ref_`.
    pub fn scaled(mut self, ref_: f64) -> Self {
        self.ref_ = ref_;
        self
    }
}
