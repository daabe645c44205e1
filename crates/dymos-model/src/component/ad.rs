//! Components written once, generic over the scalar, differentiated by dual numbers.
//!
//! The user writes the function for one node (or the whole component when it is not
//! vectorized) as `fn compute<D: Scalar>(...)`; [`AdComponent`] evaluates it with `f64`
//! for values and with dual numbers for exact first and second derivatives: for a node of
//! at most 8 input scalars one pass of the vector duals [`num_dual::DualSVec64`] (the
//! Jacobian) and [`num_dual::Dual2SVec64`] (the weighted Hessian), for wider nodes one
//! [`num_dual::Dual64`] pass per input and one [`num_dual::HyperDual64`] pass per pair of
//! inputs. Each node's partials form a dense block, so a vectorized component has a
//! block-diagonal Jacobian.

use super::{ComponentSetup, ExplicitComponent, Partials, Vals, ValsMut, VarLayout};
use crate::vars::{Shape, VarSpec};
use dymos_nlp::EvalError;
use num_dual::DualNum;
use std::ops::{Index, IndexMut};

mod fault;
mod handles;
mod node;
mod par;

pub use fault::{FaultKind, FaultVar, NodeFault};
pub use handles::{In, InArray, Out, OutArray};
use std::cell::Cell;

/// The scalar type an AD function is generic over: `f64` and the dual numbers.
pub trait Scalar: DualNum<Primitive = f64> + Copy + Send + Sync {}
impl<T: DualNum<Primitive = f64> + Copy + Send + Sync> Scalar for T {}

/// What an [`AdFunction`] declares: its number of nodes and its per-node variables.
///
/// Declare a variable with [`input`](Self::input) / [`output`](Self::output) (and the
/// `_array` forms) to get a typed handle for `compute` (see [`In`]), or with
/// [`add_input`](Self::add_input) / [`add_output`](Self::add_output) to set its default
/// value or description and read it by name.
#[derive(Debug, Clone)]
pub struct AdSetup {
    n_nodes: usize,
    inputs: Vec<VarSpec>,
    outputs: Vec<VarSpec>,
    depends: Vec<(String, Vec<String>)>,
    issued: Vec<handles::Issued>,
}

impl Default for AdSetup {
    fn default() -> Self {
        AdSetup {
            n_nodes: 1,
            inputs: Vec::new(),
            outputs: Vec::new(),
            depends: Vec::new(),
            issued: Vec::new(),
        }
    }
}

impl AdSetup {
    /// Vectorize over `n` nodes: every variable then has shape `(n, per-node shape)`.
    pub fn nodes(&mut self, n: usize) -> &mut Self {
        self.n_nodes = n;
        self
    }
    /// Number of nodes.
    pub fn n_nodes(&self) -> usize {
        self.n_nodes
    }
    /// Declare an input by its per-node shape.
    pub fn add_input(&mut self, name: &str, shape: impl Into<Shape>) -> &mut VarSpec {
        self.inputs.push(VarSpec::new(name, shape.into()));
        self.inputs.last_mut().expect("just pushed")
    }
    /// Declare an output by its per-node shape.
    pub fn add_output(&mut self, name: &str, shape: impl Into<Shape>) -> &mut VarSpec {
        self.outputs.push(VarSpec::new(name, shape.into()));
        self.outputs.last_mut().expect("just pushed")
    }
    /// The declared per-node inputs.
    pub fn inputs(&self) -> &[VarSpec] {
        &self.inputs
    }
    /// The declared per-node outputs.
    pub fn outputs(&self) -> &[VarSpec] {
        &self.outputs
    }
    /// Restrict the inputs an output depends on (default: all inputs), which makes the
    /// declared partials sparser.
    pub fn depends(&mut self, output: &str, inputs: &[&str]) -> &mut Self {
        self.depends.push((
            output.to_string(),
            inputs.iter().map(|s| s.to_string()).collect(),
        ));
        self
    }
}

