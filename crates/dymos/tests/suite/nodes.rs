//! LGL and LGR nodes and weights against 50-digit mpmath references, closed forms and
//! quadrature exactness.

use dymos::GridError;
use dymos::grid::{lgl, lgr};

#[path = "../data/nodes.rs"]
mod data;

fn assert_close(a: &[f64], b: &[f64], tol: f64, what: &str) {
    assert_eq!(a.len(), b.len(), "{what}: lengths");
    for (i, (x, y)) in a.iter().zip(b).enumerate() {
        assert!((x - y).abs() <= tol, "{what}[{i}]: {x} vs {y}");
    }
}

#[test]
fn lgl_matches_mpmath() {
    for &(n, nodes, weights) in data::LGL {
        let q = lgl(n).unwrap();
        assert_close(&q.nodes, nodes, 4e-16, &format!("LGL n={n} nodes"));
        assert_close(&q.weights, weights, 1e-14, &format!("LGL n={n} weights"));
    }
}

#[test]
fn lgr_matches_mpmath() {
    for &(n, nodes, weights) in data::LGR {
        let q = lgr(n).unwrap();
        assert_close(&q.nodes, nodes, 4e-16, &format!("LGR n={n} nodes"));
        assert_close(&q.weights, weights, 1e-14, &format!("LGR n={n} weights"));
    }
}

#[test]
fn lgl_closed_form_n3() {
    let q = lgl(3).unwrap();
    assert_eq!(q.nodes, vec![-1.0, 0.0, 1.0]);
    assert_close(&q.weights, &[1.0 / 3.0, 4.0 / 3.0, 1.0 / 3.0], 1e-15, "w");
}

#[test]
fn lgr_closed_form_n3() {
    let q = lgr(3).unwrap();
    let s = 6f64.sqrt();
    assert_close(
        &q.nodes,
        &[-1.0, (1.0 - s) / 5.0, (1.0 + s) / 5.0],
        1e-15,
        "x",
    );
    assert_close(
        &q.weights,
        &[2.0 / 9.0, (16.0 + s) / 18.0, (16.0 - s) / 18.0],
        1e-15,
        "w",
    );
}

fn monomial_integral(k: usize) -> f64 {
    if k % 2 == 1 {
        0.0
    } else {
        2.0 / (k as f64 + 1.0)
    }
}

#[test]
fn lgl_quadrature_exact_to_degree_2n_minus_3() {
    for n in 2..=40 {
        let q = lgl(n).unwrap();
        for k in 0..=(2 * n - 3) {
            let got = q.integrate(|x| x.powi(k as i32));
            assert!(
                (got - monomial_integral(k)).abs() < 1e-13,
                "LGL n={n} k={k}: {got}"
            );
        }
        // and not beyond: x^(2n-2) is not integrated exactly (the error shrinks fast with n)
        if n > 10 {
            continue;
        }
        let k = 2 * n - 2;
        let got = q.integrate(|x| x.powi(k as i32));
        assert!(
            (got - monomial_integral(k)).abs() > 1e-10,
            "LGL n={n} too exact"
        );
    }
}

#[test]
fn lgr_quadrature_exact_to_degree_2n_minus_2() {
    for n in 1..=40 {
        let q = lgr(n).unwrap();
        for k in 0..=(2 * n - 2) {
            let got = q.integrate(|x| x.powi(k as i32));
            assert!(
                (got - monomial_integral(k)).abs() < 1e-13,
                "LGR n={n} k={k}: {got}"
            );
        }
        if n > 10 {
            continue;
        }
        let k = 2 * n - 1;
        let got = q.integrate(|x| x.powi(k as i32));
        assert!(
            (got - monomial_integral(k)).abs() > 1e-10,
            "LGR n={n} too exact"
        );
    }
}

#[test]
fn large_sets_are_sorted_symmetric_and_in_range() {
    for n in [20, 50, 100] {
        let a = lgl(n).unwrap();
        let r = lgr(n).unwrap();
        for q in [&a, &r] {
            assert!(q.nodes.windows(2).all(|w| w[1] > w[0]), "n={n} not sorted");
            assert!(q.nodes.iter().all(|x| (-1.0..=1.0).contains(x)));
            assert!((q.weights.iter().sum::<f64>() - 2.0).abs() < 1e-13);
            assert!(q.weights.iter().all(|&w| w > 0.0));
        }
        assert!(*r.nodes.last().unwrap() < 1.0);
        for i in 0..n {
            assert_eq!(a.nodes[i], -a.nodes[n - 1 - i]);
        }
    }
}

#[test]
fn too_few_nodes() {
    assert!(matches!(
        lgl(1),
        Err(GridError::TooFewNodes { n: 1, min: 2, .. })
    ));
    assert!(matches!(
        lgl(0),
        Err(GridError::TooFewNodes { n: 0, min: 2, .. })
    ));
    assert!(matches!(
        lgr(0),
        Err(GridError::TooFewNodes { n: 0, min: 1, .. })
    ));
    let msg = lgl(1).unwrap_err().to_string();
    assert!(
        msg.contains("Legendre-Gauss-Lobatto") && msg.contains("n >= 2"),
        "{msg}"
    );
}

/// The largest segment order a grid accepts keeps the collocation derivatives accurate:
/// the Lagrange differentiation matrix on the Radau segment's nodes (LGR plus the end) and
/// on the LGL nodes differentiates `sin 3x` to 1e-11 at `MAX_ORDER` (the error grows like
/// `n^2` epsilon, about 7e-12 here), and the order above it is refused by name.
#[test]
fn the_maximum_order_keeps_the_derivatives_accurate() {
    use dymos::grid::{GridSpec, MAX_ORDER, differentiation_matrix};
    let worst = |nodes: &[f64], at: &[f64]| {
        let d = differentiation_matrix(nodes, at).unwrap();
        let f: Vec<f64> = nodes.iter().map(|&x| (3.0 * x).sin()).collect();
        let df = d.mul_vec(&f);
        at.iter()
            .zip(&df)
            .map(|(&x, &v)| (v - 3.0 * (3.0 * x).cos()).abs())
            .fold(0.0, f64::max)
    };
    let q = lgr(MAX_ORDER).unwrap();
    let mut radau = q.nodes.clone();
    radau.push(1.0);
    let e = worst(&radau, &q.nodes);
    assert!(e < 1e-11, "Radau order {MAX_ORDER}: derivative error {e}");
    let g = lgl(MAX_ORDER - 1).unwrap();
    let e = worst(&g.nodes, &g.nodes);
    assert!(
        e < 1e-11,
        "Gauss-Lobatto order {}: derivative error {e}",
        MAX_ORDER - 1
    );

    assert!(GridSpec::radau(2, MAX_ORDER).build().is_ok());
    assert!(GridSpec::gauss_lobatto(2, MAX_ORDER - 1).build().is_ok());
    for spec in [
        GridSpec::radau(10, MAX_ORDER + 1),
        GridSpec::gauss_lobatto(10, MAX_ORDER + 2),
        GridSpec::radau(10, 99999),
    ] {
        let e = spec.build().unwrap_err();
        assert!(
            matches!(e, GridError::OrderTooHigh { max: MAX_ORDER, .. }),
            "{e}"
        );
    }
}
