//! What every backend adapter shares: the guarded evaluator around `&mut dyn Nlp`, the
//! per-iteration history, the panic barrier around a whole solve, and the assembly of
//! the final [`NlpSolution`].

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

use crate::settings::OptionValue;
use crate::validate::{ProblemData, check_settings, read_problem};
use crate::{HessianMode, IterationStats, Nlp, NlpError, NlpSettings, NlpSolution, Status};

// ---------------------------------------------------------------------------
// Guarded evaluations
// ---------------------------------------------------------------------------

/// Wraps the user's problem for a backend: every evaluation is checked for errors,
/// non-finite values and panics, and each failure is turned into the backend's
/// "evaluation failed" answer (`false` / `None`).
pub(crate) struct Evaluator<'a> {
    nlp: &'a mut dyn Nlp,
    /// When the solve started.
    pub start: Instant,
    /// One record per intermediate callback.
    pub history: Vec<IterationStats>,
    /// The problem's `intermediate` asked to stop.
    pub user_stop: bool,
    /// A problem callback panicked: the message. Every later call fails fast.
    pub panic_message: Option<String>,
    /// How many evaluations failed (error or non-finite value).
    pub eval_failures: usize,
    /// The most recent evaluation failure.
    pub last_eval_error: Option<String>,
    /// How many objective evaluations succeeded.
    pub objective_ok: usize,
}

impl<'a> Evaluator<'a> {
    /// Start guarding `nlp`; the clock starts now.
    pub fn new(nlp: &'a mut dyn Nlp) -> Self {
        Evaluator {
            nlp,
            start: Instant::now(),
            history: Vec::new(),
            user_stop: false,
            panic_message: None,
            eval_failures: 0,
            last_eval_error: None,
            objective_ok: 0,
        }
    }

    /// Run one user callback under the panic barrier. `Some(true)` means it worked.
    fn guarded(
        &mut self,
        what: &str,
        f: impl FnOnce(&mut dyn Nlp) -> Result<bool, String>,
    ) -> bool {
        if self.panic_message.is_some() {
            return false;
        }
        let nlp = &mut *self.nlp;
        match catch_unwind(AssertUnwindSafe(|| f(nlp))) {
            Ok(Ok(true)) => true,
            Ok(Ok(false)) => {
                self.eval_failures += 1;
                self.last_eval_error = Some(format!("{what} returned a non-finite value"));
                false
            }
            Ok(Err(msg)) => {
                self.eval_failures += 1;
                self.last_eval_error = Some(format!("{what}: {msg}"));
                false
            }
            Err(payload) => {
                self.panic_message = Some(format!(
                    "the problem's {what} panicked: {}",
                    panic_text(payload.as_ref())
                ));
                false
            }
        }
    }

    /// `f(x)`, or `None` when it failed.
    pub fn objective(&mut self, x: &[f64]) -> Option<f64> {
        let mut out = f64::NAN;
        let ok = self.guarded("objective", |nlp| {
            let v = nlp.objective(x).map_err(|e| e.message)?;
            out = v;
            Ok(v.is_finite())
        });
        if ok {
            self.objective_ok += 1;
        }
        ok.then_some(out)
    }

    /// `grad f(x)` into `out`.
    pub fn gradient(&mut self, x: &[f64], out: &mut [f64]) -> bool {
        self.guarded("gradient", |nlp| {
            nlp.gradient(x, out).map_err(|e| e.message)?;
            Ok(all_finite(out))
        })
    }

    /// `g(x)` into `out`.
    pub fn constraints(&mut self, x: &[f64], out: &mut [f64]) -> bool {
        self.guarded("constraints", |nlp| {
            nlp.constraints(x, out).map_err(|e| e.message)?;
            Ok(all_finite(out))
        })
    }

    /// Jacobian values into `out`.
    pub fn jacobian(&mut self, x: &[f64], out: &mut [f64]) -> bool {
        self.guarded("jacobian_values", |nlp| {
            nlp.jacobian_values(x, out).map_err(|e| e.message)?;
            Ok(all_finite(out))
        })
    }

