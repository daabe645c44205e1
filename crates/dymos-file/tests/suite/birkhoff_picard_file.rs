//! Problem files under `transcription = "birkhoff"` (`nodes`, `grid_type`) and
//! `transcription = "picard-shooting"` (`segments`, `nodes_per_seg`, `grid_type`,
//! `solve_segments`): the shipped brachistochrone reaches t_f = 1.801603 s
//! (known-answers.md) under both; each key outside its transcription is refused at the key.

use crate::common;
use common::*;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;

fn shipped() -> String {
    std::fs::read_to_string(example("brachistochrone.toml")).unwrap()
}

/// The shipped brachistochrone with its grid lines replaced by `grid`.
fn with_grid(grid: &str) -> String {
    shipped().replace(
        "transcription = \"radau\"\nsegments = 10\norder = 3\n",
        &format!("{grid}\n"),
    )
}

/// Picard shooting forward: the final x and y are solved, so boundary constraints.
fn picard_text(keys: &str) -> String {
    let text = with_grid(&format!("transcription = \"picard-shooting\"\n{keys}"));
    let text = text.replace("fix_final = true\n", "");
    let (head, objective) = text.split_at(text.find("[objective]").unwrap());
    format!(
        "{head}[[phase.boundary_constraints]]\nname = \"x\"\nloc = \"final\"\nequals = 10.0\n\n\
         [[phase.boundary_constraints]]\nname = \"y\"\nloc = \"final\"\nequals = 5.0\n\n{objective}"
    )
}

fn solved_final_time(text: &str) -> (f64, usize, String) {
    let f = ProblemFile::parse(text, &example("brachistochrone.toml"), &[])
        .unwrap_or_else(|e| panic!("{e}"));
    let described = f.describe()[0].clone();
    let mut oc = f.pose(DerivMode::Auto).unwrap_or_else(|e| panic!("{e}"));
    let r = dymos::run_problem(&mut oc, &f.run_settings().unwrap()).unwrap();
    assert!(r.status.is_success(), "{}", r.status);
    let n = oc.timeseries("phase0", "time").unwrap().len();
    (oc.final_value("phase0", "time").unwrap(), n, described)
}

#[test]
fn brachistochrone_file_under_birkhoff() {
    let (tf, n, d) = solved_final_time(&with_grid(
        "transcription = \"birkhoff\"\nnodes = 30\ngrid_type = \"cgl\"",
    ));
    assert!(d.contains("birkhoff"), "{d}");
    assert!((tf - 1.801603).abs() < 1e-4, "t_f = {tf}");
    assert_eq!(n, 30, "one segment of 30 nodes");
}

/// `segments` under Birkhoff: three segments of 12 CGL nodes, continuous states across the
/// boundaries (timeseries: boundary nodes once per segment).
#[test]
fn brachistochrone_file_under_birkhoff_segments() {
    let (tf, n, d) = solved_final_time(&with_grid(
        "transcription = \"birkhoff\"\nsegments = 3\nnodes = 12\ngrid_type = \"cgl\"",
    ));
    assert!(d.contains("birkhoff"), "{d}");
    assert!((tf - 1.801603).abs() < 1e-4, "t_f = {tf}");
    assert_eq!(n, 36, "3 segments of 12 nodes");
}

#[test]
fn brachistochrone_file_under_picard_shooting() {
    let (tf, n, d) = solved_final_time(&picard_text(
        "segments = 10\nnodes_per_seg = 10\ngrid_type = \"lgl\"\nsolve_segments = \"forward\"",
    ));
    assert!(d.contains("picard-shooting"), "{d}");
    assert!((tf - 1.801603).abs() < 1e-4, "t_f = {tf}");
    assert_eq!(n, 100, "10 segments of 10 nodes");
}

#[test]
fn keys_outside_their_transcription_are_refused() {
    let parse_err = |text: &str| {
        ProblemFile::parse(text, &example("brachistochrone.toml"), &[])
            .err()
            .map(|e| e.to_string())
    };
    let radau = "transcription = \"radau\"\nsegments = 10\norder = 3";
    for (grid, key, says) in [
        (format!("{radau}\nnodes = 20"), "nodes", "birkhoff"),
        (
            format!("{radau}\ngrid_type = \"cgl\""),
            "grid_type",
            "picard-shooting",
        ),
        (
            format!("{radau}\nnodes_per_seg = 5"),
            "nodes_per_seg",
            "picard-shooting",
        ),
        (
            "transcription = \"birkhoff\"\nnodes = 20\nsolve_segments = \"backward\"".into(),
            "solve_segments",
            "picard-shooting",
        ),
        (
            "transcription = \"birkhoff\"\nnodes = 20\nnodes_per_seg = 5".into(),
            "nodes_per_seg",
            "picard-shooting",
        ),
        (
            "transcription = \"birkhoff\"\nnodes = 20\norder = 5".into(),
            "order",
            "nodes = N",
        ),
        (
            "transcription = \"picard-shooting\"\norder = 5".into(),
            "order",
            "nodes_per_seg",
        ),
        (
            "transcription = \"picard-shooting\"\nnodes = 5".into(),
            "nodes",
            "birkhoff",
        ),
    ] {
        let e = parse_err(&with_grid(&grid)).unwrap_or_else(|| panic!("{grid:?} was accepted"));
        assert!(e.contains(key) && e.contains(says), "{grid:?}: {e}");
    }
    let e = parse_err(&picard_text("solve_segments = \"sideways\"")).expect("refused");
    assert!(e.contains("sideways") && e.contains("backward"), "{e}");
}
