//! `dymos run --record FILE` (every iteration, the final case, the simulation) and
//! `--restart FILE` (the recorded solution as the initial guess).

use anyhow::{Context, Result, bail};
use dymos::run::{AttemptCallback, AttemptStart};
use dymos_model::Iterate;
use dymos_nlp::IterationStats;
use dymos_problems::{IterateCallback, IterationCallback, RestartGuess, RunSummary};
use dymos_recorder::{
    AttemptRecord, CaseReader, CaseRecorder, Column, FinalCase, IterationCase, RunInfo,
};
use std::path::Path;
use std::sync::{Arc, Mutex};

/// A recording in progress, shared by the iteration callback and the end of the run.
#[derive(Clone)]
pub struct Recording {
    inner: Arc<Mutex<Inner>>,
}

struct Inner {
    rec: CaseRecorder,
    run: RunInfo,
    /// Whether the NLP names were written (at the first iteration, when they are known).
    named: bool,
    /// The recording's number of the solve running now, and of the next one: every solve
    /// (a recovery retry, a refinement pass) counts its iterations from 0 again.
    attempt: usize,
    next_attempt: usize,
    /// The first write that failed during the solve (reported when the run ends).
    error: Option<String>,
}

impl Recording {
    /// Create the file (replacing an old recording; `crate::preflight` has refused any
    /// other file unless `--force`) with what the run is in its first commit.
    pub fn create(path: &Path, run: RunInfo) -> Result<Self> {
        let rec = CaseRecorder::create_for_run(path, &run).context("--record")?;
        Ok(Recording {
            inner: Arc::new(Mutex::new(Inner {
                rec,
                run,
                named: false,
                attempt: 0,
                next_attempt: 0,
                error: None,
            })),
        })
    }

    /// The callback that records every iteration, committed before the solver goes on,
    /// and only then calls `then` (the live log): a line on the screen is an iteration on
    /// disk, whenever the run is killed.
    pub fn callback(&self, then: Option<IterationCallback>) -> IterateCallback {
        let inner = self.inner.clone();
        IterateCallback::new(move |st: &IterationStats, at: &Iterate<'_>| {
            if let Ok(mut i) = inner.lock() {
                i.iteration(st, at);
            }
            then.as_ref().is_none_or(|cb| cb.call(st))
        })
    }

    /// The callback that marks where each solve of the run starts (the first attempt, each
    /// recovery retry, each refinement pass), so that their iterations stay apart.
    pub fn attempt_callback(&self) -> AttemptCallback {
        let inner = self.inner.clone();
        AttemptCallback::new(move |a: &AttemptStart| {
            if let Ok(mut i) = inner.lock() {
                i.attempt_starts(a);
            }
        })
    }

    /// Record the final case (with the timeseries and their units) and the simulation;
    /// fails with the first error met while recording the iterations, if any.
    pub fn finish(&self, s: &RunSummary) -> Result<()> {
        let mut i = self
            .inner
            .lock()
            .map_err(|_| anyhow::anyhow!("the recorder's lock was poisoned"))?;
        if let Some(e) = i.error.take() {
            bail!("recording an iteration: {e}");
        }
        let units = |name: &str| {
            s.timeseries
                .iter()
                .position(|(n, _)| n == name)
                .and_then(|k| s.timeseries_units.get(k).cloned().flatten())
        };
        let cols = |t: &[(String, Vec<f64>)]| -> Vec<Column> {
            t.iter()
                .map(|(name, values)| Column {
                    name: name.clone(),
                    units: units(name),
                    values: values.clone(),
                })
                .collect()
        };
        i.rec.record_final(&FinalCase {
            status: s.status.as_str().into(),
            success: s.status.is_success(),
            objective: s.objective,
            iterations: s.iterations,
            values: s.values.clone(),
            timeseries: cols(&s.timeseries),
        })?;
        if !s.sim_timeseries.is_empty() {
            i.rec.record_simulation(&cols(&s.sim_timeseries))?;
        }
        Ok(())
    }
}

impl Inner {
    fn attempt_starts(&mut self, a: &AttemptStart) {
        self.attempt = self.next_attempt;
        self.next_attempt += 1;
        if self.error.is_some() {
            return;
        }
        let rec = AttemptRecord {
            attempt: self.attempt,
            description: a.description.clone(),
            backend: a.backend.clone(),
        };
        if let Err(e) = self.rec.record_attempt(&rec) {
            self.error = Some(e.to_string());
        }
    }

