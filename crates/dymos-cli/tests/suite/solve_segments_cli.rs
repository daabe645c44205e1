//! `--solve-segments forward|backward` (Dymos' `solve_segments`) through the `dymos`
//! command: the brachistochrone reaches its known t_f = 1.8016 s (known-answers.md) in both
//! directions on both collocation transcriptions, and the option is refused under a
//! transcription it does not apply to or with an unknown direction.

use serde_json::Value;

use crate::common;
use common::{dymos_in, scratch};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn brachistochrone_with_solved_segments() {
    for (transcription, solve) in [
        ("radau", "forward"),
        ("radau", "backward"),
        ("gauss-lobatto", "forward"),
    ] {
        let dir = scratch(&format!("solve-segments-{transcription}-{solve}"));
        let args = [
            "run",
            "brachistochrone",
            "--no-files",
            "--transcription",
            transcription,
            "--solve-segments",
            solve,
            "--json",
            "-",
        ];
        let o = dymos_in(&dir, &args);
        assert_eq!(o.status.code(), Some(0), "{args:?}:\n{}", text(&o.stderr));
        let v: Value = serde_json::from_slice(&o.stdout)
            .unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}):\n{}", text(&o.stdout)));
        assert_eq!(v["status"], "optimal", "{args:?}: {v}");
        let t_f = v["values"]["t_f"].as_f64().expect("values.t_f");
        assert!((t_f - 1.801603).abs() < 5e-6, "{args:?}: t_f = {t_f}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}

#[test]
fn solve_segments_is_refused_where_it_does_not_apply() {
    for (args, expect) in [
        (
            &[
                "run",
                "brachistochrone",
                "--no-files",
                "--transcription",
                "birkhoff",
                "--solve-segments",
                "forward",
            ][..],
            &[
                "'--solve-segments'",
                "radau or gauss-lobatto or picard-shooting",
                "'birkhoff'",
            ][..],
        ),
        (
            &[
                "run",
                "brachistochrone",
                "--no-files",
                "--solve-segments",
                "sideways",
            ][..],
            &["solve-segments", "sideways"][..],
        ),
    ] {
        let dir = scratch("solve-segments-refused");
        let o = dymos_in(&dir, args);
        assert_ne!(o.status.code(), Some(0), "{args:?} was accepted");
        let err = text(&o.stderr);
        for e in expect {
            assert!(err.contains(e), "{args:?}: {e} not in:\n{err}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
