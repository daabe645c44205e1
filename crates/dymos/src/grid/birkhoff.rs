//! The Birkhoff integration matrix on LGL or CGL nodes (the grid of the Birkhoff transcription).
//!
//! With nodes $\tau_0 = -1 < \dots < \tau_N = 1$ and the Lagrange basis $\ell_j$ on them, the
//! Birkhoff matrix is $B_{ij} = \int_{-1}^{\tau_i} \ell_j(s)\,ds$: for node values $v$ of a
//! polynomial $p$ of degree $\le N$, $(B v)_i = \int_{-1}^{\tau_i} p$. So a state with rates
//! $V$ at the nodes has values $X = x_a + B V$ (Koeppen, Ross et al., *Fast mesh refinement in
//! pseudospectral optimal control*, and the Birkhoff method of Ross and Proulx), and
//! * row 0 is zero and the last row is the quadrature weights $w_j = \int_{-1}^{1}\ell_j$;
//! * $B \mathbf{1} = \tau + 1$;
//! * $B D = I - \mathbf{1} e_0^T$ for the differentiation matrix $D$ on the same nodes
//!   (integrating the derivative of the interpolant recovers it up to its initial value), and
//!   $D B v = v$ for $v$ sampled from a polynomial of degree $\le N - 1$.
//!
//! The matrix is built from an orthogonal expansion of the basis rather than from monomials or
//! barycentric weights, so it is stable for thousands of nodes:
//! * **LGL**: $\ell_j = \sum_{k=0}^{N} w_j P_k(\tau_j) P_k / \gamma_k$ with the discrete norms
//!   $\gamma_k = 2/(2k+1)$ for $k < N$ and $\gamma_N = 2/N$, and
//!   $\int_{-1}^{\tau} P_k = (P_{k+1}(\tau) - P_{k-1}(\tau))/(2k+1)$ for $k \ge 1$;
//! * **CGL**: $\ell_j = \sum_{k=0}^{N} \frac{2}{N c_k \tilde c_j} T_k(\tau_j) T_k$ with
//!   $c_0 = c_N = \tilde c_0 = \tilde c_N = 2$ and 1 otherwise, and for $k \ge 2$
//!   $\int_{-1}^{\tau} T_k = \frac12\bigl(\frac{T_{k+1}(\tau)}{k+1} - \frac{T_{k-1}(\tau)}{k-1}\bigr) - \frac{(-1)^k}{k^2 - 1}$.
//!
//! Both are one $n \times n$ by $n \times n$ product: $O(n^3)$ time, $O(n^2)$ memory
//! (a 1,000-node matrix is 8 MB and a few tenths of a second).

use super::cgl::cgl;
use super::legendre::legendre_eval;
use super::lgl::lgl;
use super::matrix::Matrix;
use crate::error::GridError;
use std::f64::consts::PI;

/// The node family of a Birkhoff grid (Dymos' `grid_type`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum BirkhoffNodes {
    /// Legendre-Gauss-Lobatto nodes (Dymos' default, `grid_type='lgl'`).
    #[default]
    Lgl,
    /// Chebyshev-Gauss-Lobatto nodes (`grid_type='cgl'`).
    Cgl,
}

impl BirkhoffNodes {
    /// The name used in messages and on the command line: `"lgl"` or `"cgl"`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Lgl => "lgl",
            Self::Cgl => "cgl",
        }
    }
}

/// The nodes, quadrature weights and Birkhoff matrix of one Birkhoff segment.
#[derive(Debug, Clone, PartialEq)]
pub struct BirkhoffGrid {
    /// The node family.
    pub family: BirkhoffNodes,
    /// The nodes $\tau_i$ on $[-1, 1]$, increasing, with both ends.
    pub nodes: Vec<f64>,
    /// The quadrature weights $w_j = \int_{-1}^1 \ell_j$ (the last row of `b`).
    pub weights: Vec<f64>,
    /// $B_{ij} = \int_{-1}^{\tau_i} \ell_j$, `n` by `n`.
    pub b: Matrix,
}

impl BirkhoffGrid {
    /// The `n`-node Birkhoff grid of the given family (`n >= 2`).
    ///
    /// # Errors
    /// [`GridError::TooFewNodes`] if `n < 2`.
    ///
    /// # Example
    /// ```
    /// use dymos::grid::{BirkhoffGrid, BirkhoffNodes};
    /// let g = BirkhoffGrid::new(BirkhoffNodes::Lgl, 3).unwrap();
    /// // integrate v = 2 tau (the rate of tau^2): tau^2 - 1 at the nodes
    /// let x = g.b.mul_vec(&[-2.0, 0.0, 2.0]);
    /// assert!(x[0].abs() < 1e-15 && (x[1] + 1.0).abs() < 1e-15 && x[2].abs() < 1e-15);
    /// ```
    pub fn new(family: BirkhoffNodes, n: usize) -> Result<Self, GridError> {
        let (nodes, weights, s, c) = match family {
            BirkhoffNodes::Lgl => lgl_factors(n)?,
            BirkhoffNodes::Cgl => cgl_factors(n)?,
        };
        let mut b = product(&s, &c, n);
        b.row_mut(0).fill(0.0);
        Ok(Self {
            family,
            nodes,
            weights,
            b,
        })
    }

