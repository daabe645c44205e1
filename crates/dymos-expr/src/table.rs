//! Interpolation tables callable in expressions: `thrust(mach, alt)`.

use crate::error::{ExprError, ExprErrorKind};
use dymos_components::interp::{GridInterp, Method};
use dymos_model::Scalar;
use std::sync::Arc;

/// A structured-grid table (any number of axes) that expressions call as a function of one
/// argument per axis, in axis order. It wraps the interpolation of `dymos-components`
/// ([`Method::Linear`], [`Method::Cubic`], [`Method::NaturalCubic`], [`Method::Akima`];
/// polynomial extrapolation outside the grid), which is generic over the scalar, so a
/// table's first and second derivatives are exact (piecewise).
///
/// **Units are the caller's business**: the table knows none, so an expression must pass
/// each argument in the units its axis was written in and read the value in the units of
/// the data (convert in the expression, e.g. `thrust(mach, h / 0.3048) * 4.4482216152605`).
///
/// Cloning is cheap (the grid is shared).
#[derive(Debug, Clone)]
pub struct Table {
    grid: Arc<GridInterp>,
}

impl Table {
    /// A table from a built interpolant.
    pub fn new(grid: GridInterp) -> Self {
        Table {
            grid: Arc::new(grid),
        }
    }

    /// A table read from a CSV file in long form: a header row naming the columns, then
    /// one row per grid point. The axes are the sorted distinct values of the
    /// `input_columns` (in that order: the arguments of a call), the values those of
    /// `output_column`. Empty lines and lines starting with `#` are skipped. A grid with a
    /// missing or repeated point, a missing column or a cell that is not a number is
    /// refused, naming the file, the line and the column.
    pub fn from_csv(
        path: impl AsRef<std::path::Path>,
        input_columns: &[&str],
        output_column: &str,
        method: Method,
    ) -> Result<Table, ExprError> {
        let (name, text) = read(path.as_ref())?;
        long_form(&name, &text, input_columns, output_column, method)
    }

    /// A 2-D table read from a CSV file in wide form: the first column holds the first
    /// axis, the header's other cells the second axis (a number, or `name=number` as in
    /// `M=0.4`), and each cell the value at its row and column (the form of the
    /// minimum-time climb's `max_thrust_dymos_table.csv`, called as `thrust(h_ft, mach)`).
    pub fn from_csv_wide(
        path: impl AsRef<std::path::Path>,
        method: Method,
    ) -> Result<Table, ExprError> {
        let (name, text) = read(path.as_ref())?;
        wide_form(&name, &text, method)
    }

    /// [`Table::from_csv`] on the text of a CSV file already read (`name` is the file's name
    /// in messages): for callers that read the file themselves, such as problem files.
    pub fn from_csv_text(
        name: &str,
        text: &str,
        input_columns: &[&str],
        output_column: &str,
        method: Method,
    ) -> Result<Table, ExprError> {
        long_form(name, text, input_columns, output_column, method)
    }

    /// [`Table::from_csv_wide`] on the text of a CSV file already read.
    pub fn from_csv_wide_text(name: &str, text: &str, method: Method) -> Result<Table, ExprError> {
        wide_form(name, text, method)
    }

    /// The number of arguments (axes).
    pub fn ndim(&self) -> usize {
        self.grid.ndim()
    }

    /// The interpolant.
    pub fn grid(&self) -> &GridInterp {
        &self.grid
    }

    /// The value at `point` (one coordinate per axis); NaN if the point has the wrong
    /// dimension (a program checks the arity when it is built).
    #[inline]
    pub fn eval<D: Scalar>(&self, point: &[D]) -> D {
        self.grid.eval(point).unwrap_or_else(|_| D::from(f64::NAN))
    }
}

fn err(path: &str, line: usize, column: usize, message: String) -> ExprError {
    ExprError {
        line,
        column,
        kind: ExprErrorKind::Table {
            path: path.to_string(),
            message,
        },
        output: None,
    }
}

fn read(path: &std::path::Path) -> Result<(String, String), ExprError> {
    let name = path.display().to_string();
    match std::fs::read_to_string(path) {
        Ok(t) => Ok((name, t)),
        Err(e) => Err(err(&name, 1, 1, format!("cannot be read: {e}"))),
    }
}

/// The data lines (1-based line number, cells), skipping blanks and `#` comments.
fn rows(text: &str) -> impl Iterator<Item = (usize, Vec<&str>)> {
    text.lines().enumerate().filter_map(|(k, l)| {
        let t = l.trim();
        (!t.is_empty() && !t.starts_with('#'))
            .then(|| (k + 1, t.split(',').map(str::trim).collect()))
    })
}

fn number(path: &str, line: usize, col: usize, cell: &str) -> Result<f64, ExprError> {
    match cell.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(err(
            path,
            line,
            col,
            format!("'{cell}' is not a finite number"),
        )),
    }
}

