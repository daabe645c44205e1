//! Drawing a [`Figure`] with plotters, to a PNG file or an SVG string.

use crate::{Figure, PlotError};
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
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

/// The y range of a figure: its nodes and simulation, and the limits that lie near them
/// (within half the data's height); limits further out are left off the plot.
fn y_range(f: &Figure) -> ((f64, f64), Vec<bool>) {
    let data = f
        .traces
        .iter()
        .flat_map(|t| t.values.iter().chain(&t.sim_values).copied());
    let (lo, hi) = range(data.clone());
    let w = (hi - lo).max(1e-12);
    let shown: Vec<bool> = f
        .limits
        .iter()
        .map(|l| l.value >= lo - 0.5 * w && l.value <= hi + 0.5 * w)
        .collect();
    let with = data.chain(
        f.limits
            .iter()
            .zip(&shown)
            .filter(|p| *p.1)
            .map(|p| p.0.value),
    );
    (range(with), shown)
}

/// The corner of the plot with the fewest points near it, for the legend.
fn legend_corner(f: &Figure, x: (f64, f64), y: (f64, f64)) -> SeriesLabelPosition {
    let mut count = [0usize; 4];
    for t in &f.traces {
        let pts = t
            .time
            .iter()
            .zip(&t.values)
            .chain(t.sim_time.iter().zip(&t.sim_values));
        for (tt, v) in pts {
            let u = (tt - x.0) / (x.1 - x.0);
            let w = (v - y.0) / (y.1 - y.0);
            let right = u > 0.55;
            let left = u < 0.45;
            let top = w > 0.55;
            let bottom = w < 0.45;
            count[0] += usize::from(left && top);
            count[1] += usize::from(right && top);
            count[2] += usize::from(left && bottom);
            count[3] += usize::from(right && bottom);
        }
    }
    let order = [
        SeriesLabelPosition::UpperRight,
        SeriesLabelPosition::UpperLeft,
        SeriesLabelPosition::LowerRight,
        SeriesLabelPosition::LowerLeft,
    ];
    let idx = [1usize, 0, 3, 2];
    let best = (0..4).min_by_key(|&k| count[idx[k]]).unwrap_or(0);
    order[best].clone()
}

/// `v` short: 4 significant digits.
fn short(v: f64) -> String {
    let a = v.abs();
    if a != 0.0 && !(1e-3..1e5).contains(&a) {
        format!("{v:.3e}")
    } else {
        let s = format!("{v:.4}");
        let s = s.trim_end_matches('0').trim_end_matches('.');
        if s.is_empty() || s == "-" {
            "0".into()
        } else {
            s.into()
        }
    }
}

/// Draw `f` on `root`.
fn draw_on<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    f: &Figure,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&WHITE)?;
    let (t0, t1) = range(
        f.traces
            .iter()
            .flat_map(|t| t.time.iter().chain(&t.sim_time).copied()),
    );
    let ((v0, v1), shown) = y_range(f);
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
        .bold_line_style(BLACK.mix(0.08))
        .draw()?;
    let color_of = |phase: &str| {
        let i = f.traces.iter().position(|t| t.phase == phase).unwrap_or(0);
        COLORS[i % COLORS.len()]
    };
    let multi = f.traces.len() > 1;
    for (l, show) in f.limits.iter().zip(&shown) {
        let color = color_of(&l.phase);
        let name = if multi {
            format!("{} {} = {}", l.phase, l.label, short(l.value))
        } else {
            format!("{} = {}", l.label, short(l.value))
        };
        if !show {
            chart
                .draw_series(std::iter::empty::<Circle<(f64, f64), u32>>())?
                .label(format!("{name} (off scale)"))
                .legend(|(x, y)| Circle::new((x, y), 0, WHITE));
            continue;
        }
        let (a, b) = f
            .traces
            .iter()
            .find(|t| t.phase == l.phase)
            .map(|t| range_exact(t.time.iter().copied()))
            .unwrap_or((t0, t1));
        // Path constraints in long dashes, bounds in short, lighter ones.
        let (dash, gap, style) = if l.label.contains("path") {
            (12, 6, color.stroke_width(2))
        } else {
            (4, 4, color.mix(0.6).stroke_width(2))
        };
        chart
            .draw_series(DashedLineSeries::new(
                vec![(a, l.value), (b, l.value)],
                dash,
                gap,
                style,
            ))?
            .label(name)
            .legend(move |(x, y)| {
                DashedPathElement::new(vec![(x, y), (x + 24, y)], dash / 2, gap / 2, style)
            });
    }
    for (i, trace) in f.traces.iter().enumerate() {
        let color = COLORS[i % COLORS.len()];
        if !trace.sim_time.is_empty() {
            let pts: Vec<(f64, f64)> = trace
                .sim_time
                .iter()
                .zip(&trace.sim_values)
                .filter(|(t, v)| t.is_finite() && v.is_finite())
                .map(|(&t, &v)| (t, v))
                .collect();
            chart
                .draw_series(LineSeries::new(pts, color.stroke_width(2)))?
                .label(format!("{} (simulation)", trace.phase))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                });
        }
        let points = trace
            .time
            .iter()
            .zip(&trace.values)
            .filter(|(t, v)| t.is_finite() && v.is_finite())
            .map(move |(&t, &v)| Circle::new((t, v), 4, color.filled()));
        chart
            .draw_series(points)?
            .label(format!("{} (solution nodes)", trace.phase))
            .legend(move |(x, y)| Circle::new((x, y), 4, color.filled()));
    }
    chart
        .configure_series_labels()
        .position(legend_corner(f, (t0, t1), (v0, v1)))
        .label_font((FAMILY, 14))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}

/// The unpadded range of the finite values (`(0, 1)` when there are none).
fn range_exact(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (lo, hi) = values
        .filter(|v| v.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
            (a.min(v), b.max(v))
        });
    if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) }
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

    #[test]
    fn far_limits_are_left_off_the_range() {
        let f = Figure {
            variable: "theta".into(),
            units: None,
            time_units: None,
            traces: vec![crate::Trace {
                phase: "p".into(),
                time: vec![0.0, 1.0],
                values: vec![0.0, 10.0],
                sim_time: vec![],
                sim_values: vec![],
            }],
            limits: ["lower", "upper"]
                .iter()
                .zip([-2.0, 180.0])
                .map(|(l, v)| crate::LimitLine {
                    phase: "p".into(),
                    label: format!("{l} bound"),
                    value: v,
                })
                .collect(),
        };
        let ((lo, hi), shown) = y_range(&f);
        assert_eq!(shown, vec![true, false]);
        assert!(lo < -2.0 && hi < 20.0, "({lo}, {hi})");
        assert_eq!(short(100.5), "100.5");
        assert_eq!(short(0.0), "0");
        assert_eq!(short(2.5e-7), "2.500e-7");
    }
}
