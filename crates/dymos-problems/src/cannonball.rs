//! The two-phase cannonball (Dymos' multi-phase cannonball, the paper's Figure 1 in
//! miniature): a sizing component turns the ball's radius (a design variable, 0.01 to
//! 0.10 m) into mass and frontal area (iron, 7.87 g/cm^3); the trajectory flies an ascent
//! (Radau) until the flight-path angle is 0, then a descent (Gauss-Lobatto) to the ground,
//! with drag (CD = 0.5, a fixed trajectory parameter) in the 1976 standard atmosphere and the
//! initial kinetic energy at most 400 kJ (a boundary constraint on an ODE output). Maximize
//! the range. Known answer: range = 3183.25 m (known-answers.md, 1e-2 relative).

use crate::run::{BuiltinProblem, ProblemError, RunOptions, RunSummary};
use dymos::grid::{GridSpec, Transcription};
use dymos::{
    Bound, BoundaryBalance, DymosError, Loc, Ode, OptimalControlProblem, ParameterOptions, Phase,
    ProblemBuilder, StateOptions, TimeOptions, Trajectory,
};
use dymos_components::atmosphere::UsAtmosphere1976;
use dymos_model::{
    AdFunction, AdSetup, AdVals, AdValsMut, DerivMode, DesignVar, Group, In, IndepVarComp, Out,
    Scalar,
};
use std::f64::consts::PI;

const G: f64 = 9.80665;

/// The cannonball's equations of motion in the vertical plane, with drag, for one node.
/// Its variables are reached through the handles `setup` stores.
#[derive(Clone, Copy, Debug, Default)]
pub struct CannonballOde {
    v: In,
    gam: In,
    h: In,
    cd: In,
    m: In,
    s: In,
    v_dot: Out,
    gam_dot: Out,
    h_dot: Out,
    r_dot: Out,
    ke: Out,
}

