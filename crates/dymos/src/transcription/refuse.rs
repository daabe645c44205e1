//! The refusals several transcriptions share: options they cannot honour, named with the
//! fix, never ignored.

use super::Refusal;
use crate::error::DymosError;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::phase::{BoundaryBalance, Loc, Phase};

/// Why shooting and analytic phases are not refined: no collocation error estimate.
pub(crate) const SHOOTING_REFINE: Refusal = Refusal {
    option: "grid refinement",
    fix: "refine the shooting grid yourself (more segments, more nodes per Picard segment, or more steps per explicit-shooting segment with with_steps), or refine on a Radau or Gauss-Lobatto grid (an analytic phase is exact at its nodes: give it more nodes for a finer timeseries)",
};

/// Why shooting gives no costates: no defects whose multipliers estimate them.
pub(crate) const SHOOTING_COSTATES: Refusal = Refusal {
    option: "costate estimation",
    fix: "explicit shooting has no collocation defects whose multipliers estimate the costates; solve on a Radau or Gauss-Lobatto grid for them",
};

/// Why a balance is refused where every state is a design value (Birkhoff, Radau and
/// Gauss-Lobatto without `solve_segments`): the fix.
pub(crate) const BALANCE_ON_DESIGN_STATES: &str = "the states are design values there, independent of the balanced variable (the Newton matrix is singular): use explicit or Picard shooting (GridSpec::explicit_shooting, GridSpec::picard_shooting), Radau or Gauss-Lobatto with solve_segments, an analytic grid, or a boundary constraint (add_boundary_constraint) with the variable free";

/// Refuse a balance on the final value of a state that a backward integration makes a
/// design value (Picard shooting or `solve_segments` backward): the fix, or `None`.
pub(crate) fn balance_on_backward_final_state<O: OdeSystem>(
    ph: &Phase<O>,
    b: &BoundaryBalance,
) -> Option<String> {
    let is_state = ph.states.iter().any(|(s, _)| s == &b.name);
    (b.loc == Loc::Final && is_state).then(|| format!(
        "integrating backward, the final value of the state '{}' is a design value, independent of the balanced variable (the Newton matrix is singular): integrate forward (PicardDirection::Forward, SolveSegments::Forward), or use a boundary constraint",
        b.name
    ))
}

/// The refusal of `option` on phase `ph` under the transcription `name`, with the fix.
pub(crate) fn refuse<O: OdeSystem>(
    ph: &Phase<O>,
    name: &'static str,
    option: String,
    fix: &str,
) -> DymosError {
    DymosError::UnsupportedByTranscription {
        phase: ph.name.clone(),
        option,
        transcription: name,
        fix: fix.into(),
    }
}

/// Refuse polynomial controls (fixed by `poly_fix`) and second control rates: the shooting
/// transcriptions interpolate controls with their first rates only.
pub(crate) fn polynomial_controls_and_rate2<O: OdeSystem>(
    ph: &Phase<O>,
    sig: &OdeSignature,
    name: &'static str,
    poly_fix: &str,
) -> Result<(), DymosError> {
    if let Some((c, _)) = ph.polynomial_controls.first() {
        return Err(refuse(
            ph,
            name,
            format!("the polynomial control '{c}'"),
            poly_fix,
        ));
    }
    for (c, o) in &ph.controls {
        let rate2 = format!("{c}_rate2");
        if o.rate2_continuity || sig.inputs.iter().any(|v| v.name == rate2) || ph.refers_to(&rate2)
        {
            return Err(refuse(
                ph,
                name,
                format!("the second rate of control '{c}' ({rate2}, or rate2_continuity)"),
                "use a Radau or Gauss-Lobatto grid, or make the second rate a state",
            ));
        }
    }
    Ok(())
}
