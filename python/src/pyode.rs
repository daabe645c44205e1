//! A Python ODE class as a component of the model: its vectorized `compute` is called once
//! per evaluation over all nodes, and its partials (complex step or finite differences in
//! the Python layer, `dymos_rs/ode.py`) once per input column.
//!
//! A Python exception inside the user's code is kept in the shared [`Abort`] slot, the
//! evaluation fails, and every later evaluation fails at once without calling Python; the
//! iteration callback then stops the solve, and the binding raises the kept exception.

use dymos::OdeModel;
use dymos_model::{ComponentSetup, EvalError, ExplicitComponent, Group, Partials, Vals, ValsMut};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::sync::{Arc, Mutex};

/// The first Python exception raised by a user's code during a solve (or a Ctrl-C).
#[derive(Clone, Default)]
pub struct Abort(Arc<Mutex<Option<PyErr>>>);

impl Abort {
    /// Keep `e` unless an earlier exception is kept already.
    pub fn set(&self, e: PyErr) {
        if let Ok(mut slot) = self.0.lock()
            && slot.is_none()
        {
            *slot = Some(e);
        }
    }
    /// Whether an exception is kept.
    pub fn is_set(&self) -> bool {
        self.0.lock().map(|s| s.is_some()).unwrap_or(true)
    }
    /// Take the kept exception out.
    pub fn take(&self) -> Option<PyErr> {
        self.0.lock().ok().and_then(|mut s| s.take())
    }
}

/// One per-node variable: name, entries per node, units.
#[derive(Clone)]
pub struct Var {
    pub name: String,
    pub size: usize,
    pub units: Option<String>,
}

/// What the Python layer gives for an ODE class: the factory that builds the evaluator for
/// `n` nodes, the signature, and the `(output, input)` pairs with partials, in the order
/// the evaluator returns their blocks.
#[derive(Clone)]
pub struct PyOdeSpec {
    pub factory: Arc<Py<PyAny>>,
    pub inputs: Vec<Var>,
    pub outputs: Vec<Var>,
    pub pairs: Vec<(String, String)>,
}

/// The ODE as the phase takes it: a model group holding one [`PyOdeComponent`].
pub fn ode_model(spec: PyOdeSpec, abort: Abort) -> OdeModel {
    let sig = spec.clone();
    let mut m = OdeModel::new(move |n| {
        let mut g = Group::new();
        g.add_explicit(
            "py",
            PyOdeComponent {
                spec: spec.clone(),
                n,
                evaluator: None,
                abort: abort.clone(),
            },
            &["*"],
        );
        g
    });
    for v in &sig.inputs {
        m = m.input(&v.name, v.size, v.units.as_deref());
    }
    for v in &sig.outputs {
        m = m.output(&v.name, v.size, v.units.as_deref());
    }
    m
}

/// The component: the evaluator for `n` nodes, built on first use.
struct PyOdeComponent {
    spec: PyOdeSpec,
    n: usize,
    evaluator: Option<Py<PyAny>>,
    abort: Abort,
}

fn to_bytes(x: &[f64]) -> Vec<u8> {
    x.iter().flat_map(|v| v.to_le_bytes()).collect()
}

impl PyOdeComponent {
    /// Call `method` of the evaluator on `x`; the values it returns, `len` of them. A Python
    /// exception is kept in the abort slot and reported as an evaluation failure.
    fn call(&mut self, method: &str, x: &[f64], len: usize) -> Result<Vec<f64>, EvalError> {
        if self.abort.is_set() {
            return Err(EvalError::new(
                "stopped: the Python ODE raised an exception (re-raised by run_problem)",
            ));
        }
        let n = self.n;
        let result = Python::attach(|py| -> PyResult<Vec<f64>> {
            py.check_signals()?;
            if self.evaluator.is_none() {
                self.evaluator = Some(self.spec.factory.call1(py, (n,))?);
            }
            let ev = self.evaluator.as_ref().expect("just built");
            let out = ev.call_method1(py, method, (PyBytes::new(py, &to_bytes(x)),))?;
            let bytes = out.bind(py).cast::<PyBytes>()?.as_bytes().to_vec();
            Ok(bytes
                .chunks_exact(8)
                .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
                .collect())
        });
        match result {
            Ok(v) if v.len() == len => Ok(v),
            Ok(v) => Err(EvalError::new(format!(
                "the Python ODE's {method} gave {} values, {len} expected",
                v.len()
            ))),
            Err(e) => {
                let msg = Python::attach(|py| e.value(py).to_string());
                self.abort.set(e);
                Err(EvalError::new(format!("the Python ODE raised: {msg}")))
            }
        }
    }
}

impl ExplicitComponent for PyOdeComponent {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let n = self.n;
        for v in &self.spec.inputs {
            let spec = s.add_input(&v.name, n * v.size);
            if let Some(u) = &v.units {
                spec.units(u);
            }
        }
        for v in &self.spec.outputs {
            let spec = s.add_output(&v.name, n * v.size);
            if let Some(u) = &v.units {
                spec.units(u);
            }
        }
        // Per node, every output entry on every input entry of the pair: node i's block
        // is rows i*so.., cols i*si.. (node-major, then output entry, then input entry).
        for (of, wrt) in &self.spec.pairs {
            let size = |vs: &[Var], name: &str| vs.iter().find(|v| v.name == name).map(|v| v.size);
            let (Some(so), Some(si)) = (size(&self.spec.outputs, of), size(&self.spec.inputs, wrt))
            else {
                continue;
            };
            let (mut rows, mut cols) = (Vec::new(), Vec::new());
            for i in 0..n {
                for a in 0..so {
                    for b in 0..si {
                        rows.push(i * so + a);
                        cols.push(i * si + b);
                    }
                }
            }
            s.declare_partials_sparse(of, wrt, rows, cols);
        }
    }

    fn compute(&mut self, inputs: &Vals, outputs: &mut ValsMut) -> Result<(), EvalError> {
        let len = outputs.as_mut_slice().len();
        let y = self.call("compute", inputs.as_slice(), len)?;
        if let Some(k) = y.iter().position(|v| !v.is_finite()) {
            return Err(EvalError::new(format!(
                "the Python ODE's output entry {k} is {} (outputs node-major, in declaration order)",
                y[k]
            )));
        }
        outputs.as_mut_slice().copy_from_slice(&y);
        Ok(())
    }

    fn compute_partials(
        &mut self,
        inputs: &Vals,
        partials: &mut Partials,
    ) -> Result<(), EvalError> {
        let n = self.n;
        let size =
            |vs: &[Var], name: &str| vs.iter().find(|v| v.name == name).map_or(0, |v| v.size);
        let lens: Vec<usize> = self
            .spec
            .pairs
            .iter()
            .map(|(of, wrt)| n * size(&self.spec.outputs, of) * size(&self.spec.inputs, wrt))
            .collect();
        let d = self.call("partials", inputs.as_slice(), lens.iter().sum())?;
        let mut k = 0;
        for ((of, wrt), len) in self.spec.pairs.iter().zip(&lens) {
            if let Some(dst) = partials.get_mut(of, wrt) {
                dst.copy_from_slice(&d[k..k + len]);
            }
            k += len;
        }
        Ok(())
    }
}
