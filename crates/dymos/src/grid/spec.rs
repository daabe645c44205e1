//! The options that define a grid (transcription, segments, orders, ends, compression) and
//! their validation.

use super::birkhoff::BirkhoffNodes;
use super::picard::PicardOptions;
use super::segments::GridData;
use super::shooting::ShootingOptions;
use super::solve_segments::SolveSegments;
use crate::error::GridError;

/// The collocation scheme of a phase.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Transcription {
    /// High-order Legendre-Gauss-Lobatto collocation with Hermite interpolation (paper II.B.1).
    GaussLobatto,
    /// The Radau pseudospectral method on flipped LGR nodes (paper II.B.2).
    Radau,
    /// The Birkhoff (integral) pseudospectral method on segments of LGL or CGL nodes:
    /// states and state rates at every node, related by each segment's Birkhoff matrix
    /// (Dymos' `Birkhoff(num_nodes, grid_type)`, one segment; several segments are an
    /// extension). The segment order is its number of nodes.
    Birkhoff(BirkhoffNodes),
    /// Multiple explicit shooting: each segment integrated from its initial states by a
    /// fixed-step Runge-Kutta method, with state continuity between segments (Dymos'
    /// `ExplicitShooting`); see [`GridSpec::explicit_shooting`].
    ExplicitShooting(ShootingOptions),
    /// No transcription of the dynamics: the states are outputs of a closed-form solution
    /// evaluated at `order` LGL nodes per segment (Dymos' `AnalyticPhase(num_nodes)`); see
    /// [`GridSpec::analytic`].
    Analytic,
    /// Picard shooting: each segment's states at its LGL or CGL nodes solved from the
    /// integral (Birkhoff) form inside the model, from the phase's initial (forward) or
    /// final (backward) state, segment after segment (Dymos' `PicardShooting`); see
    /// [`GridSpec::picard_shooting`].
    PicardShooting(PicardOptions),
}

impl Transcription {
    /// The human-readable name used in error messages.
    pub fn name(self) -> &'static str {
        // Each method names itself (crate::transcription).
        self.method_name()
    }

    /// The smallest allowed segment order (3 for Gauss-Lobatto, 1 for Radau, 2 control
    /// nodes for explicit shooting).
    pub fn min_order(self) -> usize {
        match self {
            Self::GaussLobatto => 3,
            Self::Radau => 1,
            Self::Birkhoff(_) => 3,
            Self::ExplicitShooting(_) => 2,
            Self::Analytic => 2,
            Self::PicardShooting(_) => 2,
        }
    }

    /// The largest allowed segment order: [`MAX_ORDER`] for Radau and Gauss-Lobatto (an odd
    /// Gauss-Lobatto order is at most 99), [`MAX_BIRKHOFF_NODES`] nodes for Birkhoff.
    pub fn max_order(self) -> usize {
        match self {
            Self::Birkhoff(_) => MAX_BIRKHOFF_NODES,
            Self::PicardShooting(_) => MAX_BIRKHOFF_NODES,
            _ => MAX_ORDER,
        }
    }
}

/// The largest segment order a grid accepts (Dymos has none; the numerics do).
///
/// Measured (`lgr`/`lgl` nodes and the Lagrange differentiation matrix on them,
/// differentiating `sin 3x` on `[-1, 1]`): the error grows like `n^2` times the machine
/// epsilon, 3e-13 at order 100, 9e-13 at 200 and 5e-11 at 600, and the matrix is lost at
/// about 800 nodes, where the barycentric weights overflow (errors of 1e-2, then NaN).
/// The cost of a segment grows much faster than its accuracy gains: the brachistochrone on
/// one Radau segment solves in 1.0 s at order 50, 8.5 s at 100 and 119 s at 200 (about
/// `n^4`), so an order in the thousands never finishes. Within 100 the derivatives keep
/// 12 digits and a segment solves in seconds; more accuracy comes from more segments.
pub const MAX_ORDER: usize = 100;

