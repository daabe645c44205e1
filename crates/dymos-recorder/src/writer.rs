//! Writing a recording: one committed transaction per call.

use crate::error::{RecorderError, Result, sql_err};
use crate::schema::{CREATE, FORMAT, SCHEMA_VERSION, encode};
use crate::types::{AttemptRecord, Column, FinalCase, IterationCase, RunInfo};
use rusqlite::{Connection, params};
use std::path::Path;

/// Writes a run into an SQLite file, as it happens.
///
/// The file is in WAL mode and every `record_*` call is one committed transaction, so a
/// process killed at any moment leaves a file holding every call that returned (SQLite
/// recovers the write-ahead log on the next open). `synchronous = NORMAL`: a killed process
/// loses nothing committed; only a power cut may lose the last commits.
#[derive(Debug)]
pub struct CaseRecorder {
    conn: Connection,
    path: String,
}

impl CaseRecorder {
    /// Create a new recording at `path` (and its missing parent directories), replacing
    /// any file there (and its `-wal`/`-shm`), as Dymos' (OpenMDAO's) `SqliteRecorder`
    /// replaces an existing case file. Refusing to replace a file that is not a recording
    /// is the caller's choice (the CLI's `--force`).
    ///
    /// The schema is written to a temporary file beside `path` that is renamed into place
    /// once committed, so a process killed at any moment leaves either no file (or the old
    /// one) or a recording with its tables, never an empty file.
    pub fn create(path: impl AsRef<Path>) -> Result<Self> {
        Self::create_inner(path.as_ref(), None)
    }

    /// [`create`](Self::create), with what the run is (see [`record_run`](Self::record_run))
    /// in the same first commit: a file that exists at all says which run it belongs to.
    pub fn create_for_run(path: impl AsRef<Path>, run: &RunInfo) -> Result<Self> {
        Self::create_inner(path.as_ref(), Some(run))
    }

    fn create_inner(p: &Path, run: Option<&RunInfo>) -> Result<Self> {
        let name = p.display().to_string();
        let invalid = |reason: String| RecorderError::Invalid {
            path: name.clone(),
            reason,
        };
        if p.is_dir() {
            return Err(RecorderError::IsADirectory { path: name });
        }
        let dir = p
            .parent()
            .filter(|d| !d.as_os_str().is_empty())
            .unwrap_or(Path::new("."));
        if let Some(file) = dir.ancestors().find(|a| a.exists() && !a.is_dir()) {
            return Err(invalid(format!(
                "{} is a file, not a directory, so the recording cannot be created under it",
                file.display()
            )));
        }
        std::fs::create_dir_all(dir).map_err(|e| {
            invalid(format!(
                "cannot create the directory {}: {e}",
                dir.display()
            ))
        })?;
        let file_name = p
            .file_name()
            .ok_or_else(|| invalid("the path has no file name".into()))?;
        let tmp = dir.join(format!(
            ".{}.{}.creating",
            file_name.to_string_lossy(),
            std::process::id()
        ));
        let _ = std::fs::remove_file(&tmp);
        {
            // A rollback journal (not WAL) while the file is private, so that it is one
            // self-contained file when it is renamed.
            let conn = Connection::open(&tmp).map_err(|source| RecorderError::Open {
                path: name.clone(),
                source,
            })?;
            conn.execute_batch(&format!(
                "BEGIN; {CREATE} INSERT INTO meta (format, version) VALUES ('{FORMAT}', {SCHEMA_VERSION}); COMMIT;"
            ))
            .map_err(sql_err(&name, "creating the tables"))?;
            let mut rec = CaseRecorder {
                conn,
                path: name.clone(),
            };
            if let Some(run) = run {
                rec.record_run(run)?;
            }
        }
        // The old recording's log must not be applied to the new file.
        for suffix in ["-wal", "-shm"] {
            let f = format!("{}{suffix}", p.display());
            if std::fs::symlink_metadata(&f).is_ok() {
                std::fs::remove_file(&f).map_err(|e| {
                    let _ = std::fs::remove_file(&tmp);
                    invalid(format!(
                        "cannot remove {f}, the log of the recording being replaced: {e}"
                    ))
                })?;
            }
        }
        std::fs::rename(&tmp, p).map_err(|e| {
            let _ = std::fs::remove_file(&tmp);
            invalid(format!("cannot put the new recording in place: {e}"))
        })?;
        let conn = Connection::open(p).map_err(|source| RecorderError::Open {
            path: name.clone(),
            source,
        })?;
        conn.pragma_update(None, "journal_mode", "WAL")
            .map_err(sql_err(&name, "setting WAL mode"))?;
        conn.pragma_update(None, "synchronous", "NORMAL")
            .map_err(sql_err(&name, "setting synchronous mode"))?;
        Ok(CaseRecorder { conn, path: name })
    }

    /// The file being written.
    pub fn path(&self) -> &str {
        &self.path
    }

