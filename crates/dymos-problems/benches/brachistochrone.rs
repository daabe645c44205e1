//! Brachistochrone benchmark (issue 3): the whole solve of Dymos' first example, setup
//! included, on Radau and Gauss-Lobatto grids, split into setup / coloring / solve and,
//! inside the solve, into our function and derivative evaluations versus the NLP backend;
//! then the growth of the cost per iteration from 10 to 10,000 segments.
//!
//! Run with `cargo bench -p dymos-problems --bench brachistochrone` (add `-- --quick` to
//! skip the largest grid). No criterion: it prints tables. Every figure is the median of
//! several repeats; the baselines are in the same run (the peers' published figures beside
//! ours, and the 10-segment row of the growth table).

use dymos::grid::{GridSpec, Transcription};
use dymos_model::DerivMode;
use dymos_nlp::{
    EvalError, IterationStats, Nlp, NlpSettings, NlpSolution, OptionValue, default_solver,
};
use dymos_problems::brachistochrone::problem;
use std::time::Instant;

/// Seconds spent in each kind of callback.
#[derive(Debug, Clone, Copy, Default)]
struct CallTimes {
    f: f64,
    g: f64,
    grad: f64,
    jac: f64,
    hess: f64,
    n_hess: usize,
}

impl CallTimes {
    fn total(&self) -> f64 {
        self.f + self.g + self.grad + self.jac + self.hess
    }
}

/// An [`Nlp`] that times every evaluation callback of the one it wraps.
struct TimedNlp<N: Nlp> {
    inner: N,
    t: CallTimes,
}

fn timed<R>(acc: &mut f64, f: impl FnOnce() -> R) -> R {
    let t0 = Instant::now();
    let r = f();
    *acc += t0.elapsed().as_secs_f64();
    r
}

impl<N: Nlp> Nlp for TimedNlp<N> {
    fn n_vars(&self) -> usize {
        self.inner.n_vars()
    }
    fn n_cons(&self) -> usize {
        self.inner.n_cons()
    }
    fn var_bounds(&self, x_l: &mut [f64], x_u: &mut [f64]) {
        self.inner.var_bounds(x_l, x_u)
    }
    fn con_bounds(&self, g_l: &mut [f64], g_u: &mut [f64]) {
        self.inner.con_bounds(g_l, g_u)
    }
    fn initial_point(&self, x0: &mut [f64]) {
        self.inner.initial_point(x0)
    }
    fn objective(&mut self, x: &[f64]) -> Result<f64, EvalError> {
        timed(&mut self.t.f, || self.inner.objective(x))
    }
    fn gradient(&mut self, x: &[f64], grad: &mut [f64]) -> Result<(), EvalError> {
        timed(&mut self.t.grad, || self.inner.gradient(x, grad))
    }
    fn constraints(&mut self, x: &[f64], g: &mut [f64]) -> Result<(), EvalError> {
        timed(&mut self.t.g, || self.inner.constraints(x, g))
    }
    fn jacobian_structure(&self) -> Vec<(usize, usize)> {
        self.inner.jacobian_structure()
    }
    fn jacobian_values(&mut self, x: &[f64], values: &mut [f64]) -> Result<(), EvalError> {
        timed(&mut self.t.jac, || self.inner.jacobian_values(x, values))
    }
    fn hessian_structure(&self) -> Option<Vec<(usize, usize)>> {
        self.inner.hessian_structure()
    }
    fn hessian_values(
        &mut self,
        x: &[f64],
        obj_factor: f64,
        lambda: &[f64],
        values: &mut [f64],
    ) -> Result<(), EvalError> {
        self.t.n_hess += 1;
        timed(&mut self.t.hess, || {
            self.inner.hessian_values(x, obj_factor, lambda, values)
        })
    }
    fn intermediate(&mut self, stats: &IterationStats) -> bool {
        self.inner.intermediate(stats)
    }
}

