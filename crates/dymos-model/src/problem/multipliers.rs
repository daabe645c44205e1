//! The constraint multipliers of the last solve, unscaled and by name.
//!
//! The solver works on the scaled NLP, whose Lagrangian is `s_f f + sum_i lambda_i s_i g_i`
//! (IPOPT's sign convention, objective scaler `s_f`, constraint scalers `s_i`). Divided by
//! `s_f`, it is the Lagrangian of the unscaled problem, `f + sum_i mu_i g_i`, with the
//! unscaled multipliers `mu_i = lambda_i s_i / s_f`: the sensitivity of the optimal
//! objective to the constraint's bound (up to sign), in the objective's units per the
//! constraint's units. Those are what these functions return.

use super::Problem;
use crate::error::ModelError;

/// One constraint row's multiplier at the last solution.
#[derive(Debug, Clone, PartialEq)]
pub struct ConstraintMultiplier {
    /// The constraint's name (as given to [`Problem::add_constraint`]).
    pub name: String,
    /// The flat index of the row within the constrained variable.
    pub index: usize,
    /// The unscaled constraint value at the solution.
    pub value: f64,
    /// The unscaled lower bound (`-inf` when none).
    pub lower: f64,
    /// The unscaled upper bound (`+inf` when none).
    pub upper: f64,
    /// The unscaled multiplier (IPOPT sign convention: the Lagrangian is `f + mu g`).
    pub multiplier: f64,
}

impl Problem {
    /// Keep the multipliers a solver returned (ignored when their length is wrong).
    pub(super) fn record_multipliers(&mut self, lambda: &[f64]) {
        let n_g = self.layout.as_ref().map_or(0, |l| l.g_names.len());
        self.last_lambda = (lambda.len() == n_g).then(|| lambda.to_vec());
    }

    /// Every constraint row with its value, bounds and unscaled multiplier at the last
    /// solution, in NLP order.
    ///
    /// # Errors
    /// [`ModelError::NotSetUp`] before setup; [`ModelError::BadProblem`] before a solve
    /// (or when the solver returned no multipliers).
    pub fn constraint_multipliers(&self) -> Result<Vec<ConstraintMultiplier>, ModelError> {
        let l = self.layout.as_ref().ok_or(ModelError::NotSetUp)?;
        let model = self.model.as_ref().ok_or(ModelError::NotSetUp)?;
        let lambda = self.last_lambda.as_ref().ok_or_else(|| {
            ModelError::BadProblem(
                "no multipliers: solve the problem (run_driver) before asking for them".into(),
            )
        })?;
        let s_f = l.obj_scale.scaler;
        Ok(l.g_names
            .iter()
            .enumerate()
            .map(|(i, (name, index))| {
                let sc = l.g_scale[i];
                let unscale = |b: f64| if b.is_finite() { sc.invert(b) } else { b };
                let (lo, hi) = (unscale(l.g_lb[i]), unscale(l.g_ub[i]));
                let (lower, upper) = if sc.scaler < 0.0 { (hi, lo) } else { (lo, hi) };
                ConstraintMultiplier {
                    name: name.clone(),
                    index: *index,
                    value: model.u[l.g_u[i]],
                    lower,
                    upper,
                    multiplier: lambda[i] * sc.scaler / s_f,
                }
            })
            .collect())
    }

    /// The unscaled multipliers of the constraint `name`, indexed by the flat index of
    /// each row (`None` for entries of the variable that are not constrained).
    ///
    /// # Errors
    /// As [`Problem::constraint_multipliers`], and [`ModelError::BadProblem`] when no
    /// constraint has this name.
    pub fn multipliers_of(&self, name: &str) -> Result<Vec<Option<f64>>, ModelError> {
        let all = self.constraint_multipliers()?;
        let rows: Vec<&ConstraintMultiplier> = all.iter().filter(|m| m.name == name).collect();
        if rows.is_empty() {
            return Err(ModelError::BadProblem(format!(
                "no constraint named '{name}'"
            )));
        }
        let n = rows.iter().map(|m| m.index + 1).max().unwrap_or(0);
        let mut out = vec![None; n];
        for m in rows {
            out[m.index] = Some(m.multiplier);
        }
        Ok(out)
    }
}
