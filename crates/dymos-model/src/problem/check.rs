//! Checks users expect: partials against finite differences, totals against finite
//! differences of the converged model.

use super::Problem;
use crate::derivatives::{block_entry, eval_comp, linearize_comp};
use crate::error::ModelError;
use crate::model::CompKind;
use std::fmt;

/// One block of a partials check.
#[derive(Debug, Clone, PartialEq)]
pub struct PartialsRow {
    /// Component path.
    pub component: String,
    /// Output (or residual).
    pub of: String,
    /// Input or output.
    pub wrt: String,
    /// Whether the block was declared.
    pub declared: bool,
    /// Largest absolute difference between the given and the finite-difference values.
    pub max_abs_err: f64,
    /// Largest difference relative to the finite-difference block's largest magnitude.
    pub rel_err: f64,
}

/// The result of [`Problem::check_partials`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PartialsCheck {
    /// One row per (component, of, wrt) block with any nonzero.
    pub rows: Vec<PartialsRow>,
}

impl PartialsCheck {
    /// The largest relative error of any block (0 when all agree).
    pub fn worst_rel(&self) -> f64 {
        self.rows.iter().map(|r| r.rel_err).fold(0.0, f64::max)
    }
    /// Rows whose relative error exceeds `tol` (the mismatches).
    pub fn mismatches(&self, tol: f64) -> Vec<&PartialsRow> {
        self.rows.iter().filter(|r| r.rel_err > tol).collect()
    }
}

impl fmt::Display for PartialsCheck {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{:<30} {:<14} {:<14} {:>8} {:>12} {:>12}",
            "component", "of", "wrt", "declared", "max |err|", "rel err"
        )?;
        for r in &self.rows {
            let flag = if r.rel_err > 1e-5 {
                "  <-- mismatch"
            } else {
                ""
            };
            writeln!(
                f,
                "{:<30} {:<14} {:<14} {:>8} {:>12.3e} {:>12.3e}{flag}",
                r.component,
                r.of,
                r.wrt,
                if r.declared { "yes" } else { "NO" },
                r.max_abs_err,
                r.rel_err
            )?;
        }
        Ok(())
    }
}

/// The result of [`Problem::check_totals`].
#[derive(Debug, Clone, PartialEq)]
pub struct TotalsCheck {
    /// The computed totals (unscaled; rows objective then constraints).
    pub computed: Vec<Vec<f64>>,
    /// Central finite differences of the converged model.
    pub fd: Vec<Vec<f64>>,
    /// Largest absolute difference.
    pub max_abs_err: f64,
    /// Largest difference relative to the largest FD magnitude in its row (at least 1e-12).
    pub max_rel_err: f64,
}

