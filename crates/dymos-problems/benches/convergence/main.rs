//! Convergence from random initial guesses (issue 14): how often a solve with the library's
//! default settings reaches the known answer from a guess a user might plausibly give.
//! Not a test: it measures whatever defaults [`dymos::run_problem`] has when it is run.
//!
//! Run with `cargo bench --workspace --bench convergence -- [--runs N] [--problem P]
//! [--backend B] [--hessian exact|lbfgs] [--barrier default|monotone|adaptive]
//! [--recovery off|default|LIST] [--multi-start K] [--seed S] [--only K] [--print-level L]
//! [--json FILE]`
//! (`--problem`, `--backend`, `--hessian` and `--barrier` take comma lists; the default is
//! every problem, every compiled backend, both Hessians, the library's own barrier update
//! (`default`), default recovery, N = 50, seed 14). `--barrier monotone|adaptive` sets the
//! backend option `mu_strategy` as a user would, which the collocation defaults then keep,
//! so the benchmark can compare the two barrier updates (and the retries' order follows:
//! the barrier retry flips whichever the first attempt used). System IPOPT is
//! compiled in with `--features dymos-problems/ipopt`. `--only K` solves draw K alone (with
//! `--print-level 5`, to watch a failure; `--diagnose` then prints the returned point's
//! simulation error per phase and state, the refinement's error estimate per segment and
//! every constraint or bound it violates); `--json FILE` writes every run, with its first
//! attempt (status, objective, iterations) and the number of attempts, so one run with
//! recovery also gives the figures without it. `--coarse K` solves each guess first on
//! K segments of the same order and then the case's grid restarted from that solution
//! (`RunSettings::restart`, the timeseries interpolated onto the fine grid with the
//! warm-start options, as `dymos run --restart` does): the coarse-grid-first strategy of
//! Dymos users, for single-phase cases. `--multi-start K` solves every run with K extra
//! starts (`RunSettings::multi_start`, the library's own draw around the run's guess, the
//! best verified success kept; default 0); its verdict is that of the kept start.
//!
//! **Problems**, each posed with the public API exactly as its built-in poses it (the
//! dymos-problems constructors, grids and options): the brachistochrone (Radau 10x3) with
//! the lower bound `v >= 0` on the speed (the set-up; Dymos' own example has no
//! bound on v, so the benchmark runs it without the bound too), the minimum-time climb (GL
//! 15x3), the energy-state climb (Radau 50x3; `energy-climb-consistent` is the same problem
//! with the guesses a user derives from its final conditions, see `cases.rs`), the
//! two-phase cannonball (Radau 5x3 + GL 5x3) and a field problem that is not a built-in,
//! the Betts shuttle reentry (`shuttle-reentry`, Radau 50x3, the reference being its own
//! guess solved with the defaults, checked against Betts' theta_f) and Dymos' two-burn
//! orbit raise (`two-burn-orbit-raise`, GL 5x3 per phase, checked against Dymos'
//! deltav = 0.3995); the field problems are not in the default set of problems: name them
//! with `--problem`.
//!
//! **Random guesses** (per problem, draw k has its own seeded splitmix64 stream, the same
//! for every backend and Hessian): what the built-in's guess fixes stays (fixed initial
//! and final values, fixed initial times); every free piece of the guess is drawn:
//! - durations log-uniform within the duration bounds (they span a decade or more, so a
//!   uniform draw would seldom give the short ones); a linked phase starts where the
//!   guess of the phase before it ends;
//! - free state end values: the built-in's guess times a log-uniform factor in [0.5, 2],
//!   clipped into the state's bounds; an end whose guess is 0 (the climb's final flight
//!   path angle) uniform within the state's bounds;
//! - controls (both ends of a linear guess) and design variables uniform within their
//!   bounds;
//! - the guess between the ends is the straight line, as `set_linear_guess` gives it.
//!
//! The exact rule, variable by variable, is in the doc comment of each problem in
//! `cases.rs`, and every run's guess is printed for the failures.
//!
//! **Verdict**: a run *reaches the known answer* when its status is a success (optimal or
//! acceptable) and its objective is within a relative 1e-3 of the reference: the objective
//! of the built-in's default run (its own guess, default settings) on the same grid, which
//! must itself lie in the known answer's window of known-answers.md (else the benchmark
//! stops), and the run's consistency check passes (an explicit simulation of the solution
//! follows the collocated states, [`dymos::run::OdeConsistency`]; a success it refutes is
//! counted apart, as a *success the ODE refutes*). 1e-3 is the tolerance of the known answers on these grids; distinct local optima
//! of these problems differ by more. A success at another objective is a *false optimum*;
//! everything else *failed*, counted by status (`error` when `run_problem` returned an
//! error, `panic` when it panicked). The table also counts the false optima that lie inside
//! the known answer's window (a nearby local optimum, such as the energy climb's 281.46 s
//! beside 281.10 s) and the failures that stopped at the reference objective all the same
//! (a right point with a failing status).

