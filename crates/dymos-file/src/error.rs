//! Errors of a problem file. Every one names the file, the line and column, and the key
//! path (`phases.phase0.states.x.fix_initial`) of what is wrong, and says how to fix it:
//! the valid choices or the nearest valid key for an unknown one.

use std::fmt;

/// Where in a problem file something is: the file, its 1-based line and column, or the
/// `--set KEY=VALUE` override that gave the value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Location {
    /// The problem file, as it was named.
    pub file: String,
    /// 1-based line (0 when the value came from an override).
    pub line: usize,
    /// 1-based column, in characters (0 when the value came from an override).
    pub column: usize,
    /// The `--set` assignment that gave the value, when it did.
    pub set: Option<String>,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.set {
            Some(s) => write!(f, "{} (--set {s})", self.file),
            None => write!(f, "{}:{}:{}", self.file, self.line, self.column),
        }
    }
}

/// Everything that can be wrong with a problem file, from reading it to posing the
/// problem it describes. The `Display` form is `file:line:column: key: what is wrong and
/// the fix`.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum FileError {
    /// The file cannot be read.
    #[error("{file}: cannot read the problem file: {reason}")]
    Read {
        /// The file.
        file: String,
        /// The operating system's reason.
        reason: String,
    },
    /// The text is not valid TOML.
    #[error("{at}: not valid TOML: {message}")]
    Syntax {
        /// Where the parser stopped.
        at: Location,
        /// The parser's message.
        message: String,
    },
    /// A key the schema does not know, a value of the wrong type, a misspelt choice or a
    /// missing key.
    #[error("{at}: {key}: {message}")]
    Schema {
        /// Where.
        at: Location,
        /// The key path.
        key: String,
        /// What is wrong, with the valid choices or the nearest valid key.
        message: String,
    },
    /// A value that has the right type but cannot be used (a NaN bound, an unknown rate
    /// source, a linkage to a phase that does not exist, ...).
    #[error("{at}: {key}: {message}")]
    Invalid {
        /// Where.
        at: Location,
        /// The key path.
        key: String,
        /// What is wrong and the fix.
        message: String,
    },
    /// An expression that does not parse or names something unknown; the position is the
    /// expression's own, moved into the file.
    #[error("{at}: {key}: {message}")]
    Expr {
        /// Where in the file the expression's error is.
        at: Location,
        /// The key path of the expression.
        key: String,
        /// The expression language's message.
        message: String,
    },
    /// A table's CSV file cannot be read or is not a structured grid.
    #[error("{at}: {key}: {message}")]
    Table {
        /// Where the table is declared.
        at: Location,
        /// The key path of the table.
        key: String,
        /// What is wrong with the file.
        message: String,
    },
    /// The phase API refused what the file describes.
    #[error("{at}: {key}: {source}")]
    Pose {
        /// Where the refused part is declared.
        at: Location,
        /// Its key path.
        key: String,
        /// The phase API's error (boxed: it is large, and errors are rare).
        source: Box<dymos::DymosError>,
    },
    /// A `--set KEY=VALUE` override cannot be applied.
    #[error("{file}: --set {assignment}: {message}")]
    Override {
        /// The problem file.
        file: String,
        /// The assignment as given.
        assignment: String,
        /// What is wrong and the accepted forms.
        message: String,
    },
}

impl FileError {
    /// Where the error is, when it is in the file (or in an override).
    pub fn location(&self) -> Option<&Location> {
        match self {
            FileError::Syntax { at, .. }
            | FileError::Schema { at, .. }
            | FileError::Invalid { at, .. }
            | FileError::Expr { at, .. }
            | FileError::Table { at, .. }
            | FileError::Pose { at, .. } => Some(at),
            FileError::Read { .. } | FileError::Override { .. } => None,
        }
    }
    /// The key path the error is about, when it has one.
    pub fn key(&self) -> Option<&str> {
        match self {
            FileError::Schema { key, .. }
            | FileError::Invalid { key, .. }
            | FileError::Expr { key, .. }
            | FileError::Table { key, .. }
            | FileError::Pose { key, .. } => Some(key),
            _ => None,
        }
    }
}

/// The edit distance between two words: insertions, deletions, substitutions and
/// transpositions of neighbours each count 1 (optimal string alignment, on characters).
pub(crate) fn distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let w = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * w];
    for i in 0..=a.len() {
        d[i * w] = i;
    }
    for (j, x) in d.iter_mut().take(w).enumerate() {
        *x = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[(i - 1) * w + j] + 1)
                .min(d[i * w + j - 1] + 1)
                .min(d[(i - 1) * w + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[(i - 2) * w + j - 2] + 1);
            }
            d[i * w + j] = v;
        }
    }
    d[a.len() * w + b.len()]
}

/// The candidate nearest to `word`, when it is near enough to be a likely misspelling
/// (at most a third of its letters differ, and at least 1).
pub(crate) fn nearest<'a>(word: &str, candidates: &[&'a str]) -> Option<&'a str> {
    let limit = (word.chars().count() / 3).max(1);
    candidates
        .iter()
        .map(|c| (distance(word, c), *c))
        .filter(|(d, _)| *d <= limit)
        .min_by_key(|(d, _)| *d)
        .map(|(_, c)| c)
}

/// `; did you mean 'x'?` for the nearest candidate, then the full list of choices.
pub(crate) fn choices(word: &str, candidates: &[&str]) -> String {
    let list = if candidates.is_empty() {
        "(none)".to_string()
    } else {
        candidates
            .iter()
            .map(|c| format!("'{c}'"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    match nearest(word, candidates) {
        Some(n) => format!("did you mean '{n}'? (valid: {list})"),
        None => format!("valid: {list}"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_key_is_found_and_far_ones_are_not() {
        let keys = ["fix_initial", "fix_final", "rate_source"];
        assert_eq!(nearest("fix_intial", &keys), Some("fix_initial"));
        assert_eq!(nearest("rate_sorce", &keys), Some("rate_source"));
        assert_eq!(nearest("colour", &keys), None);
        assert_eq!(nearest("valeu", &["value", "lower"]), Some("value"));
        assert_eq!(distance("kitten", "sitting"), 3);
        assert_eq!(distance("ab", "ba"), 1);
    }
}
