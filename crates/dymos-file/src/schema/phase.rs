//! The keys of a `[[phase]]` table: grid, time, ODE, states, controls, polynomial
//! controls, parameters and constraints. Names follow Dymos' options (`fix_initial`,
//! `rate_source`, `ref`, `defect_ref`, `continuity`, `opt`, `static_target`, ...); every
//! table refuses keys it does not know (`deny_unknown_fields`), so a misspelt option is an
//! error, never silently ignored. `docs/problem-files.md` documents each key.

use crate::flex::{BoolOrVec, NumOrVec, OneOrMany, OrTable, Ordered};
use serde::Deserialize;

/// The collocation scheme (`transcription = "radau"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "kebab-case")]
pub(crate) enum Method {
    /// Dymos' `Radau` pseudospectral transcription.
    #[default]
    Radau,
    /// Dymos' `GaussLobatto` transcription.
    GaussLobatto,
    /// Multiple explicit shooting with a fixed-step Runge-Kutta method (`steps`, `method`).
    ExplicitShooting,
    /// Dymos' `Birkhoff` transcription: `segments` (default 1) segments of `nodes` LGL or CGL
    /// nodes each (`grid_type`).
    Birkhoff,
    /// Dymos' `PicardShooting`: `segments` segments of `nodes_per_seg` nodes (`grid_type`),
    /// solved `solve_segments = "forward"` or `"backward"`.
    PicardShooting,
}

/// The node family of a Birkhoff or Picard grid (`grid_type = "lgl"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum GridTypeSpec {
    /// Legendre-Gauss-Lobatto nodes.
    Lgl,
    /// Chebyshev-Gauss-Lobatto nodes.
    Cgl,
}

/// The Runge-Kutta method of explicit shooting (`method = "rk4"`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub(crate) enum RkSpec {
    /// Explicit Euler.
    Euler,
    /// The explicit midpoint rule.
    Midpoint,
    /// Ralston's second-order method.
    Ralston,
    /// Kutta's third-order method.
    Rk3,
    /// The classical fourth-order method.
    #[default]
    Rk4,
}

/// `solve_segments = "forward"` (Dymos' option): states inside each segment solved by Newton.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum SolveSpec {
    /// Every state value a design variable (the default).
    Off,
    /// Solved from each segment's first value.
    Forward,
    /// Solved from each segment's last value.
    Backward,
}

impl SolveSpec {
    /// The library's option.
    pub(crate) fn option(self) -> dymos::grid::SolveSegments {
        use dymos::grid::SolveSegments;
        match self {
            SolveSpec::Off => SolveSegments::Off,
            SolveSpec::Forward => SolveSegments::Forward,
            SolveSpec::Backward => SolveSegments::Backward,
        }
    }
}

/// `initial` / `final` (a boundary constraint's or the objective's `loc`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub(crate) enum LocSpec {
    /// The phase's first node.
    Initial,
    /// The phase's last node.
    #[default]
    Final,
}

/// A phase.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PhaseSpec {
    pub name: String,
    pub description: Option<String>,
    pub transcription: Option<Method>,
    pub segments: Option<usize>,
    pub order: Option<OneOrMany<usize>>,
    pub segment_ends: Option<Vec<f64>>,
    pub compressed: Option<bool>,
    /// Explicit shooting: Runge-Kutta steps per segment.
    pub steps: Option<usize>,
    /// Explicit shooting: the Runge-Kutta method.
    pub method: Option<RkSpec>,
    /// Birkhoff: the number of nodes of each segment.
    pub nodes: Option<usize>,
    /// Birkhoff and Picard shooting: the node family.
    pub grid_type: Option<GridTypeSpec>,
    /// Picard shooting: the nodes of every segment.
    pub nodes_per_seg: Option<usize>,
    /// Radau and Gauss-Lobatto: solve the states inside each segment by Newton; Picard
    /// shooting: its solve direction (`forward` or `backward`).
    pub solve_segments: Option<SolveSpec>,
    #[serde(default)]
    pub time: TimeSpec,
    pub ode: Option<OdeSpec>,
    #[serde(default)]
    pub states: Ordered<StateSpec>,
    #[serde(default)]
    pub controls: Ordered<ControlSpec>,
    #[serde(default)]
    pub polynomial_controls: Ordered<PolySpec>,
    #[serde(default)]
    pub parameters: Ordered<ParameterSpec>,
    #[serde(default)]
    pub boundary_constraints: Vec<ConstraintSpec>,
    #[serde(default)]
    pub path_constraints: Vec<ConstraintSpec>,
    /// `[[phase.boundary_balances]]`: Dymos' `add_boundary_balance`.
    #[serde(default)]
    pub boundary_balances: Vec<BalanceSpec>,
    /// `[[phase.timeseries_outputs]]`: derived quantities (`name = "q = 0.5 * v**2"`).
    #[serde(default)]
    pub timeseries_outputs: Vec<TimeseriesSpec>,
}

/// A boundary balance: `param` (`"t_duration"` or a parameter of the phase) found by Newton
/// so that `name` equals `target` (default 0) at `loc` (default final), as Dymos'
/// `add_boundary_balance(param, name, tgt_val, loc, index, lower=, upper=, res_ref=)`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct BalanceSpec {
    pub param: String,
    pub name: String,
    pub target: Option<f64>,
    pub loc: Option<LocSpec>,
    pub index: Option<usize>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub res_ref: Option<f64>,
}

/// An extra timeseries output: an equation `q = EXPR` of the phase's variables (or the
/// name of one already in the timeseries), as Dymos' `add_timeseries_output`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct TimeseriesSpec {
    pub name: String,
    pub units: Option<String>,
}

