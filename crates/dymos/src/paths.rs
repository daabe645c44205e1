//! The one owner of the internal variable paths inside a phase's group.
//!
//! Every transcription builds its systems under the same names, so that the code reading a
//! solved phase (timeseries, guesses, simulation, refinement, costates, linkages, the CLI)
//! finds a state, a control or an ODE output without knowing the transcription. The names
//! are spelled here and only here: a rename is one edit, and a misspelt path is a compile
//! error instead of a missing variable at run time. All paths are relative to the phase's
//! group (prefix them with [`PhaseLayout::path`](crate::PhaseLayout::path) from the root).

/// Time at every node (output of the `time` component).
pub(crate) const TIME: &str = "t";
/// The phase's initial time (a design value, or the input of `tin` when connected).
pub(crate) const T_INITIAL: &str = "t_initial";
/// The phase's duration (a design value, or the output of a boundary balance).
pub(crate) const T_DURATION: &str = "t_duration";
/// `dt/dstau` at every node: the segment's time scale, read by defects and integrators.
pub(crate) const DT_DSTAU: &str = "dt_dstau";
/// The component of every node's states (interleaved, gathered or solved, by transcription).
pub(crate) const STATE_ALL: &str = "state_all";
/// The ODE instance that evaluates every node (or the interleaving of Gauss-Lobatto's two).
pub(crate) const RHS: &str = "rhs";
/// Gauss-Lobatto's ODE instance at the state discretization nodes.
pub(crate) const RHS_DISC: &str = "rhs_disc";
/// Gauss-Lobatto's ODE instance at the collocation nodes.
pub(crate) const RHS_COL: &str = "rhs_col";
/// The independent-variable component holding the design values.
pub(crate) const INDEP: &str = "indep";

/// A state's values at its design nodes: `states:<s>`.
pub(crate) fn state(s: &str) -> String {
    format!("states:{s}")
}

/// A state's free design values when its initial value is connected: `free_states:<s>`.
pub(crate) fn free_state(s: &str) -> String {
    format!("free_states:{s}")
}

/// A state's values at every node: `state_all.<s>`.
pub(crate) fn state_all(s: &str) -> String {
    format!("{STATE_ALL}.{s}")
}

/// A control's design values: `controls:<c>`.
pub(crate) fn control(c: &str) -> String {
    format!("controls:{c}")
}

/// A polynomial control's design values: `polynomial_controls:<c>`.
pub(crate) fn polynomial_control(c: &str) -> String {
    format!("polynomial_controls:{c}")
}

/// A parameter's value: `parameters:<p>`.
pub(crate) fn parameter(p: &str) -> String {
    format!("parameters:{p}")
}

/// An ODE output at every node: `rhs.<out>`.
pub(crate) fn ode_output(out: &str) -> String {
    format!("{RHS}.{out}")
}

/// An input or output of the ODE instance `ode`: `<ode>.<var>`.
pub(crate) fn of(system: &str, var: &str) -> String {
    format!("{system}.{var}")
}

/// The component interpolating a control to the nodes: `ci_<c>`.
pub(crate) fn control_interp(c: &str) -> String {
    format!("ci_{c}")
}

/// A control's values at every node: `ci_<c>.u`.
pub(crate) fn control_value(c: &str) -> String {
    format!("ci_{c}.u")
}

/// A control's rate at every node: `ci_<c>.u_rate`.
pub(crate) fn control_rate(c: &str) -> String {
    format!("ci_{c}.u_rate")
}

/// The component of a control's second rate: `ci2_<c>`.
pub(crate) fn control_rate2_interp(c: &str) -> String {
    format!("ci2_{c}")
}

/// A control's second rate at every node: `ci2_<c>.u_rate2`.
pub(crate) fn control_rate2(c: &str) -> String {
    format!("ci2_{c}.u_rate2")
}

/// Explicit shooting's component of a control at the Runge-Kutta stage points: `cs_<c>`.
pub(crate) fn stage_control_interp(c: &str) -> String {
    format!("cs_{c}")
}

/// A control's values at the stage points: `cs_<c>.u`.
pub(crate) fn stage_control_value(c: &str) -> String {
    format!("cs_{c}.u")
}

/// A control's rate at the stage points: `cs_<c>.u_rate`.
pub(crate) fn stage_control_rate(c: &str) -> String {
    format!("cs_{c}.u_rate")
}

/// The defect component of a state in a collocation transcription: `collocation_<s>`.
pub(crate) fn collocation(s: &str) -> String {
    format!("collocation_{s}")
}

/// Gauss-Lobatto's interpolation of a state to the collocation nodes: `interp_<s>`.
pub(crate) fn state_interp(s: &str) -> String {
    format!("interp_{s}")
}

/// The state continuity component between segments: `continuity_<s>`.
pub(crate) fn continuity(s: &str) -> String {
    format!("continuity_{s}")
}

/// A phase's time column in the timeseries table, the simulation table and a recording
/// (`<phase>.time`): the column a restart or a warm start lays the trajectory out by. Not
/// a path inside the phase's group, but spelled here for the same reason.
pub(crate) fn timeseries_time(phase: &str) -> String {
    format!("{phase}.time")
}
