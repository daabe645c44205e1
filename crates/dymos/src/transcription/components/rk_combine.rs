//! One Runge-Kutta combination for every segment at once: a stage state
//! `x0 + h sum_l a_kl f_l` or a step update `x0 + h sum_l b_l f_l`, with the step
//! `h = scale * dt/dstau` of each segment (`scale = 2 / steps`, since `dt/dstau` is half
//! the segment's duration).
//!
//! Chained in the model (stage states feed ODE instances whose rates feed the next
//! combination), these make the integration part of the model, so its totals and
//! Hessians are the model's exact ones. The output is bilinear in `dt/dstau` and the rates:
//! the Hessian has only the cross terms `d2 x / (d dt d f_l) = scale * w_l`.

use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Partials, Vals, ValsMut};

/// One state of a combination: name, size per segment, units of the state and of its rate.
pub(crate) struct RkVar {
    pub name: String,
    pub size: usize,
    pub units: Option<String>,
    pub rate_units: Option<String>,
}

/// `out:<s> = x0:<s> + scale * dt_dstau * sum_l w_l f<l>:<s>` per segment.
pub(crate) struct RkCombine {
    /// Number of segments (the vector dimension).
    pub n: usize,
    /// `h / (dt/dstau)`: `2 / steps`.
    pub scale: f64,
    /// The nonzero weights: (stage `l`, `w_l`).
    pub weights: Vec<(usize, f64)>,
    pub vars: Vec<RkVar>,
}

impl RkCombine {
    /// The rate input of stage `l` for state `s`.
    pub fn rate_input(l: usize, s: &str) -> String {
        format!("f{l}:{s}")
    }
    /// The initial-value input of state `s`.
    pub fn value_input(s: &str) -> String {
        format!("x0:{s}")
    }
}

impl ExplicitComponent for RkCombine {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        let unit = |v: &mut dymos_model::VarSpec, u: &Option<String>| {
            if let Some(u) = u {
                v.units(u);
            }
        };
        // Inputs in this order: per state x0 then its rates; dt_dstau last.
        let mut off = 0;
        let mut rate_offsets = Vec::new();
        for v in &self.vars {
            let m = n * v.size;
            unit(s.add_input(&Self::value_input(&v.name), m), &v.units);
            off += m;
            for &(l, _) in &self.weights {
                unit(s.add_input(&Self::rate_input(l, &v.name), m), &v.rate_units);
                rate_offsets.push(off);
                off += m;
            }
        }
        s.add_input("dt_dstau", n);
        let dt_off = off;
        let mut hess = Vec::new();
        let mut r = 0;
        for v in &self.vars {
            let (m, sz) = (n * v.size, v.size);
            unit(s.add_output(&v.name, m), &v.units);
            let diag: Vec<usize> = (0..m).collect();
            s.declare_partials_sparse(
                &v.name,
                &Self::value_input(&v.name),
                diag.clone(),
                diag.clone(),
            )
            .val(&vec![1.0; m]);
            for &(l, _) in &self.weights {
                s.declare_partials_sparse(
                    &v.name,
                    &Self::rate_input(l, &v.name),
                    diag.clone(),
                    diag.clone(),
                );
                let f_off = rate_offsets[r];
                r += 1;
                for k in 0..m {
                    hess.push((dt_off + k / sz, f_off + k));
                }
            }
            s.declare_partials_sparse(&v.name, "dt_dstau", diag, (0..m).map(|k| k / sz).collect());
        }
        s.declare_hessian(hess);
    }

    fn compute(&mut self, i: &Vals, o: &mut ValsMut) -> Result<(), EvalError> {
        let dt = &i["dt_dstau"];
        for v in &self.vars {
            let mut x = i[Self::value_input(&v.name).as_str()].to_vec();
            for &(l, w) in &self.weights {
                let f = &i[Self::rate_input(l, &v.name).as_str()];
                for (k, xk) in x.iter_mut().enumerate() {
                    *xk += self.scale * w * dt[k / v.size] * f[k];
                }
            }
            o.set(&v.name, &x);
        }
        Ok(())
    }

    fn compute_partials(&mut self, i: &Vals, p: &mut Partials) -> Result<(), EvalError> {
        let dt = &i["dt_dstau"];
        for v in &self.vars {
            let m = self.n * v.size;
            let mut sum = vec![0.0; m];
            for &(l, w) in &self.weights {
                let f = &i[Self::rate_input(l, &v.name).as_str()];
                let d = p
                    .get_mut(&v.name, &Self::rate_input(l, &v.name))
                    .expect("declared");
                for k in 0..m {
                    d[k] = self.scale * w * dt[k / v.size];
                    sum[k] += self.scale * w * f[k];
                }
            }
            p.get_mut(&v.name, "dt_dstau")
                .expect("declared")
                .copy_from_slice(&sum);
        }
        Ok(())
    }

    fn compute_hessian(&mut self, _i: &Vals, w: &Vals, h: &mut [f64]) -> Result<(), EvalError> {
        let mut q = 0;
        for v in &self.vars {
            let wv = &w[v.name.as_str()];
            for &(_, wl) in &self.weights {
                for &wk in wv.iter() {
                    h[q] = self.scale * wl * wk;
                    q += 1;
                }
            }
        }
        Ok(())
    }
}
