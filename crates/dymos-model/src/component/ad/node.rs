//! One node's derivatives by dual numbers.
//!
//! A node with `n` input scalars needs `n` passes of [`Dual64`] for its Jacobian and
//! `n (n + 1) / 2` passes of [`HyperDual64`] for its weighted Hessian; every pass repeats
//! the function's own bookkeeping (name lookups, table searches, branches). With
//! [`DualSVec64`] and [`Dual2SVec64`] of a fixed width `N >= n` the function runs once per
//! node and carries the whole gradient (and Hessian) through every operation: on the
//! minimum-time climb's ODE the Hessian's share of the solve fell from 26% to 6%. Widths
//! are bucketed (2, 4, 6, 8) to bound the number of monomorphizations; wider nodes keep
//! the scalar passes.

use super::{AdComponent, AdFunction};
use num_dual::{Dual2SVec64, Dual64, DualSVec64, HyperDual64};

/// The widest node that takes the one-pass path.
const MAX_WIDTH: usize = 8;

/// Run `$method::<N>($args)` on `$self` with the smallest bucketed width `N >= $n`.
macro_rules! with_width {
    ($self:ident, $n:expr, $method:ident ( $($arg:expr),* )) => {
        match $n {
            0..=2 => $self.$method::<2>($($arg),*),
            3..=4 => $self.$method::<4>($($arg),*),
            5..=6 => $self.$method::<6>($($arg),*),
            _ => $self.$method::<8>($($arg),*),
        }
    };
}

impl<F: AdFunction> AdComponent<F> {
    /// One node's dense Jacobian at the inputs `x`: `jac[i * n_in + j] = d y_i / d x_j`.
    pub(super) fn node_jacobian(&self, x: &[f64], jac: &mut [f64]) {
        if x.is_empty() {
            // No inputs: an empty Jacobian, and nothing to evaluate.
        } else if x.len() <= MAX_WIDTH {
            with_width!(self, x.len(), jacobian_width(x, jac))
        } else {
            self.jacobian_passes(x, jac)
        }
    }

    /// One node's weighted Hessian `sum_i w_i d^2 y_i / dx_a dx_b` at the inputs `x`, lower
    /// triangle row by row (`a` outer, `b <= a` inner).
    pub(super) fn node_hessian(&self, x: &[f64], w: &[f64], hess: &mut [f64]) {
        if x.is_empty() {
            // No inputs: an empty Hessian.
        } else if x.len() <= MAX_WIDTH {
            with_width!(self, x.len(), hessian_width(x, w, hess))
        } else {
            self.hessian_passes(x, w, hess)
        }
    }

    fn jacobian_width<const N: usize>(&self, x: &[f64], jac: &mut [f64]) {
        let n_in = x.len();
        let xd: Vec<DualSVec64<N>> = x
            .iter()
            .enumerate()
            .map(|(j, &v)| DualSVec64::<N>::from_re(v).derivative(j))
            .collect();
        let mut y = vec![DualSVec64::<N>::from_re(0.0); jac.len() / n_in];
        self.eval_node(&xd, &mut y);
        for (i, yi) in y.iter().enumerate() {
            let row = &mut jac[i * n_in..(i + 1) * n_in];
            match &yi.eps.0 {
                Some(g) => row.iter_mut().enumerate().for_each(|(j, r)| *r = g[j]),
                None => row.fill(0.0),
            }
        }
    }

    fn hessian_width<const N: usize>(&self, x: &[f64], w: &[f64], hess: &mut [f64]) {
        let xd: Vec<Dual2SVec64<N>> = x
            .iter()
            .enumerate()
            .map(|(j, &v)| Dual2SVec64::<N>::from_re(v).derivative(j))
            .collect();
        let mut y = vec![Dual2SVec64::<N>::from_re(0.0); w.len()];
        self.eval_node(&xd, &mut y);
        hess.fill(0.0);
        for (yi, &wi) in y.iter().zip(w) {
            let Some(h) = &yi.v2.0 else { continue };
            let mut p = 0;
            for a in 0..x.len() {
                for b in 0..=a {
                    hess[p] += wi * h[(a, b)];
                    p += 1;
                }
            }
        }
    }

    /// The Jacobian by one [`Dual64`] pass per input.
    fn jacobian_passes(&self, x: &[f64], jac: &mut [f64]) {
        let n_in = x.len();
        let mut xd: Vec<Dual64> = x.iter().map(|&v| Dual64::from(v)).collect();
        let mut y = vec![Dual64::from(0.0); jac.len() / n_in];
        for j in 0..n_in {
            xd[j].eps = 1.0;
            y.iter_mut().for_each(|v| *v = Dual64::from(0.0));
            self.eval_node(&xd, &mut y);
            for (i, yi) in y.iter().enumerate() {
                jac[i * n_in + j] = yi.eps;
            }
            xd[j].eps = 0.0;
        }
    }

