//! A trajectory of phases as an optimization problem: guesses in, timeseries out.

mod params;

use crate::error::DymosError;
use crate::paths;
use crate::phase::PhaseLayout;
use crate::simulate::{PhaseData, SimulateOptions, Simulation, simulate_phase};
use crate::trajectory::{AnyPhase, Trajectory};
use dymos_model::{DerivMode, DriverResult, Problem};
use dymos_nlp::{NlpSettings, NlpSolver};

/// An optimal-control problem: the trajectory transcribed into a [`Problem`]. Guesses go in
/// ([`set_time`](Self::set_time), [`set_linear_guess`](Self::set_linear_guess),
/// [`set_guess`](Self::set_guess), [`set_parameter`](Self::set_parameter)), a backend solves
/// it ([`run_driver`](Self::run_driver)), and the solution comes out by phase and variable
/// ([`timeseries`](Self::timeseries), [`final_value`](Self::final_value),
/// [`timeseries_table`](Self::timeseries_table), [`simulate`](Self::simulate)).
///
/// The minimum-time double integrator: from rest at `x = 0` to rest at `x = 1` with
/// `|x''| <= 1`. Full thrust for half the way and full braking for the rest gives
/// `t_f = 2` and `x = 1/2` at `t = 1`; the switch falls on a segment boundary, so the
/// grid holds the answer exactly.
///
/// ```
/// use dymos::prelude::*;
/// #[derive(Clone)]
/// struct DoubleIntegrator;
/// impl Ode for DoubleIntegrator {
///     fn setup(&mut self, s: &mut AdSetup) {
///         s.add_input("u", 1).units("m/s**2");
///         s.add_output("u_sq", 1).units("m**2/s**4");
///     }
///     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
///         o.set("u_sq", i.scalar("u") * i.scalar("u"));
///     }
/// }
/// let mut phase = Phase::new("go", DoubleIntegrator, GridSpec::radau(4, 3));
/// phase.set_time_options(TimeOptions::new().duration_bounds(0.5, 5.0));
/// let rest = |rate: &str, units: &str| StateOptions::new(rate).units(units).fix_initial(true).fix_final(true);
/// phase.add_state("x", rest("v", "m"));
/// phase.add_state("v", rest("u", "m/s"));
/// phase.add_control("u", ControlOptions::new().units("m/s**2").bounds(-1.0, 1.0).continuity(false, false));
/// phase.add_objective("time", Loc::Final, 1.0);
/// let mut traj = Trajectory::new();
/// let ph = traj.add_phase(phase);
///
/// let mut p = OptimalControlProblem::new(traj, DerivMode::Auto)?;
/// p.set_time(&ph, 0.0, 3.0)?;
/// p.set_linear_guess(&ph, "x", &[0.0], &[1.0])?;
/// // A guess from samples (time, value), interpolated onto the nodes.
/// p.set_guess(&ph, "v", &[0.0, 1.5, 3.0], &[0.0, 0.6, 0.0])?;
/// p.run_driver(&*default_solver(), &NlpSettings::default())?;
///
/// let t_f = p.final_value(&ph, "time")?;
/// assert!((t_f - 2.0).abs() < 1e-6, "t_f = {t_f}");
/// let (t, x) = (p.timeseries(&ph, "time")?, p.timeseries(&ph, "x")?);
/// let mid = t.iter().position(|t| (t - 1.0).abs() < 1e-6).expect("a node at the switch");
/// assert!((x[mid] - 0.5).abs() < 1e-6);
/// // Every timeseries column at once, labelled by phase and variable.
/// let table = p.timeseries_table()?;
/// assert_eq!(table[0].0, "go.time");
/// assert!(table.iter().any(|(label, col)| label == "go.u_sq" && col.len() == t.len()));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub struct OptimalControlProblem {
    problem: Problem,
    pub(crate) layouts: Vec<PhaseLayout>,
    pub(crate) phases: Vec<Box<dyn AnyPhase>>,
    /// What the problem was built from, to re-transcribe on new grids (`None` when it holds
    /// systems beside the trajectory).
    source: Option<crate::builder::ProblemBuilder>,
    /// Set-up warnings (see [`warnings`](Self::warnings)).
    pub(crate) warnings: Vec<String>,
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
            warnings: Vec::new(),
        }
    }

    /// What the set-up found likely ill-posed but did not refuse, one sentence each naming
    /// the phase, the variable and the option (e.g. a minimum-time phase whose duration has
    /// no lower bound, which is unbounded below). Empty when nothing was found.
    pub fn warnings(&self) -> &[String] {
        &self.warnings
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
        // An analytic phase has no rates to integrate (its states are the ODE's outputs).
        for (phase, g) in self.grids() {
            if let Some(r) = g.transcription.simulate_refusal() {
                return Err(r.error(&phase, g.transcription.name()));
            }
        }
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
                        .get_val(&l.path(&paths::parameter(p)))
                        .map(|v| (p.clone(), v))
                })
                .collect::<Result<Vec<_>, _>>()?;
            let polynomials = crate::simulate::polynomial_data(self, l, &model)?;
            let data = PhaseData {
                name: l.name.clone(),
                time,
                segments,
                controls,
                params,
                polynomials,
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

    pub(crate) fn layout(&self, phase: &str) -> Result<&PhaseLayout, DymosError> {
        self.layouts
            .iter()
            .find(|l| l.name == phase)
            .ok_or_else(|| DymosError::UnknownPhase(phase.into()))
    }

    /// The names of the phases, in the order they were added.
    pub fn phase_names(&self) -> Vec<String> {
        self.layouts.iter().map(|l| l.name.clone()).collect()
    }

    /// The states, controls and polynomial controls of `phase` (what
    /// [`set_guess`](Self::set_guess) accepts), each with its per-node size, in that order.
    pub fn guess_variables(&self, phase: &str) -> Result<Vec<(String, usize)>, DymosError> {
        let l = self.layout(phase)?;
        Ok(l.states
            .iter()
            .map(|(n, s, _)| (n.clone(), *s))
            .chain(l.controls.iter().map(|(n, s, _)| (n.clone(), *s)))
            .chain(
                l.polynomial_controls
                    .iter()
                    .map(|p| (p.name.clone(), p.size)),
            )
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
        let bad = |reason: String| DymosError::Phase {
            phase: phase.into(),
            variable: "time".into(),
            reason,
        };
        if !t_initial.is_finite() || !t_duration.is_finite() {
            return Err(bad(format!(
                "set_time was given initial {t_initial} and duration {t_duration}; give finite values"
            )));
        }
        // A non-positive duration in a minimum-time phase whose duration has no lower bound
        // would be walked to negative time (phase-level guesses are refused at set-up too).
        let duration = l.path(paths::T_DURATION);
        let unbounded_below = self
            .problem
            .design_vars()
            .iter()
            .any(|(n, dv)| *n == duration && dv.lower == f64::NEG_INFINITY);
        let minimizes_time = self
            .problem
            .objective()
            .is_some_and(|(n, o)| *n == l.path(paths::TIME) && o.scaling.scaler > 0.0);
        if t_duration <= 0.0 && unbounded_below && minimizes_time {
            return Err(bad(format!(
                "set_time was given duration {t_duration} and the duration has no lower bound in a minimum-time problem: the solver would walk to negative time; give a positive duration and a lower bound (TimeOptions::duration_bounds(0.0, ..))"
            )));
        }
        // A connected initial time comes from elsewhere.
        if !l.input_initial.iter().any(|s| s == "time") {
            self.problem
                .set_val(&l.path(paths::T_INITIAL), &[t_initial])?;
        }
        self.problem
            .set_val(&l.path(paths::T_DURATION), &[t_duration])?;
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
        let (path, taus, size) = self.guess_target(&l, name).map_err(bad)?;
        if start.len() != size || end.len() != size {
            return Err(bad(format!("the guess needs {size} values at each end")));
        }
        crate::guess::check_finite(start)
            .and_then(|_| crate::guess::check_finite(end))
            .map_err(bad)?;
        let mut v = Vec::with_capacity(taus.len() * size);
        for &tau in &taus {
            let s = 0.5 * (tau + 1.0);
            v.extend((0..size).map(|e| start[e] + s * (end[e] - start[e])));
        }
        self.problem.set_val(&path, &v)?;
        Ok(())
    }

    /// Guess a state, control or polynomial control from a few `(time, value)` points,
    /// interpolated linearly (and extrapolated linearly beyond the first and last point)
    /// onto every node the transcription needs. `times` are absolute, at the phase's current
    /// initial time and duration (set those first with [`set_time`](Self::set_time));
    /// `values` hold the variable's per-node size entries for each time, point-major.
    /// [`set_guess_with`](Self::set_guess_with) interpolates by a cubic spline instead.
    pub fn set_guess(
        &mut self,
        phase: &str,
        name: &str,
        times: &[f64],
        values: &[f64],
    ) -> Result<(), DymosError> {
        self.set_guess_with(phase, name, times, values, crate::Interp::Linear)
    }

    /// [`set_guess`](Self::set_guess) with the interpolation `kind`: linear, or the
    /// not-a-knot cubic spline of Dymos' `phase.interp(kind='cubic')` (at least 4 points).
    pub fn set_guess_with(
        &mut self,
        phase: &str,
        name: &str,
        times: &[f64],
        values: &[f64],
        kind: crate::Interp,
    ) -> Result<(), DymosError> {
        let l = self.layout(phase)?.clone();
        let bad = |reason: String| DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason,
        };
        let (path, taus, size) = self.guess_target(&l, name).map_err(bad)?;
        crate::guess::check_samples(times, values, size, kind).map_err(bad)?;
        let t0 = self.problem.get_val(&l.path(paths::T_INITIAL))?[0];
        let dt = self.problem.get_val(&l.path(paths::T_DURATION))?[0];
        let at: Vec<f64> = taus.iter().map(|tau| t0 + 0.5 * (tau + 1.0) * dt).collect();
        let v = crate::guess::interpolate(times, values, size, kind, &at);
        self.problem.set_val(&path, &v)?;
        Ok(())
    }

    /// The design-value array of a state, control or polynomial control, the phase tau of
    /// each value, and its size.
    pub(crate) fn guess_target(
        &self,
        l: &PhaseLayout,
        name: &str,
    ) -> Result<(String, Vec<f64>, usize), String> {
        if let Some((_, sz, _)) = l.states.iter().find(|s| s.0 == name) {
            let var = l.state_design_var(name);
            Ok((
                l.path(&format!("{var}:{name}")),
                l.state_input_ptau.clone(),
                *sz,
            ))
        } else if let Some((_, sz, _)) = l.controls.iter().find(|c| c.0 == name) {
            let taus = l.control_input_ptau.clone();
            Ok((l.path(&paths::control(name)), taus, *sz))
        } else if let Some(p) = l.polynomial_controls.iter().find(|p| p.name == name) {
            Ok((
                l.path(&paths::polynomial_control(name)),
                p.tau.clone(),
                p.size,
            ))
        } else {
            let names: Vec<&str> = l
                .states
                .iter()
                .map(|s| s.0.as_str())
                .chain(l.controls.iter().map(|c| c.0.as_str()))
                .chain(l.polynomial_controls.iter().map(|p| p.name.as_str()))
                .collect();
            Err(format!(
                "is not a state or control (nor a polynomial control) of this phase; guess one of: {} (time with set_time, parameters with set_parameter)",
                names.join(", ")
            ))
        }
    }

    /// Set a trajectory parameter's value (one added with `Trajectory::add_parameter`).
    pub fn set_trajectory_parameter(&mut self, name: &str, val: &[f64]) -> Result<(), DymosError> {
        if let Some(v) = val.iter().find(|v| !v.is_finite()) {
            return Err(DymosError::Phase {
                phase: "(trajectory)".into(),
                variable: name.into(),
                reason: format!("set_trajectory_parameter was given {v}; give finite values"),
            });
        }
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
        let bad = |reason: String| DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason,
        };
        let Some((_, size)) = l.params.iter().find(|p| p.0 == name) else {
            let known: Vec<&str> = l.params.iter().map(|p| p.0.as_str()).collect();
            return Err(bad(format!(
                "is not a parameter of this phase (its parameters: {}); add it with Phase::add_parameter",
                known.join(", ")
            )));
        };
        if val.len() != *size {
            return Err(bad(format!(
                "set_parameter was given {} values but the parameter has {size}; give one per element",
                val.len()
            )));
        }
        if let Some(v) = val.iter().find(|v| !v.is_finite()) {
            return Err(bad(format!(
                "set_parameter was given {v}; give finite values"
            )));
        }
        self.problem
            .set_val(&l.path(&paths::parameter(name)), val)?;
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

    /// The values of `name` (`time`, a state, control, `<control>_rate`, an ODE output, a
    /// quantity given as `name = expression`, or a parameter with [`include_timeseries`](crate::ParameterOptions::include_timeseries),
    /// repeated) at every node of the phase, node-major (`size` entries per node).
    pub fn timeseries(&self, phase: &str, name: &str) -> Result<Vec<f64>, DymosError> {
        let l = self.layout(phase)?;
        if name == "time" {
            return Ok(self.problem.get_val(&l.path(paths::TIME))?);
        }
        if let Some((_, sz, _)) = l.states.iter().find(|s| s.0 == name) {
            // Gauss-Lobatto phases interleave every node's state in `state_all`.
            // (Probed with `has_val`: a failed `get_val` builds a suggestion list.)
            let all = l.path(&paths::state_all(name));
            if self.problem.has_val(&all) {
                return Ok(self.problem.get_val(&all)?);
            }
            let v = self.problem.get_val(&l.path(&paths::state(name)))?;
            return Ok(l
                .state_input_of_node
                .iter()
                .flat_map(|&k| v[k * sz..(k + 1) * sz].to_vec())
                .collect());
        }
        if l.controls.iter().any(|c| c.0 == name) {
            return Ok(self.problem.get_val(&l.path(&paths::control_value(name)))?);
        }
        if let Some(c) = l.controls.iter().find(|c| name == format!("{}_rate", c.0)) {
            return Ok(self.problem.get_val(&l.path(&paths::control_rate(&c.0)))?);
        }
        if let Some(c) = l.controls.iter().find(|c| name == format!("{}_rate2", c.0)) {
            let path = l.path(&paths::control_rate2(&c.0));
            if !self.problem.has_val(&path) {
                return Err(DymosError::Phase {
                    phase: phase.into(),
                    variable: name.into(),
                    reason: format!(
                        "is the second rate of control '{}', which this phase does not compute (it does when the ODE, a constraint or the objective uses it, or with rate2 continuity)",
                        c.0
                    ),
                });
            }
            return Ok(self.problem.get_val(&path)?);
        }
        if let Some((path, _)) = l.polynomial(name) {
            return Ok(self.problem.get_val(&l.path(&path))?);
        }
        if l.outputs.iter().any(|o| o.0 == name) {
            return Ok(self.problem.get_val(&l.path(&paths::ode_output(name)))?);
        }
        if let Some((path, _)) = l.expression(name).and_then(|_| l.locate(name, None)) {
            return Ok(self.problem.get_val(&l.path(&path))?);
        }
        if let Some(v) = self.parameter_timeseries(l, name) {
            return v;
        }
        Err(DymosError::Phase {
            phase: phase.into(),
            variable: name.into(),
            reason: "is not in the timeseries (time, states, controls, control rates, polynomial controls and their rates, ODE outputs, expression quantities, parameters with include_timeseries)"
                .into(),
        })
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
    /// control rate, ODE output, expression quantity and parameter with
    /// [`include_timeseries`](crate::ParameterOptions::include_timeseries) (vector entries
    /// as `name[k]`), one value per node.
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
            for p in &l.polynomial_controls {
                for suffix in ["", "_rate", "_rate2"] {
                    vars.push((format!("{}{suffix}", p.name), p.size));
                }
            }
            vars.extend(l.outputs.iter().map(|(n, s, _)| (n.clone(), *s)));
            vars.extend(l.expressions.iter().map(|(n, _)| (n.clone(), 1)));
            vars.extend(
                l.param_details
                    .iter()
                    .filter(|p| p.in_timeseries)
                    .map(|p| (p.name.clone(), p.size)),
            );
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