impl Ode for CannonballOde {
    fn setup(&mut self, s: &mut AdSetup) {
        self.v = s.input("v", "m/s");
        self.gam = s.input("gam", "rad");
        self.h = s.input("h", "m");
        self.cd = s.input_val("CD", None, 0.5);
        self.m = s.input_val("m", "kg", 1.0);
        self.s = s.input_val("S", "m**2", 0.01);
        self.v_dot = s.output("v_dot", "m/s**2");
        self.gam_dot = s.output("gam_dot", "rad/s");
        self.h_dot = s.output("h_dot", "m/s");
        self.r_dot = s.output("r_dot", "m/s");
        self.ke = s.output("ke", "J");
        s.depends("v_dot", &["v", "gam", "h", "CD", "m", "S"])
            .depends("gam_dot", &["v", "gam"])
            .depends("h_dot", &["v", "gam"])
            .depends("r_dot", &["v", "gam"])
            .depends("ke", &["v", "m"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (v, gam, h) = (i[self.v], i[self.gam], i[self.h]);
        let (cd, m, s) = (i[self.cd], i[self.m], i[self.s]);
        let rho = UsAtmosphere1976::standard().eval(h).rho;
        let drag = rho * v * v * s * cd * 0.5;
        o[self.v_dot] = -drag / m - gam.sin() * G;
        o[self.gam_dot] = -gam.cos() * G / v;
        o[self.h_dot] = v * gam.sin();
        o[self.r_dot] = v * gam.cos();
        o[self.ke] = m * v * v * 0.5;
    }
}

/// The sizing analysis: `mass = dens (4/3) pi r^3`, `S = pi r^2`.
#[derive(Clone, Copy, Debug, Default)]
pub struct Sizing;

impl AdFunction for Sizing {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("radius", 1).units("m").val(&[0.05]);
        s.add_input("dens", 1).units("kg/m**3").val(&[7870.0]);
        s.add_output("mass", 1).units("kg");
        s.add_output("S", 1).units("m**2");
        s.depends("mass", &["radius", "dens"])
            .depends("S", &["radius"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (r, dens) = (i.scalar("radius"), i.scalar("dens"));
        o.set("mass", dens * r.powi(3) * (4.0 / 3.0 * PI));
        o.set("S", r * r * PI);
    }
}

fn state(rate: &str, units: &str) -> StateOptions {
    StateOptions::new(rate).units(units)
}

/// How the descent ends at h = 0.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Landing {
    /// `fix_final` under collocation, a final boundary constraint under explicit shooting.
    Constraint,
    /// A boundary balance: the descent's duration is found by Newton so that h = 0 at its
    /// end (Dymos' `add_boundary_balance(param='t_duration', name='h', tgt_val=0.0)`).
    Balance,
}

/// The two phases. A final state fixed under collocation is a final boundary constraint
/// under explicit shooting, where the final state is integrated, not a design value (as
/// Dymos' shooting examples pose it).
fn phases(
    grid_a: GridSpec,
    grid_d: GridSpec,
    landing: Landing,
) -> (Phase<CannonballOde>, Phase<CannonballOde>) {
    // Where the final states are integrated (shooting, or states solved forward by
    // solve_segments), a fixed final value is a final boundary constraint.
    let shooting = |g: &GridSpec| {
        matches!(
            g.transcription,
            Transcription::ExplicitShooting(_) | Transcription::PicardShooting(_)
        ) || g.solve_segments.is_on()
    };
    let (shoot_a, shoot_d) = (shooting(&grid_a), shooting(&grid_d));
    let mut a = Phase::new("ascent", CannonballOde::default(), grid_a);
    a.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(1.0, 100.0)
            .duration_ref(100.0),
    );
    a.add_state("r", state("r_dot", "m").fix_initial(true).refs(0.0, 1000.0));
    a.add_state("h", state("h_dot", "m").fix_initial(true).refs(0.0, 1000.0));
    a.add_state("gam", state("gam_dot", "rad").fix_final(!shoot_a));
    if shoot_a {
        a.add_boundary_constraint("gam", Loc::Final, Bound::equals(0.0), None);
    }
    a.add_state("v", state("v_dot", "m/s").refs(0.0, 100.0));
    a.add_boundary_constraint(
        "ke",
        Loc::Initial,
        Bound::between(0.0, 4e5).scaled(1e5),
        None,
    );

    let mut d = Phase::new("descent", CannonballOde::default(), grid_d);
    d.set_time_options(
        TimeOptions::new()
            .fix_initial(false)
            .initial_bounds(0.5, 100.0)
            .duration_bounds(0.5, 100.0)
            .duration_ref(100.0),
    );
    d.add_state("r", state("r_dot", "m").refs(0.0, 1000.0));
    let by_constraint = landing == Landing::Constraint;
    d.add_state(
        "h",
        state("h_dot", "m")
            .fix_final(!shoot_d && by_constraint)
            .refs(0.0, 1000.0),
    );
    if shoot_d && by_constraint {
        d.add_boundary_constraint("h", Loc::Final, Bound::equals(0.0).scaled(1000.0), None);
    }
    if !by_constraint {
        d.add_boundary_balance(BoundaryBalance::new("t_duration", "h").target(0.0));
    }
    d.add_state("gam", state("gam_dot", "rad"));
    d.add_state("v", state("v_dot", "m/s").refs(0.0, 100.0));
    d.add_objective("r", Loc::Final, -1.0 / 1000.0);
    (a, d)
}

/// The problem: sizing `size` (radius a design variable) feeding the trajectory parameters
/// `m` and `S`; `CD` a fixed trajectory parameter; the phases linked in time and states.
pub fn problem(
    grid_a: GridSpec,
    grid_d: GridSpec,
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    build(phases(grid_a, grid_d, Landing::Constraint), mode)
}

/// The same problem with the descent ended by a boundary balance on h = 0 (its duration an
/// implicit output, found by Newton inside the model, no design variable), as Dymos'
/// `test_cannonball_implicit_duration` poses it. The balance needs a descent whose final
/// height is integrated inside the model: explicit or Picard shooting, or Radau or
/// Gauss-Lobatto with `solve_segments` forward (the plain collocation grids refuse it:
/// there the final height is a design value, independent of the duration).
pub fn problem_with_landing_balance(
    grid_a: GridSpec,
    grid_d: GridSpec,
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    build(phases(grid_a, grid_d, Landing::Balance), mode)
}

fn build(
    (a, d): (Phase<CannonballOde>, Phase<CannonballOde>),
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    let mut traj = Trajectory::new();
    traj.add_phase(a);
    traj.add_phase(d);
    traj.add_parameter("CD", ParameterOptions::new(&[0.5]));
    traj.add_parameter("m", ParameterOptions::new(&[1.0]).units("kg").connected());
    traj.add_parameter(
        "S",
        ParameterOptions::new(&[0.01]).units("m**2").connected(),
    );
    traj.link_phases(&["ascent", "descent"], &["*"]);

    let mut size = Group::new();
    size.add_ivc(
        "ivc",
        IndepVarComp::new()
            .with_output("radius", &[0.05], Some("m"))
            .with_output("dens", &[7870.0], Some("kg/m**3")),
        &["*"],
    );
    size.add_ad("comp", Sizing, &["*"]);
    let mut b = ProblemBuilder::new(traj);
    b.add_system("size", size)
        .connect_trajectory_parameter("size.mass", "m")
        .connect_trajectory_parameter("size.S", "S")
        .add_design_var(
            "size.radius",
            DesignVar::new().bounds(0.01, 0.10).refs(0.01, 0.10),
        );
    let mut p = b.build(mode)?;
    // Dymos' guesses.
    p.set_time("ascent", 0.0, 10.0)?;
    p.set_linear_guess("ascent", "r", &[0.0], &[100.0])?;
    p.set_linear_guess("ascent", "h", &[0.0], &[100.0])?;
    p.set_linear_guess("ascent", "v", &[200.0], &[150.0])?;
    p.set_linear_guess("ascent", "gam", &[25f64.to_radians()], &[0.0])?;
    p.set_time("descent", 10.0, 10.0)?;
    p.set_linear_guess("descent", "r", &[100.0], &[200.0])?;
    p.set_linear_guess("descent", "h", &[100.0], &[0.0])?;
    p.set_linear_guess("descent", "v", &[150.0], &[200.0])?;
    p.set_linear_guess("descent", "gam", &[0.0], &[-45f64.to_radians()])?;
    Ok(p)
}

/// The built-in `cannonball`.
pub struct CannonballProblem;

impl BuiltinProblem for CannonballProblem {
    fn name(&self) -> &'static str {
        "cannonball"
    }
    fn description(&self) -> &'static str {
        "two-phase cannonball with a sizing component (radius a design variable); range = 3183.25 m"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        &[("segments", "segments per phase (default 5, order 3)")]
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let n: usize = opts.get("segments", 5)?;
        let oc = problem(
            GridSpec::new(Transcription::Radau, n, 3),
            GridSpec::new(Transcription::GaussLobatto, n, 3),
            opts.deriv_mode,
        )
        .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        crate::run::solve_oc(self.name(), oc, opts, t0, |p| {
            let f = |ph: &str, n: &str| p.final_value(ph, n);
            Ok(vec![
                ("range".into(), f("descent", "r")?),
                ("radius".into(), p.problem().get_val("size.radius")?[0]),
                ("t_f".into(), f("descent", "time")?),
                ("h_max".into(), f("ascent", "h")?),
                ("v_0".into(), p.timeseries("ascent", "v")?[0]),
            ])
        })
    }
}

