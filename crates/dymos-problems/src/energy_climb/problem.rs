//! The energy-state climb's phase, initial guess and the built-in `energy-climb`.

use super::energy_climb_ode;
use crate::min_time_climb::grid_with;
use crate::min_time_climb::propulsion::G0;
use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary};
use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, DymosError, Loc, OdeModel, OptimalControlProblem, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::DerivMode;

/// Initial altitude (m), speed (m/s) and mass (kg), as in `min-time-climb`.
const H0: f64 = 100.0;
const V0: f64 = 135.964;
const M0: f64 = 19030.468;
/// Final altitude (m); the final speed is Mach 1 there.
const H_F: f64 = 20_000.0;
/// Speed of sound at 20 km in the 1976 standard atmosphere (216.65 K), m/s: only for the
/// initial guess of the final energy.
const SOS_20KM: f64 = 295.07;

/// The energy height `h + v^2 / (2 g)` (m).
fn energy(h: f64, v: f64) -> f64 {
    h + v * v / (2.0 * G0)
}

/// The climb phase on this grid: states `E` and `m` with fixed initial values (h = 100 m,
/// v = 135.964 m/s, m = 19030.468 kg), control `v` (its initial value fixed, so the initial
/// altitude is 100 m), duration in [50, 400] s; final h = 20 km and Mach 1; path
/// constraints 100 m <= h <= 20 km, -3 g <= dv/dt <= 3 g (the control rate `v_rate`);
/// minimize the final time.
pub fn phase(grid: GridSpec) -> Phase<OdeModel> {
    let mut p = Phase::new("phase0", energy_climb_ode(), grid);
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(50.0, 400.0)
            .duration(300.0)
            .duration_ref(100.0),
    );
    p.add_state(
        "E",
        StateOptions::new("E_dot")
            .units("m")
            .fix_initial(true)
            .bounds(0.0, 1e5)
            .refs(0.0, 1e4)
            .defect_ref(1e3),
    )
    .add_state(
        "m",
        StateOptions::new("m_dot")
            .units("kg")
            .fix_initial(true)
            .bounds(10.0, 1e5)
            .refs(0.0, 1e3)
            .defect_ref(1e3),
    );
    p.add_control(
        "v",
        ControlOptions::new()
            .units("m/s")
            .bounds(50.0, 700.0)
            .refs(0.0, 100.0)
            .fix_initial(true)
            .continuity(true, true),
    );
    p.add_boundary_constraint("h", Loc::Final, Bound::equals(H_F).scaled(1e3), None)
        .add_boundary_constraint("mach", Loc::Final, Bound::equals(1.0), None)
        .add_path_constraint("h", Bound::between(H0, H_F).scaled(1e3))
        .add_path_constraint("v_rate", Bound::between(-3.0 * G0, 3.0 * G0).scaled(G0));
    p.add_objective("time", Loc::Final, 1.0);
    p
}

/// The problem with a straight-line guess: E and m linear between their boundary values,
/// the speed ramping from 135.964 m/s to Mach 1 at 20 km, duration 300 s.
pub fn problem(grid: GridSpec, mode: DerivMode) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(phase(grid));
    let mut p = OptimalControlProblem::new(traj, mode)?;
    p.set_time("phase0", 0.0, 300.0)?;
    p.set_linear_guess("phase0", "E", &[energy(H0, V0)], &[energy(H_F, SOS_20KM)])?;
    p.set_linear_guess("phase0", "m", &[M0], &[17_500.0])?;
    p.set_linear_guess("phase0", "v", &[V0], &[SOS_20KM])?;
    Ok(p)
}

/// The built-in `energy-climb`.
pub struct EnergyClimbProblem;

impl BuiltinProblem for EnergyClimbProblem {
    fn name(&self) -> &'static str {
        "energy-climb"
    }
    fn description(&self) -> &'static str {
        "minimum time to climb by the energy-state approximation, alpha by Newton in the ODE \
         (paper III.B); t_f about 278.6 s"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[
            ("transcription", "radau|gauss-lobatto (default radau)"),
            ("segments", "number of segments (default 50)"),
            ("order", "order of each segment (default 3)"),
            ("compressed", "true|false (default true)"),
        ]
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let grid = grid_with(opts, Transcription::Radau, 50)?;
        let oc = problem(grid, opts.deriv_mode).map_err(|e| ProblemError::Dymos(e.to_string()))?;
        crate::run::solve_oc(self.name(), oc, opts, t0, |p| {
            let f = |n: &str| p.final_value("phase0", n);
            Ok(vec![
                ("t_f".into(), f("time")?),
                ("h_f".into(), f("h")?),
                ("mach_f".into(), f("mach")?),
                ("m_f".into(), f("m")?),
                ("v_f".into(), f("v")?),
                ("E_f".into(), f("E")?),
            ])
        })
    }
}
