//! Options of a parameter: a value that is the same at every node of a phase (or of every
//! phase of a trajectory), fixed or optimized.

use super::constraint::Scale;

/// Options of a parameter (a static value fed to every node).
///
/// A parameter feeds the ODE inputs of its name (or [`targets`](Self::targets)), and can be
/// constrained ([`Phase::add_boundary_constraint`](crate::Phase::add_boundary_constraint),
/// [`Phase::add_path_constraint`](crate::Phase::add_path_constraint)), be the objective,
/// be linked to another phase's variable, and be a state's rate source. Fixed by default;
/// [`opt`](Self::opt) makes it a design variable, with optional bounds and scaling.
///
/// ```
/// # use dymos::ParameterOptions;
/// // Optimized, no bounds, seen by the optimizer as (value - 100) / 900.
/// let p = ParameterOptions::new(&[500.0]).units("kg").opt(true).refs(100.0, 1000.0);
/// # let _ = p;
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ParameterOptions {
    /// Value (or guess when optimized).
    pub val: Vec<f64>,
    /// Units.
    pub units: Option<String>,
    /// Optimized (default false).
    pub opt: bool,
    /// Bounds when optimized (default none).
    pub bounds: (f64, f64),
    /// ODE inputs fed by the parameter (default its name).
    pub targets: Option<Vec<String>>,
    /// The value comes from a connection (a trajectory parameter or another system of the
    /// model) instead of the phase; `val` then only sizes it.
    pub connected: bool,
    pub(crate) scale: Scale,
    pub(crate) include_timeseries: bool,
    pub(crate) static_target: bool,
}

impl ParameterOptions {
    /// A fixed parameter with this value (its size is `val.len()`).
    pub fn new(val: &[f64]) -> Self {
        ParameterOptions {
            val: val.to_vec(),
            units: None,
            opt: false,
            bounds: (f64::NEG_INFINITY, f64::INFINITY),
            targets: None,
            connected: false,
            scale: Scale::default(),
            include_timeseries: false,
            static_target: false,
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
    /// Optimize it between bounds (the same as `opt(true).bounds(lower, upper)`).
    pub fn optimize(self, lower: f64, upper: f64) -> Self {
        self.opt(true).bounds(lower, upper)
    }
    /// Optimized (a design variable) or fixed at its value. Bounds are optional.
    pub fn opt(mut self, b: bool) -> Self {
        self.opt = b;
        self
    }
    /// Bounds when optimized (`-inf` / `inf` for none).
    pub fn bounds(mut self, lower: f64, upper: f64) -> Self {
        self.bounds = (lower, upper);
        self
    }
    /// Scale the design variable with `ref0` (seen by the optimizer as 0) and `ref` (seen
    /// as 1).
    pub fn refs(mut self, ref0: f64, ref_: f64) -> Self {
        self.scale = Scale::Refs { ref0, ref_ };
        self
    }
    /// Scale the design variable as `(value + adder) * scaler` (the alternative to
    /// [`refs`](Self::refs)).
    pub fn scaler(mut self, scaler: f64, adder: f64) -> Self {
        self.scale = Scale::Scaler { scaler, adder };
        self
    }
    /// Put the parameter in the timeseries: a column `<phase>.<name>` (`name[k]` for a
    /// vector) with the value repeated at every node. Off by default, as in Dymos 1.16
    /// (`timeseries_options['include_parameters'] = False`).
    pub fn include_timeseries(mut self, b: bool) -> Self {
        self.include_timeseries = b;
        self
    }
    /// Declare that the ODE inputs this parameter feeds have no node dimension (Dymos'
    /// `static_target`): they hold the value once, not once per node. Only an
    /// [`OdeModel`](crate::OdeModel) can have such inputs (declared with
    /// [`OdeModel::static_input`](crate::OdeModel::static_input)); an
    /// [`Ode`](crate::Ode) is written for one node, so every input it has is per node. A
    /// parameter feeding a static input is connected once whether or not this is set; setting
    /// it makes a per-node target an error instead of a silent broadcast.
    pub fn static_target(mut self, b: bool) -> Self {
        self.static_target = b;
        self
    }
    /// Why the options cannot be used (empty or NaN value, bad bounds, bad scaling).
    pub(crate) fn check(&self) -> Result<(), String> {
        if self.val.is_empty() {
            return Err(
                "has an empty value; give at least one entry (ParameterOptions::new(&[..]))".into(),
            );
        }
        if let Some(k) = self.val.iter().position(|v| !v.is_finite()) {
            return Err(format!(
                "has value {} at entry {k}; give a finite value (ParameterOptions::new)",
                self.val[k]
            ));
        }
        let (lo, hi) = self.bounds;
        if lo.is_nan() || hi.is_nan() {
            return Err(format!(
                "has a NaN bound ({lo}, {hi}); give a number or an infinity (ParameterOptions::bounds)"
            ));
        }
        if lo > hi {
            return Err(format!(
                "has lower bound {lo} > upper bound {hi}; swap them (ParameterOptions::bounds)"
            ));
        }
        self.scale
            .check("its scaling (ParameterOptions::refs / ParameterOptions::scaler)")
    }
    /// The design variable of an optimized parameter.
    pub(crate) fn design_var(&self) -> dymos_model::DesignVar {
        let s = self.scale.to_model();
        dymos_model::DesignVar::new()
            .bounds(self.bounds.0, self.bounds.1)
            .scaler(s.scaler, s.adder)
    }
}

impl<O: crate::ode_system::OdeSystem> super::Phase<O> {
    /// Check the parameters' options, and that static ODE inputs (no node dimension) are fed
    /// by parameters and per-node inputs are not claimed static.
    pub(super) fn validate_parameters(
        &self,
        sig: &crate::ode_system::OdeSignature,
    ) -> Result<(), crate::DymosError> {
        let err = |variable: &str, reason: String| crate::DymosError::Phase {
            phase: self.name.clone(),
            variable: variable.to_string(),
            reason,
        };
        let feeds = |own: &str, targets: &Option<Vec<String>>, inp: &str| {
            targets
                .as_ref()
                .map_or(own == inp, |t| t.iter().any(|x| x == inp))
        };
        for (n, o) in &self.params {
            o.check().map_err(|r| err(n, r))?;
            if o.static_target {
                for v in sig.inputs.iter().filter(|v| feeds(n, &o.targets, &v.name)) {
                    if !v.is_static {
                        return Err(err(
                            n,
                            format!(
                                "has static_target set but the ODE input '{}' it feeds has a value per node; declare that input with OdeModel::static_input, or drop static_target",
                                v.name
                            ),
                        ));
                    }
                }
            }
        }
        for v in sig.inputs.iter().filter(|v| v.is_static) {
            let by_state = self
                .states
                .iter()
                .find(|(s, o)| feeds(s, &o.targets, &v.name))
                .map(|s| &s.0);
            let by_control = self
                .controls
                .iter()
                .find(|(c, o)| feeds(c, &o.targets, &v.name))
                .map(|c| &c.0);
            if let Some(s) = by_state.or(by_control) {
                return Err(err(
                    s,
                    format!(
                        "feeds the static ODE input '{}' (one value, no node dimension), but it varies along the phase; feed that input from a parameter, or declare it per node (OdeModel::input)",
                        v.name
                    ),
                ));
            }
        }
        Ok(())
    }
}
