//! A trajectory of phases as an optimization problem: guesses in, timeseries out.

use crate::error::DymosError;
use crate::phase::PhaseLayout;
use crate::simulate::{PhaseData, SimulateOptions, Simulation, simulate_phase};
use crate::trajectory::{AnyPhase, Trajectory};
use dymos_model::{DerivMode, DriverResult, Problem};
use dymos_nlp::{NlpSettings, NlpSolver};

/// An optimal-control problem: the trajectory transcribed into a [`Problem`].
pub struct OptimalControlProblem {
    problem: Problem,
    pub(crate) layouts: Vec<PhaseLayout>,
    pub(crate) phases: Vec<Box<dyn AnyPhase>>,
    /// What the problem was built from, to re-transcribe on new grids (`None` when it holds
    /// systems beside the trajectory).
    source: Option<crate::builder::ProblemBuilder>,
}

impl OptimalControlProblem {
    /// Transcribe and set up, with the given total-derivative mode. To embed the
    /// trajectory in a larger model, use [`ProblemBuilder`](crate::ProblemBuilder).
    pub fn new(traj: Trajectory, mode: DerivMode) -> Result<Self, DymosError> {
        crate::builder::ProblemBuilder::new(traj).build(mode)
    }

    pub(crate) fn from_parts(
        problem: Problem,
        layouts: Vec<PhaseLayout>,
        phases: Vec<Box<dyn AnyPhase>>,
    ) -> Self {
        OptimalControlProblem {
            problem,
            layouts,
            phases,
            source: None,
        }
    }

    pub(crate) fn set_source(&mut self, source: Option<crate::builder::ProblemBuilder>) {
        self.source = source;
    }

    pub(crate) fn source(&self) -> Option<&crate::builder::ProblemBuilder> {
        self.source.as_ref()
    }

    pub(crate) fn layouts(&self) -> &[PhaseLayout] {
        &self.layouts
    }

    pub(crate) fn phases(&self) -> &[Box<dyn AnyPhase>] {
        &self.phases
    }

    /// Integrate every phase's ODE explicitly from its solved initial states, with its
    /// controls interpolated from the current solution and its parameters (see
    /// [`crate::simulate`]); a failure is a [`SimStatus::Failed`](crate::SimStatus) phase
    /// holding the nodes it reached.
    pub fn simulate(&self, opts: &SimulateOptions) -> Result<Simulation, DymosError> {
        let mut out = Vec::new();
        for (ph, l) in self.phases.iter().zip(&self.layouts) {
            let model = ph.sim_model()?;
            let time = self.timeseries(&l.name, "time")?;
            let mut segments = Vec::new();
            let mut start = 0;
            for k in 1..=l.node_segment.len() {
                if k == l.node_segment.len() || l.node_segment[k] != l.node_segment[k - 1] {
                    segments.push(start..k);
                    start = k;
                }
            }
            let controls = model
                .controls
                .iter()
                .map(|(c, _)| self.timeseries(&l.name, c))
                .collect::<Result<Vec<_>, _>>()?;
            let states = model
                .states
                .iter()
                .map(|s| self.timeseries(&l.name, &s.0))
                .collect::<Result<Vec<_>, _>>()?;
            let params = l
                .params
                .iter()
                .map(|(p, _)| {
                    self.problem
                        .get_val(&l.path(&format!("parameters:{p}")))
                        .map(|v| (p.clone(), v))
                })
                .collect::<Result<Vec<_>, _>>()?;
            let data = PhaseData {
                name: l.name.clone(),
                time,
                segments,
                controls,
                params,
                states,
            };
            out.push(simulate_phase(model, &data, opts));
        }
        Ok(Simulation { phases: out })
    }

    /// The layout and grid of a phase.
    pub(crate) fn phase_grid(
        &self,
        phase: &str,
    ) -> Result<(&PhaseLayout, &crate::grid::GridSpec), DymosError> {
        let i = self
            .layouts
            .iter()
            .position(|l| l.name == phase)
            .ok_or_else(|| DymosError::UnknownPhase(phase.into()))?;
        Ok((&self.layouts[i], self.phases[i].grid_spec()))
    }

