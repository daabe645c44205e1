//! Reading a recording back, also while it is being written or after its writer was killed.

use crate::error::{RecorderError, Result, sql_err};
use crate::schema::{FORMAT, OLDEST_READABLE, SCHEMA_VERSION, decode};
use crate::types::{AttemptRecord, CaseId, CaseSummary, Column, FinalCase, IterationCase, RunInfo};
use rusqlite::{Connection, OpenFlags, OptionalExtension, Row};
use std::path::Path;

/// Reads a recording written by [`CaseRecorder`](crate::CaseRecorder).
#[derive(Debug)]
pub struct CaseReader {
    conn: Connection,
    path: String,
    /// The file's schema version (see [`crate::schema`]).
    version: i64,
}

impl CaseReader {
    /// Open `path` and check that it is a recording of a schema version this build reads
    /// ([`OLDEST_READABLE`] to [`SCHEMA_VERSION`]). Opening does
    /// not create a file; a file that is no SQLite database, or one without the recorder's
    /// tables, is an error, never a panic.
    pub fn open(path: impl AsRef<Path>) -> Result<Self> {
        let p = path.as_ref();
        let name = p.display().to_string();
        let not = |reason: &str| RecorderError::NotARecording {
            path: name.clone(),
            reason: reason.into(),
        };
        if p.is_dir() {
            return Err(RecorderError::IsADirectory { path: name });
        }
        if !p.is_file() {
            return Err(not("no such file"));
        }
        if p.metadata().is_ok_and(|m| m.len() == 0) {
            return Err(not(
                "the file is empty: nothing was ever written to it (a recording holds its tables from the moment it appears)",
            ));
        }
        // Read-write when allowed, so that the log of a killed writer is recovered;
        // SQLite falls back to read-only for a write-protected file.
        let flags = OpenFlags::SQLITE_OPEN_READ_WRITE | OpenFlags::SQLITE_OPEN_NO_MUTEX;
        let conn = Connection::open_with_flags(p, flags).map_err(|source| RecorderError::Open {
            path: name.clone(),
            source,
        })?;
        // A writer commits in milliseconds; wait for it rather than fail.
        let _ = conn.busy_timeout(std::time::Duration::from_secs(5));
        let meta: std::result::Result<(String, i64), rusqlite::Error> =
            conn.query_row("SELECT format, version FROM meta", [], |r| {
                Ok((r.get(0)?, r.get(1)?))
            });
        let version = match meta {
            Ok((format, version)) if format == FORMAT => {
                if !(OLDEST_READABLE..=SCHEMA_VERSION).contains(&version) {
                    return Err(RecorderError::UnsupportedVersion {
                        path: name,
                        found: version,
                        supported: SCHEMA_VERSION,
                    });
                }
                version
            }
            Ok((format, _)) => {
                return Err(RecorderError::NotARecording {
                    path: name,
                    reason: format!("its meta table says '{format}'"),
                });
            }
            Err(rusqlite::Error::SqliteFailure(f, _))
                if f.code == rusqlite::ErrorCode::NotADatabase =>
            {
                return Err(not("it is not an SQLite database"));
            }
            Err(e) => {
                return Err(not(&format!(
                    "an SQLite database without the recorder's meta table: {e}"
                )));
            }
        };
        Ok(CaseReader {
            conn,
            path: name,
            version,
        })
    }

    /// The file's schema version.
    pub fn version(&self) -> i64 {
        self.version
    }

    /// The iterations' attempt column and order (version 1 has one attempt, 0).
    fn attempt_order(&self) -> (&'static str, &'static str) {
        if self.version >= 2 {
            ("attempt", "ORDER BY attempt, iter")
        } else {
            ("0", "ORDER BY iter")
        }
    }

