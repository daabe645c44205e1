//! The integration tests of `dymos`, as one test binary: `dymos_suite`
//! (declared in Cargo.toml), one `mod` per former `tests/<file>.rs`. The generic stack
//! is monomorphized and pounce-rs/ripopt/faer are linked once per crate, not once per file
//! (CI time: BENCHMARKS.md, "CI time").
//!
//! To add a test file: `git mv tests/<file>.rs tests/suite/<file>.rs`, add `mod <file>;`
//! below (rustfmt keeps the list sorted), and reach the shared helpers with
//! `use crate::common;` in place of `mod common;` (paths `common::...` stay as they were).
//! One file's tests: `cargo test --release --workspace --test dymos_suite <file>::`.
//!
//! All files share one process: no `std::env::set_var`, `set_current_dir`, panic hook,
//! global allocator or scratch path that another file could also use. A file that needs a
//! process of its own stays `tests/<file>.rs`, with a comment saying why.

// Helpers shared by several files.
mod common;

mod bad_input_bounds;
mod bad_input_guesses;
mod bad_input_messages;
mod bad_input_more;
mod bad_input_names;
mod bad_input_ode;
mod bad_input_settings;
mod batch;
mod batch_warm;
mod birkhoff_grid;
mod consistency;
mod consistency_refine;
mod expr_ode;
mod faulty_ode;
mod front_door;
mod gauss_lobatto;
mod hermite;
mod lagrange;
mod linkage_expression;
mod multistart;
mod nodes;
mod physical_range;
mod readme_options;
mod recovery;
mod segments;
