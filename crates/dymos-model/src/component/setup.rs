//! What a component declares at setup: its variables and the structure of its partials.

use crate::vars::{Shape, VarSpec};

/// How the values of a block of partial derivatives are obtained.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum PartialMethod {
    /// The component computes them (`compute_partials` / `linearize`).
    #[default]
    Exact,
    /// Forward finite differences with a relative step.
    Fd {
        /// Relative step (absolute where the value is below 1). A typical choice is `1e-6`.
        step: f64,
    },
    /// Central finite differences with a relative step (more accurate, twice the cost).
    CentralFd {
        /// Relative step, e.g. `1e-5`.
        step: f64,
    },
}

/// A declared block of partial derivatives `d of / d wrt`.
#[derive(Debug, Clone, PartialEq)]
pub struct PartialDecl {
    /// The output (explicit) or residual (implicit) differentiated.
    pub of: String,
    /// The input (or, for implicit components, output) it is differentiated with respect to.
    pub wrt: String,
    /// Sparse structure: `(rows, cols)` into the flattened `of` and `wrt`; `None` is dense
    /// (values in row-major order).
    pub structure: Option<(Vec<usize>, Vec<usize>)>,
    /// How the values are obtained.
    pub method: PartialMethod,
    /// Constant values, set once (the component need not write them again).
    pub constant: Option<Vec<f64>>,
}

/// The declarations a component makes in its `setup`.
#[derive(Debug, Clone, Default)]
pub struct ComponentSetup {
    pub(crate) inputs: Vec<VarSpec>,
    pub(crate) outputs: Vec<VarSpec>,
    pub(crate) partials: Vec<PartialDecl>,
    pub(crate) hessian: Option<Vec<(usize, usize)>>,
}

impl ComponentSetup {
    /// Declare an input of the given shape; chain setters on the returned spec.
    pub fn add_input(&mut self, name: &str, shape: impl Into<Shape>) -> &mut VarSpec {
        self.inputs.push(VarSpec::new(name, shape.into()));
        self.inputs.last_mut().expect("just pushed")
    }

    /// Declare an output of the given shape; chain setters on the returned spec.
    pub fn add_output(&mut self, name: &str, shape: impl Into<Shape>) -> &mut VarSpec {
        self.outputs.push(VarSpec::new(name, shape.into()));
        self.outputs.last_mut().expect("just pushed")
    }

    /// Declare a dense block of partials computed by the component.
    pub fn declare_partials(&mut self, of: &str, wrt: &str) -> &mut PartialDecl {
        self.push_partial(of, wrt, None)
    }

    /// Declare a sparse block of partials: `rows[k], cols[k]` index the flattened `of` and `wrt`.
    pub fn declare_partials_sparse(
        &mut self,
        of: &str,
        wrt: &str,
        rows: Vec<usize>,
        cols: Vec<usize>,
    ) -> &mut PartialDecl {
        self.push_partial(of, wrt, Some((rows, cols)))
    }

    /// Declare a block of partials, dense or sparse, approximated by finite differences.
    pub fn declare_partials_fd(&mut self, of: &str, wrt: &str, step: f64) -> &mut PartialDecl {
        let d = self.push_partial(of, wrt, None);
        d.method = PartialMethod::Fd { step };
        d
    }

    /// Declare the lower-triangle structure of the component's second derivatives, as pairs
    /// `(a, b)` with `a >= b` of flat indices into the concatenation of all inputs (explicit
    /// components) or of all inputs then all outputs (implicit components), in declaration
    /// order. A component that declares this provides `compute_hessian`.
    pub fn declare_hessian(&mut self, entries: Vec<(usize, usize)>) {
        self.hessian = Some(entries);
    }

    /// Flat offset of an input in the concatenation of all inputs (for `declare_hessian`).
    pub fn input_offset(&self, name: &str) -> Option<usize> {
        offset_of(&self.inputs, name)
    }

    /// Flat offset of an output in the concatenation of all outputs.
    pub fn output_offset(&self, name: &str) -> Option<usize> {
        offset_of(&self.outputs, name)
    }

    /// Total size of all inputs.
    pub fn input_size(&self) -> usize {
        self.inputs.iter().map(VarSpec::size).sum()
    }

    /// The declared inputs.
    pub fn inputs(&self) -> &[VarSpec] {
        &self.inputs
    }

    /// The declared outputs.
    pub fn outputs(&self) -> &[VarSpec] {
        &self.outputs
    }

    fn push_partial(
        &mut self,
        of: &str,
        wrt: &str,
        structure: Option<(Vec<usize>, Vec<usize>)>,
    ) -> &mut PartialDecl {
        self.partials.push(PartialDecl {
            of: of.to_string(),
            wrt: wrt.to_string(),
            structure,
            method: PartialMethod::Exact,
            constant: None,
        });
        self.partials.last_mut().expect("just pushed")
    }
}

impl PartialDecl {
    /// Give constant values (in the declared structure's order); the component need not
    /// compute them.
    pub fn val(&mut self, values: &[f64]) -> &mut Self {
        self.constant = Some(values.to_vec());
        self
    }
    /// Choose how the values are obtained.
    pub fn method(&mut self, method: PartialMethod) -> &mut Self {
        self.method = method;
        self
    }
}

fn offset_of(vars: &[VarSpec], name: &str) -> Option<usize> {
    let mut off = 0;
    for v in vars {
        if v.name == name {
            return Some(off);
        }
        off += v.size();
    }
    None
}