impl Problem {
    /// Compare every component's partials with central finite differences at the current
    /// point (run the model first). Undeclared blocks with nonzero differences show as
    /// mismatches, so missing declarations are found too.
    pub fn check_partials(&mut self, step: f64) -> Result<PartialsCheck, ModelError> {
        let model = self.model_mut()?;
        let mut out = PartialsCheck::default();
        for c in 0..model.comps.len() {
            if matches!(model.comps[c].kind, CompKind::Ivc) {
                continue;
            }
            linearize_comp(model, c).map_err(ModelError::Evaluation)?;
            let implicit = matches!(model.comps[c].kind, CompKind::Implicit(_));
            let n_out = model.comps[c].u_range.len();
            let n_in = model.comps[c].in_layout.size();
            let n_wrt = n_in + if implicit { n_out } else { 0 };
            // fd[j][i] = d out_i / d wrt_j
            let mut fd = vec![vec![0.0; n_out]; n_wrt];
            let (mut plus, mut minus) = (vec![0.0; n_out], vec![0.0; n_out]);
            for (j, col) in fd.iter_mut().enumerate() {
                let start = model.comps[c].u_range.start;
                let get = |m: &crate::model::Model| {
                    if j < n_in {
                        m.comps[c].in_buf[j]
                    } else {
                        m.u[start + j - n_in]
                    }
                };
                let x0 = get(model);
                let h = step * x0.abs().max(1.0);
                set(model, c, j, n_in, x0 + h);
                eval_comp(model, c, &mut plus).map_err(ModelError::Evaluation)?;
                set(model, c, j, n_in, x0 - h);
                eval_comp(model, c, &mut minus).map_err(ModelError::Evaluation)?;
                set(model, c, j, n_in, x0);
                for i in 0..n_out {
                    col[i] = (plus[i] - minus[i]) / (2.0 * h);
                }
            }
            let comp = &model.comps[c];
            let wrt_names: Vec<(String, std::ops::Range<usize>)> = comp
                .in_layout
                .names()
                .iter()
                .enumerate()
                .map(|(k, n)| (n.clone(), comp.in_layout.range(k)))
                .chain(
                    comp.out_layout
                        .names()
                        .iter()
                        .enumerate()
                        .filter(|_| implicit)
                        .map(|(k, n)| {
                            let r = comp.out_layout.range(k);
                            (n.clone(), r.start + n_in..r.end + n_in)
                        }),
                )
                .collect();
            for (ok, of) in comp.out_layout.names().iter().enumerate() {
                let orange = comp.out_layout.range(ok);
                for (wrt, wrange) in &wrt_names {
                    let mut exact = vec![vec![0.0; wrange.len()]; orange.len()];
                    let decl = comp
                        .partials
                        .iter()
                        .position(|d| &d.of == of && &d.wrt == wrt);
                    if let Some(k) = decl {
                        let (d, b) = (&comp.partials[k], &comp.blocks[k]);
                        for e in 0..b.len {
                            let (r, cc) = block_entry(&d.structure, wrange.len(), e);
                            exact[r][cc] += comp.partial_vals[b.offset + e];
                        }
                    }
                    let (mut max_abs, mut mag) = (0.0f64, 0.0f64);
                    let mut any = decl.is_some();
                    for (r, row) in exact.iter().enumerate() {
                        for (cc, &ex) in row.iter().enumerate() {
                            let f = fd[wrange.start + cc][orange.start + r];
                            if f != 0.0 {
                                any = true;
                            }
                            max_abs = max_abs.max((ex - f).abs());
                            mag = mag.max(f.abs());
                        }
                    }
                    if any {
                        out.rows.push(PartialsRow {
                            component: comp.path.clone(),
                            of: of.clone(),
                            wrt: wrt.clone(),
                            declared: decl.is_some(),
                            max_abs_err: max_abs,
                            rel_err: max_abs / mag.max(1.0),
                        });
                    }
                }
            }
        }
        Ok(out)
    }

    /// Compare the total derivatives with central finite differences of the converged
    /// model (every design variable entry perturbed in turn, unscaled).
    pub fn check_totals(&mut self, step: f64) -> Result<TotalsCheck, ModelError> {
        let computed = self.compute_totals()?;
        let (model, layout) = self.parts()?;
        let of_u = layout.tj.of_u.clone();
        let x_u = layout.x_u.clone();
        let mut fd = vec![vec![0.0; x_u.len()]; of_u.len()];
        for (j, &u) in x_u.iter().enumerate() {
            let x0 = model.u[u];
            let h = step * x0.abs().max(1.0);
            let mut eval_at = |v: f64| -> Result<Vec<f64>, ModelError> {
                model.u[u] = v;
                crate::solvers::run_group(model, 0).map_err(ModelError::Evaluation)?;
                Ok(of_u.iter().map(|&o| model.u[o]).collect())
            };
            let p = eval_at(x0 + h)?;
            let m = eval_at(x0 - h)?;
            for i in 0..of_u.len() {
                fd[i][j] = (p[i] - m[i]) / (2.0 * h);
            }
            model.u[u] = x0;
        }
        crate::solvers::run_group(model, 0).map_err(ModelError::Evaluation)?;
        layout.invalidate();
        let (mut max_abs, mut max_rel) = (0.0f64, 0.0f64);
        for (row_c, row_f) in computed.iter().zip(&fd) {
            let mag = row_f.iter().fold(0.0f64, |a, v| a.max(v.abs())).max(1e-12);
            for (c, f) in row_c.iter().zip(row_f) {
                max_abs = max_abs.max((c - f).abs());
                max_rel = max_rel.max((c - f).abs() / mag);
            }
        }
        Ok(TotalsCheck {
            computed,
            fd,
            max_abs_err: max_abs,
            max_rel_err: max_rel,
        })
    }
}

