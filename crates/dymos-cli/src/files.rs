//! Files a run leaves behind: the timeseries as CSV.

use anyhow::{Context, Result};
use dymos_problems::RunSummary;
use std::path::{Path, PathBuf};

/// The default output directory of a problem: `dymos_out/<problem>`.
pub fn default_out_dir(problem: &str) -> PathBuf {
    Path::new("dymos_out").join(problem)
}

/// The header cell of a column: `name [units]`, or `name` when the units are not known.
pub fn column_header(name: &str, units: Option<&str>) -> String {
    match units {
        Some(u) if !u.is_empty() => format!("{name} [{u}]"),
        _ => name.to_string(),
    }
}

/// A CSV cell: quoted when it holds a comma, a quote or a line break.
fn cell(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The timeseries as CSV text: a header of `column [units]`, then one row per node. Columns
/// of phases with fewer nodes are padded with empty cells; non-finite values are written as
/// `NaN`, `inf` or `-inf`. Numbers are written in Rust's shortest round-trip form.
pub fn timeseries_csv(s: &RunSummary) -> String {
    let header: Vec<String> = s
        .timeseries
        .iter()
        .enumerate()
        .map(|(k, (name, _))| {
            let units = s.timeseries_units.get(k).and_then(|u| u.as_deref());
            cell(&column_header(name, units))
        })
        .collect();
    let rows = s.timeseries.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    let mut text = header.join(",") + "\n";
    for r in 0..rows {
        let line: Vec<String> = s
            .timeseries
            .iter()
            .map(|(_, v)| v.get(r).map_or_else(String::new, |x| format!("{x:?}")))
            .collect();
        text += &line.join(",");
        text.push('\n');
    }
    text
}

/// Write `timeseries.csv` into `dir` (created if needed); returns the file's path.
pub fn write_timeseries(dir: &Path, s: &RunSummary) -> Result<PathBuf> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("creating the output directory {}", dir.display()))?;
    let path = dir.join("timeseries.csv");
    std::fs::write(&path, timeseries_csv(s))
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

/// Write `simulation.csv` (the simulated states at the solution's nodes) into `dir`.
pub fn write_simulation(dir: &Path, s: &RunSummary) -> Result<PathBuf> {
    std::fs::create_dir_all(dir)
        .with_context(|| format!("creating the output directory {}", dir.display()))?;
    let mut sim = s.clone();
    sim.timeseries = s.sim_timeseries.clone();
    sim.timeseries_units = Vec::new();
    let path = dir.join("simulation.csv");
    std::fs::write(&path, timeseries_csv(&sim))
        .with_context(|| format!("writing {}", path.display()))?;
    Ok(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn headers_carry_units_and_cells_are_quoted() {
        assert_eq!(column_header("phase0.x", Some("m")), "phase0.x [m]");
        assert_eq!(column_header("phase0.x", None), "phase0.x");
        assert_eq!(cell("a,b"), "\"a,b\"");
        assert_eq!(cell("a\"b"), "\"a\"\"b\"");
        assert_eq!(cell("plain"), "plain");
    }
}
