//! An identity: `output = val` (linear), so a value can enter a phase by connection.

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Vals, ValsMut};

/// `<output> = val`.
pub(crate) struct Passthrough {
    pub size: usize,
    /// Default value of the input (used when nothing is connected).
    pub val: Vec<f64>,
    pub units: Option<String>,
    pub output: String,
}

impl ExplicitComponent for Passthrough {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.size;
        let v = s.add_input("val", n).val(&self.val);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let v = s.add_output(&self.output, n).val(&self.val);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let d: Vec<usize> = (0..n).collect();
        s.declare_partials_sparse(&self.output, "val", d.clone(), d)
            .val(&vec![1.0; n]);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        o.set(&self.output, &i["val"]);
        Ok(())
    }
}
