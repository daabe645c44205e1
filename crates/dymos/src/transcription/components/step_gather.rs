//! The states of explicit shooting at every node: the step points of every segment,
//! gathered from the per-step values (linear, constant partials).

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Vals, ValsMut};

/// `<s>[(seg * (steps + 1) + j) * size + e] = x<j>:<s>[seg * size + e]`: the value after
/// `j` steps of every segment (`x0` the segment's initial value), node-major.
pub(crate) struct StepGather {
    pub segments: usize,
    pub steps: usize,
    /// (name, size, units) of every state.
    pub vars: Vec<(String, usize, Option<String>)>,
}

impl StepGather {
    /// The input holding every segment's value after `j` steps.
    pub fn input(j: usize, s: &str) -> String {
        format!("x{j}:{s}")
    }
}

impl ExplicitComponent for StepGather {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (ns, np) = (self.segments, self.steps + 1);
        for (name, sz, units) in &self.vars {
            let v = s.add_output(name, ns * np * sz);
            if let Some(u) = units {
                v.units(u);
            }
            for j in 0..np {
                let v = s.add_input(&Self::input(j, name), ns * sz);
                if let Some(u) = units {
                    v.units(u);
                }
                let rows: Vec<usize> = (0..ns)
                    .flat_map(|seg| (0..*sz).map(move |e| (seg * np + j) * sz + e))
                    .collect();
                let cols: Vec<usize> = (0..ns * sz).collect();
                s.declare_partials_sparse(name, &Self::input(j, name), rows, cols)
                    .val(&vec![1.0; ns * sz]);
            }
        }
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let (ns, np) = (self.segments, self.steps + 1);
        for (name, sz, _) in &self.vars {
            let mut out = vec![0.0; ns * np * sz];
            for j in 0..np {
                let x = &i[Self::input(j, name).as_str()];
                for seg in 0..ns {
                    for e in 0..*sz {
                        out[(seg * np + j) * sz + e] = x[seg * sz + e];
                    }
                }
            }
            o.set(name, &out);
        }
        Ok(())
    }
}