fn interp(
    path: &str,
    axes: Vec<Vec<f64>>,
    vals: &[f64],
    method: Method,
) -> Result<Table, ExprError> {
    GridInterp::new(axes, vals, method)
        .map(Table::new)
        .map_err(|e| err(path, 1, 1, e.to_string()))
}

pub(crate) fn long_form(
    path: &str,
    text: &str,
    inputs: &[&str],
    output: &str,
    method: Method,
) -> Result<Table, ExprError> {
    let mut it = rows(text);
    let Some((hl, header)) = it.next() else {
        return Err(err(
            path,
            1,
            1,
            "is empty; it needs a header row and data rows".into(),
        ));
    };
    let find = |name: &str| {
        header.iter().position(|h| *h == name).ok_or_else(|| {
            err(
                path,
                hl,
                1,
                format!(
                    "has no column '{name}' (its columns: {})",
                    header.join(", ")
                ),
            )
        })
    };
    if inputs.is_empty() {
        return Err(err(path, hl, 1, "needs at least one input column".into()));
    }
    let cols: Vec<usize> = inputs.iter().map(|n| find(n)).collect::<Result<_, _>>()?;
    let out_col = find(output)?;
    // (line, coordinates, value)
    let mut pts: Vec<(usize, Vec<f64>, f64)> = Vec::new();
    for (line, cells) in it {
        row_length(path, line, cells.len(), header.len())?;
        let x = cols
            .iter()
            .map(|&c| number(path, line, c + 1, cells[c]))
            .collect::<Result<Vec<_>, _>>()?;
        let v = number(path, line, out_col + 1, cells[out_col])?;
        pts.push((line, x, v));
    }
    let axes: Vec<Vec<f64>> = (0..cols.len())
        .map(|d| {
            let mut a: Vec<f64> = pts.iter().map(|p| p.1[d]).collect();
            a.sort_by(f64::total_cmp);
            a.dedup();
            a
        })
        .collect();
    let total: usize = axes.iter().map(Vec::len).product();
    let mut vals = vec![f64::NAN; total];
    let mut from: Vec<usize> = vec![0; total];
    for (line, x, v) in &pts {
        let mut flat = 0;
        for (d, a) in axes.iter().enumerate() {
            flat = flat * a.len() + a.partition_point(|&q| q < x[d]);
        }
        if from[flat] != 0 {
            return Err(err(
                path,
                *line,
                cols[0] + 1,
                format!("repeats the grid point of line {}", from[flat]),
            ));
        }
        from[flat] = *line;
        vals[flat] = *v;
    }
    if let Some(missing) = from.iter().position(|&l| l == 0) {
        let mut rest = missing;
        let mut point = vec![0.0; axes.len()];
        for d in (0..axes.len()).rev() {
            point[d] = axes[d][rest % axes[d].len()];
            rest /= axes[d].len();
        }
        let at: Vec<String> = inputs
            .iter()
            .zip(&point)
            .map(|(n, v)| format!("{n} = {v}"))
            .collect();
        return Err(err(
            path,
            hl,
            cols[0] + 1,
            format!(
                "is not a full grid: no row for {} ({} rows for {} grid points); a table needs \
                 one row for every combination of its axes' values",
                at.join(", "),
                pts.len(),
                total
            ),
        ));
    }
    interp(path, axes, &vals, method)
}

/// A data row with another number of cells than the header is refused at its line, pointing
/// at the first missing or extra cell.
fn row_length(path: &str, line: usize, cells: usize, header: usize) -> Result<(), ExprError> {
    if cells == header {
        return Ok(());
    }
    Err(err(
        path,
        line,
        cells.min(header) + 1,
        format!("has {cells} cells but the header has {header}"),
    ))
}

pub(crate) fn wide_form(path: &str, text: &str, method: Method) -> Result<Table, ExprError> {
    let mut it = rows(text);
    let Some((hl, header)) = it.next() else {
        return Err(err(
            path,
            1,
            1,
            "is empty; it needs a header row and data rows".into(),
        ));
    };
    let second: Vec<f64> = header
        .iter()
        .enumerate()
        .skip(1)
        .map(|(c, h)| number(path, hl, c + 1, h.rsplit('=').next().unwrap_or(h)))
        .collect::<Result<_, _>>()?;
    let (mut first, mut vals) = (Vec::new(), Vec::new());
    for (line, cells) in it {
        row_length(path, line, cells.len(), header.len())?;
        first.push(number(path, line, 1, cells[0])?);
        for (c, cell) in cells.iter().enumerate().skip(1) {
            vals.push(number(path, line, c + 1, cell)?);
        }
    }
    interp(path, vec![first, second], &vals, method)
}
