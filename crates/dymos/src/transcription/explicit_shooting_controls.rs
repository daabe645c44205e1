//! Explicit shooting's controls and state design values.
//!
//! Each segment's control is the Lagrange polynomial through its `order` LGL control nodes
//! (Dymos' Gauss-Lobatto control grid; with `compressed` the boundary values are shared by
//! the two segments). It is interpolated to the grid's nodes (`ci_<c>`, the step points:
//! timeseries, path and boundary constraints, the output ODE) and to the Runge-Kutta stage
//! points (`cs_<c>`, which feed the integration). The states' design values are the
//! initial values of the segments.

use super::build::{Build, rate_units, state_design_name};
use crate::error::DymosError;
use crate::grid::{GridData, Tableau, differentiation_matrix, interpolation_matrix, lgl};
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::phase::StateOptions;
use crate::transcription::{ControlInterp, Difference, SegMap, SegmentMaps};
use dymos_model::{Constraint, DesignVar};

/// Where explicit shooting's controls are given and where they are evaluated.
pub(crate) struct ControlPlan {
    /// Segment tau of each segment's control nodes.
    seg_nodes: Vec<Vec<f64>>,
    /// The design-value index of every control node (segments in order).
    input_of: Vec<usize>,
    /// The number of design values per control.
    pub n_inputs: usize,
    /// The phase tau of every design value (where a guess is sampled).
    pub input_ptau: Vec<f64>,
    /// Per segment, (the grid node indices, their segment tau).
    outputs: Vec<(Vec<usize>, Vec<f64>)>,
    /// Per segment, (the stage-point indices, their segment tau).
    stages: Vec<(Vec<usize>, Vec<f64>)>,
    /// The number of stage points.
    pub n_stage_points: usize,
}

/// The index of the stage point of step `j`, stage `k`, segment `seg`.
pub(crate) fn stage_point(j: usize, k: usize, seg: usize, stages: usize, segments: usize) -> usize {
    (j * stages + k) * segments + seg
}

impl ControlPlan {
    pub fn new(grid: &GridData, steps: usize, tab: &Tableau) -> Result<Self, crate::GridError> {
        let nseg = grid.num_segments();
        let ends = grid.segment_ends();
        let (mut seg_nodes, mut input_of, mut input_ptau) = (Vec::new(), Vec::new(), Vec::new());
        let mut next = 0;
        let (mut outputs, mut stages) = (Vec::new(), Vec::new());
        for s in 0..nseg {
            let nodes = lgl(grid.orders()[s])?.nodes;
            for (local, &sig) in nodes.iter().enumerate() {
                let shared = grid.compressed() && s > 0 && local == 0;
                if shared {
                    input_of.push(next - 1);
                } else {
                    input_of.push(next);
                    input_ptau.push(ends[s] + (sig + 1.0) * (ends[s + 1] - ends[s]) / 2.0);
                    next += 1;
                }
            }
            seg_nodes.push(nodes);
            let out: Vec<usize> = grid.segment_nodes(s).collect();
            let out_tau = out.iter().map(|&k| grid.node_stau()[k]).collect();
            outputs.push((out, out_tau));
            let (mut idx, mut tau) = (Vec::new(), Vec::new());
            for j in 0..steps {
                for (k, c) in tab.c.iter().enumerate() {
                    idx.push(stage_point(j, k, s, tab.stages(), nseg));
                    tau.push(-1.0 + 2.0 * (j as f64 + c) / steps as f64);
                }
            }
            stages.push((idx, tau));
        }
        Ok(ControlPlan {
            seg_nodes,
            input_of,
            n_inputs: next,
            input_ptau,
            outputs,
            stages,
            n_stage_points: steps * tab.stages() * nseg,
        })
    }

    /// The interpolation from the control nodes to `to` (per segment: points, their tau).
    fn maps(&self, to: &[(Vec<usize>, Vec<f64>)]) -> Result<SegmentMaps, crate::GridError> {
        let mut segs = Vec::new();
        let mut first = 0;
        for (x, (idx, y)) in self.seg_nodes.iter().zip(to) {
            segs.push(SegMap {
                from: (first..first + x.len()).collect(),
                to: idx.clone(),
                l: interpolation_matrix(x, y)?,
                d: differentiation_matrix(x, y)?,
            });
            first += x.len();
        }
        Ok(SegmentMaps { segs })
    }
}

