//! The front door of a solve: [`run_problem`] does what Dymos' `dymos.run_problem` does
//! (restart from a recorded solution, solve, optional grid refinement, simulation) and
//! returns one [`RunResult`].
//!
//! Recording and plotting stay outside this crate: a recorder or a live iteration table
//! plugs in through the observers of [`RunSettings`] ([`IterationCallback`],
//! [`IterateCallback`], [`SetupCallback`]), and a restart takes the recorded timeseries as
//! data ([`RestartGuess`]); `dymos-recorder` reads and writes the file.
//!
//! # Example
//!
//! The double integrator (`x'' = u`, `|u| <= 1`, from rest to rest in 1 s, maximize the
//! distance): bang-bang with the switch at `t = 0.5`, so `x_f = 1/4`.
//!
//! ```
//! use dymos::grid::{GridSpec, Transcription};
//! use dymos::{ControlOptions, Loc, Ode, OptimalControlProblem, Phase, RunSettings,
//!     StateOptions, TimeOptions, Trajectory};
//! use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};
//!
//! /// The rates come from the phase's variables; the ODE only reports `u**2`.
//! #[derive(Clone)]
//! struct Accel;
//! impl Ode for Accel {
//!     fn setup(&mut self, s: &mut AdSetup) {
//!         s.add_input("u", 1);
//!         s.add_output("u_sq", 1);
//!         s.depends("u_sq", &["u"]);
//!     }
//!     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
//!         let u = i.scalar("u");
//!         o.set("u_sq", u * u);
//!     }
//! }
//!
//! let mut p = Phase::new("phase0", Accel, GridSpec::new(Transcription::Radau, 20, 3));
//! p.set_time_options(TimeOptions::new().fix_initial(true).fix_duration(true).duration(1.0));
//! p.add_state("x", StateOptions::new("v").fix_initial(true));
//! p.add_state("v", StateOptions::new("u").fix_initial(true).fix_final(true));
//! p.add_control("u", ControlOptions::new().bounds(-1.0, 1.0).continuity(false, false));
//! p.add_objective("x", Loc::Final, -1.0); // a negative scaler maximizes
//! let mut traj = Trajectory::new();
//! traj.add_phase(p);
//! let mut oc = OptimalControlProblem::new(traj, DerivMode::Auto)?;
//! oc.set_time("phase0", 0.0, 1.0)?;
//! oc.set_linear_guess("phase0", "u", &[1.0], &[-1.0])?;
//!
//! let r = dymos::run_problem(&mut oc, &RunSettings::new())?;
//! assert!(r.is_success(), "{}", r.status);
//! // The maximum itself, not the negated value the solver minimized.
//! assert!((r.objective - 0.25).abs() < 1e-6, "{}", r.objective);
//! let x = r.column("phase0.x").unwrap();
//! assert!((x[x.len() - 1] - 0.25).abs() < 1e-6);
//! # Ok::<(), dymos::DymosError>(())
//! ```

mod active;
mod consistency;
mod drive;
mod fault;
mod multistart;
mod observe;
mod physical;
mod recover;
mod regrid;
mod restart;
mod result;
mod settings;
mod stall;
mod verdict;
mod warm;

pub use active::{ActiveConstraint, ActiveKind, Side, active_constraints};
pub use consistency::{ConsistencyCheck, OdeConsistency, StateMismatch, check_consistency};
pub use fault::OdeFault;
pub use multistart::MultiStart;
pub use observe::{
    AttemptCallback, AttemptStart, IterateCallback, IterationCallback, SetupCallback, SetupInfo,
};
pub use recover::{Attempt, Change, Recovery, Retry, Start};
pub use restart::{RestartGuess, apply_restart, warm_start_settings};
pub use result::{RunResult, Timings};
pub use settings::{RunSettings, collocation_settings};
pub use stall::StallDetection;
pub use verdict::{PhaseConsistency, Verdict};
pub use warm::apply_warm_start;

use crate::error::DymosError;
use crate::problem::OptimalControlProblem;
use dymos_model::Problem;
use std::time::Instant;

