//! Where a transcribed phase keeps its values: for initial guesses and the timeseries.

use crate::paths;

/// How a phase's variables map onto nodes (names relative to the problem's root).
#[derive(Debug, Clone)]
pub struct PhaseLayout {
    /// The phase's name (and group path).
    pub name: String,
    /// Phase tau of every node.
    pub ptau: Vec<f64>,
    /// For every node, the index of its state design value.
    pub state_input_of_node: Vec<usize>,
    /// Number of state design values per state.
    pub n_state_inputs: usize,
    /// The phase tau of every state design value (where a guess is sampled): the first node
    /// mapped to it, except where the transcription places it (Picard shooting backward:
    /// the last node).
    pub(crate) state_input_ptau: Vec<f64>,
    /// For every control design value, a node where it sits.
    pub control_input_node: Vec<usize>,
    /// For every control design value, its phase tau (where a guess is sampled; explicit
    /// shooting's control nodes are not nodes of the grid).
    pub(crate) control_input_ptau: Vec<f64>,
    /// Whether the states are integrated between their design values (explicit shooting):
    /// a state's value at a node is then always read from `state_all`.
    pub(crate) integrated_states: bool,
    /// States: (name, size, units).
    pub states: Vec<(String, usize, Option<String>)>,
    /// Controls: (name, size, units).
    pub controls: Vec<(String, usize, Option<String>)>,
    /// ODE outputs: (name, size, units), available at every node.
    pub outputs: Vec<(String, usize, Option<String>)>,
    /// Parameters: (name, size).
    pub params: Vec<(String, usize)>,
    /// Polynomial controls (name, size, units, the phase tau of their design values).
    pub(crate) polynomial_controls: Vec<super::PolyLayout>,
    /// Quantities given as `name = expression` (name, units), one value per node.
    pub expressions: Vec<(String, Option<String>)>,
    /// Guesses set on the phase (applied once when the problem is set up).
    pub(crate) guesses: Vec<(String, crate::guess::Guess)>,
    /// Initial time and duration guessed on the phase.
    pub(crate) time_guess: Option<(f64, f64)>,
    /// Units of time.
    pub time_units: Option<String>,
    /// Whether every node's state values are in `state_all.<s>` (Gauss-Lobatto).
    pub state_all: bool,
    /// States whose initial / final values are fixed: (name, fix_initial, fix_final).
    pub fixed_states: Vec<(String, bool, bool)>,
    /// Time: (fix_initial, fix_duration).
    pub fixed_time: (bool, bool),
    /// States (and `time`) whose initial value comes from a connection.
    pub input_initial: Vec<String>,
    /// The segment of every node.
    pub node_segment: Vec<usize>,
    /// Parameters' units and roles, in the order of `params`.
    pub(crate) param_details: Vec<ParamLayout>,
    /// The ODE instances that do not span every node in order (Gauss-Lobatto's `rhs_disc`
    /// and `rhs_col`), with the phase node of each of their nodes; empty when one instance
    /// `rhs` evaluates every node (Radau). Names the phase node of an ODE fault.
    pub(crate) ode_nodes: Vec<(&'static str, Vec<usize>)>,
    /// States solved inside each segment by Newton (`solve_segments`): their design values
    /// (and guesses) are in `free_states:<s>`, their solved values in `states:<s>`.
    pub(crate) solved_states: Vec<String>,
}

/// What the timeseries and linkages need to know of a parameter.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct ParamLayout {
    pub name: String,
    pub size: usize,
    pub units: Option<String>,
    /// The optimizer can move it (optimized, or connected to a value that may be).
    pub free: bool,
    /// A column of the timeseries (`include_timeseries`).
    pub in_timeseries: bool,
}

