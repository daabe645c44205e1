//! The attempts of a run (issue 14: the recovery's retries, the starts of a multi-start,
//! the refinement passes after a refuted solve), as a text table for `dymos run` and an
//! HTML section for the report: one row per solve, the kept one marked, under the reasons
//! the run made more than one solve (the same words in both).

use dymos::run::{Attempt, Change};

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

/// Why a run made more than one solve, as its attempts tell it: each reason once, in the
/// order they act (the starts, the retries within a solve, the refinement after one).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Why {
    /// A multi-start: the guess and this many drawn starts.
    MultiStart(usize),
    /// A solve failed and the recovery retried it.
    Recovery,
    /// The explicit simulation refuted a successful solve, and the grid was refined this
    /// many times.
    Refinement(usize),
}

impl Why {
    /// Every reason of `attempts`.
    fn of(attempts: &[Attempt]) -> Vec<Why> {
        let drawn = attempts.iter().map(|a| a.multi_start).max().unwrap_or(0);
        let passes = attempts
            .iter()
            .filter(|a| matches!(a.change, Some(Change::Refine { .. })))
            .count();
        // A retry of the recovery (a refused one included) is any other change.
        let retried = attempts.iter().any(|a| {
            a.change
                .as_ref()
                .is_some_and(|c| !matches!(c, Change::Refine { .. }))
        });
        let mut out = Vec::new();
        if drawn > 0 {
            out.push(Why::MultiStart(drawn));
        }
        if retried {
            out.push(Why::Recovery);
        }
        if passes > 0 {
            out.push(Why::Refinement(passes));
        }
        out
    }

    /// The heading's words, with the flag that turns it off.
    fn short(self) -> String {
        match self {
            Why::MultiStart(n) => format!(
                "multi-start: the guess and {n} drawn start{}, the best verified success kept; --multi-start 0 solves the guess alone",
                plural(n)
            ),
            Why::Recovery => {
                "recovery: a solve failed and was retried; --recovery off solves a failure once"
                    .into()
            }
            Why::Refinement(_) => "refinement: the explicit simulation refuted a successful solve and the grid was refined; --consistency-passes 0 refines no refuted solve".into(),
        }
    }

    /// The report's sentence.
    fn sentence(self) -> String {
        match self {
            Why::MultiStart(n) => format!(
                "The problem was solved from the guess and from {n} start{} drawn around it (multi-start), and the best verified success kept.",
                plural(n)
            ),
            Why::Recovery => "A solve failed, so it was retried (other Hessian, other barrier update, other backend; each from the guess and from the best point).".into(),
            Why::Refinement(p) => format!(
                "The explicit simulation refuted a successful solve, so the grid of the refuted phases was refined and the problem solved again from the refined solution ({p} refinement pass{}).",
                if p == 1 { "" } else { "es" }
            ),
        }
    }
}

fn plural(n: usize) -> &'static str {
    if n == 1 { "" } else { "s" }
}

/// The heading of the attempts table: why there is more than one solve (the same reasons
/// as the report's paragraph, [`html`]).
pub fn heading(attempts: &[Attempt]) -> String {
    let why: Vec<String> = Why::of(attempts).into_iter().map(Why::short).collect();
    match why.is_empty() {
        true => "attempts (every solve of the run)".into(),
        false => format!("attempts ({})", why.join("; ")),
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
    let why: Vec<String> = Why::of(attempts).into_iter().map(Why::sentence).collect();
    let why = match why.is_empty() {
        true => "Every solve of the run is listed.".to_string(),
        false => why.join(" "),
    };
    let mut h = format!(
        "<p>{} The result above is the kept attempt's.</p>\n<table class=\"log\"><tr>",
        esc(&why)
    );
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
