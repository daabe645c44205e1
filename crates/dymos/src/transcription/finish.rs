//! The end of every transcription: the objective, and the layout that tells the
//! timeseries, guesses, simulation and refinement where the phase keeps its values.

use super::Transcribed;
use super::build::Build;
use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::phase::PhaseLayout;

impl<O: OdeSystem> Build<'_, O> {
    /// The finished phase.
    pub fn finish(self) -> Result<Transcribed, DymosError> {
        let objective = self.objective()?;
        let ph = self.ph;
        let (cdisc, cmap) = (
            self.grid.control_disc_indices(),
            self.grid.control_input_map(),
        );
        // The first control node of each control input, in one pass over the map (a
        // search per input was quadratic in the number of segments).
        let mut first = vec![None; self.grid.num_control_inputs()];
        for (p, &m) in cmap.iter().enumerate() {
            if let Some(slot @ None) = first.get_mut(m) {
                *slot = Some(cdisc[p]);
            }
        }
        let control_input_node = first
            .into_iter()
            .collect::<Option<Vec<usize>>>()
            .ok_or_else(|| self.err("controls", "a control input has no node".into()))?;
        let control_input_ptau = control_input_node
            .iter()
            .map(|&k| self.grid.node_ptau()[k])
            .collect();
        let solved_states = ph
            .states
            .iter()
            .filter(|(_, o)| self.solved(o).is_on())
            .map(|(s, _)| s.clone())
            .collect();
        let mut state_input_node = vec![0usize; self.grid.num_state_inputs()];
        for (node, &k) in self.input_of_node.iter().enumerate().rev() {
            if let Some(slot) = state_input_node.get_mut(k) {
                *slot = node;
            }
        }
        let state_input_ptau = state_input_node
            .iter()
            .map(|&k| self.grid.node_ptau()[k])
            .collect();
        let layout = PhaseLayout {
            control_input_ptau,
            state_input_ptau,
            integrated_states: self.integrated_states,
            name: ph.name.clone(),
            ptau: self.grid.node_ptau().to_vec(),
            state_input_of_node: self.input_of_node,
            n_state_inputs: self.grid.num_state_inputs(),
            control_input_node,
            states: ph
                .states
                .iter()
                .map(|(s, o)| (s.clone(), o.size, o.units.clone()))
                .collect(),
            controls: ph
                .controls
                .iter()
                .map(|(c, o)| (c.clone(), o.size, o.units.clone()))
                .collect(),
            outputs: self
                .sig
                .outputs
                .iter()
                .map(|v| (v.name.clone(), v.size, v.units.clone()))
                .collect(),
            params: ph
                .params
                .iter()
                .map(|(p, o)| (p.clone(), o.val.len()))
                .collect(),
            polynomial_controls: crate::phase::polynomial::layouts(ph),
            expressions: ph.exprs.quantities(),
            guesses: ph.guesses.clone(),
            time_guess: ph.time_guess,
            param_details: ph
                .params
                .iter()
                .map(|(p, o)| crate::phase::layout::ParamLayout {
                    name: p.clone(),
                    size: o.val.len(),
                    units: o.units.clone(),
                    free: o.opt || o.connected,
                    in_timeseries: o.include_timeseries,
                })
                .collect(),
            time_units: ph.time.units.clone(),
            state_all: self.state_all,
            fixed_states: ph
                .states
                .iter()
                .map(|(s, o)| (s.clone(), o.all_fixed(true), o.all_fixed(false)))
                .collect(),
            fixed_time: (ph.time.fix_initial, ph.time.fix_duration),
            node_segment: self.grid.node_segment().to_vec(),
            ode_nodes: if self.state_all {
                vec![
                    (paths::RHS_DISC, self.grid.state_disc_indices().to_vec()),
                    (paths::RHS_COL, self.grid.col_indices().to_vec()),
                ]
            } else {
                Vec::new()
            },
            input_initial: ph
                .states
                .iter()
                .filter(|(_, o)| o.input_initial)
                .map(|(s, _)| s.clone())
                .chain(ph.time.input_initial.then(|| "time".to_string()))
                .collect(),
            solved_states,
        };
        Ok(Transcribed {
            warnings: ph.warnings(),
            group: self.g,
            dvs: self.dvs,
            cons: self.cons,
            objective,
            objective_label: ph.objective.first().map(|o| o.describe()),
            layout,
        })
    }
}
