//! The warning about a state outside its physical range (issue 14) reaches `dymos run`'s
//! stderr and the `warnings` of `--json`: a mass `q' = u`, `q(0) = 1 kg`, `u` in
//! [-2, 0] kg/s, over a fixed 1 s, minimizing `q(1)`, ends at the closed form's
//! `q(1) = -1 kg` (the solution is linear, so the collocation is exact; compared to 1e-7,
//! the solver's bound relaxation on `u >= -2`).

use crate::common;
use serde_json::Value;

const DRAIN: &str = r#"name = "drain"
description = "q' = u from q(0) = 1 kg over 1 s, minimize q(1)"

[[phase]]
name = "drain"
segments = 5
order = 3

[phase.time]
fix_initial = true
fix_duration = true
initial = 0.0
duration = 1.0

[phase.ode]
inputs = { u = "kg/s" }
outputs = [{ name = "u_sq", expr = "u**2", units = "kg**2/s**2" }]

[phase.states.q]
rate_source = "u"
units = "kg"
fix_initial = true
guess = [1.0, 0.5]

[phase.controls.u]
units = "kg/s"
lower = -2.0
upper = 0.0
guess = [-1.0, -1.0]

[objective]
name = "drain.q"
loc = "final"
"#;

#[test]
fn a_negative_mass_is_warned_about_on_stderr_and_in_the_json() {
    let dir = common::scratch("physical-range-cli");
    std::fs::write(dir.join("drain.toml"), DRAIN).expect("write");
    let o = common::dymos_in(
        &dir,
        &["run", "drain.toml", "-q", "--json", "-", "--no-files"],
    );
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(0), "{err}");
    let v: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    // The closed form: q(1) = -1 kg.
    let obj = v["objective"].as_f64().expect("a number");
    assert!((obj + 1.0).abs() < 1e-7, "{obj}");
    let warnings: Vec<&str> = v["warnings"]
        .as_array()
        .expect("warnings")
        .iter()
        .filter_map(Value::as_str)
        .collect();
    let w = warnings
        .iter()
        .find(|w| w.contains("a negative mass"))
        .unwrap_or_else(|| panic!("{warnings:?}"));
    assert!(w.contains("phase 'drain', state 'q'"), "{w}");
    assert!(w.contains("kg at t = 1)"), "{w}");
    assert!(err.contains(&format!("warning: {w}")), "{err}");
    assert!(v["setup_warnings"].is_array(), "{v:#}");
}
