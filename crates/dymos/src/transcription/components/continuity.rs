//! Differences between pairs of entries (continuity at segment boundaries); linear.

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Vals, ValsMut};

/// `out_k = a[p_k] - a[q_k]` for vectors of `size`-sized entries.
pub(crate) struct Difference {
    pub n: usize,
    pub size: usize,
    pub pairs: Vec<(usize, usize)>,
    pub units: Option<String>,
}

impl ExplicitComponent for Difference {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let sz = self.size;
        let v = s.add_input("a", self.n * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let v = s.add_output("diff", self.pairs.len() * sz);
        if let Some(u) = &self.units {
            v.units(u);
        }
        let (mut r, mut c, mut val) = (Vec::new(), Vec::new(), Vec::new());
        for (k, &(p, q)) in self.pairs.iter().enumerate() {
            for e in 0..sz {
                r.extend([k * sz + e, k * sz + e]);
                c.extend([p * sz + e, q * sz + e]);
                val.extend([1.0, -1.0]);
            }
        }
        s.declare_partials_sparse("diff", "a", r, c).val(&val);
    }
    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (a, sz) = (&i["a"], self.size);
        for (k, &(p, q)) in self.pairs.iter().enumerate() {
            for e in 0..sz {
                o["diff"][k * sz + e] = a[p * sz + e] - a[q * sz + e];
            }
        }
        Ok(())
    }
}
