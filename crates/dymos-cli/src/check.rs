//! `dymos check problem.toml`: read the file, apply its overrides, pose and set up the
//! problem (sparsity and coloring) without solving, and print the NLP's size: variables,
//! constraints and nonzeros of the constraint Jacobian. Any mistake in the file is an
//! error naming the file, the line and the key (exit code 1).

use crate::output::Out;
use crate::problem_file::{FileProblem, overrides};
use crate::run::Outcome;
use anyhow::Result;
use clap::Args;
use dymos_problems::{BuiltinProblem, RunOptions};
use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

/// Arguments of `dymos check`.
#[derive(Debug, Args)]
pub struct CheckArgs {
    /// The problem file.
    pub file: PathBuf,

    /// Override a key of the file before it is checked, repeatable:
    /// `--set phases.phase0.segments=40` (see docs/problem-files.md for the key paths).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,

    /// Also write the result as JSON to this file (`-` for stdout; the text then goes to
    /// stderr).
    #[arg(long, value_name = "FILE|-")]
    pub json: Option<PathBuf>,

    /// Problem options (`--KEY VALUE`, the same as `--set KEY=VALUE`), filled by
    /// [`crate::cli::split_problem_options`].
    #[arg(skip)]
    pub extra: BTreeMap<String, String>,
}

/// `dymos check`.
pub fn check(args: CheckArgs) -> Result<Outcome> {
    let sets = overrides(&args.file, &args.set, &args.extra)?;
    let problem = FileProblem::load(&args.file, &sets, &BTreeSet::new())?;
    let json_stdout = args.json.as_deref().is_some_and(|p| p.as_os_str() == "-");
    let out = Out::new(json_stdout);
    dymos_model::ColoringCache::set_dir(None);
    let opts = RunOptions {
        setup_only: true,
        ..RunOptions::default()
    };
    let s = problem.run(&opts)?;
    let nnz = s.coloring.as_ref().map(|c| c.pattern().nnz());
    let mut text = format!(
        "problem       {} ({})\n",
        problem.name(),
        args.file.display()
    );
    for line in problem.file().describe() {
        text += &format!("phase         {line}\n");
    }
    text += &format!(
        "nlp           {} variables, {} constraints, {} nonzeros in the Jacobian (objective and constraints)\n",
        s.n_vars,
        s.n_cons,
        nnz.map_or_else(|| "?".to_string(), |n| n.to_string())
    );
    text += "valid         yes (posed and set up; not solved)\n";
    out.write(&text);
    let j = serde_json::json!({
        "problem": problem.name(),
        "file": args.file.display().to_string(),
        "valid": true,
        "n_vars": s.n_vars,
        "n_cons": s.n_cons,
        "nnz": nnz,
        "phases": problem.file().describe(),
    });
    crate::output::write_json(args.json.as_deref(), &j)?;
    Ok(Outcome::Success)
}
