//! `--report FILE.html`: one self-contained HTML page on a run (no scripts, no external
//! files: the plots are inline SVG).

use crate::output::{num, sci};
use anyhow::{Context, Result};
use dymos_problems::RunSummary;
use std::path::Path;

/// `s` with `&`, `<`, `>` and `"` escaped for HTML.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// A two-column table.
fn table(rows: &[(String, String)]) -> String {
    let mut h = String::from("<table>\n");
    for (k, v) in rows {
        h += &format!("<tr><th>{}</th><td>{}</td></tr>\n", esc(k), esc(v));
    }
    h + "</table>\n"
}

/// The limits of every timeseries column as the plots take them: `(column, [(label,
/// value)])` with labels `lower bound`, `upper path constraint`, `path constraint` (an
/// equality).
pub fn plot_limits(s: &RunSummary) -> Vec<(String, Vec<(String, f64)>)> {
    s.timeseries_limits
        .iter()
        .map(|c| (c.column.clone(), c.plot_lines()))
        .collect()
}

/// The figures of a run: timeseries with limits and simulation.
pub fn figures(s: &RunSummary) -> Result<Vec<dymos_plot::Figure>> {
    let limits = plot_limits(s);
    let data = dymos_plot::PlotData {
        columns: &s.timeseries,
        units: &s.timeseries_units,
        limits: &limits,
        simulation: &s.sim_timeseries,
    };
    Ok(data.figures()?)
}

