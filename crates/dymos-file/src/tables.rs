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
use dymos_components::interp::{GridInterp, Method};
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
        let grid =
            grid(&text, t).map_err(|(key, m)| fail(key, format!("{}: {m}", file.display())))?;
        out.push((name.clone(), Table::new(grid)));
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

/// The rows of a CSV text: its header and its numbers (blank lines skipped).
fn rows(text: &str) -> Result<(Vec<String>, Vec<Vec<f64>>), String> {
    let mut lines = text
        .lines()
        .enumerate()
        .filter(|(_, l)| !l.trim().is_empty());
    let Some((_, header)) = lines.next() else {
        return Err("the file is empty; give a header row and data rows".into());
    };
    let header: Vec<String> = header.split(',').map(|c| c.trim().to_string()).collect();
    let mut data = Vec::new();
    for (k, line) in lines {
        let cells: Vec<&str> = line.split(',').map(str::trim).collect();
        if cells.len() != header.len() {
            return Err(format!(
                "line {} has {} cells but the header has {}",
                k + 1,
                cells.len(),
                header.len()
            ));
        }
        let mut row = Vec::with_capacity(cells.len());
        for (c, cell) in cells.iter().enumerate() {
            let v: f64 = cell.parse().map_err(|_| {
                format!(
                    "line {}, column {} ('{}'): '{cell}' is not a number",
                    k + 1,
                    c + 1,
                    header[c]
                )
            })?;
            if !v.is_finite() {
                return Err(format!(
                    "line {}, column {}: '{cell}' is not finite",
                    k + 1,
                    c + 1
                ));
            }
            row.push(v);
        }
        data.push(row);
    }
    if data.is_empty() {
        return Err("the file has a header but no data rows".into());
    }
    Ok((header, data))
}

/// The sorted distinct values of a column.
fn axis(values: impl Iterator<Item = f64>) -> Vec<f64> {
    let mut v: Vec<f64> = values.collect();
    v.sort_by(f64::total_cmp);
    v.dedup();
    v
}

/// The table's grid from the CSV text; an error names the key it is about (`file`,
/// `inputs` or `output`).
fn grid(text: &str, t: &TableSpec) -> Result<GridInterp, (&'static str, String)> {
    let (header, data) = rows(text).map_err(|m| ("file", m))?;
    let cols: Vec<&str> = header.iter().map(String::as_str).collect();
    if t.inputs.is_empty() {
        return Err((
            "inputs",
            "the table has no inputs; name at least one input column".into(),
        ));
    }
    let col = |name: &str| cols.iter().position(|c| *c == name);
    let wide_prefix = t.inputs.get(1).map(|n| format!("{n}="));
    let wide = t.inputs.len() == 2
        && col(&t.inputs[0]).is_some()
        && col(&t.inputs[1]).is_none()
        && wide_prefix
            .as_ref()
            .is_some_and(|p| cols.iter().skip(1).any(|c| c.starts_with(p.as_str())));
    let g = if wide {
        let p = wide_prefix.unwrap_or_default();
        wide_grid(&cols, &data, &t.inputs[0], &p, method(t.method)).map_err(|m| ("file", m))?
    } else {
        let mut idx = Vec::new();
        for (k, name) in t
            .inputs
            .iter()
            .chain(std::iter::once(&t.output))
            .enumerate()
        {
            match col(name) {
                Some(i) => idx.push(i),
                None => {
                    let key = if k < t.inputs.len() {
                        "inputs"
                    } else {
                        "output"
                    };
                    let m = format!("has no column '{name}'; {}", choices(name, &cols));
                    return Err((key, m));
                }
            }
        }
        long_grid(&data, &idx, method(t.method)).map_err(|m| ("file", m))?
    };
    Ok(g)
}

/// A grid from one row per point: columns `idx` (inputs, then the output).
fn long_grid(data: &[Vec<f64>], idx: &[usize], m: Method) -> Result<GridInterp, String> {
    let (inputs, out) = idx.split_at(idx.len() - 1);
    let axes: Vec<Vec<f64>> = inputs
        .iter()
        .map(|&c| axis(data.iter().map(|r| r[c])))
        .collect();
    let total: usize = axes.iter().map(Vec::len).product();
    if total != data.len() {
        return Err(format!(
            "is not a structured grid: the inputs take {} distinct value combinations ({}) but there are {} rows; give every combination once",
            total,
            axes.iter()
                .map(|a| a.len().to_string())
                .collect::<Vec<_>>()
                .join(" x "),
            data.len()
        ));
    }
    let mut values = vec![f64::NAN; total];
    for r in data {
        let mut flat = 0;
        for (k, &c) in inputs.iter().enumerate() {
            let pos = axes[k].partition_point(|x| *x < r[c]);
            flat = flat * axes[k].len() + pos;
        }
        if !values[flat].is_nan() {
            return Err(
                "is not a structured grid: a combination of the inputs appears twice".into(),
            );
        }
        values[flat] = r[out[0]];
    }
    GridInterp::new(axes, &values, m).map_err(|e| e.to_string())
}

/// A grid from the wide layout: rows over the first input, columns `NAME=value` over the
/// second; the axes in the order of the table's inputs.
fn wide_grid(
    cols: &[&str],
    data: &[Vec<f64>],
    first: &str,
    prefix: &str,
    m: Method,
) -> Result<GridInterp, String> {
    let c0 = cols.iter().position(|c| *c == first).unwrap_or(0);
    let mut second = Vec::new();
    for (k, c) in cols.iter().enumerate().filter(|(k, _)| *k != c0) {
        let v = c
            .strip_prefix(prefix)
            .and_then(|s| s.trim().parse::<f64>().ok())
            .ok_or_else(|| format!("column {} is headed '{c}', not '{prefix}<number>'", k + 1))?;
        second.push((k, v));
    }
    let a0: Vec<f64> = data.iter().map(|r| r[c0]).collect();
    let a1: Vec<f64> = second.iter().map(|(_, v)| *v).collect();
    // Row-major over (first, second).
    let values: Vec<f64> = data
        .iter()
        .flat_map(|r| second.iter().map(move |(k, _)| r[*k]))
        .collect();
    GridInterp::new(vec![a0, a1], &values, m).map_err(|e| e.to_string())
}
