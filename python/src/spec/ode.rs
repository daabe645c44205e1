//! A phase's ODE (an [`ExprOde`] with its tables, or a Python ODE class) and its grid (the
//! transcription object's dict: Radau, Gauss-Lobatto, Birkhoff, explicit or Picard
//! shooting, with Dymos' keyword names).

use crate::opts::Opts;
use crate::pyode::{self, Abort, PyOdeSpec, Var};
use dymos::ExprOde;
use dymos::expr::{Method, Table};
use dymos::grid::{
    BirkhoffNodes, GridSpec, PicardDirection, PicardSolver, RungeKutta, SolveSegments,
    Transcription,
};
use dymos_components::interp::GridInterp;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use std::sync::Arc;

fn method(name: &str) -> PyResult<Method> {
    Ok(match name {
        "linear" => Method::Linear,
        "cubic" => Method::Cubic,
        "natural-cubic" => Method::NaturalCubic,
        "akima" => Method::Akima,
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown table method '{other}' (linear, cubic, natural-cubic, akima)"
            )));
        }
    })
}

/// A `dymos_rs.Table` from its dict: a grid of numbers, or a long- or wide-form CSV file.
fn table(name: &str, spec: &Bound<PyAny>) -> PyResult<Table> {
    let mut o = Opts::new(format!("ExprODE table '{name}'"), spec)?;
    let kind = o.string("kind")?.unwrap_or_default();
    let m = method(&o.string("method")?.unwrap_or_else(|| "cubic".into()))?;
    let fail = |e: &dyn std::fmt::Display| crate::dymos_err(format!("table '{name}': {e}"));
    let t = match kind.as_str() {
        "grid" => {
            let axes = o.take::<Vec<Vec<f64>>>("axes")?.unwrap_or_default();
            let values = o.take::<Vec<f64>>("values")?.unwrap_or_default();
            Table::new(GridInterp::new(axes, &values, m).map_err(|e| fail(&e))?)
        }
        "csv" => {
            let path = o.string("path")?.unwrap_or_default();
            let inputs = o.take::<Vec<String>>("inputs")?.unwrap_or_default();
            let output = o.string("output")?.unwrap_or_default();
            let inputs: Vec<&str> = inputs.iter().map(String::as_str).collect();
            Table::from_csv(&path, &inputs, &output, m).map_err(|e| fail(&e))?
        }
        "wide" => {
            let path = o.string("path")?.unwrap_or_default();
            Table::from_csv_wide(&path, m).map_err(|e| fail(&e))?
        }
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown table kind '{other}'"
            )));
        }
    };
    o.finish()?;
    Ok(t)
}

/// The `ExprODE` of its spec tuple `("expr", inputs, outputs, constants, tables)`.
pub fn expr_ode(spec: &Bound<PyAny>) -> PyResult<ExprOde> {
    type ExprSpec<'py> = (
        String,
        Vec<(String, Option<String>, usize)>,
        Vec<(String, String, Option<String>, bool)>,
        Vec<(String, f64)>,
        Vec<(String, Bound<'py, PyAny>)>,
    );
    let (_, inputs, outputs, constants, tables): ExprSpec = spec.extract()?;
    let mut ode = ExprOde::new();
    for (name, value) in &constants {
        ode = ode.constant(name, *value);
    }
    for (name, t) in &tables {
        ode = ode.table(name, table(name, t)?);
    }
    for (name, units, size) in &inputs {
        ode = if *size == 1 {
            ode.input(name, units.as_deref())
        } else {
            ode.input_array(name, *size, units.as_deref())
        };
    }
    for (name, expr, units, local) in &outputs {
        ode = if *local {
            ode.local(name, expr)
        } else {
            ode.output(name, expr, units.as_deref())
        };
    }
    ode.build().map_err(crate::dymos_err)
}

