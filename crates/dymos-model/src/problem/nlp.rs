//! The Problem seen as an NLP of the nlp layer (scaled variables and responses).

use super::Problem;
use super::driver::Iterate;
use super::setup::Layout;
use crate::model::Model;
use dymos_nlp::{EvalError, IterationStats, Nlp};
use std::time::Instant;

/// A borrowed problem that implements [`Nlp`].
pub(crate) struct ProblemNlp<'a, 'c, 'f> {
    pub model: &'a mut Model,
    pub layout: &'a mut Layout,
    pub history: Vec<IterationStats>,
    pub callback: Option<&'c mut super::driver::ObserverFn<'f>>,
    /// Where the model's evaluations may split over threads.
    pub parallelism: crate::Parallelism,
}

impl<'a, 'c, 'f> ProblemNlp<'a, 'c, 'f> {
    pub fn new(p: &'a mut Problem) -> Result<Self, crate::ModelError> {
        let parallelism = p.parallelism;
        let (model, layout) = p.parts()?;
        Ok(ProblemNlp {
            model,
            layout,
            history: Vec::new(),
            callback: None,
            parallelism,
        })
    }

    /// Set the design variables and run the model, unless already done at `x`.
    fn ensure_run(&mut self, x: &[f64]) -> Result<(), EvalError> {
        if !self.layout.last_run.is_at(x) {
            for (j, &u) in self.layout.x_u.iter().enumerate() {
                self.model.u[u] = self.layout.x_scale[j].invert(x[j]);
            }
            let model = &mut *self.model;
            self.layout.run_result =
                crate::parallel::scope(&self.parallelism, || crate::solvers::run_group(model, 0));
            self.layout.last_run.set(x);
            self.layout.last_lin.clear();
            self.layout.last_z.clear();
        }
        self.layout.run_result.clone().map_err(EvalError::new)
    }

    /// Linearize and compute the totals at `x`, unless already done.
    fn ensure_lin(&mut self, x: &[f64]) -> Result<(), EvalError> {
        self.ensure_run(x)?;
        if !self.layout.last_lin.is_at(x) {
            let t0 = Instant::now();
            let tj = &mut self.layout.tj;
            let model = &mut *self.model;
            self.layout.lin_result = crate::parallel::scope(&self.parallelism, || {
                tj.linearize(model).and_then(|_| tj.compute())
            });
            self.layout.last_lin.set(x);
            self.layout.n_totals += 1;
            self.layout.totals_time_s += t0.elapsed().as_secs_f64();
        }
        self.layout.lin_result.clone().map_err(EvalError::new)
    }
}

impl Nlp for ProblemNlp<'_, '_, '_> {
    fn n_vars(&self) -> usize {
        self.layout.n_x()
    }
    fn n_cons(&self) -> usize {
        self.layout.n_g()
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        x_l.copy_from_slice(&self.layout.x_lb);
        x_u.copy_from_slice(&self.layout.x_ub);
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        g_l.copy_from_slice(&self.layout.g_lb);
        g_u.copy_from_slice(&self.layout.g_ub);
    }
    fn initial_point(&self, x0: &mut [f64]) {
        for (j, &u) in self.layout.x_u.iter().enumerate() {
            let v = self.layout.x_scale[j].apply(self.model.u[u]);
            // Start inside the bounds.
            x0[j] = v.clamp(self.layout.x_lb[j], self.layout.x_ub[j]);
        }
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        self.ensure_run(x)?;
        Ok(self.layout.obj_scale.apply(self.model.u[self.layout.obj_u]))
    }
    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        self.ensure_lin(x)?;
        grad.iter_mut().for_each(|g| *g = 0.0);
        let s = self.layout.obj_scale.scaler;
        for &(pos, c) in &self.layout.grad_map {
            grad[c] = s * self.layout.tj.values[pos] / self.layout.x_scale[c].scaler;
        }
        Ok(())
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        self.ensure_run(x)?;
        for (i, &u) in self.layout.g_u.iter().enumerate() {
            g[i] = self.layout.g_scale[i].apply(self.model.u[u]);
        }
        Ok(())
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.layout
            .jac_map
            .iter()
            .map(|&(_, r, c)| (r, c))
            .collect()
    }
    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        self.ensure_lin(x)?;
        let l = &self.layout;
        for (k, &(pos, r, c)) in l.jac_map.iter().enumerate() {
            values[k] = l.g_scale[r].scaler * l.tj.values[pos] / l.x_scale[c].scaler;
        }
        Ok(())
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        self.layout.hess.as_ref().ok().map(|h| h.structure.clone())
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        obj_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), EvalError> {
        self.ensure_lin(x)?;
        let t0 = Instant::now();
        let n = self.model.n_u();
        let l = &mut *self.layout;
        let Ok(plan) = l.hess.as_mut() else {
            return Err(EvalError::new("no exact Hessian for this model"));
        };
        if !l.last_z.is_at(x) {
            crate::parallel::scope(&self.parallelism, || plan.compute_z(&l.tj))
                .map_err(EvalError::new)?;
            l.last_z.set(x);
        }
        let c = &mut l.hess_c;
        c.clear();
        c.resize(n, 0.0);
        c[l.obj_u] += obj_factor * l.obj_scale.scaler;
        for (i, &u) in l.g_u.iter().enumerate() {
            c[u] += lambda[i] * l.g_scale[i].scaler;
        }
        let model = &mut *self.model;
        crate::parallel::scope(&self.parallelism, || plan.compute(model, &l.tj, c))
            .map_err(EvalError::new)?;
        for (k, &(a, b)) in plan.structure.iter().enumerate() {
            values[k] = plan.values[k] / (l.x_scale[a].scaler * l.x_scale[b].scaler);
        }
        l.n_hess += 1;
        l.hess_time_s += t0.elapsed().as_secs_f64();
        Ok(())
    }
    fn intermediate(&mut self, stats: &IterationStats) -> bool {
        self.history.push(stats.clone());
        let Some(cb) = self.callback.as_mut() else {
            return true;
        };
        // The model holds the last point the solver evaluated: at an interior-point
        // iteration's report that is the accepted iterate (its derivatives were just taken).
        let l = &*self.layout;
        let x: Vec<f64> = l.x_u.iter().map(|&u| self.model.u[u]).collect();
        let g: Vec<f64> = l.g_u.iter().map(|&u| self.model.u[u]).collect();
        let at = Iterate {
            x: &x,
            g: &g,
            evaluated: l.last_run.is_set(),
            x_names: &l.x_names,
            g_names: &l.g_names,
        };
        cb(stats, &at)
    }
}
