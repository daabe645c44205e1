//! `dymos cases FILE`: what a recording holds, as tables (or JSON).

use crate::cli::CasesArgs;
use crate::run::Outcome;
use anyhow::{Result, bail};
use dymos_recorder::{
    AttemptRecord, CaseId, CaseReader, Column, FinalCase, IterationCase, RunInfo,
};
use serde_json::{Value, json};
use std::fmt::Write as _;
use std::io::Write;

/// `dymos cases`: the run, then the iterations (`--iterations`), one case in full
/// (`--case N|final`), or by default the number of iterations and the final case.
pub fn cases(args: CasesArgs) -> Result<Outcome> {
    let r = CaseReader::open(&args.file)?;
    let run = r.run_info()?;
    let mut text = String::new();
    let mut js = serde_json::Map::new();
    if let Some(run) = &run {
        text += &run_text(run);
        js.insert("run".into(), run_json(run));
    }
    let attempts = r.attempts()?;
    text += &attempts_text(&attempts);
    js.insert("attempts".into(), attempts_json(&attempts));
    let case: Option<CaseId> = args
        .case
        .as_deref()
        .map(str::parse)
        .transpose()
        .map_err(anyhow::Error::msg)?;
    match case {
        Some(CaseId::Iteration(n)) => {
            let Some(it) = r.iteration(n)? else {
                let count = r.iteration_count()?;
                if count == 0 {
                    bail!(
                        "{}: no iteration recorded: the run was killed before its first iteration (or is still setting up)",
                        args.file.display()
                    );
                }
                bail!(
                    "{}: no iteration {n} recorded ({count} iterations: 0..{}); see `dymos cases {} --iterations`",
                    args.file.display(),
                    count.saturating_sub(1),
                    args.file.display()
                );
            };
            text += &iteration_text(&it, n, run.as_ref());
            js.insert("iteration".into(), iteration_json(&it));
        }
        Some(CaseId::Final) => {
            let Some(f) = r.final_case()? else {
                bail!(
                    "{}: no final case (the run did not finish); its iterations: `dymos cases {} --iterations`",
                    args.file.display(),
                    args.file.display()
                );
            };
            text += &final_text(&f, true);
            js.insert("final".into(), final_json(&f));
        }
        None => {
            let its = r.iterations()?;
            let fin = r.final_case()?;
            if its.is_empty() && fin.is_none() {
                text += "iterations    none: the run was killed before its first iteration (or is still setting up)\n";
            } else if args.iterations {
                text += &iterations_table(&its, 0);
            } else {
                let _ = writeln!(
                    text,
                    "iterations    {} recorded{}",
                    its.len(),
                    its.len()
                        .checked_sub(1)
                        .map(|l| format!(" (cases 0..{l}; list them with --iterations)"))
                        .unwrap_or_default()
                );
            }
            js.insert(
                "iterations".into(),
                Value::Array(its.iter().map(iteration_json).collect()),
            );
            match fin {
                Some(f) => {
                    text += &final_text(&f, false);
                    js.insert("final".into(), final_json(&f));
                }
                None => text += "final case    none (the run did not finish)\n",
            }
            let sim = r.simulation()?;
            if !sim.is_empty() {
                let _ = writeln!(text, "simulation    {} columns", sim.len());
                js.insert("simulation".into(), columns_json(&sim));
            }
        }
    }
    let value = Value::Object(js);
    if args.json.as_deref().is_none_or(|p| p.as_os_str() != "-") {
        std::io::stdout().lock().write_all(text.as_bytes())?;
    }
    crate::output::write_json(args.json.as_deref(), &value)?;
    Ok(Outcome::Success)
}

fn run_text(run: &RunInfo) -> String {
    let opts: Vec<String> = run
        .options
        .iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
    format!(
        "problem       {}\nsolver        {}\nderivatives   {}\noptions       {}\nrecorded by   dymos-rs {} at unix time {:.0}\nsizes         {} variables, {} constraints\n",
        run.problem,
        run.solver,
        run.deriv_mode,
        opts.join(" "),
        run.dymos_version,
        run.started_unix_s,
        run.x_names.len(),
        run.g_names.len()
    )
}

fn run_json(run: &RunInfo) -> Value {
    json!({
        "problem": run.problem,
        "solver": run.solver,
        "derivatives": run.deriv_mode,
        "options": run.options.iter().map(|(k, v)| (k.clone(), Value::from(v.clone()))).collect::<serde_json::Map<_, _>>(),
        "dymos_version": run.dymos_version,
        "started_unix_s": run.started_unix_s,
        "x_names": run.x_names,
        "g_names": run.g_names,
    })
}

/// The solves of a run that retried (nothing for a run that solved once): which attempt
/// each is, so that the iterations' `attempt` column reads.
fn attempts_text(attempts: &[AttemptRecord]) -> String {
    if attempts.len() < 2 {
        return String::new();
    }
    let mut s = format!("attempts      {} solves\n", attempts.len());
    for a in attempts {
        let _ = writeln!(s, "  {:>3}  {} ({})", a.attempt, a.description, a.backend);
    }
    s
}

fn attempts_json(attempts: &[AttemptRecord]) -> Value {
    Value::Array(
        attempts
            .iter()
            .map(|a| json!({"attempt": a.attempt, "description": a.description, "backend": a.backend}))
            .collect(),
    )
}