/// The largest number of nodes of a Birkhoff grid.
///
/// The Birkhoff matrix is built from orthogonal expansions, not from barycentric weights, and
/// keeps its identities to about `n` times the machine epsilon at 1,000 nodes (the tests of
/// `tests/suite/birkhoff_grid.rs`); the limit is its memory: a dense `n` by `n` matrix, and `n^2`
/// Jacobian entries per state, 800 MB each at 10,000 nodes.
pub const MAX_BIRKHOFF_NODES: usize = 10_000;

/// The segment orders: one value for every segment, or one per segment.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SegmentOrders {
    /// The same order in every segment.
    Uniform(usize),
    /// One order per segment.
    PerSegment(Vec<usize>),
}

impl From<usize> for SegmentOrders {
    fn from(order: usize) -> Self {
        Self::Uniform(order)
    }
}

impl From<Vec<usize>> for SegmentOrders {
    fn from(orders: Vec<usize>) -> Self {
        Self::PerSegment(orders)
    }
}

/// The options that define a grid; [`GridSpec::build`] checks them and lays out the nodes.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSpec {
    /// The collocation scheme.
    pub transcription: Transcription,
    /// The number of segments, at least 1.
    pub num_segments: usize,
    /// The order of each segment (number of LGL nodes, or number of LGR collocation nodes).
    pub orders: SegmentOrders,
    /// `num_segments + 1` strictly increasing ends from -1 to 1 exactly; `None` for uniform.
    pub segment_ends: Option<Vec<f64>>,
    /// Whether boundary state (and Gauss-Lobatto control) values are shared between segments.
    pub compressed: bool,
    /// Whether the states inside each segment are solved by Newton (Dymos'
    /// `solve_segments`; a state's own option overrides it). Radau and Gauss-Lobatto only.
    pub solve_segments: SolveSegments,
}

impl GridSpec {
    /// A uniform, compressed grid (Dymos' defaults) of `num_segments` segments of one order.
    pub fn new(transcription: Transcription, num_segments: usize, order: usize) -> Self {
        Self {
            transcription,
            num_segments,
            orders: SegmentOrders::Uniform(order),
            segment_ends: None,
            compressed: true,
            solve_segments: SolveSegments::Off,
        }
    }

    /// A uniform, compressed Radau grid of `segments` segments with `order` collocation
    /// nodes each: the same as `GridSpec::new(Transcription::Radau, segments, order)`, with
    /// the two integers labelled by the name.
    ///
    /// ```
    /// use dymos::grid::GridSpec;
    /// let g = GridSpec::radau(10, 3).build().unwrap();
    /// assert_eq!(g.num_col_nodes(), 30);
    /// ```
    pub fn radau(segments: usize, order: usize) -> Self {
        Self::new(Transcription::Radau, segments, order)
    }

    /// A uniform, compressed Gauss-Lobatto grid of `segments` segments of `order` LGL nodes
    /// each (`order` odd, at least 3): the same as
    /// `GridSpec::new(Transcription::GaussLobatto, segments, order)`.
    ///
    /// ```
    /// use dymos::grid::GridSpec;
    /// let g = GridSpec::gauss_lobatto(10, 3).build().unwrap();
    /// assert_eq!(g.num_nodes(), 30);
    /// assert!(GridSpec::gauss_lobatto(10, 4).build().is_err()); // even orders are refused
    /// ```
    pub fn gauss_lobatto(segments: usize, order: usize) -> Self {
        Self::new(Transcription::GaussLobatto, segments, order)
    }

