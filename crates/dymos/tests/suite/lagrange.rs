//! Lagrange interpolation and differentiation matrices reproduce polynomials exactly.

use crate::common;

use common::{Lcg, poly};
use dymos::GridError;
use dymos::grid::{differentiation_matrix, interpolation_matrix, lgl, lgr};

fn check_exact(x: &[f64], rng: &mut Lcg, tol: f64) {
    let n = x.len();
    let y: Vec<f64> = (0..17)
        .map(|_| rng.uniform(-1.0, 1.0))
        .chain(x.iter().copied())
        .collect();
    let l = interpolation_matrix(x, &y).unwrap();
    let d = differentiation_matrix(x, &y).unwrap();
    for deg in 0..n {
        let c: Vec<f64> = (0..=deg).map(|_| rng.uniform(-1.0, 1.0)).collect();
        let px: Vec<f64> = x.iter().map(|&t| poly(&c, t).0).collect();
        let (lv, dv) = (l.mul_vec(&px), d.mul_vec(&px));
        for (i, &t) in y.iter().enumerate() {
            let (v, dp) = poly(&c, t);
            assert!(
                (lv[i] - v).abs() < tol,
                "n={n} deg={deg} L at {t}: {} vs {v}",
                lv[i]
            );
            assert!(
                (dv[i] - dp).abs() < tol,
                "n={n} deg={deg} D at {t}: {} vs {dp}",
                dv[i]
            );
        }
    }
}

#[test]
fn exact_on_lgl_and_lgr_nodes() {
    let mut rng = Lcg::new(42);
    for n in 1..=12 {
        if n >= 2 {
            check_exact(&lgl(n).unwrap().nodes, &mut rng, 1e-12);
        }
        let mut r = lgr(n).unwrap().nodes;
        check_exact(&r, &mut rng, 1e-12);
        r.push(1.0); // the Radau state nodes
        check_exact(&r, &mut rng, 1e-12);
    }
}

#[test]
fn exact_on_random_nodes() {
    let mut rng = Lcg::new(7);
    for n in 1..=6 {
        // well-separated random nodes: jittered equispaced points
        let x: Vec<f64> = (0..n)
            .map(|i| -1.0 + (2.0 * i as f64 + 1.0 + rng.uniform(-0.4, 0.4)) / n as f64)
            .collect();
        check_exact(&x, &mut rng, 1e-12);
    }
}

#[test]
fn rows_sum_to_one_and_zero() {
    let x = lgr(5).unwrap().nodes;
    let l = interpolation_matrix(&x, &[0.123, 1.0]).unwrap();
    let d = differentiation_matrix(&x, &x).unwrap();
    for i in 0..2 {
        assert!((l.row(i).iter().sum::<f64>() - 1.0).abs() < 1e-14);
    }
    for i in 0..x.len() {
        assert!(d.row(i).iter().sum::<f64>().abs() < 1e-12);
    }
}

#[test]
fn rejects_bad_nodes() {
    assert!(matches!(
        interpolation_matrix(&[], &[0.0]),
        Err(GridError::TooFewNodes { n: 0, .. })
    ));
    assert!(matches!(
        differentiation_matrix(&[0.0, 0.5, 0.0], &[0.1]),
        Err(GridError::DuplicateNodes { i: 0, j: 2, .. })
    ));
    assert!(matches!(
        interpolation_matrix(&[0.0, f64::NAN], &[0.1]),
        Err(GridError::DuplicateNodes { i: 1, .. })
    ));
}