mod cases;
mod diagnose;
mod json;

use cases::{Case, Rng};
use dymos::run::{MultiStart, Recovery, RestartGuess, RunSettings};
use dymos_nlp::{HessianMode, OptionValue};
use dymos_problems::{RunOptions, by_name};
use json::{json_num, json_str, write_json};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::time::Instant;

/// Relative tolerance on the objective against the reference.
const TOL: f64 = 1e-3;

/// The command line.
pub struct Args {
    runs: usize,
    /// Extra starts of every solve (`--multi-start K`, [`dymos::run::MultiStart`]).
    multi_start: usize,
    problems: Option<Vec<String>>,
    backends: Vec<String>,
    hessians: Vec<&'static str>,
    barriers: Vec<&'static str>,
    recovery: Recovery,
    coarse: Option<usize>,
    seed: u64,
    only: Option<usize>,
    print_level: i32,
    /// `--json FILE`: where every run is written.
    pub json: Option<String>,
    diagnose: bool,
}

fn parse_args() -> Result<Args, String> {
    let argv: Vec<String> = std::env::args().skip(1).collect();
    let mut a = Args {
        runs: 50,
        multi_start: 0,
        problems: None,
        backends: dymos_nlp::available_solvers()
            .iter()
            .map(|s| s.to_string())
            .collect(),
        hessians: vec!["exact", "lbfgs"],
        barriers: vec!["default"],
        recovery: Recovery::Default,
        coarse: None,
        seed: 14,
        only: None,
        print_level: 0,
        json: None,
        diagnose: false,
    };
    let list = |v: &str| v.split(',').map(|s| s.trim().to_string()).collect();
    let mut it = argv.iter();
    while let Some(flag) = it.next() {
        // `cargo bench` passes `--bench` to every harness-less bench.
        if flag == "--bench" {
            continue;
        }
        if flag == "--diagnose" {
            a.diagnose = true;
            continue;
        }
        let val = it.next().ok_or_else(|| format!("{flag}: needs a value"))?;
        let num = |what: &str| format!("{flag} {val}: {what}");
        match flag.as_str() {
            "--runs" => a.runs = val.parse().map_err(|_| num("not a count"))?,
            "--multi-start" => a.multi_start = val.parse().map_err(|_| num("not a count"))?,
            "--problem" => a.problems = Some(list(val)),
            "--backend" => a.backends = list(val),
            "--hessian" => {
                a.hessians = Vec::new();
                for h in val.split(',') {
                    a.hessians.push(match h.trim() {
                        "exact" => "exact",
                        "lbfgs" => "lbfgs",
                        other => return Err(format!("--hessian {other}: exact or lbfgs")),
                    });
                }
            }
            "--barrier" => {
                a.barriers = Vec::new();
                for b in val.split(',') {
                    a.barriers.push(match b.trim() {
                        "default" => "default",
                        "monotone" => "monotone",
                        "adaptive" => "adaptive",
                        other => {
                            return Err(format!(
                                "--barrier {other}: default, monotone or adaptive"
                            ));
                        }
                    });
                }
            }
            "--recovery" => a.recovery = val.parse().map_err(|e: String| num(&e))?,
            "--coarse" => a.coarse = Some(val.parse().map_err(|_| num("not a count"))?),
            "--seed" => a.seed = val.parse().map_err(|_| num("not an integer"))?,
            "--only" => a.only = Some(val.parse().map_err(|_| num("not an index"))?),
            "--print-level" => a.print_level = val.parse().map_err(|_| num("not a level"))?,
            "--json" => a.json = Some(val.clone()),
            other => return Err(format!("unknown option {other}")),
        }
    }
    Ok(a)
}

/// One solve.
struct Run {
    k: Option<usize>,
    guess: String,
    status: String,
    objective: f64,
    iterations: usize,
    seconds: f64,
    verdict: Verdict,
    /// The first attempt's status, objective and iterations (the run without recovery).
    first: (String, f64, usize),
    /// How many attempts the run made, and their iterations in all.
    attempts: usize,
    total_iterations: usize,
}

