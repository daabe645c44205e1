//! Running the optimizer on a Problem.

use super::Problem;
use super::nlp::ProblemNlp;
use crate::error::ModelError;
use dymos_nlp::{HessianMode, IterationStats, NlpSettings, NlpSolution, NlpSolver, Status};
use std::time::Instant;

/// Where the solver's second derivatives came from.
#[derive(Debug, Clone, PartialEq)]
pub enum HessianSource {
    /// The exact Hessian of the Lagrangian through the model.
    Exact,
    /// Limited-memory quasi-Newton, with the reason.
    LimitedMemory(String),
}

/// The current iterate, in model units, handed to a [`Problem::run_driver_observed`]
/// callback at every solver iteration.
#[derive(Debug, Clone, Copy)]
pub struct Iterate<'a> {
    /// The design variables (unscaled, in NLP order; see [`Problem::nlp_names`]).
    pub x: &'a [f64],
    /// The constraint values (unscaled, in NLP order).
    pub g: &'a [f64],
    /// Whether the model has been run at a solver point yet (`false` only before the
    /// first evaluation, when `x` is the initial guess and `g` not computed).
    pub evaluated: bool,
    /// The name and flat index of each entry of `x` (as [`Problem::nlp_names`]).
    pub x_names: &'a [(String, usize)],
    /// The name and flat index of each entry of `g`.
    pub g_names: &'a [(String, usize)],
}

/// A callback that sees each iteration's statistics and iterate; `false` stops the solve.
pub type ObserverFn<'a> = dyn FnMut(&IterationStats, &Iterate<'_>) -> bool + 'a;

/// The outcome of [`Problem::run_driver`]: the solver's solution plus the model's figures.
#[derive(Debug, Clone)]
pub struct DriverResult {
    /// The solver's solution (scaled NLP variables).
    pub solution: NlpSolution,
    /// The unscaled objective at the final point.
    pub objective: f64,
    /// Number of NLP variables.
    pub n_vars: usize,
    /// Number of NLP constraints.
    pub n_cons: usize,
    /// Forward and reverse colors of the total derivatives.
    pub colors: (usize, usize),
    /// Second derivatives used.
    pub hessian: HessianSource,
    /// Seconds in setup (before this call).
    pub setup_s: f64,
    /// Seconds computing the total-Jacobian sparsity (part of setup).
    pub sparsity_s: f64,
    /// Seconds in the coloring, or reading it from the cache (part of setup).
    pub coloring_s: f64,
    /// Seconds in the solve.
    pub solve_s: f64,
    /// Seconds computing total derivatives during the solve.
    pub totals_s: f64,
    /// Number of total-Jacobian evaluations.
    pub n_totals: usize,
    /// Seconds computing Hessians during the solve.
    pub hessian_s: f64,
    /// Number of Hessian evaluations.
    pub n_hessians: usize,
}

impl DriverResult {
    /// How the solve ended.
    pub fn status(&self) -> Status {
        self.solution.status
    }
}

impl Problem {
    /// Solve the optimization problem. The model is left at the final point (the best
    /// point the solver returned), so [`Problem::get_val`] reads the solution.
    pub fn run_driver(
        &mut self,
        solver: &dyn NlpSolver,
        settings: &NlpSettings,
    ) -> Result<DriverResult, ModelError> {
        self.run_driver_with(solver, settings, None)
    }

    /// [`Problem::run_driver`] with a callback per iteration (return `false` to stop).
    pub fn run_driver_with(
        &mut self,
        solver: &dyn NlpSolver,
        settings: &NlpSettings,
        callback: Option<&mut dyn FnMut(&IterationStats) -> bool>,
    ) -> Result<DriverResult, ModelError> {
        match callback {
            Some(cb) => {
                let mut f = |st: &IterationStats, _: &Iterate<'_>| cb(st);
                self.run_driver_observed(solver, settings, Some(&mut f))
            }
            None => self.run_driver_observed(solver, settings, None),
        }
    }

    /// [`Problem::run_driver_with`] whose callback also sees the current iterate: the
    /// unscaled design variables and constraints at the point the solver last evaluated,
    /// which at an iteration's report is the accepted iterate (what a case recorder stores).
    pub fn run_driver_observed(
        &mut self,
        solver: &dyn NlpSolver,
        settings: &NlpSettings,
        callback: Option<&mut ObserverFn<'_>>,
    ) -> Result<DriverResult, ModelError> {
        let setup_s = self.setup_time_s();
        let (n_vars, n_cons) = self.nlp_size().ok_or(ModelError::NotSetUp)?;
        let colors = self.colors().unwrap_or((0, 0));
        let coloring_s = self.coloring_time_s();
        let sparsity_s = self.sparsity_time_s();
        let hess_err = self
            .layout
            .as_ref()
            .and_then(|l| l.hess.as_ref().err().cloned());
        let mut settings = settings.clone();
        let hessian = match (&hess_err, settings.hessian) {
            (_, HessianMode::LimitedMemory) => HessianSource::LimitedMemory("requested".into()),
            (Some(e), _) => {
                settings.hessian = HessianMode::LimitedMemory;
                HessianSource::LimitedMemory(e.clone())
            }
            (None, _) => HessianSource::Exact,
        };
        if let Some(l) = &mut self.layout {
            l.n_totals = 0;
            l.totals_time_s = 0.0;
            l.n_hess = 0;
            l.hess_time_s = 0.0;
        }
        let t0 = Instant::now();
        let solution = {
            let mut nlp = ProblemNlp::new(self)?;
            nlp.callback = callback;
            let mut sol = solver
                .solve(&mut nlp, &settings)
                .map_err(|e| ModelError::BadProblem(format!("solver settings: {e}")))?;
            if sol.history.is_empty() {
                sol.history = std::mem::take(&mut nlp.history);
            }
            // Leave the model at the returned point.
            if sol.x.len() == n_vars {
                let _ = dymos_nlp::Nlp::objective(&mut nlp, &sol.x);
            }
            sol
        };
        let solve_s = t0.elapsed().as_secs_f64();
        self.record_multipliers(&solution.lambda);
        let layout = self.layout.as_ref().ok_or(ModelError::NotSetUp)?;
        let model = self.model.as_ref().ok_or(ModelError::NotSetUp)?;
        Ok(DriverResult {
            objective: model.u[layout.obj_u],
            n_vars,
            n_cons,
            colors,
            hessian,
            setup_s,
            sparsity_s,
            coloring_s,
            solve_s,
            totals_s: layout.totals_time_s,
            n_totals: layout.n_totals,
            hessian_s: layout.hess_time_s,
            n_hessians: layout.n_hess,
            solution,
        })
    }
}
