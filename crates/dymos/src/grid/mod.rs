//! Collocation grids: node families, interpolation matrices and segment layouts.
//!
//! | file | concept |
//! |---|---|
//! | `legendre` | Legendre polynomials and derivatives |
//! | `lgl`, `lgr` | Legendre-Gauss-Lobatto and Legendre-Gauss-Radau nodes and weights |
//! | `cgl` | Chebyshev-Gauss-Lobatto nodes and Clenshaw-Curtis weights |
//! | `barycentric` | barycentric weights in a scaled form that does not overflow |
//! | `lagrange` | Lagrange interpolation and differentiation matrices |
//! | `birkhoff` | the Birkhoff integration matrix on LGL or CGL nodes |
//! | `hermite` | Hermite matrices of the Gauss-Lobatto transcription |
//! | `spec` | the options that define a grid, and their validation |
//! | `segments` | the segment layout of a phase and its input maps |
//! | `method_grid` | the builder of the grids whose method has options (shooting, Picard) |
//! | `shooting` | explicit shooting's Runge-Kutta tableaus, steps and constructor |
//! | `picard` | Picard shooting's node family, direction, solver and constructor |

mod barycentric;
mod birkhoff;
mod cgl;
mod hermite;
mod lagrange;
mod legendre;
mod lgl;
mod lgr;
mod matrix;
mod method_grid;
mod newton;
mod picard;
mod quadrature;
mod segments;
mod shooting;
mod solve_segments;
mod spec;

pub use barycentric::scaled_barycentric_weights;
pub use birkhoff::{BirkhoffGrid, BirkhoffNodes};
pub use cgl::cgl;
pub use hermite::HermiteMatrices;
pub use lagrange::{barycentric_weights, differentiation_matrix, interpolation_matrix};
pub use legendre::{LegendreEval, legendre, legendre_eval};
pub use lgl::lgl;
pub use lgr::lgr;
pub use matrix::Matrix;
pub use method_grid::MethodGrid;
pub use picard::{PicardDirection, PicardGrid, PicardOptions, PicardSolver};
pub use quadrature::Quadrature;
pub use segments::GridData;
pub use shooting::{RungeKutta, ShootingGrid, ShootingOptions, Tableau};
pub use solve_segments::SolveSegments;
pub use spec::{GridSpec, MAX_BIRKHOFF_NODES, MAX_ORDER, SegmentOrders, Transcription};
