//! The phase with Dymos' options and scaling, the initial guess, and the built-in problem.

use super::MinTimeClimbOde;
use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary};
use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, ControlOptions, DymosError, Loc, OdeSystem, OptimalControlProblem, Phase, StateOptions,
    TimeOptions, Trajectory,
};
use dymos_model::DerivMode;

/// Initial altitude (m), speed (m/s) and mass (kg); final altitude (m).
pub(crate) const H0: f64 = 100.0;
pub(crate) const V0: f64 = 135.964;
pub(crate) const M0: f64 = 19030.468;
pub(crate) const H_F: f64 = 20_000.0;

/// The climb phase on this grid: states r, h, v, gam, m (initial values fixed), control
/// alpha in [-8, 8] deg, duration in [50, 400] s; final h = 20 km, Mach = 1, gam = 0; path
/// constraints 100 m <= h <= 20 km, 0.1 <= Mach <= 1.8; minimize the final time.
pub fn phase(grid: GridSpec) -> Phase<MinTimeClimbOde> {
    phase_with(MinTimeClimbOde::default(), grid)
}

/// The phase of [`phase`] with any ODE of the same variables (`h`, `v`, `gam`, `m`, `alpha`
/// in; the rates, `mach` out), e.g. the expression form [`super::expr::expr_ode`].
pub fn phase_with<O: OdeSystem>(ode: O, grid: GridSpec) -> Phase<O> {
    let mut p = Phase::new("phase0", ode, grid);
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(50.0, 400.0)
            .duration(350.0)
            .duration_ref(100.0),
    );
    let state = |rate: &str, units: &str, lo: f64, hi: f64, r: f64| {
        StateOptions::new(rate)
            .units(units)
            .fix_initial(true)
            .bounds(lo, hi)
            .refs(0.0, r)
            .defect_ref(r)
    };
    p.add_state("r", state("r_dot", "m", 0.0, 1e6, 1e3))
        .add_state("h", state("h_dot", "m", 0.0, 20_000.0, 1e3))
        .add_state("v", state("v_dot", "m/s", 10.0, f64::INFINITY, 1e2))
        .add_state("gam", state("gam_dot", "rad", -1.5, 1.5, 1.0))
        .add_state("m", state("m_dot", "kg", 10.0, 1e5, 1e3));
    p.add_control(
        "alpha",
        ControlOptions::new()
            .units("deg")
            .bounds(-8.0, 8.0)
            .continuity(true, true),
    );
    p.add_boundary_constraint("h", Loc::Final, Bound::equals(H_F).scaled(1e3), None)
        .add_boundary_constraint("mach", Loc::Final, Bound::equals(1.0), None)
        .add_boundary_constraint("gam", Loc::Final, Bound::equals(0.0), None)
        .add_path_constraint("h", Bound::between(H0, H_F).scaled(H_F))
        .add_path_constraint("mach", Bound::between(0.1, 1.8));
    p.add_objective("time", Loc::Final, 1.0);
    p
}

/// The problem with Dymos' initial guess (straight lines between the boundary values of
/// Dymos' example, duration 350 s, alpha 0).
pub fn problem(grid: GridSpec, mode: DerivMode) -> Result<OptimalControlProblem, DymosError> {
    problem_of(phase(grid), mode)
}

/// A phase of [`phase_with`] set up with the guesses of [`problem`].
pub fn problem_of<O: OdeSystem>(
    ph: Phase<O>,
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, mode)?;
    p.set_time("phase0", 0.0, 350.0)?;
    p.set_linear_guess("phase0", "r", &[0.0], &[111_319.54])?;
    p.set_linear_guess("phase0", "h", &[H0], &[H_F])?;
    p.set_linear_guess("phase0", "v", &[V0], &[283.159])?;
    p.set_linear_guess("phase0", "gam", &[0.0], &[0.0])?;
    p.set_linear_guess("phase0", "m", &[M0], &[16_841.431])?;
    p.set_linear_guess("phase0", "alpha", &[0.0], &[0.0])?;
    Ok(p)
}

/// The grid from CLI options: `transcription` (gauss-lobatto), `segments` (15), `order` (3),
/// `compressed` (true): the paper's grid by default.
pub fn grid_from(opts: &RunOptions) -> Result<GridSpec, ProblemError> {
    grid_with(opts, Transcription::GaussLobatto, 15)
}

