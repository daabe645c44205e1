//! States of a phase: their design variables (fixed ends per element, bounds per element
//! and at the ends, `ref`/`ref0` or `scaler`/`adder` scaling) and their continuity across
//! segment boundaries on an uncompressed grid.

use super::StateOptions;
use super::state_options::default_guess;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::transcription::Difference;
use crate::transcription::build::Build;
use dymos_model::{Constraint, DesignVar};

impl<O: OdeSystem> Build<'_, O> {
    /// A state's design variable (without its fixed ends) and, on an uncompressed grid,
    /// its continuity across segment boundaries.
    pub fn state_dvs_and_continuity(&mut self, s: &str, o: &StateOptions) {
        let n_si = self.grid.num_state_inputs();
        if !self.grid.compressed() && !self.boundaries.is_empty() {
            let pairs = self
                .boundaries
                .iter()
                .map(|&(a, b)| (self.input_of_node[a], self.input_of_node[b]))
                .collect();
            self.g.add_explicit(
                &format!("state_cont_{s}"),
                Difference {
                    n: n_si,
                    size: o.size,
                    pairs,
                    units: o.units.clone(),
                },
                &[],
            );
            self.g
                .connect(&paths::state(s), &format!("state_cont_{s}.a"));
            self.cons.push((
                format!("state_cont_{s}.diff"),
                Constraint::equals(0.0).scaler(o.continuity_multiplier(), 0.0),
            ));
        }
        let last = self.input_of_node[self.n - 1];
        let design = self.design_inputs(o);
        let free = |k: usize, e: usize| {
            design[k]
                && !((k == 0 && (o.input_initial || o.initial_fixed(e)))
                    || (k == last && o.final_fixed(e)))
        };
        let entries: Vec<(usize, usize)> = (0..n_si)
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
        let per_entry = o.bounds_per_element.is_some()
            || o.initial_bounds.is_some()
            || o.final_bounds.is_some();
        if per_entry {
            let bound = |k: usize, e: usize| match (&o.initial_bounds, &o.final_bounds) {
                (Some(b), _) if k == 0 => b.at(e),
                (_, Some(b)) if k == last => b.at(e),
                _ => o.bounds_of(e),
            };
            dv = dv.bounds_per_index(entries.iter().map(|&(k, e)| bound(k, e)).collect());
        }
        let idx = entries.iter().map(|&(k, e)| k * o.size + e).collect();
        self.dvs.push((self.design_name(s, o), dv.indices(idx)));
    }
}

/// The value of every state input before any guess is set: per element, 0 or the bound
/// nearest to it (one value for all when the bounds are the same for every element).
pub(crate) fn state_default_values(o: &StateOptions, n_inputs: usize) -> Vec<f64> {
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