#[derive(Clone, Copy, PartialEq)]
enum Verdict {
    Reached,
    FalseOptimum,
    /// A success whose explicit simulation misses the collocated states
    /// ([`dymos::run::OdeConsistency`]): not the ODE's solution, whatever its objective.
    Inconsistent,
    Failed,
}

/// One configuration of the table: backend, Hessian and barrier update.
struct Config<'a> {
    backend: &'a str,
    hessian: &'a str,
    barrier: &'a str,
}

/// Solve `case` from the default guess (`rng` `None`) or a random one with the default
/// settings but the configuration's backend, Hessian and barrier update.
fn solve(case: &Case, rng: Option<Rng>, c: &Config, a: &Args, re: f64) -> Run {
    let t0 = Instant::now();
    let mut settings = RunSettings::new()
        .solver(c.backend)
        .recovery(a.recovery.clone())
        .multi_start(MultiStart::new(a.multi_start));
    settings.nlp.hessian = match c.hessian {
        "lbfgs" => HessianMode::LimitedMemory,
        _ => HessianMode::Exact,
    };
    if c.barrier != "default" {
        settings
            .nlp
            .options
            .push(("mu_strategy".into(), OptionValue::Str(c.barrier.into())));
    }
    settings.nlp.print_level = a.print_level;
    let mut rng = rng;
    let mut coarse_iterations = 0;
    let out = catch_unwind(AssertUnwindSafe(|| {
        let Some(k) = a.coarse else {
            let (mut p, guess) = (case.build)(rng.as_mut(), None)?;
            let r = dymos::run_problem(&mut p, &settings).map_err(|e| e.to_string())?;
            if a.diagnose && rng.is_some() {
                diagnose::diagnose(&mut p, &r);
            }
            return Ok::<_, String>((guess, r));
        };
        // The guess on the coarse grid, solved, then the case's grid from its solution.
        let (mut c, guess) = (case.build)(rng.as_mut(), Some(k))?;
        let rc = dymos::run_problem(&mut c, &settings).map_err(|e| e.to_string())?;
        coarse_iterations = rc.attempts.iter().map(|a| a.iterations).sum::<usize>();
        let columns = c.timeseries_table().map_err(|e| e.to_string())?;
        let (mut p, _) = (case.build)(None, None)?;
        let mut fine = settings.clone();
        fine.restart = Some(RestartGuess { columns });
        let r = dymos::run_problem(&mut p, &fine).map_err(|e| e.to_string())?;
        let guess = format!(
            "{guess}; coarse {k} segments: {} {:.4}",
            rc.status, rc.objective
        );
        Ok((guess, r))
    }));
    let seconds = t0.elapsed().as_secs_f64();
    let mut first = (String::new(), f64::NAN, 0);
    let (mut attempts, mut total_iterations) = (1, 0);
    let mut consistent = true;
    let (guess, status, objective, iterations, success) = match out {
        Ok(Ok((g, r))) => {
            first = match r.attempts.first() {
                Some(f) => (f.status.to_string(), f.objective, f.iterations),
                None => (r.status.to_string(), r.objective, r.iterations),
            };
            attempts = r.attempts.len().max(1);
            consistent = r.is_verified_success() || !r.is_success();
            total_iterations = coarse_iterations
                + match r.attempts.is_empty() {
                    true => r.iterations,
                    false => r.attempts.iter().map(|a| a.iterations).sum(),
                };
            (
                g,
                r.status.to_string(),
                r.objective,
                r.iterations,
                r.status.is_success(),
            )
        }
        Ok(Err(e)) => (e, "error".into(), f64::NAN, 0, false),
        Err(_) => (String::new(), "panic".into(), f64::NAN, 0, false),
    };
    if first.0.is_empty() {
        first = (status.clone(), objective, iterations);
    }
    let verdict = match success {
        true if !consistent => Verdict::Inconsistent,
        true if at_reference(objective, re) => Verdict::Reached,
        true => Verdict::FalseOptimum,
        false => Verdict::Failed,
    };
    Run {
        k: None,
        guess,
        status,
        objective,
        iterations,
        seconds,
        verdict,
        first,
        attempts,
        total_iterations,
    }
}

/// Whether `objective` is the reference's to the tolerance.
fn at_reference(objective: f64, reference: f64) -> bool {
    (objective - reference).abs() <= TOL * reference.abs()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    match v.len() {
        0 => f64::NAN,
        n if n % 2 == 1 => v[n / 2],
        n => 0.5 * (v[n / 2 - 1] + v[n / 2]),
    }
}

fn load() -> String {
    std::fs::read_to_string("/proc/loadavg")
        .map(|s| s.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|_| "?".into())
}

