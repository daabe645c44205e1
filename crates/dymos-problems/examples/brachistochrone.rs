//! The brachistochrone, as in Dymos' first example: a bead slides without friction from
//! (0, 10) to (10, 5); find the wire angle theta(t) that gets it there soonest.
//!
//! `cargo run -p dymos-problems --example brachistochrone`

use dymos::grid::{GridSpec, Transcription};
use dymos::{
    ControlOptions, Loc, Ode, OptimalControlProblem, ParameterOptions, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, Scalar};

/// The equations of motion, for one node.
#[derive(Clone)]
struct Brachistochrone;

impl Ode for Brachistochrone {
    fn setup(&self, s: &mut AdSetup) {
        s.add_input("v", 1).units("m/s");
        s.add_input("theta", 1).units("rad");
        s.add_input("g", 1).units("m/s**2");
        s.add_output("xdot", 1).units("m/s");
        s.add_output("ydot", 1).units("m/s");
        s.add_output("vdot", 1).units("m/s**2");
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, theta, g) = (i.scalar("v"), i.scalar("theta"), i.scalar("g"));
        o.set("xdot", v * theta.sin());
        o.set("ydot", -v * theta.cos());
        o.set("vdot", g * theta.cos());
    }
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let grid = GridSpec::new(Transcription::Radau, 10, 3);
    let mut phase = Phase::new("phase0", Brachistochrone, grid);
    phase.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(0.5, 10.0),
    );
    let fixed_ends = StateOptions::new("xdot")
        .units("m")
        .fix_initial(true)
        .fix_final(true);
    phase.add_state("x", fixed_ends.clone());
    phase.add_state(
        "y",
        StateOptions {
            rate_source: "ydot".into(),
            ..fixed_ends
        },
    );
    phase.add_state(
        "v",
        StateOptions::new("vdot").units("m/s").fix_initial(true),
    );
    phase.add_control(
        "theta",
        ControlOptions::new().units("deg").bounds(0.01, 179.9),
    );
    phase.add_parameter("g", ParameterOptions::new(&[9.80665]).units("m/s**2"));
    phase.add_objective("time", Loc::Final, 1.0);

    let mut traj = Trajectory::new();
    traj.add_phase(phase);
    let mut p = OptimalControlProblem::new(traj, DerivMode::Auto)?;
    p.set_time("phase0", 0.0, 2.0)?;
    p.set_linear_guess("phase0", "x", &[0.0], &[10.0])?;
    p.set_linear_guess("phase0", "y", &[10.0], &[5.0])?;
    p.set_linear_guess("phase0", "v", &[0.0], &[9.9])?;
    p.set_linear_guess("phase0", "theta", &[5.0], &[100.5])?;

    let r = p.run_driver(&*dymos_nlp::default_solver(), &Default::default())?;
    let t_f = p.final_value("phase0", "time")?[0];
    println!(
        "{} after {} iterations: t_f = {t_f:.4} s (Dymos: 1.8016 s)",
        r.solution.status, r.solution.iterations
    );

    let names = ["time", "x", "y", "v", "theta"];
    let cols = names.map(|n| p.timeseries("phase0", n));
    println!(
        "{:>8} {:>8} {:>8} {:>8} {:>8}",
        "time", "x", "y", "v", "theta"
    );
    let cols = cols.into_iter().collect::<Result<Vec<_>, _>>()?;
    for k in (0..cols[0].len()).step_by(3) {
        let row: Vec<String> = cols.iter().map(|c| format!("{:8.4}", c[k])).collect();
        println!("{}", row.join(" "));
    }
    Ok(())
}
