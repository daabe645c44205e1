//! What `dymos run` prints: the iteration log, the summary table, the JSON summary.

use dymos_nlp::IterationStats;
use dymos_problems::{RunSummary, SetupInfo};
use serde_json::{Map, Value, json};
use std::io::Write;

/// Where human-readable output goes: stdout, or stderr when stdout carries JSON.
#[derive(Debug, Clone, Copy)]
pub struct Out {
    to_stderr: bool,
}

impl Out {
    /// Human output on stderr when `json_stdout`, else on stdout.
    pub fn new(json_stdout: bool) -> Self {
        Out {
            to_stderr: json_stdout,
        }
    }

    /// Write `text` (lines end with `\n`). Output errors (a closed pipe) are ignored.
    pub fn write(&self, text: &str) {
        let _ = if self.to_stderr {
            std::io::stderr().lock().write_all(text.as_bytes())
        } else {
            std::io::stdout().lock().write_all(text.as_bytes())
        };
    }
}

/// `v` in IPOPT's scientific style with `prec` digits after the point: `1.7014017e+01`.
pub fn sci(v: f64, prec: usize) -> String {
    if !v.is_finite() {
        return format!("{v}");
    }
    let s = format!("{v:.prec$e}");
    match s.split_once('e') {
        Some((mantissa, exp)) => {
            let e: i32 = exp.parse().unwrap_or(0);
            let sign = if e < 0 { '-' } else { '+' };
            format!("{mantissa}e{sign}{:02}", e.abs())
        }
        None => s,
    }
}

/// A value for the summary: fixed point when of moderate size, else scientific.
pub fn num(v: f64) -> String {
    let a = v.abs();
    if a == 0.0 || (1e-4..1e7).contains(&a) {
        format!("{v:.10}")
    } else {
        sci(v, 10)
    }
}

/// A progress line on stderr (the human output's progress, never on a JSON stdout).
pub fn progress(text: &str) {
    let _ = std::io::stderr().lock().write_all(text.as_bytes());
}

/// The progress line when setup (with coloring) is done.
pub fn setup_done_line(i: &SetupInfo) -> String {
    format!(
        "set up in {:.3} s ({} variables, {} constraints; sparsity and coloring {:.3} s: {} forward, {} reverse colors); solving\n",
        i.setup_s, i.n_vars, i.n_cons, i.coloring_s, i.colors.0, i.colors.1
    )
}

/// The header of the iteration log.
pub fn history_header() -> String {
    format!(
        "{:>5} {:>15} {:>10} {:>10} {:>6} {:>10} {:>10}\n",
        "iter", "objective", "inf_pr", "inf_du", "lg(mu)", "alpha_pr", "elapsed_s"
    )
}

/// One line of the iteration log.
pub fn history_line(s: &IterationStats) -> String {
    let lg_mu = if s.mu > 0.0 {
        format!("{:.1}", s.mu.log10())
    } else {
        "-".to_string()
    };
    format!(
        "{:>5} {:>15} {:>10} {:>10} {:>6} {:>10} {:>10.4}\n",
        s.iter,
        sci(s.objective, 8),
        sci(s.inf_pr, 2),
        sci(s.inf_du, 2),
        lg_mu,
        sci(s.alpha_pr, 2),
        s.elapsed_s
    )
}

/// The whole iteration log (nothing when the backend reported no iterations).
pub fn print_history(out: &Out, history: &[IterationStats]) {
    if history.is_empty() {
        return;
    }
    let mut text = history_header();
    for s in history {
        text += &history_line(s);
    }
    text.push('\n');
    out.write(&text);
}

