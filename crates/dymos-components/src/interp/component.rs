//! A table as a model component, vectorized over nodes.

use super::GridInterp;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Scalar};
use std::sync::Arc;

/// Evaluates a [`GridInterp`] at `n` nodes: one input per axis (per-node scalars, with
/// optional units) and one output. Exact first and second partials come from the dual
/// numbers; each node depends only on its own inputs (block-diagonal Jacobian).
///
/// ```
/// use dymos_components::interp::{GridInterp, InterpComp, Method};
/// use dymos_model::Group;
/// let table = GridInterp::new(vec![vec![0.0, 1.0, 2.0]], &[0.0, 1.0, 4.0], Method::Akima).unwrap();
/// let comp = InterpComp::new(table, 5, &[("x", Some("m"))], ("f", None)).unwrap();
/// let mut g = Group::new();
/// g.add_ad("table", comp, &["*"]);
/// ```
#[derive(Clone)]
pub struct InterpComp {
    table: Arc<GridInterp>,
    n: usize,
    inputs: Vec<(String, Option<String>)>,
    output: (String, Option<String>),
}

impl InterpComp {
    /// A component over `n` nodes with `inputs` (name, units), one per axis in axis order,
    /// and `output` (name, units). Errors when the number of inputs is not the table's.
    pub fn new(
        table: impl Into<Arc<GridInterp>>,
        n: usize,
        inputs: &[(&str, Option<&str>)],
        output: (&str, Option<&str>),
    ) -> Result<Self, super::InterpError> {
        let table = table.into();
        if inputs.len() != table.ndim() {
            return Err(super::InterpError::WrongDimension {
                expected: table.ndim(),
                got: inputs.len(),
            });
        }
        let own = |(name, u): (&str, Option<&str>)| (name.to_string(), u.map(str::to_string));
        Ok(InterpComp {
            table,
            n,
            inputs: inputs.iter().copied().map(own).collect(),
            output: own(output),
        })
    }
}

impl AdFunction for InterpComp {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        for (name, u) in &self.inputs {
            let v = s.add_input(name, 1);
            if let Some(u) = u {
                v.units(u);
            }
        }
        let v = s.add_output(&self.output.0, 1);
        if let Some(u) = &self.output.1 {
            v.units(u);
        }
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let pt: Vec<D> = self.inputs.iter().map(|(n, _)| i.scalar(n)).collect();
        // the dimension was checked in `new`
        let v = self.table.eval(&pt).unwrap_or(D::from(f64::NAN));
        o.set(&self.output.0, v);
    }
}