/// Read access to one node's inputs: `i[v]` with a handle ([`In`], [`InArray`]), or by name
/// `i["v"][0]`, `i.scalar("v")` (a search of the names at every call).
#[derive(Debug)]
pub struct AdVals<'a, D> {
    layout: &'a VarLayout,
    data: &'a [D],
}

impl<D: Copy> AdVals<'_, D> {
    /// The first (or only) entry of a variable.
    pub fn scalar(&self, name: &str) -> D {
        self[name][0]
    }
}

impl<D> Index<&str> for AdVals<'_, D> {
    type Output = [D];
    fn index(&self, name: &str) -> &[D] {
        &self.data[range_of(self.layout, name, "input")]
    }
}

/// Write access to one node's outputs: `o[xdot] = v * theta.sin()` with a handle ([`Out`],
/// [`OutArray`]), or by name `o["xdot"][0] = ..`, `o.set("xdot", ..)`.
#[derive(Debug)]
pub struct AdValsMut<'a, D> {
    layout: &'a VarLayout,
    data: &'a mut [D],
}

impl<D: Copy> AdValsMut<'_, D> {
    /// Set the first (or only) entry of a variable.
    pub fn set(&mut self, name: &str, value: D) {
        self[name][0] = value;
    }
}

impl<D> Index<&str> for AdValsMut<'_, D> {
    type Output = [D];
    fn index(&self, name: &str) -> &[D] {
        &self.data[range_of(self.layout, name, "output")]
    }
}

impl<D> IndexMut<&str> for AdValsMut<'_, D> {
    fn index_mut(&mut self, name: &str) -> &mut [D] {
        let r = range_of(self.layout, name, "output");
        &mut self.data[r]
    }
}

fn range_of(layout: &VarLayout, name: &str, kind: &str) -> std::ops::Range<usize> {
    match layout.index_of(name) {
        Some(k) => layout.range(k),
        None => unknown_name(layout, name, kind),
    }
}

#[cold]
#[inline(never)]
fn unknown_name(layout: &VarLayout, name: &str, kind: &str) -> ! {
    panic!(
        "compute uses {kind} '{name}', which setup does not declare (declared {kind}s: {}); \
         declare it in setup or fix the name",
        layout.names().join(", ")
    )
}

/// A function of one node, written once for every scalar type.
///
/// Its variables are declared in `setup` and read in `compute` through the handles the
/// declarations return (fields of the struct), or by name:
///
/// ```
/// use dymos_model::{AdFunction, AdSetup, AdVals, AdValsMut, In, Out, Scalar};
/// #[derive(Default)]
/// struct Paraboloid { x: In, y: In, f: Out }
/// impl AdFunction for Paraboloid {
///     fn setup(&mut self, s: &mut AdSetup) {
///         self.x = s.input("x", None);
///         self.y = s.input("y", None);
///         self.f = s.output("f_xy", None);
///     }
///     fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
///         let (x, y) = (i[self.x], i[self.y]);
///         o[self.f] = (x - 3.0).powi(2) + x * y + (y + 4.0).powi(2) - 3.0;
///         // the same by name: o.set("f_xy", ..) with i.scalar("x"), i.scalar("y")
///     }
/// }
/// ```
///
/// When the component is set up, `compute` runs once with `f64` at the declared default
/// values, so a name that `setup` does not declare fails there (a panic the model turns into
/// [`ModelError::ComponentSetup`](crate::ModelError::ComponentSetup)), not in a solve.
///
/// `Sync` because a large component's nodes are evaluated on several threads at once
/// (see [`Parallelism`](crate::Parallelism)); `compute` takes `&self`, so a function with
/// no interior mutability is `Sync` already.
pub trait AdFunction: Send + Sync + 'static {
    /// Declare the nodes and per-node variables.
    fn setup(&mut self, s: &mut AdSetup);
    /// Compute one node's outputs from its inputs.
    fn compute<D: Scalar>(&self, inputs: &AdVals<D>, outputs: &mut AdValsMut<D>);
}

