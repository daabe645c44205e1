//! The supersonic minimum time to climb by the energy-state approximation (Bryson, Desai and
//! Hoffman; the Dymos paper's section III.B, eqs. 22-26 and Figure 7): quasi-steady, nearly
//! level flight with no thrust normal to the path, so the states are the specific energy `E`
//! (as an energy height, m: `E = h + v^2 / (2 g)`) and the mass `m`, the speed `v` is the
//! control, and the angle of attack is not seen by the optimizer: it is the implicit variable
//! of `R(alpha) = L(h, v, alpha) - m g = 0`, converged by Newton inside the ODE. Known answer:
//! 278.6 s (paper, Radau 50x3; Bryson et al. 277 s).
//!
//! - [`ode`]: the ODE as a model group (altitude from energy, the trimmed steady flight under
//!   Newton, propulsion, energy rate);
//! - `problem`: the phase, the initial guess and the built-in `energy-climb`.

pub mod ode;
mod problem;

pub use ode::{AltitudeComp, EnergyRateComp, energy_climb_group, energy_climb_ode};
pub use problem::{EnergyClimbProblem, phase, problem};
