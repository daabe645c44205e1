//! Tables from CSV files (long and wide form) callable in expressions, their arity checked
//! at build, and refused files naming the file, line and column.

use dymos_expr::{ExprErrorKind, Method, Program, Table};
use std::path::PathBuf;

fn file(name: &str, text: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dymos-expr-tables-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// f(m, a) = 1 + 2m + 3a + 4ma on a 3 x 2 grid, rows shuffled: bilinear, so the linear
/// method reproduces it exactly.
fn bilinear(m: f64, a: f64) -> f64 {
    1.0 + 2.0 * m + 3.0 * a + 4.0 * m * a
}

fn long_csv() -> String {
    let mut s = String::from("# thrust-like test table\nalt,mach,thrust\n");
    for (m, a) in [
        (0.5, 0.0),
        (0.0, 10.0),
        (1.0, 0.0),
        (0.0, 0.0),
        (1.0, 10.0),
        (0.5, 10.0),
    ] {
        s += &format!("{a},{m},{}\n", bilinear(m, a));
    }
    s
}

#[test]
fn a_long_form_table_is_callable_with_its_arity_checked() {
    let path = file("long.csv", &long_csv());
    let t = Table::from_csv(&path, &["mach", "alt"], "thrust", Method::Linear).unwrap();
    assert_eq!(t.ndim(), 2);
    assert_eq!(t.grid().axes(), &[vec![0.0, 0.5, 1.0], vec![0.0, 10.0]]);
    let p = Program::builder()
        .input("m")
        .input("h")
        .table("thrust", t.clone())
        .output("f", "2 * thrust(m, h) + thrust(m, h)")
        .build()
        .unwrap();
    let mut o = [0.0f64];
    p.eval(&[&[0.7], &[3.0]], &mut o, &mut Vec::new()).unwrap();
    assert!((o[0] - 3.0 * bilinear(0.7, 3.0)).abs() < 1e-12, "{}", o[0]);
    // The repeated call is one table evaluation: m, h, two argument copies and the table,
    // then the constant 2, the product and the sum.
    let calls = p.tape_len();
    let once = Program::builder()
        .input("m")
        .input("h")
        .table("thrust", t.clone())
        .output("f", "thrust(m, h)")
        .build()
        .unwrap()
        .tape_len();
    assert_eq!(calls, once + 3);
    // Derivatives through the table: d f / d m = 2 + 4a exactly (bilinear).
    let (m, h) = (num_dual::Dual64::new(0.7, 1.0), num_dual::Dual64::from(3.0));
    let mut od = [num_dual::Dual64::from(0.0)];
    p.eval(&[&[m], &[h]], &mut od, &mut Vec::new()).unwrap();
    assert!((od[0].eps - 3.0 * (2.0 + 4.0 * 3.0)).abs() < 1e-12);
    // Wrong arity at build.
    let e = Program::builder()
        .input("m")
        .table("thrust", t)
        .output("f", "1 + thrust(m)")
        .build()
        .unwrap_err();
    assert_eq!((e.line, e.column), (1, 5));
    assert_eq!(
        e.kind,
        ExprErrorKind::Arity {
            function: "thrust".into(),
            expected: "2".into(),
            got: 1
        }
    );
}

#[test]
fn the_min_time_climb_thrust_table_reads_in_wide_form() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../dymos-problems/data/min_time_climb/max_thrust_dymos_table.csv"
    );
    let t = Table::from_csv_wide(path, Method::NaturalCubic).unwrap();
    assert_eq!(t.grid().axes()[0].len(), 10); // altitude rows, ft
    assert_eq!(t.grid().axes()[1][2], 0.4); // Mach from "M=0.4"
    let p = Program::builder()
        .input("h_ft")
        .input("mach")
        .table("thrust", t)
        .output("f", "thrust(h_ft, mach)")
        .build()
        .unwrap();
    let mut o = [0.0f64];
    // A grid point of the file: h = 5000 ft, M = 0.2 -> 25005.861467 lbf.
    p.eval(&[&[5000.0], &[0.2]], &mut o, &mut Vec::new())
        .unwrap();
    assert!((o[0] - 25005.861467).abs() < 1e-6, "{}", o[0]);
}

#[test]
fn a_bad_table_file_names_the_file_line_and_column() {
    // A missing grid point.
    let mut text = long_csv();
    text = text
        .lines()
        .filter(|l| !l.starts_with("10,1,"))
        .collect::<Vec<_>>()
        .join("\n");
    let path = file("missing.csv", &text);
    let e = Table::from_csv(&path, &["mach", "alt"], "thrust", Method::Linear).unwrap_err();
    let s = e.to_string();
    assert!(
        s.contains("missing.csv") && s.contains("no row for mach = 1, alt = 10"),
        "{s}"
    );
    assert_eq!(e.line, 2);
    // A repeated point.
    let path = file("repeat.csv", &(long_csv() + "0,0,5\n"));
    let e = Table::from_csv(&path, &["mach", "alt"], "thrust", Method::Linear).unwrap_err();
    assert_eq!(e.line, 9);
    assert!(
        e.to_string().contains("repeats the grid point of line 6"),
        "{e}"
    );
    // A cell that is not a number: line 4, column 3.
    let path = file("nan.csv", &long_csv().replace("\n0,1,3\n", "\n0,1,abc\n"));
    let e = Table::from_csv(&path, &["mach", "alt"], "thrust", Method::Linear).unwrap_err();
    assert_eq!((e.line, e.column), (5, 3), "{e}");
    assert!(
        e.to_string().contains("'abc' is not a finite number"),
        "{e}"
    );
    // A column that is not there.
    let e = Table::from_csv(&path, &["mach", "altitude"], "thrust", Method::Linear).unwrap_err();
    assert!(
        e.to_string()
            .contains("no column 'altitude' (its columns: alt, mach, thrust)"),
        "{e}"
    );
    assert_eq!(e.line, 2);
    // A short row.
    let path = file("short.csv", "a,b\n1,2\n3\n");
    let e = Table::from_csv(&path, &["a"], "b", Method::Linear).unwrap_err();
    assert_eq!((e.line, e.column), (3, 2));
    // No file.
    let e = Table::from_csv("/nonexistent/t.csv", &["a"], "b", Method::Linear).unwrap_err();
    assert!(
        matches!(e.kind, ExprErrorKind::Table { ref path, .. } if path == "/nonexistent/t.csv")
    );
}
