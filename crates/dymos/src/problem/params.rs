//! Reading parameters back after a solve: a phase's or the trajectory's, as one value or as
//! a vector, and as a timeseries column when the parameter asks for one.

use super::OptimalControlProblem;
use crate::error::DymosError;
use crate::paths;
use crate::phase::PhaseLayout;

impl OptimalControlProblem {
    /// The value of a scalar parameter of `phase` (its solved value when optimized, the
    /// trajectory's when it comes from a trajectory parameter). A vector parameter is an
    /// error that points to [`parameter_values`](Self::parameter_values).
    pub fn parameter_value(&self, phase: &str, name: &str) -> Result<f64, DymosError> {
        scalar(phase, name, self.parameter_values(phase, name)?)
    }

    /// The values of a parameter of `phase` (flat, row-major).
    pub fn parameter_values(&self, phase: &str, name: &str) -> Result<Vec<f64>, DymosError> {
        let l = self.layout(phase)?;
        if l.param(name).is_none() {
            return Err(DymosError::Phase {
                phase: phase.into(),
                variable: name.into(),
                reason: format!(
                    "is not a parameter of this phase (its parameters: {}); add it with Phase::add_parameter or Trajectory::add_parameter",
                    names(l)
                ),
            });
        }
        Ok(self.problem().get_val(&l.path(&paths::parameter(name)))?)
    }

    /// The value of a scalar trajectory parameter (one added with
    /// `Trajectory::add_parameter` and not connected from another system).
    pub fn trajectory_parameter_value(&self, name: &str) -> Result<f64, DymosError> {
        scalar(
            "(trajectory)",
            name,
            self.trajectory_parameter_values(name)?,
        )
    }

    /// The values of a trajectory parameter (flat, row-major).
    pub fn trajectory_parameter_values(&self, name: &str) -> Result<Vec<f64>, DymosError> {
        self.problem()
            .get_val(&format!("traj.parameters:{name}"))
            .map_err(|_| DymosError::Phase {
                phase: "(trajectory)".into(),
                variable: name.into(),
                reason: "is not an unconnected trajectory parameter; add it with Trajectory::add_parameter (a connected one is read from its source, or with parameter_values of a phase that uses it)".into(),
            })
    }

    /// A parameter as a timeseries: its value repeated at every node, node-major; only for
    /// a parameter with [`include_timeseries`](crate::ParameterOptions::include_timeseries).
    pub(super) fn parameter_timeseries(
        &self,
        l: &PhaseLayout,
        name: &str,
    ) -> Option<Result<Vec<f64>, DymosError>> {
        let p = l.param(name)?;
        if !p.in_timeseries {
            return Some(Err(DymosError::Phase {
                phase: l.name.clone(),
                variable: name.into(),
                reason: "is a parameter that is not in the timeseries; set ParameterOptions::include_timeseries(true), or read it with parameter_values".into(),
            }));
        }
        let n = l.ptau.len();
        Some(
            self.parameter_values(&l.name, name)
                .map(|v| (0..n).flat_map(|_| v.iter().copied()).collect()),
        )
    }
}

fn names(l: &PhaseLayout) -> String {
    let v: Vec<&str> = l.param_details.iter().map(|p| p.name.as_str()).collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}

fn scalar(phase: &str, name: &str, v: Vec<f64>) -> Result<f64, DymosError> {
    match v.as_slice() {
        [x] => Ok(*x),
        _ => Err(DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason: format!(
                "has {} entries, not one; read it with parameter_values (or trajectory_parameter_values)",
                v.len()
            ),
        }),
    }
}
