//! The check of a successful solve against its own ODE (issue 14): an explicit simulation
//! of the solution (each phase from its solved initial states, with its solved controls
//! and parameters), compared with the collocated states at the nodes.
//!
//! A collocation solution is a solution of the NLP: the defects vanish at the collocation
//! nodes of the grid the user chose. When that grid is too coarse for the trajectory the
//! optimizer found, the NLP can be satisfied by states that no solution of the ODE
//! follows, and its optimum can lie below what the dynamics allow (the two-burn orbit
//! raise "optimal" at a deltav under the impulsive Hohmann bound, SOLVER_NOTES.md finding
//! 9). The solver cannot see this: its status is `optimal`. The simulation can, and it is
//! what Dymos users look at (`run_problem(simulate=True)`) before they trust a solution.
//! This check does it on every successful solve and says so in
//! [`RunResult::consistency`](super::RunResult::consistency) and
//! [`RunResult::warnings`](super::RunResult::warnings), naming the phase, the state and
//! the error; the remedy is a finer grid (grid refinement, `RunSettings::refine`).

use crate::problem::OptimalControlProblem;
use crate::simulate::{SimStatus, SimulateOptions, Simulation};
use std::time::Instant;

/// Options of the check after a successful solve (see the module documentation and
/// [`RunSettings::consistency_check`](super::RunSettings::consistency_check)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ConsistencyCheck {
    /// The largest error allowed between the simulated and the collocated states, relative
    /// to each state's largest magnitude over the phase (at least 1), as
    /// [`PhaseSimulation::max_error`](crate::simulate::PhaseSimulation::max_error)
    /// measures it.
    pub tol: f64,
    /// The integrator's options: its error must stay well below `tol`.
    pub simulate: SimulateOptions,
}

impl Default for ConsistencyCheck {
    /// `tol` = 5e-2, integrated by Dormand-Prince 5(4) at `rtol` = `atol` = 1e-6 (its
    /// error is then far below `tol`).
    ///
    /// This is a check of gross inconsistency, not of accuracy (accuracy is grid
    /// refinement's, whose default tolerance is 1e-6): 5% lets through the discretization
    /// error of the grids the reference problems are posed on (at most 1.45e-2, the
    /// flight path angle of the min-time climb on Dymos' GL 15x3; 1.25e-2 on the
    /// hyper-sensitive problem's Radau grid; BENCHMARKS.md) and catches a solution the ODE
    /// does not follow (the orbit raise's false optimum misses by 0.75, SOLVER_NOTES.md
    /// finding 9).
    fn default() -> Self {
        ConsistencyCheck {
            tol: 5e-2,
            simulate: SimulateOptions {
                rtol: 1e-6,
                atol: 1e-6,
                ..SimulateOptions::default()
            },
        }
    }
}

impl ConsistencyCheck {
    /// The default check (see [`Default`]).
    pub fn new() -> Self {
        Self::default()
    }
    /// Allow this relative error.
    pub fn tol(mut self, tol: f64) -> Self {
        self.tol = tol;
        self
    }
    /// Integrate with these options.
    pub fn simulate_with(mut self, opts: SimulateOptions) -> Self {
        self.simulate = opts;
        self
    }
}

/// One state's difference between its simulation and its collocated values.
#[derive(Debug, Clone, PartialEq)]
pub struct StateMismatch {
    /// The phase.
    pub phase: String,
    /// The state (a vector state's entries count together).
    pub state: String,
    /// The largest difference over the nodes reached, relative to the state's largest
    /// collocated magnitude over the phase (at least 1).
    pub error: f64,
    /// The time of the node where it is largest.
    pub time: f64,
    /// The simulated and the collocated value there (the entry with the largest
    /// difference for a vector state).
    pub simulated: f64,
    /// See [`simulated`](Self::simulated).
    pub collocated: f64,
}

/// What the check found (see the module documentation).
#[derive(Debug, Clone, PartialEq)]
pub struct OdeConsistency {
    /// The tolerance it was checked against.
    pub tol: f64,
    /// Every phase's every state, in the phases' order.
    pub states: Vec<StateMismatch>,
    /// Phases whose simulation did not reach the end, with the integrator's reason: their
    /// states are compared over the nodes reached, and the check does not pass.
    pub failed: Vec<(String, String)>,
    /// Why the check could not run (a phase with nothing to integrate, such as an
    /// analytic phase); `None` when it ran.
    pub skipped: Option<String>,
    /// Seconds the simulation and comparison took.
    pub seconds: f64,
    /// Evaluations of the ODE's right-hand side.
    pub evaluations: usize,
}

