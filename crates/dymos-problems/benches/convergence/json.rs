//! The benchmark's `--json FILE`: every run as one JSON object (hand-written, no
//! dependency).

use crate::Args;
use std::fmt::Write as _;

/// A JSON string literal.
pub fn json_str(s: &str) -> String {
    let mut o = String::from("\"");
    for c in s.chars() {
        match c {
            '"' => o.push_str("\\\""),
            '\\' => o.push_str("\\\\"),
            c if (c as u32) < 0x20 => {
                let _ = write!(o, "\\u{:04x}", c as u32);
            }
            c => o.push(c),
        }
    }
    o.push('"');
    o
}

/// A number, `null` when not finite.
pub fn json_num(x: f64) -> String {
    if x.is_finite() {
        format!("{x}")
    } else {
        "null".into()
    }
}

/// Write every run so far to `--json FILE` (after each configuration, so a long run that is
/// stopped keeps what it did).
pub fn write_json(a: &Args, json: &[String]) {
    if let Some(path) = &a.json {
        let body = format!("[\n{}\n]\n", json.join(",\n"));
        if let Err(e) = std::fs::write(path, body) {
            eprintln!("convergence: cannot write {path}: {e}");
            std::process::exit(1);
        }
    }
}