/// One whole solve: build and set up the problem, solve, read `t_f`.
#[derive(Debug, Clone, Copy, Default)]
struct Run {
    setup: f64,
    coloring: f64,
    solve: f64,
    total: f64,
    /// Fastest whole solve of the repeats (the median's companion on a loaded machine).
    min_total: f64,
    /// Mean CPU seconds per whole solve (all threads).
    cpu: f64,
    calls: CallTimes,
    iterations: usize,
    t_f: f64,
    n_vars: usize,
    nodes: usize,
}

fn run_once(grid: GridSpec, settings: &NlpSettings) -> Run {
    let nodes = grid.build().expect("grid").num_nodes();
    let label = format!("{grid:?}");
    let t0 = Instant::now();
    let mut oc = problem(grid, DerivMode::Auto).expect("problem");
    let setup = t0.elapsed().as_secs_f64();
    let coloring = oc.problem().coloring_time_s();
    let n_vars = oc.problem().nlp_size().expect("set up").0;
    let solver = default_solver();
    let t1 = Instant::now();
    let (sol, calls): (NlpSolution, CallTimes) = {
        let mut nlp = TimedNlp {
            inner: oc.problem_mut().nlp().expect("nlp"),
            t: CallTimes::default(),
        };
        let sol = solver.solve(&mut nlp, settings).expect("settings");
        // Leave the model at the solution, as `Problem::run_driver` does.
        nlp.inner.objective(&sol.x).expect("final point");
        (sol, nlp.t)
    };
    let solve = t1.elapsed().as_secs_f64();
    let total = t0.elapsed().as_secs_f64();
    assert!(sol.status.is_success(), "{label}: {}", sol.status);
    let t_f = oc.final_value("phase0", "time").expect("t_f");
    Run {
        setup,
        coloring,
        solve,
        total,
        min_total: total,
        cpu: f64::NAN,
        calls,
        iterations: sol.iterations,
        t_f,
        n_vars,
        nodes,
    }
}

/// CPU seconds of this process so far (user + system, all threads), from `/proc/self/stat`
/// (clock ticks, usually 10 ms: read it over many repeats); NaN where unavailable.
fn cpu_seconds() -> f64 {
    let Ok(stat) = std::fs::read_to_string("/proc/self/stat") else {
        return f64::NAN;
    };
    let Some((_, rest)) = stat.rsplit_once(')') else {
        return f64::NAN;
    };
    let f: Vec<&str> = rest.split_whitespace().collect();
    let tick = |k: usize| f.get(k).and_then(|v| v.parse::<f64>().ok());
    match (tick(11), tick(12)) {
        // utime and stime are fields 14 and 15 of the whole line.
        (Some(u), Some(s)) => (u + s) / 100.0,
        _ => f64::NAN,
    }
}

fn median_by(runs: &[Run], key: impl Fn(&Run) -> f64) -> f64 {
    let mut v: Vec<f64> = runs.iter().map(key).collect();
    v.sort_by(|a, b| a.partial_cmp(b).expect("finite"));
    v[v.len() / 2]
}

/// Median figures over `reps` whole solves (after one warm-up solve).
fn measure(grid: GridSpec, settings: &NlpSettings, reps: usize, warm: bool) -> Run {
    if warm {
        run_once(grid.clone(), settings);
    }
    let cpu0 = cpu_seconds();
    let runs: Vec<Run> = (0..reps)
        .map(|_| run_once(grid.clone(), settings))
        .collect();
    let cpu = (cpu_seconds() - cpu0) / reps as f64;
    let c = |f: fn(&CallTimes) -> f64| median_by(&runs, |r| f(&r.calls));
    Run {
        setup: median_by(&runs, |r| r.setup),
        coloring: median_by(&runs, |r| r.coloring),
        solve: median_by(&runs, |r| r.solve),
        total: median_by(&runs, |r| r.total),
        min_total: runs.iter().map(|r| r.total).fold(f64::INFINITY, f64::min),
        cpu,
        calls: CallTimes {
            f: c(|t| t.f),
            g: c(|t| t.g),
            grad: c(|t| t.grad),
            jac: c(|t| t.jac),
            hess: c(|t| t.hess),
            n_hess: runs[0].calls.n_hess,
        },
        iterations: runs[0].iterations,
        t_f: runs[0].t_f,
        n_vars: runs[0].n_vars,
        nodes: runs[0].nodes,
    }
}

