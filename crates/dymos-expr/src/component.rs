//! [`ExprComponent`]: a model component from a [`Program`], for sizing and post-processing
//! systems in any `dymos_model::Group`.

use crate::error::{ExprError, ExprErrorKind, suggest};
use crate::program::Program;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, InArray, Out, Scalar};
use std::sync::Arc;

/// An [`AdFunction`] computing a [`Program`]'s outputs from its inputs at `n` nodes
/// (default 1), with units per variable: add it to a group with `Group::add_ad`. Its
/// partials are exact (dual numbers) and sparse (each output depends on the inputs it
/// reads).
///
/// ```
/// use dymos_expr::{ExprComponent, Program};
/// use dymos_model::Group;
/// let p = Program::builder()
///     .input("radius")
///     .constant("rho", 7870.0)
///     .output("mass", "rho * 4/3 * pi * radius^3")
///     .build()?;
/// let c = ExprComponent::new(p).units("radius", "m")?.units("mass", "kg")?;
/// let mut g = Group::new();
/// g.add_ad("size", c, &["*"]);
/// # Ok::<(), dymos_expr::ExprError>(())
/// ```
#[derive(Debug, Clone)]
pub struct ExprComponent {
    program: Arc<Program>,
    n: usize,
    in_units: Vec<Option<String>>,
    out_units: Vec<Option<String>>,
    in_h: Vec<InArray>,
    out_h: Vec<Out>,
}

impl ExprComponent {
    /// The component of `program`, unitless, at one node.
    pub fn new(program: Program) -> Self {
        ExprComponent {
            in_units: vec![None; program.inputs().len()],
            out_units: vec![None; program.outputs().len()],
            program: Arc::new(program),
            n: 1,
            in_h: Vec::new(),
            out_h: Vec::new(),
        }
    }

    /// Evaluate at `n` nodes: every variable then has `n` times its entries, node-major.
    pub fn nodes(mut self, n: usize) -> Self {
        self.n = n.max(1);
        self
    }

    /// Set the units of an input or output; a name the program does not have, or units
    /// that do not parse, is an error.
    pub fn units(mut self, name: &str, units: &str) -> Result<Self, ExprError> {
        check_units(name, units)?;
        let p = &self.program;
        if let Some(k) = p.inputs().iter().position(|(n, _)| n == name) {
            self.in_units[k] = Some(units.to_string());
        } else if let Some(k) = p.outputs().iter().position(|n| n == name) {
            self.out_units[k] = Some(units.to_string());
        } else {
            let known = p
                .inputs()
                .iter()
                .map(|(n, _)| n.as_str())
                .chain(p.outputs().iter().map(String::as_str));
            return Err(ExprError {
                line: 1,
                column: 1,
                kind: ExprErrorKind::UnknownName {
                    name: name.to_string(),
                    suggestions: suggest(name, known),
                },
                output: None,
            });
        }
        Ok(self)
    }

    /// The program.
    pub fn program(&self) -> &Program {
        &self.program
    }
}

/// Units that parse, else [`ExprErrorKind::BadUnits`].
pub fn check_units(name: &str, units: &str) -> Result<(), ExprError> {
    match dymos_model::units::parse_unit(units) {
        Ok(_) => Ok(()),
        Err(e) => Err(ExprError {
            line: 1,
            column: 1,
            kind: ExprErrorKind::BadUnits {
                name: name.to_string(),
                units: units.to_string(),
                reason: e.to_string(),
            },
            output: None,
        }),
    }
}

impl AdFunction for ExprComponent {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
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
            .map(|(name, u)| s.output(name, u.as_deref()))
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
        self.program
            .run(&|v, e| i[self.in_h[v]][e], |k, y| o[self.out_h[k]] = y);
    }
}
