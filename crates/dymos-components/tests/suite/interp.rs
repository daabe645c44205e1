//! Interpolation: polynomial reproduction where each method must be exact, exact derivatives
//! from the dual numbers against finite differences and closed forms, n-D tensor products,
//! errors, and the component's partials.

use dymos_components::interp::{Extrapolation, GridInterp, Interp1d, InterpError, Method};
use num_dual::{first_derivative, second_derivative};

const METHODS: [Method; 4] = [
    Method::Linear,
    Method::Cubic,
    Method::NaturalCubic,
    Method::Akima,
];

/// A non-uniform grid.
fn grid() -> Vec<f64> {
    vec![-1.0, -0.4, 0.3, 0.5, 1.2, 2.0, 2.1, 3.5]
}

/// Query points inside, on knots, and outside (extrapolation).
fn queries() -> Vec<f64> {
    vec![-1.7, -1.0, -0.7, 0.0, 0.3, 0.41, 1.9, 2.05, 3.0, 3.5, 4.2]
}

fn cubic(x: f64) -> f64 {
    0.5 - 1.2 * x + 0.7 * x * x + 0.3 * x * x * x
}

#[test]
fn every_method_is_exact_on_linear_data() {
    let x = grid();
    let y: Vec<f64> = x.iter().map(|&v| 2.0 - 3.0 * v).collect();
    for m in METHODS {
        let f = Interp1d::new(&x, &y, m).unwrap();
        for q in queries() {
            let (v, d) = first_derivative(|z| f.eval(z), q);
            assert!((v - (2.0 - 3.0 * q)).abs() < 1e-12, "{m:?} at {q}: {v}");
            assert!((d + 3.0).abs() < 1e-12, "{m:?} slope at {q}: {d}");
        }
    }
}

#[test]
fn not_a_knot_spline_is_exact_on_cubic_data_with_derivatives() {
    let x = grid();
    let y: Vec<f64> = x.iter().map(|&v| cubic(v)).collect();
    let f = Interp1d::new(&x, &y, Method::Cubic).unwrap();
    for q in queries() {
        let (v, d1, d2) = second_derivative(|z| f.eval(z), q);
        assert!((v - cubic(q)).abs() < 1e-11, "at {q}: {v} vs {}", cubic(q));
        let e1 = -1.2 + 1.4 * q + 0.9 * q * q;
        let e2 = 1.4 + 1.8 * q;
        assert!((d1 - e1).abs() < 1e-10, "slope at {q}: {d1} vs {e1}");
        assert!((d2 - e2).abs() < 1e-9, "curvature at {q}: {d2} vs {e2}");
    }
    // three points: the parabola through them
    let f = Interp1d::new(&[0.0, 1.0, 3.0], &[1.0, 2.0, 10.0], Method::Cubic).unwrap();
    // p(x) = 1 + x^2 passes through (0,1), (1,2), (3,10)
    assert!((f.eval(2.0_f64) - 5.0).abs() < 1e-12);
}

#[test]
fn natural_spline_has_zero_end_curvature_and_is_c2() {
    let x = grid();
    let y: Vec<f64> = x.iter().map(|&v| (1.3 * v).sin()).collect();
    let f = Interp1d::new(&x, &y, Method::NaturalCubic).unwrap();
    let (_, _, c0) = second_derivative(|z| f.eval(z), x[0]);
    // at the last knot the last interval's polynomial applies (clamped interval)
    let (_, _, cn) = second_derivative(|z| f.eval(z), x[x.len() - 1]);
    assert!(c0.abs() < 1e-10 && cn.abs() < 1e-10, "{c0} {cn}");
    for &k in &x[1..x.len() - 1] {
        let (_, l1, l2) = second_derivative(|z| f.eval(z), k - 1e-9);
        let (_, r1, r2) = second_derivative(|z| f.eval(z), k);
        assert!((l1 - r1).abs() < 1e-6 && (l2 - r2).abs() < 1e-6, "at {k}");
    }
}

