//! The phase's expression quantities (`add_timeseries_output("q = 0.5 * v**2")`, and those
//! of its constraints and objective) on a simulated trajectory: the same compiled program
//! the transcription evaluates, at each simulated node, from the simulated states, the
//! controls the simulation used, the parameters, time and the ODE's outputs at that point.
//! It is a model of its own, so a quantity that is not finite marks its columns NaN
//! without stopping the integration.

use super::SegmentRhs;
use super::model::Source;
use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::phase::Phase;
use dymos_model::{DesignVar, Group, IndepVarComp, Objective, Problem};

/// Where an input of the quantities' program comes from at a simulated point.
#[derive(Debug, Clone, PartialEq)]
enum QSource {
    /// What an ODE input could be fed by (a state, control, parameter, time).
    Var(Source),
    /// An ODE output, evaluated at the point.
    Output(String),
    /// The phase's initial time.
    Initial,
    /// The phase's duration.
    Duration,
}

/// The quantities' model: inputs `xin.<name>`, outputs `exprs.<quantity>`.
pub(crate) struct SimQuantities {
    eval: Problem,
    inputs: Vec<(String, usize, QSource)>,
    /// The quantities, in evaluation order.
    pub names: Vec<String>,
}

impl<O: OdeSystem> Phase<O> {
    /// The model of the phase's quantities for simulation (`None` if it has none);
    /// `offsets` places each state in the integrated vector.
    pub(crate) fn sim_quantities(
        &self,
        offsets: &[(String, usize, usize)],
    ) -> Result<Option<SimQuantities>, DymosError> {
        let sig = self.ode.ode_signature();
        let Some(pp) = self.expression_program(&sig)? else {
            return Ok(None);
        };
        let control = |list: Vec<&String>, name: &str| {
            list.iter().enumerate().find_map(|(k, c)| {
                [
                    (c.to_string(), 0u8),
                    (format!("{c}_rate"), 1),
                    (format!("{c}_rate2"), 2),
                ]
                .into_iter()
                .find(|(n, _)| n == name)
                .map(|(_, order)| (k, order))
            })
        };
        let mut ivc = IndepVarComp::new();
        let mut inputs = Vec::new();
        for (name, size) in &pp.inputs {
            let n = name.as_str();
            let src = if n == "time" {
                QSource::Var(Source::Time)
            } else if n == "t_initial" {
                QSource::Initial
            } else if n == "t_duration" {
                QSource::Duration
            } else if let Some(s) = offsets.iter().find(|s| s.0 == n) {
                QSource::Var(Source::State(s.1))
            } else if let Some((k, o)) = control(self.controls.iter().map(|c| &c.0).collect(), n) {
                QSource::Var(Source::Control(k, o))
            } else if let Some((k, o)) =
                control(self.polynomial_controls.iter().map(|c| &c.0).collect(), n)
            {
                QSource::Var(Source::Polynomial(k, o))
            } else if self.params.iter().any(|p| p.0 == n) {
                QSource::Var(Source::Parameter(n.to_string()))
            } else {
                // The program reads only phase variables and ODE outputs.
                QSource::Output(n.to_string())
            };
            ivc.add_output(n, *size).val(&vec![1.0; *size]);
            inputs.push((name.clone(), *size, src));
        }
        if inputs.is_empty() {
            // A model needs a design variable; quantities that read nothing get a dummy.
            ivc.add_output("_", 1);
        }
        let mut g = Group::new();
        g.add_ivc("xin", ivc, &[]);
        g.add_explicit("exprs", pp.component(self, 1)?, &[]);
        for (name, _, _) in &inputs {
            g.connect(&format!("xin.{name}"), &format!("exprs.{name}"));
        }
        let mut eval = Problem::new(g);
        let first = inputs.first().map_or("_", |i| i.0.as_str());
        eval.add_design_var(&format!("xin.{first}"), DesignVar::new());
        let names: Vec<String> = pp.quantities(self).map(str::to_string).collect();
        let out = names.first().or(pp.outputs.first().map(|o| &o.0));
        if let Some(o) = out {
            eval.add_objective(&format!("exprs.{o}"), Objective::new());
        }
        eval.setup()?;
        Ok(Some(SimQuantities {
            eval,
            inputs,
            names,
        }))
    }
}

impl SegmentRhs<'_> {
    /// The quantities at the simulated point `(t, y)`, one value each.
    pub(crate) fn quantities(
        &self,
        q: &mut SimQuantities,
        t: f64,
        y: &[f64],
    ) -> Result<Vec<f64>, String> {
        if q.inputs.iter().any(|i| matches!(i.2, QSource::Output(_))) {
            let mut dy = vec![0.0; y.len()];
            self.eval(t, y, &mut dy)?;
        }
        let time = &self.data.time;
        let (t0, t1) = (time[0], time[time.len() - 1]);
        for (name, size, src) in &q.inputs {
            let v = match src {
                QSource::Var(s) => self.value(s, *size, t, y)?,
                QSource::Output(o) => self
                    .model
                    .borrow()
                    .eval
                    .get_val(&paths::ode_output(o))
                    .map_err(|e| e.to_string())?,
                QSource::Initial => vec![t0],
                QSource::Duration => vec![t1 - t0],
            };
            q.eval
                .set_val(&format!("xin.{name}"), &v)
                .map_err(|e| e.to_string())?;
        }
        q.eval.run_model().map_err(|e| e.to_string())?;
        q.names
            .iter()
            .map(|n| {
                q.eval
                    .get_val(&format!("exprs.{n}"))
                    .map(|v| v[0])
                    .map_err(|e| e.to_string())
            })
            .collect()
    }

    /// The quantities at each simulated node `(time[k], traj[k])`, as columns; a node
    /// where they cannot be evaluated (not finite) is NaN.
    pub(crate) fn quantities_along(
        &self,
        q: &mut SimQuantities,
        time: &[f64],
        traj: &[Vec<f64>],
    ) -> Vec<(String, Vec<f64>)> {
        let mut cols = vec![Vec::with_capacity(time.len()); q.names.len()];
        for (k, (t, y)) in time.iter().zip(traj).enumerate() {
            // The controls are interpolated within the segment holding the node.
            let seg = self
                .data
                .segments
                .iter()
                .find(|s| s.contains(&k))
                .cloned()
                .unwrap_or(0..self.data.time.len());
            let rhs = SegmentRhs { seg, ..*self };
            let v = rhs
                .quantities(q, *t, y)
                .unwrap_or_else(|_| vec![f64::NAN; q.names.len()]);
            for (c, x) in cols.iter_mut().zip(v) {
                c.push(x);
            }
        }
        q.names.iter().cloned().zip(cols).collect()
    }
}
