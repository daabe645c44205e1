//! The flat, set-up model: components in execution order over one global output vector.

use crate::component::{
    BlockLayout, ExplicitComponent, ImplicitComponent, PartialDecl, Vals, ValsMut, VarLayout,
};
use crate::solvers::NonlinearSolver;
use crate::vars::Shape;
use std::collections::HashMap;
use std::ops::Range;

/// What a flat component computes.
pub(crate) enum CompKind {
    Explicit(Box<dyn ExplicitComponent>),
    Implicit(Box<dyn ImplicitComponent>),
    Ivc,
}

/// A component after setup.
pub(crate) struct FlatComp {
    pub path: String,
    pub kind: CompKind,
    pub in_layout: VarLayout,
    pub out_layout: VarLayout,
    /// Global input ids in local order.
    pub inputs: Vec<usize>,
    /// This component's outputs in the global vector `u`.
    pub u_range: Range<usize>,
    /// Gathered input values.
    pub in_buf: Vec<f64>,
    pub partials: Vec<PartialDecl>,
    pub blocks: Vec<BlockLayout>,
    pub partial_vals: Vec<f64>,
    /// Lower-triangle structure of the component's second derivatives (local flat indices).
    pub hessian: Option<Vec<(usize, usize)>>,
}

/// An output variable.
#[derive(Debug, Clone)]
pub(crate) struct OutVar {
    pub abs: String,
    pub prom: String,
    pub comp: usize,
    pub start: usize,
    pub size: usize,
    pub shape: Shape,
    pub units: Option<String>,
    pub lower: Option<f64>,
    pub upper: Option<f64>,
}

/// An input variable and how it is gathered from its source output.
#[derive(Debug, Clone)]
pub(crate) struct InVar {
    pub abs: String,
    pub prom: String,
    pub local_start: usize,
    pub size: usize,
    pub shape: Shape,
    pub units: Option<String>,
    /// Source output id.
    pub src: usize,
    /// Flat indices into the source (`None`: the identity).
    pub src_indices: Option<Vec<usize>>,
    /// `input = (source + offset) * scale`.
    pub scale: f64,
    pub offset: f64,
}

impl InVar {
    /// Global `u` index feeding entry `k` of this input.
    pub fn src_u(&self, outputs: &[OutVar], k: usize) -> usize {
        let s = &outputs[self.src];
        s.start + self.src_indices.as_ref().map_or(k, |idx| idx[k])
    }
}

/// A child of a group after setup.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum ChildRef {
    Comp(usize),
    Group(usize),
}

/// A group after setup: its children in execution order and its ranges.
pub(crate) struct GroupRt {
    pub path: String,
    pub children: Vec<ChildRef>,
    pub comps: Range<usize>,
    pub u_range: Range<usize>,
    pub solver: Option<NonlinearSolver>,
}

/// The set-up model.
pub(crate) struct Model {
    pub comps: Vec<FlatComp>,
    pub outputs: Vec<OutVar>,
    pub inputs: Vec<InVar>,
    pub groups: Vec<GroupRt>,
    /// Global output vector.
    pub u: Vec<f64>,
    /// Name lookups: promoted and absolute output names.
    pub out_names: HashMap<String, usize>,
    /// Promoted and absolute input names (promoted names may map to several inputs).
    pub in_names: HashMap<String, Vec<usize>>,
    /// Per Newton group: its Jacobian assembler and LU, built on first use.
    pub newton_cache: HashMap<
        usize,
        (
            crate::derivatives::Assembler,
            crate::solvers::linear::SparseLu,
        ),
    >,
    /// Per Newton group with `restore_on_failure`: its outputs after the last
    /// converged solve.
    pub newton_last_good: HashMap<usize, Vec<f64>>,
}

impl Model {
    /// Total size of the output vector.
    pub fn n_u(&self) -> usize {
        self.u.len()
    }

