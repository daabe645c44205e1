//! Checks of `dymos run`'s output targets before the solve: a `--json`, `--report`,
//! `--record`, `--plot` or `--out` path that cannot be written is reported at once, naming
//! the option and the path, instead of after minutes of solving.
//!
//! Nothing is created here: a directory that does not exist yet is checked through its
//! nearest existing ancestor (which must be a writable directory), so a run refused later
//! leaves nothing behind.

use crate::cli::RunArgs;
use anyhow::{Result, bail};
use dymos_recorder::CaseReader;
use std::path::{Path, PathBuf};

/// Check every output target of `args` (`problem` names the default output directory).
pub fn check(args: &RunArgs, problem: &str) -> Result<()> {
    if let Some(p) = args.json.as_deref().filter(|p| p.as_os_str() != "-") {
        file_target("--json", p)?;
    }
    if let Some(p) = &args.report {
        file_target("--report", p)?;
    }
    if let Some(p) = &args.record {
        record_target(p, args.force)?;
    }
    if let Some(p) = &args.plot {
        dir_target("--plot", p)?;
    }
    if !args.no_files {
        match &args.out {
            Some(p) => dir_target("--out", p)?,
            None => {
                let p = crate::files::default_out_dir(problem);
                dir_target("the output directory (--out; --no-files writes none)", &p)?;
            }
        }
    }
    Ok(())
}

/// `--record FILE`: writable like any file target; an existing recording is replaced (as
/// Dymos' recorder replaces its case file), any other existing file only with `--force`.
pub fn record_target(p: &Path, force: bool) -> Result<()> {
    file_target("--record", p)?;
    if p.exists()
        && !force
        && let Err(e) = CaseReader::open(p)
    {
        bail!(
            "--record {}: the file exists and is not a dymos-rs recording ({}); refusing to overwrite it: choose another file, or pass --force to replace it",
            p.display(),
            reason(&e)
        );
    }
    Ok(())
}

/// Why a file is not a recording, from the reader's error (without the repeated path).
fn reason(e: &dymos_recorder::RecorderError) -> String {
    match e {
        dymos_recorder::RecorderError::NotARecording { reason, .. } => reason.clone(),
        other => other.to_string(),
    }
}

/// A file the run will write: not a directory, under a directory that exists or can be
/// created, and writable.
pub fn file_target(option: &str, p: &Path) -> Result<()> {
    if p.is_dir() {
        bail!("{option} {}: is a directory; give a file name", p.display());
    }
    let parent = parent_of(p);
    let existing = existing_dir(option, p, &parent)?;
    if p.exists() {
        if let Err(e) = std::fs::OpenOptions::new().append(true).open(p) {
            bail!("{option} {}: the file cannot be written: {e}", p.display());
        }
        return Ok(());
    }
    probe(option, p, &existing)
}

/// A directory the run will write files into: not a file, creatable, writable.
pub fn dir_target(option: &str, p: &Path) -> Result<()> {
    if p.exists() && !p.is_dir() {
        bail!(
            "{option} {}: is a file, not a directory; give a directory (it is created if missing)",
            p.display()
        );
    }
    let existing = existing_dir(option, p, p)?;
    probe(option, p, &existing)
}

/// The directory a file goes into (`.` for a bare file name).
fn parent_of(p: &Path) -> PathBuf {
    match p.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    }
}

/// The nearest existing ancestor of `dir` (itself included), which must be a directory.
fn existing_dir(option: &str, p: &Path, dir: &Path) -> Result<PathBuf> {
    let Some(a) = dir.ancestors().find(|a| a.exists()) else {
        return Ok(PathBuf::from("."));
    };
    if !a.is_dir() {
        bail!(
            "{option} {}: {} is a file, not a directory, so nothing can be created under it",
            p.display(),
            a.display()
        );
    }
    Ok(a.to_path_buf())
}

/// Create and remove a scratch file in `dir`: the only sure test of writing there (the
/// permission bits do not tell for root, read-only mounts or immutable directories).
fn probe(option: &str, p: &Path, dir: &Path) -> Result<()> {
    let dir = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    let f = dir.join(format!(".dymos-write-check-{}-{nanos}", std::process::id()));
    match std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(&f)
    {
        Ok(_) => {
            let _ = std::fs::remove_file(&f);
            Ok(())
        }
        Err(e) => bail!(
            "{option} {}: cannot write in {}: {e}",
            p.display(),
            dir.display()
        ),
    }
}