    /// Hessian-of-the-Lagrangian values into `out`.
    pub fn hessian(&mut self, x: &[f64], obj_factor: f64, lambda: &[f64], out: &mut [f64]) -> bool {
        self.guarded("hessian_values", |nlp| {
            nlp.hessian_values(x, obj_factor, lambda, out)
                .map_err(|e| e.message)?;
            Ok(all_finite(out))
        })
    }

    /// Record one iteration and forward it to the problem. Returns whether to go on.
    pub fn intermediate(
        &mut self,
        iter: usize,
        objective: f64,
        inf_pr: f64,
        inf_du: f64,
        mu: f64,
        alpha_pr: f64,
    ) -> bool {
        if self.panic_message.is_some() || self.user_stop {
            return false;
        }
        let stats = IterationStats {
            iter,
            objective,
            inf_pr,
            inf_du,
            mu,
            alpha_pr,
            elapsed_s: self.start.elapsed().as_secs_f64(),
        };
        let nlp = &mut *self.nlp;
        let go_on = match catch_unwind(AssertUnwindSafe(|| nlp.intermediate(&stats))) {
            Ok(go_on) => go_on,
            Err(payload) => {
                self.panic_message = Some(format!(
                    "the problem's intermediate callback panicked: {}",
                    panic_text(payload.as_ref())
                ));
                false
            }
        };
        self.history.push(stats);
        if !go_on && self.panic_message.is_none() {
            self.user_stop = true;
        }
        go_on
    }
}

fn all_finite(v: &[f64]) -> bool {
    v.iter().all(|a| a.is_finite())
}

/// The text of a panic payload.
pub(crate) fn panic_text(payload: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = payload.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = payload.downcast_ref::<String>() {
        s.clone()
    } else {
        "(non-string panic payload)".to_string()
    }
}

// ---------------------------------------------------------------------------
// What a backend hands back
// ---------------------------------------------------------------------------

/// The raw outcome of one backend run, before the common fix-ups.
#[derive(Debug, Default)]
pub(crate) struct RawResult {
    pub status: Option<Status>,
    pub message: String,
    pub x: Vec<f64>,
    pub objective: f64,
    pub g: Vec<f64>,
    pub lambda: Vec<f64>,
    pub z_l: Vec<f64>,
    pub z_u: Vec<f64>,
    pub iterations: Option<usize>,
}

/// Turn a backend's raw result into an [`NlpSolution`]: vectors of the right length
/// (the starting point if the backend returned no point), the objective and constraints
/// re-evaluated where missing, and the status overridden by a user stop or a panic.
pub(crate) fn finish(
    solver: &'static str,
    data: &ProblemData,
    mut ev: Evaluator<'_>,
    raw: RawResult,
) -> NlpSolution {
    let (n, m) = (data.n, data.m);
    let mut status = raw.status.unwrap_or(Status::SolverError);
    let mut message = raw.message;
    let mut x = raw.x;
    let mut objective = raw.objective;
    let mut g = raw.g;
    let panicked = ev.panic_message.take();
    // A backend that never got one objective value out of the problem failed because
    // of the problem's functions, whatever it calls its ending.
    let never_evaluated = ev.objective_ok == 0 && ev.eval_failures > 0;
    if x.len() != n || !all_finite(&x) {
        x = data.x0.clone();
        objective = f64::NAN;
        g.clear();
    }
    if panicked.is_none() {
        if !objective.is_finite() {
            objective = ev.objective(&x).unwrap_or(f64::NAN);
        }
        if g.len() != m {
            g = vec![f64::NAN; m];
            if !ev.constraints(&x, &mut g) {
                g.fill(f64::NAN);
            }
        }
    } else if g.len() != m {
        g = vec![f64::NAN; m];
    }
    let fit = |v: Vec<f64>, len: usize| if v.len() == len { v } else { vec![0.0; len] };
    if let Some(p) = panicked {
        status = Status::SolverError;
        message = p;
    } else if ev.user_stop {
        status = Status::UserStop;
        if message.is_empty() {
            message = "stopped by the problem's intermediate callback".into();
        }
    } else {
        if !status.is_success() && never_evaluated {
            status = Status::EvaluationError;
        }
        if status == Status::EvaluationError
            && let Some(e) = &ev.last_eval_error
        {
            message = format!("{message}; last evaluation failure: {e}");
        }
    }
    let iterations = raw
        .iterations
        .unwrap_or_else(|| ev.history.last().map_or(0, |s| s.iter));
    NlpSolution {
        status,
        x,
        objective,
        g,
        lambda: fit(raw.lambda, m),
        z_l: fit(raw.z_l, n),
        z_u: fit(raw.z_u, n),
        iterations,
        history: std::mem::take(&mut ev.history),
        solve_time_s: ev.start.elapsed().as_secs_f64(),
        solver: solver.to_string(),
        message,
    }
}

