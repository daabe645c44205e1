//! Reading a problem file: the TOML syntax, the schema (unknown keys, types, choices,
//! missing keys) with the parser's span turned into a line, a column and a key path, and
//! the `--set KEY=VALUE` overrides applied before the schema is checked again.

use crate::error::{FileError, Location, choices};
use crate::locate::{KeyPath, Locator, Seg};
use crate::schema::FileSpec;
use serde::Deserialize;

/// A parsed file: its text's locator, the schema's view, and where overrides apply.
pub(crate) struct Parsed {
    pub file: String,
    pub loc: Locator,
    pub spec: FileSpec,
    /// Each override's key path (in the file's structure) and its assignment text.
    pub sets: Vec<(KeyPath, String)>,
    /// The phases' names, in order (for key paths like `phases.ascent.segments`).
    pub phase_names: Vec<String>,
    /// The file's values after the overrides (for checks over every value).
    pub tree: toml::Value,
}

impl Parsed {
    /// The location of `path`: the override that set it, else its span in the file.
    pub(crate) fn at(&self, path: &[Seg]) -> Location {
        self.at_span(path, false)
    }

    /// Like [`at`](Self::at); `key_span` points at the key rather than its value.
    pub(crate) fn at_span(&self, path: &[Seg], key_span: bool) -> Location {
        if let Some((_, a)) = self.sets.iter().find(|(p, _)| path.starts_with(p)) {
            return Location {
                file: self.file.clone(),
                line: 0,
                column: 0,
                set: Some(a.clone()),
            };
        }
        let off = self.loc.span_of(path, key_span).map_or(0, |s| s.start);
        location(&self.file, &self.loc, off)
    }

    /// The key path as a user writes it: `phases.ascent.states.h.fix_final`.
    pub(crate) fn key(&self, path: &[Seg]) -> String {
        display_path(path, &self.phase_names)
    }
}

/// The location of byte `offset` of the file.
pub(crate) fn location(file: &str, loc: &Locator, offset: usize) -> Location {
    let (line, column) = loc.line_col(offset);
    Location {
        file: file.to_string(),
        line,
        column,
        set: None,
    }
}

/// `phase`, 0, `states` -> `phases.<name of phase 0>.states`; other arrays as `[i]`.
pub(crate) fn display_path(path: &[Seg], phases: &[String]) -> String {
    let mut out = String::new();
    let mut k = 0;
    while k < path.len() {
        match (&path[k], path.get(k + 1)) {
            (Seg::Key(p), Some(Seg::Index(i))) if k == 0 && p == "phase" => {
                let name = phases.get(*i).filter(|n| !n.is_empty());
                match name {
                    Some(n) => out += &format!("phases.{n}"),
                    None => out += &format!("phase[{i}]"),
                }
                k += 2;
                continue;
            }
            (Seg::Key(s), _) => {
                if !out.is_empty() {
                    out.push('.');
                }
                out += s;
            }
            (Seg::Index(i), _) => out += &format!("[{i}]"),
        }
        k += 1;
    }
    if out.is_empty() {
        "(top level)".into()
    } else {
        out
    }
}

/// Parse `text` (the contents of `file`), apply `sets`, and check the schema.
pub(crate) fn parse(text: &str, file: &str, sets: &[String]) -> Result<Parsed, FileError> {
    let loc = Locator::new(text);
    let table: toml::Table = match toml::from_str(text) {
        Ok(t) => t,
        Err(e) => {
            let off = e.span().map_or(0, |s| s.start);
            return Err(FileError::Syntax {
                at: location(file, &loc, off),
                message: e.message().trim().to_string(),
            });
        }
    };
    let phase_names = phase_names_of(&table);
    let spec: FileSpec = match toml::from_str(text) {
        Ok(s) => s,
        Err(e) => return Err(schema_error(&e, file, &loc, &phase_names)),
    };
    if sets.is_empty() {
        return Ok(Parsed {
            file: file.into(),
            loc,
            spec,
            sets: Vec::new(),
            phase_names,
            tree: toml::Value::Table(table),
        });
    }
    let mut tree = table;
    let mut paths = Vec::new();
    let mut spec = spec;
    for a in sets {
        let bad = |message: String| FileError::Override {
            file: file.into(),
            assignment: a.clone(),
            message,
        };
        let (key, value) = a.split_once('=').ok_or_else(|| {
            bad("expected KEY=VALUE, e.g. --set phases.phase0.segments=40".into())
        })?;
        let path = set_path(key.trim(), &tree).map_err(bad)?;
        assign(&mut tree, &path, parse_value(value.trim())).map_err(bad)?;
        spec = FileSpec::deserialize(toml::Value::Table(tree.clone()))
            .map_err(|e| bad(improve(e.message())))?;
        paths.push((path, a.clone()));
    }
    Ok(Parsed {
        file: file.into(),
        loc,
        spec,
        sets: paths,
        phase_names: phase_names_of(&tree),
        tree: toml::Value::Table(tree),
    })
}

fn phase_names_of(t: &toml::Table) -> Vec<String> {
    match t.get("phase") {
        Some(toml::Value::Array(a)) => a
            .iter()
            .map(|p| {
                p.get("name")
                    .and_then(|n| n.as_str())
                    .unwrap_or("")
                    .to_string()
            })
            .collect(),
        _ => Vec::new(),
    }
}

