//! The space-shuttle reentry of Betts (*Practical Methods for Optimal Control and Estimation
//! Using Nonlinear Programming*, 2nd ed., 2010, section 6.1, pp. 247-248), as Dymos poses
//! it in `dymos/examples/shuttle_reentry`: from 260,000 ft at 25,600 ft/s, glide to the
//! terminal area (80,000 ft, 2,500 ft/s, flight-path angle -5 deg) and maximize the final
//! latitude (the cross-range), steering with the angle of attack `alpha` and the bank
//! angle `beta`. Spherical non-rotating Earth, exponential atmosphere, the shuttle's lift
//! and drag polynomials in `alpha` (deg). Optionally the leading-edge heating `q` is kept
//! at most 70 Btu/ft^2/s.
//!
//! Known answers (Betts; Dymos' `test_reentry.py`, which asserts them to 1e-2 relative):
//! without the heating limit t_f = 2008.59 s and theta_f = 34.1412 deg; with it
//! t_f = 2198.67 s and theta_f = 30.6255 deg.
//!
//! It is not a built-in of the `dymos` command: it is the field problem of issue 14, posed
//! here through the public API only (an [`Ode`], a [`Phase`] with Dymos' options and
//! guesses), as a user who ports Dymos' example would write it.

use dymos::grid::GridSpec;
use dymos::{
    Bound, ControlOptions, DymosError, Loc, ObjectiveOptions, Ode, OptimalControlProblem, Phase,
    StateOptions, TimeOptions, Trajectory,
};
use dymos_model::{AdSetup, AdVals, AdValsMut, DerivMode, In, Out, Scalar};

/// Gravitational parameter of the Earth, ft^3/s^2 (Betts).
const MU: f64 = 0.140_765_39e17;
/// Earth radius, ft.
const R_E: f64 = 20_902_900.0;
/// Weight, lb, and the standard gravity that turns it into a mass, ft/s^2.
const WEIGHT: f64 = 203_000.0;
const G0: f64 = 32.174;
/// Reference area, ft^2.
const S_REF: f64 = 2690.0;
/// Exponential atmosphere: sea-level density (slug/ft^3) and scale height (ft).
const RHO_0: f64 = 0.002_378;
const H_R: f64 = 23_800.0;
/// Lift coefficient `a0 + a1 alpha` and drag coefficient `b0 + b1 alpha + b2 alpha^2`,
/// alpha in degrees.
const A: [f64; 2] = [-0.207_04, 0.029_244];
const B: [f64; 3] = [0.078_54, -0.615_92e-2, 0.621_408e-3];
/// Heating: `q = 17700 sqrt(rho) (1e-4 v)^3.07 (c0 + c1 alpha + c2 alpha^2 + c3 alpha^3)`.
const C: [f64; 4] = [
    1.067_218_1,
    -0.192_137_74e-1,
    0.212_862_89e-3,
    -0.101_172_49e-5,
];

/// The reentry ODE (Dymos' `ShuttleODE`: atmosphere, aerodynamics, heating and flight
/// dynamics in one), in the units of Betts' data: ft, ft/s, rad, with `alpha` read in deg.
#[derive(Clone, Copy, Debug, Default)]
pub struct ShuttleOde {
    h: In,
    gamma: In,
    psi: In,
    theta: In,
    v: In,
    alpha: In,
    beta: In,
    hdot: Out,
    gammadot: Out,
    phidot: Out,
    psidot: Out,
    thetadot: Out,
    vdot: Out,
    q: Out,
}

impl Ode for ShuttleOde {
    fn setup(&mut self, s: &mut AdSetup) {
        self.h = s.input("h", "ft");
        self.gamma = s.input("gamma", "rad");
        self.psi = s.input("psi", "rad");
        self.theta = s.input("theta", "rad");
        self.v = s.input("v", "ft/s");
        self.alpha = s.input("alpha", "deg");
        self.beta = s.input("beta", "rad");
        self.hdot = s.output("hdot", "ft/s");
        self.gammadot = s.output("gammadot", "rad/s");
        self.phidot = s.output("phidot", "rad/s");
        self.psidot = s.output("psidot", "rad/s");
        self.thetadot = s.output("thetadot", "rad/s");
        self.vdot = s.output("vdot", "ft/s**2");
        self.q = s.output("q", "Btu/ft**2/s");
        let all = ["h", "gamma", "psi", "theta", "v", "alpha", "beta"];
        s.depends("hdot", &["v", "gamma"])
            .depends("gammadot", &["h", "gamma", "v", "alpha", "beta"])
            .depends("phidot", &["h", "gamma", "psi", "theta", "v"])
            .depends("psidot", &all)
            .depends("thetadot", &["h", "gamma", "psi", "v"])
            .depends("vdot", &["h", "gamma", "v", "alpha"])
            .depends("q", &["h", "v", "alpha"]);
    }
    fn compute<D: Scalar>(&self, i: &AdVals<D>, o: &mut AdValsMut<D>) {
        let (h, gamma, psi, theta) = (i[self.h], i[self.gamma], i[self.psi], i[self.theta]);
        let (v, alpha, beta) = (i[self.v], i[self.alpha], i[self.beta]);
        // Atmosphere and aerodynamics.
        let rho = (-h / H_R).exp() * RHO_0;
        let c_l = alpha * A[1] + A[0];
        let c_d = alpha * alpha * B[2] + alpha * B[1] + B[0];
        let qbar_s = rho * v * v * (0.5 * S_REF);
        let (lift, drag) = (qbar_s * c_l, qbar_s * c_d);
        // Flight dynamics over a spherical, non-rotating Earth.
        let r = h + R_E;
        let m = WEIGHT / G0;
        let g = (r * r).recip() * MU;
        let (sg, cg) = (gamma.sin(), gamma.cos());
        let (sp, cp) = (psi.sin(), psi.cos());
        let (st, ct) = (theta.sin(), theta.cos());
        o[self.hdot] = v * sg;
        o[self.gammadot] = lift / (v * m) * beta.cos() + cg * (v / r - g / v);
        o[self.phidot] = v / r * cg * sp / ct;
        o[self.psidot] = lift * beta.sin() / (v * cg * m) + v * cg * sp * st / (r * ct);
        o[self.thetadot] = cg * cp * v / r;
        o[self.vdot] = -drag / m - g * sg;
        // Leading-edge heating.
        let q_r = rho.sqrt() * (v * 1e-4).powf(3.07) * 17_700.0;
        let q_a = alpha * alpha * alpha * C[3] + alpha * alpha * C[2] + alpha * C[1] + C[0];
        o[self.q] = q_r * q_a;
    }
}

