//! Prints color counts and timings for a few reference patterns.
//!
//! Run with `cargo run --release -p dymos-sparse --example color_stats`.

use dymos_sparse::{Coloring, Pattern};
use std::time::Instant;

fn banded(n: usize, half: usize) -> Pattern {
    let entries =
        (0..n).flat_map(|j| (j.saturating_sub(half)..(j + half + 1).min(n)).map(move |i| (i, j)));
    Pattern::new(n, n, entries).expect("in range")
}

fn arrowhead(n: usize, b: usize) -> Pattern {
    let blocks = (0..n).flat_map(|i| {
        let start = i / b * b;
        (start..(start + b).min(n)).map(move |j| (i, j))
    });
    let dense = (0..n).flat_map(|k| [(n - 1, k), (k, n - 1)]);
    Pattern::new(n, n, blocks.chain(dense)).expect("in range")
}

fn random(m: usize, n: usize, density: f64, seed: u64) -> Pattern {
    let mut s = seed;
    let entries = (0..m * n).filter_map(|k| {
        {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((s >> 11) as f64 / (1u64 << 53) as f64) < density
        }
        .then_some((k / n, k % n))
    });
    let entries: Vec<_> = entries.collect();
    Pattern::new(m, n, entries).expect("in range")
}

fn report(name: &str, p: &Pattern) {
    let t = Instant::now();
    let f = Coloring::forward(p);
    let tf = t.elapsed();
    let t = Instant::now();
    let r = Coloring::reverse(p);
    let tr = t.elapsed();
    let t = Instant::now();
    let b = Coloring::bidirectional(p);
    let tb = t.elapsed();
    let t = Instant::now();
    let best = Coloring::best(p);
    let tbest = t.elapsed();
    println!(
        "{name:<28} {}x{} nnz {:>7}: fwd {:>5} ({tf:.2?})  rev {:>5} ({tr:.2?})  bidir {}+{} ({tb:.2?})  best {:?} {} ({tbest:.2?})",
        p.nrows(),
        p.ncols(),
        p.nnz(),
        f.n_fwd(),
        r.n_rev(),
        b.n_fwd(),
        b.n_rev(),
        best.mode(),
        best.n_total()
    );
}

fn main() {
    report("tridiagonal 1000", &banded(1000, 1));
    report("banded(2) 100000", &banded(100_000, 2));
    report("arrowhead 3x3 blocks, n=99", &arrowhead(99, 3));
    report("arrowhead 3x3 blocks, n=3000", &arrowhead(3000, 3));
    let n = 40;
    let dense = [0, 20]
        .into_iter()
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .chain(
            [10, 39]
                .into_iter()
                .flat_map(|j| (0..n).map(move |i| (i, j))),
        );
    let band = banded(n, 1);
    let multi = Pattern::new(n, n, band.entries().chain(dense)).expect("in range");
    report("tridiag + 2 dense rows/cols", &multi);
    report("random 40x40 d=0.1", &random(40, 40, 0.1, 1));
    report("random 200x300 d=0.02", &random(200, 300, 0.02, 2));
    let t = Instant::now();
    let best = Coloring::best(&arrowhead(100_000, 3));
    println!(
        "arrowhead n=100000 best: {}+{} in {:.2?}",
        best.n_fwd(),
        best.n_rev(),
        t.elapsed()
    );
}
