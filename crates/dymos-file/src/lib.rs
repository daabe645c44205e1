//! Problem files for dymos-rs: an optimal-control problem written in TOML (phases with
//! their grids, time, states, controls, parameters, the ODE as expressions, constraints,
//! the objective, linkages, tables, a design system and the run settings), parsed,
//! checked with errors that name the file, the line and the key, and posed through the
//! phase API. `docs/problem-files.md` is the reference of every key.

mod check;
mod design;
mod error;
mod flex;
mod locate;
mod ode;
mod options;
mod parse;
mod pose;
mod schema;
mod settings;
mod tables;
mod validate;

pub use error::{FileError, Location};
pub use settings::FileSettings;

use std::path::{Path, PathBuf};

/// A problem file, parsed and checked against the schema (with any `--set` overrides
/// applied), ready to be posed.
pub struct ProblemFile {
    parsed: parse::Parsed,
    dir: PathBuf,
}

impl ProblemFile {
    /// Read and parse the file at `path`, applying the overrides `sets` (`KEY=VALUE`, as
    /// `--set` gives them) before the schema is checked.
    pub fn load(path: &Path, sets: &[String]) -> Result<Self, FileError> {
        let file = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|e| FileError::Read {
            file: file.clone(),
            reason: e.to_string(),
        })?;
        Self::parse(&text, path, sets)
    }

    /// Parse `text` as the contents of the file at `path` (which names it in errors and
    /// anchors relative table paths).
    pub fn parse(text: &str, path: &Path, sets: &[String]) -> Result<Self, FileError> {
        let parsed = parse::parse(text, &path.display().to_string(), sets)?;
        check::check_tree(&parsed, &parsed.tree)?;
        validate::validate(&parsed)?;
        settings::settings(&parsed)?;
        let dir = path
            .parent()
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        Ok(ProblemFile { parsed, dir })
    }

    /// The problem's name: the file's `name`, else the file's stem.
    pub fn name(&self) -> String {
        self.parsed.spec.name.clone().unwrap_or_else(|| {
            Path::new(&self.parsed.file)
                .file_stem()
                .map_or_else(|| "problem".into(), |s| s.to_string_lossy().into_owned())
        })
    }
}

impl ProblemFile {
    /// Pose the problem: read the tables, build every phase's ODE and the design system,
    /// and build (transcribe and set up) the problem in derivative mode `mode`, with the
    /// file's guesses applied.
    pub fn pose(
        &self,
        mode: dymos_model::DerivMode,
    ) -> Result<dymos::OptimalControlProblem, FileError> {
        let p = &self.parsed;
        let tables = tables::load(p, &self.dir)?;
        let odes = (0..p.spec.phase.len())
            .map(|i| ode::build(p, i, &tables))
            .collect::<Result<Vec<_>, _>>()?;
        let design = design::build(p, &tables)?;
        pose::pose(p, odes, design, mode)
    }

    /// The phases' names, in file order.
    pub fn phase_names(&self) -> Vec<String> {
        self.parsed
            .spec
            .phase
            .iter()
            .map(|p| p.name.clone())
            .collect()
    }

    /// The run settings the file gives (`[solver]`, `[refine]`, `[simulate]`), each
    /// `None` when the file leaves it to the caller.
    pub fn settings(&self) -> Result<FileSettings, FileError> {
        settings::settings(&self.parsed)
    }

    /// The library's default run settings with the file's put in: what a program that
    /// solves the file without a command line uses.
    pub fn run_settings(&self) -> Result<dymos::RunSettings, FileError> {
        Ok(self.settings()?.apply(dymos::RunSettings::default()))
    }

    /// One line per phase: its name, grid and variables (what `dymos check` prints).
    pub fn describe(&self) -> Vec<String> {
        self.parsed
            .spec
            .phase
            .iter()
            .map(|p| {
                let method = match p.transcription.unwrap_or_default() {
                    schema::Method::Radau => "radau",
                    schema::Method::GaussLobatto => "gauss-lobatto",
                    schema::Method::ExplicitShooting => "explicit-shooting",
                    schema::Method::Birkhoff => "birkhoff",
                    schema::Method::PicardShooting => "picard-shooting",
                };
                let order = match &p.order {
                    Some(flex::OneOrMany::One(k)) => k.to_string(),
                    Some(flex::OneOrMany::Many(v)) => format!("{v:?}"),
                    None => "3".into(),
                };
                format!(
                    "{}: {method}, {} segments of order {order}; {} states, {} controls, {} polynomial controls, {} parameters, {} ODE outputs",
                    p.name,
                    p.segments.unwrap_or(10),
                    p.states.0.len(),
                    p.controls.0.len(),
                    p.polynomial_controls.0.len(),
                    p.parameters.0.len(),
                    p.ode.as_ref().map_or(0, |o| o.outputs.len()),
                )
            })
            .collect()
    }

    /// The values a run reports, from the solved problem: each phase's final time
    /// (`<phase>.t_f`), each scalar state's final value (`<phase>.<state>_f`), each
    /// optimized scalar parameter (`<phase>.<name>`, `trajectory.<name>`: a value the
    /// optimizer chose is an answer too) and each design variable (`design.<name>`).
    pub fn values(
        &self,
        oc: &dymos::OptimalControlProblem,
    ) -> Result<Vec<(String, f64)>, dymos::DymosError> {
        let mut out = Vec::new();
        for p in &self.parsed.spec.phase {
            out.push((format!("{}.t_f", p.name), oc.final_value(&p.name, "time")?));
            for (s, spec) in p.states.iter() {
                if options::size_of(&spec.shape) == 1 {
                    out.push((format!("{}.{s}_f", p.name), oc.final_value(&p.name, s)?));
                }
            }
            for (n, spec) in p.parameters.iter() {
                if optimized_scalar(spec) {
                    out.push((format!("{}.{n}", p.name), oc.parameter_value(&p.name, n)?));
                }
            }
        }
        for (n, spec) in self.parsed.spec.trajectory.parameters.iter() {
            if optimized_scalar(spec) && spec.source.is_none() {
                let v = oc.trajectory_parameter_value(n)?;
                out.push((format!("trajectory.{n}"), v));
            }
        }
        if let Some(d) = &self.parsed.spec.design {
            for (v, _) in d.variables.iter() {
                let x = oc.problem().get_val(&format!("design.{v}"))?;
                out.push((format!("design.{v}"), x[0]));
            }
        }
        Ok(out)
    }
}

/// Whether a parameter is optimized (`opt = true`) and scalar (one value).
fn optimized_scalar(spec: &schema::ParameterSpec) -> bool {
    let scalar = match &spec.value {
        Some(flex::OneOrMany::Many(v)) => v.len() == 1,
        _ => true,
    };
    spec.opt == Some(true) && scalar
}