/// The cannonball without drag as one (2, 2) matrix-shaped state `z = [[x, y], [vx, vy]]`
/// (Dymos' matrix-state test): `z' = [[vx, vy], [0, -9.81]]`.
#[derive(Clone, Copy, Debug, Default)]
pub struct MatrixCannonballOde;

impl Ode for MatrixCannonballOde {
    fn setup(&mut self, s: &mut AdSetup) {
        s.add_input("z", 4);
        s.add_output("zdot", 4);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let z = &i["z"];
        let (vx, vy) = (z[2], z[3]);
        let out = &mut o["zdot"];
        out[0] = vx;
        out[1] = vy;
        out[2] = vx * 0.0;
        out[3] = vx * 0.0 - 9.81;
    }
}

/// The matrix-state cannonball: from `z(0) = [[0, 0], [10, 10]]`, the first return to
/// `y = 0` (an indexed final boundary constraint on `z[0, 1]`) in minimum time, with the
/// duration in [1, 5] s: `t_f = 2 * 10 / 9.81 = 2.03873598 s`, `x_f = 20.3873598 m`.
pub fn matrix_problem(
    grid: GridSpec,
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    let mut ph = Phase::new("phase", MatrixCannonballOde, grid);
    ph.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .duration_bounds(1.0, 5.0)
            .unitless(),
    );
    ph.add_state(
        "z",
        StateOptions::new("zdot").shape(&[2, 2]).fix_initial(true),
    );
    ph.add_boundary_constraint("z", Loc::Final, Bound::equals(0.0), Some(1));
    ph.add_objective("time", Loc::Final, 1.0);
    let mut traj = Trajectory::new();
    traj.add_phase(ph);
    let mut p = OptimalControlProblem::new(traj, mode)?;
    p.set_time("phase", 0.0, 5.0)?;
    p.set_linear_guess(
        "phase",
        "z",
        &[0.0, 0.0, 10.0, 10.0],
        &[10.0, 0.0, 10.0, -10.0],
    )?;
    Ok(p)
}

/// The built-in `cannonball-matrix`.
pub struct MatrixCannonballProblem;

impl BuiltinProblem for MatrixCannonballProblem {
    fn name(&self) -> &'static str {
        "cannonball-matrix"
    }
    fn description(&self) -> &'static str {
        "drag-free cannonball as one (2,2) matrix state with an indexed boundary constraint; t_f = 2.03873598 s"
    }
    fn options(&self) -> &'static [(&'static str, &'static str)] {
        crate::brachistochrone::GRID_OPTIONS
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let grid = crate::brachistochrone::grid_from(opts)?;
        let oc = matrix_problem(grid, opts.deriv_mode)
            .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        crate::run::solve_oc(self.name(), oc, opts, t0, |p| {
            let z = p.final_values("phase", "z")?;
            Ok(vec![
                ("t_f".into(), p.final_value("phase", "time")?),
                ("x_f".into(), z[0]),
                ("y_f".into(), z[1]),
                ("vy_f".into(), z[3]),
            ])
        })
    }
}
