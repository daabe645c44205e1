//! A linkage: `out = a_mult * a + b_mult * b` between two phases' values (linear).

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Vals, ValsMut};

/// `out = a_mult * a + b_mult * b`, entry by entry.
pub(crate) struct Linkage {
    pub size: usize,
    pub a_mult: f64,
    pub b_mult: f64,
    pub units: Option<String>,
}

impl ExplicitComponent for Linkage {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.size;
        for name in ["a", "b", "out"] {
            let v = if name == "out" {
                s.add_output(name, n)
            } else {
                s.add_input(name, n)
            };
            if let Some(u) = &self.units {
                v.units(u);
            }
        }
        let d: Vec<usize> = (0..n).collect();
        s.declare_partials_sparse("out", "a", d.clone(), d.clone())
            .val(&vec![self.a_mult; n]);
        s.declare_partials_sparse("out", "b", d.clone(), d)
            .val(&vec![self.b_mult; n]);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (a, b) = (&i["a"], &i["b"]);
        let out: Vec<f64> = a
            .iter()
            .zip(b)
            .map(|(x, y)| self.a_mult * x + self.b_mult * y)
            .collect();
        o.set("out", &out);
        Ok(())
    }
}
