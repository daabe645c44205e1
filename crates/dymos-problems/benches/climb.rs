//! Climb benchmark (issue 8): the whole solve (setup, coloring and solve, as `dymos run`
//! does it) of `min-time-climb` on Gauss-Lobatto 15x3 and Radau 50x3 and of `energy-climb`
//! on Radau 50x3, with the peers' published figures as ratios.
//!
//! Run with `cargo bench -p dymos-problems --bench climb` (add `-- --runs N`, default 5).
//! No criterion: it prints a table of the median of N runs (and the fastest and slowest).

use dymos_problems::{RunOptions, by_name};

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
    println!("whole solve, median of {runs} runs (min-max); ratios = peer time / ours");
    println!(
        "| problem | grid | status | iterations | t_f, s | ours, s | Dymos+IPOPT, s (ratio) | CasADi, s (ratio) |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (name, grid, opts, peers) in CASES {
        let p = by_name(name).expect("registered built-in");
        let mut o = RunOptions::default();
        for (k, v) in *opts {
            o.extra.insert(k.to_string(), v.to_string());
        }
        let mut times = Vec::new();
        let mut last = None;
        for _ in 0..runs {
            let s = p.run(&o).expect("the built-in runs");
            times.push(s.time.total);
            last = Some(s);
        }
        let s = last.expect("at least one run");
        times.sort_by(f64::total_cmp);
        let med = times[times.len() / 2];
        let peer = |t: Option<f64>| t.map_or("-".into(), |t| format!("{t} ({:.1}x)", t / med));
        println!(
            "| {name} | {grid} | {:?} | {} | {:.2} | {med:.3} ({:.3}-{:.3}) | {} | {} |",
            s.status,
            s.iterations,
            s.objective,
            times[0],
            times[times.len() - 1],
            peer(peers.map(|p| p.0)),
            peer(peers.map(|p| p.1)),
        );
    }
}
