//! Growth of the Birkhoff transcription with the number of nodes (issue 16, BENCHMARKS.md
//! "Birkhoff at scale"): the brachistochrone on one Birkhoff segment of `n` LGL nodes,
//! against the baseline of the same run, Radau with `n / 3` segments of order 3 (about the
//! same number of nodes, `4n/3`). For each: set-up (transcription, guesses, model graph,
//! total sparsity, coloring, Hessian plan), the coloring alone, the colors, then a solve
//! capped at `max_iter` iterations and its time per iteration. A third row: Birkhoff on
//! `n / 20` segments of 20 LGL nodes (block-diagonal Birkhoff matrices).
//!
//! `cargo run --release --example birkhoff_growth -- [max_iter] [n ...]`
//! (default `max_iter` 500, `n` 100 300 1000). The coloring cache is off. The one-segment
//! row is skipped above `BIRKHOFF_SINGLE_MAX` nodes (environment, default 1000): its
//! matrices are dense, `n^2` entries per state.

use dymos::grid::GridSpec;
use dymos_model::{ColoringCache, DerivMode};
use dymos_nlp::{NlpSettings, default_solver};
use std::time::Instant;

/// (set-up s, coloring s, colors, iterations, seconds per iteration, t_f, totals s and
/// Hessian s per iteration)
type Row = (f64, f64, usize, usize, f64, f64, f64, f64);

fn measure(grid: GridSpec, max_iter: usize) -> Result<Row, String> {
    let s = |e: dymos::DymosError| e.to_string();
    let t0 = Instant::now();
    let mut oc = dymos_problems::brachistochrone::problem(grid, DerivMode::Auto).map_err(s)?;
    let setup = t0.elapsed().as_secs_f64();
    let p = oc.problem();
    let coloring = p.coloring_time_s();
    let (cf, cr) = p.colors().ok_or("not set up")?;
    let settings = NlpSettings {
        max_iter,
        ..NlpSettings::default()
    };
    let t1 = Instant::now();
    let r = oc.run_driver(&*default_solver(), &settings).map_err(s)?;
    let solve = t1.elapsed().as_secs_f64();
    let it = r.solution.iterations.max(1);
    let t_f = oc.final_value("phase0", "time").map_err(s)?;
    let per = |x: f64| x / it as f64;
    Ok((
        setup,
        coloring,
        cf + cr,
        it,
        per(solve),
        t_f,
        per(r.totals_s),
        per(r.hessian_s),
    ))
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let max_iter: usize = args.first().map_or(Ok(500), |s| s.parse())?;
    let sizes: Vec<usize> = if args.len() > 1 {
        args[1..]
            .iter()
            .map(|s| s.parse())
            .collect::<Result<_, _>>()?
    } else {
        vec![100, 300, 1000]
    };
    let single_max: usize = std::env::var("BIRKHOFF_SINGLE_MAX")
        .ok()
        .map_or(Ok(1000), |s| s.parse())?;
    ColoringCache::set_enabled(false);
    println!(
        "| nodes | transcription | set-up s | coloring s | colors | iterations | s / iteration | of which totals | of which Hessian | t_f | set-up ratio | s/iter ratio |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|---|");
    for n in sizes {
        let radau = measure(GridSpec::radau(n.div_ceil(3), 3), max_iter)?;
        let mut rows = vec![("Radau n/3 x 3", radau)];
        if n <= single_max {
            rows.push((
                "Birkhoff LGL 1 x n",
                measure(GridSpec::birkhoff(n), max_iter)?,
            ));
        }
        let segs = measure(GridSpec::birkhoff_segments(n.div_ceil(20), 20), max_iter)?;
        rows.push(("Birkhoff LGL n/20 x 20", segs));
        for (name, m) in rows {
            let base = radau;
            println!(
                "| {n} | {name} | {:.3} | {:.4} | {} | {} | {:.4} | {:.4} | {:.4} | {:.6} | {:.2} | {:.2} |",
                m.0,
                m.1,
                m.2,
                m.3,
                m.4,
                m.6,
                m.7,
                m.5,
                m.0 / base.0,
                m.4 / base.4
            );
        }
    }
    Ok(())
}