impl<O: OdeSystem> Build<'_, O> {
    /// Controls: values and rates at the grid's nodes (`ci_<c>`) and at the stage points
    /// (`cs_<c>`, from `stage_time.dt_dstau`), continuity constraints at the segment
    /// boundaries (value continuity only when the boundary values are not shared), design
    /// variables.
    pub fn shooting_controls(&mut self, plan: &ControlPlan) -> Result<(), DymosError> {
        let (ph, n) = (self.ph, self.n);
        let tu = &ph.time.units;
        let value_continuity = !self.grid.compressed();
        for (c, o) in &ph.controls {
            let ru = rate_units(&o.units, tu);
            for (name, to, n_to, dt) in [
                (paths::control_interp(c), &plan.outputs, n, paths::DT_DSTAU),
                (
                    paths::stage_control_interp(c),
                    &plan.stages,
                    plan.n_stage_points,
                    "stage_time.dt_dstau",
                ),
            ] {
                let maps = plan.maps(to).map_err(|e| self.grid_err(e))?;
                let interp = ControlInterp::new(
                    maps,
                    plan.n_inputs,
                    n_to,
                    plan.input_of.clone(),
                    o.size,
                    o.units.clone(),
                    ru.clone(),
                );
                self.g.add_explicit(&name, interp, &[]);
                self.g.connect(&paths::control(c), &format!("{name}.u_in"));
                self.g.connect(dt, &format!("{name}.dt_dstau"));
            }
            if !self.boundaries.is_empty() && o.opt {
                let dflt = o.value_multiplier();
                let kinds = [
                    (
                        o.continuity && value_continuity,
                        "cont",
                        "u",
                        o.units.clone(),
                        o.continuity_scaler.unwrap_or(dflt),
                    ),
                    (
                        o.rate_continuity,
                        "rate_cont",
                        "u_rate",
                        ru.clone(),
                        o.rate_continuity_scaler.unwrap_or(dflt),
                    ),
                ];
                for (_, prefix, out, units, scaler) in kinds.into_iter().filter(|k| k.0) {
                    let d = Difference {
                        n,
                        size: o.size,
                        pairs: self.boundaries.clone(),
                        units,
                    };
                    self.g.add_explicit(&format!("{prefix}_{c}"), d, &[]);
                    self.g.connect(
                        &paths::of(&paths::control_interp(c), out),
                        &format!("{prefix}_{c}.a"),
                    );
                    self.cons.push((
                        format!("{prefix}_{c}.diff"),
                        Constraint::equals(0.0).scaler(scaler, 0.0),
                    ));
                }
            }
            if o.opt {
                let last = plan.n_inputs - 1;
                if let Some(dv) = crate::phase::controls::control_design_var(o, plan.n_inputs, last)
                {
                    self.dvs.push((paths::control(c), dv));
                }
            }
        }
        Ok(())
    }

    /// A state's design variable: the initial value of every segment, the phase's first
    /// one fixed by `fix_initial` (or connected by `input_initial`), bounded by the state's
    /// bounds (`initial_bounds` on the first).
    pub fn shooting_state_dvs(&mut self, s: &str, o: &StateOptions) {
        let n_seg = self.grid.num_segments();
        let free = |k: usize, e: usize| !(k == 0 && (o.input_initial || o.initial_fixed(e)));
        let entries: Vec<(usize, usize)> = (0..n_seg)
            .flat_map(|k| (0..o.size).map(move |e| (k, e)))
            .filter(|&(k, e)| free(k, e))
            .collect();
        if entries.is_empty() {
            return;
        }
        let sc = o.scaling();
        let mut dv = DesignVar::new()
            .bounds(o.lower, o.upper)
            .scaler(sc.scaler, sc.adder);
        if o.bounds_per_element.is_some() || o.initial_bounds.is_some() {
            let bound = |k: usize, e: usize| match &o.initial_bounds {
                Some(b) if k == 0 => b.at(e),
                _ => o.bounds_of(e),
            };
            dv = dv.bounds_per_index(entries.iter().map(|&(k, e)| bound(k, e)).collect());
        }
        let idx = entries.iter().map(|&(k, e)| k * o.size + e).collect();
        self.dvs.push((state_design_name(s, o), dv.indices(idx)));
    }
}
