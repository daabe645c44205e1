//! The `dymos` command.
fn main() {}
