//! A vectorized [`AdComponent`]'s nodes split over threads (see [`crate::parallel`]).
//!
//! Each chunk of nodes runs the serial loop body for its nodes into a buffer of its own,
//! in the serial order, and stops at its first fault; the buffers are then written out in
//! chunk order up to the first fault, so the component's outputs, partials and fault are
//! exactly the serial loop's.

use super::fault::{FaultKind, FaultVar, NodeFault, catch_node};
use super::{AdComponent, AdFunction};
use crate::component::Partials;
use crate::parallel::Split;
use std::cell::Cell;
use std::ops::Range;

/// What one chunk computed: its values in the serial loop's order and, if it stopped at a
/// fault, the fault with the number of values the serial loop would have written before it.
struct Chunk {
    values: Vec<f64>,
    fault: Option<(NodeFault, usize)>,
}

/// The values of the chunks up to the first fault, in order, and that fault.
fn join(chunks: Vec<Chunk>) -> (Vec<f64>, Option<NodeFault>) {
    let mut all = Vec::with_capacity(chunks.iter().map(|c| c.values.len()).sum());
    for mut c in chunks {
        if let Some((f, upto)) = c.fault {
            c.values.truncate(upto);
            all.extend_from_slice(&c.values);
            return (all, Some(f));
        }
        all.extend_from_slice(&c.values);
    }
    (all, None)
}

impl<F: AdFunction> AdComponent<F> {
    /// The outputs of nodes `r`, node-major.
    fn compute_chunk(&self, flat_in: &[f64], r: Range<usize>) -> Chunk {
        let (n_in, n_out) = (self.in_node.size(), self.out_node.size());
        let mut x = vec![0.0f64; n_in];
        let mut y = vec![0.0f64; n_out];
        let mut values = Vec::with_capacity(r.len() * n_out);
        let at = Cell::new(r.start);
        let res = catch_node(&at, || {
            for k in r {
                at.set(k);
                self.gather(flat_in, k, &mut x);
                y.iter_mut().for_each(|v| *v = 0.0);
                self.eval_node(&x, &mut y);
                for (i, &yi) in y.iter().enumerate() {
                    if !yi.is_finite() {
                        return Err(self.value_fault(&x, k, i, yi));
                    }
                    values.push(yi);
                }
            }
            Ok(())
        });
        let upto = values.len();
        Chunk {
            values,
            fault: res.err().map(|f| (f, upto)),
        }
    }

    /// [`compute`](crate::ExplicitComponent::compute)'s loop over the chunks of `split`.
    pub(super) fn compute_split(
        &self,
        split: &Split,
        flat_in: &[f64],
        flat_out: &mut [f64],
    ) -> Result<(), NodeFault> {
        let n_out = self.out_node.size();
        let (values, fault) = join(split.map(|_, r| self.compute_chunk(flat_in, r)));
        for (p, &v) in values.iter().enumerate() {
            flat_out[self.out_flat(p / n_out, p % n_out)] = v;
        }
        fault.map_or(Ok(()), Err)
    }

    /// The partials of nodes `r` in the serial loop's order (node, output var, input var,
    /// entry).
    fn partials_chunk(&self, flat_in: &[f64], r: Range<usize>) -> Chunk {
        let (n_in, n_out) = (self.in_node.size(), self.out_node.size());
        let mut jac = vec![0.0; n_out * n_in];
        let mut xr = vec![0.0f64; n_in];
        let per_node: usize = self.block_entries.iter().flatten().map(Vec::len).sum();
        let mut values = Vec::with_capacity(r.len() * per_node);
        let at = Cell::new(r.start);
        let res = catch_node(&at, || {
            for k in r {
                at.set(k);
                self.gather(flat_in, k, &mut xr);
                self.node_jacobian(&xr, &mut jac);
                for ov in 0..self.out_names.len() {
                    let orng = self.out_node.range(ov);
                    for iv in 0..self.in_names.len() {
                        let irng = self.in_node.range(iv);
                        for &(r, c) in &self.block_entries[ov][iv] {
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
                            values.push(v);
                        }
                    }
                }
            }
            Ok(())
        });
        let upto = values.len();
        Chunk {
            values,
            fault: res.err().map(|f| (f, upto)),
        }
    }

    /// [`compute_partials`](crate::ExplicitComponent::compute_partials)'s loop over the
    /// chunks of `split`.
    pub(super) fn partials_split(
        &self,
        split: &Split,
        flat_in: &[f64],
        partials: &mut Partials,
    ) -> Result<(), NodeFault> {
        let (values, fault) = join(split.map(|_, r| self.partials_chunk(flat_in, r)));
        let mut it = values.into_iter();
        let offsets = self.block_offsets(partials);
        let data = partials.data_mut();
        'nodes: for k in 0..self.n_nodes {
            for ov in 0..self.out_names.len() {
                for iv in 0..self.in_names.len() {
                    let local = &self.block_entries[ov][iv];
                    if local.is_empty() {
                        continue;
                    }
                    let dst = &mut data[offsets[ov * self.in_names.len() + iv]..];
                    let base = k * local.len();
                    for e in 0..local.len() {
                        let Some(v) = it.next() else { break 'nodes };
                        dst[base + e] = v;
                    }
                }
            }
        }
        fault.map_or(Ok(()), Err)
    }

    /// Each declared block's offset in `partials`' flat values, indexed `ov * n_in + iv`
    /// (0 for a block this component does not write): looked up by name once per
    /// evaluation, not once per node.
    pub(super) fn block_offsets(&self, partials: &Partials) -> Vec<usize> {
        let mut offsets = vec![0; self.out_names.len() * self.in_names.len()];
        for ov in 0..self.out_names.len() {
            for iv in 0..self.in_names.len() {
                if !self.block_entries[ov][iv].is_empty() {
                    offsets[ov * self.in_names.len() + iv] = partials
                        .offset_of(&self.out_names[ov], &self.in_names[iv])
                        .expect("declared in setup");
                }
            }
        }
        offsets
    }

