//! The supersonic minimum time to climb (the Dymos paper's section III.A): an F-4 climbs from
//! 100 m at Mach 0.4 to 20 km at Mach 1 in level flight, as fast as possible, steering by its
//! angle of attack. The ODE chains the 1976 atmosphere, aerodynamics, propulsion and the 2-D
//! flight-path equations (the paper's Figure 4), all generic over the dual scalar.
//!
//! `cargo run --release -p dymos-problems --example min_time_climb [radau]`

use dymos::grid::{GridSpec, Transcription};
use dymos_model::DerivMode;
use dymos_problems::min_time_climb::problem;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let radau = std::env::args().any(|a| a == "radau");
    let grid = if radau {
        GridSpec::new(Transcription::Radau, 50, 3)
    } else {
        GridSpec::new(Transcription::GaussLobatto, 15, 3) // the paper's grid
    };
    let t0 = std::time::Instant::now();
    let mut p = problem(grid, DerivMode::Auto)?;
    let r = p.run_driver(&*dymos_nlp::default_solver(), &Default::default())?;
    let f = |n: &str| p.final_value("phase0", n);
    println!(
        "{} after {} iterations in {:.2} s: t_f = {:.2} s (paper: about 321 s; Dymos 1.15.1 on this data: {})",
        r.solution.status,
        r.solution.iterations,
        t0.elapsed().as_secs_f64(),
        f("time")?,
        if radau { "324.65 s" } else { "325.26 s" }
    );
    println!(
        "final: h = {:.1} m, Mach = {:.4}, gamma = {:.2e} rad, m = {:.1} kg",
        f("h")?,
        f("mach")?,
        f("gam")?,
        f("m")?
    );
    let names = ["time", "h", "v", "mach", "gam", "alpha", "m"];
    let cols = names
        .iter()
        .map(|n| p.timeseries("phase0", n))
        .collect::<Result<Vec<_>, _>>()?;
    let head: Vec<String> = names.iter().map(|n| format!("{n:>9}")).collect();
    println!("{}", head.join(" "));
    let step = (cols[0].len() / 20).max(1);
    for k in (0..cols[0].len()).step_by(step) {
        let row: Vec<String> = cols.iter().map(|c| format!("{:9.3}", c[k])).collect();
        println!("{}", row.join(" "));
    }
    Ok(())
}
