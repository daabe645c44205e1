//! The language: precedence and associativity as in Python, literals, every function's
//! value against `std`'s, names, vector entries, outputs reading earlier outputs, shared
//! sub-expressions and the per-output sparsity.

use dymos_expr::{Program, names};

/// The value of `expr` of the inputs `x`, `y` (and the vector `r` of three entries).
fn value(expr: &str, x: f64, y: f64) -> f64 {
    let p = Program::builder()
        .input("x")
        .input("y")
        .input_array("r", 3)
        .output("out", expr)
        .build()
        .unwrap_or_else(|e| panic!("{expr}: {e}"));
    let mut out = [0.0f64];
    p.eval(
        &[&[x], &[y], &[10.0, 20.0, 30.0]],
        &mut out,
        &mut Vec::new(),
    )
    .unwrap();
    out[0]
}

fn konst(expr: &str) -> f64 {
    value(expr, 0.0, 0.0)
}

#[test]
fn precedence_and_associativity_follow_python() {
    assert_eq!(konst("2^3^2"), 512.0);
    assert_eq!(konst("2**3**2"), 512.0);
    assert_eq!(konst("-2^2"), -4.0);
    assert_eq!(konst("-2**2"), -4.0);
    assert_eq!(konst("2^-1"), 0.5);
    assert_eq!(konst("(-2)^2"), 4.0);
    assert_eq!(konst("10 - 4 - 3"), 3.0);
    assert_eq!(konst("64 / 4 / 2"), 8.0);
    assert_eq!(konst("1 + 2 * 3"), 7.0);
    assert_eq!(konst("(1 + 2) * 3"), 9.0);
    assert_eq!(konst("2 * 3 ^ 2"), 18.0);
    assert_eq!(konst("- - 3"), 3.0);
    assert_eq!(konst("+3 - -3"), 6.0);
    assert_eq!(konst("1 + 2 < 4"), 1.0);
    assert_eq!(konst("2 * 3 >= 7"), 0.0);
    // Variables too, so that nothing is folded away.
    let (a, b, c) = (5.0, 3.0, 1.5);
    let p = Program::builder()
        .input("a")
        .input("b")
        .input("c")
        .output("l", "a - b - c")
        .output("d", "a / b / c")
        .output("p", "a ^ b ^ c")
        .output("n", "-a ^ c")
        .build()
        .unwrap();
    let mut o = [0.0f64; 4];
    p.eval(&[&[a], &[b], &[c]], &mut o, &mut Vec::new())
        .unwrap();
    assert_eq!(o[0], (a - b) - c);
    assert_eq!(o[1], (a / b) / c);
    let close = |u: f64, v: f64| (u - v).abs() <= 1e-14 * v.abs();
    assert!(close(o[2], a.powf(b.powf(c))), "{}", o[2]);
    assert!(close(o[3], -(a.powf(c))), "{}", o[3]);
}

#[test]
fn literals_with_exponents() {
    assert_eq!(konst("1e-3"), 1e-3);
    assert_eq!(konst("2.5E+4"), 2.5e4);
    assert_eq!(konst(".5"), 0.5);
    assert_eq!(konst("3."), 3.0);
    assert_eq!(konst("1.25e2"), 125.0);
    assert_eq!(konst("7E0"), 7.0);
}

type F64Fn = fn(f64) -> f64;

#[test]
fn every_function_matches_std() {
    let x = 0.37;
    let y = -1.3;
    let one: [(&str, F64Fn); 15] = [
        ("sin", f64::sin),
        ("cos", f64::cos),
        ("tan", f64::tan),
        ("asin", f64::asin),
        ("acos", f64::acos),
        ("atan", f64::atan),
        ("sinh", f64::sinh),
        ("cosh", f64::cosh),
        ("tanh", f64::tanh),
        ("exp", f64::exp),
        ("log", f64::ln),
        ("log10", f64::log10),
        ("sqrt", f64::sqrt),
        ("abs", f64::abs),
        ("sign", f64::signum),
    ];
    for (f, g) in one {
        let far = if f == "asin" || f == "acos" { 0.8 } else { 2.1 };
        for v in [x, 0.9, far] {
            let got = value(&format!("{f}(x)"), v, 0.0);
            assert!((got - g(v)).abs() <= 1e-15 * g(v).abs(), "{f}({v}) = {got}");
        }
    }
    assert_eq!(value("abs(y)", 0.0, y), 1.3);
    assert_eq!(value("sign(y)", 0.0, y), -1.0);
    assert_eq!(value("sign(x)", 0.0, 0.0), 0.0);
    // atan2 in every quadrant and on the axes.
    for (yy, xx) in [
        (1.0, 2.0),
        (1.0, -2.0),
        (-1.0, -2.0),
        (-1.0, 2.0),
        (3.0, 0.0),
        (-3.0, 0.0),
        (0.0, -1.0),
        (0.0, 1.0),
        (2.0, 0.1),
    ] {
        let got = value("atan2(y, x)", xx, yy);
        assert!(
            (got - f64::atan2(yy, xx)).abs() < 1e-15,
            "atan2({yy}, {xx}) = {got}"
        );
    }
    assert_eq!(value("min(x, y)", x, y), y);
    assert_eq!(value("max(x, y)", x, y), x);
    assert_eq!(value("min(x, y, -5, 4)", x, y), -5.0);
    assert_eq!(value("max(3, x, y, 1)", x, y), 3.0);
    assert_eq!(value("where(x > y, x, y)", x, y), x);
    assert_eq!(value("where(x < y, x, y)", x, y), y);
    // x = 0.37 > y = -1.3
    for (src, want) in [
        ("x < y", 0.0),
        ("y < x", 1.0),
        ("x <= x", 1.0),
        ("x <= y", 0.0),
        ("x > y", 1.0),
        ("y >= x", 0.0),
        ("x >= x", 1.0),
        ("x == x", 1.0),
        ("x == y", 0.0),
        ("x != y", 1.0),
        ("x != x", 0.0),
    ] {
        assert_eq!(value(src, x, y), want, "{src}");
    }
    assert_eq!(konst("pi"), std::f64::consts::PI);
    assert_eq!(konst("e"), std::f64::consts::E);
    assert_eq!(value("x ^ 2.5", 1.7, 0.0), 1.7f64.powf(2.5));
    assert_eq!(value("x ^ y", 1.7, 0.6), (1.7f64.ln() * 0.6).exp());
}