/// The explicit component that evaluates an [`AdFunction`] with exact derivatives.
pub struct AdComponent<F: AdFunction> {
    f: F,
    n_nodes: usize,
    in_node: VarLayout,
    out_node: VarLayout,
    /// Per output scalar (node-local), the node-local input scalars it depends on.
    deps: Vec<Vec<usize>>,
    /// Per output var and input var, the (row, col) pairs of the node-local block.
    block_entries: Vec<Vec<Vec<(usize, usize)>>>,
    in_names: Vec<String>,
    out_names: Vec<String>,
}

impl<F: AdFunction> AdComponent<F> {
    /// Wrap a function.
    pub fn new(f: F) -> Self {
        AdComponent {
            f,
            n_nodes: 1,
            in_node: VarLayout::default(),
            out_node: VarLayout::default(),
            deps: Vec::new(),
            block_entries: Vec::new(),
            in_names: Vec::new(),
            out_names: Vec::new(),
        }
    }

    /// Gather node `k`'s inputs from the component's flat inputs (var-major, node-major).
    fn gather<D: Scalar>(&self, inputs: &[f64], k: usize, out: &mut [D]) {
        let mut off = 0;
        for v in 0..self.in_node.names.len() {
            let r = self.in_node.range(v);
            let sz = r.len();
            let base = off + k * sz;
            for e in 0..sz {
                out[r.start + e] = D::from(inputs[base + e]);
            }
            off += sz * self.n_nodes;
        }
    }

    /// Flat index in the component's concatenated inputs of node `k`, node-local input `j`.
    fn in_flat(&self, k: usize, j: usize) -> usize {
        let v = self.in_node.offsets.partition_point(|&o| o <= j) - 1;
        let r = self.in_node.range(v);
        self.in_node.offsets[v] * self.n_nodes + k * r.len() + (j - r.start)
    }

    fn out_flat(&self, k: usize, i: usize) -> usize {
        let v = self.out_node.offsets.partition_point(|&o| o <= i) - 1;
        let r = self.out_node.range(v);
        self.out_node.offsets[v] * self.n_nodes + k * r.len() + (i - r.start)
    }

    fn eval_node<D: Scalar>(&self, x: &[D], y: &mut [D]) {
        let xi = AdVals {
            layout: &self.in_node,
            data: x,
        };
        let mut yo = AdValsMut {
            layout: &self.out_node,
            data: y,
        };
        self.f.compute(&xi, &mut yo);
    }

    /// The fault of node `k` whose node-local output `i` is the non-finite `yi`: a
    /// non-finite input of the node when there is one (the ODE received it), else the
    /// output. Only called on failure.
    fn value_fault(&self, x: &[f64], k: usize, i: usize, yi: f64) -> NodeFault {
        let name = |l: &VarLayout, names: &[String], j: usize| {
            names[l.offsets.partition_point(|&o| o <= j) - 1].clone()
        };
        match x.iter().position(|v| !v.is_finite()) {
            Some(j) => NodeFault {
                var: FaultVar::Input(name(&self.in_node, &self.in_names, j)),
                node: k,
                kind: FaultKind::of(x[j]),
            },
            None => NodeFault {
                var: FaultVar::Output(name(&self.out_node, &self.out_names, i)),
                node: k,
                kind: FaultKind::of(yi),
            },
        }
    }
}

impl<F: AdFunction> AdComponent<F> {
    /// Evaluate one node with `f64` at the declared default values (1 where a default does
    /// not fit the shape): a name that setup does not declare panics here, at set-up.
    fn trial(&self, inputs: &[VarSpec]) {
        let x: Vec<f64> = inputs
            .iter()
            .flat_map(|v| v.expanded_val().unwrap_or_else(|| vec![1.0; v.size()]))
            .collect();
        let mut y = vec![0.0; self.out_node.size()];
        self.eval_node(&x, &mut y);
    }
}

