//! The states of one state variable solved inside each segment (`solve_segments`): an
//! implicit component whose residuals are the collocation defects at the solved nodes and
//! `x - free` at the nodes the optimizer moves.

use dymos_model::{ComponentSetup, EvalError, ImplicitComponent, Vals, ValsMut};

/// Output `x` (every state design value) with residuals
/// `R[indep[j]] = x[indep[j]] - free[indep[j]]` and `R[solved[m]] = defect[m]`.
///
/// The residuals are linear in the inputs and outputs (constant partials); the coupling
/// through the ODE is in the defect component, and a Newton solver on the enclosing group
/// converges it. `free` holds the optimizer's values at the `indep` inputs; its entries at
/// the solved inputs are only a starting point for Newton, taken whenever they change (a
/// new guess), so that every later evaluation starts from the previous solution.
pub(crate) struct SolvedStates {
    /// Number of state design values.
    pub n: usize,
    pub size: usize,
    pub units: Option<String>,
    /// The design values the optimizer moves (state-input indices).
    pub indep: Vec<usize>,
    /// The solved state inputs, paired in order with the defect rows.
    pub solved: Vec<usize>,
    /// Number of defect rows (collocation nodes); equal to `solved.len()`.
    pub n_defects: usize,
    /// Input (design values) and output (solved values) names.
    pub free: String,
    pub out: String,
    /// The guess at the solved inputs last copied into `x`.
    pub seen: Option<Vec<f64>>,
}

impl SolvedStates {
    fn flat(&self, idx: &[usize]) -> Vec<usize> {
        let sz = self.size;
        idx.iter()
            .flat_map(|&k| (0..sz).map(move |e| k * sz + e))
            .collect()
    }
}

impl ImplicitComponent for SolvedStates {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let (n, sz) = (self.n, self.size);
        let u = self.units.clone();
        let with = |v: &mut dymos_model::VarSpec| {
            if let Some(u) = &u {
                v.units(u);
            }
        };
        with(s.add_input(&self.free, n * sz));
        with(s.add_input("defect", self.n_defects * sz));
        with(s.add_output(&self.out, n * sz));
        let ind = self.flat(&self.indep);
        let m = ind.len();
        s.declare_partials_sparse(&self.out, &self.out, ind.clone(), ind.clone())
            .val(&vec![1.0; m]);
        s.declare_partials_sparse(&self.out, &self.free, ind.clone(), ind)
            .val(&vec![-1.0; m]);
        let rows = self.flat(&self.solved);
        let cols: Vec<usize> = (0..rows.len()).collect();
        let k = rows.len();
        s.declare_partials_sparse(&self.out, "defect", rows, cols)
            .val(&vec![1.0; k]);
    }

    fn apply_nonlinear(&mut self, i: &Vals, o: &Vals, r: &mut ValsMut) -> Result<(), EvalError> {
        let (free, x, d) = (&i[self.free.as_str()], &o[self.out.as_str()], &i["defect"]);
        let res = &mut r[self.out.as_str()];
        for p in self.flat(&self.indep) {
            res[p] = x[p] - free[p];
        }
        for (m, p) in self.flat(&self.solved).into_iter().enumerate() {
            res[p] = d[m];
        }
        Ok(())
    }

    fn solve_nonlinear(&mut self, i: &Vals, o: &mut ValsMut) -> Option<Result<(), EvalError>> {
        let free = &i[self.free.as_str()];
        let guess: Vec<f64> = self.flat(&self.solved).iter().map(|&p| free[p]).collect();
        let fresh = self.seen.as_ref() != Some(&guess);
        let (ind, sol) = (self.flat(&self.indep), self.flat(&self.solved));
        let x = &mut o[self.out.as_str()];
        for p in ind {
            x[p] = free[p];
        }
        if fresh {
            for p in sol {
                x[p] = free[p];
            }
            self.seen = Some(guess);
        }
        Some(Ok(()))
    }
}
