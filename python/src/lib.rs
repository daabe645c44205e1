//! `dymos_rs._core`: the Rust side of the Python package `dymos_rs` (issue 18).
//!
//! The pure-Python layer (`dymos_rs/`) records a trajectory as Dymos' calls give it and
//! hands it here at `Problem.setup()`; this module poses it through the phase API
//! ([`spec`]), wraps Python ODE classes as model components ([`pyode`]), and solves and
//! reads back the problem ([`CoreProblem`], [`run`]). Errors of the core are raised as
//! `dymos_rs.DymosError` with the core's message.

mod opts;
mod pyode;
mod record;
mod run;
mod spec;

use dymos::OptimalControlProblem;
use dymos_model::DerivMode;
use pyo3::prelude::*;

pyo3::create_exception!(
    dymos_rs,
    DymosError,
    pyo3::exceptions::PyRuntimeError,
    "An error of the dymos-rs core (a bad option, an unknown variable, a failed set-up), with its message."
);

/// The core's error as a Python `DymosError` carrying its message.
pub(crate) fn dymos_err(e: impl std::fmt::Display) -> PyErr {
    DymosError::new_err(e.to_string())
}

/// A set-up problem: the optimal-control problem, the run settings of its problem file (if
/// it came from one), the kept Python exception of an ODE, and the last run's result.
#[pyclass(unsendable, module = "dymos_rs._core")]
pub struct CoreProblem {
    oc: OptimalControlProblem,
    file_settings: Option<dymos::RunSettings>,
    abort: pyode::Abort,
    last: Option<dymos::RunResult>,
}

impl CoreProblem {
    /// `r`, or the Python exception an ODE raised meanwhile (which explains the failure).
    fn check<T>(&self, r: Result<T, impl std::fmt::Display>) -> PyResult<T> {
        if let Some(e) = self.abort.take() {
            return Err(e);
        }
        r.map_err(dymos_err)
    }
}

#[pymethods]
impl CoreProblem {
    /// The phases' names, in order.
    fn phase_names(&self) -> Vec<String> {
        self.oc.phase_names()
    }

    /// Set a phase's initial time and duration.
    fn set_time(&mut self, phase: &str, t_initial: f64, t_duration: f64) -> PyResult<()> {
        let r = self.oc.set_time(phase, t_initial, t_duration);
        self.check(r)
    }

    /// Guess a state or control as a line from `start` to `end`.
    fn set_linear_guess(
        &mut self,
        phase: &str,
        name: &str,
        start: Vec<f64>,
        end: Vec<f64>,
    ) -> PyResult<()> {
        let r = self.oc.set_linear_guess(phase, name, &start, &end);
        self.check(r)
    }

    /// Guess a state or control from samples at absolute `times` (`kind` linear or cubic).
    fn set_guess(
        &mut self,
        phase: &str,
        name: &str,
        times: Vec<f64>,
        values: Vec<f64>,
        kind: &str,
    ) -> PyResult<()> {
        let kind = match kind {
            "cubic" => dymos::Interp::Cubic,
            _ => dymos::Interp::Linear,
        };
        let r = self.oc.set_guess_with(phase, name, &times, &values, kind);
        self.check(r)
    }

    /// Set a phase parameter's value.
    fn set_parameter(&mut self, phase: &str, name: &str, val: Vec<f64>) -> PyResult<()> {
        let r = self.oc.set_parameter(phase, name, &val);
        self.check(r)
    }

    /// A model variable by its path (`phase0.t_initial`, `phase0.states:x`, ...).
    fn get_model_val(&self, path: &str) -> PyResult<Vec<f64>> {
        self.oc.problem().get_val(path).map_err(|e| {
            dymos_err(format!(
                "'{path}': {e} (paths read: traj.<phase>.timeseries.<var>, traj.<phase>.t_initial, t_duration, states:<name>, controls:<name>, parameters:<name>)"
            ))
        })
    }

    /// The units of a model variable (`None`: unitless), for `get_val`/`set_val(units=)`.
    fn model_units(&self, path: &str) -> PyResult<Option<String>> {
        self.oc
            .problem()
            .units_of(path)
            .map_err(|e| dymos_err(format!("'{path}': {e}")))
    }

