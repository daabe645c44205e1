//! Coloring counts and times on the length-constrained brachistochrone's total-Jacobian
//! patterns (paper section III.C; fixtures written by dymos-problems' `dump_pattern`).
//!
//! `cargo bench -p dymos-sparse --bench coloring [-- <extra pattern files>]`

#[path = "../tests/suite/common/fixture.rs"]
mod fixture;

use dymos_sparse::{Coloring, Pattern};
use std::time::{Duration, Instant};

/// The coloring and the best time over `reps` runs.
fn timed(reps: usize, f: impl Fn() -> Coloring) -> (Coloring, Duration) {
    let mut best = Duration::MAX;
    let mut out = None;
    for _ in 0..reps {
        let t = Instant::now();
        let c = f();
        best = best.min(t.elapsed());
        out = Some(c);
    }
    (out.expect("reps > 0"), best)
}

fn row(name: &str, p: &Pattern) {
    let reps = if p.nnz() < 20_000 { 5 } else { 2 };
    let (f, tf) = timed(reps, || Coloring::forward(p));
    let (r, tr) = timed(reps, || Coloring::reverse(p));
    let (d, td) = timed(reps, || Coloring::bidirectional_direct(p));
    let (s, ts) = timed(reps, || Coloring::bidirectional_substitution(p));
    let (b, tb) = timed(reps, || Coloring::best(p));
    for c in [&f, &r, &d, &s, &b] {
        c.validate().expect("valid coloring");
    }
    let ms = |t: Duration| format!("{:.2}", t.as_secs_f64() * 1e3);
    println!(
        "| {name} | {} | {} | {} | {} ({} ms) | {} ({} ms) | {}+{} ({} ms) | {}+{}, {} subst. ({} ms) | {:?} {} ({} ms) |",
        p.nrows(),
        p.ncols(),
        p.nnz(),
        f.n_fwd(),
        ms(tf),
        r.n_rev(),
        ms(tr),
        d.n_fwd(),
        d.n_rev(),
        ms(td),
        s.n_fwd(),
        s.n_rev(),
        s.n_substituted(),
        ms(ts),
        b.mode(),
        b.n_total(),
        ms(tb),
    );
}

fn main() {
    println!(
        "| pattern | rows | cols | nnz | fwd colors | rev colors | bidir direct fwd+rev | bidir substitution fwd+rev | best |"
    );
    println!("|---|---|---|---|---|---|---|---|---|");
    for name in ["lcb_radau50x3.txt", "lcb_radau500x3.txt"] {
        row(name, &fixture::load(name));
    }
    for path in std::env::args().skip(1).filter(|a| !a.starts_with("--")) {
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let p = fixture::parse_pattern(&text).unwrap_or_else(|e| panic!("{path}: {e}"));
        row(&path, &p);
    }
}
