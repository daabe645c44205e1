//! What every transcription builds the same way, so that a method file holds only what
//! differs: time and the independent variables, controls, ODE input connections, state
//! design variables and continuity (`phase/states.rs`), time and parameter design
//! variables, and where a named quantity lives. Boundary and path constraints and the
//! objective are in `phase/constraints.rs`, the layout in `finish.rs`.

use crate::error::DymosError;
use crate::grid::GridData;
use crate::ode_system::{OdeSignature, OdeSystem};
use crate::paths;
use crate::phase::controls::control_default_values;
use crate::phase::states::state_default_values;
use crate::phase::{Phase, StateOptions};
use crate::transcription::{Passthrough, StateAssemble, TimeComp};
use dymos_model::{Constraint, DesignVar, Group, IndepVarComp, VarSpec};

/// Units of a rate: `units / time`. A unitless state takes its rate from any source
/// without conversion.
pub(crate) fn rate_units(units: &Option<String>, time: &Option<String>) -> Option<String> {
    match (units, time) {
        (Some(u), Some(t)) => Some(format!("({u})/({t})")),
        (None, _) => None,
        (Some(u), None) => Some(u.clone()),
    }
}

/// Units of a second rate: `units / time**2`.
pub(crate) fn rate2_units(units: &Option<String>, time: &Option<String>) -> Option<String> {
    match (units, time) {
        (Some(u), Some(t)) => Some(format!("({u})/({t})**2")),
        (None, _) => None,
        (Some(u), None) => Some(u.clone()),
    }
}

/// Flat source indices of a `size`-sized variable at the given positions.
pub(crate) fn flat(pos: impl IntoIterator<Item = usize>, size: usize) -> Vec<usize> {
    pos.into_iter()
        .flat_map(|p| (0..size).map(move |e| p * size + e))
        .collect()
}

/// The independent variable holding a state's design values: `states:<s>`, or
/// `free_states:<s>` when the initial value is connected (then `states:<s>` is assembled).
pub(crate) fn state_design_name(s: &str, o: &StateOptions) -> String {
    if o.input_initial {
        paths::free_state(s)
    } else {
        paths::state(s)
    }
}

fn with_units(v: &mut VarSpec, u: &Option<String>) {
    if let Some(u) = u {
        v.units(u);
    }
}

/// A phase being transcribed: the shared data and what has been built so far.
pub(crate) struct Build<'a, O: OdeSystem> {
    pub ph: &'a Phase<O>,
    pub sig: &'a OdeSignature,
    pub grid: GridData,
    pub n: usize,
    /// For every node, the index of its state design value.
    pub input_of_node: Vec<usize>,
    /// Adjacent node pairs `(last of a segment, first of the next)`.
    pub boundaries: Vec<(usize, usize)>,
    /// Whether every node's state values are in `state_all.<s>` (else `states:<s>`).
    pub state_all: bool,
    /// Whether the states between the design values are integrated (explicit shooting):
    /// then a state is read from `state_all` even where its design value is asked for, and
    /// is not a linear function of the design variables.
    pub integrated_states: bool,
    /// The number of design values per control (the grid's, unless the transcription
    /// places its control nodes itself).
    pub n_control_inputs: usize,
    pub g: Group,
    pub cons: Vec<(String, Constraint)>,
    pub dvs: Vec<(String, DesignVar)>,
}

impl<'a, O: OdeSystem> Build<'a, O> {
    pub fn new(
        ph: &'a Phase<O>,
        sig: &'a OdeSignature,
        grid: GridData,
        input_of_node: Vec<usize>,
        state_all: bool,
    ) -> Self {
        let n = grid.num_nodes();
        let seg = grid.node_segment();
        let boundaries = (1..n)
            .filter(|&k| seg[k] != seg[k - 1])
            .map(|k| (k - 1, k))
            .collect();
        let n_control_inputs = grid.num_control_inputs();
        Build {
            ph,
            sig,
            grid,
            n,
            input_of_node,
            boundaries,
            state_all,
            integrated_states: false,
            n_control_inputs,
            g: Group::new(),
            cons: Vec::new(),
            dvs: Vec::new(),
        }
    }

    pub fn err(&self, variable: &str, reason: String) -> DymosError {
        DymosError::Phase {
            phase: self.ph.name.clone(),
            variable: variable.into(),
            reason,
        }
    }

    pub fn grid_err(&self, e: crate::GridError) -> DymosError {
        DymosError::Grid {
            phase: self.ph.name.clone(),
            source: e,
        }
    }

