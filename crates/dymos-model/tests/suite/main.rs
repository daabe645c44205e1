//! The integration tests of `dymos-model`, as one test binary: `dymos_model_suite`
//! (declared in Cargo.toml), one `mod` per former `tests/<file>.rs`. The generic stack
//! is monomorphized and pounce-rs/ripopt/faer are linked once per crate, not once per file
//! (CI time: BENCHMARKS.md, "CI time").
//!
//! To add a test file: `git mv tests/<file>.rs tests/suite/<file>.rs`, add `mod <file>;`
//! below (rustfmt keeps the list sorted), and reach the shared helpers with
//! `use crate::common;` in place of `mod common;` (paths `common::...` stay as they were).
//! One file's tests: `cargo test --release --workspace --test dymos_model_suite <file>::`.
//!
//! All files share one process: no `std::env::set_var`, `set_current_dir`, panic hook,
//! global allocator or scratch path that another file could also use. A file that needs a
//! process of its own stays `tests/<file>.rs`, with a comment saying why.

mod ad_handles;
mod errors;
mod implicit;
mod modes;
mod newton_restore;
mod paraboloid;
mod sellar;