impl<F: AdFunction> ExplicitComponent for AdComponent<F> {
    fn setup(&mut self, s: &mut ComponentSetup) {
        let mut a = AdSetup::default();
        self.f.setup(&mut a);
        self.n_nodes = a.n_nodes.max(1);
        let n = self.n_nodes;
        let node_shape = |v: &VarSpec| {
            if n == 1 {
                return v.shape.clone();
            }
            let mut d = vec![n];
            if v.size() != 1 || v.shape.0.len() > 1 {
                d.extend(v.shape.0.iter().copied());
            }
            Shape(d)
        };
        for v in &a.inputs {
            let mut spec = v.clone();
            spec.shape = node_shape(v);
            s.inputs.push(spec);
        }
        for v in &a.outputs {
            let mut spec = v.clone();
            spec.shape = node_shape(v);
            s.outputs.push(spec);
        }
        self.in_names = a.inputs.iter().map(|v| v.name.clone()).collect();
        self.out_names = a.outputs.iter().map(|v| v.name.clone()).collect();
        let in_sizes: Vec<usize> = a.inputs.iter().map(VarSpec::size).collect();
        let out_sizes: Vec<usize> = a.outputs.iter().map(VarSpec::size).collect();
        self.in_node = VarLayout::new(self.in_names.clone(), &in_sizes);
        self.out_node = VarLayout::new(self.out_names.clone(), &out_sizes);
        if let Err(m) = a.check_handles() {
            panic!("{m}");
        }
        self.trial(&a.inputs);
        // Dependencies per node-local output scalar.
        let n_in = self.in_node.size();
        self.deps = vec![(0..n_in).collect(); self.out_node.size()];
        for (out, ins) in &a.depends {
            if let Some(ov) = self.out_node.index_of(out) {
                let allowed: Vec<usize> = ins
                    .iter()
                    .filter_map(|i| self.in_node.index_of(i))
                    .flat_map(|iv| self.in_node.range(iv))
                    .collect();
                for i in self.out_node.range(ov) {
                    self.deps[i] = allowed.clone();
                }
            }
        }
        // Declare one sparse block per (output, input) pair with the per-node structure.
        self.block_entries = vec![vec![Vec::new(); self.in_names.len()]; self.out_names.len()];
        for ov in 0..self.out_names.len() {
            let orng = self.out_node.range(ov);
            for iv in 0..self.in_names.len() {
                let irng = self.in_node.range(iv);
                let mut local = Vec::new();
                for i in orng.clone() {
                    for &j in &self.deps[i] {
                        if irng.contains(&j) {
                            local.push((i - orng.start, j - irng.start));
                        }
                    }
                }
                if local.is_empty() {
                    continue;
                }
                let (osz, isz) = (orng.len(), irng.len());
                let mut rows = Vec::with_capacity(local.len() * n);
                let mut cols = Vec::with_capacity(local.len() * n);
                for k in 0..n {
                    for &(r, c) in &local {
                        rows.push(k * osz + r);
                        cols.push(k * isz + c);
                    }
                }
                s.declare_partials_sparse(&self.out_names[ov], &self.in_names[iv], rows, cols);
                self.block_entries[ov][iv] = local;
            }
        }
        // Hessian: per node, the dense lower triangle over the node's inputs.
        let mut hess = Vec::with_capacity(n * n_in * (n_in + 1) / 2);
        for k in 0..n {
            for a_ in 0..n_in {
                for b in 0..=a_ {
                    let (fa, fb) = (self.in_flat(k, a_), self.in_flat(k, b));
                    hess.push((fa.max(fb), fa.min(fb)));
                }
            }
        }
        s.declare_hessian(hess);
    }