    /// A Birkhoff grid of `num_nodes` LGL nodes on one segment (Dymos'
    /// `Birkhoff(num_nodes, grid_type='lgl')`; Dymos' own default `grid_type` is `'cgl'`);
    /// pick CGL nodes with [`with_birkhoff_nodes`](Self::with_birkhoff_nodes).
    ///
    /// ```
    /// use dymos::grid::{BirkhoffNodes, GridSpec};
    /// let g = GridSpec::birkhoff(25).build().unwrap();
    /// assert_eq!((g.num_nodes(), g.num_col_nodes(), g.num_state_inputs()), (25, 25, 25));
    /// let c = GridSpec::birkhoff(25).with_birkhoff_nodes(BirkhoffNodes::Cgl).build().unwrap();
    /// assert!((c.node_ptau()[1] + (std::f64::consts::PI / 24.0).cos()).abs() < 1e-15);
    /// ```
    pub fn birkhoff(num_nodes: usize) -> Self {
        Self::new(Transcription::Birkhoff(BirkhoffNodes::Lgl), 1, num_nodes)
    }

    /// A compressed Birkhoff grid of `num_segments` equal segments of `nodes_per_seg` LGL
    /// nodes each: every segment integrates from its first node with its own Birkhoff
    /// matrix, and the states are continuous across the boundaries (one shared value).
    /// The linear defects' Jacobian then has `num_segments * nodes_per_seg^2` entries per
    /// state instead of `n^2` for one segment of the same `n` nodes.
    ///
    /// ```
    /// use dymos::grid::GridSpec;
    /// let g = GridSpec::birkhoff_segments(4, 10).build().unwrap();
    /// // boundary nodes once per segment; one state value shared at each boundary
    /// assert_eq!((g.num_nodes(), g.num_state_inputs()), (40, 37));
    /// ```
    pub fn birkhoff_segments(num_segments: usize, nodes_per_seg: usize) -> Self {
        Self::new(
            Transcription::Birkhoff(BirkhoffNodes::Lgl),
            num_segments,
            nodes_per_seg,
        )
    }

    /// An analytic grid: `num_nodes` LGL nodes on one segment (Dymos'
    /// `AnalyticPhase(num_nodes=..)`), where the phase's states are outputs of its ODE, a
    /// closed-form solution of time and parameters (see [`Transcription::Analytic`]).
    ///
    /// ```
    /// use dymos::grid::GridSpec;
    /// let g = GridSpec::analytic(10).build().unwrap();
    /// assert_eq!(g.num_nodes(), 10);
    /// ```
    pub fn analytic(num_nodes: usize) -> Self {
        Self::new(Transcription::Analytic, 1, num_nodes)
    }

    /// Makes the grid a Birkhoff grid on nodes of this family (Dymos' `grid_type`), keeping
    /// the segments and orders.
    pub fn with_birkhoff_nodes(mut self, nodes: BirkhoffNodes) -> Self {
        self.transcription = Transcription::Birkhoff(nodes);
        self
    }

    /// Sets the orders (one value, or one per segment).
    pub fn with_orders(mut self, orders: impl Into<SegmentOrders>) -> Self {
        self.orders = orders.into();
        self
    }

    /// Sets the segment ends in phase tau.
    pub fn with_segment_ends(mut self, ends: Vec<f64>) -> Self {
        self.segment_ends = Some(ends);
        self
    }

    /// Sets whether the grid is compressed.
    pub fn with_compressed(mut self, compressed: bool) -> Self {
        self.compressed = compressed;
        self
    }

    /// Solve the states inside each segment by Newton from the segment's first
    /// ([`SolveSegments::Forward`]) or last ([`SolveSegments::Backward`]) value, for every
    /// state that does not set its own [`StateOptions::solve_segments`](crate::StateOptions::solve_segments)
    /// (Dymos' `Radau(..., solve_segments='forward')`).
    ///
    /// ```
    /// use dymos::grid::{GridSpec, SolveSegments};
    /// let g = GridSpec::radau(10, 3).with_solve_segments(SolveSegments::Forward);
    /// assert_eq!(g.solve_segments, SolveSegments::Forward);
    /// ```
    pub fn with_solve_segments(mut self, solve: SolveSegments) -> Self {
        self.solve_segments = solve;
        self
    }

