//! Random token soup never panics the lexer, the parser, the compiler or the evaluation.

use dymos_expr::Program;
use proptest::prelude::*;

const TOKENS: &[&str] = &[
    "x", "y", "r", "q", "sin", "atan2", "where", "min", "pi", "e", "(", ")", "[", "]", ",", "+",
    "-", "*", "/", "^", "**", "<", "<=", "==", "!=", ">", "=", "!", "0", "1", "2.5e3", "1e", ".",
    "3.", "1e-400", "1e400", " ", "\n", "é", "$", "r[0]", "r[9]", "x(", "sqrt", "log", "-1",
];

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]
    #[test]
    fn token_soup_never_panics(toks in prop::collection::vec(0..TOKENS.len(), 0..40), free in any::<bool>(), x in -3.0f64..3.0) {
        let src: String = toks.iter().map(|&k| TOKENS[k]).collect::<Vec<_>>().join("");
        let _ = dymos_expr::names(&src);
        let built = Program::builder()
            .input("x")
            .input("y")
            .input_array("r", 2)
            .free_inputs(free)
            .output("a", &src)
            .output("b", "a * x")
            .build();
        if let Ok(p) = built {
            let extra: Vec<[f64; 1]> = p.inputs()[3..].iter().map(|_| [0.5]).collect();
            let (xs, ys, rs) = ([x], [1.5], [0.25, -2.0]);
            let mut ins: Vec<&[f64]> = vec![&xs[..], &ys[..], &rs[..]];
            ins.extend(extra.iter().map(|v| &v[..]));
            let mut out = [0.0f64; 2];
            let _ = p.eval(&ins, &mut out, &mut Vec::new());
        }
    }

    #[test]
    fn any_text_never_panics(src in ".{0,60}") {
        let _ = dymos_expr::names(&src);
        let _ = Program::builder().input("x").free_inputs(true).output("a", &src).build();
    }
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    let src = format!("{}x{}", "(".repeat(10_000), ")".repeat(10_000));
    let e = Program::builder()
        .input("x")
        .output("a", &src)
        .build()
        .unwrap_err();
    assert!(e.to_string().contains("nested at most"), "{e}");
    let src = "-".repeat(10_000) + "x";
    assert!(
        Program::builder()
            .input("x")
            .output("a", &src)
            .build()
            .is_err()
    );
}
