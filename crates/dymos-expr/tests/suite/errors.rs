//! Every error kind, with its line and column, and evaluation errors naming the output, its
//! expression and the operation.

use dymos_expr::{ExprError, ExprErrorKind, Program, ProgramBuilder};

fn base() -> ProgramBuilder {
    Program::builder()
        .input("theta")
        .input("v")
        .input_array("r", 3)
        .constant("g", 9.81)
}

fn err(expr: &str) -> ExprError {
    base().output("y", expr).build().unwrap_err()
}

#[test]
fn an_unknown_name_suggests_the_nearest() {
    let e = err("v * thta");
    assert_eq!((e.line, e.column), (1, 5));
    assert_eq!(
        e.kind,
        ExprErrorKind::UnknownName {
            name: "thta".into(),
            suggestions: vec!["theta".into()]
        }
    );
    assert_eq!(
        e.to_string(),
        "line 1, column 5: unknown name 'thta'; did you mean 'theta'? (in the expression of 'y')"
    );
    // A misspelt function suggests functions.
    let e = err("v * sinn(theta)");
    assert_eq!((e.line, e.column), (1, 5));
    assert!(
        matches!(&e.kind, ExprErrorKind::UnknownName { suggestions, .. } if suggestions.contains(&"sin".to_string())),
        "{e:?}"
    );
    // Nothing near: no suggestion.
    let e = err("zzzzzz");
    assert_eq!(
        e.kind,
        ExprErrorKind::UnknownName {
            name: "zzzzzz".into(),
            suggestions: vec![]
        }
    );
    assert_eq!(
        e.to_string(),
        "line 1, column 1: unknown name 'zzzzzz' (in the expression of 'y')"
    );
}

#[test]
fn syntax_errors_say_where_and_what_was_expected() {
    let cases = [
        ("v * (theta + 1", 1, 15, "')' or an operator"),
        ("v * * 2", 1, 5, "a number, a name, '(' or '-'"),
        ("v theta", 1, 3, "an operator or the end of the expression"),
        (
            "v * sin(theta)\n  + )",
            2,
            5,
            "a number, a name, '(' or '-'",
        ),
        ("", 1, 1, "a number, a name, '(' or '-'"),
        ("sin(theta v)", 1, 11, "',' or ')' or an operator"),
        ("r[1.5]", 1, 3, "a whole-number index such as [0]"),
        ("r[0", 1, 4, "']'"),
        (
            "v < 1 < 2",
            1,
            7,
            "an operator other than a second comparison",
        ),
    ];
    for (src, line, col, expected) in cases {
        let e = err(src);
        assert_eq!((e.line, e.column), (line, col), "{src:?}: {e}");
        match &e.kind {
            ExprErrorKind::Syntax { expected: x, .. } => assert_eq!(x, expected, "{src:?}"),
            k => panic!("{src:?}: {k:?}"),
        }
    }
    // The lexer: a stray character, `=` for a comparison, an exponent without digits.
    let e = err("v $ 2");
    assert_eq!((e.line, e.column), (1, 3));
    assert!(e.to_string().contains("the character '$'"), "{e}");
    let e = err("where(v = 1, 1, 2)");
    assert!(e.to_string().contains("'=='"), "{e}");
    let e = err("1e+ * v");
    assert_eq!((e.line, e.column), (1, 4));
    assert!(e.to_string().contains("exponent"), "{e}");
    let e = err("2x");
    assert_eq!((e.line, e.column), (1, 2));
    // Columns count characters, not bytes.
    let e = base().output("y", "v +\n  é").build().unwrap_err();
    assert_eq!((e.line, e.column), (2, 3));
}

#[test]
fn a_wrong_number_of_arguments_names_the_function_and_its_arity() {
    let e = err("v + atan2(theta)");
    assert_eq!((e.line, e.column), (1, 5));
    assert_eq!(
        e.kind,
        ExprErrorKind::Arity {
            function: "atan2".into(),
            expected: "2".into(),
            got: 1
        }
    );
    assert!(
        e.to_string()
            .contains("'atan2' takes 2 arguments, but 1 was given"),
        "{e}"
    );
    let e = err("sin(v, theta)");
    assert!(
        e.to_string()
            .contains("'sin' takes 1 argument, but 2 were given"),
        "{e}"
    );
    let e = err("min(v)");
    assert!(
        matches!(e.kind, ExprErrorKind::Arity { ref expected, got: 1, .. } if expected == "2 or more")
    );
    let e = err("where(v > 1, v)");
    assert!(matches!(e.kind, ExprErrorKind::Arity { got: 2, .. }));
    let e = err("exp()");
    assert!(matches!(e.kind, ExprErrorKind::Arity { got: 0, .. }));
}

