//! Transcriptions: how a phase becomes model systems, design variables and constraints.
//!
//! Every method implements one trait, [`Method`], in a file of its own; the building blocks
//! they share sit beside them, and the model components they are assembled from in
//! `components/`. A new transcription is a new file implementing [`Method`], a variant of
//! [`Transcription`] (its options, chosen through [`GridSpec`](crate::grid::GridSpec)),
//! and one line in [`dispatch!`].
//!
//! | file | concept |
//! |---|---|
//! | `radau` | the Radau pseudospectral method (defects at the LGR nodes) |
//! | `gauss_lobatto` | Gauss-Lobatto collocation (Hermite interpolation to the collocation nodes) |
//! | `solve_segments` | Radau's and Gauss-Lobatto's option: each segment's states solved by Newton |
//! | `birkhoff` | the Birkhoff (integral) pseudospectral method |
//! | `explicit_shooting`, `explicit_shooting_controls` | multiple shooting by fixed-step Runge-Kutta |
//! | `picard` | Picard shooting (the integral form solved inside the model) |
//! | `analytic` | a closed-form solution evaluated at the nodes (no dynamics to transcribe) |
//! | `build` | what every method builds the same way (time, controls, ODE inputs, where a quantity lives) |
//! | `finish` | the objective and the layout every method ends with |
//! | `refuse` | the refusals several methods share (options they cannot honour) |
//! | `components` | the model components (defects, interpolation, Runge-Kutta, ...) |

mod analytic;
mod birkhoff;
pub(crate) mod build;
mod components;
mod explicit_shooting;
mod explicit_shooting_controls;
mod finish;
mod gauss_lobatto;
mod picard;
mod radau;
mod refuse;
pub(crate) mod solve_segments;

pub(crate) use components::*;
pub use components::{LinkageExpression, LinkageProblem};

use crate::error::DymosError;
use crate::grid::{GridData, Transcription};
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::phase::{BoundaryBalance, Phase, PhaseLayout};
use dymos_model::{Constraint, DesignVar, Group, Objective};

/// What a transcribed phase contributes to the problem (names relative to the phase group).
pub(crate) struct Transcribed {
    /// What builds but is likely ill-posed (see `Phase::warnings`).
    pub warnings: Vec<String>,
    pub group: Group,
    pub dvs: Vec<(String, DesignVar)>,
    pub cons: Vec<(String, Constraint)>,
    pub objective: Option<(String, Objective)>,
    /// The objective as the user named it (for messages).
    pub objective_label: Option<String>,
    pub layout: PhaseLayout,
}

/// Why a transcription cannot do something a phase or problem asks: the option as the
/// user would name it, and the fix (the parts of
/// [`DymosError::UnsupportedByTranscription`] a method knows without the phase).
pub(crate) struct Refusal {
    /// The option refused, as the user would name it.
    pub option: &'static str,
    /// What to do instead.
    pub fix: &'static str,
}

impl Refusal {
    /// The refusal as the error naming `phase` and the transcription `name`.
    pub(crate) fn error(self, phase: &str, name: &'static str) -> DymosError {
        DymosError::UnsupportedByTranscription {
            phase: phase.into(),
            option: self.option.into(),
            transcription: name,
            fix: self.fix.into(),
        }
    }
}

/// One transcription method: everything that differs between Radau, Gauss-Lobatto,
/// Birkhoff, explicit and Picard shooting and analytic phases. The grid (nodes, segments,
/// input maps) comes from [`GridData`]; what the method adds on it is here.
///
/// The defaults say what a collocation method with defect multipliers can do; a method
/// overrides what it cannot (and says why in its refusal's fix).
pub(crate) trait Method {
    /// The human-readable name used in messages ("Radau", "explicit shooting", ...).
    fn name(&self) -> &'static str;

    /// The name in problem files and on the command line (`radau`, `picard-shooting`, ...).
    fn key(&self) -> &'static str;

    /// The phase as model systems, design variables and constraints: the variables the
    /// method adds, its ODE instances, its defects (or integration), and the layout the
    /// timeseries, guesses and simulation read (through [`crate::paths`]). Options the
    /// method cannot honour are refused here, before anything is built.
    fn transcribe<O: OdeSystem>(
        &self,
        ph: &Phase<O>,
        sig: &OdeSignature,
        grid: GridData,
    ) -> Result<Transcribed, DymosError>;

    /// Whether `solve_segments` (each segment's states solved by Newton) is an option of
    /// the method (Dymos' Radau and Gauss-Lobatto; Picard shooting has its own direction).
    fn supports_solve_segments(&self) -> bool {
        false
    }

