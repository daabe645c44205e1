//! The README's library example is `crates/dymos/examples/brachistochrone.rs` (after its `//!`
//! header), verbatim; it is compiled and run here, and its length is kept to the issue's
//! bound (at most 45 lines of code, where Dymos' Python takes about 60).

#[path = "../../../dymos/examples/brachistochrone.rs"]
mod example;

#[path = "../../examples/paraboloid.rs"]
mod paraboloid;

/// The example file's code: everything after its `//!` header.
fn example_code() -> String {
    include_str!("../../../dymos/examples/brachistochrone.rs")
        .lines()
        .skip_while(|l| l.starts_with("//!") || l.is_empty())
        .map(|l| format!("{l}\n"))
        .collect()
}

#[test]
fn readme_example_runs() {
    // It asserts t_f = 1.8016 s itself (known-answers.md).
    example::main().expect("the README example solves");
}

#[test]
fn paraboloid_example_runs() {
    paraboloid::main().expect("the paraboloid example solves");
}

#[test]
fn readme_example_matches_the_example_file() {
    let readme = include_str!("../../../../README.md");
    let block = readme
        .split("```rust\n")
        .nth(1)
        .and_then(|rest| rest.split("```").next())
        .expect("README.md has a ```rust block");
    assert_eq!(
        block.trim(),
        example_code().trim(),
        "README.md's example and crates/dymos/examples/brachistochrone.rs differ"
    );
}

/// At most 45 lines of code (not blank, not comments), using only the prelude.
#[test]
fn readme_example_is_short_and_uses_only_the_prelude() {
    let code = example_code();
    let lines = code
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty() && !l.starts_with("//"))
        .count();
    assert!(
        lines <= 45,
        "the brachistochrone example has {lines} lines of code"
    );
    let uses: Vec<&str> = code.lines().filter(|l| l.starts_with("use ")).collect();
    assert_eq!(uses, ["use dymos::prelude::*;"]);
}

/// The README's main job is `run brachistochrone`, and every flag the README's `dymos`
/// section lists is a flag of `dymos run`.
#[test]
fn readme_quick_start_and_flags_match_the_cli() {
    let readme = include_str!("../../../../README.md");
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
