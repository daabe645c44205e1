//! Threads inside one large solve: the per-node evaluation of vectorized dual-number
//! components (values, partials, Hessian) and the colored linear solves of the totals
//! split over threads, bit-identical to the serial run.
//!
//! Every split is by independent items: chunks of nodes, each computing exactly what the
//! serial loop computes for its nodes, or groups of right-hand sides, each solved exactly
//! as in the serial multi-column substitution (one column's arithmetic never depends on
//! the other columns). No floating-point sum is split or reordered, so a run on any
//! number of threads gives the same bits as a serial one.
//!
//! Small work stays serial (a component below [`Parallelism::min_nodes`] nodes, a system
//! below `8 x min_nodes` rows), and so does all work of a solve that already runs on a
//! rayon worker thread (a case of a batch, which already keeps the cores busy) unless a
//! thread count is set explicitly: threads are not oversubscribed.

use std::cell::RefCell;
use std::num::NonZeroUsize;
use std::ops::Range;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex};

/// Evaluations split over threads so far in this process.
static SPLITS: AtomicU64 = AtomicU64::new(0);

/// How many evaluations (a component's nodes, a group of right-hand sides) this process
/// has split over threads so far: what a test or benchmark reads to know that the threads
/// were used, since the answers themselves do not show it.
pub fn split_count() -> u64 {
    SPLITS.load(Ordering::Relaxed)
}

/// How many threads one solve's own work may use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Threads {
    /// Rayon's global pool (all cores, or `RAYON_NUM_THREADS`) when the work is large,
    /// and serial inside a rayon worker thread (a case of a batch).
    #[default]
    Auto,
    /// Everything on the calling thread.
    Serial,
    /// This many threads (1 is serial), also inside a batch.
    Count(NonZeroUsize),
}

impl Threads {
    /// `0` is [`Threads::Auto`], `1` [`Threads::Serial`], `n` [`Threads::Count`].
    pub fn from_count(n: usize) -> Self {
        match n {
            0 => Threads::Auto,
            1 => Threads::Serial,
            n => Threads::Count(NonZeroUsize::new(n).expect("n > 1")),
        }
    }
}

/// Where one solve's own work may split over threads (see the [module](self) docs).
///
/// ```
/// use dymos_model::{Parallelism, Threads};
/// let p = Parallelism::new().threads(Threads::from_count(2)).min_nodes(500);
/// assert_eq!(p.min_nodes, 500);
/// assert_eq!(Parallelism::default().threads, Threads::Auto);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Parallelism {
    /// The number of threads.
    pub threads: Threads,
    /// The fewest nodes of a vectorized dual-number component whose evaluation is split
    /// (default [`DEFAULT_MIN_NODES`]); the colored solves split their right-hand sides
    /// when `dR/du` has at least `8 x min_nodes` rows.
    pub min_nodes: usize,
}

/// The default [`Parallelism::min_nodes`]: below it the split costs more than it saves
/// (BENCHMARKS.md, "Threads inside one large solve").
pub const DEFAULT_MIN_NODES: usize = 2000;

impl Default for Parallelism {
    fn default() -> Self {
        Parallelism {
            threads: Threads::Auto,
            min_nodes: DEFAULT_MIN_NODES,
        }
    }
}

impl Parallelism {
    /// The default: automatic threads, [`DEFAULT_MIN_NODES`].
    pub fn new() -> Self {
        Self::default()
    }
    /// Everything serial.
    pub fn serial() -> Self {
        Self::new().threads(Threads::Serial)
    }
    /// Use these threads.
    pub fn threads(mut self, t: Threads) -> Self {
        self.threads = t;
        self
    }
    /// Split components of at least `n` nodes (and systems of at least `8 n` rows).
    pub fn min_nodes(mut self, n: usize) -> Self {
        self.min_nodes = n;
        self
    }
}

/// The pool work runs on while a scope is active.
#[derive(Clone)]
enum Pool {
    Global,
    Own(Arc<rayon::ThreadPool>),
}

#[derive(Clone)]
struct Active {
    pool: Pool,
    threads: usize,
    min_nodes: usize,
}

thread_local! {
    static ACTIVE: RefCell<Option<Active>> = const { RefCell::new(None) };
}

/// The pools built for explicit thread counts, kept for the process (one per count).
static POOLS: Mutex<Vec<(usize, Arc<rayon::ThreadPool>)>> = Mutex::new(Vec::new());

fn own_pool(n: usize) -> Option<Arc<rayon::ThreadPool>> {
    let mut pools = POOLS.lock().ok()?;
    if let Some((_, p)) = pools.iter().find(|(k, _)| *k == n) {
        return Some(p.clone());
    }
    let p = Arc::new(
        rayon::ThreadPoolBuilder::new()
            .num_threads(n)
            .build()
            .ok()?,
    );
    pools.push((n, p.clone()));
    Some(p)
}

impl Parallelism {
    fn resolve(&self) -> Option<Active> {
        let (pool, threads) = match self.threads {
            Threads::Serial => return None,
            Threads::Auto => {
                if rayon::current_thread_index().is_some() {
                    return None;
                }
                (Pool::Global, rayon::current_num_threads())
            }
            Threads::Count(n) => (Pool::Own(own_pool(n.get())?), n.get()),
        };
        (threads > 1).then_some(Active {
            pool,
            threads,
            min_nodes: self.min_nodes.max(1),
        })
    }
}

