//! [`ExprOde`]: an [`Ode`] written as expressions instead of Rust code.

use crate::{DymosError, Ode};
use dymos_expr::{EvalError, Program, ProgramBuilder, Table};
use dymos_model::{AdSetup, AdVals, AdValsMut, InArray, Out, Scalar};
use std::any::{Any, TypeId};
use std::cell::RefCell;
use std::sync::Arc;

/// An ODE from expressions: each output (a state rate or any named intermediate) is a
/// formula of the inputs (states, controls, parameters, `time`, ...) and of the outputs
/// before it, in the language of [`dymos_expr`]. The formulas are compiled once into a
/// shared tape; the phase evaluates it per node with dual numbers, so first and second
/// derivatives are exact, and each output depends only on the inputs it reads (its
/// sparsity).
///
/// Every input is declared with the units the expressions want it in; the phase converts
/// what feeds it (a control in `deg` read as `rad`), as between components. Outputs declare
/// their units.
///
/// ```
/// use dymos::prelude::*;
/// let ode = ExprOde::new()
///     .input("v", Some("m/s"))
///     .input("theta", Some("rad"))
///     .input("g", Some("m/s**2"))
///     .output("xdot", "v * sin(theta)", Some("m/s"))
///     .output("ydot", "-v * cos(theta)", Some("m/s"))
///     .output("vdot", "g * cos(theta)", Some("m/s**2"))
///     .build()?;
/// assert_eq!(ode.program().output_inputs(2), &[1, 2]);
/// # Ok::<(), DymosError>(())
/// ```
///
/// A non-finite output makes the evaluation fail naming the output ([`EvalError`] through
/// [`ExprOde::check`] names its expression and operation too); nothing panics on user input.
#[derive(Clone, Default)]
pub struct ExprOde {
    decl: ProgramBuilder,
    in_units: Vec<(String, Option<String>)>,
    out_units: Vec<(String, Option<String>)>,
    program: Option<Arc<Program>>,
    in_h: Vec<InArray>,
    out_h: Vec<Out>,
}

impl std::fmt::Debug for ExprOde {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ExprOde")
            .field("inputs", &self.in_units)
            .field("outputs", &self.out_units)
            .field("built", &self.program.is_some())
            .finish()
    }
}

impl ExprOde {
    /// An ODE with no variables yet.
    pub fn new() -> Self {
        Self::default()
    }
    /// Declare a scalar input in the units the expressions want it in (`None`: unitless).
    pub fn input(mut self, name: &str, units: Option<&str>) -> Self {
        self.decl = self.decl.input(name);
        self.in_units.push((name.into(), units.map(str::to_string)));
        self
    }
    /// Declare a vector input of `size` entries per node, read as `name[0]`, ...
    pub fn input_array(mut self, name: &str, size: usize, units: Option<&str>) -> Self {
        self.decl = self.decl.input_array(name, size);
        self.in_units.push((name.into(), units.map(str::to_string)));
        self
    }
    /// Declare a named constant.
    pub fn constant(mut self, name: &str, value: f64) -> Self {
        self.decl = self.decl.constant(name, value);
        self
    }
    /// Declare a table, callable as `name(x, ..)` (arguments in the units of its axes).
    pub fn table(mut self, name: &str, table: Table) -> Self {
        self.decl = self.decl.table(name, table);
        self
    }
    /// With `true`, a name that is nothing declared becomes a unitless scalar input.
    pub fn free_inputs(mut self, yes: bool) -> Self {
        self.decl = self.decl.free_inputs(yes);
        self
    }
    /// Add an output computed by `expr` in `units`; outputs are evaluated in order and may
    /// read the outputs before them.
    pub fn output(mut self, name: &str, expr: &str, units: Option<&str>) -> Self {
        self.decl = self.decl.output(name, expr);
        self.out_units
            .push((name.into(), units.map(str::to_string)));
        self
    }

    /// Compile the expressions and check the units: a mistake in an expression is
    /// [`DymosError::Expr`] pointing at the text, a unit that does not parse is
    /// [`DymosError::ExprUnits`].
    pub fn build(mut self) -> Result<ExprOde, DymosError> {
        for (name, u) in self.in_units.iter().chain(&self.out_units) {
            if let Some(u) = u {
                dymos_model::units::parse_unit(u).map_err(|e| DymosError::ExprUnits {
                    variable: name.clone(),
                    units: u.clone(),
                    reason: e.to_string(),
                })?;
            }
        }
        let p = self
            .decl
            .clone()
            .build()
            .map_err(|error| DymosError::Expr {
                context: "ExprOde".into(),
                error,
            })?;
        // Free inputs (found in the expressions) are unitless.
        for (name, _) in &p.inputs()[self.in_units.len()..] {
            self.in_units.push((name.clone(), None));
        }
        self.program = Some(Arc::new(p));
        Ok(self)
    }

    /// The compiled program.
    ///
    /// # Panics
    ///
    /// Before [`build`](Self::build).
    pub fn program(&self) -> &Program {
        self.program
            .as_deref()
            .expect("ExprOde used before build(): call .build() on it")
    }

    /// Evaluate at one node's inputs (entries per input, in declaration order) with `f64`,
    /// returning the outputs or the error naming the first non-finite output, its
    /// expression and the operation: the diagnosis of an evaluation failure.
    pub fn check(&self, inputs: &[&[f64]]) -> Result<Vec<f64>, EvalError> {
        let p = self.program();
        let mut out = vec![0.0; p.outputs().len()];
        p.eval(inputs, &mut out, &mut Vec::new())?;
        Ok(out)
    }
}

thread_local! {
    /// Per scalar type, the tape's scratch, reused across nodes and calls.
    static SCRATCH: RefCell<Vec<(TypeId, Box<dyn Any>)>> = const { RefCell::new(Vec::new()) };
}

/// Run `f` with this thread's scratch vector for `D` (a fresh one if it is in use).
fn with_scratch<D: Scalar, R>(f: impl FnOnce(&mut Vec<D>) -> R) -> R {
    SCRATCH.with(|cell| {
        let Ok(mut all) = cell.try_borrow_mut() else {
            return f(&mut Vec::new());
        };
        let id = TypeId::of::<D>();
        let k = match all.iter().position(|(t, _)| *t == id) {
            Some(k) => k,
            None => {
                all.push((id, Box::new(Vec::<D>::new())));
                all.len() - 1
            }
        };
        let v = all[k].1.downcast_mut::<Vec<D>>().expect("keyed by type");
        f(v)
    })
}

impl Ode for ExprOde {
    fn setup(&mut self, s: &mut AdSetup) {
        let p = Arc::clone(
            self.program
                .as_ref()
                .expect("ExprOde used before build(): call .build() on it"),
        );
        self.in_h = p
            .inputs()
            .iter()
            .zip(&self.in_units)
            .map(|((name, size), (_, u))| s.input_array(name, *size, u.as_deref()))
            .collect();
        self.out_h = p
            .outputs()
            .iter()
            .zip(&self.out_units)
            .map(|(name, (_, u))| s.output(name, u.as_deref()))
            .collect();
        for (k, name) in p.outputs().iter().enumerate() {
            let ins: Vec<&str> = p
                .output_inputs(k)
                .iter()
                .map(|&v| p.inputs()[v].0.as_str())
                .collect();
            s.depends(name, &ins);
        }
    }

    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let p = self.program();
        with_scratch(|work: &mut Vec<D>| {
            p.eval_tape(&|v, e| i[self.in_h[v]][e], work);
            for (k, &h) in self.out_h.iter().enumerate() {
                o[h] = p.output_value(work, k);
            }
        });
    }
}