/// The summary table; `verbose` adds the number of linear solves in total derivatives.
pub fn print_table(out: &Out, s: &RunSummary, verbose: bool) {
    let t = &s.time;
    let mut rows: Vec<(String, String)> = vec![
        ("problem".into(), s.problem.clone()),
        ("status".into(), s.status.as_str().into()),
    ];
    // A failed solve due to the ODE names the phase, the variable and the node.
    if let Some(f) = &s.fault {
        rows.push(("fault".into(), f.to_string()));
    }
    rows.extend([
        ("objective".into(), num(s.objective)),
        ("iterations".into(), s.iterations.to_string()),
        ("variables".into(), s.n_vars.to_string()),
        ("constraints".into(), s.n_cons.to_string()),
        (
            "colors".into(),
            format!(
                "{} fwd + {} rev = {} solves per Jacobian",
                s.colors.0,
                s.colors.1,
                s.colors.0 + s.colors.1
            ),
        ),
        ("derivatives".into(), s.deriv_mode.as_str().into()),
        ("hessian".into(), s.hessian.clone()),
        ("solver".into(), s.solver.clone()),
        (
            "time (s)".into(),
            format!(
                "setup {:.4} (sparsity {:.4}, coloring {:.4} {}), solve {:.4}, total {:.4}",
                t.setup, t.sparsity, t.coloring, s.coloring_source, t.solve, t.total
            ),
        ),
        (
            "jacobians".into(),
            format!(
                "{} in {:.4} s ({:.6} s each)",
                s.n_totals,
                s.totals_s,
                per_jacobian(s)
            ),
        ),
    ]);
    if let Some(text) = crate::consistency::line(s) {
        rows.push(("consistency".into(), text));
    }
    if let Some((_, first)) = s.timeseries.first() {
        let names: Vec<&str> = s.timeseries.iter().map(|(n, _)| n.as_str()).collect();
        let text = format!("{} nodes: {}", first.len(), names.join(", "));
        rows.push(("timeseries".into(), text));
    }
    if verbose {
        rows.push((
            "linear solves".into(),
            format!(
                "{} for the total Jacobians",
                s.n_totals * (s.colors.0 + s.colors.1)
            ),
        ));
        let pct = |x: f64| 100.0 * x / t.total.max(1e-12);
        let derivs = s.totals_s.min(t.solve);
        rows.push((
            "time split".into(),
            format!(
                "setup {:.1}%, coloring {:.1}%, derivatives {:.1}%, solver {:.1}%, other {:.1}%",
                pct((t.setup - t.coloring).max(0.0)),
                pct(t.coloring),
                pct(derivs),
                pct(t.solve - derivs),
                pct((t.total - t.setup - t.solve).max(0.0))
            ),
        ));
        for p in &s.phases {
            rows.push((
                "phase".into(),
                format!(
                    "{}: {}, {} segments of order {}, {} nodes",
                    p.phase,
                    p.transcription,
                    p.segments,
                    p.orders
                        .iter()
                        .map(|o| o.to_string())
                        .collect::<Vec<_>>()
                        .join("/"),
                    p.nodes
                ),
            ));
        }
        rows.push((
            "active".into(),
            format!(
                "{} inequality rows on their limits",
                s.active_constraints.len()
            ),
        ));
    }
    let mut text = String::new();
    for (k, v) in &rows {
        text += &format!("{k:<13} {v}\n");
    }
    if !s.values.is_empty() {
        text += "values\n";
        let w = s
            .values
            .iter()
            .map(|(n, _)| n.len())
            .max()
            .unwrap_or(0)
            .max(11);
        for (name, v) in &s.values {
            text += &format!("  {name:<w$} {:>18}\n", num(*v));
        }
    }
    out.write(&text);
}

/// The one-line result of `--quiet`.
pub fn print_one_line(out: &Out, s: &RunSummary) {
    out.write(&format!(
        "{}: {}, objective {}, {} iterations, {:.3} s{}\n",
        s.problem,
        s.status.as_str(),
        num(s.objective),
        s.iterations,
        s.time.total,
        s.fault
            .as_ref()
            .map_or(String::new(), |f| format!(" ({f})"))
    ));
}

/// Seconds per total Jacobian (0 when none was computed).
pub fn per_jacobian(s: &RunSummary) -> f64 {
    if s.n_totals == 0 {
        0.0
    } else {
        s.totals_s / s.n_totals as f64
    }
}