    fn layout(&self, phase: &str) -> Result<&PhaseLayout, DymosError> {
        self.layouts
            .iter()
            .find(|l| l.name == phase)
            .ok_or_else(|| DymosError::UnknownPhase(phase.into()))
    }

    /// The names of the phases, in the order they were added.
    pub fn phase_names(&self) -> Vec<String> {
        self.layouts.iter().map(|l| l.name.clone()).collect()
    }

    /// The states and controls of `phase` (what [`set_guess`](Self::set_guess) accepts),
    /// each with its per-node size: the states first, then the controls.
    pub fn guess_variables(&self, phase: &str) -> Result<Vec<(String, usize)>, DymosError> {
        let l = self.layout(phase)?;
        Ok(l.states
            .iter()
            .map(|(n, s, _)| (n.clone(), *s))
            .chain(l.controls.iter().map(|(n, s, _)| (n.clone(), *s)))
            .collect())
    }

    /// The underlying model problem.
    pub fn problem(&self) -> &Problem {
        &self.problem
    }

    /// The underlying model problem, by value.
    pub fn into_problem(self) -> Problem {
        self.problem
    }

    /// The underlying model problem, mutable.
    pub fn problem_mut(&mut self) -> &mut Problem {
        &mut self.problem
    }

    /// Set a phase's initial time and duration (guesses, or the fixed values).
    pub fn set_time(
        &mut self,
        phase: &str,
        t_initial: f64,
        t_duration: f64,
    ) -> Result<(), DymosError> {
        let l = self.layout(phase)?.clone();
        // A connected initial time comes from elsewhere.
        if !l.input_initial.iter().any(|s| s == "time") {
            self.problem.set_val(&l.path("t_initial"), &[t_initial])?;
        }
        self.problem.set_val(&l.path("t_duration"), &[t_duration])?;
        Ok(())
    }

