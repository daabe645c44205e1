//! Hermite interpolation and differentiation matrices of the Gauss-Lobatto transcription
//! (eqs. 2-3 of the Dymos paper).
//!
//! See [`HermiteMatrices`] for the construction and the scaling convention.

use super::lagrange::{differentiation_matrix, interpolation_matrix};
use super::lgl::lgl;
use super::matrix::Matrix;
use crate::error::GridError;

/// The Hermite matrices $A_i, B_i, A_d, B_d$ from discretization nodes to evaluation points,
/// each with one row per point and one column per discretization node.
///
/// Given $m$ distinct discretization nodes $\tau_j$ in segment tau space, the Hermite
/// interpolant of degree $2m-1$ matches values $x_j$ and $\tau$-derivatives $x'_j$ at every node:
/// $p(\tau) = \sum_j h_j(\tau)\,x_j + g_j(\tau)\,x'_j$ with
/// $h_j = [1 - 2\ell_j'(\tau_j)(\tau - \tau_j)]\,\ell_j^2$ and $g_j = (\tau - \tau_j)\,\ell_j^2$.
/// Evaluating $p$ and $p'$ at the collocation points gives four matrices:
/// $$x_c = A_i\,x_d + B_i\,x'_d, \qquad x'_c = A_d\,x_d + B_d\,x'_d,$$
/// exact for polynomials of degree $\le 2m-1$.
///
/// # Scaling to time
/// All derivatives here are with respect to the segment's $\tau \in [-1, 1]$. A segment of
/// duration $\Delta t_{seg}$ has $dt/d\tau = \Delta t_{seg}/2$, so with the ODE rates
/// $f = dx/dt$, $x' = (\Delta t_{seg}/2) f$ and the paper's equations read
/// $$x_c = A_i\,x_d + \frac{\Delta t_{seg}}{2} B_i f_d, \qquad
///   \frac{dx}{dt}\Big|_c = \frac{2}{\Delta t_{seg}} A_d\,x_d + B_d f_d,$$
/// and the defect (eq. 5) in segment tau space is
/// $\Delta = A_d\,x_d + \frac{\Delta t_{seg}}{2} B_d f_d - \frac{\Delta t_{seg}}{2} f_c$.
#[derive(Debug, Clone, PartialEq)]
pub struct HermiteMatrices {
    /// Values at the points from values at the nodes.
    pub a_i: Matrix,
    /// Values at the points from $\tau$-derivatives at the nodes.
    pub b_i: Matrix,
    /// $\tau$-derivatives at the points from values at the nodes.
    pub a_d: Matrix,
    /// $\tau$-derivatives at the points from $\tau$-derivatives at the nodes.
    pub b_d: Matrix,
}

impl HermiteMatrices {
    /// The Hermite matrices from arbitrary distinct nodes `disc` to arbitrary points `points`.
    ///
    /// # Errors
    /// [`GridError::TooFewNodes`] if `disc` is empty, [`GridError::DuplicateNodes`] if it has
    /// repeated or non-finite values.
    ///
    /// # Example
    /// ```
    /// use dymos::grid::HermiteMatrices;
    /// // cubic Hermite on [-1, 1], evaluated at the midpoint (Hermite-Simpson)
    /// let h = HermiteMatrices::new(&[-1.0, 1.0], &[0.0]).unwrap();
    /// assert_eq!(h.a_i.row(0), &[0.5, 0.5]);
    /// assert_eq!(h.b_i.row(0), &[0.25, -0.25]);
    /// ```
    pub fn new(disc: &[f64], points: &[f64]) -> Result<Self, GridError> {
        if disc.is_empty() {
            return Err(GridError::TooFewNodes {
                family: "Hermite",
                n: 0,
                min: 1,
            });
        }
        let l = interpolation_matrix(disc, points)?;
        let d = differentiation_matrix(disc, points)?;
        let d_nodal = differentiation_matrix(disc, disc)?;
        let (p, m) = (points.len(), disc.len());
        let mut out = Self {
            a_i: Matrix::zeros(p, m),
            b_i: Matrix::zeros(p, m),
            a_d: Matrix::zeros(p, m),
            b_d: Matrix::zeros(p, m),
        };
        for (i, &t) in points.iter().enumerate() {
            for (j, &tj) in disc.iter().enumerate() {
                let (lj, dlj, c) = (l[(i, j)], d[(i, j)], d_nodal[(j, j)]);
                let s = t - tj;
                let lin = 1.0 - 2.0 * c * s;
                out.a_i.set(i, j, lin * lj * lj);
                out.b_i.set(i, j, s * lj * lj);
                out.a_d.set(i, j, -2.0 * c * lj * lj + 2.0 * lin * lj * dlj);
                out.b_d.set(i, j, lj * lj + 2.0 * s * lj * dlj);
            }
        }
        Ok(out)
    }

    /// The matrices of a Gauss-Lobatto segment of `order` LGL nodes: from the discretization
    /// nodes (even indices $0, 2, \dots$) to the collocation nodes (odd indices), in segment tau.
    ///
    /// # Errors
    /// [`GridError::OrderTooLow`] for `order < 3`, [`GridError::EvenGaussLobattoOrder`] for an
    /// even order (both report segment 0).
    ///
    /// # Example
    /// ```
    /// use dymos::grid::HermiteMatrices;
    /// let h = HermiteMatrices::gauss_lobatto(5).unwrap();
    /// assert_eq!((h.a_i.nrows(), h.a_i.ncols()), (2, 3)); // 2 collocation, 3 discretization
    /// ```
    pub fn gauss_lobatto(order: usize) -> Result<Self, GridError> {
        super::spec::validate_order(super::spec::Transcription::GaussLobatto, 0, order)?;
        let nodes = lgl(order)?.nodes;
        let disc: Vec<f64> = nodes.iter().copied().step_by(2).collect();
        let col: Vec<f64> = nodes.iter().copied().skip(1).step_by(2).collect();
        Self::new(&disc, &col)
    }
}
