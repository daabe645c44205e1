//! [`ExprOde`]: an [`Ode`] written as expressions instead of Rust code.

use crate::ode::OdeAtNodes;
use crate::{DymosError, Ode, OdeSignature, OdeSystem};
use dymos_expr::{Program, ProgramBuilder, Table};
use dymos_model::{
    AdComponent, AdSetup, AdVals, AdValsMut, ComponentSetup, EvalError, ExplicitComponent, Group,
    InArray, Out, Partials, Scalar, Vals, ValsMut,
};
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
/// A non-finite output makes the evaluation fail with a message naming the output, its
/// expression, the operation that gave NaN or infinity and the node (see
/// [`ExprOde::check`] for the same diagnosis at one point); nothing panics on user input.
///
/// `ExprOde` is an [`OdeSystem`] (what [`Phase::new`](crate::Phase::new) takes), evaluated
/// through the same dual-number path as a Rust [`Ode`].
#[derive(Clone, Default)]
pub struct ExprOde {
    decl: ProgramBuilder,
    in_units: Vec<(String, Option<String>)>,
    out_units: Vec<(String, Option<String>)>,
    /// Per program output: an ODE output (true) or a local intermediate.
    declared: Vec<bool>,
    program: Option<Arc<Program>>,
}

/// The per-node function of a built [`ExprOde`] (what the phase evaluates).
#[derive(Clone)]
struct ExprFn {
    program: Arc<Program>,
    in_units: Vec<Option<String>>,
    /// Per program output, its units, or `None` for a local intermediate.
    out_units: Vec<Option<Option<String>>>,
    in_h: Vec<InArray>,
    /// Per program output, its handle (`None`: a local).
    out_h: Vec<Option<Out>>,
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
        self.declared.push(true);
        self
    }
    /// Add a named intermediate: evaluated in order with the outputs and readable by the
    /// later ones, but not an output of the ODE (no variable, no derivatives, nothing in
    /// the timeseries), so it costs only its operations.
    pub fn local(mut self, name: &str, expr: &str) -> Self {
        self.decl = self.decl.output(name, expr);
        self.out_units.push((name.into(), None));
        self.declared.push(false);
        self
    }

    /// Compile the expressions and check the units: a mistake in an expression is
    /// [`DymosError::Expr`] pointing at the text, a unit that does not parse is
    /// [`DymosError::ExprUnits`] naming the variable.
    pub fn build(mut self) -> Result<ExprOde, DymosError> {
        let expr_err = |error| DymosError::Expr {
            context: "ExprOde".into(),
            error: Box::new(error),
        };
        for (name, u) in self.in_units.iter().chain(&self.out_units) {
            if let Some(u) = u {
                dymos_model::units::parse_unit(u).map_err(|e| DymosError::ExprUnits {
                    variable: name.clone(),
                    units: u.clone(),
                    reason: e.to_string(),
                })?;
            }
        }
        let p = self.decl.clone().build().map_err(expr_err)?;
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
    pub fn check(&self, inputs: &[&[f64]]) -> Result<Vec<f64>, dymos_expr::EvalError> {
        let p = self.program();
        let mut out = vec![0.0; p.outputs().len()];
        p.eval(inputs, &mut out, &mut Vec::new())?;
        Ok(out)
    }
}

impl ExprOde {
    fn function(&self) -> Option<ExprFn> {
        let program = Arc::clone(self.program.as_ref()?);
        Some(ExprFn {
            program,
            in_units: self.in_units.iter().map(|(_, u)| u.clone()).collect(),
            out_units: self
                .out_units
                .iter()
                .zip(&self.declared)
                .map(|((_, u), &d)| d.then(|| u.clone()))
                .collect(),
            in_h: Vec::new(),
            out_h: Vec::new(),
        })
    }
}

const UNBUILT: &str =
    "ExprOde used before build(): call .build() on it and give the phase the result";

