//! Re-transcribing a problem on new grids, warm-started from its solution.

use super::estimate::segment_ranges;
use crate::error::DymosError;
use crate::grid::{GridSpec, interpolation_matrix};
use crate::paths;
use crate::phase::PhaseLayout;
use crate::problem::OptimalControlProblem;

impl OptimalControlProblem {
    /// Each phase's name and grid, in trajectory order.
    pub fn grids(&self) -> Vec<(String, GridSpec)> {
        self.phases()
            .iter()
            .map(|p| (p.phase_name().to_string(), p.grid_spec().clone()))
            .collect()
    }

    /// The same problem transcribed on new grids (one per phase, in trajectory order), with
    /// the same derivative mode, warm-started from this one's values (see
    /// [`warm_start_from`](Self::warm_start_from)).
    ///
    /// # Errors
    /// [`DymosError::Phase`] when the problem holds systems beside the trajectory (built with
    /// [`ProblemBuilder::add_system`](crate::ProblemBuilder::add_system)), whose groups cannot
    /// be rebuilt, or when the number of grids is not the number of phases; any error of
    /// building the problem on the new grids.
    pub fn regrid(&self, grids: &[GridSpec]) -> Result<OptimalControlProblem, DymosError> {
        let names: Vec<String> = self.grids().into_iter().map(|g| g.0).collect();
        let Some(src) = self.source().and_then(|b| b.try_clone()) else {
            return Err(DymosError::Phase {
                phase: names.join(", "),
                variable: "grid".into(),
                reason: "cannot be re-transcribed: the problem was built with ProblemBuilder::add_system, whose groups cannot be rebuilt; refine with dymos::refine::refine_with and a closure that builds the problem on given grids".into(),
            });
        };
        if grids.len() != names.len() {
            return Err(DymosError::Phase {
                phase: names.join(", "),
                variable: "grid".into(),
                reason: format!(
                    "{} grids given for {} phases; give one per phase",
                    grids.len(),
                    names.len()
                ),
            });
        }
        let mut src = src;
        for (ph, g) in src.trajectory_mut().phases.iter_mut().zip(grids) {
            ph.set_grid_spec(g.clone());
        }
        let mut new = src.build(self.problem().deriv_mode())?;
        new.warm_start_from(self)?;
        Ok(new)
    }

    /// Set this problem's values from a solution of the same trajectory on other grids:
    /// each phase's initial time, duration and parameters are copied, its states and
    /// controls are evaluated at the new nodes from the old segment polynomials (the
    /// Lagrange polynomials through each old segment's node values), and every other design
    /// variable of the same name and size (trajectory parameters, design variables outside
    /// the phases) is copied. Phases are matched by name; one missing from `old` is left as is.
    pub fn warm_start_from(&mut self, old: &OptimalControlProblem) -> Result<(), DymosError> {
        let layouts = self.layouts().to_vec();
        for l in &layouts {
            let Some(ol) = old.layouts().iter().find(|o| o.name == l.name) else {
                continue;
            };
            let mut scalars = vec![paths::T_DURATION.to_string()];
            if !l.input_initial.iter().any(|s| s == "time") {
                scalars.push(paths::T_INITIAL.into());
            }
            scalars.extend(l.params.iter().map(|(p, _)| paths::parameter(p)));
            for v in scalars {
                let path = l.path(&v);
                if let Ok(val) = old.problem().get_val(&path) {
                    // A connected parameter has no value of its own to set.
                    let _ = self.problem_mut().set_val(&path, &val);
                }
            }
            for (name, size, _) in &l.states {
                let var = l.state_design_var(name);
                let mut nodes = vec![0usize; l.n_state_inputs];
                for (node, &k) in l.state_input_of_node.iter().enumerate().rev() {
                    nodes[k] = node;
                }
                let at: Vec<(f64, usize)> = nodes
                    .iter()
                    .map(|&k| (l.ptau[k], l.node_segment[k]))
                    .collect();
                let v = interpolate(old, ol, l, name, *size, &at)?;
                self.problem_mut()
                    .set_val(&l.path(&format!("{var}:{name}")), &v)?;
            }
            for (name, size, _) in &l.controls {
                // At the control design values' phase tau (explicit shooting's control
                // nodes are not grid nodes), each in the first new segment holding it.
                let new_segs = segment_ranges(&l.node_segment);
                let at: Vec<(f64, usize)> = l
                    .control_input_ptau
                    .iter()
                    .map(|&p| {
                        let seg = new_segs
                            .iter()
                            .position(|r| p <= l.ptau[r.end - 1] + 1e-12)
                            .unwrap_or(new_segs.len() - 1);
                        (p, seg)
                    })
                    .collect();
                let v = interpolate(old, ol, l, name, *size, &at)?;
                self.problem_mut()
                    .set_val(&l.path(&paths::control(name)), &v)?;
            }
        }
        let phase_var = |n: &str| {
            layouts.iter().any(|l| {
                n.strip_prefix(&format!("{}.", l.name)).is_some_and(|r| {
                    r.starts_with("states:")
                        || r.starts_with("free_states:")
                        || r.starts_with("controls:")
                })
            })
        };
        let mut dvs: Vec<String> = self
            .problem()
            .nlp_names()
            .map(|(x, _)| x.iter().map(|(n, _)| n.clone()).collect())
            .unwrap_or_default();
        dvs.dedup();
        for n in dvs.into_iter().filter(|n| !phase_var(n)) {
            if let (Ok(v), Ok(cur)) = (old.problem().get_val(&n), self.problem().get_val(&n))
                && v.len() == cur.len()
            {
                self.problem_mut().set_val(&n, &v)?;
            }
        }
        Ok(())
    }
}

/// `name` of the old solution at the points `at` of the new layout `l` (phase tau, and the
/// new segment each lies in), from the old segment polynomials; point-major, `size`
/// entries per point.
fn interpolate(
    old: &OptimalControlProblem,
    ol: &PhaseLayout,
    l: &PhaseLayout,
    name: &str,
    size: usize,
    at: &[(f64, usize)],
) -> Result<Vec<f64>, DymosError> {
    let vals = old.timeseries(&ol.name, name)?;
    let old_segs = segment_ranges(&ol.node_segment);
    let new_segs = segment_ranges(&l.node_segment);
    let mut out = Vec::with_capacity(at.len() * size);
    for &(p, s) in at {
        let seg = &new_segs[s];
        let mid = 0.5 * (l.ptau[seg.start] + l.ptau[seg.end - 1]);
        let holds = |r: &std::ops::Range<usize>, x: f64| {
            ol.ptau[r.start] - 1e-12 <= x && x <= ol.ptau[r.end - 1] + 1e-12
        };
        // The old segment holding the node; at a boundary, the one holding the new segment.
        let found = old_segs
            .iter()
            .filter(|r| holds(r, p))
            .find(|r| holds(r, mid))
            .or_else(|| old_segs.iter().find(|r| holds(r, p)))
            .unwrap_or(&old_segs[old_segs.len() - 1]);
        let x: Vec<f64> = found.clone().map(|k| ol.ptau[k]).collect();
        let w = interpolation_matrix(&x, &[p]).map_err(|e| DymosError::Grid {
            phase: l.name.clone(),
            source: e,
        })?;
        for e in 0..size {
            out.push(
                found
                    .clone()
                    .enumerate()
                    .map(|(j, k)| w.row(0)[j] * vals[k * size + e])
                    .sum(),
            );
        }
    }
    Ok(out)
}
