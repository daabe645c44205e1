//! Writes the total-Jacobian sparsity of the length-constrained brachistochrone (paper
//! section III.C) as a text fixture for the coloring tests and benches of `dymos-sparse`.
//!
//! The pattern is the built-in brachistochrone's (Radau, `segments` x `order`), rows the
//! objective then the constraints, columns the design variables, plus one last row for the
//! wire length `S`, which reads the whole timeseries of `x` and `theta` and so is nonzero in
//! every column of the design variables `phase0.states:x` and `phase0.controls:theta`.
//!
//! `cargo run --release -p dymos-problems --example dump_pattern -- [segments] [order] [out]`
//! (defaults: 50, 3, `crates/dymos-sparse/tests/data/lcb_radau50x3.txt`).
//!
//! Format: a `#` comment line, then `nrows ncols nnz`, then one line per column listing its
//! (increasing) row indices.

use dymos::grid::{GridSpec, Transcription};
use dymos_model::DerivMode;
use std::fmt::Write as _;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let segments: usize = args.first().map_or(Ok(50), |s| s.parse())?;
    let order: usize = args.get(1).map_or(Ok(3), |s| s.parse())?;
    let out = args.get(2).cloned().unwrap_or_else(|| {
        format!("crates/dymos-sparse/tests/data/lcb_radau{segments}x{order}.txt")
    });
    let grid = GridSpec::new(Transcription::Radau, segments, order);
    let mut oc = dymos_problems::brachistochrone::problem(grid, DerivMode::Auto)?;
    let totals = oc.problem_mut().compute_totals_sparse()?;
    let (x_names, g_names) = oc.problem().nlp_names().ok_or("problem is not set up")?;
    // The S row depends on every entry of these design variables.
    let dense_vars = ["phase0.states:x", "phase0.controls:theta"];
    let s_cols: Vec<usize> = x_names
        .iter()
        .enumerate()
        .filter(|(_, (name, _))| dense_vars.contains(&name.as_str()))
        .map(|(j, _)| j)
        .collect();
    for var in dense_vars {
        if !x_names.iter().any(|(n, _)| n == var) {
            return Err(format!("no design variable {var}").into());
        }
    }
    let s_row = totals.nrows;
    let nrows = totals.nrows + 1;
    let ncols = totals.ncols;
    let mut cols: Vec<Vec<usize>> = vec![Vec::new(); ncols];
    for (&i, &j) in totals.rows.iter().zip(&totals.cols) {
        cols[j].push(i);
    }
    for &j in &s_cols {
        cols[j].push(s_row);
    }
    for c in &mut cols {
        c.sort_unstable();
        c.dedup();
    }
    let nnz: usize = cols.iter().map(Vec::len).sum();
    let mut text = format!(
        "# length-constrained brachistochrone, Radau {segments}x{order}: {} objective+constraint rows \
         ({} constraint entries), S row {s_row}, {ncols} design-variable columns\n{nrows} {ncols} {nnz}\n",
        totals.nrows,
        g_names.len()
    );
    for c in &cols {
        let line: Vec<String> = c.iter().map(usize::to_string).collect();
        writeln!(text, "{}", line.join(" "))?;
    }
    if let Some(dir) = std::path::Path::new(&out).parent() {
        std::fs::create_dir_all(dir)?;
    }
    std::fs::write(&out, text)?;
    let mut names: Vec<&str> = x_names.iter().map(|(n, _)| n.as_str()).collect();
    names.dedup();
    println!("wrote {out}: {nrows} x {ncols}, nnz {nnz}");
    println!("design variables: {names:?}");
    let mut gn: Vec<&str> = g_names.iter().map(|(n, _)| n.as_str()).collect();
    gn.dedup();
    println!("constraints: {gn:?}");
    Ok(())
}