fn set(model: &mut crate::model::Model, c: usize, j: usize, n_in: usize, v: f64) {
    if j < n_in {
        model.comps[c].in_buf[j] = v;
    } else {
        let s = model.comps[c].u_range.start;
        model.u[s + j - n_in] = v;
    }
}

/// The result of [`Problem::check_hessian`].
#[derive(Debug, Clone, PartialEq)]
pub struct HessianCheck {
    /// The exact Hessian of the (scaled) Lagrangian, dense and symmetric.
    pub exact: Vec<Vec<f64>>,
    /// Central differences of the Lagrangian's gradient.
    pub fd: Vec<Vec<f64>>,
    /// Largest absolute difference.
    pub max_abs_err: f64,
    /// Largest difference relative to the largest FD magnitude (at least 1).
    pub max_rel_err: f64,
}

impl Problem {
    /// Compare the exact Hessian of the scaled Lagrangian `obj_factor f + lambda^T g` at the
    /// current design point with central differences of its gradient. Errors when the model
    /// cannot give second derivatives.
    pub fn check_hessian(
        &mut self,
        obj_factor: f64,
        lambda: &[f64],
        step: f64,
    ) -> Result<HessianCheck, ModelError> {
        use dymos_nlp::Nlp;
        let mut nlp = super::nlp::ProblemNlp::new(self)?;
        let (n, m) = (nlp.n_vars(), nlp.n_cons());
        if lambda.len() != m {
            return Err(ModelError::BadProblem(format!(
                "{} multipliers given for {m} constraints",
                lambda.len()
            )));
        }
        let structure = nlp
            .hessian_structure()
            .ok_or_else(|| ModelError::BadProblem("this model provides no exact Hessian".into()))?;
        let mut x = vec![0.0; n];
        nlp.initial_point(&mut x);
        let ev = |e: dymos_nlp::EvalError| ModelError::Evaluation(e.message);
        let mut hv = vec![0.0; structure.len()];
        nlp.hessian_values(&x, obj_factor, lambda, &mut hv)
            .map_err(ev)?;
        let mut exact = vec![vec![0.0; n]; n];
        for (k, &(r, c)) in structure.iter().enumerate() {
            exact[r][c] += hv[k];
            if r != c {
                exact[c][r] += hv[k];
            }
        }
        let jac_s = nlp.jacobian_structure();
        let grad_l =
            |nlp: &mut super::nlp::ProblemNlp, x: &[f64]| -> Result<Vec<f64>, ModelError> {
                let mut g = vec![0.0; n];
                nlp.gradient(x, &mut g).map_err(ev)?;
                let mut jv = vec![0.0; jac_s.len()];
                nlp.jacobian_values(x, &mut jv).map_err(ev)?;
                let mut out: Vec<f64> = g.iter().map(|v| obj_factor * v).collect();
                for (k, &(r, c)) in jac_s.iter().enumerate() {
                    out[c] += lambda[r] * jv[k];
                }
                Ok(out)
            };
        let mut fd = vec![vec![0.0; n]; n];
        for j in 0..n {
            let h = step * x[j].abs().max(1.0);
            let mut xp = x.clone();
            xp[j] += h;
            let gp = grad_l(&mut nlp, &xp)?;
            xp[j] -= 2.0 * h;
            let gm = grad_l(&mut nlp, &xp)?;
            for i in 0..n {
                fd[i][j] = (gp[i] - gm[i]) / (2.0 * h);
            }
        }
        // Leave the model at the design point.
        let _ = nlp.objective(&x);
        let mag = fd.iter().flatten().fold(1.0f64, |a, v| a.max(v.abs()));
        let max_abs = exact
            .iter()
            .flatten()
            .zip(fd.iter().flatten())
            .fold(0.0f64, |a, (e, f)| a.max((e - f).abs()));
        Ok(HessianCheck {
            exact,
            fd,
            max_abs_err: max_abs,
            max_rel_err: max_abs / mag,
        })
    }
}
