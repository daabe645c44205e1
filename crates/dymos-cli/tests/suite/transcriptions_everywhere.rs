//! Every feature of `dymos run` under every transcription (issue 16, "Everywhere"): for the
//! brachistochrone under Radau, Gauss-Lobatto, Birkhoff (LGL and CGL nodes), explicit
//! shooting, Picard shooting (forward and backward) and `solve_segments` forward and
//! backward, one run with `--simulate --record --plot --report` is checked for the known
//! answer (known-answers.md: t_f = 1.801603 s, Dymos' brachistochrone), a simulation that
//! matches the solution, a recording that `dymos cases` reads, plot files that are valid SVG
//! and PNG holding the phase's series, and a report that names the transcription. Then
//! restarts (`--restart`) from the run's own recording and from a recording of another
//! transcription converge in few iterations to the cold start's answer, and `--refine`
//! refines the collocation grids and is refused, naming the transcription, where there is
//! no collocation error to refine on.

use serde_json::Value;
use std::path::{Path, PathBuf};

use crate::common;
use common::{dymos_in, refused_naming, scratch};

/// Dymos' brachistochrone optimum (known-answers.md).
const T_F: f64 = 1.801603;

/// One transcription of the matrix: its name in the test, its CLI flags, its name in
/// messages, the name the summary and report give it, and how close its grid comes to
/// [`T_F`].
struct Case {
    name: &'static str,
    flags: &'static [&'static str],
    label: &'static str,
    /// How the summary and the report name the transcription with its options.
    report: &'static str,
    tol: f64,
    /// Whether `--refine` applies (a collocation error estimate exists).
    refines: bool,
}

const CASES: &[Case] = &[
    Case {
        name: "radau",
        flags: &["--transcription", "radau"],
        label: "Radau",
        report: "Radau",
        tol: 1e-4,
        refines: true,
    },
    Case {
        name: "gauss-lobatto",
        flags: &["--transcription", "gauss-lobatto"],
        label: "Gauss-Lobatto",
        report: "Gauss-Lobatto",
        tol: 1e-4,
        refines: true,
    },
    Case {
        name: "birkhoff-lgl",
        flags: &[
            "--transcription",
            "birkhoff",
            "--nodes",
            "20",
            "--grid-type",
            "lgl",
        ],
        label: "Birkhoff",
        report: "Birkhoff (LGL nodes)",
        tol: 1e-4,
        refines: false,
    },
    Case {
        name: "birkhoff-cgl",
        flags: &[
            "--transcription",
            "birkhoff",
            "--nodes",
            "20",
            "--grid-type",
            "cgl",
        ],
        label: "Birkhoff",
        report: "Birkhoff (CGL nodes)",
        tol: 1e-4,
        refines: false,
    },
    Case {
        name: "explicit-shooting",
        flags: &["--transcription", "explicit-shooting"],
        label: "explicit shooting",
        report: "explicit shooting (RK4, 10 steps per segment)",
        tol: 1e-3,
        refines: false,
    },
    Case {
        name: "picard-forward",
        flags: &[
            "--transcription",
            "picard-shooting",
            "--segments",
            "10",
            "--nodes-per-seg",
            "10",
        ],
        label: "Picard shooting",
        report: "Picard shooting (CGL nodes, forward)",
        tol: 1e-4,
        refines: false,
    },
    Case {
        name: "picard-backward",
        flags: &[
            "--transcription",
            "picard-shooting",
            "--segments",
            "10",
            "--nodes-per-seg",
            "10",
            "--grid-type",
            "lgl",
            "--solve-segments",
            "backward",
        ],
        label: "Picard shooting",
        report: "Picard shooting (LGL nodes, backward)",
        tol: 1e-4,
        refines: false,
    },
    Case {
        name: "radau-solve-forward",
        flags: &["--transcription", "radau", "--solve-segments", "forward"],
        label: "Radau",
        report: "Radau with solve_segments forward",
        tol: 1e-4,
        refines: true,
    },
    Case {
        name: "gl-solve-backward",
        flags: &[
            "--transcription",
            "gauss-lobatto",
            "--solve-segments",
            "backward",
        ],
        label: "Gauss-Lobatto",
        report: "Gauss-Lobatto with solve_segments backward",
        tol: 1e-4,
        refines: true,
    },
];

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

