//! Helpers of the problem-file tests: the shipped examples, a mistake put into one, and
//! the check that the error names the file, the line and the key.

#![allow(dead_code)]

use dymos_file::{FileError, ProblemFile};
use std::path::{Path, PathBuf};

/// The path of a shipped example, `examples/problems/<name>`.
pub fn example(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../examples/problems")
        .join(name)
}

/// The text of a shipped example.
pub fn example_text(name: &str) -> String {
    std::fs::read_to_string(example(name)).expect("the example exists")
}

/// The 1-based line of the first occurrence of `needle` in `text`.
pub fn line_of(text: &str, needle: &str) -> usize {
    let at = text
        .find(needle)
        .unwrap_or_else(|| panic!("'{needle}' is not in the text"));
    text[..at].matches('\n').count() + 1
}

/// `text` with the first `from` replaced by `to` (which must occur).
pub fn mutate(text: &str, from: &str, to: &str) -> String {
    assert!(text.contains(from), "'{from}' is not in the text");
    text.replacen(from, to, 1)
}

/// Parse `text` as the example `name` (so relative tables resolve), with `sets`; the error.
pub fn refused(name: &str, text: &str, sets: &[&str]) -> FileError {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    match ProblemFile::parse(text, &example(name), &sets) {
        Err(e) => e,
        Ok(f) => match f.pose(dymos_model::DerivMode::Auto) {
            Err(e) => e,
            Ok(_) => panic!("the file was accepted:\n{text}"),
        },
    }
}

/// The error's message names the file and `line`, and holds every one of `parts`.
pub fn names(e: &FileError, name: &str, line: usize, parts: &[&str]) -> String {
    let msg = e.to_string();
    let at = format!("{name}:{line}:");
    assert!(msg.contains(&at), "expected '{at}' in: {msg}");
    for p in parts {
        assert!(msg.contains(p), "expected '{p}' in: {msg}");
    }
    msg
}
