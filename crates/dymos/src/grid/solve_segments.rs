//! Dymos' `solve_segments`: the states inside each segment converged by Newton from one
//! end of the segment, instead of being design variables of the optimizer.

/// Whether (and from which end) the states inside each segment are solved by Newton from
/// the collocation defects rather than moved by the optimizer (Dymos' `solve_segments`).
///
/// Under `Forward` the optimizer sees only the first value of the phase (compressed grid)
/// or of every segment (uncompressed: the segments are then linked by state continuity
/// constraints, like multiple shooting); under `Backward` the last. The defects of a solved
/// state are no longer constraints: a Newton solver on the phase makes them zero at every
/// evaluation, and the totals are taken through it. Only Radau and Gauss-Lobatto grids
/// support it.
///
/// ```
/// use dymos::grid::{GridSpec, SolveSegments};
/// let g = GridSpec::radau(10, 3).with_solve_segments(SolveSegments::Forward);
/// assert_eq!(g.solve_segments, SolveSegments::Forward);
/// assert_eq!(SolveSegments::from_key("backward"), Some(SolveSegments::Backward));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SolveSegments {
    /// Every state value is a design variable and the defects are constraints (the default;
    /// Dymos' `solve_segments=False`).
    #[default]
    Off,
    /// Solved from the start of each segment (or of the phase, when compressed).
    Forward,
    /// Solved from the end of each segment (or of the phase, when compressed).
    Backward,
}

impl SolveSegments {
    /// The option from its command-line/problem-file key: `forward`, `backward`, or `off`
    /// (also `false`, Dymos' spelling of off).
    pub fn from_key(key: &str) -> Option<Self> {
        match key {
            "off" | "false" | "none" => Some(Self::Off),
            "forward" => Some(Self::Forward),
            "backward" => Some(Self::Backward),
            _ => None,
        }
    }

    /// The key of the option (`off`, `forward`, `backward`).
    pub fn key(self) -> &'static str {
        match self {
            Self::Off => "off",
            Self::Forward => "forward",
            Self::Backward => "backward",
        }
    }

    /// Whether the states are solved (`Forward` or `Backward`).
    pub fn is_on(self) -> bool {
        self != Self::Off
    }
}