/// `[phase.time]`.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct TimeSpec {
    pub fix_initial: Option<bool>,
    pub fix_duration: Option<bool>,
    pub initial: Option<OrTable<f64, TimeValue>>,
    pub duration: Option<OrTable<f64, TimeValue>>,
    pub units: Option<String>,
    pub name: Option<String>,
}

/// `initial = { value = .., lower = .., upper = .., ref = .., ref0 = .. }`.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct TimeValue {
    #[serde(alias = "guess")]
    pub value: Option<f64>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    #[serde(rename = "ref")]
    pub ref_: Option<f64>,
    pub ref0: Option<f64>,
}

/// `[phase.ode]`: inputs with their units, constants, outputs in order.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct OdeSpec {
    #[serde(default)]
    pub inputs: Ordered<OrTable<String, InputSpec>>,
    #[serde(default)]
    pub constants: Ordered<f64>,
    #[serde(default)]
    pub outputs: Vec<OutputSpec>,
}

/// `name = { units = "m", size = 3 }`.
#[derive(Debug, Clone, PartialEq, Deserialize, Default)]
#[serde(deny_unknown_fields)]
pub(crate) struct InputSpec {
    pub units: Option<String>,
    pub size: Option<usize>,
}

/// `{ name = "xdot", expr = "v * sin(theta)", units = "m/s" }`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct OutputSpec {
    pub name: String,
    pub expr: String,
    pub units: Option<String>,
}

/// A guess: end values `[start, end]` linear in time, or samples.
pub(crate) type GuessSpec = OrTable<Vec<NumOrVec>, SamplesSpec>;

/// `guess = { time = [..], value = [..], method = "linear" }`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct SamplesSpec {
    pub time: Vec<f64>,
    pub value: Vec<NumOrVec>,
    pub method: Option<InterpSpec>,
}

/// How sampled guesses are interpolated.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(crate) enum InterpSpec {
    /// Piecewise linear.
    Linear,
    /// Not-a-knot cubic spline.
    Cubic,
}

/// `[phase.states.NAME]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct StateSpec {
    pub rate_source: String,
    pub units: Option<String>,
    pub shape: Option<Vec<usize>>,
    pub fix_initial: Option<BoolOrVec>,
    pub fix_final: Option<BoolOrVec>,
    pub lower: Option<NumOrVec>,
    pub upper: Option<NumOrVec>,
    pub initial_bounds: Option<[NumOrVec; 2]>,
    pub final_bounds: Option<[NumOrVec; 2]>,
    #[serde(rename = "ref")]
    pub ref_: Option<f64>,
    pub ref0: Option<f64>,
    pub scaler: Option<f64>,
    pub adder: Option<f64>,
    pub defect_ref: Option<f64>,
    pub defect_scaler: Option<f64>,
    pub targets: Option<Vec<String>>,
    pub guess: Option<GuessSpec>,
    /// This state's own `solve_segments` (else the phase's).
    pub solve_segments: Option<SolveSpec>,
}

/// `[phase.controls.NAME]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ControlSpec {
    pub units: Option<String>,
    pub shape: Option<Vec<usize>>,
    pub opt: Option<bool>,
    pub lower: Option<NumOrVec>,
    pub upper: Option<NumOrVec>,
    #[serde(rename = "ref")]
    pub ref_: Option<f64>,
    pub ref0: Option<f64>,
    pub scaler: Option<f64>,
    pub adder: Option<f64>,
    pub fix_initial: Option<bool>,
    pub fix_final: Option<bool>,
    pub continuity: Option<bool>,
    pub rate_continuity: Option<bool>,
    pub rate2_continuity: Option<bool>,
    pub continuity_scaler: Option<f64>,
    pub rate_continuity_scaler: Option<f64>,
    pub rate2_continuity_scaler: Option<f64>,
    pub targets: Option<Vec<String>>,
    pub rate_targets: Option<Vec<String>>,
    pub guess: Option<GuessSpec>,
}

/// `[phase.polynomial_controls.NAME]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct PolySpec {
    pub order: usize,
    pub units: Option<String>,
    pub shape: Option<Vec<usize>>,
    pub opt: Option<bool>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    #[serde(rename = "ref")]
    pub ref_: Option<f64>,
    pub ref0: Option<f64>,
    pub fix_initial: Option<bool>,
    pub fix_final: Option<bool>,
    pub targets: Option<Vec<String>>,
    pub rate_targets: Option<Vec<String>>,
    pub rate2_targets: Option<Vec<String>>,
    pub guess: Option<GuessSpec>,
}

/// `[phase.parameters.NAME]` (and, with `targets` per phase, `[trajectory.parameters.NAME]`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ParameterSpec {
    #[serde(alias = "val")]
    pub value: Option<NumOrVec>,
    pub units: Option<String>,
    pub opt: Option<bool>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    #[serde(rename = "ref")]
    pub ref_: Option<f64>,
    pub ref0: Option<f64>,
    pub scaler: Option<f64>,
    pub adder: Option<f64>,
    pub targets: Option<OrTable<Vec<String>, Ordered<Vec<String>>>>,
    pub static_target: Option<bool>,
    pub include_timeseries: Option<bool>,
    pub source: Option<String>,
}

/// A boundary or path constraint.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct ConstraintSpec {
    pub name: String,
    pub loc: Option<LocSpec>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
    pub equals: Option<f64>,
    #[serde(rename = "ref")]
    pub ref_: Option<f64>,
    pub ref0: Option<f64>,
    pub scaler: Option<f64>,
    pub adder: Option<f64>,
    pub indices: Option<Vec<usize>>,
    pub linear: Option<bool>,
}