/// `dymos run brachistochrone <flags> <more> --json -` in `dir`: the JSON summary (the run
/// must exit 0).
fn run(dir: &Path, flags: &[&str], more: &[&str]) -> Value {
    let mut args = vec!["run", "brachistochrone", "-q"];
    args.extend_from_slice(flags);
    args.extend_from_slice(more);
    args.extend_from_slice(&["--json", "-"]);
    let o = dymos_in(dir, &args);
    assert_eq!(o.status.code(), Some(0), "{args:?}:\n{}", text(&o.stderr));
    serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}):\n{}", text(&o.stdout)))
}

fn t_f(v: &Value) -> f64 {
    v["values"]["t_f"].as_f64().expect("values.t_f")
}

fn iterations(v: &Value) -> u64 {
    v["iterations"].as_u64().expect("iterations")
}

/// A valid PNG (signature, a decodable frame of a real size, more than a handful of
/// colours: a blank canvas has one).
fn check_png(path: &Path) {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    assert!(
        bytes.starts_with(b"\x89PNG\r\n\x1a\n"),
        "{}",
        path.display()
    );
    let mut reader = png::Decoder::new(std::io::Cursor::new(bytes))
        .read_info()
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).expect("a PNG frame");
    assert!(
        info.width >= 200 && info.height >= 150,
        "{}",
        path.display()
    );
    let channels = info.color_type.samples();
    let colours: std::collections::HashSet<&[u8]> =
        buf[..info.buffer_size()].chunks(channels).collect();
    assert!(
        colours.len() > 10,
        "{}: {} colours",
        path.display(),
        colours.len()
    );
}

/// A valid SVG naming the variable's axis and, for a state (`simulated`), the simulation's
/// series.
fn check_svg(path: &Path, var: &str, simulated: bool) {
    let svg = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let body = svg.trim_start();
    assert!(
        body.starts_with("<svg") || body.starts_with("<?xml"),
        "{}",
        path.display()
    );
    assert!(
        svg.trim_end().ends_with("</svg>"),
        "{} is cut short",
        path.display()
    );
    assert!(
        svg.contains(&format!("{var} [")),
        "{} lacks the axis '{var} [units]'",
        path.display()
    );
    assert!(
        !simulated || svg.contains("phase0 (simulation)"),
        "{} lacks the simulated series",
        path.display()
    );
    // The solution is drawn as a series of points: at least one polyline or many marks.
    assert!(
        svg.matches("<circle").count()
            + svg.matches("<polyline").count()
            + svg.matches("<path").count()
            >= 5,
        "{}: no series drawn",
        path.display()
    );
}

/// The per-transcription recordings, written by [`full_run`], for the restarts.
fn recording(dir: &Path, c: &Case) -> PathBuf {
    dir.join(format!("{}.db", c.name))
}