/// Solve `oc` as Dymos' `run_problem` does: start from `settings.restart` when given,
/// solve (with the collocation defaults of [`collocation_settings`] unless turned off),
/// refine the grid when `settings.refine` asks for it (`oc` then ends on the kept pass's
/// grid), simulate when `settings.simulate` asks for it, and collect the timeseries (with
/// units, limits and costate estimates), the active constraints and the timings.
///
/// A solve that fails (infeasible, iteration limit, restoration failure, ...) is retried
/// as [`RunSettings::recovery`] says (by default: the other Hessian, the other barrier
/// update, the other backends, each from the guess and from the best point; see
/// [`Recovery`]); every attempt is listed in [`RunResult::attempts`]. Each refinement pass
/// recovers the same way.
///
/// A success is checked against an explicit simulation of its ODE
/// ([`RunSettings::consistency_check`]); when the simulation refutes it, the refuted
/// phases' grids are refined and the problem solved again, up to
/// [`RunSettings::consistency_passes`] times, and a run that stays refuted ends
/// [`Inconsistent`](dymos_nlp::Status::Inconsistent), unless the refined grids did not
/// shrink the simulation's error (then the check is inconclusive, the solver's status
/// stands and a warning says so; see [`RunResult::consistency`] and
/// [`RunResult::consistency_by_phase`]). States outside their physical range (a negative
/// mass, a temperature below absolute zero) and a negative duration nothing allowed are
/// in [`RunResult::warnings`].
///
/// A solve that ends without converging is not an error: its [`RunResult::status`] says
/// how it ended. Errors are an unknown backend, a refused solver option (named, with the
/// backend's reason), a restart that does not fit the problem, or a failed model
/// evaluation outside the solver.
pub fn run_problem(
    oc: &mut OptimalControlProblem,
    settings: &RunSettings,
) -> Result<RunResult, DymosError> {
    run_problem_since(oc, settings, Instant::now())
}

/// [`run_problem`] whose setup time counts from `t_start` (when building the problem
/// began), so that [`Timings::setup`] includes the transcription and the coloring.
pub fn run_problem_since(
    oc: &mut OptimalControlProblem,
    settings: &RunSettings,
    t_start: Instant,
) -> Result<RunResult, DymosError> {
    let solver = dymos_nlp::solver_by_name(&settings.solver)?;
    match (&settings.restart, &settings.warm_start) {
        (Some(_), Some(_)) => return Err(DymosError::RestartAndWarmStart),
        (Some(guess), None) => {
            apply_restart(oc, guess)?;
        }
        (None, Some(guess)) => {
            apply_warm_start(oc, guess)?;
        }
        (None, None) => {}
    }
    // A backend's settings: the user's, with the warm-start options of a restart and the
    // collocation defaults of that backend (recovery may switch backends).
    let settings_for = |backend: &str| {
        let mut nlp = match settings.restart.is_some() || settings.warm_start.is_some() {
            true => warm_start_settings(backend, &settings.nlp),
            false => settings.nlp.clone(),
        };
        if settings.collocation_defaults {
            nlp = collocation_settings(backend, &nlp);
        }
        nlp
    };
    if settings.setup_only {
        let nlp = settings_for(solver.name());
        let mut r = drive::drive(oc.problem_mut(), &*solver, &nlp, settings, t_start)?;
        r.setup_warnings = oc.warnings().to_vec();
        if let Some(s) = &mut r.scaling {
            crate::scaling::attach_phases(s, &oc.phase_names());
        }
        return Ok(r);
    }
    // A multi-start has checked its kept start already (`first_check`).
    let (mut r, first_check) = match &settings.refine {
        None => multistart::solve(oc, &*solver, &settings_for, settings, t_start)?,
        Some(_) if settings.multi_start.starts > 0 => {
            return Err(DymosError::MultiStartAndRefine);
        }
        Some(ro) => (
            drive::refine_oc(oc, &*solver, &settings_for, settings, ro, t_start)?,
            None,
        ),
    };
    // The check of a success against the ODE, refining the grid where it refutes it
    // (regrid.rs); `oc` ends on the kept pass's grid.
    let mut checked = None;
    if let (true, Some(check)) = (r.is_success(), &settings.consistency_check) {
        let c = regrid::check_and_refine(
            oc,
            &*solver,
            &settings_for,
            settings,
            check,
            r,
            first_check,
            t_start,
        )?;
        r = c.result;
        checked = Some((c.consistency, c.note, c.inconclusive));
    }
    if !r.is_success() {
        r.fault = fault::locate(oc, &r.message);
    }
    r.setup_warnings = oc.warnings().to_vec();
    r.warnings.extend(negative_durations(oc.problem()));
    r.warnings.extend(physical::physical_range(oc));
    if let Some(s) = &mut r.scaling {
        crate::scaling::attach_phases(s, &oc.phase_names());
    }
    r.timeseries = oc.timeseries_table()?;
    r.timeseries_units = oc
        .timeseries_table_units()?
        .into_iter()
        .map(|(_, u)| u)
        .collect();
    r.timeseries_limits = oc.timeseries_limits()?;
    r.phases = oc.phase_summaries();
    // Costate estimates from the defect multipliers (objective units per state units),
    // when the solver returned multipliers and they belong to the kept point (after a
    // recovery whose best attempt was not the last, they are the last attempt's).
    let kept_is_last = r.attempts.last().is_none_or(|a| a.kept);
    if let (true, Ok(costates)) = (kept_is_last, oc.costate_table()) {
        r.timeseries_units.extend(costates.iter().map(|_| None));
        r.timeseries_limits
            .extend(costates.iter().map(|(column, _)| crate::ColumnLimits {
                column: column.clone(),
                limits: Vec::new(),
            }));
        r.timeseries.extend(costates);
    }
    if let Some(opts) = &settings.simulate {
        r.simulation = Some(oc.simulate(opts)?);
    }
    if let Some((c, note, inconclusive)) = checked {
        r.warnings.extend(c.warning());
        r.warnings.extend(
            note.filter(|_| !c.passed())
                .map(|n| format!("the grid refinement after the refuted solve stopped: {n}")),
        );
        if inconclusive {
            r.warnings.push(
                "the refined grids did not shrink the explicit simulation's error, so the miss \
                 is not the grid's discretization error but the simulation's own (an ODE \
                 unstable forward in time drifts from any trajectory): the check is \
                 inconclusive and the solver's status stands; compare with a finer grid \
                 (RunSettings::refine, --refine) before trusting the answer"
                    .to_string(),
            );
        } else if !c.passed() {
            // Not a trusted optimum: the solver's word is in the kept attempt.
            r.status = dymos_nlp::Status::Inconsistent;
        }
        r.consistency = Some(c);
    }
    Ok(r)
}