/// Peer figures from known-answers.md (CasADi 3.8.2 + IPOPT exact Hessian; Dymos 1.15.1 +
/// IPOPT), whole solve, Radau only.
fn peers(t: Transcription, segments: usize) -> Option<(f64, f64)> {
    match (t, segments) {
        (Transcription::Radau, 10) => Some((0.022, 0.74)),
        (Transcription::Radau, 50) => Some((0.064, 1.3)),
        _ => None,
    }
}

fn adaptive(mut s: NlpSettings) -> NlpSettings {
    s.options
        .push(("mu_strategy".into(), OptionValue::Str("adaptive".into())));
    s
}

/// `settings` plus pounce options given as `name=value` pairs.
fn with_options(mut s: NlpSettings, opts: &[(&str, &str)]) -> NlpSettings {
    for &(k, v) in opts {
        s.options.push((k.into(), OptionValue::Str(v.into())));
    }
    s
}

/// Backend option sets on Radau 10x3 and 50x3: iterations, t_f and whole-solve time.
fn settings_table(base: &NlpSettings) {
    println!(
        "\nbackend options (pounce), Radau, whole solve (mean cpu s per solve); ratio to the first row"
    );
    println!(
        "{:<60} {:>4} {:>9} {:>9} {:>7} {:>4} {:>9} {:>9} {:>7}",
        "options", "it", "t_f", "10x3 cpu", "ratio", "it", "t_f", "50x3 cpu", "ratio"
    );
    let sets: &[&[(&str, &str)]] = &[
        &[],
        &[("mu_strategy", "adaptive")],
        &[("feral_refine", "no")],
        &[("feral_scaling", "identity")],
        &[("feral_ordering", "amd")],
        &[("feral_ordering", "metis")],
        &[("mu_strategy", "adaptive"), ("feral_refine", "no")],
        &[
            ("mu_strategy", "adaptive"),
            ("feral_refine", "no"),
            ("feral_scaling", "identity"),
        ],
    ];
    let mut base_t: Option<(f64, f64)> = None;
    for opts in sets {
        let s = with_options(base.clone(), opts);
        let a = measure(GridSpec::new(Transcription::Radau, 10, 3), &s, 31, true);
        let b = measure(GridSpec::new(Transcription::Radau, 50, 3), &s, 11, true);
        let (ba, bb) = *base_t.get_or_insert((a.cpu, b.cpu));
        let label = if opts.is_empty() {
            "(defaults)".to_string()
        } else {
            opts.iter()
                .map(|(k, v)| format!("{k}={v}"))
                .collect::<Vec<_>>()
                .join(" ")
        };
        println!(
            "{:<60} {:>4} {:>9.6} {:>9.4} {:>7.2} {:>4} {:>9.6} {:>9.4} {:>7.2}",
            label,
            a.iterations,
            a.t_f,
            a.cpu,
            a.cpu / ba,
            b.iterations,
            b.t_f,
            b.cpu,
            b.cpu / bb
        );
    }
}

fn grid_table(label: &str, settings: &NlpSettings) {
    println!("\n{label}");
    println!(
        "{:<18} {:>4} {:>3} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>8} {:>7} {:>8} {:>13} {:>11}",
        "grid",
        "n",
        "it",
        "total s",
        "min s",
        "cpu s",
        "setup s",
        "color s",
        "solve s",
        "ours s",
        "backend",
        "ms/it",
        "t_f",
        "CasADi/us",
        "Dymos/us"
    );
    for (t, name) in [
        (Transcription::Radau, "Radau"),
        (Transcription::GaussLobatto, "Gauss-Lobatto"),
    ] {
        for segments in [10, 50] {
            let reps = if segments == 10 { 21 } else { 9 };
            let r = measure(GridSpec::new(t, segments, 3), settings, reps, true);
            let ours = r.calls.total();
            let (vs_c, vs_d) = match peers(t, segments) {
                Some((c, d)) => (
                    format!("{:.2}x/{:.2}x", c / r.total, c / r.cpu),
                    format!("{:.0}x/{:.0}x", d / r.total, d / r.cpu),
                ),
                None => ("-".into(), "-".into()),
            };
            println!(
                "{:<18} {:>4} {:>3} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>8.4} {:>7.3} {:>8.5} {:>13} {:>11}",
                format!("{name} {segments}x3"),
                r.n_vars,
                r.iterations,
                r.total,
                r.min_total,
                r.cpu,
                r.setup,
                r.coloring,
                r.solve,
                ours,
                r.solve - ours,
                r.solve / r.iterations.max(1) as f64 * 1e3,
                r.t_f,
                vs_c,
                vs_d
            );
            println!(
                "{:<18} ours: f {:.4}  g {:.4}  grad {:.4}  jac {:.4}  hess {:.4} ({} calls)",
                "", r.calls.f, r.calls.g, r.calls.grad, r.calls.jac, r.calls.hess, r.calls.n_hess
            );
        }
    }
}

