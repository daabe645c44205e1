//! The README's library example is `examples/paraboloid.rs` (after its `//!` header),
//! verbatim; it is compiled and run here.

#[path = "../examples/paraboloid.rs"]
mod example;

#[test]
fn readme_example_runs() {
    example::main().expect("the README example solves");
}

#[test]
fn readme_example_matches_the_example_file() {
    let readme = include_str!("../../../README.md");
    let example: String = include_str!("../examples/paraboloid.rs")
        .lines()
        .skip_while(|l| l.starts_with("//!") || l.is_empty())
        .map(|l| format!("{l}\n"))
        .collect();
    let block = readme
        .split("```rust\n")
        .nth(1)
        .and_then(|rest| rest.split("```").next())
        .expect("README.md has a ```rust block");
    assert_eq!(
        block.trim(),
        example.trim(),
        "README.md's example and examples/paraboloid.rs differ"
    );
}

/// The README's main job is `run brachistochrone`, and every flag the README's `dymos`
/// section lists is a flag of `dymos run`.
#[test]
fn readme_quick_start_and_flags_match_the_cli() {
    let readme = include_str!("../../../README.md");
    assert!(
        readme.contains("```sh\ncargo run --release -- run brachistochrone\ncargo test --workspace --release\n```"),
        "the quick start runs the brachistochrone and the tests"
    );
    let help = std::process::Command::new(env!("CARGO_BIN_EXE_dymos"))
        .args(["run", "--help"])
        .output()
        .expect("dymos run --help");
    let help = String::from_utf8_lossy(&help.stdout);
    let section = readme
        .split("run options:")
        .nth(1)
        .and_then(|rest| rest.split("```").next())
        .expect("README.md lists the run options");
    let mut checked = 0;
    for line in section.lines() {
        // The flags are in the left column (the descriptions start at column 35).
        let left = line.get(..35).unwrap_or(line);
        for flag in left.split_whitespace().map(|f| f.trim_end_matches(',')) {
            if !flag.starts_with("--") || flag == "--<key>" {
                continue;
            }
            assert!(
                help.contains(flag),
                "README lists {flag}, `dymos run --help` lacks it"
            );
            checked += 1;
        }
    }
    assert!(checked >= 8, "only {checked} flags found in the README");
}
