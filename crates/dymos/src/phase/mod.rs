//! A phase: time, states, controls and parameters of one continuous arc, its ODE, its grid
//! and transcription, and its constraints and objective. The user's side (options,
//! validation, the builder calls) lives here; how the phase becomes model systems is
//! `crate::transcription`, one file per method.
//!
//! | file | concept |
//! |---|---|
//! | `state_options`, `control_options`, `time_options`, `parameter` | the options a user sets |
//! | `polynomial` | polynomial controls: options and their interpolation systems |
//! | `constraint`, `constraints` | bounds, boundary and path constraints, the objective |
//! | `balance` | boundary balances (an event ends the phase) |
//! | `expressions`, `expression_*` | quantities given as `name = expression` |
//! | `states`, `controls` | state and control design values, as every transcription adds them |
//! | `setters` | the chaining setters the state, control and polynomial-control options share |
//! | `validate` | the checks before transcription |
//! | `layout` | where a transcribed phase keeps its values (for guesses and timeseries) |

mod balance;
mod constraint;
mod constraints;
mod control_options;
pub(crate) mod controls;
mod expression_error;
pub(crate) mod expression_nodes;
mod expression_program;
mod expressions;
pub(crate) mod layout;
mod parameter;
mod phase_solver;
pub(crate) mod polynomial;
mod setters;
mod state_options;
pub(crate) mod states;
mod time_options;
mod validate;

pub use balance::BoundaryBalance;
pub use constraint::{Bound, Loc, ObjectiveOptions};
pub(crate) use constraint::{BoundaryCon, PhaseObjective};
pub use control_options::ControlOptions;
pub use expression_error::ExpressionProblem;
pub(crate) use expression_error::nearest;
pub use expressions::split_equation;
pub use layout::PhaseLayout;
pub use parameter::ParameterOptions;
pub(crate) use polynomial::PolyLayout;
pub use polynomial::PolynomialControlOptions;
pub use state_options::{ElementBounds, StateOptions};
pub use time_options::TimeOptions;

use crate::error::DymosError;
use crate::grid::GridSpec;
use crate::ode_system::OdeSystem;
pub(crate) use crate::transcription::Transcribed;

/// One phase of a trajectory, with its ODE (an [`Ode`](crate::Ode) or an
/// [`OdeModel`](crate::OdeModel)).
///
/// ```
/// # use dymos::{Ode, Phase, StateOptions, ControlOptions, Bound, Loc};
/// # use dymos::grid::{GridSpec, Transcription};
/// # use dymos_model::{AdSetup, AdVals, AdValsMut, Scalar};
/// # #[derive(Clone)] struct Rhs;
/// # impl Ode for Rhs {
/// #     fn setup(&mut self, s: &mut AdSetup) { s.add_input("u", 1); s.add_output("xdot", 1); }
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
    /// Quantities given as `name = expression`, and plain timeseries outputs.
    pub(crate) exprs: expressions::PhaseExprs,
    /// Boundary balances (`add_boundary_balance`), solved by Newton on the phase's group.
    pub(crate) balances: Vec<BoundaryBalance>,
}