/// A Python ODE class as a model component.
pub fn py_ode(spec: &Bound<PyAny>, abort: &Abort) -> PyResult<dymos::OdeModel> {
    type PySpec<'py> = (
        String,
        Bound<'py, PyAny>,
        Vec<(String, usize, Option<String>)>,
        Vec<(String, usize, Option<String>)>,
        Vec<(String, String)>,
    );
    let (_, factory, inputs, outputs, pairs): PySpec = spec.extract()?;
    let vars = |v: Vec<(String, usize, Option<String>)>| {
        v.into_iter()
            .map(|(name, size, units)| Var { name, size, units })
            .collect()
    };
    let spec = PyOdeSpec {
        factory: Arc::new(factory.unbind()),
        inputs: vars(inputs),
        outputs: vars(outputs),
        pairs,
    };
    Ok(pyode::ode_model(spec, abort.clone()))
}

fn nodes(o: &mut Opts) -> PyResult<BirkhoffNodes> {
    match o.string("grid_type")?.as_deref() {
        None | Some("cgl") => Ok(BirkhoffNodes::Cgl),
        Some("lgl") => Ok(BirkhoffNodes::Lgl),
        Some(other) => Err(PyValueError::new_err(format!(
            "{}: grid_type must be 'cgl' or 'lgl', got '{other}'",
            o.what
        ))),
    }
}

/// The grid of a transcription's dict (`Radau(...)._spec()`, ...).
pub fn grid(spec: &Bound<PyAny>) -> PyResult<GridSpec> {
    let mut o = Opts::new("transcription", spec)?;
    let kind = o.string("kind")?.unwrap_or_default();
    o.what = format!("dm.{kind}()");
    let segments = o.usize("num_segments")?.unwrap_or(1);
    let order = o.usize("order")?.unwrap_or(3);
    let g: GridSpec = match kind.as_str() {
        "Radau" | "GaussLobatto" => {
            let t = if kind == "Radau" {
                Transcription::Radau
            } else {
                Transcription::GaussLobatto
            };
            let mut g = GridSpec::new(t, segments, order);
            if let Some(s) = o.string("solve_segments")? {
                let s = SolveSegments::from_key(&s).ok_or_else(|| {
                    PyValueError::new_err(format!(
                        "{}: solve_segments must be False, 'forward' or 'backward', got '{s}'",
                        o.what
                    ))
                })?;
                g = g.with_solve_segments(s);
            }
            g
        }
        "Birkhoff" => {
            let n = o.usize("num_nodes")?.unwrap_or(3);
            GridSpec::birkhoff(n).with_birkhoff_nodes(nodes(&mut o)?)
        }
        "ExplicitShooting" => {
            let m = o.string("method")?.unwrap_or_else(|| "rk4".into());
            let m = RungeKutta::from_key(&m).ok_or_else(|| {
                PyValueError::new_err(format!("{}: unknown method '{m}'", o.what))
            })?;
            let mut g = GridSpec::explicit_shooting(segments, order).with_method(m);
            if let Some(n) = o.usize("num_steps_per_segment")? {
                g = g.with_steps(n);
            }
            g.into()
        }
        "PicardShooting" => {
            let n = o.usize("nodes_per_seg")?.unwrap_or(10);
            let mut g = GridSpec::picard_shooting(segments, n).with_grid_type(nodes(&mut o)?);
            if o.string("solve_segments")?.as_deref() == Some("backward") {
                g = g.with_direction(PicardDirection::Backward);
            }
            if o.string("ode_nonlinear_solver")?.as_deref() == Some("gauss-seidel") {
                g = g.with_solver(PicardSolver::GaussSeidel);
            }
            g.into()
        }
        other => {
            return Err(PyValueError::new_err(format!(
                "unknown transcription '{other}'"
            )));
        }
    };
    let mut g = o.apply(g, "segment_ends", GridSpec::with_segment_ends)?;
    g = o.apply(g, "compressed", GridSpec::with_compressed)?;
    o.finish()?;
    Ok(g)
}