    /// The independent variables (time, states, controls, parameters) and the time component.
    pub fn indep_and_time(&mut self) {
        let (ph, t) = (self.ph, &self.ph.time);
        let (n_si, n_ci) = (self.grid.num_state_inputs(), self.n_control_inputs);
        let mut ivc = IndepVarComp::new();
        if !t.input_initial {
            with_units(
                ivc.add_output(paths::T_INITIAL, 1).val(&[t.initial]),
                &t.units,
            );
        }
        // A balanced duration or parameter is an output of its balance (`balance.rs`).
        if !ph.balanced(paths::T_DURATION) {
            with_units(
                ivc.add_output(paths::T_DURATION, 1).val(&[t.duration]),
                &t.units,
            );
        }
        for (s, o) in &ph.states {
            let v = ivc.add_output(&self.design_name(s, o), n_si * o.size);
            with_units(v.val(&state_default_values(o, n_si)), &o.units);
        }
        for (c, o) in &ph.controls {
            let v = ivc.add_output(&paths::control(c), n_ci * o.size);
            with_units(v.val(&control_default_values(o, n_ci)), &o.units);
        }
        for (p, o) in ph
            .params
            .iter()
            .filter(|(p, o)| !o.connected && !ph.balanced(p))
        {
            let v = ivc.add_output(&paths::parameter(p), o.val.len());
            with_units(v.val(&o.val), &o.units);
        }
        self.g.add_ivc(paths::INDEP, ivc, &["*"]);
        if t.input_initial {
            let pass = Passthrough {
                size: 1,
                val: vec![t.initial],
                units: t.units.clone(),
                output: paths::T_INITIAL.into(),
            };
            self.g.add_explicit("tin", pass, &[paths::T_INITIAL]);
        }
        // States whose initial value is connected: `states:<s>` = [initial, free[1..]].
        for (s, o) in ph.states.iter().filter(|(_, o)| o.input_initial) {
            let out = paths::state(s);
            let asm = StateAssemble {
                n: n_si,
                size: o.size,
                units: o.units.clone(),
                free: state_design_name(s, o),
                out: out.clone(),
            };
            let free = state_design_name(s, o);
            self.g
                .add_explicit(&format!("sx_{s}"), asm, &[out.as_str(), free.as_str()]);
        }
        // Connected parameters pass through a component whose input is reachable from
        // outside the phase as `param_<p>.val`.
        for (p, o) in ph.params.iter().filter(|(_, o)| o.connected) {
            let out = paths::parameter(p);
            let pass = Passthrough {
                size: o.val.len(),
                val: o.val.clone(),
                units: o.units.clone(),
                output: out.clone(),
            };
            self.g
                .add_explicit(&format!("param_{p}"), pass, &[out.as_str()]);
        }
        self.g.add_explicit(
            "time",
            TimeComp {
                ptau: self.grid.node_ptau().to_vec(),
                dptau_dstau: self.grid.node_dptau_dstau(),
                units: t.units.clone(),
            },
            &["*"],
        );
    }

    /// Feed the ODE instance `ode` (evaluated at `nodes`) by name; `state_src` gives the
    /// source and indices of a state's values at those nodes.
    pub fn connect_ode_inputs(
        &mut self,
        ode: &str,
        nodes: &[usize],
        state_src: impl Fn(&str, &StateOptions) -> (String, Vec<usize>),
    ) {
        let ph = self.ph;
        let m = nodes.len();
        for inp in &self.sig.inputs {
            let is_static = inp.is_static;
            let inp = &inp.name;
            let tgt = format!("{ode}.{inp}");
            let feeds = |own: &str, targets: &Option<Vec<String>>| {
                targets.as_ref().map_or(own == inp, |t| t.contains(inp))
            };
            if let Some((s, o)) = ph.states.iter().find(|(s, o)| feeds(s, &o.targets)) {
                let (src, idx) = state_src(s, o);
                self.g.connect_indices(&src, &tgt, idx);
            } else if let Some((c, o)) = ph.controls.iter().find(|(c, o)| feeds(c, &o.targets)) {
                self.g.connect_indices(
                    &paths::control_value(c),
                    &tgt,
                    flat(nodes.iter().copied(), o.size),
                );
            } else if let Some((c, o)) = ph.controls.iter().find(|(c, o)| {
                o.rate_targets
                    .as_ref()
                    .map_or(inp == &format!("{c}_rate"), |t| t.contains(inp))
            }) {
                self.g.connect_indices(
                    &paths::control_rate(c),
                    &tgt,
                    flat(nodes.iter().copied(), o.size),
                );
            } else if let Some((c, o)) = ph
                .controls
                .iter()
                .find(|(c, _)| inp == &format!("{c}_rate2"))
            {
                self.g.connect_indices(
                    &paths::control_rate2(c),
                    &tgt,
                    flat(nodes.iter().copied(), o.size),
                );
            } else if let Some((src, sz)) = crate::phase::polynomial::ode_source(ph, inp) {
                self.g
                    .connect_indices(&src, &tgt, flat(nodes.iter().copied(), sz));
            } else if let Some((p, o)) = ph.params.iter().find(|(p, o)| feeds(p, &o.targets)) {
                // A static input (no node dimension) takes the value once.
                let sz = o.val.len();
                let copies = if is_static { 1 } else { m };
                self.g.connect_indices(
                    &paths::parameter(p),
                    &tgt,
                    (0..copies).flat_map(|_| 0..sz).collect(),
                );
            } else if inp == &ph.time.target {
                self.g.connect_indices(paths::TIME, &tgt, nodes.to_vec());
            }
        }
    }