impl<O: OdeSystem> Phase<O> {
    /// A phase named `name` with this ODE and grid (a [`GridSpec`], or an explicit-shooting
    /// grid from [`GridSpec::explicit_shooting`]).
    pub fn new(name: &str, ode: O, grid: impl Into<GridSpec>) -> Self {
        Phase {
            name: name.into(),
            ode,
            grid: grid.into(),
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
            exprs: expressions::PhaseExprs::default(),
            balances: Vec::new(),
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
    ///
    /// `name` may be an equation `"r = sqrt(x**2 + y**2)"`: it defines the quantity `r`,
    /// computed from the phase's variables, and constrains it (as Dymos does; see
    /// [`add_timeseries_output`](Self::add_timeseries_output) for what an expression reads).
    ///
    /// ```
    /// # use dymos::{Bound, Loc};
    /// # fn f<O: dymos::OdeSystem>(p: &mut dymos::Phase<O>) {
    /// // End on the circle of radius sqrt(125) about the origin.
    /// p.add_boundary_constraint("r = sqrt(x**2 + y**2)", Loc::Final, Bound::equals(125f64.sqrt()), None);
    /// # }
    /// ```
    pub fn add_boundary_constraint(
        &mut self,
        name: &str,
        loc: Loc,
        bound: Bound,
        index: Option<usize>,
    ) -> &mut Self {
        let name = self.exprs.register(name, None, "add_boundary_constraint");
        self.boundary.push(BoundaryCon {
            name,
            loc,
            bound,
            index,
        });
        self
    }
    /// Constrain a state, control, control rate, parameter or ODE output at every node
    /// ([`Bound::indices`] picks entries of a shaped variable at each node). A parameter is
    /// the same at every node, so it is constrained once.
    ///
    /// `name` may be an equation `"q = 0.5 * rho * v**2"`: it defines the quantity `q` at
    /// every node and bounds it there (as Dymos does; see
    /// [`add_timeseries_output`](Self::add_timeseries_output) for what an expression reads).
    ///
    /// ```
    /// # use dymos::Bound;
    /// # fn f<O: dymos::OdeSystem>(p: &mut dymos::Phase<O>) {
    /// p.add_path_constraint("q = 0.5 * rho * v**2", Bound::upper(5e4));
    /// # }
    /// ```
    pub fn add_path_constraint(&mut self, name: &str, bound: Bound) -> &mut Self {
        let name = self.exprs.register(name, None, "add_path_constraint");
        self.path.push((name, bound));
        self
    }
    /// Minimize `scaler * value` of a state, control, parameter, ODE output or `time` at
    /// `loc` (a negative scaler maximizes); entry 0 of a shaped variable. A phase (and a
    /// problem) has one objective: a second call is refused when the problem is built, with
    /// both named. `name` may be an equation `"cost = time + 0.1 * x"` (a quantity
    /// computed from the phase's variables, as in Dymos; see
    /// [`add_timeseries_output`](Self::add_timeseries_output)).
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
        let name = self.exprs.register(name, None, "add_objective");
        self.objective.push(PhaseObjective { name, loc, opts });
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
    pub fn set_grid(&mut self, grid: impl Into<GridSpec>) -> &mut Self {
        self.grid = grid.into();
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
        // A panicking setup is reported when the phase is transcribed.
        let Ok(sig) = self.signature() else {
            return false;
        };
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

    /// The ODE's declared variables; a panic in the user's `setup` is an error naming the
    /// phase (as one in `compute` is), not an unwind out of the problem's constructor.
    fn signature(&self) -> Result<crate::ode_system::OdeSignature, DymosError> {
        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.ode.ode_signature())).map_err(
            |p| DymosError::OdeSetupPanicked {
                phase: self.name.clone(),
                message: p
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| p.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "(a panic without a message)".into()),
            },
        )
    }

    /// Whether a constraint, the objective or an expression refers to `name`.
    pub(crate) fn refers_to(&self, name: &str) -> bool {
        self.boundary.iter().any(|b| b.name == name)
            || self.path.iter().any(|(p, _)| p == name)
            || self.objective.iter().any(|o| o.name == name)
            || self.exprs.reads(name)
    }

    /// The sizes the memory estimate needs ([`crate::memory`]), from the grid and the
    /// ODE's signature only: nothing large is allocated.
    pub(crate) fn memory_size(&self) -> Result<crate::memory::PhaseSize, DymosError> {
        let sig = self.ode.ode_signature();
        let grid = self.grid.build().map_err(|e| DymosError::Grid {
            phase: self.name.clone(),
            source: e,
        })?;
        let orders = grid.orders();
        let node_order = (0..grid.num_segments())
            .map(|s| grid.segment_nodes(s).len() * (orders[s] + 1))
            .sum();
        let (lo, hi) = orders
            .iter()
            .fold((usize::MAX, 0), |(a, b), &k| (a.min(k), b.max(k)));
        let order = if lo == hi {
            format!("order {lo}")
        } else {
            format!("orders {lo} to {hi}")
        };
        let total = |v: &[crate::OdeVar]| v.iter().map(|x| x.size).sum();
        Ok(crate::memory::PhaseSize {
            phase: self.name.clone(),
            grid: format!(
                "{}, {} segments x {order}",
                grid.transcription().name(),
                grid.num_segments()
            ),
            nodes: grid.num_nodes(),
            node_order,
            state_inputs: grid.num_state_inputs(),
            control_inputs: grid.num_control_inputs(),
            s: self.states.iter().map(|(_, o)| o.size).sum(),
            c: self.controls.iter().map(|(_, o)| o.size).sum(),
            q: total(&sig.inputs),
            r: total(&sig.outputs),
        })
    }

    /// Turn the phase into model systems, design variables and constraints, by the
    /// method of its grid (`crate::transcription`).
    pub(crate) fn transcribe(&self) -> Result<Transcribed, DymosError> {
        self.ode
            .check_setup()
            .map_err(|reason| DymosError::OdeSetup {
                phase: self.name.clone(),
                reason,
            })?;
        let sig = self.signature()?;
        self.validate(&sig)?;
        self.validate_polynomial_controls(&sig)?;
        self.check_guesses()?;
        crate::transcription::solve_segments::check(self)?;
        let grid = self.grid.build().map_err(|e| DymosError::Grid {
            phase: self.name.clone(),
            source: e,
        })?;
        self.check_balances(grid.transcription())?;
        crate::transcription::transcribe(self, &sig, grid)
    }
}
