//! A phase: time, states, controls and parameters of one continuous arc, its ODE, its grid
//! and transcription, and its constraints and objective.

mod common;
mod constraint;
mod constraints;
mod gauss_lobatto;
mod layout;
mod options;
mod parameter;
mod polynomial;
mod radau;

pub use constraint::{Bound, Loc, ObjectiveOptions};
pub(crate) use constraint::{BoundaryCon, PhaseObjective};
pub use layout::PhaseLayout;
pub use options::{ControlOptions, StateOptions, TimeOptions};
pub use parameter::ParameterOptions;
pub(crate) use polynomial::PolyLayout;
pub use polynomial::PolynomialControlOptions;

use crate::error::DymosError;
use crate::grid::{GridSpec, Transcription};
use crate::ode_system::{OdeSignature, OdeSystem};
use dymos_model::{Constraint, DesignVar, Group, Objective};

/// One phase of a trajectory, with its ODE (an [`Ode`](crate::Ode) or an
/// [`OdeModel`](crate::OdeModel)).
///
/// ```
/// # use dymos::{Ode, Phase, StateOptions, ControlOptions, Bound, Loc};
/// # use dymos::grid::{GridSpec, Transcription};
/// # use dymos_model::{AdSetup, AdVals, AdValsMut, Scalar};
/// # #[derive(Clone)] struct Rhs;
/// # impl Ode for Rhs {
/// #     fn setup(&self, s: &mut AdSetup) { s.add_input("u", 1); s.add_output("xdot", 1); }
/// #     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) { o.set("xdot", i.scalar("u")); }
/// # }
/// let mut p = Phase::new("phase0", Rhs, GridSpec::new(Transcription::Radau, 5, 3));
/// p.add_state("x", StateOptions::new("xdot").fix_initial(true));
/// p.add_control("u", ControlOptions::new().bounds(-1.0, 1.0));
/// p.add_objective("x", Loc::Final, -1.0);
/// ```
#[derive(Clone)]
pub struct Phase<O: OdeSystem> {
    pub(crate) name: String,
    pub(crate) ode: O,
    pub(crate) grid: GridSpec,
    pub(crate) time: TimeOptions,
    pub(crate) states: Vec<(String, StateOptions)>,
    pub(crate) controls: Vec<(String, ControlOptions)>,
    pub(crate) params: Vec<(String, ParameterOptions)>,
    pub(crate) boundary: Vec<BoundaryCon>,
    pub(crate) path: Vec<(String, Bound)>,
    /// Every `add_objective` call (more than one is refused at transcription).
    pub(crate) objective: Vec<PhaseObjective>,
    pub(crate) polynomial_controls: Vec<(String, PolynomialControlOptions)>,
    /// Guesses set on the phase, applied when the problem is set up.
    pub(crate) guesses: Vec<(String, crate::guess::Guess)>,
    /// Initial time and duration guessed on the phase.
    pub(crate) time_guess: Option<(f64, f64)>,
}

/// What a transcribed phase contributes to the problem (names relative to the phase group).
pub(crate) struct Transcribed {
    pub group: Group,
    pub dvs: Vec<(String, DesignVar)>,
    pub cons: Vec<(String, Constraint)>,
    pub objective: Option<(String, Objective)>,
    /// The objective as the user named it (for messages).
    pub objective_label: Option<String>,
    pub layout: PhaseLayout,
}

