//! The trajectory the Python layer recorded (`Trajectory._spec()`: plain dicts, lists and
//! tuples of Dymos' option names), posed through the phase API with the builder methods.
//!
//! The Python layer has already refused unknown keywords; here every key of an option dict
//! is consumed, and one left over is an error naming it (a mismatch between the two layers
//! is never ignored).

mod ode;
mod options;

use crate::opts::Opts;
use crate::pyode::Abort;
use dymos::{Loc, OdeSystem, Phase, Trajectory};
use ode::{expr_ode, grid, py_ode};
use options::{
    bound, control_options, objective_options, parameter_options, polynomial_options,
    state_options, strs, time_options,
};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

fn loc(s: &str) -> PyResult<Loc> {
    match s {
        "initial" => Ok(Loc::Initial),
        "final" => Ok(Loc::Final),
        other => Err(PyValueError::new_err(format!(
            "loc must be 'initial' or 'final', got '{other}'"
        ))),
    }
}

fn get<'py>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Bound<'py, PyAny>> {
    d.get_item(key)?
        .ok_or_else(|| PyValueError::new_err(format!("phase spec lacks '{key}'")))
}

fn list<'py>(d: &Bound<'py, PyDict>, key: &str) -> PyResult<Vec<Bound<'py, PyAny>>> {
    Ok(get(d, key)?.cast_into::<PyList>()?.iter().collect())
}

/// Apply the recorded options of a phase to `phase`.
fn fill<O: OdeSystem>(phase: &mut Phase<O>, d: &Bound<PyDict>, name: &str) -> PyResult<()> {
    let mut t = Opts::new(format!("phase '{name}' set_time_options"), &get(d, "time")?)?;
    phase.set_time_options(time_options(&mut t)?);
    t.finish()?;
    for item in list(d, "states")? {
        let (s, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_state('{s}')"), &opts)?;
        phase.add_state(&s, state_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "controls")? {
        let (c, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_control('{c}')"), &opts)?;
        phase.add_control(&c, control_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "polynomial_controls")? {
        let (c, opts): (String, Bound<PyAny>) = item.extract()?;
        let what = format!("phase '{name}' add_polynomial_control('{c}')");
        let mut o = Opts::new(what, &opts)?;
        phase.add_polynomial_control(&c, polynomial_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "parameters")? {
        let (p, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_parameter('{p}')"), &opts)?;
        phase.add_parameter(&p, parameter_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "boundary")? {
        let (v, l, opts): (String, String, Bound<PyAny>) = item.extract()?;
        let what = format!("phase '{name}' add_boundary_constraint('{v}')");
        let mut o = Opts::new(what, &opts)?;
        phase.add_boundary_constraint(&v, loc(&l)?, bound(&mut o)?, None);
        o.finish()?;
    }
    for item in list(d, "path")? {
        let (v, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_path_constraint('{v}')"), &opts)?;
        phase.add_path_constraint(&v, bound(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "objectives")? {
        let (v, l, opts): (String, String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("phase '{name}' add_objective('{v}')"), &opts)?;
        phase.add_objective_with(&v, loc(&l)?, objective_options(&mut o)?);
        o.finish()?;
    }
    for item in list(d, "timeseries")? {
        let v: String = item.extract()?;
        phase.add_timeseries_output(&v, None);
    }
    Ok(())
}

/// Pose the trajectory of `spec` (the Python `Trajectory._spec()`).
pub fn trajectory(spec: &Bound<PyAny>, abort: &Abort) -> PyResult<Trajectory> {
    let spec = spec.cast::<PyDict>()?;
    let mut traj = Trajectory::new();
    for ph in list(spec, "phases")? {
        let d = ph.cast::<PyDict>()?;
        let name: String = get(d, "name")?.extract()?;
        let ode = get(d, "ode")?;
        let kind: String = ode.get_item(0)?.extract()?;
        match kind.as_str() {
            "expr" => {
                let mut phase =
                    Phase::new(&name, expr_ode(&ode)?, grid(&get(d, "transcription")?)?);
                fill(&mut phase, d, &name)?;
                traj.add_phase(phase);
            }
            "python" => {
                let mut phase = Phase::new(
                    &name,
                    py_ode(&ode, abort)?,
                    grid(&get(d, "transcription")?)?,
                );
                fill(&mut phase, d, &name)?;
                traj.add_phase(phase);
            }
            other => return Err(PyValueError::new_err(format!("unknown ODE kind '{other}'"))),
        }
    }
    for item in list(spec, "links")? {
        let (phases, vars, connected): (Vec<String>, Vec<String>, bool) = item.extract()?;
        if connected {
            traj.link_phases_connected(&strs(&phases), &strs(&vars))
                .map_err(crate::dymos_err)?;
        } else {
            traj.link_phases(&strs(&phases), &strs(&vars));
        }
    }
    for item in list(spec, "parameters")? {
        let (p, opts): (String, Bound<PyAny>) = item.extract()?;
        let mut o = Opts::new(format!("trajectory add_parameter('{p}')"), &opts)?;
        traj.add_parameter(&p, parameter_options(&mut o)?);
        o.finish()?;
    }
    Ok(traj)
}