/// One run of `c` with every output, checked; returns its summary.
fn full_run(dir: &Path, c: &Case) -> Value {
    let db = recording(dir, c);
    let plots = dir.join(format!("plots-{}", c.name));
    let report = dir.join(format!("{}.html", c.name));
    let out = dir.join(format!("out-{}", c.name));
    let v = run(
        dir,
        c.flags,
        &[
            "--simulate",
            "--record",
            db.to_str().unwrap(),
            "--plot",
            plots.to_str().unwrap(),
            "--report",
            report.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ],
    );
    let name = c.name;
    assert_eq!(v["status"], "optimal", "{name}: {v}");
    assert!(
        (t_f(&v) - T_F).abs() < c.tol,
        "{name}: t_f = {} (known {T_F})",
        t_f(&v)
    );
    // The explicit simulation from the solved initial state, with the solved controls,
    // retraces the solution (the grids here resolve the brachistochrone to ~1e-4 m).
    let sim = v["values"]["sim_max_err"].as_f64().expect("sim_max_err");
    assert!(sim < 1e-2, "{name}: sim_max_err = {sim}");
    // The timeseries and the simulation files.
    let csv = std::fs::read_to_string(out.join("timeseries.csv")).expect("timeseries.csv");
    assert!(
        csv.lines().next().unwrap().contains("phase0.theta"),
        "{name}: {csv}"
    );
    assert!(
        csv.lines().count() > 10,
        "{name}: {} rows",
        csv.lines().count()
    );
    assert!(
        out.join("simulation.csv").is_file(),
        "{name}: simulation.csv"
    );

    // The recording: `dymos cases` reads the run (with its transcription option) and
    // the final case, whose duration is the summary's.
    let o = dymos_in(dir, &["cases", db.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{name}: {}", text(&o.stderr));
    let shown = text(&o.stdout);
    for s in ["brachistochrone", "final case", "phase0.theta", "t_f"] {
        assert!(
            shown.contains(s),
            "{name}: `dymos cases` lacks {s}:\n{shown}"
        );
    }
    let transcription = c.flags[1];
    assert!(
        shown.contains(&format!("transcription={transcription}")),
        "{name}: `dymos cases` does not show the transcription:\n{shown}"
    );
    let o = dymos_in(
        dir,
        &[
            "cases",
            db.to_str().unwrap(),
            "--case",
            "final",
            "--json",
            "-",
        ],
    );
    assert_eq!(o.status.code(), Some(0), "{name}: {}", text(&o.stderr));
    let fin: Value = serde_json::from_slice(&o.stdout).expect("cases JSON");
    let cols = fin["final"]["timeseries"].as_array().expect("timeseries");
    let col = |n: &str| {
        cols.iter()
            .find(|c| c["name"] == n)
            .unwrap_or_else(|| panic!("{name}: no recorded column {n}"))["values"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.as_f64().unwrap())
            .collect::<Vec<f64>>()
    };
    let time = col("phase0.time");
    assert!((time[time.len() - 1] - t_f(&v)).abs() < 1e-9, "{name}");
    // The problem's boundary conditions, from (0, 10) to x = 10, y = 5.
    let (x, y) = (col("phase0.x"), col("phase0.y"));
    assert!(
        x[0].abs() < 1e-8 && (x[x.len() - 1] - 10.0).abs() < 1e-6,
        "{name}: x"
    );
    assert!(
        (y[0] - 10.0).abs() < 1e-8 && (y[y.len() - 1] - 5.0).abs() < 1e-6,
        "{name}: y"
    );

    // The plots of every state (with the simulation) and of the control.
    for (var, simulated) in [("x", true), ("y", true), ("v", true), ("theta", false)] {
        check_svg(&plots.join(format!("{var}.svg")), var, simulated);
        check_png(&plots.join(format!("{var}.png")));
    }

    // The report names the transcription in its phases table, and holds the plots.
    let html = std::fs::read_to_string(&report).expect("the report");
    assert!(
        html.contains(&format!("<td>{}</td>", c.report)),
        "{name}: the report does not name '{}'",
        c.report
    );
    assert!(html.matches("<svg").count() >= 5, "{name}: report plots");
    v
}

/// Simulation, recording, `dymos cases`, plots and the report under every transcription,
/// and a restart from the run's own recording: the same answer (1e-6) in few iterations.
#[test]
fn every_feature_under_every_transcription() {
    let dir = scratch("everywhere-matrix");
    for c in CASES {
        let cold = full_run(&dir, c);
        let db = recording(&dir, c);
        let warm = run(
            &dir,
            c.flags,
            &["--no-files", "--restart", db.to_str().unwrap()],
        );
        eprintln!(
            "{:>20}: t_f = {:.7}, {} iterations cold, {} restarted from its own solution",
            c.name,
            t_f(&cold),
            iterations(&cold),
            iterations(&warm)
        );
        assert_eq!(warm["status"], "optimal", "{}: {warm}", c.name);
        assert!(
            (t_f(&warm) - t_f(&cold)).abs() < 1e-6,
            "{}: restarted t_f {} vs {}",
            c.name,
            t_f(&warm),
            t_f(&cold)
        );
        // From its own optimum (states and controls; the multipliers and Birkhoff's state
        // rates are not recorded) the interior-point solve needs fewer iterations.
        assert!(
            iterations(&warm) < iterations(&cold),
            "{}: restart {} iterations vs cold {}",
            c.name,
            iterations(&warm),
            iterations(&cold)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// A restart from another transcription's recording (its timeseries interpolated in time
/// onto this grid) converges to this transcription's own cold answer in fewer iterations.
#[test]
fn restarts_cross_transcriptions() {
    let dir = scratch("everywhere-cross");
    let by = |n: &str| CASES.iter().find(|c| c.name == n).unwrap();
    // Record each source once (a plain run), then start each target from it.
    for (from, to) in [
        ("radau", "birkhoff-lgl"),
        ("birkhoff-cgl", "gauss-lobatto"),
        ("gauss-lobatto", "explicit-shooting"),
        ("explicit-shooting", "picard-forward"),
        ("picard-backward", "radau-solve-forward"),
        ("radau-solve-forward", "picard-backward"),
    ] {
        let (src, dst) = (by(from), by(to));
        let db = recording(&dir, src);
        if !db.is_file() {
            run(
                &dir,
                src.flags,
                &["--no-files", "--record", db.to_str().unwrap()],
            );
        }
        let cold = run(&dir, dst.flags, &["--no-files"]);
        let warm = run(
            &dir,
            dst.flags,
            &["--no-files", "--restart", db.to_str().unwrap()],
        );
        eprintln!(
            "{to:>20} from {from:<20}: {} iterations (cold {}), t_f {:.7} (cold {:.7})",
            iterations(&warm),
            iterations(&cold),
            t_f(&warm),
            t_f(&cold)
        );
        assert_eq!(warm["status"], "optimal", "{to} from {from}: {warm}");
        assert!(
            (t_f(&warm) - t_f(&cold)).abs() < 1e-6,
            "{to} from {from}: t_f {} vs cold {}",
            t_f(&warm),
            t_f(&cold)
        );
        assert!(
            iterations(&warm) < iterations(&cold),
            "{to} from {from}: {} iterations, cold {}",
            iterations(&warm),
            iterations(&cold)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--refine` refines every collocation grid (also with solved segments) to its tolerance,
/// and is refused, naming the transcription and the option, where no collocation error
/// estimate exists (Dymos refines only its pseudospectral transcriptions).
#[test]
fn refinement_where_it_applies_and_a_refusal_elsewhere() {
    let dir = scratch("everywhere-refine");
    for c in CASES {
        if c.refines {
            let v = run(
                &dir,
                c.flags,
                &["--no-files", "--refine", "--refine-tol", "1e-5"],
            );
            let err = v["values"]["refine_max_err"]
                .as_f64()
                .expect("refine_max_err");
            assert!(err < 1e-5, "{}: refine_max_err = {err}", c.name);
            assert!(
                (t_f(&v) - T_F).abs() < 1e-5,
                "{}: refined t_f = {}",
                c.name,
                t_f(&v)
            );
        } else {
            let mut args = vec!["run", "brachistochrone", "--no-files", "-q"];
            args.extend_from_slice(c.flags);
            args.push("--refine");
            refused_naming(&dir, &args, &["refine", c.label]);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The min-time climb under compressed `solve_segments` forward fails at its initial point
/// (the climb's guess flies level with alpha = 0, so the states integrated from the first
/// node dive out of the atmosphere table: Dymos' solve_segments fails the same way); the
/// run says why and what to do instead of an unexplained evaluation error.
#[test]
fn a_solve_segments_failure_at_the_guess_is_explained() {
    let dir = scratch("everywhere-climb-hint");
    let o = dymos_in(
        &dir,
        &[
            "run",
            "min-time-climb",
            "--no-files",
            "-q",
            "--recovery",
            "off",
            "--solve-segments",
            "forward",
        ],
    );
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    for part in [
        "solve_segments",
        "phase0",
        "compressed = false",
        "explicit shooting",
    ] {
        assert!(err.contains(part), "the hint lacks '{part}':\n{err}");
    }
    let _ = std::fs::remove_dir_all(&dir);
}
