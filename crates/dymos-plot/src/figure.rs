//! What to draw: timeseries columns grouped into one figure per variable.

use crate::PlotError;

/// One phase's values of a variable.
#[derive(Debug, Clone, PartialEq)]
pub struct Trace {
    /// The phase.
    pub phase: String,
    /// Time at the nodes.
    pub time: Vec<f64>,
    /// The variable at the nodes.
    pub values: Vec<f64>,
}

/// A figure: one variable against time, one trace per phase that has it.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// The variable (`x`, `theta_rate`, `pos[0]`).
    pub variable: String,
    /// The variable's units, when known.
    pub units: Option<String>,
    /// The time units, when known.
    pub time_units: Option<String>,
    /// One trace per phase.
    pub traces: Vec<Trace>,
}

/// Group timeseries columns `<phase>.<variable>` (with `units[k]` of `columns[k]`) into one
/// figure per variable, in the order the variables first appear. Columns without a `.`
/// are not timeseries variables and are skipped.
pub fn figures(
    columns: &[(String, Vec<f64>)],
    units: &[Option<String>],
) -> Result<Vec<Figure>, PlotError> {
    if units.len() != columns.len() && !units.is_empty() {
        return Err(PlotError::Units {
            units: units.len(),
            columns: columns.len(),
        });
    }
    let unit = |k: usize| units.get(k).cloned().flatten();
    let time_of = |phase: &str| {
        columns
            .iter()
            .position(|(n, _)| *n == format!("{phase}.time"))
    };
    let mut figs: Vec<Figure> = Vec::new();
    for (k, (name, values)) in columns.iter().enumerate() {
        let Some((phase, variable)) = name.split_once('.') else {
            continue;
        };
        if variable == "time" {
            continue;
        }
        let t = time_of(phase).ok_or_else(|| PlotError::NoTime {
            phase: phase.to_string(),
        })?;
        let time = &columns[t].1;
        if time.len() != values.len() {
            return Err(PlotError::Length {
                column: name.clone(),
                phase: phase.to_string(),
                len: values.len(),
                time_len: time.len(),
            });
        }
        let trace = Trace {
            phase: phase.to_string(),
            time: time.clone(),
            values: values.clone(),
        };
        match figs.iter_mut().find(|f| f.variable == variable) {
            Some(f) => {
                f.units = f.units.take().or_else(|| unit(k));
                f.traces.push(trace);
            }
            None => figs.push(Figure {
                variable: variable.to_string(),
                units: unit(k),
                time_units: unit(t),
                traces: vec![trace],
            }),
        }
    }
    Ok(figs)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn col(n: &str, v: &[f64]) -> (String, Vec<f64>) {
        (n.to_string(), v.to_vec())
    }

    #[test]
    fn phases_share_a_figure_per_variable() {
        let cols = vec![
            col("a.time", &[0.0, 1.0]),
            col("a.x", &[1.0, 2.0]),
            col("b.time", &[1.0, 2.0, 3.0]),
            col("b.x", &[2.0, 3.0, 4.0]),
            col("b.y", &[0.0, 0.0, 0.0]),
        ];
        let units = vec![Some("s".into()), Some("m".into()), None, None, None];
        let f = figures(&cols, &units).unwrap();
        assert_eq!(f.len(), 2);
        assert_eq!(f[0].variable, "x");
        assert_eq!(f[0].traces.len(), 2);
        assert_eq!(f[0].units.as_deref(), Some("m"));
        assert_eq!(f[0].time_units.as_deref(), Some("s"));
        assert_eq!(f[1].variable, "y");
        assert_eq!(f[1].traces[0].time, vec![1.0, 2.0, 3.0]);
    }

    #[test]
    fn a_missing_time_or_a_length_mismatch_is_an_error() {
        let e = figures(&[col("p.x", &[1.0])], &[]).unwrap_err();
        assert!(e.to_string().contains("p.time"), "{e}");
        let e = figures(&[col("p.time", &[0.0, 1.0]), col("p.x", &[1.0])], &[]).unwrap_err();
        assert!(e.to_string().contains("p.x"), "{e}");
        let e = figures(&[col("p.time", &[0.0])], &[None, None]).unwrap_err();
        assert!(matches!(e, PlotError::Units { .. }), "{e}");
    }
}
