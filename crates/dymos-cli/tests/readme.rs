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
