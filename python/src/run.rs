//! `run_problem`'s keyword arguments as [`RunSettings`], and the result as a dict.

use crate::opts::Opts;
use crate::pyode::Abort;
use dymos::RunSettings;
use dymos::refine::{RefineMethod, RefineOptions};
use dymos::run::{IterationCallback, Recovery};
use dymos_nlp::{HessianMode, OptionValue};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt, PyString};
use std::path::{Path, PathBuf};

/// What a run writes after the solve: the recording and the plots' directory.
#[derive(Debug, Default)]
pub struct Outputs {
    /// `solution_record_file` (`None`: no recording).
    pub record: Option<PathBuf>,
    /// `plot_dir` when `make_plots=True`.
    pub plots: Option<PathBuf>,
}

/// `base` (the library's defaults, or a problem file's settings) with the keyword
/// arguments of `run_problem` put in, and what to write after the solve. The iteration
/// callback prints the log when asked and stops the solve once a Python exception (or
/// Ctrl-C) is kept in `abort`.
pub fn settings(
    base: RunSettings,
    kwargs: &Bound<PyAny>,
    abort: &Abort,
) -> PyResult<(RunSettings, Outputs)> {
    let mut o = Opts::new("run_problem", kwargs)?;
    let mut s = base;
    if let Some(path) = o.string("restart")? {
        s = s.restart(crate::record::restart_guess(Path::new(&path))?);
    }
    let record = o.string("solution_record_file")?.map(PathBuf::from);
    let make_plots = o.bool("make_plots")?.unwrap_or(false);
    let plot_dir = o.string("plot_dir")?.unwrap_or_else(|| "plots".into());
    let outputs = Outputs {
        record,
        plots: make_plots.then(|| PathBuf::from(plot_dir)),
    };
    if let Some(name) = o.string("optimizer")? {
        s = s.solver(&name);
    }
    if let Some(tol) = o.f64("tol")? {
        s.nlp.tol = tol;
    }
    if let Some(n) = o.usize("max_iter")? {
        s.nlp.max_iter = n;
    }
    if let Some(h) = o.string("hessian")? {
        s.nlp.hessian = match h.as_str() {
            "exact" => HessianMode::Exact,
            "lbfgs" => HessianMode::LimitedMemory,
            other => {
                return Err(PyValueError::new_err(format!(
                    "run_problem: hessian must be 'exact' or 'lbfgs', got '{other}'"
                )));
            }
        };
    }
    let print = o.usize("print_level")?;
    if let Some(b) = o.bool("simulate")?
        && b
    {
        s = s.simulate(true);
    }
    let method = o.string("refine_method")?;
    // The project builds options by their builders and not by struct literals;
    // `RefineOptions` has no builder, so its defaults are changed field by field.
    #[allow(clippy::field_reassign_with_default)]
    if let Some(limit) = o.usize("refine_iteration_limit")?
        && limit > 0
    {
        let mut r = RefineOptions::default();
        r.max_passes = limit;
        r.method = match method.as_deref() {
            Some("p") => RefineMethod::P,
            Some("h") => RefineMethod::H,
            Some("ph") => RefineMethod::Ph,
            _ => RefineMethod::Hp,
        };
        s = s.refine(r);
    }
    if let Some(false) = o.bool("recovery")? {
        s = s.recovery(Recovery::Off);
    }
    if let Some(opts) = o.take_dict("options")? {
        for (k, v) in opts.iter() {
            let name: String = k.extract()?;
            let value = if v.is_instance_of::<PyInt>() {
                OptionValue::Int(v.extract()?)
            } else if v.is_instance_of::<PyFloat>() {
                OptionValue::Num(v.extract()?)
            } else if v.is_instance_of::<PyString>() {
                OptionValue::Str(v.extract()?)
            } else {
                return Err(PyTypeError::new_err(format!(
                    "run_problem: option '{name}' must be an int, a float or a string"
                )));
            };
            s.nlp.options.retain(|(n, _)| *n != name);
            s.nlp.options.push((name, value));
        }
    }
    o.finish()?;
    let abort = abort.clone();
    let verbose = print.unwrap_or(0) > 0;
    s = s.on_iteration(IterationCallback::new(move |st| {
        Python::attach(|py| {
            if let Err(e) = py.check_signals() {
                abort.set(e);
            }
            if verbose {
                let line = format!(
                    "{:4} {:+.8e} {:.2e} {:.2e} {:5.1} {:.2e}",
                    st.iter,
                    st.objective,
                    st.inf_pr,
                    st.inf_du,
                    st.mu.log10(),
                    st.alpha_pr
                );
                // The log goes through Python's stdout (a notebook, pytest's capture).
                let _ = py
                    .import("builtins")
                    .and_then(|b| b.getattr("print"))
                    .and_then(|p| p.call1((line,)));
            }
        });
        !abort.is_set()
    }));
    Ok((s, outputs))
}

/// The result's summary: status, success, objective, iterations, message, solver, and the
/// attempts' statuses.
pub fn summary<'py>(py: Python<'py>, r: &dymos::RunResult) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("status", r.status.to_string())?;
    d.set_item("success", r.is_success())?;
    d.set_item("objective", r.objective)?;
    d.set_item("iterations", r.iterations)?;
    d.set_item("message", r.message.clone())?;
    d.set_item("solver", r.solver.clone())?;
    d.set_item("hessian", r.hessian.clone())?;
    d.set_item("n_vars", r.n_vars)?;
    d.set_item("n_cons", r.n_cons)?;
    d.set_item(
        "warnings",
        r.setup_warnings
            .iter()
            .chain(&r.warnings)
            .cloned()
            .collect::<Vec<_>>(),
    )?;
    Ok(d)
}
