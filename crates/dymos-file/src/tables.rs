//! `[tables.NAME]`: structured-grid data read from a CSV file (relative to the problem
//! file) into an interpolation table that expressions call as `NAME(x, y, ..)`.
//!
//! Two layouts are read. *Long*: one column per input and one for the output, one row per
//! grid point, every combination of the inputs' values present once. *Wide* (two inputs):
//! the first input is the first column, and the other columns are headed `NAME=value` for
//! the second input `NAME` (`h_ft,M=0,M=0.2,...`); `output` then only names the values.

use crate::error::{FileError, choices};
use crate::parse::Parsed;
use crate::path;
use crate::schema::{TableMethod, TableSpec};
use dymos_components::interp::Method;
use dymos_expr::Table;
use std::path::Path;

/// Every table of the file, by name, in file order.
pub(crate) fn load(p: &Parsed, dir: &Path) -> Result<Vec<(String, Table)>, FileError> {
    let mut out = Vec::new();
    for (name, t) in p.spec.tables.iter() {
        let fail = |key: &str, message: String| {
            let at = path!["tables", name, key];
            FileError::Table {
                at: p.at(&at),
                key: p.key(&at),
                message,
            }
        };
        let file = dir.join(&t.file);
        let text = std::fs::read_to_string(&file)
            .map_err(|e| fail("file", format!("cannot read {}: {e}", file.display())))?;
        let table = read(&file.display().to_string(), &text, t).map_err(|(key, m)| fail(key, m))?;
        out.push((name.clone(), table));
    }
    Ok(out)
}

/// The interpolation of a table's method.
fn method(m: Option<TableMethod>) -> Method {
    match m {
        Some(TableMethod::Linear) => Method::Linear,
        Some(TableMethod::NaturalCubic) => Method::NaturalCubic,
        Some(TableMethod::Akima) => Method::Akima,
        Some(TableMethod::Cubic) | None => Method::Cubic,
    }
}

/// The table from the CSV text of `file`; an error names the key it is about (`file`,
/// `inputs` or `output`). The columns the spec names are checked here, against the header,
/// so that the error points at the key; the reading itself (rows, numbers, a full grid) is
/// the expression crate's, the one reader of table CSVs.
fn read(file: &str, text: &str, t: &TableSpec) -> Result<Table, (&'static str, String)> {
    if t.inputs.is_empty() {
        return Err((
            "inputs",
            "the table has no inputs; name at least one input column".into(),
        ));
    }
    let header: Vec<&str> = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty() && !l.starts_with('#'))
        .map(|l| l.split(',').map(str::trim).collect())
        .unwrap_or_default();
    let col = |name: &str| header.iter().position(|c| *c == name);
    let wide_prefix = t.inputs.get(1).map(|n| format!("{n}="));
    let wide = t.inputs.len() == 2
        && col(&t.inputs[0]).is_some()
        && col(&t.inputs[1]).is_none()
        && wide_prefix
            .as_ref()
            .is_some_and(|p| header.iter().skip(1).any(|c| c.starts_with(p.as_str())));
    let from_expr = |e: dymos_expr::ExprError| ("file", format!("{file}: {e}"));
    if wide {
        if col(&t.inputs[0]) != Some(0) {
            return Err((
                "inputs",
                format!(
                    "{file}: in the wide layout the first column holds the first input '{}'; \
                     move it to the first column",
                    t.inputs[0]
                ),
            ));
        }
        return Table::from_csv_wide_text(file, text, method(t.method)).map_err(from_expr);
    }
    for (k, name) in t
        .inputs
        .iter()
        .chain(std::iter::once(&t.output))
        .enumerate()
    {
        if col(name).is_none() {
            let key = if k < t.inputs.len() {
                "inputs"
            } else {
                "output"
            };
            return Err((
                key,
                format!("{file}: has no column '{name}'; {}", choices(name, &header)),
            ));
        }
    }
    let inputs: Vec<&str> = t.inputs.iter().map(String::as_str).collect();
    Table::from_csv_text(file, text, &inputs, &t.output, method(t.method)).map_err(from_expr)
}