/// The phases as a table: transcription, segments and orders, nodes, variables.
fn phases_table(s: &RunSummary) -> String {
    let mut h = String::from(
        "<table class=\"grid\"><tr><th>phase</th><th>transcription</th><th>segments</th><th>orders</th><th>nodes</th><th>states</th><th>controls</th><th>parameters</th></tr>\n",
    );
    for p in &s.phases {
        let orders = if p.orders.iter().all(|o| Some(o) == p.orders.first()) {
            p.orders.first().map_or(String::new(), |o| o.to_string())
        } else {
            p.orders
                .iter()
                .map(|o| o.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        };
        h += &format!(
            "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&p.phase),
            esc(&p.transcription),
            p.segments,
            esc(&orders),
            p.nodes,
            esc(&p.states.join(", ")),
            esc(&p.controls.join(", ")),
            esc(&p.parameters.join(", "))
        );
    }
    h + "</table>\n"
}

/// Rows of the active-constraints table at most (the rest are counted).
const MAX_ACTIVE_ROWS: usize = 60;

/// The constraints and variable bounds on their limits.
fn active_table(s: &RunSummary) -> String {
    use dymos_problems::active::ActiveKind;
    let rows = &s.active_constraints;
    if rows.is_empty() {
        return "<p>No inequality constraint or variable bound is on its limit (equality constraints, such as the collocation defects, always are and are not listed).</p>\n".into();
    }
    let mut h = format!(
        "<p>{} rows on their limits (equality constraints, such as the collocation defects, are not listed). The multiplier is the objective's sensitivity to moving the limit outwards, with the sign flipped (the Lagrangian's convention), in the model's units.</p>\n",
        rows.len()
    );
    h += "<table class=\"log\"><tr><th>kind</th><th>name</th><th>index</th><th>side</th><th>value</th><th>bound</th><th>multiplier</th></tr>\n";
    for r in rows.iter().take(MAX_ACTIVE_ROWS) {
        let kind = match r.kind {
            ActiveKind::Constraint => "constraint",
            ActiveKind::VariableBound => "variable bound",
        };
        h += &format!(
            "<tr><td>{kind}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            esc(&r.name),
            r.index,
            r.side.as_str(),
            sci(r.value, 6),
            sci(r.bound, 6),
            sci(r.multiplier, 3)
        );
    }
    h += "</table>\n";
    if rows.len() > MAX_ACTIVE_ROWS {
        h += &format!("<p>... and {} more.</p>\n", rows.len() - MAX_ACTIVE_ROWS);
    }
    h
}

/// The time split as a bar of proportional segments, with the numbers.
fn time_split(s: &RunSummary) -> String {
    let t = &s.time;
    let other = (t.total - t.setup - t.solve).max(0.0);
    let setup_only = (t.setup - t.coloring).max(0.0);
    let derivs = s.totals_s.min(t.solve);
    let parts = [
        ("setup", setup_only, "#1f77b4"),
        ("sparsity and coloring", t.coloring, "#ff7f0e"),
        ("total derivatives (in the solve)", derivs, "#d62728"),
        (
            "solver and function evaluations",
            t.solve - derivs,
            "#2ca02c",
        ),
        ("other (results, simulation)", other, "#999999"),
    ];
    let total = parts.iter().map(|p| p.1).sum::<f64>().max(1e-12);
    let mut bar = String::from("<div class=\"bar\">");
    let mut legend = String::from("<ul>");
    for (name, secs, color) in parts {
        let pct = 100.0 * secs / total;
        bar +=
            &format!("<span style=\"width:{pct:.2}%;background:{color}\" title=\"{name}\"></span>");
        legend += &format!(
            "<li><span class=\"key\" style=\"background:{color}\"></span>{name}: {secs:.4} s ({pct:.1}%)</li>"
        );
    }
    format!("{bar}</div>\n{legend}</ul>\n")
}

/// The whole page.
pub fn html(s: &RunSummary) -> Result<String> {
    let mut body = format!("<h1>dymos run {}</h1>\n", esc(&s.problem));
    body += "<h2>Summary</h2>\n";
    let mut rows: Vec<(String, String)> = vec![
        ("status".into(), s.status.as_str().into()),
        ("objective".into(), num(s.objective)),
        ("iterations".into(), s.iterations.to_string()),
        ("NLP variables".into(), s.n_vars.to_string()),
        ("NLP constraints".into(), s.n_cons.to_string()),
        (
            "colors".into(),
            format!("{} forward, {} reverse", s.colors.0, s.colors.1),
        ),
        ("derivatives".into(), s.deriv_mode.as_str().into()),
        ("hessian".into(), s.hessian.clone()),
        ("solver".into(), s.solver.clone()),
        (
            "total derivatives".into(),
            format!("{} evaluations, {:.4} s", s.n_totals, s.totals_s),
        ),
    ];
    if let Some(text) = crate::consistency::line(s) {
        rows.push(("ODE consistency".into(), text));
    }
    if let Some((_, first)) = s.timeseries.first() {
        rows.push(("timeseries nodes".into(), first.len().to_string()));
    }
    body += &table(&rows);
    // What the run warned about (set-up warnings, a solution the ODE's simulation does not
    // follow, a negative duration): the same lines `dymos run` prints.
    let warnings: Vec<&String> = s.setup_warnings.iter().chain(&s.warnings).collect();
    if !warnings.is_empty() {
        body += "<h2>Warnings</h2>\n<ul>\n";
        for w in warnings {
            body += &format!("<li>{}</li>\n", esc(w));
        }
        body += "</ul>\n";
    }
    if s.attempts.len() > 1 {
        body += "<h2>Attempts</h2>\n";
        body += &crate::attempts::html(&s.attempts, esc);
    }
    if !s.phases.is_empty() {
        body += "<h2>Phases</h2>\n";
        body += &phases_table(s);
    }
    if !s.values.is_empty() {
        body += "<h2>Results</h2>\n";
        let vals: Vec<(String, String)> =
            s.values.iter().map(|(n, v)| (n.clone(), num(*v))).collect();
        body += &table(&vals);
    }
    body += "<h2>Active constraints</h2>\n";
    body += &active_table(s);
    body += "<h2>Scaling</h2>\n";
    body += &crate::scaling::html_section(s);
    body += "<h2>Time</h2>\n";
    body += &time_split(s);
    if !s.history.is_empty() {
        body += "<h2>Iterations</h2>\n";
        let objective: Vec<f64> = s.history.iter().map(|h| h.objective).collect();
        let lo = objective
            .iter()
            .copied()
            .filter(|v| v.is_finite())
            .fold(f64::INFINITY, f64::min);
        let obj_title = if lo > 0.0 {
            "objective"
        } else {
            "objective - min + 1"
        };
        let obj_plot: Vec<f64> = if lo > 0.0 {
            objective.clone()
        } else {
            objective.iter().map(|v| v - lo + 1.0).collect()
        };
        let series = vec![
            (obj_title.to_string(), obj_plot),
            (
                "primal infeasibility".to_string(),
                s.history.iter().map(|h| h.inf_pr).collect(),
            ),
            (
                "dual infeasibility".to_string(),
                s.history.iter().map(|h| h.inf_du).collect(),
            ),
            (
                "barrier parameter".to_string(),
                s.history.iter().map(|h| h.mu).collect(),
            ),
        ];
        body += &dymos_plot::history_svg("objective and infeasibilities (log10)", &series)?;
        body += "\n<table class=\"log\"><tr><th>iter</th><th>objective</th><th>inf_pr</th><th>inf_du</th><th>mu</th><th>alpha_pr</th><th>elapsed (s)</th></tr>\n";
        for h in &s.history {
            body += &format!(
                "<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.4}</td></tr>\n",
                h.iter,
                sci(h.objective, 8),
                sci(h.inf_pr, 2),
                sci(h.inf_du, 2),
                sci(h.mu, 2),
                sci(h.alpha_pr, 2),
                h.elapsed_s
            );
        }
        body += "</table>\n";
    }
    if !s.timeseries.is_empty() {
        body += "<h2>Timeseries</h2>\n";
        if !s.sim_timeseries.is_empty() {
            body += "<p>Markers: the solution at its nodes; lines: the explicit simulation; dashed: bounds and path-constraint limits.</p>\n";
        }
        for f in figures(s)? {
            body += "<figure>";
            body += &dymos_plot::svg_string(&f)?;
            body += "</figure>\n";
        }
    }
    Ok(format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>dymos run {}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n{body}</body>\n</html>\n",
        esc(&s.problem)
    ))
}

/// The page's style sheet.
const STYLE: &str = "body{font-family:sans-serif;max-width:960px;margin:2em auto;color:#222}\
table{border-collapse:collapse;margin:0.5em 0}th,td{padding:2px 10px;text-align:left}\
table.log td{font-family:monospace;text-align:right}tr:nth-child(even){background:#f3f3f3}\
.bar{display:flex;height:24px;width:100%;border:1px solid #444}.bar span{display:block}\
ul{list-style:none;padding:0}.key{display:inline-block;width:12px;height:12px;margin-right:6px}\
figure{margin:1em 0}table.grid td{border:1px solid #ccc}";

/// Write the report to `path`.
pub fn write(path: &Path, s: &RunSummary) -> Result<()> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    }
    std::fs::write(path, html(s)?).with_context(|| format!("writing {}", path.display()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn html_is_escaped() {
        assert_eq!(esc("<a & \"b\">"), "&lt;a &amp; &quot;b&quot;&gt;");
    }
}