/// The iterations as a table; with an `attempt` column (and the case number that
/// `--case` takes) when they come from more than one solve.
fn iterations_table(its: &[IterationCase], first_case: usize) -> String {
    let several = its.iter().any(|it| it.attempt > 0);
    let mut s = if several {
        format!("{:>5} {:>7} ", "case", "attempt")
    } else {
        String::new()
    };
    s += &format!(
        "{:>5} {:>16} {:>10} {:>10} {:>10} {:>9} {:>9}\n",
        "iter", "objective", "inf_pr", "inf_du", "mu", "alpha_pr", "time(s)"
    );
    for (k, it) in its.iter().enumerate() {
        if several {
            let _ = write!(s, "{:>5} {:>7} ", first_case + k, it.attempt);
        }
        let _ = writeln!(
            s,
            "{:>5} {:>16.9e} {:>10.3e} {:>10.3e} {:>10.3e} {:>9.2e} {:>9.3}",
            it.iter, it.objective, it.inf_pr, it.inf_du, it.mu, it.alpha_pr, it.elapsed_s
        );
    }
    s
}

fn iteration_text(it: &IterationCase, case: usize, run: Option<&RunInfo>) -> String {
    let mut s = iterations_table(std::slice::from_ref(it), case);
    let names = |k: usize, g: bool| {
        run.and_then(|r| {
            if g {
                r.g_names.get(k)
            } else {
                r.x_names.get(k)
            }
        })
        .cloned()
        .unwrap_or_else(|| format!("{}[{k}]", if g { "g" } else { "x" }))
    };
    for (label, v, g) in [
        ("design variables", &it.x, false),
        ("constraints", &it.g, true),
    ] {
        match v {
            None => {
                let _ = writeln!(s, "{label}: not recorded");
            }
            Some(v) => {
                let _ = writeln!(s, "{label} ({}):", v.len());
                for (k, x) in v.iter().enumerate() {
                    let _ = writeln!(s, "  {:<40} {x:.10e}", names(k, g));
                }
            }
        }
    }
    s
}

fn iteration_json(it: &IterationCase) -> Value {
    json!({
        "attempt": it.attempt, "iter": it.iter, "objective": num(it.objective), "inf_pr": num(it.inf_pr),
        "inf_du": num(it.inf_du), "mu": num(it.mu), "alpha_pr": num(it.alpha_pr),
        "elapsed_s": num(it.elapsed_s),
        "x": it.x.as_ref().map(|v| v.iter().map(|&a| num(a)).collect::<Vec<_>>()),
        "g": it.g.as_ref().map(|v| v.iter().map(|&a| num(a)).collect::<Vec<_>>()),
    })
}

/// A JSON number, or null for NaN and infinities (which JSON cannot hold).
fn num(x: f64) -> Value {
    serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number)
}

fn final_text(f: &FinalCase, full: bool) -> String {
    let mut s = format!(
        "final case    {} ({}), objective {:.10e}, {} iterations\n",
        f.status,
        if f.success {
            "converged"
        } else {
            "not converged"
        },
        f.objective,
        f.iterations
    );
    for (k, v) in &f.values {
        let _ = writeln!(s, "  {k:<12} {v:.10e}");
    }
    if f.timeseries.is_empty() {
        return s;
    }
    let n = f.timeseries[0].values.len();
    let _ = writeln!(s, "timeseries    {} columns, {n} nodes", f.timeseries.len());
    if !full {
        let _ = writeln!(
            s,
            "  {:<28} {:<10} {:>14} {:>14}",
            "column", "units", "first", "last"
        );
        for c in &f.timeseries {
            let _ = writeln!(
                s,
                "  {:<28} {:<10} {:>14.6e} {:>14.6e}",
                c.name,
                c.units.as_deref().unwrap_or("-"),
                c.values.first().copied().unwrap_or(f64::NAN),
                c.values.last().copied().unwrap_or(f64::NAN)
            );
        }
        return s;
    }
    let head: Vec<String> = f
        .timeseries
        .iter()
        .map(|c| match &c.units {
            Some(u) => format!("{:>16}", format!("{} ({u})", c.name)),
            None => format!("{:>16}", c.name),
        })
        .collect();
    let _ = writeln!(s, "{}", head.join(" "));
    for k in 0..n {
        let row: Vec<String> = f
            .timeseries
            .iter()
            .map(|c| format!("{:>16.8e}", c.values.get(k).copied().unwrap_or(f64::NAN)))
            .collect();
        let _ = writeln!(s, "{}", row.join(" "));
    }
    s
}

fn columns_json(cols: &[Column]) -> Value {
    Value::Array(
        cols.iter()
            .map(|c| {
                json!({
                    "name": c.name,
                    "units": c.units,
                    "values": c.values.iter().map(|&a| num(a)).collect::<Vec<_>>(),
                })
            })
            .collect(),
    )
}

fn final_json(f: &FinalCase) -> Value {
    json!({
        "status": f.status,
        "success": f.success,
        "objective": num(f.objective),
        "iterations": f.iterations,
        "values": f.values.iter().map(|(k, v)| (k.clone(), num(*v))).collect::<serde_json::Map<_, _>>(),
        "timeseries": columns_json(&f.timeseries),
    })
}