    /// The number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether there are no nodes (never: a grid has at least two).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }
}

/// Nodes, weights, `S` (row `i`: the integrals to `tau_i` of the expansion polynomials, over
/// their norms) and `C` (row `k`: the expansion coefficients of every basis function).
type Factors = (Vec<f64>, Vec<f64>, Vec<Vec<f64>>, Vec<Vec<f64>>);

fn lgl_factors(n: usize) -> Result<Factors, GridError> {
    let q = lgl(n)?;
    let big_n = n - 1;
    // p[i][k] = P_k(tau_i), k = 0..=N+1
    let p: Vec<Vec<f64>> = q
        .nodes
        .iter()
        .map(|&x| legendre_row(big_n + 1, x))
        .collect();
    let s = p
        .iter()
        .zip(&q.nodes)
        .map(|(pi, &x)| {
            (0..=big_n)
                .map(|k| match k {
                    0 => (x + 1.0) / 2.0,
                    // (2k+1)/2 * (P_{k+1} - P_{k-1})/(2k+1)
                    k if k < big_n => (pi[k + 1] - pi[k - 1]) / 2.0,
                    // the discrete norm 2/N of P_N on the LGL nodes
                    k => big_n as f64 / 2.0 * (pi[k + 1] - pi[k - 1]) / (2.0 * k as f64 + 1.0),
                })
                .collect()
        })
        .collect();
    let c = (0..=big_n)
        .map(|k| (0..n).map(|j| q.weights[j] * p[j][k]).collect())
        .collect();
    Ok((q.nodes, q.weights, s, c))
}

/// `P_0(x), ..., P_m(x)` by Bonnet's recurrence.
fn legendre_row(m: usize, x: f64) -> Vec<f64> {
    let mut row = Vec::with_capacity(m + 1);
    row.push(1.0);
    if m >= 1 {
        row.push(x);
    }
    for k in 1..m {
        let kf = k as f64;
        row.push(((2.0 * kf + 1.0) * x * row[k] - kf * row[k - 1]) / (kf + 1.0));
    }
    debug_assert!((row[m] - legendre_eval(m, x).value).abs() < 1e-12);
    row
}

fn cgl_factors(n: usize) -> Result<Factors, GridError> {
    let q = cgl(n)?;
    let big_n = n - 1;
    let nf = big_n as f64;
    // tau_i = cos(pi (N - i) / N), so T_k(tau_i) = cos(pi k (N - i) / N): a table look-up with
    // an exact integer argument reduction.
    let table: Vec<f64> = (0..2 * big_n).map(|m| (PI * m as f64 / nf).cos()).collect();
    let t = |k: usize, i: usize| table[(k * (big_n - i)) % (2 * big_n)];
    let s = (0..n)
        .map(|i| {
            let x = q.nodes[i];
            (0..=big_n)
                .map(|k| match k {
                    0 => x + 1.0,
                    1 => (x * x - 1.0) / 2.0,
                    k => {
                        let kf = k as f64;
                        let sign = if k % 2 == 0 { 1.0 } else { -1.0 };
                        0.5 * (t(k + 1, i) / (kf + 1.0) - t(k - 1, i) / (kf - 1.0))
                            - sign / (kf * kf - 1.0)
                    }
                })
                .collect()
        })
        .collect();
    let end = |m: usize| if m == 0 || m == big_n { 2.0 } else { 1.0 };
    let c = (0..=big_n)
        .map(|k| {
            (0..n)
                .map(|j| 2.0 / (nf * end(k) * end(j)) * t(k, j))
                .collect()
        })
        .collect();
    Ok((q.nodes, q.weights, s, c))
}

/// `S C` as an `n` by `n` matrix (row-major accumulation, which vectorizes).
///
/// Rows of `S` are taken [`ROWS`] at a time and columns [`COLS`] at a time, so that each
/// stretch of a row of `C` is read once for several rows of the product while their
/// stretches stay in cache (the plain row-by-row product streams all of `C`, 8 MB at
/// 1,000 nodes, once per row). Every entry still sums its terms in increasing `k`: the
/// same bits as the plain product.
fn product(s: &[Vec<f64>], c: &[Vec<f64>], n: usize) -> Matrix {
    let mut b = Matrix::zeros(n, n);
    for i0 in (0..n).step_by(ROWS) {
        let i1 = (i0 + ROWS).min(n);
        for j0 in (0..n).step_by(COLS) {
            let j1 = (j0 + COLS).min(n);
            for (k, ck) in c.iter().enumerate() {
                let ck = &ck[j0..j1];
                for (i, si) in s.iter().enumerate().take(i1).skip(i0) {
                    let a = si[k];
                    let row = &mut b.row_mut(i)[j0..j1];
                    for (r, &v) in row.iter_mut().zip(ck) {
                        *r += a * v;
                    }
                }
            }
        }
    }
    b
}

/// Rows of the product computed together (see [`product`]).
const ROWS: usize = 8;
/// Columns of the product computed together: `ROWS` stretches of 2 KB stay in L1.
const COLS: usize = 256;
