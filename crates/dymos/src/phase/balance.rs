//! Boundary balances (Dymos' `phase.add_boundary_balance`): the phase's duration, or one of
//! its parameters, becomes an implicit output of the model, converged by Newton on the
//! phase's group so that a quantity takes a target value at the initial or final node. This
//! ends a phase at an event (a height of zero, a mass depleted) without the optimizer.
//!
//! The balance only makes sense where the boundary value depends on the balanced variable
//! inside the model: under explicit and Picard shooting the final states are integrated
//! from the duration and the parameters, with `solve_segments` on Radau or Gauss-Lobatto
//! they are solved from each segment's start (Newton converges the defects and the balance
//! together, as in Dymos), and in an analytic phase they are the closed-form solution's
//! outputs. Where the states are the optimizer's design values (Birkhoff, Radau or
//! Gauss-Lobatto without `solve_segments`, the final states of a backward integration) the
//! boundary value is independent of the balanced variable and the Newton matrix would be
//! singular: refused at set-up, as are the combinations that are singular under every
//! transcription (a duration balanced at the initial node).

use super::{Loc, Phase};
use crate::error::DymosError;
use crate::grid::Transcription;
use crate::ode_system::OdeSystem;
use crate::paths;
use crate::transcription::BalanceComp;
use crate::transcription::build::Build;

/// A boundary balance: `param` (`"t_duration"` or the name of one of the phase's own
/// parameters) is found by Newton so that `name` (a state, control, parameter, ODE output,
/// expression quantity or `time`) equals the target at the phase's boundary.
///
/// The balanced variable is no design variable of the optimizer (whatever `fix_duration`
/// or the parameter's `opt` say; Dymos asks for `fix_duration=True` to say the same). Its
/// Newton steps stay within [`bounds`](Self::bounds), by default the duration's
/// `duration_bounds` or the parameter's bounds, which keep the solve away from the trivial
/// root (a duration of zero ends a descent at its start height).
///
/// ```
/// # use dymos::{BoundaryBalance, Loc};
/// // End the phase when h = 0, with the duration between 1 and 100 time units.
/// let b = BoundaryBalance::new("t_duration", "h").target(0.0).loc(Loc::Final).bounds(1.0, 100.0);
/// # let _ = b;
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct BoundaryBalance {
    pub(crate) param: String,
    pub(crate) name: String,
    pub(crate) target: f64,
    pub(crate) loc: Loc,
    pub(crate) index: usize,
    pub(crate) bounds: Option<(f64, f64)>,
    pub(crate) res_ref: f64,
}

impl BoundaryBalance {
    /// Balance `param` (`"t_duration"` or a phase parameter) on the quantity `name`; by
    /// default `name` = 0 at the final node, entry 0.
    pub fn new(param: &str, name: &str) -> Self {
        BoundaryBalance {
            param: param.into(),
            name: name.into(),
            target: 0.0,
            loc: Loc::Final,
            index: 0,
            bounds: None,
            res_ref: 1.0,
        }
    }
    /// The value `name` must take (Dymos' `tgt_val`; default 0), in its units.
    pub fn target(mut self, v: f64) -> Self {
        self.target = v;
        self
    }
    /// Where `name` is evaluated (default [`Loc::Final`]).
    pub fn loc(mut self, loc: Loc) -> Self {
        self.loc = loc;
        self
    }
    /// The entry of a shaped `name` (flat, C order; default 0).
    pub fn index(mut self, i: usize) -> Self {
        self.index = i;
        self
    }
    /// Bounds the Newton steps on the balanced variable are clamped to (Dymos' `lower`,
    /// `upper`).
    pub fn bounds(mut self, lower: f64, upper: f64) -> Self {
        self.bounds = Some((lower, upper));
        self
    }
    /// The residual's reference magnitude: Newton converges `(value - target) / res_ref`
    /// (default 1).
    pub fn res_ref(mut self, r: f64) -> Self {
        self.res_ref = r;
        self
    }
}

impl<O: OdeSystem> Phase<O> {
    /// Find the duration or a parameter by Newton so that a quantity takes a target value at
    /// a boundary (Dymos' `add_boundary_balance`); see [`BoundaryBalance`]. Supported under
    /// explicit and Picard shooting, where the boundary values are integrated, under Radau
    /// and Gauss-Lobatto with every state solved by `solve_segments`, and on analytic grids;
    /// refused at set-up where the boundary value is a design value (Birkhoff, collocation
    /// without `solve_segments`).
    ///
    /// Newton converges the whole phase group, so under multiple shooting the segments
    /// after the first start from their design values: without the optimizer (a bare
    /// `run_model`) the balance holds for those values, and the optimizer closes the
    /// continuity constraints.
    ///
    /// ```
    /// # use dymos::BoundaryBalance;
    /// # fn f<O: dymos::OdeSystem>(p: &mut dymos::Phase<O>) {
    /// p.add_boundary_balance(BoundaryBalance::new("t_duration", "h").bounds(1.0, 100.0));
    /// # }
    /// ```
    pub fn add_boundary_balance(&mut self, b: BoundaryBalance) -> &mut Self {
        self.balances.push(b);
        self
    }

