//! Positions in a problem file: the spanned TOML tree of the text, a key path's span
//! (for errors found after parsing), the key path at a byte offset (for the parser's
//! own errors, which give a span but no key), and byte offsets as line and column.

use std::ops::Range;
use toml::de::{DeTable, DeValue};

/// One step of a key path: a table key or an array index.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) enum Seg {
    /// A key of a table.
    Key(String),
    /// An element of an array.
    Index(usize),
}

/// A key path in the file's own structure (`phase`, 0, `states`, `x`).
pub(crate) type KeyPath = Vec<Seg>;

/// Build a key path from keys (`"phase"`) and indices.
#[macro_export]
#[doc(hidden)]
macro_rules! path {
    ($($s:expr),* $(,)?) => { vec![$($crate::locate::IntoSeg::into_seg($s)),*] };
}

/// What [`path!`] accepts as a step.
pub(crate) trait IntoSeg {
    /// The step.
    fn into_seg(self) -> Seg;
}
impl IntoSeg for &str {
    fn into_seg(self) -> Seg {
        Seg::Key(self.to_string())
    }
}
impl IntoSeg for &String {
    fn into_seg(self) -> Seg {
        Seg::Key(self.clone())
    }
}
impl IntoSeg for String {
    fn into_seg(self) -> Seg {
        Seg::Key(self)
    }
}
impl IntoSeg for usize {
    fn into_seg(self) -> Seg {
        Seg::Index(self)
    }
}

/// A file's text, whose spanned TOML tree is parsed again whenever an error needs a
/// position (errors are rare; the tree borrows the text).
pub(crate) struct Locator {
    text: String,
}

impl Locator {
    /// The locator of `text`.
    pub(crate) fn new(text: &str) -> Self {
        Locator {
            text: text.to_string(),
        }
    }

    /// The text.
    pub(crate) fn text(&self) -> &str {
        &self.text
    }

    /// The 1-based line and column (in characters) of byte `offset`.
    pub(crate) fn line_col(&self, offset: usize) -> (usize, usize) {
        let mut at = offset.min(self.text.len());
        while !self.text.is_char_boundary(at) {
            at -= 1;
        }
        let before = &self.text[..at];
        let line = before.matches('\n').count() + 1;
        let start = before.rfind('\n').map_or(0, |i| i + 1);
        (line, before[start..].chars().count() + 1)
    }

    /// The span of the value at `path`, or of the nearest ancestor that exists (a missing
    /// key is reported where its table is). For a key, `key_span` asks for the key itself.
    pub(crate) fn span_of(&self, path: &[Seg], key_span: bool) -> Option<Range<usize>> {
        let root = DeTable::parse(&self.text).ok()?;
        let mut best = root.span();
        let mut table: Option<&DeTable> = Some(root.get_ref());
        let mut value: Option<&DeValue> = None;
        for (k, seg) in path.iter().enumerate() {
            let last = k + 1 == path.len();
            let next = match (seg, table, value) {
                (Seg::Key(name), Some(t), _) => {
                    t.iter()
                        .find(|(kk, _)| kk.get_ref() == name)
                        .map(|(kk, v)| {
                            if last && key_span {
                                best = kk.span();
                            } else {
                                best = v.span();
                            }
                            v
                        })
                }
                (Seg::Index(i), _, Some(DeValue::Array(a))) => a.get(*i).inspect(|v| {
                    best = v.span();
                }),
                _ => None,
            };
            let Some(v) = next else { break };
            value = Some(v.get_ref());
            table = match v.get_ref() {
                DeValue::Table(t) => Some(t),
                _ => None,
            };
        }
        Some(best)
    }

    /// The key path of the innermost key or value whose span holds `offset`.
    pub(crate) fn path_at(&self, offset: usize) -> KeyPath {
        let mut best: (usize, KeyPath) = (usize::MAX, Vec::new());
        if let Ok(root) = DeTable::parse(&self.text) {
            walk_table(root.get_ref(), &mut Vec::new(), offset, &mut best);
        }
        best.1
    }
}

/// Visit every key and value below `t`, keeping the smallest span that holds `offset`.
fn walk_table(t: &DeTable, path: &mut KeyPath, offset: usize, best: &mut (usize, KeyPath)) {
    for (k, v) in t.iter() {
        path.push(Seg::Key(k.get_ref().to_string()));
        for span in [k.span(), v.span()] {
            if span.contains(&offset) && span.len() < best.0 {
                *best = (span.len(), path.clone());
            }
        }
        walk_value(v.get_ref(), path, offset, best);
        path.pop();
    }
}

fn walk_value(v: &DeValue, path: &mut KeyPath, offset: usize, best: &mut (usize, KeyPath)) {
    match v {
        DeValue::Table(t) => walk_table(t, path, offset, best),
        DeValue::Array(a) => {
            for (i, e) in a.iter().enumerate() {
                path.push(Seg::Index(i));
                let span = e.span();
                if span.contains(&offset) && span.len() < best.0 {
                    *best = (span.len(), path.clone());
                }
                walk_value(e.get_ref(), path, offset, best);
                path.pop();
            }
        }
        _ => {}
    }
}
