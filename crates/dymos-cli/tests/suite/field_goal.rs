//! Issue 14's field goal as a measured figure: of the problems from the field (not among
//! the built-in reference problems), how many converge to their known answers with the
//! default settings. Goal: at least 90%.
//!
//! The field problems are the problem files of `examples/problems/field/` (written by a
//! new user from the documentation alone, each solved with its own file settings, which
//! are the defaults unless the file says otherwise), and the field problems ported from
//! Dymos' examples through the library API in `dymos-problems`: the Betts shuttle reentry
//! (with and without the heating limit), the finite-burn two-burn orbit raise and the
//! race car, each on the grid of Dymos' own test. The known answers and their sources:
//! the files' `.md` (closed forms, the literature, scipy scripts beside the files), and
//! the Dymos tests' asserted values for the ports (with the Dymos tests' tolerances).
//! A problem counts when its solve ends in a success (optimal or acceptable) and the
//! answer is within the tolerance; a stall, an iteration limit or a wrong optimum does
//! not.
//!
//! The command (minutes: the race car's recovery retries all stall):
//!
//! ```sh
//! cargo test --release --workspace --test dymos_cli_suite field_goal:: -- --ignored --nocapture
//! ```
//!
//! `FIELD_ONLY=<substring>` solves only the problems whose name contains it.

use dymos::OptimalControlProblem;
use dymos::grid::{GridSpec, Transcription};
use dymos::run::RunSettings;
use dymos_file::ProblemFile;
use dymos_model::DerivMode;
use dymos_problems::{racecar, shuttle_reentry, two_burn_orbit_raise};
use std::path::Path;

/// One field problem: how to pose it, where its answer is read, and the known answer.
struct Field {
    name: &'static str,
    /// The posed problem and the settings it is solved with.
    pose: fn() -> Result<(OptimalControlProblem, RunSettings), String>,
    phase: &'static str,
    variable: &'static str,
    /// The known answer (final value of `phase.variable`).
    known: f64,
    /// Relative tolerance: what the problem's grid allows, or the Dymos test's.
    rel_tol: f64,
    /// Where the known answer comes from.
    source: &'static str,
}

/// Pose `examples/problems/field/<name>` with the file's own settings.
fn file(name: &str) -> Result<(OptimalControlProblem, RunSettings), String> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/problems/field")
        .join(name);
    let f = ProblemFile::load(&path, &[]).map_err(|e| e.to_string())?;
    let oc = f.pose(DerivMode::Auto).map_err(|e| e.to_string())?;
    let settings = f.run_settings().map_err(|e| e.to_string())?;
    Ok((oc, settings))
}

/// A library problem with the default settings.
fn library(
    oc: Result<OptimalControlProblem, dymos::DymosError>,
) -> Result<(OptimalControlProblem, RunSettings), String> {
    Ok((oc.map_err(|e| e.to_string())?, RunSettings::new()))
}

macro_rules! field_file {
    ($name:literal, $phase:literal, $var:literal, $known:expr, $tol:expr, $src:literal) => {
        Field {
            name: $name,
            pose: || file($name),
            phase: $phase,
            variable: $var,
            known: $known,
            rel_tol: $tol,
            source: $src,
        }
    };
}

