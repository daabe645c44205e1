//! `dymos coloring`: set up a built-in problem without solving it, and show the sparsity
//! and coloring of its total Jacobian (the paper's Figure 9a with `--plot`).

use crate::cli::ColoringArgs;
use crate::output::Out;
use crate::run::Outcome;
use anyhow::{Result, bail};
use dymos_model::{Coloring, ColoringCache, Direction};
use dymos_plot::{Recovered, SparsityPicture};
use dymos_problems::{RunOptions, RunSummary};
use serde_json::{Value, json};
use std::path::Path;

/// Point the coloring cache at the problem's output directory (`out`, else
/// `dymos_out/<problem>`) when `files` are written, and turn it on or off.
pub fn configure_cache(problem: &str, out: Option<&Path>, files: bool, enabled: bool) {
    ColoringCache::set_enabled(enabled);
    let dir = out.map_or_else(|| crate::files::default_out_dir(problem), Path::to_path_buf);
    ColoringCache::set_dir((files && enabled).then_some(dir));
}

/// `dymos coloring`.
pub fn coloring(args: ColoringArgs) -> Result<Outcome> {
    let problem = dymos_problems::by_name(&args.problem)?;
    let known = problem.options();
    if let Some(key) = args
        .extra
        .keys()
        .find(|k| !known.iter().any(|(n, _)| n == k))
    {
        let names: Vec<String> = known.iter().map(|(n, _)| format!("--{n}")).collect();
        bail!(
            "unknown option '--{key}' for problem '{}' (its options: {})",
            problem.name(),
            if names.is_empty() {
                "none".to_string()
            } else {
                names.join(", ")
            }
        );
    }
    let json_stdout = args.json.as_deref().is_some_and(|p| p.as_os_str() == "-");
    let out = Out::new(json_stdout);
    configure_cache(
        problem.name(),
        args.out.as_deref(),
        true,
        !args.no_coloring_cache,
    );
    let opts = RunOptions {
        deriv_mode: args.derivatives.mode(),
        extra: args.extra.clone(),
        setup_only: true,
        ..RunOptions::default()
    };
    let s = problem.run(&opts)?;
    if let Some(w) = &s.coloring_warning {
        eprintln!("warning: {w}");
    }
    let Some(c) = &s.coloring else {
        bail!("problem '{}' reported no coloring", problem.name());
    };
    out.write(&text(&s, c));
    if let Some(path) = &args.plot {
        dymos_plot::write_sparsity(&picture(&s, c), path)?;
        out.write(&format!("plot          {}\n", path.display()));
    }
    let j = to_json(&s, c);
    crate::output::write_json(args.json.as_deref(), &j)?;
    Ok(Outcome::Success)
}

/// The mode the coloring ended up in (auto picks one).
fn mode_name(c: &Coloring) -> &'static str {
    use dymos_model::ColoringMode as M;
    match c.mode() {
        M::ForwardUncolored => "fwd-uncolored",
        M::ReverseUncolored => "rev-uncolored",
        M::Forward => "fwd",
        M::Reverse => "rev",
        M::Bidirectional => "bidirectional",
    }
}

/// The terminal report.
fn text(s: &RunSummary, c: &Coloring) -> String {
    let p = c.pattern();
    let recovery = if c.is_direct() {
        "direct recovery".to_string()
    } else {
        format!("{} nonzeros by substitution", c.n_substituted())
    };
    format!(
        "problem       {}\n\
         jacobian      {} x {} (objective + constraints x design variables), {} nonzeros\n\
         derivatives   {} (coloring {})\n\
         colors        {} fwd + {} rev = {} solves per Jacobian ({recovery}; uncolored: {} fwd or {} rev)\n\
         time (s)      sparsity {:.4}, coloring {:.4} ({}), setup {:.4}\n",
        s.problem,
        p.nrows(),
        p.ncols(),
        p.nnz(),
        s.deriv_mode.as_str(),
        mode_name(c),
        c.n_fwd(),
        c.n_rev(),
        c.n_total(),
        p.ncols(),
        p.nrows(),
        s.time.sparsity,
        s.time.coloring,
        s.coloring_source,
        s.time.setup,
    )
}

