//! What both transcriptions build the same way for a phase's constraints and objective:
//! boundary constraints, path constraints and the objective, on the entries, bounds and
//! scaling the user gave, checked first.

use super::{Bound, Loc};
use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::transcription::build::Build;
use dymos_model::Objective;

impl<O: OdeSystem> Build<'_, O> {
    /// Where the chosen entries of `name` live at `node`: [`locate`](Self::locate) on every
    /// entry, then the flat per-node `sel` indices of them (all when `None`).
    fn entries(
        &self,
        name: &str,
        node: usize,
        sel: Option<&[usize]>,
        design: bool,
        option: &str,
    ) -> Result<(String, Vec<usize>), DymosError> {
        let (path, all) = self.locate(name, node, None, design)?;
        let Some(sel) = sel else {
            return Ok((path, all));
        };
        if sel.is_empty() {
            return Err(self.err(
                name,
                format!("{option} are empty; give at least one entry, or none to constrain all"),
            ));
        }
        let mut idx = Vec::with_capacity(sel.len());
        for (k, &i) in sel.iter().enumerate() {
            if i >= all.len() {
                return Err(self.err(
                    name,
                    format!(
                        "{option} has index {i} but the variable has {} entries per node; give flat row-major indices below {}",
                        all.len(),
                        all.len()
                    ),
                ));
            }
            if sel[..k].contains(&i) {
                return Err(self.err(
                    name,
                    format!("{option} repeats index {i}; give each entry once"),
                ));
            }
            idx.push(all[i]);
        }
        Ok((path, idx))
    }

    /// Whether `name` is a linear function of the design values in both transcriptions:
    /// time (`t0 + (tau + 1) / 2 * duration`), a state (its design values, or the linear
    /// Gauss-Lobatto interpolation at the ends, which are design nodes), a control
    /// (interpolated linearly from its design values) or a parameter; a state solved by
    /// `solve_segments` is not (it comes out of the Newton solve through the ODE).
    fn is_linear(&self, name: &str) -> bool {
        let ph = self.ph;
        name == "time"
            || (!self.integrated_states
                && ph
                    .states
                    .iter()
                    .any(|(s, o)| s == name && !self.solved(o).is_on()))
            || ph.controls.iter().any(|(c, _)| c == name)
            || ph.params.iter().any(|(p, _)| p == name)
    }

    /// A parameter the optimizer cannot move (not optimized, not connected): a constraint on
    /// it is a constant.
    fn fixed_parameter(&self, name: &str) -> bool {
        self.ph
            .params
            .iter()
            .any(|(p, o)| p == name && !o.opt && !o.connected)
    }

    /// Initial and final boundary constraints (states on their design values).
    pub fn boundary_constraints(&mut self) -> Result<(), DymosError> {
        let ph = self.ph;
        for b in &ph.boundary {
            let node = if b.loc == Loc::Initial { 0 } else { self.n - 1 };
            if let Some((_, o)) = ph.states.iter().find(|(s, _)| s == &b.name) {
                let fixed_at = |e: usize| {
                    if b.loc == Loc::Initial {
                        o.initial_fixed(e)
                    } else {
                        o.final_fixed(e)
                    }
                };
                // Only the constrained entries matter when some ends are fixed per element.
                let fixed = match (b.index, &b.bound.indices) {
                    (Some(e), _) => fixed_at(e),
                    (None, Some(idx)) => idx.iter().any(|&e| fixed_at(e)),
                    (None, None) => (0..o.size).any(fixed_at),
                };
                if fixed {
                    return Err(self.err(
                        &b.name,
                        format!(
                            "has a {:?} boundary constraint but its value there is fixed; remove one of them",
                            b.loc
                        ),
                    ));
                }
            }
            self.check_constraint(&b.name, &b.bound, "boundary constraint")?;
            if b.bound.linear && !self.is_linear(&b.name) {
                return Err(self.err(
                    &b.name,
                    "boundary constraint is declared linear (Bound::linear) but is not a linear function of the design variables (only time, states, controls and parameters are); drop Bound::linear".into(),
                ));
            }
            let sel = match (b.index, &b.bound.indices) {
                (Some(_), Some(_)) => {
                    return Err(self.err(
                        &b.name,
                        "boundary constraint has both an index argument and Bound::indices; give one of them".into(),
                    ));
                }
                (Some(i), None) => Some(vec![i]),
                (None, sel) => sel.clone(),
            };
            let (path, idx) = self.entries(
                &b.name,
                node,
                sel.as_deref(),
                true,
                "boundary constraint indices",
            )?;
            self.cons.push((path, b.bound.constraint(idx)));
        }
        Ok(())
    }

    /// The checks every constraint of the phase gets: its bound, and that the optimizer
    /// can move what it constrains.
    fn check_constraint(&self, name: &str, bound: &Bound, kind: &str) -> Result<(), DymosError> {
        bound.check(kind).map_err(|r| self.err(name, r))?;
        if self.fixed_parameter(name) {
            return Err(self.err(
                name,
                format!(
                    "has a {kind} but is a fixed parameter, which the optimizer cannot move; optimize it (ParameterOptions::opt) or remove the constraint"
                ),
            ));
        }
        Ok(())
    }

    /// Path constraints: states (and expressions of states, parameters and time) at
    /// `state_nodes`, parameters once, everything else at `nodes`.
    pub fn path_constraints(
        &mut self,
        state_nodes: &[usize],
        nodes: &[usize],
    ) -> Result<(), DymosError> {
        let ph = self.ph;
        for (name, bound) in &ph.path {
            self.check_constraint(name, bound, "path constraint")?;
            if bound.linear && !self.is_linear(name) {
                return Err(self.err(
                    name,
                    "path constraint is declared linear (Bound::linear) but is not a linear function of the design variables (only time, states, controls and parameters are); drop Bound::linear".into(),
                ));
            }
            let at = if ph.states.iter().any(|(s, _)| s == name)
                || (ph.exprs.defines(name) && self.reads_node_values_only(name))
            {
                state_nodes
            } else if ph.params.iter().any(|(p, _)| p == name) {
                // The same value at every node: once is the whole path.
                &nodes[..1]
            } else {
                nodes
            };
            let mut idx = Vec::new();
            let mut path = String::new();
            for &node in at {
                let (p, i) = self.entries(
                    name,
                    node,
                    bound.indices.as_deref(),
                    false,
                    "path constraint indices",
                )?;
                path = p;
                idx.extend(i);
            }
            self.cons.push((path, bound.constraint(idx)));
        }
        Ok(())
    }

    /// The objective, if the phase has one (states on their design values); two are refused
    /// with both named.
    pub fn objective(&self) -> Result<Option<(String, Objective)>, DymosError> {
        let o = match self.ph.objective.as_slice() {
            [] => return Ok(None),
            [o] => o,
            [a, b, ..] => {
                return Err(self.err(
                    &b.name,
                    format!(
                        "is a second objective: the phase minimizes {} and {}; a problem has one objective, so remove one of the add_objective calls",
                        a.describe(),
                        b.describe()
                    ),
                ));
            }
        };
        o.opts
            .scale
            .check("the objective's scaling (ObjectiveOptions::refs / ObjectiveOptions::scaler, or add_objective's scaler)")
            .map_err(|r| self.err(&o.name, r))?;
        let node = if o.loc == Loc::Initial { 0 } else { self.n - 1 };
        let (path, idx) = self.entries(
            &o.name,
            node,
            Some(&[o.opts.index]),
            true,
            "the objective's index (ObjectiveOptions::index)",
        )?;
        let obj = Objective {
            scaling: o.opts.scale.to_model(),
            index: idx[0],
        };
        Ok(Some((path, obj)))
    }
}
