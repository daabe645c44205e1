//! The solver's iteration history as a plot: log10 of the objective and of the measures
//! (infeasibilities, barrier parameter) against the iteration number.

use crate::PlotError;
use plotters::prelude::*;

/// Series of an iteration-history plot: `(name, value per iteration)`; values are plotted
/// as log10, non-positive or non-finite ones left out.
pub type HistorySeries = (String, Vec<f64>);

/// The SVG text of the iteration history: one line with markers per series, log10 scale.
pub fn history_svg(title: &str, series: &[HistorySeries]) -> Result<String, PlotError> {
    crate::draw::register_font();
    let logs: Vec<(String, Vec<(f64, f64)>)> = series
        .iter()
        .map(|(n, v)| {
            let pts = v
                .iter()
                .enumerate()
                .filter(|(_, y)| y.is_finite() && **y > 0.0)
                .map(|(k, y)| (k as f64, y.log10()))
                .collect();
            (n.clone(), pts)
        })
        .collect();
    let n_iter = series.iter().map(|(_, v)| v.len()).max().unwrap_or(0);
    let (y0, y1) = crate::draw::range(logs.iter().flat_map(|(_, p)| p.iter().map(|q| q.1)));
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, crate::draw::SIZE).into_drawing_area();
        let err = |e: String| PlotError::Draw {
            figure: title.to_string(),
            message: e,
        };
        let draw = || -> Result<(), DrawingAreaErrorKind<std::io::Error>> {
            root.fill(&WHITE)?;
            let mut chart = ChartBuilder::on(&root)
                .caption(title, (crate::draw::FAMILY, 24))
                .margin(16)
                .x_label_area_size(50)
                .y_label_area_size(80)
                .build_cartesian_2d(-0.5..(n_iter.max(1) as f64 - 0.5), y0..y1)?;
            chart
                .configure_mesh()
                .x_desc("iteration")
                .y_desc("log10")
                .axis_desc_style((crate::draw::FAMILY, 18))
                .label_style((crate::draw::FAMILY, 14))
                .light_line_style(WHITE.mix(0.0))
                .draw()?;
            for (i, (name, pts)) in logs.iter().enumerate() {
                let color = crate::draw::COLORS[i % crate::draw::COLORS.len()];
                chart
                    .draw_series(LineSeries::new(pts.iter().copied(), color.stroke_width(2)))?
                    .label(name.as_str())
                    .legend(move |(x, y)| {
                        PathElement::new(vec![(x, y), (x + 20, y)], color.stroke_width(2))
                    });
                chart.draw_series(pts.iter().map(move |&p| Circle::new(p, 3, color.filled())))?;
            }
            chart
                .configure_series_labels()
                .label_font((crate::draw::FAMILY, 14))
                .background_style(WHITE.mix(0.85))
                .border_style(BLACK)
                .draw()?;
            root.present()?;
            Ok(())
        };
        draw().map_err(|e| err(e.to_string()))?;
    }
    Ok(text)
}
