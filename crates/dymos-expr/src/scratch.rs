//! Per-thread scratch for the tape, one vector per scalar type, so that evaluating a
//! program per node does not allocate.

use crate::program::Program;
use dymos_model::Scalar;
use std::any::{Any, TypeId};
use std::cell::RefCell;

thread_local! {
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
        match all[k].1.downcast_mut::<Vec<D>>() {
            Some(v) => f(v),
            None => f(&mut Vec::new()),
        }
    })
}

impl Program {
    /// Evaluate the tape with this thread's scratch (no allocation after the first call
    /// per scalar type), reading input `v`'s entry `e` as `input(v, e)` and handing each
    /// output `k` to `output(k, value)`. Outputs are not checked here: a caller that needs
    /// the diagnosis of a non-finite output calls [`eval`](Self::eval) at that point.
    #[inline]
    pub fn run<D: Scalar>(
        &self,
        input: &impl Fn(usize, usize) -> D,
        mut output: impl FnMut(usize, D),
    ) {
        with_scratch(|work: &mut Vec<D>| {
            self.eval_tape(input, work);
            for k in 0..self.outputs.len() {
                output(k, self.output_value(work, k));
            }
        });
    }
}
