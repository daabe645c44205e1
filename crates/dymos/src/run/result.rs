//! What a run reports: one result with the solve's outcome, the timeseries, the
//! simulation, the refinement passes, the active constraints, the timings and the coloring.

use super::active::ActiveConstraint;
use super::recover::Attempt;
use crate::limits::{ColumnLimits, PhaseSummary};
use crate::refine::RefineReport;
use crate::simulate::Simulation;
use dymos_model::{Coloring, DerivMode};
use dymos_nlp::{IterationStats, Status};

/// Wall times of a run, in seconds.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Timings {
    /// Building and setting up the model (including coloring).
    pub setup: f64,
    /// The total-Jacobian coloring, or reading it from the cache (part of setup).
    pub coloring: f64,
    /// The total-Jacobian sparsity pattern (part of setup).
    pub sparsity: f64,
    /// The solve.
    pub solve: f64,
    /// Everything.
    pub total: f64,
}

/// What [`run_problem`](super::run_problem) returns.
#[derive(Debug, Clone)]
pub struct RunResult {
    /// How the solve ended (printed as `optimal`, `iteration_limit`, ...).
    pub status: Status,
    /// The backend's message about how the solve ended (possibly empty); after an
    /// evaluation failure it ends with the model's last failure.
    pub message: String,
    /// When a failed solve is due to a phase's ODE (an output NaN or infinite at a node, a
    /// panic in its `compute`): the phase, the variable, the node and its time; see
    /// [`OdeFault`](super::OdeFault). `None` after a success.
    pub fault: Option<super::OdeFault>,
    /// The objective at the solution, with its user-facing sign: the value of the
    /// objective variable in its own units, so a maximization (a negative objective
    /// scaler) reports the maximum, not the negated value the solver minimized.
    pub objective: f64,
    /// Solver iterations.
    pub iterations: usize,
    /// Number of NLP variables.
    pub n_vars: usize,
    /// Number of NLP constraints.
    pub n_cons: usize,
    /// Forward and reverse colors of the total derivatives.
    pub colors: (usize, usize),
    /// Times.
    pub time: Timings,
    /// The backend used.
    pub solver: String,
    /// The derivative mode used.
    pub deriv_mode: DerivMode,
    /// Exact or limited-memory Hessian (with the reason).
    pub hessian: String,
    /// Per-iteration statistics, as the solver reports them (its objective is the scaled
    /// one it minimizes).
    pub history: Vec<IterationStats>,
    /// Timeseries of optimal-control problems: `(column name, values at every node)`, each
    /// phase's time column first (see
    /// [`OptimalControlProblem::timeseries_table`](crate::OptimalControlProblem::timeseries_table)),
    /// then the costate estimates when the solver returned multipliers; empty for plain
    /// NLPs.
    pub timeseries: Vec<(String, Vec<f64>)>,
    /// The units of each timeseries column (same order as `timeseries`; `None` when the
    /// variable has none or they are not known).
    pub timeseries_units: Vec<Option<String>>,
    /// The limits of each timeseries column (same order as `timeseries`): state and control
    /// bounds and path-constraint limits; empty for plain NLPs.
    pub timeseries_limits: Vec<ColumnLimits>,
    /// The explicit simulation, when the run asked for one.
    pub simulation: Option<Simulation>,
    /// The phases' transcriptions and grids; empty for plain NLPs.
    pub phases: Vec<PhaseSummary>,
    /// The inequality constraints and variable bounds on their limits at the solution.
    pub active_constraints: Vec<ActiveConstraint>,
    /// The scaling the solve used, at its initial point (per design variable, constraint
    /// and the objective: scaler and adder, where they came from, scaled values and
    /// Jacobian entries, flags), when
    /// [`RunSettings::scaling_report`](super::RunSettings::scaling_report) asked for it;
    /// `None` otherwise or when it could not be evaluated there.
    pub scaling: Option<dymos_model::ScalingReport>,
    /// Total-Jacobian evaluations during the solve.
    pub n_totals: usize,
    /// Seconds in total derivatives.
    pub totals_s: f64,
    /// Where the coloring came from: `computed`, `cached (memory)` or `cached (<file>)`.
    pub coloring_source: String,
    /// Why a coloring cache file was not used (or written), when it was not.
    pub coloring_warning: Option<String>,
    /// The total-Jacobian coloring (with its pattern), filled by a
    /// [`RunSettings::setup_only`](super::RunSettings::setup_only) run.
    pub coloring: Option<Coloring>,
    /// The grid refinement's passes and outcome, when the run refined (the rest of the
    /// result is the kept pass's).
    pub refine: Option<RefineReport>,
    /// The optimal-control problem's set-up warnings
    /// ([`OptimalControlProblem::warnings`](crate::OptimalControlProblem::warnings)): what
    /// builds but is likely ill-posed, e.g. a minimum-time phase with no lower bound on
    /// its duration.
    pub setup_warnings: Vec<String>,
    /// Warnings about the solution itself: what is definitely outside its physical range,
    /// e.g. a negative duration the bounds did not allow (the solver ran to negative time).
    pub warnings: Vec<String>,
    /// Every solve of the run in order: the first attempt and the retries of the recovery
    /// ([`RunSettings::recovery`](super::RunSettings::recovery)), the kept one marked
    /// [`Attempt::kept`]. One entry when the first attempt succeeded or recovery is off;
    /// empty for a set-up-only run.
    pub attempts: Vec<Attempt>,
    /// The check of a successful optimal-control solve against an explicit simulation of
    /// its ODE ([`RunSettings::consistency_check`](super::RunSettings::consistency_check),
    /// on by default); `None` when it did not run (a failed solve, a plain NLP, the check
    /// turned off). When it did not pass, [`warnings`](Self::warnings) says where.
    pub consistency: Option<super::OdeConsistency>,
}

impl RunResult {
    /// Whether the solve converged (optimal or acceptable). This is the solver's word
    /// about the NLP; see [`is_verified_success`](Self::is_verified_success) for the
    /// ODE's.
    pub fn is_success(&self) -> bool {
        self.status.is_success()
    }

    /// Whether the solve converged and nothing contradicts it: the consistency check of
    /// [`consistency`](Self::consistency) passed or did not run. A success whose explicit
    /// simulation misses the collocated states is `false` here.
    pub fn is_verified_success(&self) -> bool {
        self.is_success() && self.consistency.as_ref().is_none_or(|c| c.passed())
    }

    /// The timeseries column `name` (`<phase>.<variable>`, vector entries `name[k]`).
    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.timeseries
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v.as_slice())
    }

    /// The simulated states as named columns at the simulation's output times
    /// (`<phase>.time`, `<phase>.<state>`, vector entries `name[k]`), named like the
    /// timeseries; empty without a simulation.
    pub fn simulation_table(&self) -> Vec<(String, Vec<f64>)> {
        let mut out = Vec::new();
        let Some(sim) = &self.simulation else {
            return out;
        };
        for ph in &sim.phases {
            out.push((crate::paths::timeseries_time(&ph.phase), ph.time.clone()));
            for (name, v) in &ph.states {
                let size = v.len() / ph.time.len().max(1);
                for e in 0..size {
                    let label = if size == 1 {
                        format!("{}.{name}", ph.phase)
                    } else {
                        format!("{}.{name}[{e}]", ph.phase)
                    };
                    out.push((label, v.iter().skip(e).step_by(size).copied().collect()));
                }
            }
            for (name, v) in &ph.outputs {
                out.push((format!("{}.{name}", ph.phase), v.clone()));
            }
        }
        out
    }
}
