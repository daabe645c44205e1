//! Every compiled-in backend on HS071 and on the banded brachistochrone transcription at
//! about 1e3, 1e4 and 1e5 variables. Prints Markdown tables: median wall time of the
//! whole `solve` call, iterations, milliseconds per iteration, and the ratio to the
//! fastest backend on the same problem in this run. The first table uses the default
//! settings (IPOPT's default monotone barrier update); the second repeats the banded
//! problem with `mu_strategy = adaptive`, which every backend accepts.
//!
//! ```text
//! cargo bench -p dymos-nlp --bench backends                    # pounce, ripopt
//! cargo bench -p dymos-nlp --bench backends --features ipopt   # + system IPOPT
//! DYMOS_NLP_BENCH_MAX_N=10001 cargo bench -p dymos-nlp          # skip the 1e5 cases
//! DYMOS_NLP_BENCH_TABLES=default cargo bench -p dymos-nlp       # only the first table
//! ```

use std::time::Instant;

use dymos_nlp::test_problems::{Brachistochrone, Hs071, TestProblem};
use dymos_nlp::{NlpSettings, OptionValue, Status, available_solvers, solver_by_name};

struct Case {
    label: String,
    n: usize,
    reps: usize,
    make: Box<dyn Fn() -> Box<dyn TestProblem>>,
}

struct Row {
    backend: &'static str,
    status: Status,
    iterations: usize,
    median_s: f64,
    objective: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let k = v.len();
    if k % 2 == 1 {
        v[k / 2]
    } else {
        0.5 * (v[k / 2 - 1] + v[k / 2])
    }
}

fn cases(max_n: usize, hs071: bool, reps: [usize; 3]) -> Vec<Case> {
    let mut cases = Vec::new();
    if hs071 {
        cases.push(Case {
            label: "HS071".into(),
            n: 4,
            reps: 21,
            make: Box::new(|| Box::new(Hs071)),
        });
    }
    for (target, reps) in [1_000usize, 10_000, 100_000].into_iter().zip(reps) {
        let n = Brachistochrone::with_vars(target).n_segments;
        let nv = 4 * (n + 1) + 1;
        if nv <= max_n {
            cases.push(Case {
                label: format!("brachistochrone N={n}"),
                n: nv,
                reps,
                make: Box::new(move || Box::new(Brachistochrone::new(n))),
            });
        }
    }
    cases
}

fn run_table(title: &str, cases: &[Case], settings: &NlpSettings) {
    let backends = available_solvers();
    println!("### {title}");
    println!();
    println!(
        "| problem | n | backend | status | iterations | median wall s | ms / iteration | ratio to fastest |"
    );
    println!("|---|---:|---|---|---:|---:|---:|---:|");
    for case in cases {
        let mut rows = Vec::new();
        for &name in &backends {
            let solver = solver_by_name(name).expect("listed backend");
            let mut times = Vec::with_capacity(case.reps);
            let mut last = None;
            for _ in 0..case.reps {
                let mut p = (case.make)();
                let t = Instant::now();
                let sol = solver.solve(p.as_nlp_mut(), settings).expect("solve");
                times.push(t.elapsed().as_secs_f64());
                last = Some(sol);
            }
            let sol = last.expect("at least one repetition");
            rows.push(Row {
                backend: name,
                status: sol.status,
                iterations: sol.iterations,
                median_s: median(times),
                objective: sol.objective,
            });
        }
        let fastest = rows
            .iter()
            .filter(|r| r.status.is_success())
            .map(|r| r.median_s)
            .fold(f64::INFINITY, f64::min);
        for r in &rows {
            let ratio = if fastest.is_finite() && r.status.is_success() {
                format!("{:.2}", r.median_s / fastest)
            } else {
                "-".into()
            };
            println!(
                "| {} | {} | {} | {} (f = {:.7}) | {} | {:.4} | {:.2} | {} |",
                case.label,
                case.n,
                r.backend,
                r.status,
                r.objective,
                r.iterations,
                r.median_s,
                1e3 * r.median_s / r.iterations.max(1) as f64,
                ratio
            );
        }
    }
    println!();
    println!(
        "repetitions per backend: {}",
        cases
            .iter()
            .map(|c| format!("{} x{}", c.label, c.reps))
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!();
}

fn main() {
    let max_n: usize = std::env::var("DYMOS_NLP_BENCH_MAX_N")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(100_001);
    let tables = std::env::var("DYMOS_NLP_BENCH_TABLES").unwrap_or_else(|_| "all".into());
    println!("backends: {}", available_solvers().join(", "));
    println!();
    if tables == "all" || tables == "default" {
        run_table(
            "Default settings (tol 1e-8, exact Hessian, monotone mu)",
            &cases(max_n, true, [5, 3, 1]),
            &NlpSettings::default(),
        );
    }
    if tables == "all" || tables == "adaptive" {
        let adaptive = NlpSettings {
            options: vec![("mu_strategy".into(), OptionValue::Str("adaptive".into()))],
            ..NlpSettings::default()
        };
        run_table(
            "mu_strategy = adaptive (otherwise default settings)",
            &cases(max_n, false, [3, 1, 1]),
            &adaptive,
        );
    }
}