fn growth_table(settings: &NlpSettings, quick: bool) {
    println!("\ngrowth, Radau order 3 (ratios to the 10-segment row)");
    println!(
        "{:>9} {:>7} {:>7} {:>9} {:>4} {:>10} {:>10} {:>10} {:>13} {:>8}",
        "segments",
        "nodes",
        "n",
        "setup s",
        "it",
        "solve s",
        "s/iter",
        "ours/iter",
        "us/node/iter",
        "ratio"
    );
    println!(
        "(s/iter and us/node/iter: wall time of the solve without setup, divided by iterations)"
    );
    let sizes: &[usize] = if quick {
        &[10, 100, 1000]
    } else {
        &[10, 100, 1000, 10_000]
    };
    let mut base = None;
    for &segments in sizes {
        let reps = match segments {
            s if s <= 100 => 7,
            1000 => 3,
            _ => 1,
        };
        let r = measure(
            GridSpec::new(Transcription::Radau, segments, 3),
            settings,
            reps,
            segments <= 100,
        );
        let it = r.iterations.max(1) as f64;
        let per_node = r.solve / it / r.nodes as f64 * 1e6;
        let b = *base.get_or_insert(per_node);
        println!(
            "{:>9} {:>7} {:>7} {:>9.4} {:>4} {:>10.4} {:>10.6} {:>10.6} {:>13.3} {:>7.2}x",
            segments,
            r.nodes,
            r.n_vars,
            r.setup,
            r.iterations,
            r.solve,
            r.solve / it,
            r.calls.total() / it,
            per_node,
            per_node / b
        );
    }
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    println!(
        "brachistochrone, whole solve incl. setup, backend {}, exact Hessian, tol 1e-8, auto derivatives",
        default_solver().name()
    );
    println!(
        "peers (known-answers.md, whole solve): CasADi + IPOPT exact 0.022 s (10x3) / 0.064 s (50x3); Dymos + IPOPT 0.74 s / 1.3 s"
    );
    println!(
        "total: median wall of a whole solve; min: fastest repeat; cpu: mean CPU time per solve (all threads; the load-independent figure); ratios peer/us by wall and by cpu"
    );
    let default = NlpSettings::default();
    let args: Vec<String> = std::env::args().collect();
    if let Some(k) = args.iter().position(|a| a == "--profile") {
        // One solve for a profiler: `--profile radau|gl SEGMENTS [option=value ...]`.
        let t = match args.get(k + 1).map(String::as_str) {
            Some("gl") => Transcription::GaussLobatto,
            _ => Transcription::Radau,
        };
        let segments = args.get(k + 2).and_then(|s| s.parse().ok()).unwrap_or(10);
        let opts: Vec<(&str, &str)> = args[(k + 3).min(args.len())..]
            .iter()
            .filter_map(|a| a.split_once('='))
            .collect();
        let r = run_once(GridSpec::new(t, segments, 3), &with_options(default, &opts));
        println!("{r:?}");
        return;
    }
    if args.iter().any(|a| a == "--options") {
        settings_table(&default);
        return;
    }
    grid_table("default settings (mu_strategy monotone)", &default);
    grid_table("mu_strategy = adaptive", &adaptive(default.clone()));
    growth_table(&adaptive(default), quick);
}
