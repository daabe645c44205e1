//! Reads the text pattern fixtures of `tests/data` (written by the `dump_pattern` example of
//! dymos-problems): a `#` comment line, `nrows ncols nnz`, then one line of row indices per
//! column. Shared by the tests and the coloring bench.
#![allow(dead_code)]

use dymos_sparse::Pattern;

/// The pattern stored in `text`, or a message naming the line that is malformed.
pub fn parse_pattern(text: &str) -> Result<Pattern, String> {
    let mut lines = text.lines().filter(|l| !l.starts_with('#'));
    let header = lines.next().ok_or("missing `nrows ncols nnz` line")?;
    let dims: Vec<usize> = header
        .split_whitespace()
        .map(|s| s.parse().map_err(|e| format!("header `{header}`: {e}")))
        .collect::<Result<_, _>>()?;
    let [nrows, ncols, nnz] = dims[..] else {
        return Err(format!("header `{header}` is not `nrows ncols nnz`"));
    };
    let mut col_ptr = vec![0];
    let mut row_idx = Vec::with_capacity(nnz);
    for j in 0..ncols {
        let line = lines
            .next()
            .ok_or(format!("missing the line of column {j}"))?;
        for s in line.split_whitespace() {
            row_idx.push(s.parse().map_err(|e| format!("column {j}: `{s}`: {e}"))?);
        }
        col_ptr.push(row_idx.len());
    }
    if row_idx.len() != nnz {
        return Err(format!("{} nonzeros, header says {nnz}", row_idx.len()));
    }
    Pattern::from_csc(nrows, ncols, col_ptr, row_idx).map_err(|e| e.to_string())
}

/// The fixture `tests/data/<name>`.
pub fn load(name: &str) -> Pattern {
    let path = format!("{}/tests/data/{name}", env!("CARGO_MANIFEST_DIR"));
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
    parse_pattern(&text).unwrap_or_else(|e| panic!("{path}: {e}"))
}