impl OdeConsistency {
    /// Whether every phase was integrated to its end and every state's error is within
    /// the tolerance (`true` when the check was skipped: nothing contradicts the solve).
    pub fn passed(&self) -> bool {
        self.skipped.is_some() || (self.failed.is_empty() && self.misses().next().is_none())
    }
    /// The states whose error exceeds the tolerance, worst first.
    pub fn misses(&self) -> impl Iterator<Item = &StateMismatch> {
        let mut v: Vec<&StateMismatch> = self
            .states
            .iter()
            .filter(|s| s.error > self.tol || s.error.is_nan())
            .collect();
        v.sort_by(|a, b| b.error.total_cmp(&a.error));
        v.into_iter()
    }
    /// The state with the largest error.
    pub fn worst(&self) -> Option<&StateMismatch> {
        self.states
            .iter()
            .max_by(|a, b| a.error.total_cmp(&b.error))
    }
    /// The warning for a check that did not pass (`None` when it passed): the phases and
    /// states that miss, by how much and where, and what to do.
    pub fn warning(&self) -> Option<String> {
        if self.passed() {
            return None;
        }
        let mut parts: Vec<String> = self
            .misses()
            .take(4)
            .map(|s| {
                format!(
                    "phase '{}', state '{}': error {:.3e} at t = {:.6} (simulated {:.6}, collocated {:.6})",
                    s.phase, s.state, s.error, s.time, s.simulated, s.collocated
                )
            })
            .collect();
        let more = self.misses().count().saturating_sub(4);
        if more > 0 {
            parts.push(format!("{more} more"));
        }
        for (phase, why) in &self.failed {
            parts.push(format!("phase '{phase}': the simulation stopped ({why})"));
        }
        Some(format!(
            "the solver reports success, but an explicit simulation of the solution does not follow the collocated states (tolerance {:e} relative): {}; the grid is too coarse for this trajectory, so the optimum may exploit its discretization error: refine the grid (RunSettings::refine, `dymos run --refine`) or add segments, and check the answer on the finer grid",
            self.tol,
            parts.join("; ")
        ))
    }
}

/// Simulate `oc`'s current solution with `opts` and compare (the simulation is returned
/// for a caller that also wants it).
pub fn check_consistency(
    oc: &OptimalControlProblem,
    opts: &ConsistencyCheck,
) -> (OdeConsistency, Option<Simulation>) {
    let t0 = Instant::now();
    let mut out = OdeConsistency {
        tol: opts.tol,
        states: Vec::new(),
        failed: Vec::new(),
        skipped: None,
        seconds: 0.0,
        evaluations: 0,
    };
    // The simulation integrates forward in time; a phase that ran to a negative duration
    // (warned about by the run) has nothing it could be compared with.
    if let Some(phase) = oc.phase_names().into_iter().find(|ph| {
        oc.timeseries(ph, "time")
            .is_ok_and(|t| t.windows(2).any(|w| w[1] < w[0]))
    }) {
        out.skipped = Some(format!(
            "phase '{phase}' runs backward in time, and the simulation integrates forward only"
        ));
        return (out, None);
    }
    let sim = match oc.simulate(&opts.simulate) {
        Ok(s) => s,
        Err(e) => {
            out.skipped = Some(e.to_string());
            out.seconds = t0.elapsed().as_secs_f64();
            return (out, None);
        }
    };
    compare(oc, &sim, &mut out);
    out.seconds = t0.elapsed().as_secs_f64();
    (out, Some(sim))
}

/// Fill `out` from a finished simulation of `oc`'s solution.
pub(super) fn compare(oc: &OptimalControlProblem, sim: &Simulation, out: &mut OdeConsistency) {
    for ph in &sim.phases {
        out.evaluations += ph.evaluations;
        if let SimStatus::Failed(why) = &ph.status {
            out.failed.push((ph.phase.clone(), why.clone()));
        }
        let reached = ph.time.len();
        for (name, simulated) in &ph.states {
            let Ok(collocated) = oc.timeseries(&ph.phase, name) else {
                continue;
            };
            let size = collocated.len() / oc_nodes(oc, &ph.phase).max(1);
            let size = size.max(1);
            let n = (reached * size).min(collocated.len()).min(simulated.len());
            let scale = collocated.iter().fold(1.0_f64, |m, v| m.max(v.abs()));
            let mut worst = StateMismatch {
                phase: ph.phase.clone(),
                state: name.clone(),
                error: 0.0,
                time: ph.time.first().copied().unwrap_or(f64::NAN),
                simulated: simulated.first().copied().unwrap_or(f64::NAN),
                collocated: collocated.first().copied().unwrap_or(f64::NAN),
            };
            for i in 0..n {
                let e = (simulated[i] - collocated[i]).abs() / scale;
                // NaN counts as the worst.
                if e > worst.error || e.is_nan() {
                    worst.error = if e.is_nan() { f64::INFINITY } else { e };
                    worst.time = ph.time[i / size];
                    worst.simulated = simulated[i];
                    worst.collocated = collocated[i];
                }
            }
            out.states.push(worst);
        }
    }
}

/// The number of timeseries nodes of `phase`.
fn oc_nodes(oc: &OptimalControlProblem, phase: &str) -> usize {
    oc.timeseries(phase, "time").map(|t| t.len()).unwrap_or(0)
}