    /// Gather component `c`'s inputs from `u`.
    pub fn gather(&mut self, c: usize) {
        let comp = &mut self.comps[c];
        for &i in &comp.inputs {
            let inv = &self.inputs[i];
            let src = &self.outputs[inv.src];
            for k in 0..inv.size {
                let su = src.start + inv.src_indices.as_ref().map_or(k, |idx| idx[k]);
                comp.in_buf[inv.local_start + k] = (self.u[su] + inv.offset) * inv.scale;
            }
        }
    }

    /// Run component `c` once (gather, then compute or its own solve).
    pub fn run_comp(&mut self, c: usize) -> Result<(), String> {
        self.gather(c);
        let comp = &mut self.comps[c];
        let r = comp.u_range.clone();
        let inputs = Vals::new(&comp.in_layout, &comp.in_buf);
        let result = match &mut comp.kind {
            CompKind::Ivc => Ok(()),
            CompKind::Explicit(e) => {
                let mut out = ValsMut::new(&comp.out_layout, &mut self.u[r]);
                catch(|| e.compute(&inputs, &mut out))
            }
            CompKind::Implicit(im) => {
                let mut out = ValsMut::new(&comp.out_layout, &mut self.u[r]);
                match catch_opt(|| im.solve_nonlinear(&inputs, &mut out)) {
                    Some(res) => res,
                    None => Ok(()),
                }
            }
        };
        result.map_err(|m| format!("component '{}': {m}", comp.path))
    }

    /// Evaluate the residuals of component `c` into `res` (length of its outputs):
    /// `u - f(inputs)` for explicit, the user's residuals for implicit, 0 for independent.
    pub fn residual_comp(&mut self, c: usize, res: &mut [f64]) -> Result<(), String> {
        self.gather(c);
        let comp = &mut self.comps[c];
        let r = comp.u_range.clone();
        let inputs = Vals::new(&comp.in_layout, &comp.in_buf);
        let result = match &mut comp.kind {
            CompKind::Ivc => {
                res.iter_mut().for_each(|v| *v = 0.0);
                Ok(())
            }
            CompKind::Explicit(e) => {
                res.copy_from_slice(&self.u[r.clone()]);
                let mut out = ValsMut::new(&comp.out_layout, res);
                let out_ok = catch(|| e.compute(&inputs, &mut out));
                if out_ok.is_ok() {
                    for (k, v) in res.iter_mut().enumerate() {
                        *v = self.u[r.start + k] - *v;
                    }
                }
                out_ok
            }
            CompKind::Implicit(im) => {
                let outs = Vals::new(&comp.out_layout, &self.u[r]);
                let mut rv = ValsMut::new(&comp.out_layout, res);
                catch(|| im.apply_nonlinear(&inputs, &outs, &mut rv))
            }
        };
        result.map_err(|m| format!("component '{}': {m}", comp.path))
    }
}

/// Run user code, turning an error or a panic into a message.
pub(crate) fn catch<F: FnOnce() -> Result<(), dymos_nlp::EvalError>>(f: F) -> Result<(), String> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(Ok(())) => Ok(()),
        Ok(Err(e)) => Err(e.message),
        Err(p) => Err(panic_message(p)),
    }
}

fn catch_opt<F: FnOnce() -> Option<Result<(), dymos_nlp::EvalError>>>(
    f: F,
) -> Option<Result<(), String>> {
    match std::panic::catch_unwind(std::panic::AssertUnwindSafe(f)) {
        Ok(Some(Ok(()))) => Some(Ok(())),
        Ok(Some(Err(e))) => Some(Err(e.message)),
        Ok(None) => None,
        Err(p) => Some(Err(panic_message(p))),
    }
}

pub(crate) fn panic_message(p: Box<dyn std::any::Any + Send>) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        format!("panicked: {s}")
    } else if let Some(s) = p.downcast_ref::<String>() {
        format!("panicked: {s}")
    } else {
        "panicked".to_string()
    }
}