// ---------------------------------------------------------------------------
// The frame of every `NlpSolver::solve`
// ---------------------------------------------------------------------------

/// A solution that carries no solve: `status` with the starting point (or zeros).
pub(crate) fn unsolved(
    solver: &'static str,
    status: Status,
    message: String,
    (n, m): (usize, usize),
    x0: Option<Vec<f64>>,
    started: Instant,
) -> NlpSolution {
    let x = match x0 {
        Some(x) if x.len() == n => x,
        _ => vec![0.0; n],
    };
    NlpSolution {
        status,
        x,
        objective: f64::NAN,
        g: vec![f64::NAN; m],
        lambda: vec![0.0; m],
        z_l: vec![0.0; n],
        z_u: vec![0.0; n],
        iterations: 0,
        history: Vec::new(),
        solve_time_s: started.elapsed().as_secs_f64(),
        solver: solver.to_string(),
        message,
    }
}

/// Whether to use the problem's exact Hessian: the typed setting, overridden by a
/// pass-through `hessian_approximation` string option, and only if the problem has one.
pub(crate) fn wants_exact_hessian(settings: &NlpSettings) -> bool {
    let mut exact = settings.hessian == HessianMode::Exact;
    for (name, value) in &settings.options {
        if name == "hessian_approximation"
            && let OptionValue::Str(s) = value
        {
            exact = s == "exact";
        }
    }
    exact
}

/// The frame every backend's `solve` runs in: check the settings (misuse is `Err`), read
/// and check the problem (a malformed one is an `InvalidProblem` solution), then run
/// `body` behind a panic barrier (a panic becomes a `SolverError` solution).
pub(crate) fn run_solve(
    solver: &'static str,
    nlp: &mut dyn Nlp,
    settings: &NlpSettings,
    body: impl FnOnce(&mut dyn Nlp, ProblemData, &NlpSettings) -> Result<NlpSolution, NlpError>,
) -> Result<NlpSolution, NlpError> {
    let started = Instant::now();
    check_settings(settings)?;
    let exact = wants_exact_hessian(settings);
    let sizes = catch_unwind(AssertUnwindSafe(|| (nlp.n_vars(), nlp.n_cons()))).unwrap_or((0, 0));
    let data = match catch_unwind(AssertUnwindSafe(|| read_problem(&*nlp, exact))) {
        Ok(Ok(d)) => d,
        Ok(Err(msg)) => {
            return Ok(unsolved(
                solver,
                Status::InvalidProblem,
                msg,
                sizes,
                None,
                started,
            ));
        }
        Err(p) => {
            let msg = format!("reading the problem panicked: {}", panic_text(p.as_ref()));
            return Ok(unsolved(
                solver,
                Status::InvalidProblem,
                msg,
                sizes,
                None,
                started,
            ));
        }
    };
    let x0 = data.x0.clone();
    match catch_unwind(AssertUnwindSafe(|| body(&mut *nlp, data, settings))) {
        Ok(r) => r,
        Err(p) => {
            let msg = format!("the {solver} backend panicked: {}", panic_text(p.as_ref()));
            Ok(unsolved(
                solver,
                Status::SolverError,
                msg,
                sizes,
                Some(x0),
                started,
            ))
        }
    }
}

/// A rejected option as an [`NlpError`].
pub(crate) fn invalid_setting(name: &str, reason: impl Into<String>) -> NlpError {
    NlpError::InvalidSetting {
        name: name.to_string(),
        reason: reason.into(),
    }
}
