//! Automatic scaling and the scaling report of an optimal-control problem.
//!
//! [`run_problem`](crate::run_problem) applies the automatic scaling of
//! [`RunSettings::auto_scale`](crate::RunSettings::auto_scale) at the initial point before
//! each solve (see [`dymos_model::AutoScale`] for the rules: GPOPS-II's bounds-and-guess
//! scaling of the variables with constraint rows from the Jacobian, or an equilibration of
//! the Jacobian), and returns the scaling it used in
//! [`RunResult::scaling`](crate::RunResult::scaling) when
//! [`RunSettings::scaling_report`](crate::RunSettings::scaling_report) asks for it. A state's `ref`/`ref0`, `scaler`,
//! `defect_ref` (or any other scaling option given, other than the identity) wins over the
//! automatic choice for that variable or constraint; its defects follow the state's
//! scaling as in Dymos when the user scaled the state, and are scaled from the Jacobian
//! otherwise.
//!
//! [`scaling_report`] shows, like OpenMDAO's `driver.scaling_report()`, the scaled values
//! and total-Jacobian entries of every design variable and constraint at the current
//! point, and flags those many orders of magnitude from one.

use crate::error::DymosError;
use crate::problem::OptimalControlProblem;
use dymos_model::{AutoScale, ModelError, Problem, ScalingReport};

/// The automatic scaling [`RunSettings`](crate::RunSettings) and the `dymos` command use
/// unless told otherwise. Measured over the built-in problems (BENCHMARKS.md, "Automatic
/// scaling (issue 14)").
pub const DEFAULT_AUTO_SCALE: AutoScale = AutoScale::Off;

/// Apply `mode` at the problem's current point and, with `report`, report the scaling
/// there (a model evaluation and a total Jacobian; [`AutoScale::Off`] needs neither). A
/// model that cannot be evaluated at the initial point keeps the user's scaling alone and
/// reports none (the solve then says what fails).
pub(crate) fn prepare(
    problem: &mut Problem,
    mode: AutoScale,
    report: bool,
) -> Result<Option<ScalingReport>, DymosError> {
    match problem.auto_scale(mode) {
        Ok(()) if report => Ok(problem.scaling_report().ok()),
        Ok(()) => Ok(None),
        Err(ModelError::Evaluation(_)) => {
            problem.auto_scale(AutoScale::Off)?;
            Ok(None)
        }
        Err(e) => Err(e.into()),
    }
}

/// Name the phase of every group whose name starts with a phase's name (`phase0.` ...);
/// trajectory-level ones (linkages, trajectory parameters) keep `None`.
pub fn attach_phases(report: &mut ScalingReport, phases: &[String]) {
    for g in &mut report.groups {
        g.phase = phases
            .iter()
            .find(|p| {
                g.name
                    .strip_prefix(p.as_str())
                    .is_some_and(|rest| rest.starts_with('.'))
            })
            .cloned();
    }
}

/// The scaling report of `oc` at its current point (the guess before a solve, the solution
/// after one), with the scaling now in effect and each group's phase; see
/// [`Problem::scaling_report`](dymos_model::Problem::scaling_report).
///
/// ```
/// # use dymos_model::AutoScale;
/// # fn demo(oc: &mut dymos::OptimalControlProblem) -> Result<(), dymos::DymosError> {
/// oc.problem_mut().auto_scale(AutoScale::Bounds)?;
/// let report = dymos::scaling::scaling_report(oc)?;
/// for g in report.flagged() {
///     println!("{} ({:?}) is ill-scaled: {:?}", g.name, g.phase, g.flags);
/// }
/// # Ok(()) }
/// ```
pub fn scaling_report(oc: &mut OptimalControlProblem) -> Result<ScalingReport, DymosError> {
    let phases = oc.phase_names();
    let mut r = oc.problem_mut().scaling_report()?;
    attach_phases(&mut r, &phases);
    Ok(r)
}
