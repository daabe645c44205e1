//! Interpolation tables callable in expressions: `thrust(mach, alt)`.

use dymos_components::interp::GridInterp;
use dymos_model::Scalar;
use std::sync::Arc;

/// A structured-grid table (any number of axes) that expressions call as a function of one
/// argument per axis, in axis order. It wraps the interpolation of `dymos-components`
/// (linear, cubic spline, Akima), which is generic over the scalar, so a table's first and
/// second derivatives are exact (piecewise).
///
/// The table knows no units: the arguments an expression passes must be in the units its
/// axes were written in (convert in the expression, e.g. `thrust(mach, alt_m / 0.3048)`).
///
/// Cloning is cheap (the grid is shared).
#[derive(Debug, Clone)]
pub struct Table {
    grid: Arc<GridInterp>,
}

impl Table {
    /// A table from a built interpolant.
    pub fn new(grid: GridInterp) -> Self {
        Table {
            grid: Arc::new(grid),
        }
    }

    /// The number of arguments (axes).
    pub fn ndim(&self) -> usize {
        self.grid.ndim()
    }

    /// The interpolant.
    pub fn grid(&self) -> &GridInterp {
        &self.grid
    }

    /// The value at `point` (one coordinate per axis); NaN if the point has the wrong
    /// dimension (a program checks the arity when it is built).
    #[inline]
    pub fn eval<D: Scalar>(&self, point: &[D]) -> D {
        self.grid.eval(point).unwrap_or_else(|_| D::from(f64::NAN))
    }
}
