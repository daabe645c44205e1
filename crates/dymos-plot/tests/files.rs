//! The files `write_plots` leaves: valid PNG and SVG for every variable.

use std::path::PathBuf;

/// Timeseries columns and their units.
type Table = (Vec<(String, Vec<f64>)>, Vec<Option<String>>);

/// A two-phase table: phase `a` with x = t^2, y = sin t; phase `b` with x only.
fn table() -> Table {
    let t: Vec<f64> = (0..=20).map(|k| 0.1 * k as f64).collect();
    let tb: Vec<f64> = t.iter().map(|v| v + 2.0).collect();
    let cols = vec![
        ("a.time".to_string(), t.clone()),
        ("a.x".to_string(), t.iter().map(|v| v * v).collect()),
        ("a.y".to_string(), t.iter().map(|v| v.sin()).collect()),
        ("b.time".to_string(), tb.clone()),
        (
            "b.x".to_string(),
            tb.iter().map(|v| 4.0 + (v - 2.0)).collect(),
        ),
    ];
    let units = vec![
        Some("s".into()),
        Some("m".into()),
        None,
        Some("s".into()),
        Some("m".into()),
    ];
    (cols, units)
}

/// A fresh directory per test (tests run in parallel).
fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("dymos-plot-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn png_and_svg_per_variable() {
    let (cols, units) = table();
    let dir = scratch("files");
    let written = dymos_plot::write_plots(&cols, &units, &dir).expect("plots are written");
    let names: Vec<String> = written
        .iter()
        .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names, ["x.png", "x.svg", "y.png", "y.svg"]);
    for p in &written {
        let bytes = std::fs::read(p).unwrap();
        if p.extension().unwrap() == "png" {
            assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n", "{}", p.display());
            assert!(
                bytes.len() > 10_000,
                "{}: {} bytes",
                p.display(),
                bytes.len()
            );
        } else {
            let text = String::from_utf8(bytes).unwrap();
            assert!(
                text.contains("<svg") && text.contains("</svg>"),
                "{}",
                p.display()
            );
            assert!(
                text.contains("<circle"),
                "markers at the nodes: {}",
                p.display()
            );
            assert!(text.contains("<path") || text.contains("<polyline"), "axes");
        }
    }
    let x_svg = std::fs::read_to_string(dir.join("x.svg")).unwrap();
    assert!(
        x_svg.contains("x [m]") && x_svg.contains("time [s]"),
        "units on the axes"
    );
    assert!(
        x_svg.contains("a (nodes)") && x_svg.contains("b (nodes)"),
        "a legend per phase"
    );
    // 21 nodes in phase a and 21 in b, plus the legend's two markers.
    assert_eq!(x_svg.matches("<circle").count(), 44);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_tables_are_errors_not_panics() {
    let dir = scratch("bad");
    let cols = vec![("p.x".to_string(), vec![1.0, 2.0])];
    let e = dymos_plot::write_plots(&cols, &[], &dir).unwrap_err();
    assert!(e.to_string().contains("p.time"), "{e}");
}