/// The JSON summary. Keys: `problem`, `status`, `objective`, `iterations`, `n_vars`,
/// `n_cons`, `message` (the backend's), `fault` (a faulty ODE named, or null),
/// `colors {fwd, rev, total}`, `time_s {setup, sparsity, coloring, solve, total}`,
/// `coloring_source`, `solver`, `derivatives`, `hessian`, `values {name: number}`,
/// `totals {evaluations, time_s, per_jacobian_s}`, `setup_warnings` and `warnings` (the
/// lines `dymos run` prints as `warning:`), `consistency` (the explicit
/// simulation's verdict per phase, see [`crate::consistency::json`]; null for a plain
/// NLP), and
/// for optimal-control problems `timeseries {column: [value at each node]}`. Non-finite
/// numbers become `null`.
pub fn to_json(s: &RunSummary) -> Value {
    let values: Map<String, Value> = s
        .values
        .iter()
        .map(|(n, v)| (n.clone(), json!(v)))
        .collect();
    let mut j = json!({
        "problem": s.problem,
        "status": s.status.as_str(),
        "objective": s.objective,
        "iterations": s.iterations,
        "n_vars": s.n_vars,
        "n_cons": s.n_cons,
        "colors": { "fwd": s.colors.0, "rev": s.colors.1, "total": s.colors.0 + s.colors.1 },
        "time_s": {
            "setup": s.time.setup,
            "sparsity": s.time.sparsity,
            "coloring": s.time.coloring,
            "solve": s.time.solve,
            "total": s.time.total,
        },
        "solver": s.solver,
        "derivatives": s.deriv_mode.as_str(),
        "hessian": s.hessian,
        "attempts": crate::attempts::json(&s.attempts),
        "message": s.message,
        "fault": s.fault.as_ref().map(|f| f.to_string()),
        "consistency": crate::consistency::json(s),
        "setup_warnings": s.setup_warnings,
        "warnings": s.warnings,
        "values": values,
        "coloring_source": s.coloring_source,
        "totals": {
            "evaluations": s.n_totals,
            "time_s": s.totals_s,
            "per_jacobian_s": per_jacobian(s),
        },
    });
    if !s.timeseries.is_empty() {
        let ts: Map<String, Value> = s
            .timeseries
            .iter()
            .map(|(n, v)| (n.clone(), json!(v)))
            .collect();
        j["timeseries"] = Value::Object(ts);
    }
    j
}

/// Write the `--json` value: to stdout when the target is `-`, else to the file (nothing when
/// no target was given). One writer for every command that takes `--json`.
pub fn write_json(target: Option<&std::path::Path>, value: &Value) -> anyhow::Result<()> {
    use anyhow::Context as _;
    match target {
        None => {}
        Some(p) if p.as_os_str() == "-" => {
            let mut stdout = std::io::stdout().lock();
            serde_json::to_writer_pretty(&mut stdout, value)?;
            writeln!(stdout)?;
        }
        Some(p) => {
            let body = serde_json::to_string_pretty(value)? + "\n";
            std::fs::write(p, body).with_context(|| format!("writing {}", p.display()))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_line_has_seven_columns() {
        let s = IterationStats {
            iter: 3,
            objective: 17.0,
            inf_pr: 1e-3,
            inf_du: 2e-4,
            mu: 1e-2,
            alpha_pr: 1.0,
            elapsed_s: 0.5,
        };
        let line = history_line(&s);
        assert_eq!(line.split_whitespace().count(), 7);
        assert!(line.contains("-2.0"));
        assert!(line.contains("1.70000000e+01") && line.contains("2.00e-04"));
    }

    #[test]
    fn the_setup_line_names_sizes_and_times() {
        let l = setup_done_line(&SetupInfo {
            n_vars: 120,
            n_cons: 100,
            colors: (7, 0),
            setup_s: 0.25,
            coloring_s: 0.05,
        });
        assert!(l.contains("0.250 s") && l.contains("120 variables"), "{l}");
        assert!(
            l.contains("100 constraints") && l.contains("7 forward"),
            "{l}"
        );
    }

    #[test]
    fn numbers_format() {
        assert_eq!(sci(17.0140173, 7), "1.7014017e+01");
        assert_eq!(sci(0.0, 2), "0.00e+00");
        assert_eq!(sci(-1.5e-12, 2), "-1.50e-12");
        assert_eq!(num(3.5), "3.5000000000");
        assert_eq!(num(2.5e-9), "2.5000000000e-09");
        assert_eq!(history_header().split_whitespace().count(), 7);
    }
}