/// [`grid_from`] with another default transcription and number of segments.
pub fn grid_with(
    opts: &RunOptions,
    transcription: Transcription,
    segments: usize,
) -> Result<GridSpec, ProblemError> {
    let default = transcription.key();
    let chosen: String = opts.get("transcription", default.to_string())?;
    crate::brachistochrone::check_transcription_options(opts, &chosen)?;
    let t = match chosen.as_str() {
        "radau" => Transcription::Radau,
        "gauss-lobatto" => Transcription::GaussLobatto,
        "birkhoff" => return crate::brachistochrone::birkhoff_grid(opts, 100),
        "explicit-shooting" => crate::brachistochrone::shooting_transcription(opts)?,
        "picard-shooting" => return crate::brachistochrone::picard_grid(opts, segments, 5),
        other => {
            return Err(ProblemError::BadOption {
                option: "transcription".into(),
                value: other.into(),
            });
        }
    };
    let segments: usize = opts.get("segments", segments)?;
    let order: usize = opts.get("order", 3)?;
    let compressed: bool = opts.get("compressed", true)?;
    Ok(GridSpec::new(t, segments, order)
        .with_compressed(compressed)
        .with_solve_segments(crate::brachistochrone::solve_segments_from(opts)?))
}

/// The built-in `min-time-climb`.
pub struct MinTimeClimbProblem;

impl BuiltinProblem for MinTimeClimbProblem {
    fn name(&self) -> &'static str {
        "min-time-climb"
    }
    fn description(&self) -> &'static str {
        "supersonic minimum time to climb (Bryson's F-4, paper III.A); t_f about 321-325 s"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[
            (
                "transcription",
                "gauss-lobatto|radau|birkhoff|explicit-shooting|picard-shooting (default gauss-lobatto)",
            ),
            ("nodes", "number of nodes of a Birkhoff grid (default 100)"),
            (
                "grid-type",
                "lgl|cgl: the nodes of a Birkhoff grid (default lgl) or of Picard segments (default cgl)",
            ),
            (
                "nodes-per-seg",
                "nodes of each segment under Picard shooting (default 5)",
            ),
            (
                "solve-segments",
                "forward|backward under Picard shooting (default forward)",
            ),
            (
                "steps",
                "Runge-Kutta steps per segment under explicit shooting (default 10)",
            ),
            (
                "method",
                "euler|midpoint|ralston|rk3|rk4 under explicit shooting (default rk4)",
            ),
            (
                "solve-segments",
                "forward|backward|off: solve the states inside each segment by Newton (Radau, Gauss-Lobatto; default off)",
            ),
            ("segments", "number of segments (default 15)"),
            ("order", "order of each segment (default 3)"),
            ("compressed", "true|false (default true)"),
            (
                "m0",
                "initial mass in kg (default 19030.468, Dymos' example)",
            ),
            ("drag-factor", "multiplies the drag (default 1)"),
        ]
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let positive = |key: &str, default: f64| -> Result<f64, ProblemError> {
            match opts.get(key, default)? {
                x if x.is_finite() && x > 0.0 => Ok(x),
                _ => Err(ProblemError::BadOption {
                    option: key.to_string(),
                    value: format!(
                        "{} (a positive number is needed)",
                        opts.extra.get(key).cloned().unwrap_or_default()
                    ),
                }),
            }
        };
        let (m0, drag) = (positive("m0", M0)?, positive("drag-factor", 1.0)?);
        let ode = MinTimeClimbOde::default().with_drag_factor(drag);
        let mut oc = problem_of(phase_with(ode, grid_from(opts)?), opts.deriv_mode)
            .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        if m0 != M0 {
            // Dymos' guess of the final mass, shifted with the initial one.
            oc.set_linear_guess("phase0", "m", &[m0], &[16_841.431 - M0 + m0])
                .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        }
        crate::run::solve_oc(self.name(), oc, opts, t0, |p| {
            let f = |n: &str| p.final_value("phase0", n);
            Ok(vec![
                ("t_f".into(), f("time")?),
                ("h_f".into(), f("h")?),
                ("mach_f".into(), f("mach")?),
                ("m_f".into(), f("m")?),
                ("v_f".into(), f("v")?),
                ("gam_f".into(), f("gam")?),
                ("r_f".into(), f("r")?),
            ])
        })
    }
}
