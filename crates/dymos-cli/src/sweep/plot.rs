//! `dymos sweep --plot FILE.svg|png`: for a grid or a case table, the objective of every
//! finished case against each swept option (numeric options only), converged cases as
//! dots, the others as crosses; for a Monte Carlo (`--random`), the histogram of the
//! converged cases' objectives.

use super::cases::CaseTable;
use anyhow::{Context, Result, bail};
use dymos_plot::BatchPlot;
use std::path::Path;

/// Check `--plot`'s file name before the batch runs (SVG or PNG).
pub fn check(path: &Path) -> Result<()> {
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") || e.eq_ignore_ascii_case("png") => Ok(()),
        _ => bail!(
            "--plot {}: the summary plot is written as SVG or PNG; give a file name ending in .svg or .png",
            path.display()
        ),
    }
}

/// The number of histogram bins for `n` values: Sturges' rule, `1 + log2 n`, rounded up.
fn bins(n: usize) -> usize {
    1 + (n.max(1) as f64).log2().ceil() as usize
}

/// Write the plot of `results` (`(case, converged, objective)`) over `table` to `path`,
/// a histogram when `monte_carlo`; returns how many cases it shows.
pub fn write(
    path: &Path,
    problem: &str,
    table: &CaseTable,
    results: &[(usize, bool, Option<f64>)],
    monte_carlo: bool,
) -> Result<usize> {
    if monte_carlo {
        let values: Vec<f64> = results.iter().filter(|r| r.1).filter_map(|r| r.2).collect();
        if values.is_empty() {
            bail!(
                "--plot {}: no case converged, so there is no objective to plot",
                path.display()
            );
        }
        let title = format!(
            "{problem}: objective of {} converged cases of {}",
            values.len(),
            results.len()
        );
        let plot = BatchPlot::Histogram {
            x_desc: "objective",
            values: &values,
            bins: bins(values.len()),
        };
        dymos_plot::write_batch_plot(path, &title, &plot)
            .with_context(|| format!("--plot {}", path.display()))?;
        return Ok(values.len());
    }
    let mut panels = Vec::new();
    let mut shown = 0;
    for (j, name) in table.names.iter().enumerate() {
        let pts: Vec<dymos_plot::SweepPoint> = results
            .iter()
            .filter_map(|&(i, ok, obj)| {
                let x = table.rows[i][j].parse::<f64>().ok()?;
                Some((x, obj?, ok))
            })
            .collect();
        if pts.is_empty() {
            continue;
        }
        shown = shown.max(pts.len());
        panels.push((name.clone(), pts));
    }
    if panels.is_empty() {
        bail!(
            "--plot {}: no finished case has an objective and a numeric swept value to plot",
            path.display()
        );
    }
    let title = format!("{problem}: objective of {} cases", results.len());
    let plot = BatchPlot::Sweep {
        y_desc: "objective",
        panels: &panels,
    };
    dymos_plot::write_batch_plot(path, &title, &plot)
        .with_context(|| format!("--plot {}", path.display()))?;
    Ok(shown)
}

#[cfg(test)]
mod tests {
    #[test]
    fn sturges_bins() {
        // 1 + ceil(log2 n): 200 cases -> 9 bins, 1 case -> 1.
        assert_eq!(super::bins(200), 9);
        assert_eq!(super::bins(1), 1);
    }
}
