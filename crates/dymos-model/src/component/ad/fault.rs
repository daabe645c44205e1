//! Where an [`AdComponent`](super::AdComponent)'s evaluation failed: the variable, the
//! node and what was wrong (a NaN or an infinity, or a panic of the user's `compute`).
//!
//! The component reports a fault as the message of its [`EvalError`](dymos_nlp::EvalError)
//! (the model prefixes it with `component '<path>': `), since evaluation errors travel as
//! text through the model and the solver backends. [`NodeFault::find`] reads that text
//! back, so that a caller who knows which nodes a component spans (a phase's ODE) can name
//! the phase node and its time. The text is written and read only here.

use std::fmt;

/// What was wrong at the node.
#[derive(Debug, Clone, PartialEq)]
pub enum FaultKind {
    /// A value is NaN.
    NaN,
    /// A value is `+inf` or `-inf` (the sign kept).
    Infinite(f64),
    /// The user's function panicked there (the panic's message).
    Panic(String),
}

impl FaultKind {
    /// The kind of a non-finite value `v`.
    pub fn of(v: f64) -> Self {
        if v.is_nan() {
            FaultKind::NaN
        } else {
            FaultKind::Infinite(v)
        }
    }
}

/// Which variable the fault is in.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FaultVar {
    /// An output of the function (its value).
    Output(String),
    /// An input, as the function received it (computed upstream).
    Input(String),
    /// The first derivative `d output / d input`.
    Derivative(String, String),
    /// A second derivative (the weighted Hessian of the node).
    SecondDerivative,
    /// No one variable: the function panicked.
    Function,
}

/// The first fault of one evaluation of a vectorized AD component: `node` is the
/// component's own node index (0-based).
#[derive(Debug, Clone, PartialEq)]
pub struct NodeFault {
    /// The variable.
    pub var: FaultVar,
    /// The component's node.
    pub node: usize,
    /// What was wrong.
    pub kind: FaultKind,
}

/// The marker after which a component's path is written in a model's evaluation message.
const COMPONENT: &str = "component '";

impl NodeFault {
    /// The fault in an evaluation message of the model (`... component '<path>': <fault>`),
    /// with the component's path; `None` when the message holds no node fault.
    pub fn find(message: &str) -> Option<(String, NodeFault)> {
        let start = message.rfind(COMPONENT)? + COMPONENT.len();
        let rest = &message[start..];
        let (path, rest) = rest.split_once("': ")?;
        Some((path.to_string(), Self::parse(rest)?))
    }

    /// Read the text [`Display`](fmt::Display) writes.
    fn parse(s: &str) -> Option<NodeFault> {
        let word = |w: &str| -> Option<String> {
            let rest = s.strip_prefix(w)?.strip_prefix('\'')?;
            Some(rest.split_once('\'')?.0.to_string())
        };
        if let Some(rest) = s.strip_prefix("panicked at node ") {
            let (node, msg) = rest.split_once(": ")?;
            return Some(NodeFault {
                var: FaultVar::Function,
                node: node.parse().ok()?,
                kind: FaultKind::Panic(msg.to_string()),
            });
        }
        let var = if let Some(n) = word("output ") {
            FaultVar::Output(n)
        } else if let Some(n) = word("input ") {
            FaultVar::Input(n)
        } else if let Some(rest) = s.strip_prefix("derivative d '") {
            let (of, rest) = rest.split_once("'/d '")?;
            FaultVar::Derivative(of.into(), rest.split_once('\'')?.0.into())
        } else if s.starts_with("second derivative ") {
            FaultVar::SecondDerivative
        } else {
            return None;
        };
        let (_, tail) = s.split_once(" is ")?;
        let (what, node) = tail.split_once(" at node ")?;
        let kind = match what {
            "NaN" => FaultKind::NaN,
            "inf" => FaultKind::Infinite(f64::INFINITY),
            "-inf" => FaultKind::Infinite(f64::NEG_INFINITY),
            _ => return None,
        };
        let node = node.split(|c: char| !c.is_ascii_digit()).next()?;
        Some(NodeFault {
            var,
            node: node.parse().ok()?,
            kind,
        })
    }
}

impl fmt::Display for FaultKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            FaultKind::NaN => f.write_str("NaN"),
            FaultKind::Infinite(v) if *v < 0.0 => f.write_str("-inf"),
            FaultKind::Infinite(_) => f.write_str("inf"),
            FaultKind::Panic(m) => write!(f, "a panic ({m})"),
        }
    }
}

impl fmt::Display for NodeFault {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let (k, node) = (&self.kind, self.node);
        match (&self.var, k) {
            (_, FaultKind::Panic(m)) => write!(f, "panicked at node {node}: {m}"),
            (FaultVar::Output(n), _) => write!(f, "output '{n}' is {k} at node {node}"),
            (FaultVar::Input(n), _) => write!(f, "input '{n}' is {k} at node {node}"),
            (FaultVar::Derivative(o, i), _) => {
                write!(f, "derivative d '{o}'/d '{i}' is {k} at node {node}")
            }
            (FaultVar::SecondDerivative, _) => {
                write!(f, "second derivative is {k} at node {node}")
            }
            (FaultVar::Function, _) => write!(f, "the function is {k} at node {node}"),
        }
    }
}

/// Run `f` (a loop over the nodes that stores the node it is at in `node`), turning a panic
/// into the fault of that node. Costs nothing unless `f` panics.
pub(super) fn catch_node<T>(
    node: &std::cell::Cell<usize>,
    f: impl FnOnce() -> Result<T, NodeFault>,
) -> Result<T, NodeFault> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(p) => {
            let msg = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".into());
            Err(NodeFault {
                var: FaultVar::Function,
                node: node.get(),
                kind: FaultKind::Panic(msg),
            })
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_fault_reads_back_from_the_models_message() {
        let faults = [
            NodeFault {
                var: FaultVar::Output("vdot".into()),
                node: 7,
                kind: FaultKind::NaN,
            },
            NodeFault {
                var: FaultVar::Input("v".into()),
                node: 0,
                kind: FaultKind::Infinite(f64::NEG_INFINITY),
            },
            NodeFault {
                var: FaultVar::Derivative("xdot".into(), "theta".into()),
                node: 12,
                kind: FaultKind::Infinite(f64::INFINITY),
            },
            NodeFault {
                var: FaultVar::SecondDerivative,
                node: 3,
                kind: FaultKind::NaN,
            },
            NodeFault {
                var: FaultVar::Function,
                node: 4,
                kind: FaultKind::Panic("index out of bounds: it's 'x': 3".into()),
            },
        ];
        for fault in faults {
            let msg = format!(
                "Invalid number; last evaluation failure: component 'traj.go.rhs': {fault}"
            );
            assert_eq!(
                NodeFault::find(&msg),
                Some(("traj.go.rhs".to_string(), fault.clone())),
                "{msg}"
            );
        }
        assert_eq!(NodeFault::find("component 'a.b': singular matrix"), None);
        assert_eq!(NodeFault::find("no component here"), None);
    }
}