impl<O: OdeSystem> Phase<O> {
    /// A phase named `name` with this ODE and grid.
    pub fn new(name: &str, ode: O, grid: GridSpec) -> Self {
        Phase {
            name: name.into(),
            ode,
            grid,
            time: TimeOptions::default(),
            states: Vec::new(),
            controls: Vec::new(),
            params: Vec::new(),
            boundary: Vec::new(),
            path: Vec::new(),
            objective: Vec::new(),
            polynomial_controls: Vec::new(),
            guesses: Vec::new(),
            time_guess: None,
        }
    }
    /// Set the time options.
    pub fn set_time_options(&mut self, t: TimeOptions) -> &mut Self {
        self.time = t;
        self
    }
    /// Add a state.
    pub fn add_state(&mut self, name: &str, o: StateOptions) -> &mut Self {
        self.states.push((name.into(), o));
        self
    }
    /// Add a control.
    pub fn add_control(&mut self, name: &str, o: ControlOptions) -> &mut Self {
        self.controls.push((name.into(), o));
        self
    }
    /// Add a parameter.
    pub fn add_parameter(&mut self, name: &str, o: ParameterOptions) -> &mut Self {
        self.params.push((name.into(), o));
        self
    }
    /// Constrain a state, control, control rate, parameter, ODE output or `time` at the
    /// initial or final node. `index` picks one entry of a shaped variable (the same as
    /// [`Bound::indices`] with one index; give one or the other); the bound's scaling and
    /// [`linear`](Bound::linear) flag apply.
    pub fn add_boundary_constraint(
        &mut self,
        name: &str,
        loc: Loc,
        bound: Bound,
        index: Option<usize>,
    ) -> &mut Self {
        self.boundary.push(BoundaryCon {
            name: name.into(),
            loc,
            bound,
            index,
        });
        self
    }
    /// Constrain a state, control, control rate, parameter or ODE output at every node
    /// ([`Bound::indices`] picks entries of a shaped variable at each node). A parameter is
    /// the same at every node, so it is constrained once.
    pub fn add_path_constraint(&mut self, name: &str, bound: Bound) -> &mut Self {
        self.path.push((name.into(), bound));
        self
    }
    /// Minimize `scaler * value` of a state, control, parameter, ODE output or `time` at
    /// `loc` (a negative scaler maximizes); entry 0 of a shaped variable. A phase (and a
    /// problem) has one objective: a second call is refused when the problem is built, with
    /// both named.
    pub fn add_objective(&mut self, name: &str, loc: Loc, scaler: f64) -> &mut Self {
        self.add_objective_with(name, loc, ObjectiveOptions::new().scaler(scaler, 0.0))
    }
    /// Minimize an entry of a variable at `loc`, with the entry and scaling of `opts`
    /// (Dymos' `index`, `ref`, `ref0`, `scaler`, `adder`).
    pub fn add_objective_with(
        &mut self,
        name: &str,
        loc: Loc,
        opts: ObjectiveOptions,
    ) -> &mut Self {
        self.objective.push(PhaseObjective {
            name: name.into(),
            loc,
            opts,
        });
        self
    }
    /// A state's options, to change them after [`add_state`](Self::add_state).
    pub fn state_mut(&mut self, name: &str) -> Option<&mut StateOptions> {
        self.states
            .iter_mut()
            .find(|s| s.0 == name)
            .map(|s| &mut s.1)
    }
    /// A control's options, to change them after [`add_control`](Self::add_control).
    pub fn control_mut(&mut self, name: &str) -> Option<&mut ControlOptions> {
        self.controls
            .iter_mut()
            .find(|c| c.0 == name)
            .map(|c| &mut c.1)
    }
    /// The phase's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The phase's grid.
    pub fn grid(&self) -> &GridSpec {
        &self.grid
    }
    /// Replace the phase's grid (takes effect at the next transcription).
    pub fn set_grid(&mut self, grid: GridSpec) -> &mut Self {
        self.grid = grid;
        self
    }

    /// Take a trajectory parameter: connect the phase's parameter of that name, or declare
    /// one when the ODE has an input of that name. Whether the phase uses it.
    pub(crate) fn take_parameter(&mut self, name: &str, opts: &ParameterOptions) -> bool {
        if let Some((_, o)) = self.params.iter_mut().find(|(p, _)| p == name) {
            o.connected = true;
            o.opt = false;
            o.include_timeseries |= opts.include_timeseries;
            o.static_target |= opts.static_target;
            if o.units.is_none() {
                o.units = opts.units.clone();
            }
            if o.val.len() != opts.val.len() {
                // The size check in `validate` reports the mismatch with the ODE input.
                o.val = opts.val.clone();
            }
            return true;
        }
        let taken = self.states.iter().any(|(s, _)| s == name)
            || self.controls.iter().any(|(c, _)| c == name)
            || self.polynomial_controls.iter().any(|(c, _)| c == name);
        let sig = self.ode.ode_signature();
        // An ODE input, a rate source, or a constrained / objective name that is no ODE output.
        let used = sig.inputs.iter().any(|v| v.name == name)
            || self.states.iter().any(|(_, o)| o.rate_source == name)
            || (self.refers_to(name) && sig.output(name).is_none());
        if used && !taken {
            // The trajectory's design variable carries the bounds and scaling.
            let mut o = opts.clone();
            o.connected = true;
            o.opt = false;
            o.bounds = (f64::NEG_INFINITY, f64::INFINITY);
            o.scale = constraint::Scale::default();
            self.params.push((name.into(), o));
            return true;
        }
        false
    }

    /// Whether a constraint or the objective refers to `name`.
    pub(crate) fn refers_to(&self, name: &str) -> bool {
        self.boundary.iter().any(|b| b.name == name)
            || self.path.iter().any(|(p, _)| p == name)
            || self.objective.iter().any(|o| o.name == name)
    }