#[test]
fn names_inputs_vectors_and_earlier_outputs() {
    assert_eq!(value("r[0] + r[2]", 0.0, 0.0), 40.0);
    let p = Program::builder()
        .input("v")
        .constant("g", 9.80665)
        .constant("pi", 3.0) // a declared constant wins over the built-in
        .output("a", "v * 2")
        .output("b", "a + g")
        .output("c", "b * a + pi")
        .build()
        .unwrap();
    let mut o = [0.0f64; 3];
    p.eval(&[&[1.5]], &mut o, &mut Vec::new()).unwrap();
    assert_eq!(o, [3.0, 3.0 + 9.80665, (3.0 + 9.80665) * 3.0 + 3.0]);
    assert_eq!(p.outputs(), ["a", "b", "c"]);
    assert_eq!(p.expr(1), "a + g");
    assert_eq!(
        names("0.5 * rho * v**2 + where(h > h0, sin(pi * t), r[1])").unwrap(),
        ["rho", "v", "h", "h0", "t", "r"]
    );
}

#[test]
fn free_inputs_are_discovered_in_order_of_use() {
    let p = Program::builder()
        .input("x")
        .free_inputs(true)
        .output("a", "q * x + w")
        .output("b", "w * a + z + pi")
        .build()
        .unwrap();
    let ins: Vec<&str> = p.inputs().iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(ins, ["x", "q", "w", "z"]);
    let mut o = [0.0f64; 2];
    p.eval(&[&[2.0], &[3.0], &[5.0], &[7.0]], &mut o, &mut Vec::new())
        .unwrap();
    assert_eq!(o[0], 3.0 * 2.0 + 5.0);
    assert_eq!(o[1], 5.0 * 11.0 + 7.0 + std::f64::consts::PI);
}

#[test]
fn repeated_sub_expressions_are_evaluated_once() {
    // Naively 11 nodes (x, sin, x, sin, *, x, sin, +, y, x, *... ); shared: x, sin x,
    // sin^2 (as a product), the sum, y, x*y = 6 slots, and `x*y` and `y*x` are one.
    let p = Program::builder()
        .input("x")
        .input("y")
        .output("a", "sin(x) * sin(x) + sin(x)")
        .output("b", "x*y + y*x + sin(x)")
        .build()
        .unwrap();
    // x, y, sin x, sin x * sin x, (..) + sin x, x*y, x*y + x*y, (..) + sin x
    assert_eq!(p.tape_len(), 8);
    let naive = [
        "x", "sin", "x", "sin", "*", "x", "sin", "+", "x", "y", "*", "y", "x", "*", "+", "x",
        "sin", "+",
    ]
    .len();
    assert!(p.tape_len() < naive);
    // Constants fold: (2 + 3) * x needs x, 5 and the product only.
    let q = Program::builder()
        .input("x")
        .output("a", "(2 + 3) * x * (4 - 3)")
        .build()
        .unwrap();
    assert_eq!(q.tape_len(), 3);
    let mut o = [0.0f64];
    q.eval(&[&[1.5]], &mut o, &mut Vec::new()).unwrap();
    assert_eq!(o[0], 7.5);
}

#[test]
fn each_output_depends_on_the_inputs_it_reads() {
    let p = Program::builder()
        .input("v")
        .input("theta")
        .input("g")
        .input_array("r", 2)
        .input("unused")
        .output("xdot", "v * sin(theta)")
        .output("vdot", "g * cos(theta)")
        .output("k", "2 * pi")
        .output("both", "xdot + r[1]")
        .output("cond", "where(g > 0, v, 1)")
        .build()
        .unwrap();
    assert_eq!(p.output_inputs(0), &[0, 1]);
    assert_eq!(p.output_inputs(1), &[1, 2]);
    assert!(p.output_inputs(2).is_empty());
    assert_eq!(p.output_inputs(3), &[0, 1, 3]);
    // The condition has no derivative but is still read.
    assert_eq!(p.output_inputs(4), &[0, 2]);
}
