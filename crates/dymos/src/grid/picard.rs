//! Picard shooting's grid options: the node family of its segments, the direction in which
//! the segments are solved, the nonlinear solver that converges them ([`PicardOptions`]),
//! and the labelled constructor [`GridSpec::picard_shooting`].
//!
//! A Picard grid has `num_segments` segments of `nodes_per_seg` LGL or CGL nodes each (Dymos'
//! `PicardShooting(num_segments, nodes_per_seg, grid_type, solve_segments)`). The states at
//! every node come from the integral form of the ODE on each segment,
//! $X = x_0 + B\,(dt/d\sigma)\,f(X)$ with the Birkhoff matrix $B$, converged inside the
//! model; the optimizer sees one state value: the phase's initial state (forward) or its
//! final state (backward).

use super::birkhoff::BirkhoffNodes;
use super::method_grid::MethodGrid;
use super::spec::{GridSpec, Transcription};

/// The direction in which Picard shooting integrates its segments (Dymos' `solve_segments`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PicardDirection {
    /// From the phase's initial state, each segment starting where the previous one ends
    /// (`solve_segments='forward'`, Dymos' default). The initial state is the design value.
    #[default]
    Forward,
    /// From the phase's final state backwards, each segment ending where the next one
    /// starts (`solve_segments='backward'`). The final state is the design value.
    Backward,
}

impl PicardDirection {
    /// The name used in messages and on the command line: `"forward"` or `"backward"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Forward => "forward",
            Self::Backward => "backward",
        }
    }

    /// The direction of a short name (`forward`, `backward`); `None` for another name.
    pub fn from_key(key: &str) -> Option<Self> {
        match key {
            "forward" => Some(Self::Forward),
            "backward" => Some(Self::Backward),
            _ => None,
        }
    }
}

/// The nonlinear solver that converges the states of a Picard phase inside the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum PicardSolver {
    /// Newton's method on the integral equations of every segment (the default): converges
    /// in a few iterations wherever the integral form has a nearby solution, also where the
    /// plain Picard iteration would not contract (long or stiff segments).
    #[default]
    Newton,
    /// Nonlinear block Gauss-Seidel with Aitken acceleration: the Picard iteration itself
    /// (Dymos' default `ode_nonlinear_solver`), which converges when the segments are short
    /// enough for the integral map to contract.
    GaussSeidel,
}

/// How a Picard phase is laid out and solved.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct PicardOptions {
    /// The node family of every segment (Dymos' `grid_type`, default CGL as in Dymos).
    pub nodes: BirkhoffNodes,
    /// The solve direction (Dymos' `solve_segments`, default forward).
    pub direction: PicardDirection,
    /// The nonlinear solver (default Newton).
    pub solver: PicardSolver,
}

impl Default for PicardOptions {
    fn default() -> Self {
        PicardOptions {
            nodes: BirkhoffNodes::Cgl,
            direction: PicardDirection::Forward,
            solver: PicardSolver::Newton,
        }
    }
}

/// A Picard-shooting grid being specified (see [`MethodGrid`]): the Picard-only settings
/// cannot be given to another grid.
pub type PicardGrid = MethodGrid<PicardOptions>;

impl PicardGrid {
    /// Sets the node family of the segments (Dymos' `grid_type`; default CGL).
    pub fn with_grid_type(mut self, nodes: BirkhoffNodes) -> Self {
        self.opts.nodes = nodes;
        self
    }
    /// Sets the solve direction (Dymos' `solve_segments`; default forward).
    pub fn with_direction(mut self, direction: PicardDirection) -> Self {
        self.opts.direction = direction;
        self
    }
    /// Sets the nonlinear solver of the segments (default Newton).
    pub fn with_solver(mut self, solver: PicardSolver) -> Self {
        self.opts.solver = solver;
        self
    }
}

impl From<PicardOptions> for Transcription {
    fn from(o: PicardOptions) -> Self {
        Transcription::PicardShooting(o)
    }
}

impl GridSpec {
    /// Picard shooting over `segments` segments of `nodes_per_seg` nodes each (at least 2;
    /// Dymos' `PicardShooting(num_segments, nodes_per_seg)`), CGL nodes solved forward by
    /// Newton unless [`with_grid_type`](PicardGrid::with_grid_type),
    /// [`with_direction`](PicardGrid::with_direction) or
    /// [`with_solver`](PicardGrid::with_solver) say otherwise.
    ///
    /// ```
    /// use dymos::grid::{BirkhoffNodes, GridSpec, PicardDirection};
    /// let g: GridSpec = GridSpec::picard_shooting(8, 5).into();
    /// let data = g.build().unwrap();
    /// assert_eq!(data.num_nodes(), 8 * 5); // segment ends appear once per segment
    /// assert_eq!(data.num_state_inputs(), 1); // the initial state only
    /// let back: GridSpec = GridSpec::picard_shooting(4, 6)
    ///     .with_grid_type(BirkhoffNodes::Lgl)
    ///     .with_direction(PicardDirection::Backward)
    ///     .into();
    /// assert_eq!(back.build().unwrap().state_disc_indices(), &[23]); // the final node
    /// ```
    pub fn picard_shooting(segments: usize, nodes_per_seg: usize) -> PicardGrid {
        MethodGrid::new(segments, nodes_per_seg, PicardOptions::default())
    }
}
