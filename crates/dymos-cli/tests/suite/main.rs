//! The integration tests of `dymos-cli`, as one test binary: `dymos_cli_suite`
//! (declared in Cargo.toml), one `mod` per former `tests/<file>.rs`. The generic stack
//! is monomorphized and pounce-rs/ripopt/faer are linked once per crate, not once per file
//! (CI time: BENCHMARKS.md, "CI time").
//!
//! To add a test file: `git mv tests/<file>.rs tests/suite/<file>.rs`, add `mod <file>;`
//! below (rustfmt keeps the list sorted), and reach the shared helpers with
//! `use crate::common;` in place of `mod common;` (paths `common::...` stay as they were).
//! One file's tests: `cargo test --release --workspace --test dymos_cli_suite <file>::`.
//!
//! All files share one process: no `std::env::set_var`, `set_current_dir`, panic hook,
//! global allocator or scratch path that another file could also use. A file that needs a
//! process of its own stays `tests/<file>.rs`, with a comment saying why.

// Helpers shared by several files.
mod common;

mod attempt_labels;
mod bad_input;
mod bad_input_options;
mod bad_input_restart;
mod birkhoff_segments_cli;
mod brachistochrone;
mod cli;
mod coloring;
mod consistency_json;
mod field_goal;
mod memory_limit;
mod multi_start_cli;
mod physical_range_cli;
mod picard_cli;
mod problem_file_flags;
mod problem_files;
mod readme;
mod record;
mod recovery;
mod report;
mod scaling;
mod solve_segments_cli;
mod sweep;
mod sweep_groups;
mod sweep_more;
mod sweep_mpi;
mod sweep_paths;
mod transcriptions_everywhere;
