//! The Gauss-Lobatto Hermite matrices are exact for polynomials of degree <= 2m - 1.

use crate::common;

use common::{Lcg, poly};
use dymos::GridError;
use dymos::grid::{HermiteMatrices, lgl};

/// For each order, random polynomials of degree <= 2m-1 (m discretization nodes) must map
/// exactly from (values, derivatives) at the even LGL nodes to the odd LGL nodes.
#[test]
fn exact_for_gauss_lobatto_orders() {
    let mut rng = Lcg::new(2024);
    for order in [3, 5, 7, 9] {
        let h = HermiteMatrices::gauss_lobatto(order).unwrap();
        let nodes = lgl(order).unwrap().nodes;
        let disc: Vec<f64> = nodes.iter().copied().step_by(2).collect();
        let col: Vec<f64> = nodes.iter().copied().skip(1).step_by(2).collect();
        let m = disc.len();
        assert_eq!((h.a_i.nrows(), h.a_i.ncols()), (col.len(), m));
        for deg in 0..2 * m {
            for _ in 0..3 {
                let c: Vec<f64> = (0..=deg).map(|_| rng.uniform(-2.0, 2.0)).collect();
                let xd: Vec<f64> = disc.iter().map(|&t| poly(&c, t).0).collect();
                let fd: Vec<f64> = disc.iter().map(|&t| poly(&c, t).1).collect();
                let ai = h.a_i.mul_vec(&xd);
                let bi = h.b_i.mul_vec(&fd);
                let ad = h.a_d.mul_vec(&xd);
                let bd = h.b_d.mul_vec(&fd);
                for (i, &t) in col.iter().enumerate() {
                    let (v, d) = poly(&c, t);
                    assert!(
                        (ai[i] + bi[i] - v).abs() < 1e-12,
                        "order {order} deg {deg} value"
                    );
                    assert!(
                        (ad[i] + bd[i] - d).abs() < 1e-12,
                        "order {order} deg {deg} rate"
                    );
                }
            }
        }
    }
}

/// The time scaling of the documented convention: x(t) on a segment of duration dt.
#[test]
fn time_scaling_convention() {
    let h = HermiteMatrices::gauss_lobatto(3).unwrap();
    // x(t) = t^3 on t in [t0, t0 + dt]; tau = 2 (t - t0)/dt - 1
    let (t0, dt) = (0.7, 2.5);
    let t_of = |tau: f64| t0 + (tau + 1.0) * dt / 2.0;
    let td = [t_of(-1.0), t_of(1.0)];
    let tc = t_of(0.0);
    let xd: Vec<f64> = td.iter().map(|t| t * t * t).collect();
    let fd: Vec<f64> = td.iter().map(|t| 3.0 * t * t).collect();
    let s = dt / 2.0;
    let xc = h.a_i.mul_vec(&xd)[0] + s * h.b_i.mul_vec(&fd)[0];
    let xdot = h.a_d.mul_vec(&xd)[0] / s + h.b_d.mul_vec(&fd)[0];
    assert!((xc - tc * tc * tc).abs() < 1e-12);
    assert!((xdot - 3.0 * tc * tc).abs() < 1e-12);
}

#[test]
fn hermite_simpson_closed_form() {
    let h = HermiteMatrices::gauss_lobatto(3).unwrap();
    assert_eq!(h.a_i.row(0), &[0.5, 0.5]);
    assert_eq!(h.b_i.row(0), &[0.25, -0.25]);
    assert_eq!(h.a_d.row(0), &[-0.75, 0.75]);
    assert_eq!(h.b_d.row(0), &[-0.25, -0.25]);
}

#[test]
fn rejects_bad_orders_and_nodes() {
    assert!(matches!(
        HermiteMatrices::gauss_lobatto(4),
        Err(GridError::EvenGaussLobattoOrder {
            order: 4,
            suggestion: 5,
            ..
        })
    ));
    assert!(matches!(
        HermiteMatrices::gauss_lobatto(1),
        Err(GridError::OrderTooLow {
            order: 1,
            min: 3,
            ..
        })
    ));
    assert!(matches!(
        HermiteMatrices::new(&[], &[0.0]),
        Err(GridError::TooFewNodes { .. })
    ));
    assert!(matches!(
        HermiteMatrices::new(&[0.0, 0.0], &[0.5]),
        Err(GridError::DuplicateNodes { .. })
    ));
}
