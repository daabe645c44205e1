//! A faulty ODE named: when a solve fails because the model could not be evaluated (an ODE
//! output NaN or infinite at some node, or a panic in the ODE's `compute`), the result
//! says which phase, which ODE variable, which node and at what time, as in
//! `phase 'phase0': ODE output 'vdot' is NaN at node 7 (t = 0.42 s)`.
//!
//! Nothing is added to the solve itself: an AD component already checks its outputs with
//! one `is_finite` scan per node and names the first bad one by its own node. After a
//! failed solve, [`locate`] maps that component node to the phase node (a Gauss-Lobatto
//! phase splits its nodes between two ODE instances) and, when the fault reproduces at
//! the returned point, reads the node's time there.

use crate::phase::PhaseLayout;
use crate::problem::OptimalControlProblem;
use dymos_model::{FaultKind, FaultVar, NodeFault};
use dymos_nlp::Nlp;
use std::fmt;

/// Where and how a phase's ODE failed to evaluate; see the module docs.
#[derive(Debug, Clone, PartialEq)]
pub struct OdeFault {
    /// The phase.
    pub phase: String,
    /// The ODE variable (an output, an input it received, a derivative) or the whole
    /// function (a panic).
    pub var: FaultVar,
    /// The phase node (0-based, in the order of the phase's timeseries).
    pub node: usize,
    /// What was wrong (NaN, an infinity, a panic with its message).
    pub kind: FaultKind,
    /// The node's time, when the fault reproduces at the returned point (else the point
    /// where it happened is not kept, and neither is its time).
    pub time: Option<f64>,
    /// The phase's time units.
    pub time_units: Option<String>,
}

impl fmt::Display for OdeFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (k, node) = (&self.kind, self.node);
        let at = match self.time {
            Some(t) => format!(
                "at node {node} (t = {} {})",
                short(t),
                self.time_units.as_deref().unwrap_or("s")
            ),
            None => format!("at node {node}"),
        };
        write!(f, "phase '{}': ", self.phase)?;
        match (&self.var, k) {
            (_, FaultKind::Panic(m)) => write!(f, "the ODE's compute panicked {at}: {m}"),
            (FaultVar::Output(n), _) => write!(f, "ODE output '{n}' is {k} {at}"),
            (FaultVar::Input(n), _) => write!(f, "ODE input '{n}' is {k} {at}"),
            (FaultVar::Derivative(o, i), _) => {
                write!(f, "the derivative of ODE output '{o}' by '{i}' is {k} {at}")
            }
            (FaultVar::SecondDerivative, _) => {
                write!(f, "a second derivative of the ODE is {k} {at}")
            }
            (FaultVar::Function, _) => write!(f, "the ODE is {k} {at}"),
        }
    }
}

/// `t` with six significant digits, without trailing zeros.
fn short(t: f64) -> String {
    let s = format!("{t:.5e}");
    let (m, e) = s.split_once('e').unwrap_or((&s, "0"));
    let v: f64 = format!("{m}e{e}").parse().unwrap_or(t);
    format!("{v}")
}

/// The ODE fault behind a failed solve whose backend said `message`: the fault at the
/// returned point when the model fails there (with the node's time), else the solve's
/// last evaluation failure (without it). `None` when no phase's ODE is at fault.
pub(super) fn locate(oc: &mut OptimalControlProblem, message: &str) -> Option<OdeFault> {
    let here = evaluate_here(oc).and_then(|m| NodeFault::find(&m));
    let (with_time, (path, fault)) = match here {
        Some(f) => (true, f),
        None => (false, NodeFault::find(message)?),
    };
    let (layout, node) = oc
        .layouts
        .iter()
        .find_map(|l| phase_node(l, &path, fault.node).map(|k| (l, k)))?;
    let phase = layout.name.clone();
    let time_units = layout.time_units.clone();
    let time = with_time
        .then(|| oc.timeseries(&phase, "time").ok()?.get(node).copied())
        .flatten();
    Some(OdeFault {
        phase,
        var: fault.var,
        node,
        kind: fault.kind,
        time,
        time_units,
    })
}

/// The phase node of node `k` of the component at `path`, when it is (inside) one of this
/// phase's ODE instances: `<..>.<phase>.<instance>[.<subsystem>..]`.
fn phase_node(l: &PhaseLayout, path: &str, k: usize) -> Option<usize> {
    let segs: Vec<&str> = path.split('.').collect();
    let name: Vec<&str> = l.name.split('.').collect();
    (0..segs.len().saturating_sub(name.len())).find_map(|i| {
        (segs[i..i + name.len()] == name[..])
            .then(|| l.ode_node(segs[i + name.len()], k))
            .flatten()
    })
}

/// Run the model at the problem's current point; the evaluation failure's message, if any.
fn evaluate_here(oc: &mut OptimalControlProblem) -> Option<String> {
    let mut nlp = oc.problem_mut().nlp().ok()?;
    let mut x = vec![0.0; nlp.n_vars()];
    nlp.initial_point(&mut x);
    nlp.objective(&x).err().map(|e| e.message)
}
