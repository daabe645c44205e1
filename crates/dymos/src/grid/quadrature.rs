//! A set of quadrature nodes on $[-1, 1]$ with their weights.

/// Quadrature nodes on $[-1, 1]$, sorted increasingly, with their weights.
///
/// $\int_{-1}^{1} p(\tau)\,d\tau \approx \sum_i w_i\, p(\tau_i)$.
#[derive(Debug, Clone, PartialEq)]
pub struct Quadrature {
    /// The nodes $\tau_i$, strictly increasing in $[-1, 1]$.
    pub nodes: Vec<f64>,
    /// The weights $w_i$, one per node.
    pub weights: Vec<f64>,
}

impl Quadrature {
    /// The number of nodes.
    pub fn len(&self) -> usize {
        self.nodes.len()
    }

    /// Whether there are no nodes (never true for the node families of this crate).
    pub fn is_empty(&self) -> bool {
        self.nodes.is_empty()
    }

    /// Applies the rule to `f`: $\sum_i w_i f(\tau_i)$.
    ///
    /// # Example
    /// ```
    /// use dymos::grid::lgl;
    /// let q = lgl(3).unwrap();
    /// // Simpson's rule integrates x^2 exactly: 2/3
    /// assert!((q.integrate(|x| x * x) - 2.0 / 3.0).abs() < 1e-15);
    /// ```
    pub fn integrate(&self, f: impl Fn(f64) -> f64) -> f64 {
        self.nodes
            .iter()
            .zip(&self.weights)
            .map(|(&x, &w)| w * f(x))
            .sum()
    }
}