#[test]
fn akima_is_c1_and_local() {
    let x = grid();
    let y: Vec<f64> = x.iter().map(|&v| (1.3 * v).sin() + v * v).collect();
    let f = Interp1d::new(&x, &y, Method::Akima).unwrap();
    for &k in &x[1..x.len() - 1] {
        let (lv, l1) = first_derivative(|z| f.eval(z), k - 1e-10);
        let (rv, r1) = first_derivative(|z| f.eval(z), k);
        assert!((lv - rv).abs() < 1e-8 && (l1 - r1).abs() < 1e-6, "at {k}");
    }
    // locality: changing the last value leaves the first intervals unchanged
    let mut y2 = y.clone();
    *y2.last_mut().unwrap() += 5.0;
    let g = Interp1d::new(&x, &y2, Method::Akima).unwrap();
    assert!((f.eval(-0.7_f64) - g.eval(-0.7_f64)).abs() < 1e-14);
    // Akima passes through the data
    for (a, b) in x.iter().zip(&y) {
        assert!((f.eval(*a) - b).abs() < 1e-12);
    }
}

#[test]
fn dual_derivatives_match_finite_differences() {
    let x = grid();
    let y: Vec<f64> = x.iter().map(|&v| (0.9 * v).cos() * (1.0 + v * v)).collect();
    for m in METHODS {
        let f = Interp1d::new(&x, &y, m).unwrap();
        for q in [-1.5_f64, -0.2, 0.4, 1.0, 2.07, 3.1, 4.0] {
            let (_, d1, d2) = second_derivative(|z| f.eval(z), q);
            let h = 1e-6;
            let fd1 = (f.eval(q + h) - f.eval(q - h)) / (2.0 * h);
            let fd2 = (f.eval(q + 1e-4) - 2.0 * f.eval(q) + f.eval(q - 1e-4)) / 1e-8;
            assert!((d1 - fd1).abs() < 1e-6 * fd1.abs().max(1.0), "{m:?} {q}");
            assert!(
                (d2 - fd2).abs() < 1e-4 * fd2.abs().max(1.0),
                "{m:?} {q}: {d2} {fd2}"
            );
        }
    }
}

#[test]
fn constant_extrapolation_holds_the_end_values() {
    let f = Interp1d::new(&[0.0, 1.0, 2.0, 4.0], &[1.0, 3.0, 2.0, 5.0], Method::Cubic)
        .unwrap()
        .with_extrapolation(Extrapolation::Constant);
    let (v, d): (f64, f64) = first_derivative(|z| f.eval(z), -3.0);
    assert!((v - 1.0).abs() < 1e-12 && d == 0.0);
    let (v, d): (f64, f64) = first_derivative(|z| f.eval(z), 7.0);
    assert!((v - 5.0).abs() < 1e-12 && d == 0.0);
}

fn table2(xs: &[f64], ys: &[f64], f: impl Fn(f64, f64) -> f64) -> Vec<f64> {
    xs.iter()
        .flat_map(|&x| ys.iter().map(move |&y| (x, y)))
        .map(|(x, y)| f(x, y))
        .collect()
}

#[test]
fn grid_reproduces_tensor_polynomials() {
    let xs = grid();
    let ys = vec![0.0, 0.5, 1.5, 2.0, 4.0, 4.5];
    // bilinear: every method exact
    let bil = |x: f64, y: f64| 1.0 + 2.0 * x - 0.5 * y + 0.25 * x * y;
    // product of cubics: the not-a-knot tensor spline is exact
    let bic = |x: f64, y: f64| cubic(x) * (1.0 - y + 0.2 * y * y * y);
    for m in METHODS {
        let g = GridInterp::new(vec![xs.clone(), ys.clone()], &table2(&xs, &ys, bil), m).unwrap();
        for (x, y) in [(0.1, 0.2), (-1.5, 5.0), (2.05, 1.0), (3.0, -0.5)] {
            let v = g.eval(&[x, y]).unwrap();
            assert!((v - bil(x, y)).abs() < 1e-11, "{m:?} ({x}, {y})");
        }
    }
    let g = GridInterp::new(
        vec![xs.clone(), ys.clone()],
        &table2(&xs, &ys, bic),
        Method::Cubic,
    )
    .unwrap();
    for (x, y) in [(0.1, 0.2), (-1.5, 5.0), (2.05, 1.0), (3.0, -0.5)] {
        let v = g.eval(&[x, y]).unwrap();
        assert!(
            (v - bic(x, y)).abs() < 1e-9,
            "({x}, {y}): {v} vs {}",
            bic(x, y)
        );
        // mixed derivative through both stages: d/dx d/dy of the product
        let (_, dx) = first_derivative(|z| g.eval(&[z, num_dual::Dual64::from(y)]).unwrap(), x);
        let ex = (-1.2 + 1.4 * x + 0.9 * x * x) * (1.0 - y + 0.2 * y * y * y);
        assert!((dx - ex).abs() < 1e-8, "d/dx at ({x}, {y}): {dx} vs {ex}");
    }
    // 3-D trilinear
    let zs = vec![-1.0, 1.0, 2.0];
    let tri = |x: f64, y: f64, z: f64| 1.0 + x - 2.0 * y + 3.0 * z + x * y * z;
    let mut vals = Vec::new();
    for &x in &xs {
        for &y in &ys {
            vals.extend(zs.iter().map(|&z| tri(x, y, z)));
        }
    }
    let g = GridInterp::new(
        vec![xs.clone(), ys.clone(), zs.clone()],
        &vals,
        Method::Akima,
    )
    .unwrap();
    let v = g.eval(&[0.7, 1.1, 1.6]).unwrap();
    assert!((v - tri(0.7, 1.1, 1.6)).abs() < 1e-11);
}