    fn compute(&mut self, inputs: &Vals, outputs: &mut ValsMut) -> Result<(), EvalError> {
        let (n_in, n_out) = (self.in_node.size(), self.out_node.size());
        let mut x = vec![0.0f64; n_in];
        let mut y = vec![0.0f64; n_out];
        let flat_in = inputs.as_slice();
        let flat_out = outputs.as_mut_slice();
        if let Some(split) = crate::parallel::split_nodes(self.n_nodes) {
            return self
                .compute_split(&split, flat_in, flat_out)
                .map_err(|f| EvalError::new(f.to_string()));
        }
        let at = Cell::new(0);
        fault::catch_node(&at, || {
            for k in 0..self.n_nodes {
                at.set(k);
                self.gather(flat_in, k, &mut x);
                y.iter_mut().for_each(|v| *v = 0.0);
                self.eval_node(&x, &mut y);
                for (i, &yi) in y.iter().enumerate() {
                    if !yi.is_finite() {
                        return Err(self.value_fault(&x, k, i, yi));
                    }
                    flat_out[self.out_flat(k, i)] = yi;
                }
            }
            Ok(())
        })
        .map_err(|f| EvalError::new(f.to_string()))
    }

    fn compute_partials(
        &mut self,
        inputs: &Vals,
        partials: &mut Partials,
    ) -> Result<(), EvalError> {
        let (n_in, n_out) = (self.in_node.size(), self.out_node.size());
        let flat_in = inputs.as_slice();
        if let Some(split) = crate::parallel::split_nodes(self.n_nodes) {
            return self
                .partials_split(&split, flat_in, partials)
                .map_err(|f| EvalError::new(f.to_string()));
        }
        // jac[i * n_in + j] for the current node.
        let mut jac = vec![0.0; n_out * n_in];
        let n = self.n_nodes;
        let mut xr = vec![0.0f64; n_in];
        let offsets = self.block_offsets(partials);
        let data = partials.data_mut();
        let at = Cell::new(0);
        fault::catch_node(&at, || {
            for k in 0..n {
                at.set(k);
                self.gather(flat_in, k, &mut xr);
                self.node_jacobian(&xr, &mut jac);
                for ov in 0..self.out_names.len() {
                    let orng = self.out_node.range(ov);
                    for iv in 0..self.in_names.len() {
                        let local = &self.block_entries[ov][iv];
                        if local.is_empty() {
                            continue;
                        }
                        let irng = self.in_node.range(iv);
                        let dst = &mut data[offsets[ov * self.in_names.len() + iv]..];
                        let base = k * local.len();
                        for (e, &(r, c)) in local.iter().enumerate() {
                            let v = jac[(orng.start + r) * n_in + irng.start + c];
                            if !v.is_finite() {
                                return Err(NodeFault {
                                    var: FaultVar::Derivative(
                                        self.out_names[ov].clone(),
                                        self.in_names[iv].clone(),
                                    ),
                                    node: k,
                                    kind: FaultKind::of(v),
                                });
                            }
                            dst[base + e] = v;
                        }
                    }
                }
            }
            Ok(())
        })
        .map_err(|f| EvalError::new(f.to_string()))
    }

    fn compute_hessian(
        &mut self,
        inputs: &Vals,
        weights: &Vals,
        hess: &mut [f64],
    ) -> Result<(), EvalError> {
        let (n_in, n_out) = (self.in_node.size(), self.out_node.size());
        let flat_in = inputs.as_slice();
        let w = weights.as_slice();
        if let Some(split) = crate::parallel::split_nodes(self.n_nodes) {
            return self
                .hessian_split(&split, flat_in, w, hess)
                .map_err(|f| EvalError::new(f.to_string()));
        }
        let mut p = 0;
        let tri = n_in * (n_in + 1) / 2;
        let mut xr = vec![0.0f64; n_in];
        let at = Cell::new(0);
        fault::catch_node(&at, || {
            for k in 0..self.n_nodes {
                at.set(k);
                let wk: Vec<f64> = (0..n_out).map(|i| w[self.out_flat(k, i)]).collect();
                self.gather(flat_in, k, &mut xr);
                let hk = &mut hess[p..p + tri];
                self.node_hessian(&xr, &wk, hk);
                if let Some(&h) = hk.iter().find(|h| !h.is_finite()) {
                    return Err(NodeFault {
                        var: FaultVar::SecondDerivative,
                        node: k,
                        kind: FaultKind::of(h),
                    });
                }
                p += tri;
            }
            Ok(())
        })
        .map_err(|f| EvalError::new(f.to_string()))
    }
}
