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
        x_svg.contains("a (solution nodes)") && x_svg.contains("b (solution nodes)"),
        "a legend per phase"
    );
    // 21 nodes in phase a and 21 in b, plus the legend's two markers.
    assert_eq!(x_svg.matches("<circle").count(), 44);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn limits_are_dashed_lines_and_the_simulation_a_line() {
    let (cols, units) = table();
    // y = sin t on [0, 2]: a lower limit of -0.5 is near the data, an upper one of 50 is not.
    let limits = vec![(
        "a.y".to_string(),
        vec![
            ("lower path constraint".to_string(), -0.5),
            ("upper bound".to_string(), 50.0),
        ],
    )];
    let ts: Vec<f64> = (0..=200).map(|k| 0.01 * k as f64).collect();
    let sim = vec![
        ("a.time".to_string(), ts.clone()),
        ("a.y".to_string(), ts.iter().map(|v| v.sin()).collect()),
    ];
    let data = dymos_plot::PlotData {
        columns: &cols,
        units: &units,
        limits: &limits,
        simulation: &sim,
    };
    let figs = data.figures().unwrap();
    let y = figs.iter().find(|f| f.variable == "y").unwrap();
    assert_eq!(y.limits.len(), 2);
    assert_eq!(y.traces[0].sim_time.len(), 201);
    let svg = dymos_plot::svg_string(y).unwrap();
    assert!(
        svg.contains("lower path constraint = -0.5"),
        "labelled limit"
    );
    assert!(
        svg.contains("upper bound = 50 (off scale)"),
        "far limit listed"
    );
    assert!(svg.contains("a (simulation)"), "simulation in the legend");
    // The simulation is one polyline of its 201 points (plus the legend's sample).
    assert!(svg.matches("<polyline").count() >= 2, "simulation line");
    let dir = scratch("limits");
    let files = data.write(&dir).unwrap();
    assert_eq!(files.len(), 4);
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn bad_tables_are_errors_not_panics() {
    let dir = scratch("bad");
    let cols = vec![("p.x".to_string(), vec![1.0, 2.0])];
    let e = dymos_plot::write_plots(&cols, &[], &dir).unwrap_err();
    assert!(e.to_string().contains("p.time"), "{e}");
}
