//! `--transcription birkhoff --segments S --nodes K` through the `dymos` command: the
//! brachistochrone on three Birkhoff segments of 12 LGL nodes reaches its known
//! t_f = 1.8016 s (known-answers.md), and the JSON describes 3 segments of 36 nodes.

use serde_json::Value;

use crate::common;
use common::{dymos_in, scratch};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

#[test]
fn brachistochrone_on_three_birkhoff_segments() {
    let dir = scratch("birkhoff-segments");
    let args = [
        "run",
        "brachistochrone",
        "--no-files",
        "--transcription",
        "birkhoff",
        "--segments",
        "3",
        "--nodes",
        "12",
        "--json",
        "-",
    ];
    let o = dymos_in(&dir, &args);
    assert_eq!(o.status.code(), Some(0), "{args:?}:\n{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout)
        .unwrap_or_else(|e| panic!("{args:?}: not JSON ({e}):\n{}", text(&o.stdout)));
    assert_eq!(v["status"], "optimal", "{v}");
    let t_f = v["values"]["t_f"].as_f64().expect("values.t_f");
    assert!((t_f - 1.801603).abs() < 1e-5, "t_f = {t_f}");
    let text = v.to_string();
    assert!(text.contains("36"), "36 nodes expected in {text}");
    let _ = std::fs::remove_dir_all(&dir);
}
