//! Independent variables: outputs with no inputs, set by the user or the optimizer.

use crate::vars::{Shape, VarSpec};

/// A component of independent outputs (OpenMDAO's `IndepVarComp`). Design variables
/// are independent outputs; inputs left unconnected get one automatically.
#[derive(Debug, Clone, Default)]
pub struct IndepVarComp {
    pub(crate) outputs: Vec<VarSpec>,
}

impl IndepVarComp {
    /// An empty set of independent variables.
    pub fn new() -> Self {
        Self::default()
    }
    /// Add an output; chain setters on the returned spec.
    pub fn add_output(&mut self, name: &str, shape: impl Into<Shape>) -> &mut VarSpec {
        self.outputs.push(VarSpec::new(name, shape.into()));
        self.outputs.last_mut().expect("just pushed")
    }
    /// Builder form of [`IndepVarComp::add_output`] for a value with optional units.
    pub fn with_output(mut self, name: &str, val: &[f64], units: Option<&str>) -> Self {
        let v = self.add_output(name, val.len()).val(val);
        if let Some(u) = units {
            v.units(u);
        }
        self
    }
}
