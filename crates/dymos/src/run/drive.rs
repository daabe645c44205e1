//! One solve of a set-up model problem, with its observers, into a [`RunResult`]; and the
//! grid refinement that repeats it.

use super::active::active_constraints;
use super::observe::SetupInfo;
use super::result::{RunResult, Timings};
use super::settings::RunSettings;
use super::stall::StallDetector;
use crate::error::DymosError;
use crate::problem::OptimalControlProblem;
use crate::refine::{RefineOptions, SolveInfo};
use dymos_model::{DriverResult, HessianSource, Iterate, Problem};
use dymos_nlp::{IterationStats, NlpSettings, NlpSolver, Status};
use std::time::Instant;

/// One solve's result with what recovery needs to rank and restart it.
pub(super) struct Driven {
    /// The result (without the timeseries).
    pub result: RunResult,
    /// The returned point, scaled as the solver sees it.
    pub x: Vec<f64>,
    /// The objective the solver minimized at `x` (scaled, negated for a maximization).
    pub minimized: f64,
    /// The largest constraint or bound violation at `x`, scaled (NaN when unknown).
    pub infeasibility: f64,
    /// Whether the model has an exact Hessian (otherwise the solve used L-BFGS).
    pub exact_available: bool,
}

/// Run the driver on a set-up problem with `nlp` and fill the result (without the
/// timeseries). `t_start` is when building the problem began.
pub(super) fn drive(
    problem: &mut Problem,
    solver: &dyn NlpSolver,
    nlp: &NlpSettings,
    run: &RunSettings,
    t_start: Instant,
) -> Result<RunResult, DymosError> {
    drive_point(problem, solver, nlp, run, t_start).map(|d| d.result)
}

/// [`drive`] with the returned point, its minimized objective and its infeasibility.
pub(super) fn drive_point(
    problem: &mut Problem,
    solver: &dyn NlpSolver,
    nlp: &NlpSettings,
    run: &RunSettings,
    t_start: Instant,
) -> Result<Driven, DymosError> {
    let setup = t_start.elapsed().as_secs_f64();
    if let Some(cb) = &run.on_setup {
        let (n_vars, n_cons) = problem.nlp_size().unwrap_or((0, 0));
        cb.call(&SetupInfo {
            n_vars,
            n_cons,
            colors: problem.colors().unwrap_or((0, 0)),
            setup_s: setup,
            coloring_s: problem.coloring_time_s(),
        });
    }
    let scaling_report = crate::scaling::prepare(problem, run.auto_scale, run.scaling_report)?;
    let (source, warning) = problem
        .coloring_source()
        .map(|(s, w)| (s.to_string(), w.map(str::to_string)))
        .unwrap_or_default();
    if run.setup_only {
        return Ok(Driven {
            result: {
                let mut r = setup_result(problem, solver.name(), setup, t_start, source, warning);
                r.scaling = scaling_report;
                r
            },
            x: Vec::new(),
            minimized: f64::NAN,
            infeasibility: f64::NAN,
            exact_available: true,
        });
    }
    // The solver reports the objective it minimizes (scaled, negated for a maximization);
    // observers and the history get the objective variable's own value.
    let scaling = problem
        .objective()
        .map(|(_, o)| o.scaling)
        .unwrap_or_default();
    let user = |st: &IterationStats| IterationStats {
        objective: scaling.invert(st.objective),
        ..st.clone()
    };
    let mut stall = run.stall_detection.map(StallDetector::new);
    problem.set_parallelism(run.parallelism);
    let mut r: DriverResult =
        if run.on_iteration.is_some() || run.on_iterate.is_some() || stall.is_some() {
            let mut f = |st: &IterationStats, at: &Iterate<'_>| {
                let st = user(st);
                let a = run.on_iteration.as_ref().is_none_or(|cb| cb.call(&st));
                let b = run.on_iterate.as_ref().is_none_or(|cb| cb.call(&st, at));
                let c = stall.as_mut().is_none_or(|d| !d.observe(&st));
                a && b && c
            };
            problem.run_driver_observed(solver, nlp, Some(&mut f))?
        } else {
            problem.run_driver(solver, nlp)?
        };
    // A stop asked by the stall detector (not by the user's callbacks) is a stall.
    if let Some(why) = stall.as_ref().and_then(StallDetector::verdict)
        && r.solution.status == Status::UserStop
    {
        r.solution.status = Status::Stalled;
        r.solution.message = why.to_string();
    }
    for st in &mut r.solution.history {
        *st = user(st);
    }
    let hessian = match &r.hessian {
        HessianSource::Exact => "exact".to_string(),
        HessianSource::LimitedMemory(why) => format!("limited-memory ({why})"),
    };
    let exact_available =
        !matches!(&r.hessian, HessianSource::LimitedMemory(w) if w != "requested");
    let active_constraints = active_constraints(problem, &r.solution);
    let infeasibility = infeasibility(problem, &r.solution.x, &r.solution.g);
    let x = std::mem::take(&mut r.solution.x);
    let minimized = r.solution.objective;
    let result = RunResult {
        status: r.solution.status,
        message: std::mem::take(&mut r.solution.message),
        fault: None,
        objective: r.objective,
        iterations: r.solution.iterations,
        n_vars: r.n_vars,
        n_cons: r.n_cons,
        colors: r.colors,
        time: Timings {
            setup,
            coloring: r.coloring_s,
            sparsity: r.sparsity_s,
            solve: r.solve_s,
            total: t_start.elapsed().as_secs_f64(),
        },
        solver: solver.name().to_string(),
        deriv_mode: problem.deriv_mode(),
        hessian,
        history: r.solution.history,
        timeseries: Vec::new(),
        timeseries_units: Vec::new(),
        timeseries_limits: Vec::new(),
        simulation: None,
        phases: Vec::new(),
        active_constraints,
        scaling: scaling_report,
        n_totals: r.n_totals,
        totals_s: r.totals_s,
        coloring_source: source,
        coloring_warning: warning,
        coloring: None,
        refine: None,
        setup_warnings: Vec::new(),
        warnings: Vec::new(),
        attempts: Vec::new(),
        consistency: None,
    };
    Ok(Driven {
        result,
        x,
        minimized,
        infeasibility,
        exact_available,
    })
}

