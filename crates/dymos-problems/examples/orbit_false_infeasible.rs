//! The two-burn orbit raise's false infeasibility (issue 14, SOLVER_NOTES.md finding 10):
//! draw 6 of the convergence benchmark's `two-burn-orbit-raise` case (seed 14), solved
//! once (no recovery, no refinement after a refuted solve), on a grid and by a backend of
//! your choice.
//!
//! ```sh
//! cargo run --release -p dymos-problems --example orbit_false_infeasible -- \
//!     [--segments N] [--radau] [--backend pounce|ripopt|ipopt] [--hessian exact|lbfgs] \
//!     [--barrier monotone|adaptive] [--print-level L]
//! ```
//!
//! The guess is the benchmark's draw 6 (`cargo bench --workspace --bench convergence --
//! --only 6 --problem two-burn-orbit-raise`; the rule is in
//! benches/convergence/cases.rs), its values written out here so that the reproduction
//! does not depend on the benchmark: linear guesses between these ends, on any grid.

use dymos::prelude::*;
use dymos::run::Recovery;
use dymos_nlp::OptionValue;
use dymos_problems::two_burn_orbit_raise::{self, R_TARGET};

/// Draw 6's durations: burn1, coast, burn2.
const DURATIONS: [f64; 3] = [3.8724907784550515, 9.990008434178245, 3.872829539841002];

/// Draw 6's linear guesses (phase, variable, start, end), as cases.rs sets them.
fn lines() -> [(&'static str, &'static str, f64, f64); 15] {
    [
        ("burn1", "r", 1.0, 0.9657226926513018),
        ("burn1", "theta", 0.0, 0.9532772683478727),
        ("burn1", "vt", 1.0, 0.6027686998799116),
        ("burn1", "deltav", 0.0, 0.06806707034922553),
        ("burn1", "u1", -4.641008015421974, 7.389431664210704),
        ("coast", "r", 0.9318145467894404, 1.7994291504976418),
        ("coast", "theta", 3.49482919067291, 1.1678085761258297),
        ("coast", "vr", 0.17324331612488816, 0.0),
        ("coast", "vt", 0.8582753134573196, 1.437605598417872),
        ("burn2", "r", 1.6752553353497222, R_TARGET),
        ("burn2", "theta", 0.0, 3.560104427850444),
        ("burn2", "vt", 1.1495403009337, (1.0 / R_TARGET).sqrt()),
        ("burn2", "accel", 0.052010077761815335, 0.0),
        ("burn2", "u1", 40.79608784599273, -47.58752153610746),
        ("burn2", "deltav", 0.07255666052888318, 0.27486257184110147),
    ]
}

/// The value following `flag` on the command line.
fn arg(flag: &str) -> Option<String> {
    let args: Vec<String> = std::env::args().collect();
    args.iter()
        .position(|a| a == flag)
        .and_then(|k| args.get(k + 1).cloned())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let segments: usize = arg("--segments").map_or(Ok(5), |s| s.parse())?;
    let transcription = match std::env::args().any(|a| a == "--radau") {
        true => Transcription::Radau,
        false => Transcription::GaussLobatto,
    };
    let grid = GridSpec::new(transcription, segments, 3).with_compressed(false);
    let mut oc = two_burn_orbit_raise::problem(grid, DerivMode::Auto)?;
    let [d1, dc, d2] = DURATIONS;
    oc.set_time("burn1", 0.0, d1)?;
    oc.set_time("coast", d1, dc)?;
    oc.set_time("burn2", d1 + dc, d2)?;
    for (phase, name, a, b) in lines() {
        oc.set_linear_guess(phase, name, &[a], &[b])?;
    }
    let mut s = RunSettings::new()
        .solver(arg("--backend").as_deref().unwrap_or("pounce"))
        .recovery(Recovery::Off)
        .consistency_passes(0);
    s.nlp.hessian = match arg("--hessian").as_deref() {
        Some("lbfgs") => HessianMode::LimitedMemory,
        _ => HessianMode::Exact,
    };
    s.nlp.print_level = arg("--print-level").map_or(Ok(0), |s| s.parse())?;
    if let Some(b) = arg("--barrier") {
        s.nlp
            .options
            .push(("mu_strategy".into(), OptionValue::Str(b)));
    }
    let r = dymos::run_problem(&mut oc, &s)?;
    let (n, m) = (r.n_vars, r.n_cons);
    let first = r.attempts.first();
    println!(
        "{} segments: {n} variables, {m} constraints; {} after {} iterations, deltav {:.6}, infeasibility {:.3e} (first solve: {})",
        segments,
        r.status,
        r.iterations,
        oc.final_value("burn2", "deltav")?,
        first.map_or(f64::NAN, |a| a.infeasibility),
        first.map_or(String::new(), |a| a.status.to_string()),
    );
    Ok(())
}
