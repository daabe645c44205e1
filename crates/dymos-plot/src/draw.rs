//! Drawing a [`Figure`] with plotters, to a PNG file or an SVG string.

use crate::{Figure, PlotError};
use plotters::coord::Shift;
use plotters::prelude::*;
use std::path::Path;
use std::sync::Once;

/// The vendored font: DejaVu Sans (Bitstream Vera licence, `assets/LICENSE-DejaVu.txt`).
static FONT: &[u8] = include_bytes!("../assets/DejaVuSans.ttf");

/// The font family every text of the figures uses.
pub(crate) const FAMILY: &str = "sans-serif";

/// Pixel size of a figure.
pub(crate) const SIZE: (u32, u32) = (900, 560);

/// One color per phase (the first five of matplotlib's "tab10").
pub(crate) const COLORS: [RGBColor; 5] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
];

/// Register the vendored font with plotters (once per process).
pub(crate) fn register_font() {
    static ONCE: Once = Once::new();
    ONCE.call_once(|| {
        // The font is a valid TrueType file compiled in; should registration still fail,
        // drawing text reports the error.
        let _ = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT);
    });
}

/// An axis label: `name [units]`, or `name`.
fn label(name: &str, units: Option<&str>) -> String {
    match units {
        Some(u) if !u.is_empty() => format!("{name} [{u}]"),
        _ => name.to_string(),
    }
}

/// The range of the finite values, widened by 5% (and to a unit width when flat).
pub(crate) fn range(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if !lo.is_finite() {
        return (0.0, 1.0);
    }
    let width = hi - lo;
    if width <= 1e-12 * lo.abs().max(1.0) {
        let pad = 0.5 * lo.abs().max(1.0);
        return (lo - pad, hi + pad);
    }
    (lo - 0.05 * width, hi + 0.05 * width)
}

/// Draw `f` on `root`.
fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &Figure,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (t0, t1) = range(f.traces.iter().flat_map(|t| t.time.iter().copied()));
    let (v0, v1) = range(f.traces.iter().flat_map(|t| t.values.iter().copied()));
    let mut chart = ChartBuilder::on(root)
        .caption(&f.variable, (FAMILY, 24))
        .margin(16)
        .x_label_area_size(50)
        .y_label_area_size(80)
        .build_cartesian_2d(t0..t1, v0..v1)?;
    chart
        .configure_mesh()
        .x_desc(label("time", f.time_units.as_deref()))
        .y_desc(label(&f.variable, f.units.as_deref()))
        .axis_desc_style((FAMILY, 18))
        .label_style((FAMILY, 14))
        .light_line_style(WHITE.mix(0.0))
        .draw()?;
    for (i, trace) in f.traces.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        let points = trace
            .time
            .iter()
            .zip(&trace.values)
            .filter(|(t, v)| t.is_finite() && v.is_finite())
            .map(move |(&t, &v)| Circle::new((t, v), 4, color.filled()));
        chart
            .draw_series(points)?
            .label(format!("{} (nodes)", trace.phase))
            .legend(move |(x, y)| Circle::new((x, y), 4, color.filled()));
    }
    chart
        .configure_series_labels()
        .label_font((FAMILY, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

/// Write `f` as a PNG file.
pub fn png(f: &Figure, path: &Path) -> Result<(), PlotError> {
    register_font();
    let root = BitMapBackend::new(path, SIZE).into_drawing_area();
    draw_on(&root, f).map_err(|e| PlotError::Draw {
        figure: f.variable.clone(),
        message: format!("{e} ({})", path.display()),
    })
}

/// `f` as SVG text.
pub fn svg_string(f: &Figure) -> Result<String, PlotError> {
    register_font();
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, SIZE).into_drawing_area();
        draw_on(&root, f).map_err(|e| PlotError::Draw {
            figure: f.variable.clone(),
            message: e.to_string(),
        })?;
    }
    Ok(text)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_padded_and_never_empty() {
        assert_eq!(range([0.0, 10.0].into_iter()), (-0.5, 10.5));
        assert_eq!(range([2.0, 2.0].into_iter()), (1.0, 3.0));
        assert_eq!(range([f64::NAN].into_iter()), (0.0, 1.0));
    }
}
