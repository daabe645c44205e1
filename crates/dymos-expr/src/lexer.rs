//! Tokens of the expression language, each with its byte span in the source.

use crate::error::{ExprError, ExprErrorKind};

/// One token.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Tok {
    /// A numeric literal.
    Num(f64),
    /// A name (letters, digits, `_`, not starting with a digit).
    Ident(String),
    /// `+`
    Plus,
    /// `-`
    Minus,
    /// `*`
    Star,
    /// `/`
    Slash,
    /// `^` or `**`
    Pow,
    /// `(`
    LParen,
    /// `)`
    RParen,
    /// `[`
    LBracket,
    /// `]`
    RBracket,
    /// `,`
    Comma,
    /// A comparison.
    Cmp(CmpOp),
    /// The end of the text.
    End,
}

/// A comparison operator (`where`'s conditions).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub(crate) enum CmpOp {
    Lt,
    Le,
    Gt,
    Ge,
    Eq,
    Ne,
}

impl CmpOp {
    pub(crate) fn apply(self, a: f64, b: f64) -> bool {
        match self {
            CmpOp::Lt => a < b,
            CmpOp::Le => a <= b,
            CmpOp::Gt => a > b,
            CmpOp::Ge => a >= b,
            CmpOp::Eq => a == b,
            CmpOp::Ne => a != b,
        }
    }
}

impl Tok {
    /// How an error message names the token.
    pub(crate) fn describe(&self) -> String {
        match self {
            Tok::Num(v) => format!("the number {v}"),
            Tok::Ident(s) => format!("the name '{s}'"),
            Tok::Plus => "'+'".into(),
            Tok::Minus => "'-'".into(),
            Tok::Star => "'*'".into(),
            Tok::Slash => "'/'".into(),
            Tok::Pow => "'^'".into(),
            Tok::LParen => "'('".into(),
            Tok::RParen => "')'".into(),
            Tok::LBracket => "'['".into(),
            Tok::RBracket => "']'".into(),
            Tok::Comma => "','".into(),
            Tok::Cmp(c) => format!("'{}'", cmp_text(*c)),
            Tok::End => "the end of the expression".into(),
        }
    }
}

pub(crate) fn cmp_text(c: CmpOp) -> &'static str {
    match c {
        CmpOp::Lt => "<",
        CmpOp::Le => "<=",
        CmpOp::Gt => ">",
        CmpOp::Ge => ">=",
        CmpOp::Eq => "==",
        CmpOp::Ne => "!=",
    }
}

/// A token and its byte range in the source.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Token {
    pub tok: Tok,
    pub start: usize,
    pub end: usize,
}

/// Split `src` into tokens, ending with [`Tok::End`].
pub(crate) fn lex(src: &str) -> Result<Vec<Token>, ExprError> {
    let b = src.as_bytes();
    let mut out = Vec::new();
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        if c.is_ascii_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        let two = |s: &[u8]| b.get(i..i + 2) == Some(s);
        let (tok, len) = match c {
            b'0'..=b'9' | b'.' => {
                let (v, len) = number(src, i)?;
                (Tok::Num(v), len)
            }
            b'a'..=b'z' | b'A'..=b'Z' | b'_' => {
                let mut j = i;
                while j < b.len() && (b[j].is_ascii_alphanumeric() || b[j] == b'_') {
                    j += 1;
                }
                (Tok::Ident(src[i..j].to_string()), j - i)
            }
            b'*' if two(b"**") => (Tok::Pow, 2),
            b'<' if two(b"<=") => (Tok::Cmp(CmpOp::Le), 2),
            b'>' if two(b">=") => (Tok::Cmp(CmpOp::Ge), 2),
            b'=' if two(b"==") => (Tok::Cmp(CmpOp::Eq), 2),
            b'!' if two(b"!=") => (Tok::Cmp(CmpOp::Ne), 2),
            b'+' => (Tok::Plus, 1),
            b'-' => (Tok::Minus, 1),
            b'*' => (Tok::Star, 1),
            b'/' => (Tok::Slash, 1),
            b'^' => (Tok::Pow, 1),
            b'(' => (Tok::LParen, 1),
            b')' => (Tok::RParen, 1),
            b'[' => (Tok::LBracket, 1),
            b']' => (Tok::RBracket, 1),
            b',' => (Tok::Comma, 1),
            b'<' => (Tok::Cmp(CmpOp::Lt), 1),
            b'>' => (Tok::Cmp(CmpOp::Gt), 1),
            _ => {
                let ch = src[i..].chars().next().unwrap_or('?');
                let hint = match ch {
                    '=' => "; a comparison is written '=='",
                    '!' => "; 'not equal' is written '!='",
                    _ => "",
                };
                return Err(ExprError::at(
                    src,
                    i,
                    ExprErrorKind::Syntax {
                        found: format!("the character '{ch}'"),
                        expected: format!("a number, a name, an operator or a parenthesis{hint}"),
                    },
                ));
            }
        };
        i += len;
        out.push(Token { tok, start, end: i });
    }
    out.push(Token {
        tok: Tok::End,
        start: b.len(),
        end: b.len(),
    });
    Ok(out)
}

/// A literal at `i`: digits, an optional fraction, an optional exponent (`1e-3`, `2.5E+4`).
fn number(src: &str, i: usize) -> Result<(f64, usize), ExprError> {
    let b = src.as_bytes();
    let mut j = i;
    let digits = |j: &mut usize| {
        let s = *j;
        while *j < b.len() && b[*j].is_ascii_digit() {
            *j += 1;
        }
        *j - s
    };
    let mut n = digits(&mut j);
    if j < b.len() && b[j] == b'.' {
        j += 1;
        n += digits(&mut j);
    }
    let bad = |at: usize, expected: &str| {
        let found = src[at..]
            .chars()
            .next()
            .map_or("the end of the expression".to_string(), |c| {
                format!("'{c}'")
            });
        ExprError::at(
            src,
            at,
            ExprErrorKind::Syntax {
                found,
                expected: expected.to_string(),
            },
        )
    };
    if n == 0 {
        return Err(bad(i, "a number"));
    }
    if j < b.len() && (b[j] == b'e' || b[j] == b'E') {
        let mut k = j + 1;
        if k < b.len() && (b[k] == b'+' || b[k] == b'-') {
            k += 1;
        }
        if digits(&mut k) == 0 {
            return Err(bad(k, "the digits of an exponent (as in 1e-3)"));
        }
        j = k;
    }
    if j < b.len() && (b[j].is_ascii_alphabetic() || b[j] == b'_' || b[j] == b'.') {
        return Err(bad(j, "an operator after the number"));
    }
    let v: f64 = src[i..j].parse().map_err(|_| bad(i, "a number"))?;
    Ok((v, j - i))
}