    /// Whether `param` (`t_duration` or `parameters:<p>`'s `p`) is balanced.
    pub(crate) fn balanced(&self, param: &str) -> bool {
        self.balances.iter().any(|b| b.param == param)
    }

    /// Refuse the balances this phase cannot solve, before anything is built.
    pub(crate) fn check_balances(&self, tr: Transcription) -> Result<(), DymosError> {
        let err = |b: &BoundaryBalance, reason: String| DymosError::BoundaryBalance {
            phase: self.name.clone(),
            param: b.param.clone(),
            name: b.name.clone(),
            reason,
        };
        for (k, b) in self.balances.iter().enumerate() {
            // Where the transcription makes the boundary value a design value, independent
            // of the balanced variable, the method refuses (the Newton matrix would be
            // singular).
            if let Some(fix) = tr.balance_refusal(self, b) {
                return Err(DymosError::UnsupportedByTranscription {
                    phase: self.name.clone(),
                    option: format!("the boundary balance of '{}' on '{}'", b.param, b.name),
                    transcription: tr.method_name(),
                    fix,
                });
            }
            if self.balances[..k].iter().any(|a| a.param == b.param) {
                return Err(err(
                    b,
                    "the variable is balanced twice; give it one balance (one residual per balanced variable)".into(),
                ));
            }
            if !b.res_ref.is_finite() || b.res_ref == 0.0 {
                return Err(err(
                    b,
                    format!("res_ref = {}; give a finite nonzero reference", b.res_ref),
                ));
            }
            if !b.target.is_finite() {
                return Err(err(b, format!("target {}; give a finite value", b.target)));
            }
            if let Some((lo, hi)) = b.bounds
                && (lo.is_nan() || hi.is_nan() || lo > hi)
            {
                return Err(err(b, format!("bounds ({lo}, {hi}); give lower <= upper")));
            }
            let is_state = self.states.iter().any(|(s, _)| s == &b.name);
            let is_control = self.controls.iter().any(|(c, _)| {
                b.name == *c || b.name == format!("{c}_rate") || b.name == format!("{c}_rate2")
            });
            if b.param == "t_duration" {
                if b.loc == Loc::Initial {
                    return Err(err(
                        b,
                        "a quantity at the initial node does not depend on the duration (the Newton matrix is singular); balance it at Loc::Final, or balance t_duration on a final value".into(),
                    ));
                }
            } else if let Some((_, o)) = self.params.iter().find(|(p, _)| p == &b.param) {
                if o.connected {
                    return Err(err(
                        b,
                        "the parameter's value is connected from outside the phase (a trajectory parameter or another system); balance a parameter the phase owns".into(),
                    ));
                }
                if o.val.len() != 1 {
                    return Err(err(
                        b,
                        format!(
                            "the parameter has {} entries; a balance solves one scalar: balance a scalar parameter",
                            o.val.len()
                        ),
                    ));
                }
                if b.loc == Loc::Initial && (is_state || is_control || b.name == "time") {
                    return Err(err(
                        b,
                        "the initial value of a state, control or time does not depend on a parameter (the Newton matrix is singular); balance it at Loc::Final, or on an ODE output".into(),
                    ));
                }
            } else {
                let params: Vec<&str> = self.params.iter().map(|(p, _)| p.as_str()).collect();
                return Err(err(
                    b,
                    format!(
                        "the balanced variable must be 't_duration' or one of the phase's parameters ({}); fix the name, or add the parameter (add_parameter)",
                        if params.is_empty() {
                            "none".into()
                        } else {
                            params.join(", ")
                        }
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl<O: OdeSystem> Build<'_, O> {
    /// Add the balance components (after every other system, so that the first pass runs
    /// the phase from the guesses) and set the phase group's solver
    /// ([`Build::phase_solver`], also for solved segments).
    pub fn boundary_balances(&mut self) -> Result<(), DymosError> {
        let ph = self.ph;
        for (k, b) in ph.balances.iter().enumerate() {
            let node = match b.loc {
                Loc::Initial => 0,
                Loc::Final => self.n - 1,
            };
            let (src, idx) = self.locate(&b.name, node, Some(b.index), false)?;
            let (output, units, val, default_bounds) = if b.param == "t_duration" {
                let t = &ph.time;
                (
                    "t_duration".to_string(),
                    t.units.clone(),
                    t.duration,
                    t.duration_bounds,
                )
            } else {
                let (_, o) = ph
                    .params
                    .iter()
                    .find(|(p, _)| p == &b.param)
                    .ok_or_else(|| self.err(&b.param, "no such parameter".into()))?;
                (
                    paths::parameter(&b.param),
                    o.units.clone(),
                    o.val[0],
                    o.bounds,
                )
            };
            let (lower, upper) = b.bounds.unwrap_or(default_bounds);
            let comp = format!("balance_{k}");
            self.g.add_implicit(
                &comp,
                BalanceComp {
                    output: output.clone(),
                    units,
                    val,
                    lower,
                    upper,
                    target: b.target,
                    res_ref: b.res_ref,
                },
                &[output.as_str()],
            );
            self.g.connect_indices(&src, &format!("{comp}.value"), idx);
        }
        self.phase_solver();
        Ok(())
    }
}