fn main() {
    let a = match parse_args() {
        Ok(a) => a,
        Err(e) => {
            eprintln!("convergence: {e}");
            std::process::exit(2);
        }
    };
    let cases: Vec<Case> = cases::all()
        .into_iter()
        // Without --problem: the cases of the issue (those with a built-in reference).
        .filter(|c| match &a.problems {
            Some(p) => p.iter().any(|n| n == c.name),
            None => c.builtin.is_some(),
        })
        .collect();
    if cases.is_empty() {
        let names: Vec<_> = cases::all().iter().map(|c| c.name).collect();
        eprintln!(
            "convergence: no such problem; available: {}",
            names.join(", ")
        );
        std::process::exit(2);
    }
    let draws: Vec<usize> = match a.only {
        Some(k) => vec![k],
        None => (0..a.runs).collect(),
    };
    let start = Instant::now();
    println!(
        "convergence from random guesses: {} draws per configuration, seed {}, {} extra starts per solve, tolerance {TOL:e} relative; load average at start {}",
        draws.len(),
        a.seed,
        a.multi_start,
        load()
    );
    let mut table = String::new();
    table.push_str("| problem | grid | backend | Hessian | barrier | reference | default guess | runs | reached | first attempt reached | false optimum (in the known window) | success the ODE refutes | failed (by status) | median iterations | median time, s |\n");
    table.push_str("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
    let mut notes = String::new();
    let mut json = Vec::new();
    for case in &cases {
        // The reference: the built-in's default run, or (a case with no built-in) the
        // case's own guess solved with the default settings.
        let reference = match case.builtin {
            Some(name) => {
                let builtin = by_name(name).expect("a registered built-in");
                match builtin.run(&RunOptions::default()) {
                    Ok(s) if s.status.is_success() => s.objective,
                    Ok(s) => {
                        eprintln!("convergence: the built-in {name} ends {}", s.status);
                        std::process::exit(1);
                    }
                    Err(e) => {
                        eprintln!("convergence: the built-in {name} fails: {e}");
                        std::process::exit(1);
                    }
                }
            }
            None => {
                let d = Config {
                    backend: "pounce",
                    hessian: "exact",
                    barrier: "default",
                };
                let r = solve(case, None, &d, &a, f64::NAN);
                if !matches!(r.status.as_str(), "optimal" | "acceptable") {
                    eprintln!(
                        "convergence: {} from its guess ends {}",
                        case.name, r.status
                    );
                    std::process::exit(1);
                }
                r.objective
            }
        };
        if reference < case.known.0 || reference > case.known.1 {
            eprintln!(
                "convergence: the reference of {} is {reference}, outside the known answer's window {:?}",
                case.name, case.known
            );
            std::process::exit(1);
        }
        let mut configs = Vec::new();
        for b in &a.backends {
            for &h in &a.hessians {
                for &m in &a.barriers {
                    configs.push(Config {
                        backend: b,
                        hessian: h,
                        barrier: m,
                    });
                }
            }
        }
        for c in configs {
            {
                let (backend, hessian, barrier) = (c.backend, c.hessian, c.barrier);
                let t = Instant::now();
                let d = solve(case, None, &c, &a, reference);
                let default = match d.verdict {
                    Verdict::Reached => format!("reached ({} it.)", d.iterations),
                    Verdict::FalseOptimum => format!("false optimum {:.4}", d.objective),
                    Verdict::Inconsistent => format!("ODE-inconsistent {:.4}", d.objective),
                    Verdict::Failed => d.status.clone(),
                };
                let runs: Vec<Run> = draws
                    .iter()
                    .map(|&k| {
                        let rng = Rng::for_draw(a.seed, case.name, k);
                        let mut r = solve(case, Some(rng), &c, &a, reference);
                        r.k = Some(k);
                        r
                    })
                    .collect();
                let count = |v: Verdict| runs.iter().filter(|r| r.verdict == v).count();
                // Per status: how many, and how many of those stopped at the reference
                // objective all the same (a right point with a failing status).
                let mut failed: BTreeMap<&str, (usize, usize)> = BTreeMap::new();
                for r in runs.iter().filter(|r| r.verdict == Verdict::Failed) {
                    let e = failed.entry(r.status.as_str()).or_default();
                    e.0 += 1;
                    e.1 += usize::from(at_reference(r.objective, reference));
                }
                let n_failed = count(Verdict::Failed);
                let by_status = if n_failed == 0 {
                    "0".to_string()
                } else {
                    let parts: Vec<String> = failed
                        .iter()
                        .map(|(s, &(n, at))| match at {
                            0 => format!("{s} {n}"),
                            _ => format!("{s} {n}, {at} of them at the answer"),
                        })
                        .collect();
                    format!("{n_failed} ({})", parts.join("; "))
                };
                let reached = count(Verdict::Reached);
                // The first attempt alone: a success at the reference objective.
                let first_reached = runs
                    .iter()
                    .filter(|r| {
                        matches!(r.first.0.as_str(), "optimal" | "acceptable")
                            && at_reference(r.first.1, reference)
                            && !(r.attempts == 1 && r.verdict == Verdict::Inconsistent)
                    })
                    .count();
                // False optima inside the known answer's window (a nearby local optimum)
                // against those outside it.
                let near = runs
                    .iter()
                    .filter(|r| r.verdict == Verdict::FalseOptimum)
                    .filter(|r| (case.known.0..=case.known.1).contains(&r.objective))
                    .count();
                let row = format!(
                    "| {} | {} | {backend} | {hessian} | {barrier} | {reference:.4} | {default} | {} | {reached} ({:.0}%) | {first_reached} ({:.0}%) | {} ({near} in the window) | {} | {by_status} | {} | {:.3} |",
                    case.name,
                    case.grid,
                    runs.len(),
                    100.0 * reached as f64 / runs.len().max(1) as f64,
                    100.0 * first_reached as f64 / runs.len().max(1) as f64,
                    count(Verdict::FalseOptimum),
                    count(Verdict::Inconsistent),
                    median(runs.iter().map(|r| r.iterations as f64).collect()),
                    median(runs.iter().map(|r| r.seconds).collect()),
                );
                // Each row as soon as it is known, so a long run that is stopped keeps them.
                println!("{row}");
                let _ = writeln!(table, "{row}");
                for r in runs.iter().filter(|r| r.verdict != Verdict::Reached) {
                    let what = match r.verdict {
                        Verdict::FalseOptimum => format!("false optimum {:.4}", r.objective),
                        Verdict::Inconsistent => format!(
                            "{} at {:.4} that the ODE's simulation refutes",
                            r.status, r.objective
                        ),
                        _ if at_reference(r.objective, reference) => {
                            format!("{} at the answer's objective {:.4}", r.status, r.objective)
                        }
                        _ => format!("{}, objective {:.4}", r.status, r.objective),
                    };
                    let _ = writeln!(
                        notes,
                        "- {} {backend} {hessian} {barrier} draw {}: {what}, {} iterations, {:.2} s; guess {}",
                        case.name,
                        r.k.unwrap_or(0),
                        r.iterations,
                        r.seconds,
                        r.guess
                    );
                }
                for r in std::iter::once(&d).chain(&runs) {
                    json.push(format!(
                        "{{\"problem\": {}, \"backend\": {}, \"hessian\": {}, \"barrier\": {}, \"draw\": {}, \"guess\": {}, \"status\": {}, \"objective\": {}, \"reference\": {}, \"verdict\": {}, \"iterations\": {}, \"seconds\": {}, \"first_status\": {}, \"first_objective\": {}, \"first_iterations\": {}, \"attempts\": {}, \"total_iterations\": {}, \"multi_start\": {}}}",
                        json_str(case.name),
                        json_str(backend),
                        json_str(hessian),
                        json_str(barrier),
                        r.k.map_or("null".into(), |k| k.to_string()),
                        json_str(&r.guess),
                        json_str(&r.status),
                        json_num(r.objective),
                        json_num(reference),
                        json_str(match r.verdict {
                            Verdict::Reached => "reached",
                            Verdict::FalseOptimum => "false_optimum",
                            Verdict::Inconsistent => "ode_inconsistent",
                            Verdict::Failed => "failed",
                        }),
                        r.iterations,
                        json_num(r.seconds),
                        json_str(&r.first.0),
                        json_num(r.first.1),
                        r.first.2,
                        r.attempts,
                        r.total_iterations,
                        a.multi_start
                    ));
                }
                write_json(&a, &json);
                eprintln!(
                    "{} {backend} {hessian} {barrier}: {reached}/{} reached in {:.1} s",
                    case.name,
                    runs.len(),
                    t.elapsed().as_secs_f64()
                );
            }
        }
    }
    println!();
    print!("{table}");
    println!();
    if notes.is_empty() {
        println!("Every run reached the known answer.");
    } else {
        println!("Runs that did not reach the known answer:");
        print!("{notes}");
    }
    println!(
        "\ndone in {:.1} s; load average at the end {}",
        start.elapsed().as_secs_f64(),
        load()
    );
    write_json(&a, &json);
}
