//! Restarting a solve from a recorded solution: the recorded timeseries, interpolated by
//! time onto the current grid, become the initial guess.

use crate::run::{ProblemError, RunOptions};

/// A recorded solution to start from: timeseries columns `(name, values)` named as
/// [`dymos::OptimalControlProblem::timeseries_table`] names them (`<phase>.time`,
/// `<phase>.<state>`, `<phase>.<control>`, vector entries `name[k]`). Columns the current
/// problem does not use are ignored.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RestartGuess {
    /// The recorded columns.
    pub columns: Vec<(String, Vec<f64>)>,
}

/// Set every phase's time, states and controls of `oc` from `guess`, each interpolated
/// linearly in time onto the current grid's nodes. Segment boundaries that the recording
/// holds twice (the same time in two segments) keep their first value. Parameters are not
/// part of a timeseries and keep their current values. Returns how many variables were set.
pub fn apply_restart(
    oc: &mut dymos::OptimalControlProblem,
    guess: &RestartGuess,
) -> Result<usize, ProblemError> {
    let column = |name: &str| {
        guess
            .columns
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    };
    let fail = |phase: &str, what: String| {
        ProblemError::Dymos(format!(
            "restart: phase '{phase}': {what} (restart from a recording of the same problem, written with --record)"
        ))
    };
    let mut set = 0;
    for phase in oc.phase_names() {
        let time = column(&format!("{phase}.time"))
            .ok_or_else(|| fail(&phase, "the recording has no time column for it".into()))?;
        // The nodes at strictly increasing times (drops a duplicated segment boundary).
        let mut keep: Vec<usize> = Vec::with_capacity(time.len());
        for (k, &t) in time.iter().enumerate() {
            if !t.is_finite() {
                return Err(fail(&phase, format!("recorded time {k} is not finite")));
            }
            if keep.last().is_none_or(|&j| t > time[j]) {
                keep.push(k);
            }
        }
        let (Some(&first), Some(&last)) = (keep.first(), keep.last()) else {
            return Err(fail(&phase, "the recorded time column is empty".into()));
        };
        if keep.len() < 2 {
            return Err(fail(
                &phase,
                "the recorded time column has fewer than two distinct times".into(),
            ));
        }
        let times: Vec<f64> = keep.iter().map(|&k| time[k]).collect();
        oc.set_time(&phase, time[first], time[last] - time[first])
            .map_err(|e| ProblemError::Dymos(format!("restart: {e}")))?;
        let vars = oc
            .guess_variables(&phase)
            .map_err(|e| ProblemError::Dymos(format!("restart: {e}")))?;
        for (var, size) in vars {
            let cols: Vec<&[f64]> = (0..size)
                .map(|e| {
                    let label = if size == 1 {
                        format!("{phase}.{var}")
                    } else {
                        format!("{phase}.{var}[{e}]")
                    };
                    column(&label).ok_or_else(|| {
                        fail(&phase, format!("the recording has no column '{label}'"))
                    })
                })
                .collect::<Result<_, _>>()?;
            if let Some(c) = cols.iter().find(|c| c.len() != time.len()) {
                return Err(fail(
                    &phase,
                    format!(
                        "'{var}' has {} recorded values but the time column {}",
                        c.len(),
                        time.len()
                    ),
                ));
            }
            let values: Vec<f64> = keep
                .iter()
                .flat_map(|&k| cols.iter().map(move |c| c[k]))
                .collect();
            oc.set_guess(&phase, &var, &times, &values)
                .map_err(|e| ProblemError::Dymos(format!("restart: {e}")))?;
            set += 1;
        }
    }
    Ok(set)
}

/// The interior-point options of a warm start, unless the caller chose them: a monotone
/// barrier from `mu_init = 1e-6`, and the starting point pushed at most `1e-8` inside its
/// bounds (`bound_push`, `bound_frac`), so that the solver does not move away from a
/// good guess first. Measured on the brachistochrone Radau 20x3 restarted from its 10x3
/// solution: 3 iterations (13 from its own guess); with the default adaptive barrier the
/// restart took 16. Only for the pounce backend, whose option names these are.
pub fn warm_start_settings(opts: &RunOptions) -> RunOptions {
    let mut o = opts.clone();
    let backend = dymos_nlp::solver_by_name(&opts.solver).map(|s| s.name().to_string());
    if backend.as_deref() != Ok("pounce") {
        return o;
    }
    use dymos_nlp::OptionValue::{Num, Str};
    for (k, v) in [
        ("mu_strategy", Str("monotone".into())),
        ("mu_init", Num(1e-6)),
        ("bound_push", Num(1e-8)),
        ("bound_frac", Num(1e-8)),
    ] {
        if !o.settings.options.iter().any(|(n, _)| n == k) {
            o.settings.options.push((k.into(), v));
        }
    }
    o
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::brachistochrone::{grid_from, problem};

    fn oc(segments: usize) -> dymos::OptimalControlProblem {
        let mut o = RunOptions::default();
        o.extra.insert("segments".into(), segments.to_string());
        problem(grid_from(&o).unwrap(), o.deriv_mode).unwrap()
    }

    #[test]
    fn a_recorded_guess_lands_on_a_finer_grid_by_time() {
        // The 10-segment problem's own guess: straight lines over t in [0, 2].
        let mut coarse = oc(10);
        coarse.problem_mut().run_model().unwrap();
        let guess = RestartGuess {
            columns: coarse.timeseries_table().unwrap(),
        };
        let mut fine = oc(20);
        fine.set_time("phase0", 0.5, 7.0).unwrap();
        assert_eq!(apply_restart(&mut fine, &guess).unwrap(), 4);
        // The node times are computed by the model from the (restarted) time span.
        fine.problem_mut().run_model().unwrap();
        let t = fine.timeseries("phase0", "time").unwrap();
        let x = fine.timeseries("phase0", "x").unwrap();
        let th = fine.timeseries("phase0", "theta").unwrap();
        assert!(t.len() > guess.columns[0].1.len());
        assert!(t[0].abs() < 1e-12 && (t[t.len() - 1] - 2.0).abs() < 1e-12);
        for k in 0..t.len() {
            assert!((x[k] - 5.0 * t[k]).abs() < 1e-9, "x at t = {}", t[k]);
            let want = 5.0 + (100.5 - 5.0) * t[k] / 2.0;
            assert!((th[k] - want).abs() < 1e-9, "theta at t = {}", t[k]);
        }
    }

    #[test]
    fn a_missing_column_is_an_error_naming_it() {
        let mut solved = oc(10);
        solved.problem_mut().run_model().unwrap();
        let mut cols = solved.timeseries_table().unwrap();
        cols.retain(|(n, _)| n != "phase0.v");
        let e = apply_restart(&mut oc(10), &RestartGuess { columns: cols }).unwrap_err();
        let msg = e.to_string();
        assert!(
            msg.contains("phase0") && msg.contains("'phase0.v'"),
            "{msg}"
        );
        let e = apply_restart(&mut oc(10), &RestartGuess::default()).unwrap_err();
        assert!(e.to_string().contains("no time column"), "{e}");
    }
}