    /// Check the phase's declarations against its ODE.
    fn validate(&self, sig: &OdeSignature) -> Result<(), DymosError> {
        let err = |variable: &str, reason: String| DymosError::Phase {
            phase: self.name.clone(),
            variable: variable.to_string(),
            reason,
        };
        let mut names: Vec<&str> = vec!["time"];
        for n in self
            .states
            .iter()
            .map(|s| &s.0)
            .chain(self.controls.iter().map(|c| &c.0))
            .chain(self.params.iter().map(|p| &p.0))
            .chain(self.polynomial_controls.iter().map(|c| &c.0))
        {
            if names.contains(&n.as_str()) {
                return Err(err(
                    n,
                    "is declared twice (as state, control, parameter or 'time'); rename one".into(),
                ));
            }
            names.push(n);
        }
        for (n, s) in &self.states {
            if s.size == 0 {
                return Err(err(n, "has size 0; give a size of at least 1".into()));
            }
            if s.lower > s.upper {
                return Err(err(
                    n,
                    format!(
                        "has lower bound {} > upper bound {}; swap them",
                        s.lower, s.upper
                    ),
                ));
            }
            let rs = &s.rate_source;
            let ok = sig
                .outputs
                .iter()
                .any(|o| &o.name == rs && o.size == s.size)
                || self.states.iter().any(|(m, o)| m == rs && o.size == s.size)
                || self
                    .controls
                    .iter()
                    .any(|(m, o)| m == rs && o.size == s.size)
                || self
                    .params
                    .iter()
                    .any(|(m, o)| m == rs && o.val.len() == s.size)
                || (rs == "time" && s.size == 1)
                || polynomial::rate_source(self, rs, s.size).is_some();
            if !ok {
                let outs: Vec<&str> = sig.outputs.iter().map(|o| o.name.as_str()).collect();
                return Err(err(
                    n,
                    format!(
                        "rate source '{rs}' is not an ODE output, state, control, parameter or 'time' of size {} (ODE outputs: {})",
                        s.size,
                        outs.join(", ")
                    ),
                ));
            }
        }
        for (n, c) in &self.controls {
            if c.size == 0 {
                return Err(err(n, "has size 0; give a size of at least 1".into()));
            }
            if c.lower > c.upper {
                return Err(err(
                    n,
                    format!(
                        "has lower bound {} > upper bound {}; swap them",
                        c.lower, c.upper
                    ),
                ));
            }
        }
        for v in &sig.inputs {
            let (inp, size) = (&v.name, &v.size);
            let fed =
                |targets: &Option<Vec<String>>| targets.as_ref().is_some_and(|t| t.contains(inp));
            let known = names.contains(&inp.as_str())
                || self.controls.iter().any(|(c, o)| {
                    inp == &format!("{c}_rate")
                        || inp == &format!("{c}_rate2")
                        || fed(&o.targets)
                        || fed(&o.rate_targets)
                })
                || self.states.iter().any(|(_, o)| fed(&o.targets))
                || self.params.iter().any(|(_, o)| fed(&o.targets))
                || inp == &self.time.target
                || polynomial::ode_source(self, inp).is_some();
            if !known {
                return Err(err(inp, "is an ODE input that is not a state, control, control rate, parameter or time; add a parameter of that name".into()));
            }
            let feeds = |own: &str, targets: &Option<Vec<String>>| {
                targets.as_ref().map_or(own == inp, |t| t.contains(inp))
            };
            let sizes = self
                .states
                .iter()
                .filter(|(n, o)| feeds(n, &o.targets))
                .map(|(n, o)| (n.as_str(), o.size))
                .chain(
                    self.controls
                        .iter()
                        .filter(|(n, o)| feeds(n, &o.targets))
                        .map(|(n, o)| (n.as_str(), o.size)),
                )
                .chain(
                    self.params
                        .iter()
                        .filter(|(n, o)| feeds(n, &o.targets))
                        .map(|(n, o)| (n.as_str(), o.val.len())),
                );
            for (n, sz) in sizes {
                if sz != *size {
                    return Err(err(
                        n,
                        format!(
                            "has size {sz} but the ODE input '{inp}' it feeds has size {size} per node; make the shapes agree"
                        ),
                    ));
                }
            }
        }
        self.validate_parameters(sig)?;
        let (lo, hi) = self.time.duration_bounds;
        if lo > hi {
            return Err(err(
                "time",
                format!("duration bounds ({lo}, {hi}) have lower > upper; swap them"),
            ));
        }
        Ok(())
    }

    /// Turn the phase into model systems, design variables and constraints.
    pub(crate) fn transcribe(&self) -> Result<Transcribed, DymosError> {
        let sig = self.ode.ode_signature();
        self.validate(&sig)?;
        self.validate_polynomial_controls(&sig)?;
        self.check_guesses()?;
        let grid = self.grid.build().map_err(|e| DymosError::Grid {
            phase: self.name.clone(),
            source: e,
        })?;
        match grid.transcription() {
            Transcription::Radau => radau::transcribe(self, &sig, grid),
            Transcription::GaussLobatto => gauss_lobatto::transcribe(self, &sig, grid),
        }
    }
}
