//! The consistency check's result (issue 14) as `dymos run` shows it: one line of the
//! summary table, a row of the report, and the `consistency` object of `--json`. The
//! verdicts are the library's ([`dymos::run::RunResult::consistency_by_phase`]).

use dymos::run::{PhaseConsistency, RunResult, Verdict};
use serde_json::{Value, json};

/// A number for JSON, `null` when absent or not finite.
fn num(v: Option<f64>) -> Value {
    match v {
        Some(x) if x.is_finite() => json!(x),
        _ => Value::Null,
    }
}

/// One phase for JSON.
fn phase_json(p: &PhaseConsistency) -> Value {
    json!({
        "phase": p.phase,
        "verdict": p.verdict.as_str(),
        "max_error": num(p.max_error),
        "state": p.state,
        "time": num(p.time),
        "tolerance": num(p.tol),
        "reason": p.reason,
    })
}

/// The `consistency` object of `--json`: the run's `verdict` (`consistent`, `refuted`,
/// `not_checked`) and per phase its `verdict`, `max_error` (relative), `state`, `time`,
/// `tolerance` and `reason` (why not checked, or why the simulation stopped); `null` for
/// a plain NLP.
pub fn json(r: &RunResult) -> Value {
    let phases = r.consistency_by_phase();
    if phases.is_empty() {
        return Value::Null;
    }
    json!({
        "verdict": r.consistency_verdict().as_str(),
        "phases": phases.iter().map(phase_json).collect::<Vec<_>>(),
    })
}

/// The summary table's text (`None` for a plain NLP): the verdict with the largest error,
/// its phase and state and the tolerance, or why the check did not run.
pub fn line(r: &RunResult) -> Option<String> {
    let phases = r.consistency_by_phase();
    let verdict = r.consistency_verdict();
    let worst = phases
        .iter()
        .filter(|p| p.max_error.is_some())
        .max_by(|a, b| {
            a.max_error
                .unwrap_or(0.0)
                .total_cmp(&b.max_error.unwrap_or(0.0))
        });
    match (verdict, worst) {
        (_, None) => phases
            .first()
            .map(|p| format!("{verdict} ({})", p.reason.as_deref().unwrap_or("-"))),
        (_, Some(w)) => Some(format!(
            "{verdict} (largest simulation error {:.3e} on {}.{}, tolerance {:e}{})",
            w.max_error.unwrap_or(f64::NAN),
            w.phase,
            w.state.as_deref().unwrap_or("?"),
            w.tol.unwrap_or(f64::NAN),
            match verdict {
                Verdict::Refuted => "; see the warning",
                _ => "",
            }
        )),
    }
}
