//! A state whose initial value is connected: `out = [initial, free[1..]]` (linear).

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Vals, ValsMut};

/// `out[..size] = initial`, `out[size..] = free[size..]`.
pub(crate) struct StateAssemble {
    /// Number of state design values.
    pub n: usize,
    pub size: usize,
    pub units: Option<String>,
    /// Name of the free design values (input) and of the assembled values (output).
    pub free: String,
    pub out: String,
}

impl ExplicitComponent for StateAssemble {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, sz) = (self.n, self.size);
        let u = self.units.clone();
        let with = |v: &mut dymos_model::VarSpec| {
            if let Some(u) = &u {
                v.units(u);
            }
        };
        with(s.add_input("initial", sz));
        with(s.add_input(&self.free, n * sz));
        with(s.add_output(&self.out, n * sz));
        let d: Vec<usize> = (0..sz).collect();
        s.declare_partials_sparse(&self.out, "initial", d.clone(), d)
            .val(&vec![1.0; sz]);
        let r: Vec<usize> = (sz..n * sz).collect();
        s.declare_partials_sparse(&self.out, &self.free, r.clone(), r)
            .val(&vec![1.0; (n - 1) * sz]);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let sz = self.size;
        let mut v = i[self.free.as_str()].to_vec();
        v[..sz].copy_from_slice(&i["initial"]);
        o.set(&self.out, &v);
        Ok(())
    }
}
