//! The picture of a colored total-Jacobian sparsity (the paper's Figure 9a): every nonzero
//! drawn at (column, row), in the color of the group that recovers it, forward column
//! colors in cool hues and reverse row colors in warm ones, with a legend of the counts.

use crate::PlotError;
use crate::draw::{FAMILY, register_font};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// The group a nonzero is recovered from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Recovered {
    /// From the forward solve of this column color.
    Forward(usize),
    /// From the reverse solve of this row color.
    Reverse(usize),
}

/// A colored sparsity pattern to draw.
#[derive(Clone, Debug, Default)]
pub struct SparsityPicture {
    /// The title (for example the problem's name and the mode).
    pub title: String,
    /// Rows of the Jacobian (responses).
    pub nrows: usize,
    /// Columns of the Jacobian (design variables).
    pub ncols: usize,
    /// Number of forward (column) colors.
    pub n_fwd: usize,
    /// Number of reverse (row) colors.
    pub n_rev: usize,
    /// Every nonzero: `(row, column, group)`.
    pub entries: Vec<(usize, usize, Recovered)>,
}

/// Pixel size of the picture: the matrix area plus the legend on the right.
const SIZE: (u32, u32) = (1300, 1000);

/// Legend entries listed one by one up to this many colors per direction.
const LISTED: usize = 16;

/// The color of a group: forward colors spread over green-blue-violet hues, reverse colors
/// over red-orange ones, neighbouring color indices far apart (golden-ratio stepping, and
/// alternating lightness for the forward ones).
pub fn group_color(g: Recovered) -> HSLColor {
    let spread = |k: usize| (k as f64 * 0.618_033_988_75).fract();
    match g {
        // Hues 0.25..0.85: green, cyan, blue, violet.
        Recovered::Forward(c) => HSLColor(0.25 + 0.60 * spread(c), 0.80, [0.35, 0.50, 0.28][c % 3]),
        // Hues -0.05..0.13: crimson, red, orange.
        Recovered::Reverse(c) => HSLColor((0.95 + 0.18 * spread(c)).fract(), 0.85, 0.50),
    }
}

/// Check that the entries lie inside the shape and their groups inside the counts.
fn check(p: &SparsityPicture) -> Result<(), PlotError> {
    for &(i, j, g) in &p.entries {
        let bad = match g {
            Recovered::Forward(c) => c >= p.n_fwd,
            Recovered::Reverse(c) => c >= p.n_rev,
        };
        if i >= p.nrows || j >= p.ncols || bad {
            return Err(PlotError::Draw {
                figure: p.title.clone(),
                message: format!(
                    "nonzero ({i}, {j}) in group {g:?} lies outside the {}x{} pattern with {} forward and {} reverse colors",
                    p.nrows, p.ncols, p.n_fwd, p.n_rev
                ),
            });
        }
    }
    Ok(())
}

fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    p: &SparsityPicture,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (matrix, legend) = root.split_horizontally(SIZE.0 - 300);
    let (nr, nc) = (p.nrows.max(1) as f64, p.ncols.max(1) as f64);
    let mut chart = ChartBuilder::on(&matrix)
        .caption(&p.title, (FAMILY, 22))
        .margin(14)
        .x_label_area_size(46)
        .y_label_area_size(64)
        .build_cartesian_2d(0.0..nc, nr..0.0)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("design variable (column)")
        .y_desc("response (row): objective, then constraints")
        .axis_desc_style((FAMILY, 16))
        .label_style((FAMILY, 13))
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0}"))
        .draw()?;
    // Each nonzero fills its cell, and at least two pixels each way so that a single one
    // stays visible when the matrix has about as many rows or columns as pixels.
    let area = chart.plotting_area();
    let (px, py) = area.get_pixel_range();
    let (w, h) = ((px.end - px.start) as f64, (py.end - py.start) as f64);
    let cw = (w / nc).max(2.0);
    let ch = (h / nr).max(2.0);
    // The (usually fewer) reverse nonzeros are drawn last, on top.
    let mut sorted = p.entries.clone();
    sorted.sort_by_key(|&(i, j, g)| (matches!(g, Recovered::Reverse(_)), i, j));
    for (i, j, g) in sorted {
        let x0 = px.start + (j as f64 * w / nc).floor() as i32;
        let y0 = py.start + (i as f64 * h / nr).floor() as i32;
        let x1 = x0 + cw.ceil() as i32 - 1;
        let y1 = y0 + ch.ceil() as i32 - 1;
        root.draw(&Rectangle::new(
            [(x0, y0), (x1.max(x0), y1.max(y0))],
            group_color(g).filled(),
        ))?;
    }
    draw_legend(&legend, p)
}

fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    p: &SparsityPicture,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let text = |s: String, y: i32, size: u32| {
        area.draw(&Text::new(
            s,
            (10, y),
            (FAMILY, size).into_font().color(&BLACK),
        ))
    };
    let nnz = p.entries.len();
    let n_fwd_nz = p
        .entries
        .iter()
        .filter(|e| matches!(e.2, Recovered::Forward(_)))
        .count();
    let mut y = 60;
    text(format!("{} x {}, {nnz} nonzeros", p.nrows, p.ncols), y, 16)?;
    y += 24;
    text(format!("{} solves per Jacobian", p.n_fwd + p.n_rev), y, 16)?;
    y += 36;
    for (label, n, nz, fwd) in [
        ("forward (by column)", p.n_fwd, n_fwd_nz, true),
        ("reverse (by row)", p.n_rev, nnz - n_fwd_nz, false),
    ] {
        text(format!("{n} {label}"), y, 16)?;
        y += 20;
        text(format!("  {nz} nonzeros"), y, 13)?;
        y += 20;
        let shown = n.min(LISTED);
        for c in 0..shown {
            let g = if fwd {
                Recovered::Forward(c)
            } else {
                Recovered::Reverse(c)
            };
            let (col, row) = ((c % 4) as i32, (c / 4) as i32);
            let (x0, y0) = (14 + 66 * col, y + 22 * row);
            area.draw(&Rectangle::new(
                [(x0, y0), (x0 + 14, y0 + 14)],
                group_color(g).filled(),
            ))?;
            area.draw(&Text::new(
                format!("{c}"),
                (x0 + 18, y0),
                (FAMILY, 13).into_font().color(&BLACK),
            ))?;
        }
        y += 22 * shown.div_ceil(4) as i32;
        if n > shown {
            text(format!("  ... and {} more", n - shown), y, 13)?;
            y += 20;
        }
        y += 24;
    }
    Ok(())
}

/// Write the picture to `path`: SVG when the name ends in `.svg`, else PNG.
pub fn write_sparsity(p: &SparsityPicture, path: &Path) -> Result<(), PlotError> {
    check(p)?;
    register_font();
    let err = |e: String| PlotError::Draw {
        figure: p.title.clone(),
        message: format!("{e} ({})", path.display()),
    };
    if path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        let mut text = String::new();
        {
            let root = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
            draw_on(&root, p).map_err(|e| err(e.to_string()))?;
        }
        std::fs::write(path, text).map_err(|source| PlotError::Io {
            path: path.to_path_buf(),
            source,
        })
    } else {
        let root = BitMapBackend::new(path, SIZE).into_drawing_area();
        draw_on(&root, p).map_err(|e| err(e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn forward_and_reverse_palettes_do_not_overlap() {
        for c in 0..400 {
            let HSLColor(hf, _, _) = group_color(Recovered::Forward(c));
            let HSLColor(hr, _, _) = group_color(Recovered::Reverse(c));
            assert!((0.25..=0.85).contains(&hf), "{hf}");
            assert!(!(0.2..0.9).contains(&hr), "{hr}");
        }
    }

    #[test]
    fn entries_outside_the_counts_are_an_error() {
        let p = SparsityPicture {
            title: "t".into(),
            nrows: 2,
            ncols: 2,
            n_fwd: 1,
            n_rev: 0,
            entries: vec![(0, 0, Recovered::Reverse(0))],
        };
        let path = std::env::temp_dir().join("dymos-plot-never-written.png");
        assert!(write_sparsity(&p, &path).is_err());
    }
}
