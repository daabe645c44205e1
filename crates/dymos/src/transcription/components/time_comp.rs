//! Time at every node: `t = t0 + (tau + 1)/2 * t_duration` and `dt/dstau` per node.

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Vals, ValsMut};

/// Node times and the time scaling of each node's segment (linear, constant partials).
pub(crate) struct TimeComp {
    /// Phase tau of each node.
    pub ptau: Vec<f64>,
    /// d(phase tau)/d(segment tau) of each node.
    pub dptau_dstau: Vec<f64>,
    /// Units of time.
    pub units: Option<String>,
}

impl ExplicitComponent for TimeComp {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.ptau.len();
        let u = self.units.as_deref();
        let with_units = |v: &mut dymos_model::VarSpec| {
            if let Some(u) = u {
                v.units(u);
            }
        };
        with_units(s.add_input("t_initial", 1));
        with_units(s.add_input("t_duration", 1));
        with_units(s.add_output("t", n));
        with_units(s.add_output("dt_dstau", n));
        let rows: Vec<usize> = (0..n).collect();
        s.declare_partials_sparse("t", "t_initial", rows.clone(), vec![0; n])
            .val(&vec![1.0; n]);
        let dt: Vec<f64> = self.ptau.iter().map(|p| 0.5 * (p + 1.0)).collect();
        s.declare_partials_sparse("t", "t_duration", rows.clone(), vec![0; n])
            .val(&dt);
        let dd: Vec<f64> = self.dptau_dstau.iter().map(|d| 0.5 * d).collect();
        s.declare_partials_sparse("dt_dstau", "t_duration", rows, vec![0; n])
            .val(&dd);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (t0, td) = (i.scalar("t_initial"), i.scalar("t_duration"));
        for k in 0..self.ptau.len() {
            o["t"][k] = t0 + 0.5 * (self.ptau[k] + 1.0) * td;
            o["dt_dstau"][k] = 0.5 * td * self.dptau_dstau[k];
        }
        Ok(())
    }
}
