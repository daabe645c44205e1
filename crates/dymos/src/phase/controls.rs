//! Controls of a phase: their interpolation to every node, rates, continuity constraints
//! at segment boundaries (scaled by the control's continuity scalers) and design variables
//! (with per-element bounds).

use super::ControlOptions;
use super::state_options::default_guess;
use crate::error::DymosError;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::transcription::build::{Build, rate_units, rate2_units};
use crate::transcription::{ControlInterp, ControlRate2, Difference, Rate2Spec, SegmentMaps};
use dymos_model::{Constraint, DesignVar};

impl<O: OdeSystem> Build<'_, O> {
    /// Controls: values and rates at every node, continuity constraints (value continuity
    /// only when `value_continuity`: a compressed Gauss-Lobatto grid shares the values),
    /// design variables.
    pub fn controls(&mut self, value_continuity: bool) -> Result<(), DymosError> {
        let (ph, n) = (self.ph, self.n);
        let all: Vec<usize> = (0..n).collect();
        let tu = &ph.time.units;
        let cdisc = self.grid.control_disc_indices().to_vec();
        let cmap = self.grid.control_input_map().to_vec();
        let n_ci = self.grid.num_control_inputs();
        for (c, o) in &ph.controls {
            let maps = SegmentMaps::new(&self.grid, &cdisc, &all).map_err(|e| self.grid_err(e))?;
            let ru = rate_units(&o.units, tu);
            let name = paths::control_interp(c);
            let interp = ControlInterp::new(
                maps,
                n_ci,
                n,
                cmap.clone(),
                o.size,
                o.units.clone(),
                ru.clone(),
            );
            self.g.add_explicit(&name, interp, &[]);
            self.g.connect(&paths::control(c), &format!("{name}.u_in"));
            self.g.connect(paths::DT_DSTAU, &format!("{name}.dt_dstau"));
            let needs_rate2 = o.rate2_continuity
                || self
                    .sig
                    .inputs
                    .iter()
                    .any(|v| v.name == format!("{c}_rate2"))
                || ph.refers_to(&format!("{c}_rate2"));
            if needs_rate2 {
                let r2 = ControlRate2::new(Rate2Spec {
                    grid: &self.grid,
                    from_nodes: &cdisc,
                    input_of: cmap.clone(),
                    n_in: n_ci,
                    size: o.size,
                    units: o.units.clone(),
                    rate2_units: rate2_units(&o.units, tu),
                })
                .map_err(|e| self.grid_err(e))?;
                self.g
                    .add_explicit(&paths::control_rate2_interp(c), r2, &[]);
                self.g.connect(
                    &paths::control(c),
                    &paths::of(&paths::control_rate2_interp(c), "u_in"),
                );
                self.g.connect(
                    paths::DT_DSTAU,
                    &paths::of(&paths::control_rate2_interp(c), paths::DT_DSTAU),
                );
            }
            // A control held at its value (opt = false) has nothing to constrain.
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
                    (
                        o.rate2_continuity,
                        "rate2_cont",
                        "u_rate2",
                        rate2_units(&o.units, tu),
                        o.rate2_continuity_scaler.unwrap_or(dflt),
                    ),
                ];
                for (on, prefix, out, units, scaler) in kinds {
                    if !on {
                        continue;
                    }
                    let src = if out == "u_rate2" {
                        paths::control_rate2(c)
                    } else {
                        format!("{name}.{out}")
                    };
                    let d = Difference {
                        n,
                        size: o.size,
                        pairs: self.boundaries.clone(),
                        units,
                    };
                    self.g.add_explicit(&format!("{prefix}_{c}"), d, &[]);
                    self.g.connect(&src, &format!("{prefix}_{c}.a"));
                    self.cons.push((
                        format!("{prefix}_{c}.diff"),
                        Constraint::equals(0.0).scaler(scaler, 0.0),
                    ));
                }
            }
            if o.opt {
                let last = cmap[cdisc.len() - 1];
                if o.fix_final && cdisc[cdisc.len() - 1] != n - 1 {
                    return Err(self.err(
                        c,
                        "fix_final on a control needs a control value at the phase's last node, which the Radau transcription does not have (its end value is interpolated); use a final boundary constraint on the control instead".into(),
                    ));
                }
                if let Some(dv) = control_design_var(o, n_ci, last) {
                    self.dvs.push((paths::control(c), dv));
                }
            }
        }
        Ok(())
    }
}

/// A control's design variable over its `n_inputs` input nodes: every element but those
/// fixed by `fix_initial` (node 0) and `fix_final` (node `last`), bounded per element.
/// `None` when every value is fixed. Shared by every transcription with control inputs.
pub(crate) fn control_design_var(
    o: &ControlOptions,
    n_inputs: usize,
    last: usize,
) -> Option<DesignVar> {
    let idx: Vec<usize> = (0..n_inputs)
        .filter(|&k| !((o.fix_initial && k == 0) || (o.fix_final && k == last)))
        .flat_map(|k| (0..o.size).map(move |e| k * o.size + e))
        .collect();
    if idx.is_empty() {
        return None;
    }
    let mut dv = DesignVar::new()
        .bounds(o.lower, o.upper)
        .scaler(o.scaling().scaler, o.scaling().adder);
    if o.bounds_per_element.is_some() {
        dv = dv.bounds_per_index(idx.iter().map(|&i| o.bounds_of(i % o.size)).collect());
    }
    Some(dv.indices(idx))
}

/// The value of every control input before any guess is set: per element, 0 or the bound
/// nearest to it.
pub(crate) fn control_default_values(o: &ControlOptions, n_inputs: usize) -> Vec<f64> {
    if o.bounds_per_element.is_none() {
        return vec![o.default_guess()];
    }
    (0..n_inputs * o.size)
        .map(|i| {
            let (lo, hi) = o.bounds_of(i % o.size);
            default_guess(lo, hi)
        })
        .collect()
}
