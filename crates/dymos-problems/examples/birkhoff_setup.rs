//! Set-up cost of one Birkhoff segment by stage (issue 16, BENCHMARKS.md "Birkhoff at
//! scale"): the brachistochrone on one segment of `n` LGL nodes, built through the public
//! API with the coloring cache off, and for each `n` the seconds spent
//! * transcribing the phase into a model group (and everything else `ProblemBuilder::build`
//!   does outside the model's set-up),
//! * the model graph's set-up (name resolution, connections, ordering, vector layout),
//! * the total-Jacobian sparsity, its coloring and the Hessian plan,
//! * the initial guesses,
//! * the first evaluation: running the model and computing the totals once (which seeds the
//!   linear rows, the Birkhoff state defects, once for the whole solve),
//!
//! and the colors. No solve.
//!
//! `cargo run --release --example birkhoff_setup -- [n ...]` (default 100 250 500 1000).

use dymos::grid::GridSpec;
use dymos_model::{ColoringCache, DerivMode};
use std::time::Instant;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let sizes: Vec<usize> = std::env::args()
        .skip(1)
        .map(|s| s.parse())
        .collect::<Result<_, _>>()?;
    let sizes = if sizes.is_empty() {
        vec![100, 250, 500, 1000]
    } else {
        sizes
    };
    ColoringCache::set_enabled(false);
    println!(
        "| nodes | transcription s | graph s | sparsity s | coloring s | Hessian plan s | guesses s | first evaluation s | set-up + coloring s | colors (fwd, rev) |"
    );
    println!("|---|---|---|---|---|---|---|---|---|---|");
    for n in sizes {
        let t0 = Instant::now();
        let ph = dymos_problems::brachistochrone::phase(GridSpec::birkhoff(n));
        let mut traj = dymos::Trajectory::new();
        traj.add_phase(ph);
        let mut oc = dymos::OptimalControlProblem::new(traj, DerivMode::Auto)?;
        let build = t0.elapsed().as_secs_f64();
        let t1 = Instant::now();
        oc.set_time("phase0", 0.0, 2.0)?;
        oc.set_linear_guess("phase0", "x", &[0.0], &[10.0])?;
        oc.set_linear_guess("phase0", "y", &[10.0], &[5.0])?;
        oc.set_linear_guess("phase0", "v", &[0.0], &[9.9])?;
        oc.set_linear_guess("phase0", "theta", &[5.0], &[100.5])?;
        let guesses = t1.elapsed().as_secs_f64();
        let t2 = Instant::now();
        oc.problem_mut().compute_totals_sparse()?;
        let first = t2.elapsed().as_secs_f64();
        let p = oc.problem();
        let times = p.setup_times();
        let (cf, cr) = p.colors().ok_or("not set up")?;
        println!(
            "| {n} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {:.4} | {cf}, {cr} |",
            build - p.setup_time_s(),
            times.graph_s,
            times.sparsity_s,
            times.coloring_s,
            times.hessian_plan_s,
            guesses,
            first,
            build,
        );
    }
    Ok(())
}
