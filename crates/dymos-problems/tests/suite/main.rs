//! The integration tests of `dymos-problems`, as one test binary: `dymos_problems_suite`
//! (declared in Cargo.toml), one `mod` per former `tests/<file>.rs`. The generic stack
//! is monomorphized and pounce-rs/ripopt/faer are linked once per crate, not once per file
//! (CI time: BENCHMARKS.md, "CI time").
//!
//! To add a test file: `git mv tests/<file>.rs tests/suite/<file>.rs`, add `mod <file>;`
//! below (rustfmt keeps the list sorted), and reach the shared helpers with
//! `use crate::common;` in place of `mod common;` (paths `common::...` stay as they were).
//! One file's tests: `cargo test --release --workspace --test dymos_problems_suite <file>::`.
//!
//! All files share one process: no `std::env::set_var`, `set_current_dir`, panic hook,
//! global allocator or scratch path that another file could also use. A file that needs a
//! process of its own stays `tests/<file>.rs`, with a comment saying why.

// Helpers shared by several files.
mod common;
mod lob;

mod analytic_phase;
mod balance_everywhere;
mod birkhoff;
mod birkhoff_setup;
mod boundary_balance;
mod compare_derivatives;
mod consistency_builtins;
mod constraints;
mod control_options;
mod costates;
mod determinism;
mod energy_climb;
mod explicit_shooting;
mod expr_min_time_climb;
mod expression_constraints;
mod expression_errors;
mod general_ode;
mod handles;
mod initial_time;
mod memory_limit;
mod min_time_climb;
mod optimal_control;
mod options_everywhere;
mod parameters;
mod phase_guesses;
mod phase_options;
mod picard;
mod picard_cannonball;
mod polynomial_controls;
mod problems;
mod racecar;
mod refine;
mod restart;
mod run_problem;
mod scaling;
mod shuttle_reentry;
mod simulate;
mod simulate_stiff;
mod solve_segments;
mod stall_detection;
mod state_options;
mod threads;
mod trajectory;
mod transcription_derivatives;
mod two_burn_orbit_raise;
mod validation;
