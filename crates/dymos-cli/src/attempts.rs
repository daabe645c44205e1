//! The attempts of a run's recovery (issue 14), as a text table for `dymos run` and an
//! HTML section for the report: one row per solve, the kept one marked.

use dymos::run::Attempt;

/// The infeasibility or objective of an attempt that could not run prints as `-`.
fn val(v: f64) -> String {
    if v.is_nan() {
        "-".into()
    } else {
        format!("{v:.6e}")
    }
}

/// One row's cells: number, what, backend, status, iterations, objective, infeasibility,
/// time, kept.
fn cells(k: usize, a: &Attempt) -> [String; 9] {
    let status = match &a.error {
        Some(e) => format!("{} ({e})", a.status),
        None => a.status.to_string(),
    };
    [
        (k + 1).to_string(),
        a.describe(),
        a.backend.clone(),
        status,
        a.iterations.to_string(),
        val(a.objective),
        val(a.infeasibility),
        format!("{:.3}", a.time_s),
        if a.kept { "kept".into() } else { String::new() },
    ]
}

const HEADER: [&str; 9] = [
    "#",
    "attempt",
    "backend",
    "status",
    "iter",
    "objective",
    "infeasibility",
    "time (s)",
    "",
];

/// Whether any attempt is a grid refinement after a refuted solve.
fn refined(attempts: &[Attempt]) -> bool {
    attempts
        .iter()
        .any(|a| matches!(a.change, Some(dymos::run::Change::Refine { .. })))
}

/// The heading of the attempts table: why there is more than one solve.
pub fn heading(attempts: &[Attempt]) -> &'static str {
    if attempts.iter().any(|a| a.multi_start > 0) {
        "multi-start and recovery (every solve of the run)"
    } else if refined(attempts) {
        "attempts (a solve failed or the explicit simulation refuted it; --recovery off solves a failure once, --consistency-passes 0 refines no refuted solve)"
    } else {
        "recovery (the first solve failed; --recovery off solves once)"
    }
}

/// The attempts as an aligned text table (one line per attempt).
pub fn table(attempts: &[Attempt]) -> String {
    let rows: Vec<[String; 9]> = attempts
        .iter()
        .enumerate()
        .map(|(k, a)| cells(k, a))
        .collect();
    let mut w = HEADER.map(str::len);
    for r in &rows {
        for (i, c) in r.iter().enumerate() {
            w[i] = w[i].max(c.len());
        }
    }
    let line = |r: &[String]| {
        let s: Vec<String> = r
            .iter()
            .enumerate()
            .map(|(i, c)| format!("{c:<width$}", width = w[i]))
            .collect();
        s.join("  ").trim_end().to_string() + "\n"
    };
    let mut out = line(&HEADER.map(String::from));
    for r in &rows {
        out += &line(r);
    }
    out
}

/// The attempts as an HTML section body (the caller adds the heading).
pub fn html(attempts: &[Attempt], esc: impl Fn(&str) -> String) -> String {
    let why = if refined(attempts) {
        "A solve failed and was retried (other Hessian, other barrier update, other backend; each from the guess and from the best point), or the explicit simulation refuted a successful solve and the grid of the refuted phases was refined and the problem solved again."
    } else {
        "The first solve failed, so it was retried (other Hessian, other barrier update, other backend; each from the guess and from the best point)."
    };
    let mut h =
        format!("<p>{why} The result above is the kept attempt's.</p>\n<table class=\"log\"><tr>");
    for c in HEADER {
        h += &format!("<th>{}</th>", esc(c));
    }
    h += "</tr>\n";
    for (k, a) in attempts.iter().enumerate() {
        h += "<tr>";
        for c in cells(k, a) {
            h += &format!("<td>{}</td>", esc(&c));
        }
        h += "</tr>\n";
    }
    h + "</table>\n"
}

/// The attempts for the JSON summary (non-finite numbers become `null`).
pub fn json(attempts: &[Attempt]) -> serde_json::Value {
    let num = |v: f64| {
        if v.is_finite() {
            serde_json::json!(v)
        } else {
            serde_json::Value::Null
        }
    };
    attempts
        .iter()
        .map(|a| {
            serde_json::json!({
                "attempt": a.describe(),
                "backend": a.backend,
                "start": a.start.as_str(),
                "status": a.status.as_str(),
                "iterations": a.iterations,
                "objective": num(a.objective),
                "infeasibility": num(a.infeasibility),
                "time_s": a.time_s,
                "error": a.error,
                "kept": a.kept,
                "multi_start": a.multi_start,
            })
        })
        .collect()
}
