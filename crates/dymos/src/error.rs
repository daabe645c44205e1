//! Errors raised while building collocation grids.

use thiserror::Error;

/// Everything that can go wrong when building nodes, interpolation matrices or segment grids.
///
/// Every message names the offending input and says how to fix it.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum GridError {
    /// A phase needs at least one segment.
    #[error("num_segments is 0: a grid needs at least one segment; pass num_segments >= 1")]
    ZeroSegments,

    /// A Gauss-Lobatto segment order must be odd (so discretization and collocation nodes alternate).
    #[error(
        "segment {segment} has Gauss-Lobatto order {order}, which is even: Gauss-Lobatto orders must be odd and >= 3 (e.g. 3, 5, 7); use {suggestion}"
    )]
    EvenGaussLobattoOrder {
        /// Index of the offending segment.
        segment: usize,
        /// The order that was given.
        order: usize,
        /// The nearest valid odd order (`order + 1`).
        suggestion: usize,
    },

    /// A segment order is below the minimum of its transcription (3 for Gauss-Lobatto, 1 for Radau).
    #[error(
        "segment {segment} has {transcription} order {order}, below the minimum {min}; use an order >= {min}"
    )]
    OrderTooLow {
        /// Index of the offending segment.
        segment: usize,
        /// The order that was given.
        order: usize,
        /// The smallest allowed order.
        min: usize,
        /// Name of the transcription (`"Gauss-Lobatto"` or `"Radau"`).
        transcription: &'static str,
    },

    /// A segment order is above [`MAX_ORDER`](crate::grid::MAX_ORDER), where the
    /// differentiation matrices lose their accuracy and a segment's cost explodes.
    #[error(
        "segment {segment} has {transcription} order {order}, above the maximum {max} (option 'order'; beyond it the collocation matrices lose accuracy and a segment's cost grows as order^4); use an order <= {max} and more segments (num_segments) for more accuracy"
    )]
    OrderTooHigh {
        /// Index of the offending segment.
        segment: usize,
        /// The order that was given.
        order: usize,
        /// The largest allowed order.
        max: usize,
        /// Name of the transcription (`"Gauss-Lobatto"` or `"Radau"`).
        transcription: &'static str,
    },

    /// One order per segment was requested but the vector length does not match.
    #[error(
        "{found} segment orders were given for {expected} segments; give one order for all segments or exactly one per segment"
    )]
    OrdersLength {
        /// The number of segments.
        expected: usize,
        /// The number of orders given.
        found: usize,
    },

    /// The segment ends vector must hold `num_segments + 1` values.
    #[error(
        "{found} segment ends were given for {segments} segments; give num_segments + 1 = {expected} ends from -1 to 1"
    )]
    SegmentEndsLength {
        /// The number of segments.
        segments: usize,
        /// `segments + 1`.
        expected: usize,
        /// The number of ends given.
        found: usize,
    },

    /// The segment ends must start at -1 and finish at +1 exactly.
    #[error(
        "segment ends run from {first} to {last}: they must span the phase exactly, starting at -1 and ending at 1"
    )]
    SegmentEndsNotSpanning {
        /// The first end given.
        first: f64,
        /// The last end given.
        last: f64,
    },

    /// The segment ends must be finite and strictly increasing.
    #[error(
        "segment ends are not strictly increasing at index {index} ({previous} then {next}): every segment must have positive length"
    )]
    SegmentEndsNotIncreasing {
        /// Index of the second of the two offending ends.
        index: usize,
        /// The end at `index - 1`.
        previous: f64,
        /// The end at `index`.
        next: f64,
    },

    /// A node family was asked for fewer nodes than it supports.
    #[error("{family} needs at least {min} nodes but {n} were requested; request n >= {min}")]
    TooFewNodes {
        /// `"Legendre-Gauss-Lobatto"`, `"Legendre-Gauss-Radau"`, `"Lagrange"` or `"Hermite"`.
        family: &'static str,
        /// The number requested.
        n: usize,
        /// The smallest supported number.
        min: usize,
    },

    /// An explicit-shooting grid needs at least one Runge-Kutta step per segment.
    #[error(
        "explicit shooting with 0 steps per segment: each segment needs at least one Runge-Kutta step; pass with_steps(n) with n >= 1"
    )]
    ZeroShootingSteps,

    /// Interpolation nodes must be distinct and finite.
    #[error(
        "interpolation nodes {i} and {j} coincide ({value}) or are not finite: Lagrange and Hermite interpolation need distinct, finite nodes"
    )]
    DuplicateNodes {
        /// Index of the first node.
        i: usize,
        /// Index of the second node.
        j: usize,
        /// The offending value.
        value: f64,
    },

    /// The Birkhoff transcription was implemented on one segment (no longer returned: a
    /// Birkhoff grid may have several segments; kept so that code matching it still builds).
    #[error(
        "a Birkhoff grid was given {segments} segments: the Birkhoff transcription of dymos-rs supports one segment (its number of nodes is the order); use GridSpec::birkhoff(num_nodes), or Radau / Gauss-Lobatto for several segments"
    )]
    BirkhoffSegments {
        /// The number of segments requested.
        segments: usize,
    },
}