#[test]
fn bad_tables_are_rejected_with_reasons() {
    let e = Interp1d::new(&[0.0, 1.0, 1.0], &[1.0, 2.0, 3.0], Method::Linear).unwrap_err();
    assert_eq!(e, InterpError::NotIncreasing { axis: 0, index: 2 });
    let e = Interp1d::new(&[0.0], &[1.0], Method::Linear).unwrap_err();
    assert_eq!(e, InterpError::TooFewPoints { axis: 0, n: 1 });
    let e = GridInterp::new(
        vec![vec![0.0, 1.0], vec![0.0, 1.0]],
        &[1.0; 3],
        Method::Cubic,
    )
    .unwrap_err();
    assert_eq!(
        e,
        InterpError::ShapeMismatch {
            expected: 4,
            got: 3
        }
    );
    let e = Interp1d::new(&[0.0, 1.0], &[1.0, f64::NAN], Method::Akima).unwrap_err();
    assert_eq!(e, InterpError::NonFinite { index: 1 });
    let g = GridInterp::new(vec![vec![0.0, 1.0]], &[1.0, 2.0], Method::Linear).unwrap();
    assert!(matches!(
        g.eval(&[0.5, 0.5]),
        Err(InterpError::WrongDimension {
            expected: 1,
            got: 2
        })
    ));
    assert!(e.to_string().contains("not finite"));
}

#[test]
fn grid_equals_nested_one_d_interpolation() {
    // the tensor-product cell polynomials (linear, splines) and the recursive path (Akima)
    // against 1-D interpolants applied axis by axis, on non-polynomial data
    let xs = grid();
    let ys = vec![0.0, 0.5, 1.5, 2.0, 4.0, 4.5];
    let f = |x: f64, y: f64| (0.8 * x).sin() * (0.3 * y).cos() + 0.1 * x * y * y;
    let vals = table2(&xs, &ys, f);
    for m in METHODS {
        for e in [Extrapolation::Polynomial, Extrapolation::Constant] {
            let g = GridInterp::new(vec![xs.clone(), ys.clone()], &vals, m)
                .unwrap()
                .with_extrapolation(e);
            for (x, y) in [
                (0.1, 0.2),
                (-1.5, 5.0),
                (2.05, 1.0),
                (3.9, -0.5),
                (1.2, 1.5),
            ] {
                let col: Vec<f64> = xs
                    .iter()
                    .map(|&xi| {
                        let row: Vec<f64> = ys.iter().map(|&yj| f(xi, yj)).collect();
                        Interp1d::new(&ys, &row, m)
                            .unwrap()
                            .with_extrapolation(e)
                            .eval(y)
                    })
                    .collect();
                let expect = Interp1d::new(&xs, &col, m)
                    .unwrap()
                    .with_extrapolation(e)
                    .eval(x);
                let v = g.eval(&[x, y]).unwrap();
                assert!(
                    (v - expect).abs() < 1e-12,
                    "{m:?} {e:?} ({x}, {y}): {v} vs {expect}"
                );
            }
        }
    }
}
