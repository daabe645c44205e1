//! The ODE, written once for one node and generic over the scalar.

use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, Scalar};

/// The right-hand side of a phase, for one node. Inputs are named after the phase's states,
/// controls (and `<control>_rate`), parameters and `time`; outputs are the rates (the states'
/// rate sources) and anything else worth a constraint or the timeseries. Exact first and
/// second derivatives come from the dual-number types; the per-node structure makes them
/// block diagonal across nodes.
///
/// ```
/// use dymos::Ode;
/// use dymos_model::{AdSetup, AdVals, AdValsMut, Scalar};
/// #[derive(Clone)]
/// struct Brachistochrone;
/// impl Ode for Brachistochrone {
///     fn setup(&self, s: &mut AdSetup) {
///         s.add_input("v", 1).units("m/s");
///         s.add_input("theta", 1).units("rad");
///         s.add_output("xdot", 1).units("m/s");
///         s.add_output("ydot", 1).units("m/s");
///         s.add_output("vdot", 1).units("m/s**2");
///     }
///     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
///         let (v, th) = (i.scalar("v"), i.scalar("theta"));
///         o.set("xdot", v * th.sin());
///         o.set("ydot", -v * th.cos());
///         o.set("vdot", th.cos() * 9.80665);
///     }
/// }
/// ```
pub trait Ode: Clone + Send + Sync + 'static {
    /// Declare the per-node inputs and outputs (shapes per node, units).
    fn setup(&self, s: &mut AdSetup);
    /// Compute one node's outputs.
    fn compute<D: Scalar>(&self, inputs: &AdVals<D>, outputs: &mut AdValsMut<D>);
}

/// An [`Ode`] evaluated at `n` nodes.
#[derive(Clone)]
pub(crate) struct OdeAtNodes<O: Ode> {
    pub ode: O,
    pub n: usize,
}

impl<O: Ode> AdFunction for OdeAtNodes<O> {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        self.ode.setup(s);
    }
    fn compute<D: Scalar>(&self, inputs: &AdVals<D>, outputs: &mut AdValsMut<D>) {
        self.ode.compute(inputs, outputs);
    }
}

/// The declared per-node variables of an ODE (name, per-node size, units).
#[derive(Debug, Clone, Default)]
pub(crate) struct OdeSignature {
    pub inputs: Vec<(String, usize, Option<String>)>,
    pub outputs: Vec<(String, usize, Option<String>)>,
}

/// Ask an ODE for its variables.
pub(crate) fn signature<O: Ode>(ode: &O) -> OdeSignature {
    let mut s = AdSetup::default();
    ode.setup(&mut s);
    OdeSignature {
        inputs: s
            .inputs()
            .iter()
            .map(|v| (v.name.clone(), v.size(), v.units.clone()))
            .collect(),
        outputs: s
            .outputs()
            .iter()
            .map(|v| (v.name.clone(), v.size(), v.units.clone()))
            .collect(),
    }
}