/// The JSON report. Keys: `problem`, `derivatives` (asked), `mode` (computed), `nrows`,
/// `ncols`, `nnz`, `colors {fwd, rev, total}`, `direct`, `n_substituted`,
/// `time_s {sparsity, coloring, setup}`, `coloring_source`.
fn to_json(s: &RunSummary, c: &Coloring) -> Value {
    let p = c.pattern();
    json!({
        "problem": s.problem,
        "derivatives": s.deriv_mode.as_str(),
        "mode": mode_name(c),
        "nrows": p.nrows(),
        "ncols": p.ncols(),
        "nnz": p.nnz(),
        "colors": { "fwd": c.n_fwd(), "rev": c.n_rev(), "total": c.n_total() },
        "direct": c.is_direct(),
        "n_substituted": c.n_substituted(),
        "time_s": { "sparsity": s.time.sparsity, "coloring": s.time.coloring, "setup": s.time.setup },
        "coloring_source": s.coloring_source,
    })
}

/// Every nonzero with the group it is recovered from.
pub fn groups(c: &Coloring) -> Vec<(usize, usize, Recovered)> {
    c.pattern()
        .entries()
        .enumerate()
        .map(|(k, (i, j))| {
            let g = match c.entry_direction(k) {
                Direction::Forward => c.col_colors()[j].map(Recovered::Forward),
                Direction::Reverse => c.row_colors()[i].map(Recovered::Reverse),
            };
            // Every recovered nonzero has its column (row) seeded.
            (i, j, g.unwrap_or(Recovered::Forward(usize::MAX)))
        })
        .collect()
}

/// The picture of the colored pattern.
fn picture(s: &RunSummary, c: &Coloring) -> SparsityPicture {
    let p = c.pattern();
    SparsityPicture {
        title: format!(
            "{}: total Jacobian, {} coloring ({} fwd + {} rev)",
            s.problem,
            mode_name(c),
            c.n_fwd(),
            c.n_rev()
        ),
        nrows: p.nrows(),
        ncols: p.ncols(),
        n_fwd: c.n_fwd(),
        n_rev: c.n_rev(),
        entries: groups(c),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use dymos_model::{ColoringMode, DerivMode};

    /// The picture's group of every nonzero, turned back into column and row colors,
    /// is a coloring that dymos-sparse validates (exact recovery), with the same counts and
    /// each nonzero read from the direction the picture shows.
    fn check_picture_recovers(c: &Coloring) {
        let p = c.pattern();
        let (mut cols, mut rows) = (vec![None; p.ncols()], vec![None; p.nrows()]);
        for (i, j, g) in groups(c) {
            match g {
                Recovered::Forward(k) => cols[j] = Some(k),
                Recovered::Reverse(k) => rows[i] = Some(k),
            }
        }
        let again = Coloring::from_colors(c.mode(), p.clone(), cols, rows).unwrap();
        again.validate().unwrap();
        assert_eq!((again.n_fwd(), again.n_rev()), (c.n_fwd(), c.n_rev()));
        for (k, (_, _, g)) in groups(c).into_iter().enumerate() {
            let fwd = matches!(g, Recovered::Forward(_));
            assert_eq!(
                fwd,
                c.entry_direction(k) == Direction::Forward,
                "nonzero {k}"
            );
        }
    }

    #[test]
    fn the_picture_groups_recover_the_jacobian_in_every_colored_mode() {
        for mode in [
            DerivMode::Bidirectional,
            DerivMode::Fwd,
            DerivMode::Rev,
            DerivMode::Auto,
        ] {
            let opts = RunOptions {
                deriv_mode: mode,
                setup_only: true,
                extra: [("segments".to_string(), "8".to_string())].into(),
                ..RunOptions::default()
            };
            let p = dymos_problems::by_name("length-constrained-brachistochrone").unwrap();
            let s = p.run(&opts).unwrap();
            let c = s.coloring.as_ref().unwrap();
            assert_eq!(s.iterations, 0);
            assert_eq!(s.colors, (c.n_fwd(), c.n_rev()));
            if mode == DerivMode::Bidirectional {
                assert_eq!(c.mode(), ColoringMode::Bidirectional);
                assert!(c.n_fwd() > 0 && c.n_rev() > 0, "{:?}", s.colors);
            }
            check_picture_recovers(c);
        }
    }
}
