//! The supersonic minimum time to climb of an F-4 (Bryson; the Dymos paper's section
//! III.A): climb from 100 m at Mach 0.4 to 20 km at Mach 1 in level flight, in minimum time,
//! with the angle of attack as control. Data: `data/min_time_climb/` (Dymos 1.15.1's
//! thrust table, aero fits and atmosphere). Known answer: t_f about 321 s (paper, GL 15x3);
//! Dymos 1.15.1 on this data 325.26 s (GL 15x3), 324.65 s (Radau 50x3).
//!
//! - [`aero`], [`propulsion`], [`eom`]: the disciplines, as generic functions and components;
//! - [`ode`]: the phase's [`dymos::Ode`] composing them, and the component group;
//! - [`expr`]: the same ODE as expressions ([`dymos::ExprOde`]) with tables from the data files;
//! - `problem`: the phase, guesses and the built-in `min-time-climb`;
//! - [`steady_flight`]: the energy-state climb's trim by Newton (alpha from L = m g).

pub mod aero;
pub mod eom;
pub mod expr;
pub mod ode;
mod problem;
pub mod propulsion;
pub mod steady_flight;

pub use ode::{MinTimeClimbOde, xdsm_group};
pub use problem::{
    MinTimeClimbProblem, grid_from, grid_with, phase, phase_with, problem, problem_of,
};