/// The parser's schema error with a line, a column, the key path and a better message.
fn schema_error(e: &toml::de::Error, file: &str, loc: &Locator, phases: &[String]) -> FileError {
    let off = e.span().map_or(0, |s| s.start);
    let mut path = loc.path_at(off);
    let msg = e.message().trim();
    // A missing key is reported at its table: name the key in the path.
    if let Some(field) = backticked(msg)
        .first()
        .filter(|_| msg.starts_with("missing field"))
    {
        path.push(Seg::Key(field.clone()));
    }
    FileError::Schema {
        at: location(file, loc, off),
        key: display_path(&path, phases),
        message: improve(msg),
    }
}

/// The words in backticks of a serde message.
fn backticked(msg: &str) -> Vec<String> {
    msg.split('`')
        .enumerate()
        .filter(|(i, _)| i % 2 == 1)
        .map(|(_, s)| s.to_string())
        .collect()
}

/// serde's message in the file's words: an unknown key or choice with the nearest valid
/// one, a missing key as required, `usize` as a whole number.
pub(crate) fn improve(msg: &str) -> String {
    let words = backticked(msg);
    if let Some(word) = words.first() {
        let rest: Vec<&str> = words[1..].iter().map(String::as_str).collect();
        if msg.starts_with("unknown field") {
            return format!("unknown key '{word}'; {}", choices(word, &rest));
        }
        if msg.starts_with("unknown variant") {
            return format!("unknown choice '{word}'; {}", choices(word, &rest));
        }
        if msg.starts_with("missing field") {
            return format!("missing key '{word}', which is required here");
        }
    }
    msg.replace("expected usize", "expected a whole number, 0 or more")
        .replace("expected u64", "expected a whole number, 0 or more")
        .replace("expected i32", "expected a whole number")
}

/// The file-structure path of an override key: `phases.NAME` is the phase of that name;
/// a number steps into an array.
fn set_path(key: &str, tree: &toml::Table) -> Result<KeyPath, String> {
    if key.is_empty() {
        return Err("the key is empty; give a key path such as phases.phase0.segments".into());
    }
    let parts: Vec<&str> = key.split('.').collect();
    if parts.iter().any(|p| p.is_empty()) {
        return Err(format!("key '{key}' has an empty part"));
    }
    let mut path = Vec::new();
    let mut k = 0;
    if parts[0] == "phases" {
        let Some(name) = parts.get(1) else {
            return Err("phases needs a phase name: phases.NAME.KEY".into());
        };
        let names = phase_names_of(tree);
        let Some(i) = names.iter().position(|n| n == name) else {
            let known: Vec<&str> = names.iter().map(String::as_str).collect();
            return Err(format!(
                "no phase named '{name}'; {}",
                choices(name, &known)
            ));
        };
        path.push(Seg::Key("phase".into()));
        path.push(Seg::Index(i));
        k = 2;
    }
    for p in &parts[k..] {
        match p.parse::<usize>() {
            Ok(i) => path.push(Seg::Index(i)),
            Err(_) => path.push(Seg::Key(p.to_string())),
        }
    }
    Ok(path)
}

/// A value as TOML (`40`, `1e-6`, `true`, `[0, 10]`, `"radau"`), else the plain string.
fn parse_value(v: &str) -> toml::Value {
    toml::from_str::<toml::Table>(&format!("v = {v}"))
        .ok()
        .and_then(|mut t| t.remove("v"))
        .unwrap_or_else(|| toml::Value::String(v.to_string()))
}

/// Put `value` at `path`, creating missing tables on the way.
fn assign(tree: &mut toml::Table, path: &[Seg], value: toml::Value) -> Result<(), String> {
    let Some((last, steps)) = path.split_last() else {
        return Err("the key is empty".into());
    };
    let mut here = toml::Value::Table(std::mem::take(tree));
    let r = put(&mut here, steps, last, value);
    if let toml::Value::Table(t) = here {
        *tree = t;
    }
    r
}

fn put(
    here: &mut toml::Value,
    steps: &[Seg],
    last: &Seg,
    value: toml::Value,
) -> Result<(), String> {
    let Some((first, rest)) = steps.split_first() else {
        return match (here, last) {
            (toml::Value::Table(t), Seg::Key(k)) => {
                t.insert(k.clone(), value);
                Ok(())
            }
            (toml::Value::Array(a), Seg::Index(i)) if *i < a.len() => {
                a[*i] = value;
                Ok(())
            }
            (toml::Value::Array(a), Seg::Index(i)) => Err(format!(
                "index {i} is past the end of an array of {} entries",
                a.len()
            )),
            (v, _) => Err(format!("cannot set a key inside a {}", v.type_str())),
        };
    };
    let next = match (here, first) {
        (toml::Value::Table(t), Seg::Key(k)) => t
            .entry(k.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new())),
        (toml::Value::Array(a), Seg::Index(i)) => {
            let n = a.len();
            a.get_mut(*i)
                .ok_or_else(|| format!("index {i} is past the end of an array of {n} entries"))?
        }
        (v, _) => return Err(format!("cannot step into a {}", v.type_str())),
    };
    put(next, rest, last, value)
}