/// Solve a set-up model problem that is not an optimal-control problem (an MDO problem of
/// `dymos-model`), with the backend, settings and observers of `settings`; its timeseries
/// stay empty. The setup time counts from `t_start`. A restart, a refinement or a
/// simulation is an error here (they need phases), and the collocation defaults are not
/// applied.
pub fn run_model(
    problem: &mut Problem,
    settings: &RunSettings,
    t_start: Instant,
) -> Result<RunResult, DymosError> {
    let refused = [
        (settings.restart.is_some(), "restart"),
        (settings.warm_start.is_some(), "warm_start"),
        (settings.refine.is_some(), "refine"),
        (settings.simulate.is_some(), "simulate"),
        (settings.multi_start.starts > 0, "multi_start"),
    ];
    if let Some((_, what)) = refused.iter().find(|(on, _)| *on) {
        return Err(DymosError::NeedsPhases { setting: what });
    }
    let solver = dymos_nlp::solver_by_name(&settings.solver)?;
    if settings.setup_only {
        return drive::drive(problem, &*solver, &settings.nlp, settings, t_start);
    }
    recover::solve(
        problem,
        &*solver,
        &|_| settings.nlp.clone(),
        settings,
        t_start,
    )
}

/// Warnings for phases whose solution runs backward in time although nothing allowed it:
/// a free duration with no lower bound that ended negative (the solver walked to negative
/// time, issue 14). A negative duration the bounds allow is the user's choice and not
/// flagged.
fn negative_durations(problem: &Problem) -> Vec<String> {
    let mut out = Vec::new();
    for (name, dv) in problem.design_vars() {
        let Some(phase) = name.strip_suffix(".t_duration") else {
            continue;
        };
        if dv.lower > f64::NEG_INFINITY {
            continue;
        }
        let Some(d) = problem.get_val(name).ok().and_then(|v| v.first().copied()) else {
            continue;
        };
        if d < 0.0 {
            let phase = phase.rsplit('.').next().unwrap_or(phase);
            out.push(format!(
                "phase '{phase}', variable 'time': the solution has a negative duration ({d}) and option 'duration_bounds' gives no lower bound, so the solver ran to negative time; bound it (.duration_bounds(0.0, ..)) and give a positive duration guess"
            ));
        }
    }
    out
}
