//! The coloring modes and recovery directions.

/// The direction(s) in which a Jacobian is seeded, and whether columns/rows are colored.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ColoringMode {
    /// One forward solve per column, no coloring.
    ForwardUncolored,
    /// One reverse solve per row, no coloring.
    ReverseUncolored,
    /// Structurally orthogonal columns share a forward solve.
    Forward,
    /// Structurally orthogonal rows share a reverse solve.
    Reverse,
    /// Some nonzeros come from colored forward solves, the others from colored reverse
    /// solves (Coleman & Verma 1998).
    Bidirectional,
}

impl ColoringMode {
    /// Every mode, uncolored ones first.
    pub const ALL: [ColoringMode; 5] = [
        ColoringMode::ForwardUncolored,
        ColoringMode::ReverseUncolored,
        ColoringMode::Forward,
        ColoringMode::Reverse,
        ColoringMode::Bidirectional,
    ];
}

/// Which compressed product a nonzero is read from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Direction {
    /// From the forward product (Jacobian times seed) of its column's color.
    Forward,
    /// From the reverse product (seed times Jacobian) of its row's color.
    Reverse,
}