/// Every field problem with its known answer (the tolerances of the field tests,
/// crates/dymos-file/tests/suite/field_problems.rs, and of Dymos' tests).
fn fields() -> Vec<Field> {
    let r17 = 17f64.sqrt();
    vec![
        field_file!(
            "bryson_denham.toml",
            "phase0",
            "J",
            4.0,
            1e-4,
            "closed form 4/(9l)"
        ),
        field_file!(
            "moon_lander.toml",
            "descent",
            "fuel",
            2.0 * r17,
            2e-4,
            "closed form"
        ),
        field_file!(
            "moon_lander_two_phase.toml",
            "burn",
            "fuel",
            2.0 * r17,
            1e-8,
            "closed form"
        ),
        field_file!(
            "orbit_raising.toml",
            "transfer",
            "r",
            1.5252777,
            1e-4,
            "scipy solve_bvp"
        ),
        field_file!("goddard.toml", "ascent", "h", 1.01283, 1e-5, "COPS 3.0"),
        field_file!(
            "free_flying_robot.toml",
            "phase0",
            "J",
            7.910154,
            5e-4,
            "Betts"
        ),
        field_file!(
            "zermelo.toml",
            "crossing",
            "time",
            1.0327479,
            1e-6,
            "scipy shooting"
        ),
        field_file!(
            "zermelo_table.toml",
            "crossing",
            "time",
            1.0327479,
            1e-6,
            "scipy shooting"
        ),
        field_file!(
            "lq_riccati.toml",
            "phase0",
            "J",
            0.8654253,
            5e-5,
            "scipy Riccati"
        ),
        field_file!(
            "rayleigh.toml",
            "phase0",
            "J",
            44.617879,
            2e-4,
            "scipy indirect"
        ),
        field_file!(
            "van_der_pol.toml",
            "phase0",
            "J",
            5.2780544,
            1e-5,
            "scipy indirect"
        ),
        field_file!(
            "planar_min_energy.toml",
            "move",
            "J",
            18.75,
            1e-8,
            "closed form 6d^2/T^3"
        ),
        field_file!(
            "linear_tangent.toml",
            "ascent",
            "time",
            1.6331379,
            1e-6,
            "scipy shooting"
        ),
        field_file!(
            "linear_tangent_polynomial.toml",
            "ascent",
            "time",
            1.6331379,
            1e-6,
            "scipy shooting"
        ),
        Field {
            name: "shuttle reentry (Radau 50x3)",
            pose: || {
                library(shuttle_reentry::problem(
                    GridSpec::new(Transcription::Radau, 50, 3),
                    false,
                    DerivMode::Auto,
                ))
            },
            phase: "phase0",
            variable: "theta",
            known: 34.1412f64.to_radians(),
            rel_tol: 1e-2,
            source: "Betts; Dymos' test",
        },
        Field {
            name: "shuttle reentry, q <= 70 (Radau 50x3)",
            pose: || {
                library(shuttle_reentry::problem(
                    GridSpec::new(Transcription::Radau, 50, 3),
                    true,
                    DerivMode::Auto,
                ))
            },
            phase: "phase0",
            variable: "theta",
            known: 30.6255f64.to_radians(),
            rel_tol: 1e-2,
            source: "Betts; Dymos' test",
        },
        Field {
            name: "two-burn orbit raise (GL 5x3)",
            pose: || {
                library(two_burn_orbit_raise::problem(
                    two_burn_orbit_raise::dymos_grid(),
                    DerivMode::Auto,
                ))
            },
            phase: "burn2",
            variable: "deltav",
            known: 0.3995,
            rel_tol: 2e-3,
            source: "Dymos' test",
        },
        Field {
            name: "race car (Radau 50x3)",
            pose: || {
                library(racecar::problem(
                    racecar::Track::oval(),
                    GridSpec::new(Transcription::Radau, 50, 3),
                    DerivMode::Auto,
                ))
            },
            phase: racecar::PHASE,
            variable: "t",
            known: racecar::DYMOS_LAP_TIME,
            rel_tol: racecar::DYMOS_TOLERANCE,
            source: "Dymos' test",
        },
    ]
}

/// Solve one field problem: (status, iterations, attempts, answer), or why it could not run.
fn solve(f: &Field) -> Result<(dymos_nlp::Status, usize, usize, f64), String> {
    let (mut oc, settings) = (f.pose)()?;
    let r = dymos::run_problem(&mut oc, &settings).map_err(|e| e.to_string())?;
    let v = oc
        .final_value(f.phase, f.variable)
        .map_err(|e| e.to_string())?;
    Ok((r.status, r.iterations, r.attempts.len(), v))
}

#[test]
#[ignore = "the field-goal figure, minutes (the race car's retries all stall): run by hand"]
fn field_problems_converge_to_their_known_answers_with_the_defaults() {
    let only = std::env::var("FIELD_ONLY").unwrap_or_default();
    let fields: Vec<Field> = fields()
        .into_iter()
        .filter(|f| f.name.contains(&only))
        .collect();
    println!(
        "| problem | status | it. | attempts | answer | known | rel. error | tol | counts | source |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    let mut reached = 0;
    for f in &fields {
        let t = std::time::Instant::now();
        match solve(f) {
            Ok((status, it, n, v)) => {
                let err = (v / f.known - 1.0).abs();
                let ok = status.is_success() && err <= f.rel_tol;
                reached += usize::from(ok);
                println!(
                    "| {} | {status} | {it} | {n} | {v:.7} | {:.7} | {err:.1e} | {:.0e} | {} | {} ({:.1} s) |",
                    f.name,
                    f.known,
                    f.rel_tol,
                    if ok { "yes" } else { "no" },
                    f.source,
                    t.elapsed().as_secs_f64()
                );
            }
            Err(e) => println!(
                "| {} | error: {e} | | | | | | | no | {} |",
                f.name, f.source
            ),
        }
    }
    let pct = 100.0 * reached as f64 / fields.len().max(1) as f64;
    println!(
        "{reached} of {} field problems converge to their known answers with the defaults ({pct:.0}%; goal 90%)",
        fields.len()
    );
}
