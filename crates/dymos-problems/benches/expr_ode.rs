//! Expression ODEs (issue 15): the brachistochrone and the minimum-time climb solved with
//! the ODE written as expressions (`dymos::ExprOde`) and with the compiled Rust ODE, on the
//! same grid, runs interleaved (the order alternating), the median of N of each.
//!
//! Run with `cargo bench --workspace --bench expr_ode` (add `-- --runs N`, default 7). No
//! criterion: it prints a table of the medians (problem set-up plus solve, as a user's
//! program does it; the coloring cache off, so both compute their coloring) and the ratio
//! expression / Rust.

use dymos::grid::GridSpec;
use dymos::{ExprOde, OptimalControlProblem, RunSettings, run_problem};
use dymos_model::{ColoringCache, DerivMode};
use dymos_problems::{brachistochrone, min_time_climb};
use std::time::Instant;

fn brachistochrone_expr() -> ExprOde {
    ExprOde::new()
        .input("v", Some("m/s"))
        .input("theta", Some("rad"))
        .input("g", Some("m/s**2"))
        .output("xdot", "v*sin(theta)", Some("m/s"))
        .output("ydot", "-v*cos(theta)", Some("m/s"))
        .output("vdot", "g*cos(theta)", Some("m/s**2"))
        .build()
        .expect("the expressions compile")
}

type Build = Box<dyn Fn() -> OptimalControlProblem>;

/// Set up and solve once: (seconds, iterations, final time).
fn solve(build: &Build) -> (f64, usize, f64) {
    let t0 = Instant::now();
    let mut oc = build();
    let r = run_problem(&mut oc, &RunSettings::new()).expect("the problem runs");
    let dt = t0.elapsed().as_secs_f64();
    assert!(r.is_success(), "{}", r.status);
    let t_f = oc.final_value("phase0", "time").expect("a time");
    (dt, r.iterations, t_f)
}

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let runs: usize = args
        .iter()
        .position(|a| a == "--runs")
        .and_then(|k| args.get(k + 1))
        .and_then(|v| v.parse().ok())
        .unwrap_or(7);
    ColoringCache::set_enabled(false);
    let mode = DerivMode::Auto;
    let cases: Vec<(&str, &str, Build, Build)> = vec![
        (
            "brachistochrone",
            "Radau 10x3",
            Box::new(move || brachistochrone::problem(GridSpec::radau(10, 3), mode).unwrap()),
            Box::new(move || {
                let ph =
                    brachistochrone::phase_with(brachistochrone_expr(), GridSpec::radau(10, 3));
                brachistochrone::problem_of(ph, mode).unwrap()
            }),
        ),
        (
            "brachistochrone",
            "Radau 100x3",
            Box::new(move || brachistochrone::problem(GridSpec::radau(100, 3), mode).unwrap()),
            Box::new(move || {
                let ph =
                    brachistochrone::phase_with(brachistochrone_expr(), GridSpec::radau(100, 3));
                brachistochrone::problem_of(ph, mode).unwrap()
            }),
        ),
        (
            "min-time-climb",
            "GL 15x3",
            Box::new(move || {
                min_time_climb::problem(GridSpec::gauss_lobatto(15, 3), mode).unwrap()
            }),
            Box::new(move || {
                let ode = min_time_climb::expr::expr_ode().unwrap();
                let ph = min_time_climb::phase_with(ode, GridSpec::gauss_lobatto(15, 3));
                min_time_climb::problem_of(ph, mode).unwrap()
            }),
        ),
        (
            "min-time-climb",
            "Radau 50x3",
            Box::new(move || min_time_climb::problem(GridSpec::radau(50, 3), mode).unwrap()),
            Box::new(move || {
                let ode = min_time_climb::expr::expr_ode().unwrap();
                let ph = min_time_climb::phase_with(ode, GridSpec::radau(50, 3));
                min_time_climb::problem_of(ph, mode).unwrap()
            }),
        ),
    ];
    println!("set-up + solve, median of {runs} interleaved runs; ratio = expressions / Rust");
    println!(
        "| problem | grid | Rust ODE, s | ExprOde, s | ratio | iterations (Rust / expr) | t_f (Rust / expr) |"
    );
    println!("|---|---|---|---|---|---|---|");
    for (name, grid, rust, expr) in &cases {
        // One warm-up of each (page faults, lazily built tables).
        solve(rust);
        solve(expr);
        let (mut tr, mut te) = (Vec::new(), Vec::new());
        let (mut last_r, mut last_e) = ((0, 0.0), (0, 0.0));
        for k in 0..runs {
            let order: [(&Build, bool); 2] = if k % 2 == 0 {
                [(rust, true), (expr, false)]
            } else {
                [(expr, false), (rust, true)]
            };
            for (b, is_rust) in order {
                let (t, it, tf) = solve(b);
                if is_rust {
                    tr.push(t);
                    last_r = (it, tf);
                } else {
                    te.push(t);
                    last_e = (it, tf);
                }
            }
        }
        let (mr, me) = (median(&mut tr), median(&mut te));
        println!(
            "| {name} | {grid} | {mr:.4} | {me:.4} | {:.2}x | {} / {} | {:.6} / {:.6} |",
            me / mr,
            last_r.0,
            last_e.0,
            last_r.1,
            last_e.1
        );
    }
    ColoringCache::set_enabled(true);
}
