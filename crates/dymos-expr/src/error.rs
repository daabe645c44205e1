//! Errors that point at the text: [`ExprError`] at build, [`EvalError`] at evaluation.

use std::fmt;

/// Why an expression (or a table file) was refused, with the place in the text.
///
/// `line` and `column` are 1-based and count characters; `Display` gives
/// `line L, column C: <what is wrong>` and, when the expression belongs to a named output of
/// a [`ProgramBuilder`](crate::ProgramBuilder), the output it is in.
#[derive(Debug, Clone, PartialEq)]
pub struct ExprError {
    /// Line of the offending text (1-based).
    pub line: usize,
    /// Column of the offending text (1-based, in characters).
    pub column: usize,
    /// What is wrong.
    pub kind: ExprErrorKind,
    /// The output whose expression holds the mistake, when there is one.
    pub output: Option<String>,
}

/// What is wrong with an expression.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum ExprErrorKind {
    /// A name that is no input, output, constant, table or function.
    UnknownName {
        /// The name as written.
        name: String,
        /// The nearest known names (edit distance), nearest first.
        suggestions: Vec<String>,
    },
    /// The text does not follow the grammar.
    Syntax {
        /// What was found there.
        found: String,
        /// What the grammar allows there.
        expected: String,
    },
    /// A function or table called with the wrong number of arguments.
    Arity {
        /// The function or table.
        function: String,
        /// How many it takes (`"2"`, `"1 or more"`).
        expected: String,
        /// How many were given.
        got: usize,
    },
    /// Two outputs of one name.
    DuplicateOutput {
        /// The name.
        name: String,
    },
    /// A name declared twice (as input, constant, table or output).
    DuplicateName {
        /// The name.
        name: String,
        /// What it already is (`"an input"`, `"a constant"`, ...).
        first: String,
    },
    /// An output whose expression reads the output itself.
    ReadsItself {
        /// The output.
        name: String,
    },
    /// An output whose expression reads an output defined after it (outputs are evaluated
    /// in order).
    ReadsLaterOutput {
        /// The later output read.
        name: String,
    },
    /// `r[k]` with `k` past the end of `r`.
    IndexOutOfRange {
        /// The vector input.
        name: String,
        /// The index written.
        index: usize,
        /// The vector's size.
        size: usize,
    },
    /// `x[k]` of a scalar.
    NotAVector {
        /// The name.
        name: String,
    },
    /// A vector input read without an index.
    MissingIndex {
        /// The vector input.
        name: String,
        /// Its size.
        size: usize,
    },
    /// `x(..)` of a name that is no function or table.
    NotAFunction {
        /// The name.
        name: String,
    },
    /// A function or table used as a value (`sin + 1`).
    NotAValue {
        /// The function.
        name: String,
    },
    /// Units that do not parse.
    BadUnits {
        /// The variable.
        name: String,
        /// The units as written.
        units: String,
        /// Why they do not parse.
        reason: String,
    },
    /// A table file that cannot be used (line and column are the file's row and column).
    Table {
        /// The file.
        path: String,
        /// What is wrong and how to fix it.
        message: String,
    },
}

impl ExprError {
    /// An error at byte offset `at` of `src`.
    pub(crate) fn at(src: &str, at: usize, kind: ExprErrorKind) -> Self {
        let (line, column) = line_col(src, at);
        ExprError {
            line,
            column,
            kind,
            output: None,
        }
    }

    /// Name the output whose expression this error is in.
    pub(crate) fn in_output(mut self, name: &str) -> Self {
        self.output = Some(name.to_string());
        self
    }
}

/// 1-based line and column (in characters) of byte offset `at` in `src`.
pub(crate) fn line_col(src: &str, at: usize) -> (usize, usize) {
    let at = at.min(src.len());
    let before = &src[..at];
    let line = before.matches('\n').count() + 1;
    let start = before.rfind('\n').map_or(0, |p| p + 1);
    (line, before[start..].chars().count() + 1)
}

