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

/// The time split as a bar of proportional segments, with the numbers.
fn time_split(s: &RunSummary) -> String {
    let t = &s.time;
    let other = (t.total - t.setup - t.solve).max(0.0);
    let setup_only = (t.setup - t.coloring).max(0.0);
    let parts = [
        ("setup", setup_only, "#1f77b4"),
        ("sparsity and coloring", t.coloring, "#ff7f0e"),
        ("solve", t.solve, "#2ca02c"),
        ("other", other, "#999999"),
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
    if let Some((_, first)) = s.timeseries.first() {
        rows.push(("timeseries nodes".into(), first.len().to_string()));
    }
    body += &table(&rows);
    if !s.values.is_empty() {
        body += "<h2>Results</h2>\n";
        let vals: Vec<(String, String)> =
            s.values.iter().map(|(n, v)| (n.clone(), num(*v))).collect();
        body += &table(&vals);
    }
    body += "<h2>Time</h2>\n";
    body += &time_split(s);
    if !s.history.is_empty() {
        body += "<h2>Iterations</h2>\n";
        let series = vec![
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
        body += &dymos_plot::history_svg("convergence", &series)?;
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
        for f in dymos_plot::figures(&s.timeseries, &s.timeseries_units)? {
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
figure{margin:1em 0}";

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
