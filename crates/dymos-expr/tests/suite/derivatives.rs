//! First and second derivatives of every function of the language (and of `where`, `min`,
//! `max`, `atan2`, powers with real and variable exponents) against central finite
//! differences at random points: the tape evaluated with `Dual64` (first) and
//! `HyperDual64` (second, mixed), compared with differences of the `f64` value and of the
//! exact first derivative.

use dymos_expr::Program;
use num_dual::{Dual64, HyperDual64};

/// A small deterministic generator (no dependency): uniform in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self
            .0
            .wrapping_mul(6364136223846793005)
            .wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next()
    }
}

fn program(expr: &str) -> Program {
    Program::builder()
        .input("x")
        .input("y")
        .output("f", expr)
        .build()
        .unwrap_or_else(|e| panic!("{expr}: {e}"))
}

fn f64_at(p: &Program, x: f64, y: f64) -> f64 {
    let mut o = [0.0f64];
    p.eval(&[&[x], &[y]], &mut o, &mut Vec::new()).unwrap();
    o[0]
}

/// The gradient by one `Dual64` pass per input.
fn grad(p: &Program, x: f64, y: f64) -> [f64; 2] {
    let mut g = [0.0; 2];
    for (k, gk) in g.iter_mut().enumerate() {
        let xd = Dual64::new(x, if k == 0 { 1.0 } else { 0.0 });
        let yd = Dual64::new(y, if k == 1 { 1.0 } else { 0.0 });
        let mut o = [Dual64::from(0.0)];
        p.eval(&[&[xd], &[yd]], &mut o, &mut Vec::new()).unwrap();
        *gk = o[0].eps;
    }
    g
}

/// The Hessian entry d2 f / d a d b by `HyperDual64`.
fn hess(p: &Program, x: f64, y: f64, a: usize, b: usize) -> f64 {
    let e = |k: usize, i: usize| if k == i { 1.0 } else { 0.0 };
    let xd = HyperDual64::new(x, e(a, 0), e(b, 0), 0.0);
    let yd = HyperDual64::new(y, e(a, 1), e(b, 1), 0.0);
    let mut o = [HyperDual64::from(0.0)];
    p.eval(&[&[xd], &[yd]], &mut o, &mut Vec::new()).unwrap();
    o[0].eps1eps2
}

fn close(got: f64, want: f64, tol: f64) -> bool {
    (got - want).abs() <= tol * (1.0 + want.abs())
}

/// Check `expr`'s first and second derivatives at `n` random points of the box.
fn check(expr: &str, xr: (f64, f64), yr: (f64, f64), seed: u64) {
    let p = program(expr);
    let mut rng = Lcg(seed);
    for _ in 0..20 {
        let (x, y) = (rng.range(xr.0, xr.1), rng.range(yr.0, yr.1));
        let g = grad(&p, x, y);
        let h = 1e-6;
        let fd = [
            (f64_at(&p, x + h, y) - f64_at(&p, x - h, y)) / (2.0 * h),
            (f64_at(&p, x, y + h) - f64_at(&p, x, y - h)) / (2.0 * h),
        ];
        for k in 0..2 {
            assert!(
                close(g[k], fd[k], 1e-6),
                "{expr} at ({x}, {y}): d/d{k} {} vs fd {}",
                g[k],
                fd[k]
            );
        }
        // Second derivatives: differences of the exact gradient.
        let h2 = 1e-5;
        for a in 0..2 {
            let (gp, gm) = if a == 0 {
                (grad(&p, x + h2, y), grad(&p, x - h2, y))
            } else {
                (grad(&p, x, y + h2), grad(&p, x, y - h2))
            };
            for b in 0..2 {
                let want = (gp[b] - gm[b]) / (2.0 * h2);
                let got = hess(&p, x, y, a, b);
                assert!(
                    close(got, want, 1e-5),
                    "{expr} at ({x}, {y}): d2/d{a}d{b} {got} vs fd {want}"
                );
            }
        }
    }
}

