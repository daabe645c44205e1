//! A phase's ODE at one point in time, as a small model: what explicit simulation calls.

use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::phase::Phase;
use dymos_model::units::conversion;
use dymos_model::{DesignVar, Group, IndepVarComp, Objective, Problem};

/// Where an ODE input's value comes from during a simulation.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Source {
    /// Entries `offset..offset + size` of the integrated state vector.
    State(usize),
    /// A control (0), its rate (1) or second rate (2), by control index.
    Control(usize, u8),
    /// A parameter (its value is read from the solved problem).
    Parameter(String),
    /// A polynomial control (0), its rate (1) or second rate (2), by polynomial index.
    Polynomial(usize, u8),
    /// Time.
    Time,
}

/// A state's rate during a simulation.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Rate {
    /// An ODE output, times a unit factor to (state units)/(time units).
    Output(String, f64),
    /// Another state's entries (offset).
    State(usize),
    /// A control's values.
    Control(usize),
    /// A polynomial control's values.
    Polynomial(usize),
    /// A parameter's value (read from the solved problem).
    Parameter(String),
    /// Time.
    Time,
}

/// The ODE of a phase at one node, and how the phase's variables feed it.
pub struct SimModel {
    pub(crate) eval: Problem,
    /// ODE inputs: name, size, source.
    pub(crate) inputs: Vec<(String, usize, Source)>,
    /// States: name, size, offset, rate.
    pub(crate) states: Vec<(String, usize, usize, Rate)>,
    /// Controls: name, size.
    pub(crate) controls: Vec<(String, usize)>,
    /// Polynomial controls: name, size.
    pub(crate) polynomials: Vec<(String, usize)>,
    /// The phase's expression quantities, evaluated at the simulated nodes.
    pub(crate) quantities: Option<super::quantities::SimQuantities>,
    /// Per entry of `inputs`: its path in `eval` (`in.<name>`), built once rather than at
    /// every right-hand-side evaluation.
    pub(crate) input_paths: Vec<String>,
    /// Per entry of `states`: the path of the ODE output its rate is read from, if any.
    pub(crate) rate_paths: Vec<Option<String>>,
}