    /// Record what the run is (once, before the iterations; a second call replaces it).
    pub fn record_run(&mut self, run: &RunInfo) -> Result<()> {
        let tx = self
            .conn
            .transaction()
            .map_err(sql_err(&self.path, "starting a transaction"))?;
        tx.execute_batch("DELETE FROM run; DELETE FROM run_options; DELETE FROM nlp_names;")
            .map_err(sql_err(&self.path, "clearing the run"))?;
        tx.execute(
            "INSERT INTO run (id, problem, solver, deriv_mode, dymos_version, started_unix_s) VALUES (1, ?1, ?2, ?3, ?4, ?5)",
            params![run.problem, run.solver, run.deriv_mode, run.dymos_version, run.started_unix_s],
        )
        .map_err(sql_err(&self.path, "recording the run"))?;
        for (k, v) in &run.options {
            tx.execute(
                "INSERT OR REPLACE INTO run_options (name, value) VALUES (?1, ?2)",
                params![k, v],
            )
            .map_err(sql_err(&self.path, "recording the options"))?;
        }
        for (kind, names) in [("x", &run.x_names), ("g", &run.g_names)] {
            let mut st = tx
                .prepare("INSERT INTO nlp_names (kind, idx, name) VALUES (?1, ?2, ?3)")
                .map_err(sql_err(&self.path, "recording the NLP names"))?;
            for (i, n) in names.iter().enumerate() {
                st.execute(params![kind, i as i64, n])
                    .map_err(sql_err(&self.path, "recording the NLP names"))?;
            }
        }
        tx.commit()
            .map_err(sql_err(&self.path, "committing the run"))
    }

    /// Record the start of a solve of the run (the first attempt, a recovery retry), before
    /// its iterations; the same attempt number recorded twice keeps the later values.
    pub fn record_attempt(&mut self, a: &AttemptRecord) -> Result<()> {
        let attempt = self.index(a.attempt, "attempt")?;
        self.conn
            .execute(
                "INSERT OR REPLACE INTO attempts (attempt, description, backend) VALUES (?1, ?2, ?3)",
                params![attempt, a.description, a.backend],
            )
            .map_err(sql_err(&self.path, "recording an attempt"))?;
        Ok(())
    }

    /// `n` as an SQLite integer (`what` names it in the error).
    fn index(&self, n: usize, what: &str) -> Result<i64> {
        i64::try_from(n).map_err(|_| RecorderError::Invalid {
            path: self.path.clone(),
            reason: format!("{what} number {n} is too large"),
        })
    }

    /// Record one solver iteration (committed before returning). An iteration number
    /// recorded twice in one attempt keeps the later values.
    pub fn record_iteration(&mut self, it: &IterationCase) -> Result<()> {
        let iter = self.index(it.iter, "iteration")?;
        let attempt = self.index(it.attempt, "attempt")?;
        self.conn
            .execute(
                "INSERT OR REPLACE INTO iterations (attempt, iter, objective, inf_pr, inf_du, mu, alpha_pr, elapsed_s, x, g) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)",
                params![
                    attempt,
                    iter,
                    it.objective,
                    it.inf_pr,
                    it.inf_du,
                    it.mu,
                    it.alpha_pr,
                    it.elapsed_s,
                    it.x.as_deref().map(encode),
                    it.g.as_deref().map(encode),
                ],
            )
            .map_err(sql_err(&self.path, "recording an iteration"))?;
        Ok(())
    }

    /// Record the final case with its timeseries (one transaction; a second call replaces it).
    pub fn record_final(&mut self, case: &FinalCase) -> Result<()> {
        let tx = self
            .conn
            .transaction()
            .map_err(sql_err(&self.path, "starting a transaction"))?;
        tx.execute_batch(
            "DELETE FROM final_case; DELETE FROM final_values; DELETE FROM columns WHERE kind = 'solution';",
        )
        .map_err(sql_err(&self.path, "clearing the final case"))?;
        tx.execute(
            "INSERT INTO final_case (id, status, success, objective, iterations) VALUES (1, ?1, ?2, ?3, ?4)",
            params![case.status, case.success, case.objective, case.iterations as i64],
        )
        .map_err(sql_err(&self.path, "recording the final case"))?;
        for (k, v) in &case.values {
            tx.execute(
                "INSERT OR REPLACE INTO final_values (name, value) VALUES (?1, ?2)",
                params![k, v],
            )
            .map_err(sql_err(&self.path, "recording the final values"))?;
        }
        insert_columns(&tx, "solution", &case.timeseries)
            .map_err(sql_err(&self.path, "recording the timeseries"))?;
        tx.commit()
            .map_err(sql_err(&self.path, "committing the final case"))
    }

    /// Record the simulated trajectory (one transaction; a second call replaces it).
    pub fn record_simulation(&mut self, columns: &[Column]) -> Result<()> {
        let tx = self
            .conn
            .transaction()
            .map_err(sql_err(&self.path, "starting a transaction"))?;
        tx.execute("DELETE FROM columns WHERE kind = 'simulation'", [])
            .map_err(sql_err(&self.path, "clearing the simulation"))?;
        insert_columns(&tx, "simulation", columns)
            .map_err(sql_err(&self.path, "recording the simulation"))?;
        tx.commit()
            .map_err(sql_err(&self.path, "committing the simulation"))
    }
}

fn insert_columns(tx: &Connection, kind: &str, cols: &[Column]) -> rusqlite::Result<()> {
    let mut st = tx.prepare(
        "INSERT INTO columns (kind, pos, name, units, data) VALUES (?1, ?2, ?3, ?4, ?5)",
    )?;
    for (i, c) in cols.iter().enumerate() {
        st.execute(params![kind, i as i64, c.name, c.units, encode(&c.values)])?;
    }
    Ok(())
}
