//! The component that evaluates a phase's expressions at every node: an [`AdFunction`]
//! over the compiled [`Program`], so that first and second derivatives are exact (dual
//! numbers through the tape) and each quantity depends only on the inputs it reads (the
//! tape's sparsity, declared per output).

use dymos_expr::Program;
use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, InArray, Out, Scalar};

/// The expressions at `n` nodes: the inputs and outputs of the compiled program, per node.
pub(super) struct ExprNodes {
    program: Program,
    n: usize,
    /// Inputs in the program's order: (name, size per node).
    inputs: Vec<(String, usize)>,
    /// Outputs in the program's order: (name, units).
    outputs: Vec<(String, Option<String>)>,
    ih: Vec<InArray>,
    oh: Vec<Out>,
}

impl ExprNodes {
    /// The program at `n` nodes, with its inputs `(name, size)` and outputs
    /// `(name, units)` in the program's order.
    pub(super) fn new(
        program: Program,
        n: usize,
        inputs: Vec<(String, usize)>,
        outputs: Vec<(String, Option<String>)>,
    ) -> Self {
        ExprNodes {
            program,
            n,
            inputs,
            outputs,
            ih: Vec::new(),
            oh: Vec::new(),
        }
    }
}

impl AdFunction for ExprNodes {
    fn setup(&mut self, s: &mut AdSetup) {
        s.nodes(self.n);
        self.ih = self
            .inputs
            .iter()
            .map(|(n, size)| s.input_array(n, *size, None))
            .collect();
        self.oh = self
            .outputs
            .iter()
            .map(|(n, u)| s.output(n, u.as_deref()))
            .collect();
        for (k, (out, _)) in self.outputs.iter().enumerate() {
            let reads: Vec<&str> = self
                .program
                .output_inputs(k)
                .iter()
                .map(|&i| self.inputs[i].0.as_str())
                .collect();
            s.depends(out, &reads);
        }
    }

    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let x: Vec<&[D]> = self.ih.iter().map(|&h| &i[h]).collect();
        let mut y = vec![D::from(0.0); self.oh.len()];
        let mut work = Vec::new();
        // A non-finite output is still written, and the component reports it with its node.
        let _ = self.program.eval(&x, &mut y, &mut work);
        for (&h, v) in self.oh.iter().zip(y) {
            o[h] = v;
        }
    }
}
