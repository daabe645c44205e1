//! Plots of a batch of solves: a value of every case against a swept input (one panel per
//! input; converged cases as dots, the others as crosses), and a histogram of a result
//! over the cases of a Monte Carlo.

use crate::PlotError;
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;

/// One case of a sweep plot: the swept input, the plotted value, whether it converged.
pub type SweepPoint = (f64, f64, bool);

/// A plot of a batch: what [`sweep_svg`], [`histogram_svg`] and [`write_batch_plot`] draw.
#[derive(Debug, Clone, Copy)]
pub enum BatchPlot<'a> {
    /// `y_desc` against each swept input: one `(input name, points)` panel per input,
    /// side by side in one row. Non-finite points are left out.
    Sweep {
        /// The plotted value's axis label.
        y_desc: &'a str,
        /// The panels.
        panels: &'a [(String, Vec<SweepPoint>)],
    },
    /// The histogram of `values` (the finite ones) in `bins` equal bins.
    Histogram {
        /// The value's axis label.
        x_desc: &'a str,
        /// The values, one per case.
        values: &'a [f64],
        /// How many bins.
        bins: usize,
    },
}

impl BatchPlot<'_> {
    /// The pixel size: one default-size figure, wider for several sweep panels.
    fn size(&self) -> (u32, u32) {
        match self {
            BatchPlot::Sweep { panels, .. } => {
                let n = panels.len().max(1) as u32;
                (crate::draw::SIZE.0.max(480 * n), crate::draw::SIZE.1)
            }
            BatchPlot::Histogram { .. } => crate::draw::SIZE,
        }
    }
}

/// The SVG text of `y_desc` against each swept input (see [`BatchPlot::Sweep`]).
pub fn sweep_svg(
    title: &str,
    y_desc: &str,
    panels: &[(String, Vec<SweepPoint>)],
) -> Result<String, PlotError> {
    batch_svg(title, &BatchPlot::Sweep { y_desc, panels })
}

/// The SVG text of the histogram of `values` in `bins` bins, `x_desc` on the axis.
pub fn histogram_svg(
    title: &str,
    x_desc: &str,
    values: &[f64],
    bins: usize,
) -> Result<String, PlotError> {
    batch_svg(
        title,
        &BatchPlot::Histogram {
            x_desc,
            values,
            bins,
        },
    )
}

/// The SVG text of `plot`.
pub fn batch_svg(title: &str, plot: &BatchPlot) -> Result<String, PlotError> {
    crate::draw::register_font();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, plot.size()).into_drawing_area();
        draw(&root, title, plot).map_err(|e| PlotError::Draw {
            figure: title.to_string(),
            message: e.to_string(),
        })?;
    }
    Ok(text)
}

/// Write `plot` to `path`: SVG for a name ending in `.svg`, PNG for `.png` (any other
/// name is refused, naming the two).
pub fn write_batch_plot(path: &Path, title: &str, plot: &BatchPlot) -> Result<(), PlotError> {
    let fail = |message: String| PlotError::Draw {
        figure: title.to_string(),
        message: format!("{message} ({})", path.display()),
    };
    match path.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => {
            let svg = batch_svg(title, plot)?;
            std::fs::write(path, svg).map_err(|e| fail(e.to_string()))
        }
        Some(e) if e.eq_ignore_ascii_case("png") => {
            crate::draw::register_font();
            let root = BitMapBackend::new(path, plot.size()).into_drawing_area();
            draw(&root, title, plot).map_err(|e| fail(e.to_string()))
        }
        _ => Err(fail(
            "a batch plot is written as SVG or PNG: give a file name ending in .svg or .png".into(),
        )),
    }
}

/// Draw `plot` on `root`, any backend.
fn draw<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    plot: &BatchPlot,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    match *plot {
        BatchPlot::Sweep { y_desc, panels } => {
            let titled = root.titled(title, (crate::draw::FAMILY, 24))?;
            let areas = titled.split_evenly((1, panels.len().max(1)));
            for ((name, pts), area) in panels.iter().zip(areas) {
                draw_panel(&area, name, y_desc, pts)?;
            }
        }
        BatchPlot::Histogram {
            x_desc,
            values,
            bins,
        } => draw_histogram(root, title, x_desc, &histogram(values, bins))?,
    }
    root.present()
}