#[test]
fn outputs_are_defined_once_and_read_only_earlier_outputs() {
    let e = base()
        .output("a", "v")
        .output("a", "2*v")
        .build()
        .unwrap_err();
    assert_eq!(e.kind, ExprErrorKind::DuplicateOutput { name: "a".into() });
    assert_eq!(e.output.as_deref(), Some("a"));
    let e = base().output("a", "1 + a").build().unwrap_err();
    assert_eq!(e.kind, ExprErrorKind::ReadsItself { name: "a".into() });
    assert_eq!((e.line, e.column), (1, 5));
    let e = base()
        .output("a", "v * b")
        .output("b", "2")
        .build()
        .unwrap_err();
    assert_eq!(e.kind, ExprErrorKind::ReadsLaterOutput { name: "b".into() });
    assert_eq!((e.line, e.column, e.output.as_deref()), (1, 5, Some("a")));
    let e = base().output("v", "2").build().unwrap_err();
    assert!(
        matches!(e.kind, ExprErrorKind::DuplicateName { ref first, .. } if first == "an input")
    );
    let e = base()
        .constant("v", 1.0)
        .output("y", "2")
        .build()
        .unwrap_err();
    assert!(matches!(e.kind, ExprErrorKind::DuplicateName { ref name, .. } if name == "v"));
}

#[test]
fn vector_entries_are_checked() {
    let e = err("v + r[3]");
    assert_eq!(
        e.kind,
        ExprErrorKind::IndexOutOfRange {
            name: "r".into(),
            index: 3,
            size: 3
        }
    );
    assert_eq!((e.line, e.column), (1, 7));
    assert!(e.to_string().contains("indices 0 to 2"), "{e}");
    let e = err("1 + r");
    assert_eq!(
        e.kind,
        ExprErrorKind::MissingIndex {
            name: "r".into(),
            size: 3
        }
    );
    assert_eq!((e.line, e.column), (1, 5));
    let e = err("2 *\n v[0]");
    assert_eq!(e.kind, ExprErrorKind::NotAVector { name: "v".into() });
    assert_eq!((e.line, e.column), (2, 2));
    let e = err("1 - v(2)");
    assert_eq!(e.kind, ExprErrorKind::NotAFunction { name: "v".into() });
    assert_eq!((e.line, e.column), (1, 5));
    let e = err("sin + 1");
    assert_eq!(e.kind, ExprErrorKind::NotAValue { name: "sin".into() });
    assert_eq!((e.line, e.column), (1, 1));
}

#[test]
fn a_non_finite_output_names_the_output_its_expression_and_the_operation() {
    let p = Program::builder()
        .input("x")
        .output("ok", "x + 1")
        .output("y", "2 * log(x) + 1")
        .output("z", "1 / (x + 1)")
        .output("safe", "where(x > 0, log(x), 0)")
        .build()
        .unwrap();
    let mut o = [0.0f64; 4];
    let e = p.eval(&[&[-1.0]], &mut o, &mut Vec::new()).unwrap_err();
    assert_eq!(e.output, "y");
    assert_eq!(e.expr, "2 * log(x) + 1");
    assert_eq!(e.op, "log(x)");
    assert!(e.value.is_nan());
    assert_eq!(
        e.to_string(),
        "output 'y' = '2 * log(x) + 1' is not finite: 'log(x)' gave NaN"
    );
    let e = p.eval(&[&[0.0]], &mut o, &mut Vec::new()).unwrap_err();
    assert_eq!(
        (e.output.as_str(), e.op.as_str(), e.value),
        ("y", "log(x)", f64::NEG_INFINITY)
    );
    // where() hides the log of a negative number when it takes the other branch.
    let q = Program::builder()
        .input("x")
        .output("safe", "where(x > 0, log(x), 0)")
        .output("z", "1 / (x + 1)")
        .build()
        .unwrap();
    let mut o = [0.0f64; 2];
    let e = q.eval(&[&[-1.0]], &mut o, &mut Vec::new()).unwrap_err();
    assert_eq!(
        (e.output.as_str(), e.op.as_str(), e.value),
        ("z", "1 / (x + 1)", f64::INFINITY)
    );
    q.eval(&[&[-3.0]], &mut o, &mut Vec::new()).unwrap();
    assert_eq!(o, [0.0, -0.5]);
    // A NaN input is named as the operation.
    let e = q.eval(&[&[f64::NAN]], &mut o, &mut Vec::new()).unwrap_err();
    assert_eq!(e.op, "x");
}
