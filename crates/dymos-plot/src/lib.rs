//! Plots of dymos-rs timeseries: one figure per timeseries variable against time, every
//! phase that has the variable in its own color, the solution nodes as markers, units on the
//! axes, bounds and path-constraint limits as dashed lines, a simulation as a line
//! ([`PlotData`]). PNG and SVG, drawn by `plotters` in pure Rust with a vendored font (DejaVu Sans,
//! registered through `ab_glyph`), so no system library (fontconfig, freetype) is needed.
//!
//! The input is the timeseries table of an optimal-control run (columns named
//! `<phase>.<variable>`, each phase with a `<phase>.time` column), as
//! `dymos_problems::RunSummary::timeseries` holds it.
//!
//! ```no_run
//! let columns = vec![
//!     ("phase0.time".to_string(), vec![0.0, 0.5, 1.0]),
//!     ("phase0.x".to_string(), vec![0.0, 2.0, 3.0]),
//! ];
//! let units = vec![Some("s".to_string()), Some("m".to_string())];
//! let written = dymos_plot::write_plots(&columns, &units, std::path::Path::new("plots"))?;
//! # Ok::<(), dymos_plot::PlotError>(())
//! ```

mod batch;
mod draw;
mod figure;
mod history;
mod sparsity;

pub use batch::{
    BatchPlot, SweepPoint, batch_svg, histogram, histogram_svg, sweep_svg, write_batch_plot,
};
pub use figure::{ColumnLimits, Figure, LimitLine, Trace, add_limits, add_simulation, figures};
pub use history::{HistorySeries, history_svg};
pub use sparsity::{Recovered, SparsityPicture, group_color, write_sparsity};

use std::path::{Path, PathBuf};

/// Errors while plotting.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum PlotError {
    /// A phase has variables but no `<phase>.time` column to plot them against.
    #[error("phase '{phase}' has no '{phase}.time' column to plot its variables against")]
    NoTime {
        /// The phase.
        phase: String,
    },
    /// A column's length differs from its phase's time column.
    #[error("column '{column}' has {len} values but '{phase}.time' has {time_len}")]
    Length {
        /// The column.
        column: String,
        /// The phase.
        phase: String,
        /// The column's length.
        len: usize,
        /// The time column's length.
        time_len: usize,
    },
    /// The units list does not match the columns.
    #[error("{units} units given for {columns} columns")]
    Units {
        /// Number of units.
        units: usize,
        /// Number of columns.
        columns: usize,
    },
    /// Creating the directory or writing a file failed.
    #[error("writing {path}: {source}")]
    Io {
        /// The file or directory.
        path: PathBuf,
        /// The error.
        source: std::io::Error,
    },
    /// The drawing backend failed.
    #[error("drawing '{figure}': {message}")]
    Draw {
        /// The figure's variable.
        figure: String,
        /// The backend's message.
        message: String,
    },
}

/// Write `<variable>.png` and `<variable>.svg` into `dir` (created if needed) for every
/// timeseries variable of `columns` (`units[k]` are the units of `columns[k]`). Returns the
/// files written, PNG then SVG for each variable, in column order.
pub fn write_plots(
    columns: &[(String, Vec<f64>)],
    units: &[Option<String>],
    dir: &Path,
) -> Result<Vec<PathBuf>, PlotError> {
    write_figures(&figures(columns, units)?, dir)
}

/// Everything a run's plots show: the timeseries with its units, the limits of its
/// columns, and the simulation (columns like the timeseries; empty when there is none).
#[derive(Debug, Clone, Copy)]
pub struct PlotData<'a> {
    /// Timeseries columns `<phase>.<variable>`, each phase with `<phase>.time`.
    pub columns: &'a [(String, Vec<f64>)],
    /// Units of each column (or empty).
    pub units: &'a [Option<String>],
    /// Bounds and path-constraint limits per column.
    pub limits: &'a ColumnLimits,
    /// The simulation's columns.
    pub simulation: &'a [(String, Vec<f64>)],
}

impl PlotData<'_> {
    /// One figure per variable, with its limits and simulation.
    pub fn figures(&self) -> Result<Vec<Figure>, PlotError> {
        let mut figs = figures(self.columns, self.units)?;
        add_limits(&mut figs, self.limits);
        add_simulation(&mut figs, self.simulation)?;
        Ok(figs)
    }

    /// Write every figure as PNG and SVG into `dir`, like [`write_plots`].
    pub fn write(&self, dir: &Path) -> Result<Vec<PathBuf>, PlotError> {
        write_figures(&self.figures()?, dir)
    }
}

/// Write `<variable>.png` and `<variable>.svg` for every figure into `dir` (created if
/// needed); returns the files written, PNG then SVG for each figure.
pub fn write_figures(figs: &[Figure], dir: &Path) -> Result<Vec<PathBuf>, PlotError> {
    std::fs::create_dir_all(dir).map_err(|source| PlotError::Io {
        path: dir.to_path_buf(),
        source,
    })?;
    let mut written = Vec::new();
    for f in figs {
        let stem = file_stem(&f.variable);
        let png = dir.join(format!("{stem}.png"));
        draw::png(f, &png)?;
        written.push(png);
        let svg = dir.join(format!("{stem}.svg"));
        let text = draw::svg_string(f)?;
        std::fs::write(&svg, text).map_err(|source| PlotError::Io {
            path: svg.clone(),
            source,
        })?;
        written.push(svg);
    }
    Ok(written)
}

/// The SVG text of one figure (for embedding in an HTML page).
pub fn svg_string(figure: &Figure) -> Result<String, PlotError> {
    draw::svg_string(figure)
}

/// A file name for a variable: letters, digits, `-` and `_` kept, anything else `_`.
pub fn file_stem(variable: &str) -> String {
    variable
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn file_stems_are_safe() {
        assert_eq!(file_stem("theta"), "theta");
        assert_eq!(file_stem("pos[1]"), "pos_1_");
        assert_eq!(file_stem("../x"), "___x");
    }
}
