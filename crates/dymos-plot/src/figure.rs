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
    /// Times of the simulation (empty when there is none).
    pub sim_time: Vec<f64>,
    /// The simulated variable at `sim_time`.
    pub sim_values: Vec<f64>,
}

/// A horizontal limit drawn as a dashed line over a phase's time range.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitLine {
    /// The phase it holds in.
    pub phase: String,
    /// What it is (`lower bound`, `upper path constraint`).
    pub label: String,
    /// Its value.
    pub value: f64,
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
    /// Bounds and path-constraint limits.
    pub limits: Vec<LimitLine>,
}

/// Limits per timeseries column: `(column, [(label, value)])`, for example
/// `("phase0.theta", [("upper bound", 100.5)])`.
pub type ColumnLimits = [(String, Vec<(String, f64)>)];

/// Add the limits of `limits` to the figures of their variables (columns named
/// `<phase>.<variable>`; unknown columns and non-finite values are skipped).
pub fn add_limits(figs: &mut [Figure], limits: &ColumnLimits) {
    for (column, lines) in limits {
        let Some((phase, variable)) = column.split_once('.') else {
            continue;
        };
        let Some(f) = figs.iter_mut().find(|f| f.variable == variable) else {
            continue;
        };
        for (label, value) in lines.iter().filter(|l| l.1.is_finite()) {
            let line = LimitLine {
                phase: phase.to_string(),
                label: label.clone(),
                value: *value,
            };
            if !f.limits.contains(&line) {
                f.limits.push(line);
            }
        }
    }
}

/// Add a simulation (columns `<phase>.time` and `<phase>.<variable>`, like the timeseries)
/// to the traces of the same phase and variable; variables the figures do not have are
/// skipped.
pub fn add_simulation(figs: &mut [Figure], sim: &[(String, Vec<f64>)]) -> Result<(), PlotError> {
    for f in sim_figures(sim)? {
        let Some(target) = figs.iter_mut().find(|g| g.variable == f.variable) else {
            continue;
        };
        for t in f.traces {
            if let Some(tr) = target.traces.iter_mut().find(|tr| tr.phase == t.phase) {
                tr.sim_time = t.time;
                tr.sim_values = t.values;
            }
        }
    }
    Ok(())
}

/// The simulation's columns grouped like [`figures`].
fn sim_figures(sim: &[(String, Vec<f64>)]) -> Result<Vec<Figure>, PlotError> {
    figures(sim, &[])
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
            sim_time: Vec::new(),
            sim_values: Vec::new(),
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
                limits: Vec::new(),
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
    fn limits_and_simulation_join_their_variables() {
        let cols = vec![
            col("a.time", &[0.0, 1.0]),
            col("a.x", &[1.0, 2.0]),
            col("b.time", &[1.0, 2.0]),
            col("b.x", &[2.0, 3.0]),
        ];
        let mut f = figures(&cols, &[]).unwrap();
        let limits = vec![
            ("b.x".to_string(), vec![("upper bound".to_string(), 5.0)]),
            ("c.y".to_string(), vec![("lower bound".to_string(), 0.0)]),
            (
                "a.x".to_string(),
                vec![("lower bound".to_string(), f64::NEG_INFINITY)],
            ),
        ];
        add_limits(&mut f, &limits);
        assert_eq!(f[0].limits.len(), 1);
        assert_eq!(f[0].limits[0].phase, "b");
        assert_eq!(f[0].limits[0].value, 5.0);
        let sim = vec![
            col("a.time", &[0.0, 0.5, 1.0]),
            col("a.x", &[1.0, 1.4, 2.0]),
        ];
        add_simulation(&mut f, &sim).unwrap();
        assert_eq!(f[0].traces[0].sim_time, vec![0.0, 0.5, 1.0]);
        assert_eq!(f[0].traces[0].sim_values, vec![1.0, 1.4, 2.0]);
        assert!(f[0].traces[1].sim_time.is_empty());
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