    /// The weighted Hessian by one [`HyperDual64`] pass per pair of inputs.
    fn hessian_passes(&self, x: &[f64], w: &[f64], hess: &mut [f64]) {
        let mut xd: Vec<HyperDual64> = x.iter().map(|&v| HyperDual64::from(v)).collect();
        let mut y = vec![HyperDual64::from(0.0); w.len()];
        let mut p = 0;
        for a in 0..x.len() {
            for b in 0..=a {
                xd[a].eps1 = 1.0;
                xd[b].eps2 = 1.0;
                y.iter_mut().for_each(|v| *v = HyperDual64::from(0.0));
                self.eval_node(&xd, &mut y);
                hess[p] = y.iter().zip(w).map(|(yi, wi)| wi * yi.eps1eps2).sum();
                p += 1;
                xd[a].eps1 = 0.0;
                xd[b].eps2 = 0.0;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::component::ExplicitComponent;
    use crate::component::ad::{AdSetup, AdVals, AdValsMut, Scalar};

    /// `y_0 = sum_j sin(x_j) x_{j+1}^2 + exp(x_0 / 3)`, `y_1 = prod_j (1 + x_j^2)^(1/2) /
    /// (2 + cos x_0)`, `y_2 = x_0` (linear: a zero Hessian), over `n` inputs.
    struct Mixed(usize);

    impl AdFunction for Mixed {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_input("x", self.0);
            s.add_output("y", 3);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            let x = &i["x"];
            let n = x.len();
            let mut s = (x[0] / 3.0).exp();
            let mut p = D::from(1.0);
            for j in 0..n {
                s += x[j].sin() * x[(j + 1) % n].powi(2);
                p *= (x[j] * x[j] + 1.0).sqrt();
            }
            let y = &mut o["y"];
            y[0] = s;
            y[1] = p / (x[0].cos() + 2.0);
            y[2] = x[0];
        }
    }

    /// A function of no inputs: constant outputs.
    struct Constant;

    impl AdFunction for Constant {
        fn setup(&mut self, s: &mut AdSetup) {
            s.add_output("c", 2);
        }
        fn compute<D: Scalar>(&self, _: &AdVals<D>, o: &mut AdValsMut<D>) {
            let c = &mut o["c"];
            c[0] = D::from(1.5);
            c[1] = D::from(-2.0);
        }
    }

    #[test]
    fn a_function_of_no_inputs_has_empty_derivatives() {
        let mut c = AdComponent::new(Constant);
        c.setup(&mut crate::component::ComponentSetup::default());
        let (mut jac, mut hess) = (Vec::new(), Vec::new());
        c.node_jacobian(&[], &mut jac);
        c.node_hessian(&[], &[1.0, 1.0], &mut hess);
        assert!(jac.is_empty() && hess.is_empty());
    }

    fn component(n: usize) -> AdComponent<Mixed> {
        let mut c = AdComponent::new(Mixed(n));
        let mut s = crate::component::ComponentSetup::default();
        c.setup(&mut s);
        c
    }

    /// Every bucket (and the widths that pad it) agrees with the scalar passes to rounding.
    #[test]
    fn one_pass_matches_the_scalar_passes() {
        for n in 1..=MAX_WIDTH {
            let c = component(n);
            let x: Vec<f64> = (0..n)
                .map(|j| 0.3 + 0.7 * j as f64 - 0.11 * (j * j) as f64)
                .collect();
            let w = [0.7, -1.3, 2.0];
            let (mut j1, mut j2) = (vec![0.0; 3 * n], vec![1.0; 3 * n]);
            c.node_jacobian(&x, &mut j1);
            c.jacobian_passes(&x, &mut j2);
            let tri = n * (n + 1) / 2;
            let (mut h1, mut h2) = (vec![5.0; tri], vec![0.0; tri]);
            c.node_hessian(&x, &w, &mut h1);
            c.hessian_passes(&x, &w, &mut h2);
            for (a, b) in j1.iter().zip(&j2).chain(h1.iter().zip(&h2)) {
                assert!(
                    (a - b).abs() <= 1e-13 * b.abs().max(1.0),
                    "n = {n}: {a} vs {b}"
                );
            }
            // The linear output contributes nothing but its weight times zero.
            assert_eq!(j1[2 * n], 1.0);
        }
    }
}