/// One sweep panel: converged cases as dots, the others as crosses.
fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    name: &str,
    y_desc: &str,
    pts: &[SweepPoint],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let finite: Vec<SweepPoint> = pts
        .iter()
        .copied()
        .filter(|(x, y, _)| x.is_finite() && y.is_finite())
        .collect();
    let (x0, x1) = crate::draw::range(finite.iter().map(|p| p.0));
    let (y0, y1) = crate::draw::range(finite.iter().map(|p| p.1));
    let mut chart = ChartBuilder::on(area)
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(x0..x1, y0..y1)?;
    chart
        .configure_mesh()
        .x_desc(name)
        .y_desc(y_desc)
        .axis_desc_style((crate::draw::FAMILY, 18))
        .label_style((crate::draw::FAMILY, 14))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    let (ok, bad) = (crate::draw::COLORS[0], crate::draw::COLORS[3]);
    chart.draw_series(
        finite
            .iter()
            .filter(|p| p.2)
            .map(|p| Circle::new((p.0, p.1), 3, ok.filled())),
    )?;
    chart.draw_series(
        finite
            .iter()
            .filter(|p| !p.2)
            .map(|p| Cross::new((p.0, p.1), 5, bad.stroke_width(2))),
    )?;
    Ok(())
}

/// The bars of histogram `h` (from [`histogram`]).
fn draw_histogram<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    title: &str,
    x_desc: &str,
    h: &[(f64, f64, usize)],
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let x0 = h.first().map_or(0.0, |b| b.0);
    let x1 = h.last().map_or(1.0, |b| b.1);
    let top = h.iter().map(|b| b.2).max().unwrap_or(1).max(1) as f64 * 1.08;
    let mut chart = ChartBuilder::on(root)
        .caption(title, (crate::draw::FAMILY, 24))
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(70)
        .build_cartesian_2d(x0..x1, 0.0..top)?;
    chart
        .configure_mesh()
        .x_desc(x_desc)
        .y_desc("cases")
        .axis_desc_style((crate::draw::FAMILY, 18))
        .label_style((crate::draw::FAMILY, 14))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    let fill = crate::draw::COLORS[0];
    chart.draw_series(
        h.iter()
            .map(|&(a, b, c)| Rectangle::new([(a, 0.0), (b, c as f64)], fill.mix(0.7).filled())),
    )?;
    chart.draw_series(
        h.iter()
            .map(|&(a, b, c)| Rectangle::new([(a, 0.0), (b, c as f64)], BLACK.stroke_width(1))),
    )?;
    Ok(())
}

/// The counts of `values` (the finite ones) in `bins` equal bins spanning their range:
/// `(low edge, high edge, count)` per bin; the last bin includes its high edge.
pub fn histogram(values: &[f64], bins: usize) -> Vec<(f64, f64, usize)> {
    let v: Vec<f64> = values.iter().copied().filter(|x| x.is_finite()).collect();
    let bins = bins.max(1);
    let Some(lo) = v.iter().copied().reduce(f64::min) else {
        return Vec::new();
    };
    let hi = v.iter().copied().fold(lo, f64::max);
    let width = if hi > lo {
        (hi - lo) / bins as f64
    } else {
        1.0
    };
    let mut counts = vec![0usize; bins];
    for x in &v {
        let k = (((x - lo) / width) as usize).min(bins - 1);
        counts[k] += 1;
    }
    (0..bins)
        .map(|k| {
            let a = lo + width * k as f64;
            (a, a + width, counts[k])
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_histogram_counts_every_value_once() {
        // Edges 0, 1, 2, 3 (range 0..3 in 3 bins); 3.0 falls in the last bin.
        let h = histogram(&[0.0, 0.5, 1.0, 2.9, 3.0, f64::NAN], 3);
        let counts: Vec<usize> = h.iter().map(|b| b.2).collect();
        assert_eq!(counts, [2, 1, 2]);
        assert_eq!((h[0].0, h[2].1), (0.0, 3.0));
        assert!(histogram(&[], 4).is_empty());
    }

    #[test]
    fn the_plots_are_svg_with_their_labels() {
        let s = sweep_svg(
            "t_f",
            "objective",
            &[("x_f".into(), vec![(5.0, 1.0, true), (6.0, 2.0, false)])],
        )
        .unwrap();
        assert!(s.starts_with("<svg") && s.contains("x_f") && s.contains("objective"));
        let h = histogram_svg("t_f", "t_f [s]", &[1.0, 2.0, 2.5], 4).unwrap();
        assert!(h.starts_with("<svg") && h.contains("cases"));
        // Four bars: one filled and one outlined rectangle each (plus the background).
        assert!(h.matches("<rect").count() >= 9, "{h}");
    }

    #[test]
    fn a_png_is_written_and_another_format_refused() {
        let dir = std::env::temp_dir().join(format!("dymos-plot-batch-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let png = dir.join("h.png");
        let plot = BatchPlot::Histogram {
            x_desc: "t_f",
            values: &[1.0, 2.0, 2.5],
            bins: 3,
        };
        write_batch_plot(&png, "t_f", &plot).unwrap();
        let bytes = std::fs::read(&png).unwrap();
        assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
        let e = write_batch_plot(&dir.join("h.pdf"), "t_f", &plot).unwrap_err();
        assert!(e.to_string().contains(".svg or .png"), "{e}");
        let _ = std::fs::remove_dir_all(&dir);
    }
}