    /// Set a model variable by its path.
    fn set_model_val(&mut self, path: &str, val: Vec<f64>) -> PyResult<()> {
        let r = self.oc.problem_mut().set_val(path, &val);
        r.map_err(|e| dymos_err(format!("'{path}': {e}")))
    }

    /// A timeseries variable: its values node-major, its size per node and its units.
    fn timeseries(&self, phase: &str, name: &str) -> PyResult<(Vec<f64>, usize, Option<String>)> {
        let v = self.oc.timeseries(phase, name).map_err(dymos_err)?;
        let n = self.oc.timeseries(phase, "time").map_err(dymos_err)?.len();
        let units = self.oc.timeseries_units(phase, name).map_err(dymos_err)?;
        let size = v.len().checked_div(n).unwrap_or(1);
        Ok((v, size, units))
    }

    /// Evaluate the model once at the current values (Dymos' `run_model`), so that the
    /// timeseries show the guess.
    fn run_model(&mut self) -> PyResult<()> {
        let r = self.oc.problem_mut().run_model();
        self.check(r)
    }

    /// Every phase's timeseries as `(label, values)` columns.
    fn timeseries_table(&self) -> PyResult<Vec<(String, Vec<f64>)>> {
        self.oc.timeseries_table().map_err(dymos_err)
    }

    /// The last run's simulation as `(label, values)` columns (empty without one).
    fn simulation_table(&self) -> Vec<(String, Vec<f64>)> {
        self.last
            .as_ref()
            .map(|r| r.simulation_table())
            .unwrap_or_default()
    }

    /// Solve with the settings dict of `run_problem`; the summary of the result as a dict.
    fn run<'py>(
        &mut self,
        py: Python<'py>,
        settings: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        let base = self.file_settings.clone().unwrap_or_default();
        let (s, outputs) = run::settings(base, settings, &self.abort)?;
        let r = dymos::run_problem(&mut self.oc, &s);
        let r = self.check(r)?;
        let d = run::summary(py, &r)?;
        if let Some(path) = &outputs.record {
            record::write_solution(path, &r)?;
        }
        if let Some(dir) = &outputs.plots {
            d.set_item("plots", record::write_plots(dir, &r)?)?;
        }
        self.last = Some(r);
        Ok(d)
    }
}

/// Pose and set up the trajectory recorded by the Python layer.
#[pyfunction]
fn build(spec: &Bound<PyAny>) -> PyResult<CoreProblem> {
    let abort = pyode::Abort::default();
    let traj = spec::trajectory(spec, &abort)?;
    let oc = OptimalControlProblem::new(traj, DerivMode::Auto);
    if let Some(e) = abort.take() {
        return Err(e);
    }
    Ok(CoreProblem {
        oc: oc.map_err(dymos_err)?,
        file_settings: None,
        abort,
        last: None,
    })
}

/// Read, check and pose a problem file (with `--set` style overrides), with its guesses
/// and its run settings.
#[pyfunction]
fn load(path: &str, sets: Vec<String>) -> PyResult<CoreProblem> {
    let file =
        dymos_file::ProblemFile::load(std::path::Path::new(path), &sets).map_err(dymos_err)?;
    let oc = file.pose(DerivMode::Auto).map_err(dymos_err)?;
    Ok(CoreProblem {
        oc,
        file_settings: Some(file.run_settings().map_err(dymos_err)?),
        abort: pyode::Abort::default(),
        last: None,
    })
}

/// `(scale, offset)` with `to = (from + offset) * scale` (OpenMDAO's `unit_conversion`).
#[pyfunction]
#[pyo3(signature = (from, to))]
fn unit_conversion(from: Option<&str>, to: Option<&str>) -> PyResult<(f64, f64)> {
    dymos_model::units::conversion(from, to).map_err(dymos_err)
}

/// The extension module.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("DymosError", m.py().get_type::<DymosError>())?;
    m.add_class::<CoreProblem>()?;
    m.add_function(wrap_pyfunction!(build, m)?)?;
    m.add_function(wrap_pyfunction!(load, m)?)?;
    m.add_function(wrap_pyfunction!(unit_conversion, m)?)?;
    Ok(())
}