impl<O: OdeSystem> Phase<O> {
    /// The phase's ODE at one node with its variables mapped, for simulation.
    pub(crate) fn sim_model(&self) -> Result<SimModel, DymosError> {
        let sig = self.ode.ode_signature();
        let err = |variable: &str, reason: String| DymosError::Phase {
            phase: self.name.clone(),
            variable: variable.into(),
            reason,
        };
        let mut offset = 0;
        let mut offsets = Vec::new();
        for (s, o) in &self.states {
            offsets.push((s.clone(), offset, o.size));
            offset += o.size;
        }
        let feeds = |own: &str, targets: &Option<Vec<String>>, inp: &str| {
            targets
                .as_ref()
                .map_or(own == inp, |t| t.iter().any(|x| x == inp))
        };
        let mut ivc = IndepVarComp::new();
        let mut inputs = Vec::new();
        for v in &sig.inputs {
            let inp = v.name.as_str();
            let (src, units) = if let Some(k) = self
                .states
                .iter()
                .position(|(s, o)| feeds(s, &o.targets, inp))
            {
                (Source::State(offsets[k].1), self.states[k].1.units.clone())
            } else if let Some(k) = self
                .controls
                .iter()
                .position(|(c, o)| feeds(c, &o.targets, inp))
            {
                (Source::Control(k, 0), self.controls[k].1.units.clone())
            } else if let Some(k) = self.controls.iter().position(|(c, o)| {
                o.rate_targets
                    .as_ref()
                    .map_or(inp == format!("{c}_rate"), |t| t.iter().any(|x| x == inp))
            }) {
                let u = self.layout_rate_units(&self.controls[k].1.units, "");
                (Source::Control(k, 1), u)
            } else if let Some(k) = self
                .controls
                .iter()
                .position(|(c, _)| inp == format!("{c}_rate2"))
            {
                let u = self.layout_rate_units(&self.controls[k].1.units, "**2");
                (Source::Control(k, 2), u)
            } else if let Some((p, o)) = self.params.iter().find(|(p, o)| feeds(p, &o.targets, inp))
            {
                (Source::Parameter(p.clone()), o.units.clone())
            } else if let Some((k, order, u)) = self.polynomial_sim_source(inp) {
                (Source::Polynomial(k, order), u)
            } else if inp == self.time.target {
                (Source::Time, self.time.units.clone())
            } else {
                return Err(err(
                    inp,
                    "is an ODE input fed by nothing; add a parameter of that name".into(),
                ));
            };
            let out = ivc.add_output(inp, v.size).val(&[1.0]);
            if let Some(u) = &units {
                out.units(u);
            }
            inputs.push((inp.to_string(), v.size, src));
        }
        let mut g = Group::new();
        g.add_ivc("in", ivc, &[]);
        self.ode.add_instance(&mut g, paths::RHS, 1);
        for (inp, _, _) in &inputs {
            g.connect(&format!("in.{inp}"), &paths::ode_output(inp));
        }
        let mut eval = Problem::new(g);
        for (inp, _, _) in &inputs {
            eval.add_design_var(&format!("in.{inp}"), DesignVar::new());
        }
        let first = sig
            .outputs
            .first()
            .ok_or_else(|| err("ODE", "has no outputs".into()))?;
        eval.add_objective(&paths::ode_output(&first.name), Objective::new());
        if inputs.is_empty() {
            return Err(err(
                "ODE",
                "has no inputs; a simulation needs the ODE to read something".into(),
            ));
        }
        eval.setup()?;
        let mut states = Vec::new();
        for (k, (s, o)) in self.states.iter().enumerate() {
            let rs = &o.rate_source;
            let rate = if let Some(v) = sig.output(rs) {
                let want = self.layout_rate_units(&o.units, "");
                let f = conversion(v.units.as_deref(), want.as_deref())
                    .map(|c| c.0)
                    .unwrap_or(1.0);
                Rate::Output(rs.clone(), f)
            } else if let Some(m) = offsets.iter().find(|x| &x.0 == rs) {
                Rate::State(m.1)
            } else if let Some(c) = self.controls.iter().position(|(c, _)| c == rs) {
                Rate::Control(c)
            } else if let Some(c) = self.polynomial_controls.iter().position(|(c, _)| c == rs) {
                Rate::Polynomial(c)
            } else if self.params.iter().any(|(p, _)| p == rs) {
                Rate::Parameter(rs.clone())
            } else {
                Rate::Time
            };
            states.push((s.clone(), o.size, offsets[k].1, rate));
        }
        let input_paths = inputs.iter().map(|i| format!("in.{}", i.0)).collect();
        let rate_paths = states
            .iter()
            .map(|s| match &s.3 {
                Rate::Output(o, _) => Some(paths::ode_output(o)),
                _ => None,
            })
            .collect();
        Ok(SimModel {
            eval,
            inputs,
            input_paths,
            rate_paths,
            quantities: self.sim_quantities(&offsets)?,
            states,
            controls: self
                .controls
                .iter()
                .map(|(c, o)| (c.clone(), o.size))
                .collect(),
            polynomials: self
                .polynomial_controls
                .iter()
                .map(|(c, o)| (c.clone(), o.size))
                .collect(),
        })
    }

    /// The polynomial control (index, derivative order, units) feeding the ODE input `inp`.
    fn polynomial_sim_source(&self, inp: &str) -> Option<(usize, u8, Option<String>)> {
        let hit = |t: &Option<Vec<String>>, own: String| {
            t.as_ref()
                .map_or(own == inp, |t| t.iter().any(|x| x == inp))
        };
        self.polynomial_controls
            .iter()
            .enumerate()
            .find_map(|(k, (c, o))| {
                if hit(&o.targets, c.clone()) {
                    Some((k, 0, o.units.clone()))
                } else if hit(&o.rate_targets, format!("{c}_rate")) {
                    Some((k, 1, self.layout_rate_units(&o.units, "")))
                } else if hit(&o.rate2_targets, format!("{c}_rate2")) {
                    Some((k, 2, self.layout_rate_units(&o.units, "**2")))
                } else {
                    None
                }
            })
    }

    fn layout_rate_units(&self, u: &Option<String>, power: &str) -> Option<String> {
        match (u, &self.time.units) {
            (Some(u), Some(t)) => Some(format!("({u})/({t}){power}")),
            (u, _) => u.clone(),
        }
    }
}
