//! Legendre-Gauss-Lobatto (LGL) nodes and weights.
//!
//! For $n \ge 2$ nodes: $\tau_0 = -1$, $\tau_{n-1} = 1$, and the interior nodes are the roots of
//! $P'_{n-1}$. The weights are $w_i = \dfrac{2}{n(n-1)\,P_{n-1}(\tau_i)^2}$. The rule integrates
//! polynomials of degree $\le 2n - 3$ exactly.

use super::legendre::legendre_eval;
use super::newton::newton_root;
use super::quadrature::Quadrature;
use crate::error::GridError;

/// The `n` Legendre-Gauss-Lobatto nodes and weights on $[-1, 1]$, for `n >= 2`.
///
/// Nodes: $\pm 1$ and the roots of $P'_{n-1}$; weights $w_i = 2/(n(n-1)P_{n-1}(\tau_i)^2)$;
/// exact for polynomials of degree $\le 2n - 3$. A Gauss-Lobatto segment of order $k$ uses
/// `lgl(k)`.
///
/// The interior nodes are found by Newton's method on $P'_{n-1}$ from the
/// Chebyshev-Gauss-Lobatto points $-\cos(\pi i/(n-1))$; the left half is computed and mirrored,
/// so the set is exactly symmetric (and contains exactly 0 for odd `n`).
///
/// # Errors
/// [`GridError::TooFewNodes`] if `n < 2`.
///
/// # Example
/// ```
/// use dymos::grid::lgl;
/// let q = lgl(3).unwrap();
/// assert_eq!(q.nodes, vec![-1.0, 0.0, 1.0]);
/// assert!((q.weights[1] - 4.0 / 3.0).abs() < 1e-15);
/// ```
pub fn lgl(n: usize) -> Result<Quadrature, GridError> {
    if n < 2 {
        return Err(GridError::TooFewNodes {
            family: "Legendre-Gauss-Lobatto",
            n,
            min: 2,
        });
    }
    let deg = n - 1;
    let mut nodes = vec![0.0; n];
    nodes[0] = -1.0;
    nodes[n - 1] = 1.0;
    for i in 1..n.div_ceil(2) {
        if 2 * i == deg {
            continue; // the centre node of an odd set is exactly 0
        }
        let guess = -(std::f64::consts::PI * i as f64 / deg as f64).cos();
        let x = newton_root(guess, |x| {
            let e = legendre_eval(deg, x);
            (e.d1, e.d2)
        });
        nodes[i] = x;
        nodes[n - 1 - i] = -x;
    }
    let scale = 2.0 / (n as f64 * deg as f64);
    let weights = nodes
        .iter()
        .map(|&x| {
            let p = legendre_eval(deg, x).value;
            scale / (p * p)
        })
        .collect();
    Ok(Quadrature { nodes, weights })
}