impl PhaseLayout {
    /// The independent variable holding a state's design values and guesses:
    /// `free_states` when its initial value is connected or it is solved by Newton
    /// (then `states:<s>` is computed from it), else `states`.
    pub(crate) fn state_design_var(&self, name: &str) -> &'static str {
        let is = |v: &[String]| v.iter().any(|s| s == name);
        if is(&self.input_initial) || is(&self.solved_states) {
            "free_states"
        } else {
            "states"
        }
    }

    /// Size per node of a timeseries variable.
    pub fn size_of(&self, name: &str) -> Option<usize> {
        if name == "time" {
            return Some(1);
        }
        let find = |v: &[(String, usize, Option<String>)], n: &str| {
            v.iter().find(|x| x.0 == n).map(|x| x.1)
        };
        find(&self.states, name)
            .or_else(|| find(&self.controls, name))
            .or_else(|| find(&self.outputs, name))
            .or_else(|| self.polynomial(name).map(|p| p.1))
            .or_else(|| {
                let base = name.strip_suffix("_rate2").or(name.strip_suffix("_rate"))?;
                find(&self.controls, base)
            })
            .or_else(|| self.param(name).map(|p| p.size))
            .or_else(|| self.expression(name).map(|_| 1))
    }

    /// A quantity given as `name = expression`, with its units.
    pub(crate) fn expression(&self, name: &str) -> Option<&(String, Option<String>)> {
        self.expressions.iter().find(|e| e.0 == name)
    }

    /// Whether a variable is a linear function of the design values (time, a state, a
    /// control or a parameter; not a control rate or an ODE output).
    pub(crate) fn is_linear_var(&self, name: &str) -> bool {
        name == "time"
            || (!self.integrated_states && self.states.iter().any(|s| s.0 == name))
            || self.controls.iter().any(|c| c.0 == name)
            || self.param(name).is_some()
    }

    /// A parameter of the phase.
    pub(crate) fn param(&self, name: &str) -> Option<&ParamLayout> {
        self.param_details.iter().find(|p| p.name == name)
    }

    /// The model path (relative to the phase) and flat indices of a timeseries variable at
    /// one node, or at every node when `node` is `None`. States are read from their design
    /// values at a node, and from all-node values (Gauss-Lobatto) for the whole timeseries.
    pub fn locate(&self, name: &str, node: Option<usize>) -> Option<(String, Vec<usize>)> {
        let n = self.ptau.len();
        let size = self.size_of(name)?;
        let nodes: Vec<usize> = match node {
            Some(k) if k < n => vec![k],
            Some(_) => return None,
            None => (0..n).collect(),
        };
        let flat = |pos: &[usize]| -> Vec<usize> {
            pos.iter()
                .flat_map(|&p| (0..size).map(move |e| p * size + e))
                .collect()
        };
        if name == "time" {
            return Some((paths::TIME.into(), nodes));
        }
        if self.states.iter().any(|s| s.0 == name) {
            if (node.is_none() && self.state_all) || self.integrated_states {
                return Some((paths::state_all(name), flat(&nodes)));
            }
            let pos: Vec<usize> = nodes.iter().map(|&k| self.state_input_of_node[k]).collect();
            return Some((paths::state(name), flat(&pos)));
        }
        if self.controls.iter().any(|c| c.0 == name) {
            return Some((paths::control_value(name), flat(&nodes)));
        }
        if let Some((path, _)) = self.polynomial(name) {
            return Some((path, flat(&nodes)));
        }
        if let Some(c) = name.strip_suffix("_rate2")
            && self.controls.iter().any(|x| x.0 == c)
        {
            return Some((paths::control_rate2(c), flat(&nodes)));
        }
        if let Some(c) = name.strip_suffix("_rate")
            && self.controls.iter().any(|x| x.0 == c)
        {
            return Some((paths::control_rate(c), flat(&nodes)));
        }
        if self.expression(name).is_some() {
            let path = format!("{}.{name}", super::expression_nodes::COMPONENT);
            return Some((path, nodes));
        }
        if self.outputs.iter().all(|o| o.0 != name) && self.param(name).is_some() {
            // One value, repeated at every node asked for.
            let idx = nodes.iter().flat_map(|_| 0..size).collect();
            return Some((paths::parameter(name), idx));
        }
        Some((paths::ode_output(name), flat(&nodes)))
    }

    /// Whether a variable's value at the first (`initial`) or last node is fixed.
    pub(crate) fn is_fixed(&self, name: &str, initial: bool) -> bool {
        if initial && self.input_initial.iter().any(|s| s == name) {
            return false;
        }
        if name == "time" {
            let (fi, fd) = self.fixed_time;
            return if initial { fi } else { fi && fd };
        }
        if let Some(p) = self.param(name) {
            return !p.free;
        }
        self.fixed_states
            .iter()
            .any(|(s, a, b)| s == name && if initial { *a } else { *b })
    }

    /// Units of a timeseries variable (`time`, a state, control, control rate or second
    /// rate, an ODE output or a parameter); `None` when unitless or unknown.
    pub fn units_of(&self, name: &str) -> Option<String> {
        let per = |u: &Option<String>, p: &str| match (u, &self.time_units) {
            (Some(u), Some(t)) => Some(format!("{u}/{t}{p}")),
            (u, _) => u.clone(),
        };
        if name == "time" {
            return self.time_units.clone();
        }
        let var = |v: &[(String, usize, Option<String>)]| {
            v.iter().find(|x| x.0 == name).map(|x| x.2.clone())
        };
        if let Some(u) = var(&self.states).or_else(|| var(&self.controls)) {
            return u;
        }
        let polys = self
            .polynomial_controls
            .iter()
            .map(|p| (p.name.clone(), p.size, p.units.clone()));
        let all: Vec<_> = self.controls.iter().cloned().chain(polys).collect();
        if let Some(p) = self.polynomial_controls.iter().find(|p| p.name == name) {
            return p.units.clone();
        }
        for (c, _, u) in &all {
            if name == format!("{c}_rate") {
                return per(u, "");
            }
            if name == format!("{c}_rate2") {
                return per(u, "**2");
            }
        }
        if let Some(e) = self.expression(name) {
            return e.1.clone();
        }
        var(&self.outputs)
            .flatten()
            .or_else(|| self.param(name).and_then(|p| p.units.clone()))
    }

    /// The phase node of node `k` of the ODE instance `instance` (`rhs`, `rhs_disc`,
    /// `rhs_col`); `None` for another name or a node out of range.
    pub(crate) fn ode_node(&self, instance: &str, k: usize) -> Option<usize> {
        if instance == paths::RHS && self.ode_nodes.is_empty() {
            return (k < self.ptau.len()).then_some(k);
        }
        let (_, nodes) = self.ode_nodes.iter().find(|(n, _)| *n == instance)?;
        nodes.get(k).copied()
    }

    /// The model path of a variable of this phase.
    pub(crate) fn path(&self, local: &str) -> String {
        format!("{}.{}", self.name, local)
    }
}