    /// Why the method gives no costate estimates, if it gives none: checked before any
    /// multiplier is read.
    fn costate_refusal(&self) -> Option<Refusal> {
        None
    }

    /// The costate estimate of one state element at every node from the multipliers `mu`
    /// of its defects at the collocation nodes (`collocation_<s>.defect`; see
    /// [`crate::costate`]); `None` where [`costate_refusal`](Self::costate_refusal) refuses.
    fn costate(&self, _grid: &GridData, _mu: &[f64]) -> Option<Result<Vec<f64>, crate::GridError>> {
        None
    }

    /// Why grid refinement (the collocation error estimate and a new grid) does not apply,
    /// if it does not.
    fn refine_refusal(&self) -> Option<Refusal> {
        None
    }

    /// Why the explicit simulation of the solution does not apply, if it does not.
    fn simulate_refusal(&self) -> Option<Refusal> {
        None
    }

    /// Why the boundary balance `b` of phase `ph` cannot be solved under this method, if
    /// it cannot: the fix of the refusal (the caller names the balance and the method).
    ///
    /// A balance needs its boundary value to depend on the balanced variable inside the
    /// model. The default is a collocation method's answer: the states are design values
    /// at every node, independent of the duration or a parameter (the Newton matrix would
    /// be singular), so every balance is refused. Methods that integrate or solve the
    /// states inside the model override it.
    fn balance_refusal<O: OdeSystem>(
        &self,
        _ph: &Phase<O>,
        _b: &BoundaryBalance,
    ) -> Option<String> {
        Some(refuse::BALANCE_ON_DESIGN_STATES.into())
    }
}

/// Bind `$m` to the [`Method`] of the transcription `$t` and evaluate `$body`: the one
/// place that lists the methods (a generic trait method cannot be called through `dyn`).
macro_rules! dispatch {
    ($t:expr, $m:ident => $body:expr) => {
        match $t {
            Transcription::Radau => {
                let $m = radau::Radau;
                $body
            }
            Transcription::GaussLobatto => {
                let $m = gauss_lobatto::GaussLobatto;
                $body
            }
            Transcription::Birkhoff(_) => {
                let $m = birkhoff::Birkhoff;
                $body
            }
            Transcription::ExplicitShooting(o) => {
                let $m = explicit_shooting::ExplicitShooting(o);
                $body
            }
            Transcription::PicardShooting(o) => {
                let $m = picard::PicardShooting(o);
                $body
            }
            Transcription::Analytic => {
                let $m = analytic::Analytic;
                $body
            }
        }
    };
}

/// The phase transcribed by its grid's method.
pub(crate) fn transcribe<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    grid: GridData,
) -> Result<Transcribed, DymosError> {
    dispatch!(grid.transcription(), m => m.transcribe(ph, sig, grid))
}

impl Transcription {
    /// The name in problem files and on the command line (`radau`, `gauss-lobatto`,
    /// `birkhoff`, `explicit-shooting`, `picard-shooting`, `analytic`).
    pub fn key(self) -> &'static str {
        dispatch!(self, m => m.key())
    }
    /// Whether `solve_segments` is an option of this transcription.
    pub(crate) fn supports_solve_segments(self) -> bool {
        dispatch!(self, m => m.supports_solve_segments())
    }
    /// Why this transcription gives no costate estimates, if it gives none.
    pub(crate) fn costate_refusal(self) -> Option<Refusal> {
        dispatch!(self, m => m.costate_refusal())
    }
    /// The costate estimate of one state element from its defect multipliers.
    pub(crate) fn costate(
        self,
        grid: &GridData,
        mu: &[f64],
    ) -> Option<Result<Vec<f64>, crate::GridError>> {
        dispatch!(self, m => m.costate(grid, mu))
    }
    /// Why grid refinement does not apply, if it does not.
    pub(crate) fn refine_refusal(self) -> Option<Refusal> {
        dispatch!(self, m => m.refine_refusal())
    }
    /// Why simulation does not apply, if it does not.
    pub(crate) fn simulate_refusal(self) -> Option<Refusal> {
        dispatch!(self, m => m.simulate_refusal())
    }
    /// Why the boundary balance `b` of `ph` cannot be solved here, if it cannot (the fix).
    pub(crate) fn balance_refusal<O: OdeSystem>(
        self,
        ph: &Phase<O>,
        b: &BoundaryBalance,
    ) -> Option<String> {
        dispatch!(self, m => m.balance_refusal(ph, b))
    }
    /// The human-readable name used in error messages.
    pub(crate) fn method_name(self) -> &'static str {
        dispatch!(self, m => m.name())
    }
}
