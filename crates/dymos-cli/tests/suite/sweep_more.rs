//! `dymos sweep` (issue 19), the second half: Monte Carlo cases (`--random`), warm start
//! from the nearest solved case, and the summary plot.
//!
//! Independent answer: the brachistochrone from (0, 10) to (x_f, 5) takes the cycloid's
//! time t_f = phi_f sqrt(r / g), (phi - sin phi) / (1 - cos phi) = x_f / 5,
//! r = 5 / (1 - cos phi_f) (the script in tests/sweep.rs); t_f increases with x_f.

use rusqlite::Connection;
use std::path::Path;

use crate::common;
use common::{dymos_in, refused_naming, scratch};

/// Run `dymos sweep args` in `dir`, expecting exit code `code`; returns stderr.
fn sweep(dir: &Path, args: &[&str], code: i32) -> String {
    let mut all = vec!["sweep"];
    all.extend(args);
    let o = dymos_in(dir, &all);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(code), "dymos {all:?}:\n{err}");
    err
}

/// `(case, x_f, status, objective bits, iterations, warm_from)` of every recorded case.
type Row = (i64, f64, String, Option<u64>, Option<i64>, Option<i64>);

fn rows(db: &Path) -> Vec<Row> {
    let c = Connection::open(db).unwrap();
    let mut st = c
        .prepare(
            "SELECT case_index, x_f, status, objective, iterations, warm_from FROM results
             JOIN cases USING (case_index) ORDER BY case_index",
        )
        .unwrap();
    st.query_map([], |r| {
        Ok((
            r.get(0)?,
            r.get(1)?,
            r.get(2)?,
            r.get::<_, Option<f64>>(3)?.map(f64::to_bits),
            r.get(4)?,
            r.get(5)?,
        ))
    })
    .unwrap()
    .collect::<rusqlite::Result<_>>()
    .unwrap()
}