    /// The solves of the run in order (the first attempt and each recovery retry), as
    /// recorded when each started; empty for a version-1 file.
    pub fn attempts(&self) -> Result<Vec<AttemptRecord>> {
        if self.version < 2 {
            return Ok(Vec::new());
        }
        let mut st = self
            .conn
            .prepare("SELECT attempt, description, backend FROM attempts ORDER BY attempt")
            .map_err(sql_err(&self.path, "reading the attempts"))?;
        let rows: Vec<(i64, String, String)> = st
            .query_map([], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))
            .and_then(|rows| rows.collect())
            .map_err(sql_err(&self.path, "reading the attempts"))?;
        Ok(rows
            .into_iter()
            .map(|(a, description, backend)| AttemptRecord {
                attempt: a.max(0) as usize,
                description,
                backend,
            })
            .collect())
    }

    /// The file being read.
    pub fn path(&self) -> &str {
        &self.path
    }

    fn corrupt(&self, reason: String) -> RecorderError {
        RecorderError::Corrupt {
            path: self.path.clone(),
            reason,
        }
    }

    /// What the run was, when it was recorded.
    pub fn run_info(&self) -> Result<Option<RunInfo>> {
        let head = self
            .conn
            .query_row(
                "SELECT problem, solver, deriv_mode, dymos_version, started_unix_s FROM run WHERE id = 1",
                [],
                |r| {
                    Ok((
                        r.get::<_, String>(0)?,
                        r.get::<_, String>(1)?,
                        r.get::<_, String>(2)?,
                        r.get::<_, String>(3)?,
                        r.get::<_, f64>(4)?,
                    ))
                },
            )
            .optional()
            .map_err(sql_err(&self.path, "reading the run"))?;
        let Some((problem, solver, deriv_mode, dymos_version, started_unix_s)) = head else {
            return Ok(None);
        };
        let options = self
            .strings("SELECT name, value FROM run_options ORDER BY name")
            .map_err(sql_err(&self.path, "reading the options"))?;
        let names = |kind: &str| -> Result<Vec<String>> {
            let mut st = self
                .conn
                .prepare("SELECT name FROM nlp_names WHERE kind = ?1 ORDER BY idx")
                .map_err(sql_err(&self.path, "reading the NLP names"))?;
            st.query_map([kind], |r| r.get(0))
                .and_then(|rows| rows.collect())
                .map_err(sql_err(&self.path, "reading the NLP names"))
        };
        Ok(Some(RunInfo {
            problem,
            solver,
            deriv_mode,
            options,
            dymos_version,
            started_unix_s,
            x_names: names("x")?,
            g_names: names("g")?,
        }))
    }

    fn strings(&self, q: &str) -> rusqlite::Result<Vec<(String, String)>> {
        let mut st = self.conn.prepare(q)?;
        st.query_map([], |r| Ok((r.get(0)?, r.get(1)?)))?.collect()
    }

    /// Every recorded iteration, in order (by attempt, then iteration).
    pub fn iterations(&self) -> Result<Vec<IterationCase>> {
        self.iterations_where("")
    }

    /// The `n`-th recorded iteration (from 0, over the attempts in order: the iteration
    /// number itself when the run solved once), if recorded.
    pub fn iteration(&self, n: usize) -> Result<Option<IterationCase>> {
        Ok(self
            .iterations_where(&format!("LIMIT 1 OFFSET {}", n as i64))?
            .pop())
    }

    /// The number of recorded iterations (cheap: no vectors are read).
    pub fn iteration_count(&self) -> Result<usize> {
        self.conn
            .query_row("SELECT COUNT(*) FROM iterations", [], |r| {
                r.get::<_, i64>(0)
            })
            .map(|n| n.max(0) as usize)
            .map_err(sql_err(&self.path, "counting the iterations"))
    }

    fn iterations_where(&self, limit: &str) -> Result<Vec<IterationCase>> {
        let (attempt, order) = self.attempt_order();
        let q = format!(
            "SELECT iter, objective, inf_pr, inf_du, mu, alpha_pr, elapsed_s, x, g, {attempt} FROM iterations {order} {limit}"
        );
        let mut st = self
            .conn
            .prepare(&q)
            .map_err(sql_err(&self.path, "reading the iterations"))?;
        type Raw = (i64, [Option<f64>; 6], Option<Vec<u8>>, Option<Vec<u8>>, i64);
        let raw: Vec<Raw> = st
            .query_map([], |r: &Row<'_>| {
                let f = |i| r.get::<_, Option<f64>>(i);
                Ok((
                    r.get(0)?,
                    [f(1)?, f(2)?, f(3)?, f(4)?, f(5)?, f(6)?],
                    r.get(7)?,
                    r.get(8)?,
                    r.get(9)?,
                ))
            })
            .and_then(|rows| rows.collect())
            .map_err(sql_err(&self.path, "reading the iterations"))?;
        raw.into_iter()
            .map(|(iter, v, x, g, attempt)| {
                let iter = usize::try_from(iter)
                    .map_err(|_| self.corrupt(format!("negative iteration number {iter}")))?;
                let vec = |b: Option<Vec<u8>>, what: &str| -> Result<Option<Vec<f64>>> {
                    b.map(|b| {
                        decode(&b).ok_or_else(|| {
                            self.corrupt(format!(
                                "iteration {iter}: {what} has {} bytes, not a multiple of 8",
                                b.len()
                            ))
                        })
                    })
                    .transpose()
                };
                let n = |o: Option<f64>| o.unwrap_or(f64::NAN);
                Ok(IterationCase {
                    attempt: attempt.max(0) as usize,
                    iter,
                    objective: n(v[0]),
                    inf_pr: n(v[1]),
                    inf_du: n(v[2]),
                    mu: n(v[3]),
                    alpha_pr: n(v[4]),
                    elapsed_s: n(v[5]),
                    x: vec(x, "x")?,
                    g: vec(g, "g")?,
                })
            })
            .collect()
    }

    /// The final case, or `None` when the run did not finish (or was killed).
    pub fn final_case(&self) -> Result<Option<FinalCase>> {
        let head = self
            .conn
            .query_row(
                "SELECT status, success, objective, iterations FROM final_case WHERE id = 1",
                [],
                |r| {
                    Ok((
                        r.get::<_, String>(0)?,
                        r.get::<_, bool>(1)?,
                        r.get::<_, Option<f64>>(2)?,
                        r.get::<_, i64>(3)?,
                    ))
                },
            )
            .optional()
            .map_err(sql_err(&self.path, "reading the final case"))?;
        let Some((status, success, objective, iterations)) = head else {
            return Ok(None);
        };
        let mut st = self
            .conn
            .prepare("SELECT name, value FROM final_values ORDER BY name")
            .map_err(sql_err(&self.path, "reading the final values"))?;
        let values = st
            .query_map([], |r| {
                Ok((r.get::<_, String>(0)?, r.get::<_, Option<f64>>(1)?))
            })
            .and_then(|rows| rows.collect::<rusqlite::Result<Vec<_>>>())
            .map_err(sql_err(&self.path, "reading the final values"))?
            .into_iter()
            .map(|(k, v)| (k, v.unwrap_or(f64::NAN)))
            .collect();
        Ok(Some(FinalCase {
            status,
            success,
            objective: objective.unwrap_or(f64::NAN),
            iterations: usize::try_from(iterations)
                .map_err(|_| self.corrupt(format!("negative iteration count {iterations}")))?,
            values,
            timeseries: self.columns("solution")?,
        }))
    }

    /// The final case's timeseries (empty when there is no final case or no timeseries).
    pub fn timeseries(&self) -> Result<Vec<Column>> {
        self.columns("solution")
    }

    /// The simulated trajectory (empty when none was recorded).
    pub fn simulation(&self) -> Result<Vec<Column>> {
        self.columns("simulation")
    }

    fn columns(&self, kind: &str) -> Result<Vec<Column>> {
        let mut st = self
            .conn
            .prepare("SELECT name, units, data FROM columns WHERE kind = ?1 ORDER BY pos")
            .map_err(sql_err(&self.path, "reading the timeseries"))?;
        let raw: Vec<(String, Option<String>, Vec<u8>)> = st
            .query_map([kind], |r| Ok((r.get(0)?, r.get(1)?, r.get(2)?)))
            .and_then(|rows| rows.collect())
            .map_err(sql_err(&self.path, "reading the timeseries"))?;
        raw.into_iter()
            .map(|(name, units, data)| {
                let values = decode(&data).ok_or_else(|| {
                    self.corrupt(format!(
                        "column {name} has {} bytes, not a multiple of 8",
                        data.len()
                    ))
                })?;
                Ok(Column {
                    name,
                    units,
                    values,
                })
            })
            .collect()
    }

    /// Every case, iterations first then the final one (when there is one).
    pub fn cases(&self) -> Result<Vec<CaseSummary>> {
        let (attempt, order) = self.attempt_order();
        let mut st = self
            .conn
            .prepare(&format!(
                "SELECT iter, objective, inf_pr, inf_du, {attempt} FROM iterations {order}"
            ))
            .map_err(sql_err(&self.path, "listing the cases"))?;
        let mut out: Vec<CaseSummary> = st
            .query_map([], |r| {
                let f = |i| r.get::<_, Option<f64>>(i).map(|v| v.unwrap_or(f64::NAN));
                let n = |i| r.get::<_, i64>(i).map(|v| v.max(0) as usize);
                Ok(CaseSummary {
                    id: CaseId::Iteration(0),
                    attempt: n(4)?,
                    iter: n(0)?,
                    objective: f(1)?,
                    inf_pr: f(2)?,
                    inf_du: f(3)?,
                })
            })
            .and_then(|rows| rows.collect())
            .map_err(sql_err(&self.path, "listing the cases"))?;
        for (k, c) in out.iter_mut().enumerate() {
            c.id = CaseId::Iteration(k);
        }
        let fin = self
            .conn
            .query_row("SELECT objective FROM final_case WHERE id = 1", [], |r| {
                r.get::<_, Option<f64>>(0)
            })
            .optional()
            .map_err(sql_err(&self.path, "listing the cases"))?;
        if let Some(obj) = fin {
            out.push(CaseSummary {
                id: CaseId::Final,
                attempt: 0,
                iter: 0,
                objective: obj.unwrap_or(f64::NAN),
                inf_pr: f64::NAN,
                inf_du: f64::NAN,
            });
        }
        Ok(out)
    }
}
