//! Verify and refine from the library: the hyper-sensitive problem (`x' = -x + u`, minimize
//! the integral of `(x^2 + u^2)/2` over `[0, 10]`, `x(0) = 1.5`, `x(10) = 1`) starts on a
//! coarse Radau grid of 10 segments of order 3, is refined until every segment's error
//! estimate is below 1e-6, then checked three ways: against the closed form, by explicit
//! simulation (explicit Dormand-Prince and implicit BDF), and by its costate estimate, which
//! for this problem is `lambda_x = -u` (the optimality condition `dH/du = u + lambda_x = 0`).
//!
//! `cargo run --release -p dymos-problems --example verify_and_refine`

use dymos::grid::{GridSpec, Transcription};
use dymos::refine::{RefineOptions, SolveInfo, refine};
use dymos::{SimMethod, SimulateOptions};
use dymos_model::DerivMode;
use dymos_nlp::{NlpSettings, default_solver};
use dymos_problems::hyper_sensitive::problem;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut oc = problem(GridSpec::new(Transcription::Radau, 10, 3), DerivMode::Auto)?;
    let (solver, settings) = (default_solver(), NlpSettings::default());

    // Grid refinement: each pass solves, estimates the error per segment, and re-transcribes
    // on a finer (or, where the error is met, coarser) grid, warm-started from the last
    // solution. `oc` ends as the kept pass's problem.
    let report = refine(
        &mut oc,
        |p| Ok(SolveInfo::from(&p.run_driver(&*solver, &settings)?)),
        &RefineOptions::default(),
    )?;
    println!("{}", report.table());

    // The closed form (x'' = 2x): J = 1.6730937, u(0) = -0.62132, u(10) = 2.41421.
    let j = oc.final_value("phase0", "J")?;
    let u = oc.timeseries("phase0", "u")?;
    let (u0, uf) = (u[0], u[u.len() - 1]);
    println!(
        "J = {j:.7} (closed form 1.6730937), u(0) = {u0:.5} (-0.62132), u(10) = {uf:.5} (2.41421)"
    );

    // Explicit simulation from the solved initial state with the solved control.
    for method in [SimMethod::Dopri5, SimMethod::Bdf] {
        let opts = SimulateOptions {
            method,
            ..SimulateOptions::default()
        };
        let sim = oc.simulate(&opts)?;
        let ph = &sim.phases[0];
        println!(
            "simulation ({method:?}): {:?}, largest state mismatch {:.2e}, {} ODE evaluations",
            ph.status,
            sim.max_error(),
            ph.evaluations
        );
    }

    // Costates from the collocation multipliers against the optimality condition.
    let costates = oc.costates("phase0")?;
    let (_, lambda_x) = costates
        .iter()
        .find(|(name, _)| name == "x")
        .ok_or("no costate of x")?;
    let worst = lambda_x
        .iter()
        .zip(&u)
        .filter(|(l, _)| l.is_finite())
        .map(|(l, u)| (l + u).abs())
        .fold(0.0, f64::max);
    println!("costate check: max |lambda_x + u| = {worst:.2e} over the nodes");
    Ok(())
}