/// The reentry phase on this grid with the options of Dymos' test: initial time 0,
/// duration free (`duration_ref` 200 s); states `h` (ft, >= 0, ref0/ref 75,000/300,000 ft,
/// defect ref 1000), `gamma` (rad, within +-89 deg), `phi` (rad, [0, 89] deg), `psi`
/// (rad, [0, 90] deg), `theta` (rad, within +-89 deg), `v` (ft/s, >= 500, ref0/ref
/// 2,500/25,000 ft/s), all fixed initially and `h`, `gamma`, `v` finally; controls `alpha`
/// (rad, within +-90 deg) and `beta` (rad, [-89, 1] deg); maximize the final `theta`
/// (ref -0.01). With `heating_limit`, the path constraint `q <= 70 Btu/ft^2/s` (ref 70).
pub fn phase(grid: GridSpec, heating_limit: bool) -> Phase<ShuttleOde> {
    let deg = std::f64::consts::PI / 180.0;
    let mut p = Phase::new("phase0", ShuttleOde::default(), grid);
    p.set_time_options(
        TimeOptions::new()
            .fix_initial(true)
            .units("s")
            .duration_ref(200.0),
    );
    let fixed = |rate: &str, units: &str| {
        StateOptions::new(rate)
            .units(units)
            .fix_initial(true)
            .fix_final(true)
    };
    let free = |rate: &str| StateOptions::new(rate).units("rad").fix_initial(true);
    p.add_state(
        "h",
        fixed("hdot", "ft")
            .bounds(0.0, f64::INFINITY)
            .refs(75_000.0, 300_000.0)
            .defect_ref(1000.0),
    )
    .add_state(
        "gamma",
        fixed("gammadot", "rad").bounds(-89.0 * deg, 89.0 * deg),
    )
    .add_state("phi", free("phidot").bounds(0.0, 89.0 * deg))
    .add_state("psi", free("psidot").bounds(0.0, 90.0 * deg))
    .add_state("theta", free("thetadot").bounds(-89.0 * deg, 89.0 * deg))
    .add_state(
        "v",
        fixed("vdot", "ft/s")
            .bounds(500.0, f64::INFINITY)
            .refs(2500.0, 25_000.0),
    );
    p.add_control(
        "alpha",
        ControlOptions::new()
            .units("rad")
            .bounds(-90.0 * deg, 90.0 * deg),
    )
    .add_control(
        "beta",
        ControlOptions::new()
            .units("rad")
            .bounds(-89.0 * deg, 1.0 * deg),
    );
    if heating_limit {
        p.add_path_constraint("q", Bound::between(0.0, 70.0).refs(0.0, 70.0));
    }
    p.add_objective_with(
        "theta",
        Loc::Final,
        ObjectiveOptions::new().refs(0.0, -0.01),
    );
    p
}

/// The problem with Dymos' initial guess: duration 2000 s; linear `h` 260,000 -> 80,000
/// ft, `gamma` -1 -> -5 deg, `phi` 0 -> 75 deg, `psi` 90 -> 10 deg, `theta` 0 -> 25 deg,
/// `v` 25,600 -> 2,500 ft/s; `alpha` 17.4 deg throughout; `beta` -75 -> 0 deg (the
/// initial and final values of the fixed states are these guesses' ends).
pub fn problem(
    grid: GridSpec,
    heating_limit: bool,
    mode: DerivMode,
) -> Result<OptimalControlProblem, DymosError> {
    let deg = std::f64::consts::PI / 180.0;
    let mut traj = Trajectory::new();
    traj.add_phase(phase(grid, heating_limit));
    let mut p = OptimalControlProblem::new(traj, mode)?;
    p.set_time("phase0", 0.0, 2000.0)?;
    p.set_linear_guess("phase0", "h", &[260_000.0], &[80_000.0])?;
    p.set_linear_guess("phase0", "gamma", &[-deg], &[-5.0 * deg])?;
    p.set_linear_guess("phase0", "phi", &[0.0], &[75.0 * deg])?;
    p.set_linear_guess("phase0", "psi", &[90.0 * deg], &[10.0 * deg])?;
    p.set_linear_guess("phase0", "theta", &[0.0], &[25.0 * deg])?;
    p.set_linear_guess("phase0", "v", &[25_600.0], &[2500.0])?;
    p.set_linear_guess("phase0", "alpha", &[17.4 * deg], &[17.4 * deg])?;
    p.set_linear_guess("phase0", "beta", &[-75.0 * deg], &[0.0])?;
    Ok(p)
}
