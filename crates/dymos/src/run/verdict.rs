//! The consistency check's word per phase ([`PhaseConsistency`]), as `dymos run --json`,
//! the summary table and the report show it: the largest relative simulation error, the
//! state it is on, the tolerance, and whether the simulation confirms the phase, refutes
//! it, or was not run (and why). One place decides the verdict, so that every output says
//! the same thing about the same result.

use super::consistency::OdeConsistency;
use super::result::RunResult;

/// What the explicit simulation says about a phase (or a whole run).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// The simulation follows the collocated states within the tolerance.
    Consistent,
    /// The simulation misses the collocated states by more than the tolerance, or stopped
    /// before the phase's end: the solution is the grid's, not the ODE's.
    Refuted,
    /// The check did not run (see [`PhaseConsistency::reason`]).
    NotChecked,
}

impl Verdict {
    /// A stable lower-case name for JSON: `consistent`, `refuted`, `not_checked`.
    pub fn as_str(self) -> &'static str {
        match self {
            Verdict::Consistent => "consistent",
            Verdict::Refuted => "refuted",
            Verdict::NotChecked => "not_checked",
        }
    }
}

impl std::fmt::Display for Verdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// The consistency check's result for one phase.
#[derive(Debug, Clone, PartialEq)]
pub struct PhaseConsistency {
    /// The phase.
    pub phase: String,
    /// Its verdict.
    pub verdict: Verdict,
    /// The largest error between the simulated and collocated states, relative to the
    /// state's largest magnitude (at least 1); `None` when not checked.
    pub max_error: Option<f64>,
    /// The state it is on; `None` when not checked.
    pub state: Option<String>,
    /// The time of the node where it is largest; `None` when not checked.
    pub time: Option<f64>,
    /// The tolerance checked against; `None` when not checked.
    pub tol: Option<f64>,
    /// Why the phase was not checked, or why the simulation stopped early.
    pub reason: Option<String>,
}

impl PhaseConsistency {
    /// A phase that was not checked, for `reason`.
    fn not_checked(phase: &str, reason: &str) -> Self {
        PhaseConsistency {
            phase: phase.to_string(),
            verdict: Verdict::NotChecked,
            max_error: None,
            state: None,
            time: None,
            tol: None,
            reason: Some(reason.to_string()),
        }
    }
}

impl OdeConsistency {
    /// The verdict on each of `phases` (in that order): consistent or refuted by the
    /// phase's own states, refuted when its simulation stopped early, not checked when
    /// the check was skipped.
    pub fn by_phase(&self, phases: &[&str]) -> Vec<PhaseConsistency> {
        phases
            .iter()
            .map(|&phase| {
                if let Some(why) = &self.skipped {
                    return PhaseConsistency::not_checked(phase, why);
                }
                let worst = self
                    .states
                    .iter()
                    .filter(|s| s.phase == phase)
                    .max_by(|a, b| a.error.total_cmp(&b.error));
                let stopped = self.failed.iter().find(|(p, _)| p == phase);
                let Some(worst) = worst else {
                    return PhaseConsistency::not_checked(phase, "the phase has no states");
                };
                let over = worst.error > self.tol || worst.error.is_nan();
                PhaseConsistency {
                    phase: phase.to_string(),
                    verdict: if over || stopped.is_some() {
                        Verdict::Refuted
                    } else {
                        Verdict::Consistent
                    },
                    max_error: Some(worst.error),
                    state: Some(worst.state.clone()),
                    time: Some(worst.time),
                    tol: Some(self.tol),
                    reason: stopped.map(|(_, why)| format!("the simulation stopped ({why})")),
                }
            })
            .collect()
    }
}

impl RunResult {
    /// The consistency check's verdict on every phase (empty for a plain NLP). When the
    /// check did not run, each phase says why: the solve did not converge, the check is
    /// turned off, or the result is of a set-up-only run.
    pub fn consistency_by_phase(&self) -> Vec<PhaseConsistency> {
        let phases: Vec<&str> = self.phases.iter().map(|p| p.phase.as_str()).collect();
        match &self.consistency {
            Some(c) => c.by_phase(&phases),
            None => {
                let why = if self.attempts.is_empty() {
                    "the problem was set up only, not solved"
                } else if !self.is_success() {
                    "the solve did not converge, so there is no solution to simulate"
                } else {
                    "the check is turned off (RunSettings::consistency_check)"
                };
                phases
                    .iter()
                    .map(|p| PhaseConsistency::not_checked(p, why))
                    .collect()
            }
        }
    }

    /// The verdict on the whole run: refuted when any phase is, consistent when every
    /// phase is, otherwise not checked (also for a plain NLP).
    pub fn consistency_verdict(&self) -> Verdict {
        let phases = self.consistency_by_phase();
        if phases.iter().any(|p| p.verdict == Verdict::Refuted) {
            Verdict::Refuted
        } else if !phases.is_empty() && phases.iter().all(|p| p.verdict == Verdict::Consistent) {
            Verdict::Consistent
        } else {
            Verdict::NotChecked
        }
    }
}