impl fmt::Display for ExprErrorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        use ExprErrorKind::*;
        match self {
            UnknownName { name, suggestions } => {
                write!(f, "unknown name '{name}'")?;
                match suggestions.as_slice() {
                    [] => Ok(()),
                    [one] => write!(f, "; did you mean '{one}'?"),
                    many => {
                        let l: Vec<String> = many.iter().map(|s| format!("'{s}'")).collect();
                        write!(f, "; did you mean one of {}?", l.join(", "))
                    }
                }
            }
            Syntax { found, expected } => write!(f, "expected {expected}, found {found}"),
            Arity {
                function,
                expected,
                got,
            } => write!(
                f,
                "'{function}' takes {expected} argument{}, but {got} {} given",
                if expected == "1" { "" } else { "s" },
                if *got == 1 { "was" } else { "were" }
            ),
            DuplicateOutput { name } => write!(
                f,
                "output '{name}' is defined twice; give each output one expression"
            ),
            DuplicateName { name, first } => write!(
                f,
                "'{name}' is declared twice (it is already {first}); use another name"
            ),
            ReadsItself { name } => write!(
                f,
                "output '{name}' reads itself; an output is computed from inputs and earlier outputs"
            ),
            ReadsLaterOutput { name } => write!(
                f,
                "'{name}' is an output defined later; outputs are evaluated in order, so move \
                 '{name}' before this one"
            ),
            IndexOutOfRange { name, index, size } => write!(
                f,
                "index {index} is out of range for '{name}', which has {size} entries (indices 0 to {})",
                size.saturating_sub(1)
            ),
            NotAVector { name } => write!(f, "'{name}' is a scalar and cannot be indexed"),
            MissingIndex { name, size } => write!(
                f,
                "'{name}' is a vector of {size} entries; read one entry as {name}[0]"
            ),
            NotAFunction { name } => write!(f, "'{name}' is not a function or table"),
            NotAValue { name } => write!(
                f,
                "'{name}' is a function; call it with its arguments, as {name}(x)"
            ),
            BadUnits {
                name,
                units,
                reason,
            } => write!(f, "the units '{units}' of '{name}' do not parse: {reason}"),
            Table { path, message } => write!(f, "table '{path}': {message}"),
        }
    }
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "line {}, column {}: {}",
            self.line, self.column, self.kind
        )?;
        if let Some(o) = &self.output {
            write!(f, " (in the expression of '{o}')")?;
        }
        Ok(())
    }
}

impl std::error::Error for ExprError {}

/// An evaluation that gave NaN or infinity in an output, naming the output, its expression
/// and the operation where the first non-finite value appeared.
#[derive(Debug, Clone, PartialEq)]
pub struct EvalError {
    /// The output that is not finite.
    pub output: String,
    /// Its expression as written.
    pub expr: String,
    /// The sub-expression (as written) whose value was the first non-finite one.
    pub op: String,
    /// That value (NaN or an infinity).
    pub value: f64,
}

impl fmt::Display for EvalError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "output '{}' = '{}' is not finite: '{}' gave {}",
            self.output, self.expr, self.op, self.value
        )
    }
}

impl std::error::Error for EvalError {}

/// Levenshtein distance (in characters).
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur[j + 1] = sub.min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The known names nearest to `name` (at most three, within an edit distance that grows
/// with the name's length), nearest first.
pub(crate) fn suggest<'a>(name: &str, known: impl Iterator<Item = &'a str>) -> Vec<String> {
    let limit = (name.chars().count() / 3).clamp(1, 3);
    let mut c: Vec<(usize, &str)> = known
        .map(|k| (distance(name, k), k))
        .filter(|(d, _)| *d <= limit)
        .collect();
    c.sort();
    c.dedup_by(|a, b| a.1 == b.1);
    c.into_iter().take(3).map(|(_, k)| k.to_string()).collect()
}