    /// [`compute_hessian`](crate::ExplicitComponent::compute_hessian)'s loop over the
    /// chunks of `split`: each node's triangle is its own slice of `hess`, so every chunk
    /// writes its nodes in place; the first chunk's fault is the serial loop's.
    pub(super) fn hessian_split(
        &self,
        split: &Split,
        flat_in: &[f64],
        w: &[f64],
        hess: &mut [f64],
    ) -> Result<(), NodeFault> {
        let (n_in, n_out) = (self.in_node.size(), self.out_node.size());
        let tri = n_in * (n_in + 1) / 2;
        let faults: std::sync::Mutex<Vec<(usize, NodeFault)>> = Default::default();
        split.for_each_mut(hess, tri, |r, piece| {
            let mut xr = vec![0.0f64; n_in];
            let at = Cell::new(r.start);
            let start = r.start;
            let res = catch_node(&at, || {
                for k in r {
                    at.set(k);
                    let wk: Vec<f64> = (0..n_out).map(|i| w[self.out_flat(k, i)]).collect();
                    self.gather(flat_in, k, &mut xr);
                    let p = (k - start) * tri;
                    let hk = &mut piece[p..p + tri];
                    self.node_hessian(&xr, &wk, hk);
                    if let Some(&h) = hk.iter().find(|h| !h.is_finite()) {
                        return Err(NodeFault {
                            var: FaultVar::SecondDerivative,
                            node: k,
                            kind: FaultKind::of(h),
                        });
                    }
                }
                Ok(())
            });
            if let Err(f) = res {
                faults.lock().expect("no panic holds it").push((start, f));
            }
        });
        let mut faults = faults.into_inner().expect("no panic holds it");
        faults.sort_by_key(|(start, _)| *start);
        faults.into_iter().next().map_or(Ok(()), |(_, f)| Err(f))
    }
}

#[cfg(test)]
mod tests {
    use crate::component::{AdComponent, AdFunction, AdSetup, AdVals, AdValsMut, Scalar};
    use crate::component::{ComponentSetup, ExplicitComponent, Vals, VarLayout};
    use crate::parallel::{Parallelism, Threads, scope};

    /// `y = sqrt(a) b + sin(a)`, `z = a b^2` over `n` nodes: NaN where `a < 0`.
    struct Root(usize);

    impl AdFunction for Root {
        fn setup(&mut self, s: &mut AdSetup) {
            s.nodes(self.0);
            s.add_input("a", 1);
            s.add_input("b", 1);
            s.add_output("y", 1);
            s.add_output("z", 1);
        }
        fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
            let (a, b) = (i.scalar("a"), i.scalar("b"));
            o.set("y", a.sqrt() * b + a.sin());
            o.set("z", a * b * b);
        }
    }

    const N: usize = 101;

    fn component() -> AdComponent<Root> {
        let mut c = AdComponent::new(Root(N));
        c.setup(&mut ComponentSetup::default());
        c
    }

    /// Inputs `a` then `b`, node-major within each; `a` negative at `bad` nodes.
    fn inputs(bad: &[usize]) -> Vec<f64> {
        let a = (0..N).map(|k| {
            if bad.contains(&k) {
                -1.0
            } else {
                0.5 + 0.01 * k as f64
            }
        });
        let b = (0..N).map(|k| 1.5 - 0.02 * k as f64);
        a.chain(b).collect()
    }

    /// The outputs (`y` then `z`) and the error of one evaluation under `p`.
    fn run(p: &Parallelism, bad: &[usize]) -> (Vec<f64>, Option<String>, Vec<f64>) {
        let mut c = component();
        let lin = VarLayout::new(vec!["a".into(), "b".into()], &[N, N]);
        let lout = VarLayout::new(vec!["y".into(), "z".into()], &[N, N]);
        let x = inputs(bad);
        let mut y = vec![7.0; 2 * N];
        let (err, hess) = scope(p, || {
            let err = c
                .compute(
                    &Vals::new(&lin, &x),
                    &mut crate::ValsMut::new(&lout, &mut y),
                )
                .err()
                .map(|e| e.message);
            let w: Vec<f64> = (0..2 * N).map(|k| 0.3 - 0.01 * k as f64).collect();
            let mut h = vec![0.0; 3 * N];
            let _ = c.compute_hessian(&Vals::new(&lin, &x), &Vals::new(&lout, &w), &mut h);
            (err, h)
        });
        (y, err, hess)
    }

    fn threads() -> Parallelism {
        Parallelism::new()
            .threads(Threads::from_count(3))
            .min_nodes(2)
    }

    /// Split over three threads: the same outputs and second derivatives bit for bit, and
    /// on faults in the second and third chunks the serial loop's fault (the first node)
    /// and the serial loop's partial outputs.
    #[test]
    fn split_nodes_give_the_serial_bits_and_the_serial_fault() {
        for bad in [&[][..], &[40, 90], &[90]] {
            let (ys, es, hs) = run(&Parallelism::serial(), bad);
            let (yt, et, ht) = run(&threads(), bad);
            assert_eq!(es, et, "bad nodes {bad:?}");
            let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
            assert_eq!(bits(&ys), bits(&yt), "outputs, bad nodes {bad:?}");
            if bad.is_empty() {
                assert!(es.is_none());
                assert_eq!(bits(&hs), bits(&ht), "Hessian");
            } else {
                let node = bad[0];
                assert!(es.unwrap().contains(&format!("node {node}")));
            }
        }
    }
}