    /// Connect a state's rate source `rs` (of `size`) at every node to `dst`: an ODE
    /// output, another state (its every-node values at `state(rs)`), a control, a
    /// parameter (the same value at every node) or time. For the transcriptions whose rates
    /// are taken at every node in order (Birkhoff, Picard shooting).
    pub fn connect_rate_at_every_node(
        &mut self,
        rs: &str,
        size: usize,
        state: impl Fn(&str) -> String,
        dst: &str,
    ) {
        let ph = self.ph;
        if self.sig.output(rs).is_some() {
            self.g.connect(&paths::ode_output(rs), dst);
        } else if ph.states.iter().any(|(m, _)| m == rs) {
            self.g.connect(&state(rs), dst);
        } else if ph.controls.iter().any(|(m, _)| m == rs) {
            self.g.connect(&paths::control_value(rs), dst);
        } else if ph.params.iter().any(|(m, _)| m == rs) {
            let idx = (0..self.n).flat_map(|_| 0..size).collect();
            self.g.connect_indices(&paths::parameter(rs), dst, idx);
        } else {
            self.g.connect(paths::TIME, dst);
        }
    }

    /// Initial time, duration and optimized parameters as design variables.
    pub fn time_and_parameter_dvs(&mut self) {
        let (ph, t) = (self.ph, &self.ph.time);
        if !t.fix_initial && !t.input_initial {
            self.dvs.push((
                paths::T_INITIAL.into(),
                DesignVar::new()
                    .bounds(t.initial_bounds.0, t.initial_bounds.1)
                    .refs(t.initial_ref0, t.initial_ref),
            ));
        }
        if !t.fix_duration && !ph.balanced(paths::T_DURATION) {
            self.dvs.push((
                paths::T_DURATION.into(),
                DesignVar::new()
                    .bounds(t.duration_bounds.0, t.duration_bounds.1)
                    .refs(t.duration_ref0, t.duration_ref),
            ));
        }
        for (p, o) in &ph.params {
            if o.opt && !o.connected && !ph.balanced(p) {
                self.dvs.push((paths::parameter(p), o.design_var()));
            }
        }
    }

    /// Where a named quantity lives at a node: (path, flat indices). States at their
    /// design values when `design` (or when the phase keeps no all-node states).
    pub fn locate(
        &self,
        name: &str,
        node: usize,
        index: Option<usize>,
        design: bool,
    ) -> Result<(String, Vec<usize>), DymosError> {
        let pick = |size: usize, base: usize| -> Result<Vec<usize>, DymosError> {
            match index {
                Some(i) if i >= size => {
                    Err(self.err(name, format!("index {i} is out of range for size {size}")))
                }
                Some(i) => Ok(vec![base * size + i]),
                None => Ok((0..size).map(|e| base * size + e).collect()),
            }
        };
        let ph = self.ph;
        if name == "time" {
            // Time is a scalar: an index other than 0 is refused, not ignored.
            return Ok((paths::TIME.into(), pick(1, node)?));
        }
        if let Some((s, o)) = ph.states.iter().find(|(s, _)| s == name) {
            return if (design && !self.integrated_states) || !self.state_all {
                Ok((paths::state(s), pick(o.size, self.input_of_node[node])?))
            } else {
                Ok((paths::state_all(s), pick(o.size, node)?))
            };
        }
        if let Some((c, o)) = ph.controls.iter().find(|(c, _)| c == name) {
            return Ok((paths::control_value(c), pick(o.size, node)?));
        }
        for (suffix, out, prefix) in [("_rate", "u_rate", "ci_"), ("_rate2", "u_rate2", "ci2_")] {
            if let Some((c, o)) = ph
                .controls
                .iter()
                .find(|(c, _)| name == format!("{c}{suffix}"))
            {
                return Ok((format!("{prefix}{c}.{out}"), pick(o.size, node)?));
            }
        }
        if let Some((path, size)) = crate::phase::polynomial::locate(ph, name) {
            return Ok((path, pick(size, node)?));
        }
        // A parameter is one value for the whole phase, whatever the node.
        if let Some((p, o)) = ph.params.iter().find(|(p, _)| p == name) {
            return Ok((paths::parameter(p), pick(o.val.len(), 0)?));
        }
        if let Some(v) = self.sig.output(name) {
            return Ok((paths::ode_output(&v.name), pick(v.size, node)?));
        }
        if ph.exprs.defines(name) {
            let path = format!("{}.{name}", crate::phase::expression_nodes::COMPONENT);
            return Ok((path, pick(1, node)?));
        }
        Err(self.unknown_name(name))
    }
}