    /// Checks the options and lays out the grid.
    ///
    /// # Errors
    /// [`GridError::ZeroSegments`], [`GridError::OrdersLength`], [`GridError::OrderTooLow`],
    /// [`GridError::OrderTooHigh`],
    /// [`GridError::EvenGaussLobattoOrder`], [`GridError::SegmentEndsLength`],
    /// [`GridError::SegmentEndsNotIncreasing`] or [`GridError::SegmentEndsNotSpanning`].
    ///
    /// # Example
    /// ```
    /// use dymos::grid::GridSpec;
    /// let g = GridSpec::radau(10, 3).build().unwrap();
    /// assert_eq!(g.num_nodes(), 40); // 10 segments x (3 LGR nodes + segment end)
    /// assert_eq!(g.num_col_nodes(), 30);
    /// assert_eq!(g.num_state_inputs(), 31); // boundaries shared
    /// assert_eq!(g.num_control_inputs(), 30);
    /// ```
    pub fn build(&self) -> Result<GridData, GridError> {
        GridData::new(self)
    }
}

/// Checks one segment order against its transcription.
pub(crate) fn validate_order(
    transcription: Transcription,
    segment: usize,
    order: usize,
) -> Result<(), GridError> {
    let min = transcription.min_order();
    if order < min {
        return Err(GridError::OrderTooLow {
            segment,
            order,
            min,
            transcription: transcription.name(),
        });
    }
    if order > transcription.max_order() {
        return Err(GridError::OrderTooHigh {
            segment,
            order,
            max: transcription.max_order(),
            transcription: transcription.name(),
        });
    }
    if transcription == Transcription::GaussLobatto && order.is_multiple_of(2) {
        return Err(GridError::EvenGaussLobattoOrder {
            segment,
            order,
            suggestion: order + 1,
        });
    }
    Ok(())
}

/// Checks the segment ends, or makes uniform ones.
pub(crate) fn segment_ends(spec: &GridSpec) -> Result<Vec<f64>, GridError> {
    let n = spec.num_segments;
    let Some(ends) = &spec.segment_ends else {
        let mut ends: Vec<f64> = (0..=n).map(|i| -1.0 + 2.0 * i as f64 / n as f64).collect();
        ends[n] = 1.0;
        return Ok(ends);
    };
    if ends.len() != n + 1 {
        return Err(GridError::SegmentEndsLength {
            segments: n,
            expected: n + 1,
            found: ends.len(),
        });
    }
    for i in 1..ends.len() {
        let ok = ends[i].is_finite() && ends[i - 1].is_finite() && ends[i] > ends[i - 1];
        if !ok {
            return Err(GridError::SegmentEndsNotIncreasing {
                index: i,
                previous: ends[i - 1],
                next: ends[i],
            });
        }
    }
    if ends[0] != -1.0 || ends[n] != 1.0 {
        return Err(GridError::SegmentEndsNotSpanning {
            first: ends[0],
            last: ends[n],
        });
    }
    Ok(ends.clone())
}

/// The checked order of every segment.
pub(crate) fn segment_orders(spec: &GridSpec) -> Result<Vec<usize>, GridError> {
    let n = spec.num_segments;
    if n == 0 {
        return Err(GridError::ZeroSegments);
    }
    let orders = match &spec.orders {
        SegmentOrders::Uniform(k) => vec![*k; n],
        SegmentOrders::PerSegment(v) if v.len() == n => v.clone(),
        SegmentOrders::PerSegment(v) => {
            return Err(GridError::OrdersLength {
                expected: n,
                found: v.len(),
            });
        }
    };
    for (s, &k) in orders.iter().enumerate() {
        validate_order(spec.transcription, s, k)?;
    }
    Ok(orders)
}
