//! Climb benchmark (issue 8): the whole solve (setup, coloring and solve, as `dymos run`
//! does it) of `min-time-climb` on Gauss-Lobatto 15x3 and Radau 50x3 and of `energy-climb`
//! on Radau 50x3, with the peers' published figures as ratios.
//!
//! Run with `cargo bench -p dymos-problems --bench climb` (add `-- --runs N`, default 5;
//! `-- --option KEY=VALUE` passes a backend option, repeatable). No criterion: it prints a
//! table of the median of N runs (and the fastest and slowest), twice: with the coloring
//! computed in every run (the coloring cache off: a first run) and with the coloring from
//! the cache (what a second `dymos run` of the same problem does), with the time split.

use dymos_model::ColoringCache;
use dymos_nlp::OptionValue;
use dymos_problems::{RunOptions, RunSummary, by_name};

/// One row: problem, grid label, CLI options, peers' times (Dymos + IPOPT, CasADi + IPOPT).
type Case = (
    &'static str,
    &'static str,
    &'static [(&'static str, &'static str)],
    Option<(f64, f64)>,
);

const CASES: &[Case] = &[
    (
        "min-time-climb",
        "GL 15x3",
        &[("transcription", "gauss-lobatto"), ("segments", "15")],
        Some((3.6, 0.26)),
    ),
    (
        "min-time-climb",
        "Radau 50x3",
        &[("transcription", "radau"), ("segments", "50")],
        Some((9.2, 0.69)),
    ),
    ("energy-climb", "Radau 50x3", &[], None),
];

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = args
        .iter()
        .position(|a| a == "--runs")
        .and_then(|k| args.get(k + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let options: Vec<(String, OptionValue)> = args
        .windows(2)
        .filter(|w| w[0] == "--option")
        .filter_map(|w| w[1].split_once('='))
        .map(|(k, v)| (k.to_string(), OptionValue::Str(v.to_string())))
        .collect();
    println!("whole solve, median of {runs} runs (min-max); ratios = peer time / ours");
    if !options.is_empty() {
        println!("backend options: {options:?}");
    }
    println!(
        "| problem | grid | coloring | status | iterations | t_f, s | ours, s | setup (coloring) s | solve s | Dymos+IPOPT, s (ratio) | CasADi, s (ratio) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|---|");
    for (name, grid, opts, peers) in CASES {
        let p = by_name(name).expect("registered built-in");
        let mut o = RunOptions::default();
        for (k, v) in *opts {
            o.extra.insert(k.to_string(), v.to_string());
        }
        o.settings.options.extend(options.iter().cloned());
        for cached in [false, true] {
            ColoringCache::set_enabled(cached);
            if cached {
                // Fill the cache once, outside the timed runs.
                p.run(&o).expect("the built-in runs");
            }
            let mut runs_of: Vec<RunSummary> = (0..runs)
                .map(|_| p.run(&o).expect("the built-in runs"))
                .collect();
            runs_of.sort_by(|a, b| a.time.total.total_cmp(&b.time.total));
            let s = &runs_of[runs_of.len() / 2];
            let med = s.time.total;
            let (lo, hi) = (runs_of[0].time.total, runs_of[runs_of.len() - 1].time.total);
            let peer = |t: Option<f64>| t.map_or("-".into(), |t| format!("{t} ({:.1}x)", t / med));
            println!(
                "| {name} | {grid} | {} | {} | {} | {:.2} | {med:.3} ({lo:.3}-{hi:.3}) | {:.3} ({:.3}) | {:.3} | {} | {} |",
                if cached { "cached" } else { "computed" },
                s.status,
                s.iterations,
                s.objective,
                s.time.setup,
                s.time.coloring,
                s.time.solve,
                peer(peers.map(|p| p.0)),
                peer(peers.map(|p| p.1)),
            );
        }
    }
    ColoringCache::set_enabled(true);
}