    /// Guess a state (or control) as a straight line from `start` to `end` over the phase
    /// (each of the variable's per-node size).
    pub fn set_linear_guess(
        &mut self,
        phase: &str,
        name: &str,
        start: &[f64],
        end: &[f64],
    ) -> Result<(), DymosError> {
        let l = self.layout(phase)?.clone();
        let bad = |reason: String| DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason,
        };
        let (path, nodes, size) = self.guess_target(&l, name).map_err(bad)?;
        if start.len() != size || end.len() != size {
            return Err(bad(format!("the guess needs {size} values at each end")));
        }
        let mut v = Vec::with_capacity(nodes.len() * size);
        for &node in &nodes {
            let s = 0.5 * (l.ptau[node] + 1.0);
            v.extend((0..size).map(|e| start[e] + s * (end[e] - start[e])));
        }
        self.problem.set_val(&path, &v)?;
        Ok(())
    }

    /// Guess a state or control from a few `(time, value)` points, interpolated linearly
    /// (and extrapolated linearly beyond the first and last point) onto every node the
    /// transcription needs. `times` are absolute, at the phase's current initial time and
    /// duration (set those first with [`set_time`](Self::set_time)); `values` hold the
    /// variable's per-node size entries for each time, point-major.
    pub fn set_guess(
        &mut self,
        phase: &str,
        name: &str,
        times: &[f64],
        values: &[f64],
    ) -> Result<(), DymosError> {
        let l = self.layout(phase)?.clone();
        let bad = |reason: String| DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason,
        };
        let (path, nodes, size) = self.guess_target(&l, name).map_err(bad)?;
        if times.is_empty() || values.len() != times.len() * size {
            return Err(bad(format!(
                "the guess needs {size} value(s) per time point: {} times but {} values",
                times.len(),
                values.len()
            )));
        }
        if times.iter().any(|t| !t.is_finite()) || times.windows(2).any(|w| w[1] <= w[0]) {
            return Err(bad(
                "guess times must be finite and strictly increasing".into()
            ));
        }
        let t0 = self.problem.get_val(&l.path("t_initial"))?[0];
        let dt = self.problem.get_val(&l.path("t_duration"))?[0];
        let mut v = Vec::with_capacity(nodes.len() * size);
        for &node in &nodes {
            let t = t0 + 0.5 * (l.ptau[node] + 1.0) * dt;
            v.extend((0..size).map(|e| interp_linear(times, values, size, e, t)));
        }
        self.problem.set_val(&path, &v)?;
        Ok(())
    }

    /// The design-value array of a state or control, the node of each value, and its size.
    fn guess_target(
        &self,
        l: &PhaseLayout,
        name: &str,
    ) -> Result<(String, Vec<usize>, usize), String> {
        if let Some((_, sz, _)) = l.states.iter().find(|s| s.0 == name) {
            let mut nodes = vec![0usize; l.n_state_inputs];
            for (node, &k) in l.state_input_of_node.iter().enumerate().rev() {
                nodes[k] = node;
            }
            let var = if l.input_initial.iter().any(|s| s == name) {
                "free_states"
            } else {
                "states"
            };
            Ok((l.path(&format!("{var}:{name}")), nodes, *sz))
        } else if let Some((_, sz, _)) = l.controls.iter().find(|c| c.0 == name) {
            Ok((
                l.path(&format!("controls:{name}")),
                l.control_input_node.clone(),
                *sz,
            ))
        } else {
            Err("is not a state or control of this phase (set time with set_time, parameters with set_parameter)".into())
        }
    }

    /// Set a trajectory parameter's value (one added with `Trajectory::add_parameter`).
    pub fn set_trajectory_parameter(&mut self, name: &str, val: &[f64]) -> Result<(), DymosError> {
        self.problem
            .set_val(&format!("traj.parameters:{name}"), val)
            .map_err(|_| DymosError::Phase {
                phase: "(trajectory)".into(),
                variable: name.into(),
                reason: "is not an unconnected trajectory parameter; add it with Trajectory::add_parameter".into(),
            })
    }

    /// Set a parameter's value.
    pub fn set_parameter(
        &mut self,
        phase: &str,
        name: &str,
        val: &[f64],
    ) -> Result<(), DymosError> {
        let l = self.layout(phase)?.clone();
        self.problem
            .set_val(&l.path(&format!("parameters:{name}")), val)?;
        Ok(())
    }

    /// Solve, with `settings` plus the collocation defaults of
    /// [`collocation_settings`](crate::run::collocation_settings) (the settings
    /// [`run_problem`](crate::run_problem) and the `dymos` command use; options set in
    /// `settings` win). To hand the backend exactly `settings`, call
    /// [`Problem::run_driver`] on [`problem_mut`](Self::problem_mut).
    pub fn run_driver(
        &mut self,
        solver: &dyn NlpSolver,
        settings: &NlpSettings,
    ) -> Result<DriverResult, DymosError> {
        let tuned = crate::run::collocation_settings(solver.name(), settings);
        Ok(self.problem.run_driver(solver, &tuned)?)
    }

    /// The values of `name` (`time`, a state, control, `<control>_rate`, or an ODE output) at
    /// every node of the phase, node-major (`size` entries per node).
    pub fn timeseries(&self, phase: &str, name: &str) -> Result<Vec<f64>, DymosError> {
        let l = self.layout(phase)?;
        if name == "time" {
            return Ok(self.problem.get_val(&l.path("t"))?);
        }
        if let Some((_, sz, _)) = l.states.iter().find(|s| s.0 == name) {
            // Gauss-Lobatto phases interleave every node's state in `state_all`.
            if let Ok(v) = self.problem.get_val(&l.path(&format!("state_all.{name}"))) {
                return Ok(v);
            }
            let v = self.problem.get_val(&l.path(&format!("states:{name}")))?;
            return Ok(l
                .state_input_of_node
                .iter()
                .flat_map(|&k| v[k * sz..(k + 1) * sz].to_vec())
                .collect());
        }
        if l.controls.iter().any(|c| c.0 == name) {
            return Ok(self.problem.get_val(&l.path(&format!("ci_{name}.u")))?);
        }
        if let Some(c) = l.controls.iter().find(|c| name == format!("{}_rate", c.0)) {
            return Ok(self
                .problem
                .get_val(&l.path(&format!("ci_{}.u_rate", c.0)))?);
        }
        if let Some(c) = l.controls.iter().find(|c| name == format!("{}_rate2", c.0)) {
            return Ok(self
                .problem
                .get_val(&l.path(&format!("ci2_{}.u_rate2", c.0)))?);
        }
        if l.outputs.iter().any(|o| o.0 == name) {
            return Ok(self.problem.get_val(&l.path(&format!("rhs.{name}")))?);
        }
        Err(DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason: "is not in the timeseries (time, states, controls, control rates, ODE outputs)"
                .into(),
        })
    }

    /// The value of `name` at the phase's last node.
    pub fn final_value(&self, phase: &str, name: &str) -> Result<Vec<f64>, DymosError> {
        let v = self.timeseries(phase, name)?;
        let n = self.layout(phase)?.ptau.len();
        let sz = v.len() / n;
        Ok(v[v.len() - sz..].to_vec())
    }

    /// Units of a timeseries variable of a phase (as [`timeseries`](Self::timeseries) names
    /// it); `None` when unitless.
    pub fn timeseries_units(&self, phase: &str, name: &str) -> Result<Option<String>, DymosError> {
        Ok(self.layout(phase)?.units_of(name))
    }

    /// The units of every column of [`timeseries_table`](Self::timeseries_table), by label.
    pub fn timeseries_table_units(&self) -> Result<Vec<(String, Option<String>)>, DymosError> {
        let mut out = Vec::new();
        for (label, _) in self.timeseries_table()? {
            let (phase, rest) = label.split_once('.').unwrap_or(("", label.as_str()));
            let name = rest.split('[').next().unwrap_or(rest);
            out.push((label.clone(), self.layout(phase)?.units_of(name)));
        }
        Ok(out)
    }

    /// Every phase's timeseries as named columns: `<phase>.time`, then each state, control,
    /// control rate and ODE output (vector entries as `name[k]`), one value per node.
    pub fn timeseries_table(&self) -> Result<Vec<(String, Vec<f64>)>, DymosError> {
        let mut cols = Vec::new();
        for l in &self.layouts {
            let mut vars: Vec<(String, usize)> = vec![("time".into(), 1)];
            vars.extend(l.states.iter().map(|(n, s, _)| (n.clone(), *s)));
            vars.extend(l.controls.iter().map(|(n, s, _)| (n.clone(), *s)));
            vars.extend(l.controls.iter().map(|(n, s, _)| (format!("{n}_rate"), *s)));
            // Second rates only where the phase computes them.
            vars.extend(
                l.controls
                    .iter()
                    .map(|(n, s, _)| (format!("{n}_rate2"), *s))
                    .filter(|(n, _)| self.timeseries(&l.name, n).is_ok()),
            );
            vars.extend(l.outputs.iter().map(|(n, s, _)| (n.clone(), *s)));
            for (name, size) in vars {
                let v = self.timeseries(&l.name, &name)?;
                for e in 0..size {
                    let col: Vec<f64> = v.iter().skip(e).step_by(size).copied().collect();
                    let label = if size == 1 {
                        format!("{}.{name}", l.name)
                    } else {
                        format!("{}.{name}[{e}]", l.name)
                    };
                    cols.push((label, col));
                }
            }
        }
        Ok(cols)
    }
}

/// Entry `e` of a point-major table of `size`-sized values at time `t`, linear between the
/// points and extrapolated linearly beyond them.
fn interp_linear(times: &[f64], values: &[f64], size: usize, e: usize, t: f64) -> f64 {
    let m = times.len();
    if m == 1 {
        return values[e];
    }
    let k = times.partition_point(|&x| x <= t).clamp(1, m - 1);
    let (ta, tb) = (times[k - 1], times[k]);
    let (a, b) = (values[(k - 1) * size + e], values[k * size + e]);
    a + (b - a) * (t - ta) / (tb - ta)
}