/// The same seed draws the same cases on one thread and on two, with the same results bit
/// for bit; another seed draws other cases; every draw lies in its range and the times
/// increase with x_f (the cycloid's).
#[test]
fn a_monte_carlo_draws_the_same_cases_for_a_seed_on_any_number_of_threads() {
    let dir = scratch("sweep-mc");
    for (jobs, seed, out) in [("1", "3", "a.db"), ("2", "3", "b.db"), ("1", "4", "c.db")] {
        sweep(
            &dir,
            &[
                "brachistochrone",
                "--random",
                "x_f=uniform(5,15)",
                "--cases",
                "4",
                "--seed",
                seed,
                "--out",
                out,
                "--jobs",
                jobs,
                "-q",
            ],
            0,
        );
    }
    let (a, b, c) = (
        rows(&dir.join("a.db")),
        rows(&dir.join("b.db")),
        rows(&dir.join("c.db")),
    );
    assert_eq!(a.len(), 4);
    assert_eq!(a, b);
    assert!(a.iter().zip(&c).all(|(x, y)| x.1 != y.1), "{a:?}\n{c:?}");
    let mut by_x: Vec<(f64, f64)> = a
        .iter()
        .map(|r| {
            assert_eq!(r.2, "optimal", "{r:?}");
            assert!((5.0..15.0).contains(&r.1), "{r:?}");
            (r.1, f64::from_bits(r.3.unwrap()))
        })
        .collect();
    by_x.sort_by(|p, q| p.0.total_cmp(&q.0));
    assert!(by_x.windows(2).all(|w| w[1].1 > w[0].1), "{by_x:?}");
    // The summary CSV names the drawn option.
    let csv = std::fs::read_to_string(dir.join("a.csv")).unwrap();
    assert!(csv.starts_with("case,x_f,status"), "{csv}");
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--warm-start` on one thread: every case after the first starts from the one before it
/// (the nearest solved), records it, and reaches the cold start's answer.
#[test]
fn warm_start_begins_from_the_nearest_solved_case() {
    let dir = scratch("sweep-warm");
    for (out, warm) in [("cold.db", false), ("warm.db", true)] {
        let mut args = vec![
            "brachistochrone",
            "--grid",
            "x_f=5:15:6",
            "--out",
            out,
            "--jobs",
            "1",
            "-q",
        ];
        if warm {
            args.push("--warm-start");
        }
        sweep(&dir, &args, 0);
    }
    let (cold, warm) = (rows(&dir.join("cold.db")), rows(&dir.join("warm.db")));
    assert_eq!(warm.len(), 6);
    assert_eq!(warm[0].5, None);
    for (k, (w, c)) in warm.iter().zip(&cold).enumerate() {
        assert_eq!(w.2, "optimal", "{w:?}");
        assert_eq!(c.5, None);
        if k > 0 {
            assert_eq!(w.5, Some(k as i64 - 1), "{w:?}");
        }
        let (tw, tc) = (f64::from_bits(w.3.unwrap()), f64::from_bits(c.3.unwrap()));
        assert!(((tw - tc) / tc).abs() < 1e-7, "x_f = {}: {tw} vs {tc}", w.1);
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--plot s.svg` draws the objective against the swept option, `--plot h.png` of a Monte
/// Carlo the histogram of the objectives (a PNG file: its signature and its IHDR size); an
/// unknown format is refused before anything runs.
#[test]
fn the_summary_plot_is_written_as_svg_or_png() {
    let dir = scratch("sweep-plot");
    sweep(
        &dir,
        &[
            "brachistochrone",
            "--grid",
            "x_f=5:15:3",
            "--out",
            "s.db",
            "--plot",
            "s.svg",
            "-q",
        ],
        0,
    );
    let svg = std::fs::read_to_string(dir.join("s.svg")).unwrap();
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    assert!(svg.contains("x_f") && svg.contains("objective of 3 cases"));
    // Three converged cases: three dots (circles), no cross.
    assert_eq!(svg.matches("<circle").count(), 3, "{svg}");
    sweep(
        &dir,
        &[
            "brachistochrone",
            "--random",
            "x_f=uniform(5,15)",
            "--cases",
            "3",
            "--out",
            "h.db",
            "--plot",
            "h.png",
            "-q",
        ],
        0,
    );
    let png = std::fs::read(dir.join("h.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
    assert_eq!(&png[12..16], b"IHDR");
    let (w, h) = (
        u32::from_be_bytes(png[16..20].try_into().unwrap()),
        u32::from_be_bytes(png[20..24].try_into().unwrap()),
    );
    assert_eq!((w, h), (900, 560));
    refused_naming(
        &dir,
        &[
            "sweep",
            "brachistochrone",
            "--grid",
            "x_f=5:15:3",
            "--out",
            "t.db",
            "--plot",
            "s.pdf",
        ],
        &["--plot s.pdf", ".svg or .png"],
    );
    assert!(!dir.join("t.db").exists());
    let _ = std::fs::remove_dir_all(&dir);
}

/// Bad Monte Carlo input is refused with the reason.
#[test]
fn bad_random_input_is_refused() {
    let dir = scratch("sweep-mc-bad");
    for (args, says) in [
        (
            vec!["--random", "x_f=uniform(15,5)", "--cases", "3"],
            vec!["needs LO < HI"],
        ),
        (
            vec!["--random", "x_f=uniform(5,15)", "--cases", "many"],
            vec!["--cases many", "number of cases to draw"],
        ),
        (
            vec!["--grid", "x_f=5:15:3", "--seed", "1"],
            vec!["--seed applies to --random"],
        ),
        (
            vec!["--random", "mass=normal(1,0.1)", "--cases", "3"],
            vec!["unknown option 'mass'"],
        ),
    ] {
        let mut all = vec!["sweep", "brachistochrone", "--out", "x.db"];
        all.extend(args);
        refused_naming(&dir, &all, &says);
        assert!(!dir.join("x.db").exists());
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The min-time climb's Monte Carlo options: `--m0` and `--drag-factor` at Dymos' values
/// give the default run's objective bit for bit (the reference 324.0595946 s), and a value
/// that is not a positive number is refused naming the option.
#[test]
fn the_climb_dispersion_options_keep_the_reference_and_refuse_bad_values() {
    let dir = scratch("sweep-climb-options");
    let objective = |extra: &[&str]| -> u64 {
        let mut args = vec!["run", "min-time-climb", "--no-files", "-q", "--json", "-"];
        args.extend(extra);
        let o = dymos_in(&dir, &args);
        assert_eq!(
            o.status.code(),
            Some(0),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
        let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        v["objective"].as_f64().unwrap().to_bits()
    };
    let reference = objective(&[]);
    assert!((f64::from_bits(reference) - 324.0595946).abs() < 5e-8);
    assert_eq!(
        objective(&["--m0", "19030.468", "--drag-factor", "1"]),
        reference
    );
    for (flag, value) in [("--m0", "0"), ("--drag-factor", "0")] {
        refused_naming(
            &dir,
            &["run", "min-time-climb", "--no-files", flag, value],
            &[&flag[2..], "positive"],
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