/// Misuse of the optimal-control layer; every message names the phase, the variable and the fix.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum DymosError {
    /// A phase option that the phase's transcription cannot honour: refused at set-up,
    /// never ignored.
    #[error(
        "phase '{phase}': {option} is not supported under the {transcription} transcription; {fix}"
    )]
    UnsupportedByTranscription {
        /// The phase.
        phase: String,
        /// The option (and the variable it is set on).
        option: String,
        /// The transcription's name.
        transcription: &'static str,
        /// What to do instead.
        fix: String,
    },
    /// A boundary balance (`Phase::add_boundary_balance`) cannot be solved as declared.
    #[error("phase '{phase}': the boundary balance of '{param}' on '{name}': {reason}")]
    BoundaryBalance {
        /// The phase.
        phase: String,
        /// The balanced variable (`t_duration` or a parameter).
        param: String,
        /// The quantity balanced at the boundary.
        name: String,
        /// What is wrong and the fix.
        reason: String,
    },
    /// A phase declaration is invalid.
    #[error("phase '{phase}', variable '{variable}': {reason}")]
    Phase {
        /// The phase.
        phase: String,
        /// The variable (state, control, parameter, constraint, ...).
        variable: String,
        /// What is wrong and the fix.
        reason: String,
    },
    /// A string expression of a phase (a constraint, the objective or a timeseries output
    /// given as `name = expression`, see [`Phase::add_timeseries_output`](crate::Phase::add_timeseries_output))
    /// cannot be used.
    #[error("phase '{phase}', expression '{expression}': {problem}")]
    PhaseExpression {
        /// The phase.
        phase: String,
        /// The expression (or name) as given.
        expression: String,
        /// What is wrong, with the fix in its message (boxed: it may hold an `ExprError`).
        problem: Box<crate::phase::ExpressionProblem>,
    },
    /// A linkage expression of the trajectory (see
    /// [`Trajectory::add_linkage_expression`](crate::Trajectory::add_linkage_expression))
    /// cannot be used.
    #[error("linkage expression '{expression}': {problem}")]
    LinkageExpression {
        /// The expression as given.
        expression: String,
        /// What is wrong, naming the phase and the variable, with the fix.
        problem: Box<crate::LinkageProblem>,
    },
    /// The phase's grid is invalid.
    #[error("phase '{phase}': {source}")]
    Grid {
        /// The phase.
        phase: String,
        /// The grid error.
        source: GridError,
    },
    /// The phase's ODE panicked when set up or in its trial evaluation at one node (a name
    /// that `compute` uses but `setup` does not declare, a handle used before setup, ...).
    #[error("phase '{phase}': {reason}")]
    OdeSetup {
        /// The phase.
        phase: String,
        /// The ODE type, the panic's message (naming the variable where it is known) and the
        /// fix.
        reason: String,
    },
    /// An expression (of an [`ExprOde`](crate::ExprOde) or a string constraint) does not
    /// compile; the error points at the line and column of the text.
    #[error("{context}: {error}")]
    Expr {
        /// What holds the expression (`ExprOde`, a phase and constraint, a file and key).
        context: String,
        /// The error, with its line, column and kind (boxed: it is large).
        error: Box<dymos_expr::ExprError>,
    },
    /// A unit declared for an expression's variable does not parse.
    #[error("variable '{variable}': the units '{units}' do not parse: {reason}")]
    ExprUnits {
        /// The input or output.
        variable: String,
        /// The units as written.
        units: String,
        /// Why they do not parse.
        reason: String,
    },
    /// The model layer rejected the transcribed problem.
    #[error(transparent)]
    Model(#[from] dymos_model::ModelError),
    /// No phase of that name.
    #[error("no phase named '{0}' in the trajectory")]
    UnknownPhase(String),
    /// A linkage names a phase the trajectory does not have.
    #[error(
        "{linkage} names phase '{phase}', which is not in the trajectory (its phases: {known}); fix the phase name in the linkage"
    )]
    UnknownLinkedPhase {
        /// The name the linkage gave.
        phase: String,
        /// The call that made the linkage (`link_phases`, `add_linkage_constraint`,
        /// `link_phases_connected`).
        linkage: &'static str,
        /// The trajectory's phases, comma separated.
        known: String,
    },
    /// A run setting that needs phases (restart, refine, simulate) was given for a model
    /// problem without any.
    #[error(
        "the '{setting}' setting applies to optimal-control problems only, and this model problem has no phases; drop it (RunSettings::{setting}, or --{setting} on the command line)"
    )]
    NeedsPhases {
        /// The setting: `restart`, `warm_start`, `refine`, `simulate` or `multi_start`.
        setting: &'static str,
    },
    /// Both a restart (Dymos' `restart`: the recording's values, fixed ones included) and a
    /// warm start (a neighbour's solution as the guess only) were asked for one run.
    #[error(
        "a run was given both a restart and a warm start; give one: RunSettings::restart takes the recording's values (fixed ones included, as Dymos' restart does), RunSettings::warm_start takes a neighbouring solution as the initial guess only"
    )]
    RestartAndWarmStart,
    /// A multi-start and a grid refinement were asked for one run: the starts would each
    /// need their own refinement passes.
    #[error(
        "a run was given both a multi-start and a grid refinement; give one: solve with RunSettings::multi_start (dymos run --multi-start K) on the grid you chose, then refine from the best solution in a second run (RunSettings::restart with its timeseries, or dymos run --restart FILE --refine)"
    )]
    MultiStartAndRefine,
    /// The user's ODE panicked while declaring its variables (`Ode::setup`).
    #[error(
        "phase '{phase}': the ODE's setup panicked: {message}; fix the ODE's setup (it must declare its inputs and outputs without panicking)"
    )]
    OdeSetupPanicked {
        /// The phase whose ODE panicked.
        phase: String,
        /// The panic's message.
        message: String,
    },
    /// The trajectory was built without any phase: there is nothing to transcribe.
    #[error(
        "the trajectory has no phases: add one with Trajectory::add_phase before building the problem"
    )]
    NoPhases,
    /// The solver backend is unknown, or refused a setting (named, with its reason).
    #[error(transparent)]
    Solver(#[from] dymos_nlp::NlpError),
    /// The problem would need more memory than the limit (see [`crate::memory`]): refused
    /// before anything large is allocated.
    #[error(
        "phase '{phase}' ({grid}, {nodes} nodes, about {n_vars} design values) needs an estimated {estimated} for the whole problem, more than the {limit}: use fewer segments or a lower order (or start coarse and let grid refinement add segments where the error is), or raise the limit with ProblemBuilder::memory_limit or DYMOS_MEMORY_LIMIT"
    )]
    TooLarge {
        /// The phase with the largest share of the estimate.
        phase: String,
        /// Its grid: transcription, segments and order.
        grid: String,
        /// Its nodes.
        nodes: usize,
        /// Its approximate design values (state and control inputs).
        n_vars: usize,
        /// The estimate of the whole problem, formatted (`12.3 GiB`).
        estimated: String,
        /// The limit, formatted, and where it came from.
        limit: String,
    },
}