#[test]
fn every_one_argument_function() {
    let wide = (-2.0, 2.0);
    let cases: [(&str, (f64, f64)); 15] = [
        ("sin", wide),
        ("cos", wide),
        ("tan", (-1.2, 1.2)),
        ("asin", (-0.9, 0.9)),
        ("acos", (-0.9, 0.9)),
        ("atan", wide),
        ("sinh", wide),
        ("cosh", wide),
        ("tanh", wide),
        ("exp", wide),
        ("log", (0.1, 5.0)),
        ("log10", (0.1, 5.0)),
        ("sqrt", (0.1, 5.0)),
        ("abs", wide),
        ("sign", wide),
    ];
    for (k, (f, dom)) in cases.iter().enumerate() {
        // Composed with the second input so that mixed second derivatives are not zero.
        check(&format!("{f}(x * y)"), *dom, (0.5, 1.0), k as u64 + 1);
        check(&format!("{f}(x) * y^2"), *dom, (-2.0, 2.0), k as u64 + 101);
    }
}

#[test]
fn arithmetic_and_powers() {
    for (k, e) in [
        "x + y",
        "x - y",
        "x * y",
        "x / y",
        "-x * y",
        "x^2 * y^3",
        "x^-2 + y",
        "x^2.5 * y",
        "x^y",
        "y^x",
        "2^x * y",
        "x**0.5 * y",
        "(x*y)^(1/3)",
    ]
    .iter()
    .enumerate()
    {
        check(e, (0.2, 3.0), (0.3, 2.0), 200 + k as u64);
    }
}

#[test]
fn branches_atan2_min_max_where() {
    // atan2 in every quadrant, including near the axes where atan(y/x) alone divides by 0.
    check("atan2(y, x)", (-2.0, 2.0), (-2.0, 2.0), 301);
    check("atan2(y, x)", (-1e-3, 1e-3), (0.5, 2.0), 302);
    check("atan2(y, x)", (-2.0, -0.5), (1e-5, 1e-3), 303);
    check("min(x, y) * max(x, y)^2", (-2.0, 2.0), (-2.0, 2.0), 304);
    check(
        "min(x, y, 0.3) + max(x^2, y, -1)",
        (-2.0, 2.0),
        (-2.0, 2.0),
        305,
    );
    check(
        "where(x > y, x^2 * y, sin(x) * y^3)",
        (-2.0, 2.0),
        (-2.0, 2.0),
        306,
    );
    check(
        "where(x * y <= 0.5, exp(x*y), log(x*y))",
        (0.1, 2.0),
        (0.1, 2.0),
        307,
    );
    check(
        "abs(x - y) * y + sign(x) * x^2",
        (-2.0, 2.0),
        (-2.0, 2.0),
        308,
    );
}

#[test]
fn exact_derivatives_at_known_points() {
    // d/dx atan2(y, x) = -y / (x^2 + y^2), d/dy = x / (x^2 + y^2), on the axis x = 0 too.
    let p = program("atan2(y, x)");
    for (x, y) in [(0.0, 2.0), (0.0, -2.0), (-3.0, 0.0), (1.0, 1.0)] {
        let g = grad(&p, x, y);
        let r2 = x * x + y * y;
        assert!(
            (g[0] + y / r2).abs() < 1e-15 && (g[1] - x / r2).abs() < 1e-15,
            "({x}, {y}): {g:?}"
        );
    }
    // d2/dx2 of x^3 is 6x; the mixed derivative of x^2 y is 2x.
    assert_eq!(hess(&program("x^3"), 1.5, 0.0, 0, 0), 9.0);
    assert_eq!(hess(&program("x^2 * y"), 1.5, 2.0, 0, 1), 3.0);
    // A comparison or sign carries no derivative.
    assert_eq!(grad(&program("(x > y) + sign(x)"), 1.0, 0.5), [0.0, 0.0]);
}
