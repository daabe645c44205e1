//! Legendre polynomials and their first two derivatives by three-term recurrences.
//!
//! The values follow Bonnet's recurrence
//! $(k+1) P_{k+1}(x) = (2k+1)\,x\,P_k(x) - k\,P_{k-1}(x)$,
//! and the derivatives the recurrences
//! $P'_{k+1} = P'_{k-1} + (2k+1) P_k$ and $P''_{k+1} = P''_{k-1} + (2k+1) P'_k$,
//! which stay exact at $x = \pm 1$ (unlike the closed form with $1/(x^2 - 1)$).

/// The value and the first two derivatives of a Legendre polynomial at one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LegendreEval {
    /// $P_n(x)$.
    pub value: f64,
    /// $P'_n(x)$.
    pub d1: f64,
    /// $P''_n(x)$.
    pub d2: f64,
}

/// Evaluates $P_n$, $P'_n$ and $P''_n$ at `x`.
///
/// # Example
/// ```
/// use dymos::grid::legendre_eval;
/// // P_2(x) = (3x^2 - 1)/2, P_2' = 3x, P_2'' = 3
/// let e = legendre_eval(2, 0.5);
/// assert!((e.value - (-0.125)).abs() < 1e-15);
/// assert!((e.d1 - 1.5).abs() < 1e-15);
/// assert!((e.d2 - 3.0).abs() < 1e-15);
/// ```
pub fn legendre_eval(n: usize, x: f64) -> LegendreEval {
    let (this, _) = legendre_pair(n, x);
    this
}

/// Evaluates $P_n(x)$.
///
/// # Example
/// ```
/// use dymos::grid::legendre;
/// assert_eq!(legendre(3, 1.0), 1.0);
/// assert!((legendre(3, 0.5) - (-0.4375)).abs() < 1e-15);
/// ```
pub fn legendre(n: usize, x: f64) -> f64 {
    legendre_eval(n, x).value
}

/// Evaluates $P_n$ and $P_{n-1}$ (with derivatives) at `x`; for `n = 0` the second is zero.
pub(crate) fn legendre_pair(n: usize, x: f64) -> (LegendreEval, LegendreEval) {
    // (p, d1, d2) of P_{k-1} and P_k, starting at k = 0 with P_{-1} = 0.
    let mut prev = LegendreEval {
        value: 0.0,
        d1: 0.0,
        d2: 0.0,
    };
    let mut cur = LegendreEval {
        value: 1.0,
        d1: 0.0,
        d2: 0.0,
    };
    for k in 0..n {
        let kf = k as f64;
        let two_k1 = 2.0 * kf + 1.0;
        let next = LegendreEval {
            value: (two_k1 * x * cur.value - kf * prev.value) / (kf + 1.0),
            d1: prev.d1 + two_k1 * cur.value,
            d2: prev.d2 + two_k1 * cur.d1,
        };
        prev = cur;
        cur = next;
    }
    (cur, prev)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_closed_forms() {
        for &x in &[-1.0, -0.7, -0.1, 0.0, 0.3, 0.9, 1.0] {
            let p4 = (35.0 * x * x * x * x - 30.0 * x * x + 3.0) / 8.0;
            let d4 = (140.0 * x * x * x - 60.0 * x) / 8.0;
            let dd4 = (420.0 * x * x - 60.0) / 8.0;
            let e = legendre_eval(4, x);
            assert!((e.value - p4).abs() < 1e-14);
            assert!((e.d1 - d4).abs() < 1e-13);
            assert!((e.d2 - dd4).abs() < 1e-13);
        }
    }

    #[test]
    fn endpoint_values() {
        for n in 0..30 {
            let nf = n as f64;
            let e = legendre_eval(n, 1.0);
            assert!((e.value - 1.0).abs() < 1e-13);
            assert!((e.d1 - nf * (nf + 1.0) / 2.0).abs() < 1e-10 * (1.0 + nf * nf));
            let m = legendre_eval(n, -1.0);
            let sign = if n % 2 == 0 { 1.0 } else { -1.0 };
            assert!((m.value - sign).abs() < 1e-13);
        }
    }
}