/// The largest violation of a constraint or variable bound at the (scaled) point `x` with
/// constraints `g`; NaN when the sizes do not match the problem, infinite when a value is
/// not finite.
fn infeasibility(problem: &mut Problem, x: &[f64], g: &[f64]) -> f64 {
    use dymos_nlp::Nlp;
    let Ok(nlp) = problem.nlp() else {
        return f64::NAN;
    };
    let (n, m) = (nlp.n_vars(), nlp.n_cons());
    if x.len() != n || g.len() != m {
        return f64::NAN;
    }
    let (mut xl, mut xu) = (vec![0.0; n], vec![0.0; n]);
    let (mut gl, mut gu) = (vec![0.0; m], vec![0.0; m]);
    nlp.var_bounds(&mut xl, &mut xu);
    nlp.con_bounds(&mut gl, &mut gu);
    let over = |v: f64, lo: f64, hi: f64| {
        if v.is_finite() {
            (lo - v).max(v - hi).max(0.0)
        } else {
            f64::INFINITY
        }
    };
    let vx = (0..n).map(|j| over(x[j], xl[j], xu[j]));
    let vg = (0..m).map(|i| over(g[i], gl[i], gu[i]));
    vx.chain(vg).fold(0.0, f64::max)
}

/// The result of a set-up problem that is not solved ([`RunSettings::setup_only`]).
fn setup_result(
    problem: &Problem,
    solver: &str,
    setup: f64,
    t_start: Instant,
    coloring_source: String,
    coloring_warning: Option<String>,
) -> RunResult {
    let (n_vars, n_cons) = problem.nlp_size().unwrap_or((0, 0));
    RunResult {
        status: Status::UserStop,
        message: "set up only (not solved)".into(),
        fault: None,
        objective: f64::NAN,
        iterations: 0,
        n_vars,
        n_cons,
        colors: problem.colors().unwrap_or((0, 0)),
        time: Timings {
            setup,
            coloring: problem.coloring_time_s(),
            sparsity: problem.sparsity_time_s(),
            solve: 0.0,
            total: t_start.elapsed().as_secs_f64(),
        },
        solver: solver.to_string(),
        deriv_mode: problem.deriv_mode(),
        hessian: String::new(),
        history: Vec::new(),
        timeseries: Vec::new(),
        timeseries_units: Vec::new(),
        timeseries_limits: Vec::new(),
        simulation: None,
        phases: Vec::new(),
        active_constraints: Vec::new(),
        scaling: None,
        n_totals: 0,
        totals_s: 0.0,
        coloring_source,
        coloring_warning,
        coloring: problem.total_coloring().cloned(),
        refine: None,
        setup_warnings: Vec::new(),
        warnings: Vec::new(),
        attempts: Vec::new(),
        consistency: None,
    }
}

/// Refine `oc`: every pass is solved like a plain solve (with recovery); the result is
/// the kept pass's, with the report attached.
pub(super) fn refine_oc(
    oc: &mut OptimalControlProblem,
    solver: &dyn NlpSolver,
    settings_for: &dyn Fn(&str) -> NlpSettings,
    run: &RunSettings,
    ro: &RefineOptions,
    t_start: Instant,
) -> Result<RunResult, DymosError> {
    let mut passes: Vec<RunResult> = Vec::new();
    let mut failure: Option<DymosError> = None;
    let report = crate::refine::refine(
        oc,
        |p| match super::recover::solve(p.problem_mut(), solver, settings_for, run, t_start) {
            Ok(s) => {
                let info = SolveInfo {
                    success: s.status.is_success(),
                    iterations: s.iterations,
                    status: s.status.to_string(),
                };
                passes.push(s);
                Ok(info)
            }
            Err(e) => {
                let msg = e.to_string();
                failure = Some(e);
                Err(DymosError::Phase {
                    phase: "(refinement)".into(),
                    variable: "solve".into(),
                    reason: msg,
                })
            }
        },
        ro,
    );
    let report = match (report, failure) {
        (Ok(r), _) => r,
        (Err(_), Some(e)) => return Err(e),
        (Err(e), None) => return Err(e),
    };
    let k = report.best_pass.min(passes.len().saturating_sub(1));
    let mut s = passes.into_iter().nth(k).ok_or_else(|| DymosError::Phase {
        phase: "(refinement)".into(),
        variable: "solve".into(),
        reason: "the refinement ran no solve".into(),
    })?;
    s.time.total = t_start.elapsed().as_secs_f64();
    s.refine = Some(report);
    Ok(s)
}