/// Run `f` with this parallelism active on the calling thread (the model's evaluations
/// inside it may split); restores the previous state afterwards.
pub(crate) fn scope<R>(p: &Parallelism, f: impl FnOnce() -> R) -> R {
    let prev = ACTIVE.with(|a| a.replace(p.resolve()));
    struct Restore(Option<Active>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let prev = self.0.take();
            ACTIVE.with(|a| *a.borrow_mut() = prev);
        }
    }
    let _restore = Restore(prev);
    f()
}

/// A split of items (nodes or right-hand sides) over the active threads.
pub(crate) struct Split {
    active: Active,
    /// The item ranges, in order.
    pub chunks: Vec<Range<usize>>,
}

/// The split of `n` nodes of a component when a scope is active and `n` reaches
/// [`Parallelism::min_nodes`]; `None` to stay serial.
pub(crate) fn split_nodes(n: usize) -> Option<Split> {
    let active = ACTIVE.with(|a| a.borrow().clone())?;
    (n >= active.min_nodes).then(|| Split::new(active, n))?
}

/// The split of `n_cols` right-hand sides of a system of `n_rows` rows when a scope is
/// active and `n_rows` reaches `8 x min_nodes`; `None` to stay serial.
pub(crate) fn split_columns(n_rows: usize, n_cols: usize) -> Option<Split> {
    let active = ACTIVE.with(|a| a.borrow().clone())?;
    (n_rows >= active.min_nodes.saturating_mul(8)).then(|| Split::new(active, n_cols))?
}

impl Split {
    /// `n` items in one balanced chunk per thread; `None` for fewer than two items.
    fn new(active: Active, n: usize) -> Option<Split> {
        if n < 2 {
            return None;
        }
        let k = active.threads.min(n);
        let chunks = (0..k).map(|c| c * n / k..(c + 1) * n / k).collect();
        SPLITS.fetch_add(1, Ordering::Relaxed);
        Some(Split { active, chunks })
    }

    /// `f` on every chunk, in parallel; the results in chunk order.
    pub fn map<R: Send>(&self, f: impl Fn(usize, Range<usize>) -> R + Sync) -> Vec<R> {
        use rayon::prelude::*;
        let run = || {
            self.chunks
                .par_iter()
                .enumerate()
                .map(|(c, r)| f(c, r.clone()))
                .collect()
        };
        match &self.active.pool {
            Pool::Global => run(),
            Pool::Own(p) => p.install(run),
        }
    }

    /// `f` on disjoint mutable pieces of `data`, `stride` entries per item, in parallel.
    pub fn for_each_mut<T: Send>(
        &self,
        data: &mut [T],
        stride: usize,
        f: impl Fn(Range<usize>, &mut [T]) + Sync,
    ) {
        use rayon::prelude::*;
        let mut pieces = Vec::with_capacity(self.chunks.len());
        let mut rest = data;
        for r in &self.chunks {
            let (head, tail) = rest.split_at_mut(r.len() * stride);
            pieces.push((r.clone(), head));
            rest = tail;
        }
        let run = || {
            pieces.into_par_iter().for_each(|(r, piece)| f(r, piece));
        };
        match &self.active.pool {
            Pool::Global => run(),
            Pool::Own(p) => p.install(run),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two(min_nodes: usize) -> Parallelism {
        Parallelism::new()
            .threads(Threads::from_count(2))
            .min_nodes(min_nodes)
    }

    #[test]
    fn small_work_and_serial_settings_stay_serial() {
        assert!(split_nodes(10_000).is_none(), "no scope, no split");
        scope(&two(100), || {
            assert!(split_nodes(99).is_none());
            let s = split_nodes(101).expect("at the threshold");
            assert_eq!(s.chunks, vec![0..50, 50..101]);
            assert!(
                split_columns(799, 11).is_none(),
                "fewer rows than 8 x min_nodes"
            );
            assert_eq!(
                split_columns(800, 11).expect("split").chunks,
                vec![0..5, 5..11]
            );
            assert!(split_columns(800, 1).is_none(), "one column");
        });
        scope(&two(100).threads(Threads::Serial), || {
            assert!(split_nodes(10_000).is_none())
        });
        scope(&two(100).threads(Threads::from_count(1)), || {
            assert!(split_nodes(10_000).is_none())
        });
        assert!(split_nodes(10_000).is_none(), "the scope ended");
    }

    /// Automatic threads inside a rayon worker (a case of a batch) stay serial; an
    /// explicit count splits there too.
    #[test]
    fn automatic_threads_stay_serial_inside_a_batch() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        pool.install(|| {
            let auto = Parallelism::new().min_nodes(1);
            scope(&auto, || assert!(split_nodes(1000).is_none()));
            scope(&two(1), || assert!(split_nodes(1000).is_some()));
        });
    }

    /// The pieces of `for_each_mut` are the chunks' own ranges of the data.
    #[test]
    fn pieces_are_the_chunks_ranges() {
        scope(&two(1), || {
            let s = split_nodes(5).unwrap();
            let mut data: Vec<usize> = vec![0; 15];
            s.for_each_mut(&mut data, 3, |r, piece| {
                for (k, v) in piece.iter_mut().enumerate() {
                    *v = r.start * 3 + k;
                }
            });
            assert_eq!(data, (0..15).collect::<Vec<_>>());
            let sums = s.map(|c, r| (c, r.len()));
            assert_eq!(sums, vec![(0, 2), (1, 3)]);
        });
    }
}
