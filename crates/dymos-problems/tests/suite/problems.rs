//! Every built-in problem reaches its known answer (values from the literature).

use dymos_problems::{RunOptions, by_name};

fn run(name: &str, extra: &[(&str, &str)]) -> dymos_problems::RunSummary {
    let mut o = RunOptions::default();
    for (k, v) in extra {
        o.extra.insert(k.to_string(), v.to_string());
    }
    let s = by_name(name).unwrap().run(&o).unwrap();
    assert!(s.status.is_success(), "{name}: {}", s.status);
    s
}

fn value(s: &dymos_problems::RunSummary, k: &str) -> f64 {
    s.values.iter().find(|(n, _)| n == k).unwrap().1
}

#[test]
fn hs071() {
    let s = run("hs071", &[]);
    assert!((s.objective - 17.0140173).abs() < 1e-6, "{}", s.objective);
    assert!((value(&s, "x2") - 4.743).abs() < 1e-3 && (value(&s, "x3") - 3.8211).abs() < 1e-4);
}

#[test]
fn paraboloid() {
    let s = run("paraboloid", &[]);
    assert!((s.objective + 82.0 / 3.0).abs() < 1e-6);
}

#[test]
fn sellar_both_mdas() {
    for mda in ["newton", "nlbgs"] {
        let s = run("sellar", &[("mda", mda)]);
        assert!(
            (s.objective - 3.18339).abs() < 1e-4,
            "{mda}: {}",
            s.objective
        );
    }
}

#[test]
fn brachistochrone_trapezoid() {
    let s = run("brachistochrone-trapezoid", &[("nodes", "60")]);
    assert!(
        (value(&s, "t_f") - 1.8016).abs() < 1.8016e-3,
        "{}",
        value(&s, "t_f")
    );
    assert!((value(&s, "x_f") - 10.0).abs() < 1e-6 && (value(&s, "y_f") - 5.0).abs() < 1e-6);
    assert_eq!((s.n_vars, s.n_cons), (4 * 60 - 3 + 1, 3 * 59 + 2));
}

#[test]
fn bad_option_is_an_error() {
    let mut o = RunOptions::default();
    o.extra.insert("nodes".into(), "many".into());
    let e = by_name("brachistochrone-trapezoid")
        .unwrap()
        .run(&o)
        .unwrap_err()
        .to_string();
    assert!(e.contains("nodes") && e.contains("many"), "{e}");
    assert!(by_name("nosuch").is_err());
}

#[test]
fn brachistochrone_radau() {
    for (segments, order) in [("10", "3"), ("50", "3"), ("5", "5")] {
        let s = run(
            "brachistochrone",
            &[
                ("transcription", "radau"),
                ("segments", segments),
                ("order", order),
            ],
        );
        assert!(
            (value(&s, "t_f") - 1.8016).abs() < 1e-3,
            "{segments}x{order}: t_f = {}",
            value(&s, "t_f")
        );
        assert!((value(&s, "x_f") - 10.0).abs() < 1e-9 && (value(&s, "y_f") - 5.0).abs() < 1e-9);
        assert!(
            (value(&s, "v_f") - 9.902).abs() < 1e-3 * 9.902,
            "v_f = {}",
            value(&s, "v_f")
        );
        assert!(s.iterations <= 20, "{} iterations", s.iterations);
        assert_eq!(s.hessian, "exact");
    }
}

#[test]
fn brachistochrone_radau_counts_match_dymos() {
    // Dymos (known-answers.md): Radau 10x3 has 119 design variables and 108 constraints.
    let s = run(
        "brachistochrone",
        &[
            ("transcription", "radau"),
            ("segments", "10"),
            ("order", "3"),
        ],
    );
    assert_eq!((s.n_vars, s.n_cons), (119, 108));
}