impl OdeSystem for ExprOde {
    fn ode_signature(&self) -> OdeSignature {
        self.function()
            .map(|f| f.ode_signature())
            .unwrap_or_default()
    }
    fn add_instance(&self, g: &mut Group, name: &str, n: usize) {
        let Some(f) = self.function() else {
            // check_setup refuses an unbuilt ODE before any instance is made.
            panic!("{UNBUILT}")
        };
        let program = Arc::clone(&f.program);
        g.add_explicit(
            name,
            Diagnosed {
                inner: AdComponent::new(OdeAtNodes { ode: f, n }),
                program,
                n,
            },
            &[],
        );
    }
    fn check_setup(&self) -> Result<(), String> {
        match self.function() {
            Some(f) => f.check_setup(),
            None => Err(UNBUILT.to_string()),
        }
    }
}

impl Ode for ExprFn {
    fn setup(&mut self, s: &mut AdSetup) {
        let p = Arc::clone(&self.program);
        self.in_h = p
            .inputs()
            .iter()
            .zip(&self.in_units)
            .map(|((name, size), u)| s.input_array(name, *size, u.as_deref()))
            .collect();
        self.out_h = p
            .outputs()
            .iter()
            .zip(&self.out_units)
            .map(|(name, u)| u.as_ref().map(|u| s.output(name, u.as_deref())))
            .collect();
        for (k, name) in p.outputs().iter().enumerate() {
            if self.out_h[k].is_none() {
                continue;
            }
            let ins: Vec<&str> = p
                .output_inputs(k)
                .iter()
                .map(|&v| p.inputs()[v].0.as_str())
                .collect();
            s.depends(name, &ins);
        }
    }

    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        self.program.run(&|v, e| i[self.in_h[v]][e], |k, y| {
            if let Some(h) = self.out_h[k] {
                o[h] = y;
            }
        });
    }
}

/// The phase's component: the dual-number component of the expressions, whose evaluation
/// error (a non-finite output) is replaced by the program's diagnosis at the failing node.
struct Diagnosed {
    inner: AdComponent<OdeAtNodes<ExprFn>>,
    program: Arc<Program>,
    n: usize,
}

impl Diagnosed {
    /// The first node whose outputs are not finite, as an error naming the output, its
    /// expression and the operation. The inputs are var-major, then node-major.
    fn diagnose(&self, flat: &[f64]) -> Option<EvalError> {
        let p = &self.program;
        let mut starts = Vec::with_capacity(p.inputs().len());
        let mut off = 0;
        for (_, size) in p.inputs() {
            starts.push(off);
            off += size * self.n;
        }
        let mut out = vec![0.0; p.outputs().len()];
        let mut work = Vec::new();
        for k in 0..self.n {
            let node: Vec<&[f64]> = p
                .inputs()
                .iter()
                .zip(&starts)
                .map(|((_, size), &s)| flat.get(s + k * size..s + (k + 1) * size).unwrap_or(&[]))
                .collect();
            if node
                .iter()
                .zip(p.inputs())
                .any(|(v, (_, size))| v.len() != *size)
            {
                return None;
            }
            if let Err(e) = p.eval(&node, &mut out, &mut work) {
                return Some(EvalError::new(format!("ExprOde {e} at node {k}")));
            }
        }
        None
    }
}

impl ExplicitComponent for Diagnosed {
    fn setup(&mut self, s: &mut ComponentSetup) {
        self.inner.setup(s);
    }
    fn compute(&mut self, inputs: &Vals, outputs: &mut ValsMut) -> Result<(), EvalError> {
        self.inner
            .compute(inputs, outputs)
            .map_err(|e| self.diagnose(inputs.as_slice()).unwrap_or(e))
    }
    fn compute_partials(
        &mut self,
        inputs: &Vals,
        partials: &mut Partials,
    ) -> Result<(), EvalError> {
        self.inner.compute_partials(inputs, partials)
    }
    fn compute_hessian(
        &mut self,
        inputs: &Vals,
        weights: &Vals,
        hess: &mut [f64],
    ) -> Result<(), EvalError> {
        self.inner.compute_hessian(inputs, weights, hess)
    }
}