    fn iteration(&mut self, st: &IterationStats, at: &Iterate<'_>) {
        if self.error.is_some() {
            return;
        }
        if !self.named {
            let label = |n: &[(String, usize)]| -> Vec<String> {
                n.iter().map(|(v, k)| format!("{v}[{k}]")).collect()
            };
            self.run.x_names = label(at.x_names);
            self.run.g_names = label(at.g_names);
            self.named = true;
            if let Err(e) = self.rec.record_run(&self.run) {
                self.error = Some(e.to_string());
                return;
            }
        }
        let case = IterationCase {
            attempt: self.attempt,
            iter: st.iter,
            objective: st.objective,
            inf_pr: st.inf_pr,
            inf_du: st.inf_du,
            mu: st.mu,
            alpha_pr: st.alpha_pr,
            elapsed_s: st.elapsed_s,
            x: Some(at.x.to_vec()),
            g: at.evaluated.then(|| at.g.to_vec()),
        };
        if let Err(e) = self.rec.record_iteration(&case) {
            self.error = Some(e.to_string());
        }
    }
}

/// The recorded final case of `path` as a restart guess.
pub fn restart_guess(path: &Path, problem: &str) -> Result<RestartGuess> {
    let r = CaseReader::open(path).context("--restart")?;
    // Another problem's columns would fit only by accident (the first missing one named).
    if let Some(info) = r.run_info()?
        && info.problem != problem
    {
        bail!(
            "--restart {}: a recording of problem '{}', not of '{problem}'; restart an optimal-control problem from a recording of the same problem (on any grid), e.g. one written by `dymos run {problem} --record FILE`",
            path.display(),
            info.problem
        );
    }
    let Some(fin) = r.final_case()? else {
        bail!(
            "--restart {}: the recording has no final case (the run did not finish); restart from a finished recording",
            path.display()
        );
    };
    if fin.timeseries.is_empty() {
        bail!(
            "--restart {}: the final case has no timeseries (not an optimal-control problem)",
            path.display()
        );
    }
    Ok(RestartGuess {
        columns: fin
            .timeseries
            .into_iter()
            .map(|c| (c.name, c.values))
            .collect(),
    })
}

/// What the run is, for the recording's `run` table.
pub fn run_info(args: &crate::cli::RunArgs) -> Result<RunInfo> {
    let solver = dymos_nlp::solver_by_name(&args.solver)
        .with_context(|| format!("--solver {}", args.solver))?
        .name()
        .to_string();
    let mut options: Vec<(String, String)> = vec![
        ("tol".into(), args.tol.to_string()),
        ("max_iter".into(), args.max_iter.to_string()),
        (
            "hessian".into(),
            format!("{:?}", args.hessian).to_lowercase(),
        ),
        ("simulate".into(), args.simulate.to_string()),
    ];
    options.extend(args.option.iter().map(|o| {
        let (k, v) = o.split_once('=').unwrap_or((o.as_str(), ""));
        (format!("option.{k}"), v.to_string())
    }));
    if let Some(p) = &args.restart {
        options.push(("restart".into(), p.display().to_string()));
    }
    options.extend(args.extra.iter().map(|(k, v)| (k.clone(), v.clone())));
    let started_unix_s = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map(|d| d.as_secs_f64())
        .unwrap_or(0.0);
    Ok(RunInfo {
        problem: args.problem.clone(),
        solver,
        deriv_mode: args.derivatives.mode().as_str().into(),
        options,
        dymos_version: env!("CARGO_PKG_VERSION").into(),
        started_unix_s,
        x_names: Vec::new(),
        g_names: Vec::new(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run() -> RunInfo {
        RunInfo {
            problem: "p".into(),
            solver: "s".into(),
            deriv_mode: "auto".into(),
            options: Vec::new(),
            dymos_version: "0".into(),
            started_unix_s: 0.0,
            x_names: Vec::new(),
            g_names: Vec::new(),
        }
    }

    /// The live log is called only after the iteration it prints is committed: a second
    /// connection, opened from inside the printer, already reads it.
    #[test]
    fn an_iteration_is_on_disk_before_it_is_printed() {
        let dir = std::env::temp_dir().join(format!("dymos-rec-order-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let path = dir.join("cases.db");
        let rec = Recording::create(&path, run()).unwrap();
        // The run is in the file from the start, before any iteration.
        let r = CaseReader::open(&path).unwrap();
        assert_eq!(r.run_info().unwrap().unwrap().problem, "p");
        assert_eq!(r.iteration_count().unwrap(), 0);
        let seen = Arc::new(Mutex::new(Vec::new()));
        let printer = {
            let (seen, path) = (seen.clone(), path.clone());
            IterationCallback::new(move |st| {
                let n = CaseReader::open(&path).unwrap().iteration_count().unwrap();
                seen.lock().unwrap().push((st.iter, n));
                true
            })
        };
        let cb = rec.callback(Some(printer));
        let names = vec![("x".to_string(), 0)];
        for k in 0..3 {
            let st = IterationStats {
                iter: k,
                ..Default::default()
            };
            let at = Iterate {
                x: &[1.0],
                g: &[],
                evaluated: true,
                x_names: &names,
                g_names: &[],
            };
            assert!(cb.call(&st, &at));
        }
        assert_eq!(*seen.lock().unwrap(), [(0, 1), (1, 2), (2, 3)]);
        let _ = std::fs::remove_dir_all(&dir);
    }
}
