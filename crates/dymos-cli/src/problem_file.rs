//! Problem files on the command line: `dymos run path/to/problem.toml` and `dymos check`
//! load the file with its `--set KEY=VALUE` overrides (a problem option `--KEY VALUE` is
//! the same override; `--segments`, `--order`, `--transcription` and `--compressed` set
//! every phase's grid), and a [`FileProblem`] runs it through the same harness as a
//! built-in problem, with the file's `[solver]`, `[refine]` and `[simulate]` settings
//! under the flags the command line gives.

use anyhow::Result;
use dymos::run::RunSettings;
use dymos_file::{FileSettings, ProblemFile};
use dymos_problems::{BuiltinProblem, ProblemError, RunOptions, RunSummary};
use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

/// Whether `dymos run <arg>` names a problem file rather than a built-in problem: a path
/// ending in `.toml`, or a file that exists.
pub fn is_problem_file(arg: &str) -> bool {
    arg.ends_with(".toml") || Path::new(arg).is_file()
}

/// The grid options that set every phase of a file (as the built-ins' options do).
const GRID_KEYS: &[&str] = &[
    "segments",
    "order",
    "transcription",
    "compressed",
    "solve-segments",
];

/// The overrides of `--set` and of the problem options `--KEY VALUE`: a grid option sets
/// every phase of the file, any other key is a key path.
pub fn overrides(
    path: &Path,
    sets: &[String],
    extra: &BTreeMap<String, String>,
) -> Result<Vec<String>> {
    let mut out = sets.to_vec();
    let grid: Vec<(&String, &String)> = extra
        .iter()
        .filter(|(k, _)| GRID_KEYS.contains(&k.as_str()))
        .collect();
    if !grid.is_empty() {
        // The phases' names, from the file without overrides (a file that does not parse
        // is reported by the load that follows).
        let names = ProblemFile::load(path, &[])
            .map(|f| f.phase_names())
            .unwrap_or_default();
        for (k, v) in grid {
            // The file spells the key with underscores (`solve_segments`).
            let key = k.replace('-', "_");
            out.extend(names.iter().map(|n| format!("phases.{n}.{key}={v}")));
        }
    }
    out.extend(
        extra
            .iter()
            .filter(|(k, _)| !GRID_KEYS.contains(&k.as_str()))
            .map(|(k, v)| format!("{k}={v}")),
    );
    Ok(out)
}

/// A problem file as a runnable problem.
pub struct FileProblem {
    /// The problem's name (`name` of the file, else its stem).
    name: String,
    file: ProblemFile,
    settings: FileSettings,
}

impl FileProblem {
    /// Load `path` with `sets`; the file's settings whose command-line flag was `given`
    /// (`--tol`, `--solver`, ...) are dropped, so the flag wins.
    pub fn load(path: &Path, sets: &[String], given: &BTreeSet<String>) -> Result<Self> {
        let file = ProblemFile::load(path, sets)?;
        let mut settings = file.settings()?;
        let flag = |f: &str| given.contains(f);
        if flag("solver") {
            settings.backend = None;
        }
        if flag("tol") {
            settings.tol = None;
        }
        if flag("max-iter") {
            settings.max_iter = None;
        }
        if flag("hessian") {
            settings.hessian = None;
        }
        if flag("derivatives") {
            settings.derivatives = None;
        }
        if flag("recovery") {
            settings.recovery = None;
        }
        if flag("auto-scale") {
            settings.auto_scale = None;
        }
        if flag("refine") {
            settings.refine = None;
        }
        if flag("verbose") {
            settings.print_level = None;
        }
        let name = file.name().to_string();
        Ok(FileProblem {
            name,
            file,
            settings,
        })
    }

    /// The file.
    pub fn file(&self) -> &ProblemFile {
        &self.file
    }

    /// The derivative mode: the file's, unless `--derivatives` was given.
    pub fn deriv_mode(&self, cli: dymos_model::DerivMode) -> dymos_model::DerivMode {
        self.settings.derivatives.unwrap_or(cli)
    }

    /// The run settings: the command line's, with the file's settings that no flag
    /// replaced; backend options of the file first, so a `--option` of the same name wins.
    pub fn run_settings(&self, opts: &RunOptions) -> RunSettings {
        let mut base = opts.run_settings();
        let cli_options = std::mem::take(&mut base.nlp.options);
        let simulate = base.simulate;
        let mut s = self.settings.apply(base);
        s.nlp.options.extend(cli_options);
        // `--simulate` turns the simulation on; the file's [simulate] gives its options.
        if simulate.is_some() && s.simulate.is_none() {
            s.simulate = simulate;
        }
        s
    }
}

impl BuiltinProblem for FileProblem {
    fn name(&self) -> &str {
        &self.name
    }
    fn description(&self) -> &'static str {
        "a problem file"
    }
    fn run(&self, opts: &RunOptions) -> Result<RunSummary, ProblemError> {
        let t0 = std::time::Instant::now();
        let mode = self.deriv_mode(opts.deriv_mode);
        let mut oc = self
            .file
            .pose(mode)
            .map_err(|e| ProblemError::Dymos(e.to_string()))?;
        let r = dymos::run::run_problem_since(&mut oc, &self.run_settings(opts), t0)?;
        let mut s = RunSummary::new(&self.name, r);
        if opts.setup_only {
            return Ok(s);
        }
        s.values = self.file.values(&oc)?;
        if let Some(r) = &s.result.refine {
            let kept = r
                .passes
                .get(r.best_pass)
                .map_or(f64::INFINITY, |p| p.max_error);
            s.values.push(("refine_max_err".into(), kept));
            s.values
                .push(("refine_passes".into(), r.passes.len() as f64));
        }
        if let Some(sim) = &s.result.simulation {
            s.values.push(("sim_max_err".into(), sim.max_error()));
        }
        Ok(s)
    }
}
