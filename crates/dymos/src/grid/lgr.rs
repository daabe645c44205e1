//! Legendre-Gauss-Radau (LGR) nodes and weights, in the form used by Dymos and GPOPS-II.
//!
//! For $n \ge 1$ nodes: the roots of $P_{n-1} + P_n$, which include $\tau_0 = -1$ and exclude
//! $+1$. The weights are $w_0 = 2/n^2$ and $w_i = \dfrac{1 - \tau_i}{n^2 P_{n-1}(\tau_i)^2}$.
//! The rule integrates polynomials of degree $\le 2n - 2$ exactly.

use super::legendre::legendre_pair;
use super::newton::newton_root;
use super::quadrature::Quadrature;
use crate::error::GridError;

/// The `n` Legendre-Gauss-Radau nodes and weights on $[-1, 1)$, for `n >= 1`; the first node is -1.
///
/// Nodes: the roots of $P_{n-1} + P_n$ ($-1$ included, $+1$ excluded: the "flipped" LGR set
/// of Dymos and GPOPS-II); weights $w_0 = 2/n^2$, $w_i = (1 - \tau_i)/(n^2 P_{n-1}(\tau_i)^2)$;
/// exact for polynomials of degree $\le 2n - 2$. A Radau segment of order $k$ collocates at
/// `lgr(k)` and adds $\tau = 1$ as a state node.
///
/// The nodes after the first are found by Newton's method on $P_{n-1} + P_n$ from the
/// Chebyshev-Gauss-Radau points $-\cos(2\pi i/(2n-1))$.
///
/// # Errors
/// [`GridError::TooFewNodes`] if `n == 0`.
///
/// # Example
/// ```
/// use dymos::grid::lgr;
/// let q = lgr(3).unwrap();
/// let s6 = 6f64.sqrt();
/// assert_eq!(q.nodes[0], -1.0);
/// assert!((q.nodes[1] - (1.0 - s6) / 5.0).abs() < 1e-15);
/// assert!((q.weights[2] - (16.0 - s6) / 18.0).abs() < 1e-15);
/// ```
pub fn lgr(n: usize) -> Result<Quadrature, GridError> {
    if n == 0 {
        return Err(GridError::TooFewNodes {
            family: "Legendre-Gauss-Radau",
            n,
            min: 1,
        });
    }
    let nf = n as f64;
    let mut nodes = vec![-1.0; n];
    for (i, node) in nodes.iter_mut().enumerate().skip(1) {
        let guess = -(2.0 * std::f64::consts::PI * i as f64 / (2.0 * nf - 1.0)).cos();
        *node = newton_root(guess, |x| {
            let (pn, pm) = legendre_pair(n, x);
            (pn.value + pm.value, pn.d1 + pm.d1)
        });
    }
    let weights = nodes
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            if i == 0 {
                2.0 / (nf * nf)
            } else {
                let (_, pm) = legendre_pair(n, x);
                (1.0 - x) / (nf * nf * pm.value * pm.value)
            }
        })
        .collect();
    Ok(Quadrature { nodes, weights })
}
