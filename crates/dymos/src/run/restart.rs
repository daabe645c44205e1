//! Restarting a solve from a recorded solution: the recorded timeseries, interpolated by
//! time onto the current grid, become the initial guess.

use crate::error::DymosError;
use crate::problem::OptimalControlProblem;
use dymos_nlp::{NlpSettings, OptionValue};

/// A recorded solution to start from: timeseries columns `(name, values)` named as
/// [`OptimalControlProblem::timeseries_table`] names them (`<phase>.time`,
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
    oc: &mut OptimalControlProblem,
    guess: &RestartGuess,
) -> Result<usize, DymosError> {
    let column = |name: &str| {
        guess
            .columns
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    };
    let fail = |phase: &str, what: String| DymosError::Phase {
        phase: phase.to_string(),
        variable: "restart".into(),
        reason: format!(
            "{what} (restart from a recording of the same problem, e.g. one written by `dymos run --record`)"
        ),
    };
    let mut set = 0;
    for phase in oc.phase_names() {
        let time = column(&crate::paths::timeseries_time(&phase))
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
        oc.set_time(&phase, time[first], time[last] - time[first])?;
        let vars = oc.guess_variables(&phase)?;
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
            oc.set_guess(&phase, &var, &times, &values)?;
            set += 1;
        }
    }
    Ok(set)
}

/// The interior-point options of a warm start, added to `settings` unless the caller chose
/// them: a monotone barrier from `mu_init = 1e-6`, and the starting point pushed at most
/// `1e-8` inside its bounds (`bound_push`, `bound_frac`), so that the solver does not move
/// away from a good guess first. Measured on the brachistochrone Radau 20x3 restarted from
/// its 10x3 solution: 3 iterations (13 from its own guess); with the default adaptive
/// barrier the restart took 16. Only for the pounce backend (`backend` is the resolved
/// backend's name), whose option names these are.
pub fn warm_start_settings(backend: &str, settings: &NlpSettings) -> NlpSettings {
    let mut o = settings.clone();
    if backend != "pounce" {
        return o;
    }
    use OptionValue::{Num, Str};
    for (k, v) in [
        ("mu_strategy", Str("monotone".into())),
        ("mu_init", Num(1e-6)),
        ("bound_push", Num(1e-8)),
        ("bound_frac", Num(1e-8)),
    ] {
        if !o.options.iter().any(|(n, _)| n == k) {
            o.options.push((k.into(), v));
        }
    }
    o
}
