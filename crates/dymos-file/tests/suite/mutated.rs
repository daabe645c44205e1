//! No problem file makes the library panic: a property test over the shipped examples
//! with one line deleted, duplicated or replaced by another, or one character deleted,
//! duplicated or replaced. Each mutant is parsed and, when it parses, posed (transcribed
//! and set up, not solved); any outcome but a panic is fine.

use crate::common;
use common::*;
use proptest::prelude::*;

const EXAMPLES: &[&str] = &[
    "brachistochrone.toml",
    "cannonball.toml",
    "double_integrator.toml",
    "min_time_climb.toml",
];

/// One edit of a text.
#[derive(Debug, Clone)]
enum Edit {
    DeleteLine(usize),
    DuplicateLine(usize),
    SwapLine(usize, usize),
    DeleteChar(usize),
    DuplicateChar(usize),
    ReplaceChar(usize, char),
}

fn apply(text: &str, e: &Edit) -> String {
    let lines: Vec<&str> = text.lines().collect();
    let n = lines.len().max(1);
    let chars: Vec<char> = text.chars().collect();
    let m = chars.len().max(1);
    match *e {
        Edit::DeleteLine(k) => {
            let mut l = lines.clone();
            l.remove(k % n);
            l.join("\n")
        }
        Edit::DuplicateLine(k) => {
            let mut l = lines.clone();
            l.insert(k % n, lines[k % n]);
            l.join("\n")
        }
        Edit::SwapLine(a, b) => {
            let mut l = lines.clone();
            l[a % n] = lines[b % n];
            l.join("\n")
        }
        Edit::DeleteChar(k) => {
            let mut c = chars.clone();
            c.remove(k % m);
            c.into_iter().collect()
        }
        Edit::DuplicateChar(k) => {
            let mut c = chars.clone();
            c.insert(k % m, chars[k % m]);
            c.into_iter().collect()
        }
        Edit::ReplaceChar(k, ch) => {
            let mut c = chars.clone();
            c[k % m] = ch;
            c.into_iter().collect()
        }
    }
}

fn edit() -> impl Strategy<Value = Edit> {
    let chars = prop::sample::select(vec![
        '0', '1', '9', '-', '.', 'e', 'x', '"', '\'', '=', '[', ']', '{', '}', ',', ' ', '\n', '#',
        '*', '(', ')', '@',
    ]);
    prop_oneof![
        any::<usize>().prop_map(Edit::DeleteLine),
        any::<usize>().prop_map(Edit::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Edit::SwapLine(a, b)),
        any::<usize>().prop_map(Edit::DeleteChar),
        any::<usize>().prop_map(Edit::DuplicateChar),
        (any::<usize>(), chars).prop_map(|(k, c)| Edit::ReplaceChar(k, c)),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 96, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn a_mutated_example_never_panics(which in 0..EXAMPLES.len(), edits in prop::collection::vec(edit(), 1..3)) {
        let name = EXAMPLES[which];
        let mut text = example_text(name);
        for e in &edits {
            text = apply(&text, e);
        }
        if let Ok(f) = dymos_file::ProblemFile::parse(&text, &example(name), &[]) {
            let _ = f.pose(dymos_model::DerivMode::Auto);
        }
    }
}
