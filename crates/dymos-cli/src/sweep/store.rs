//! The results file of a sweep: one SQLite file, written by one thread, and the CSV summary
//! beside it.
//!
//! Finished cases are committed in groups, one transaction per group: when
//! [`GROUP_CASES`] results are pending or [`GROUP_SECONDS`] have passed since the last
//! commit, and always at the end ([`Store::flush`], also when the store is dropped on an
//! error path). One commit costs 2-25 ms (the journal's syncs; measured on a quiet and on a
//! busy disk), so a commit per case bounded rank 0 of a large MPI run (BENCHMARKS.md,
//! "Grouped commits"). A killed batch still leaves whole cases only: the results of the
//! group being collected (fewer than [`GROUP_CASES`]) are lost and solved again by
//! `--resume`, never recorded twice.
//!
//! Tables: `sweep` (key/value: the problem, the settings every case shares, the format),
//! `cases` (the case table: `case_index` and one column per swept option), `results`
//! (`case_index`, `status`, `success`, `objective`, `iterations`, `seconds`, `message`,
//! `warm_from`: the case a warm start began from, or NULL) and
//! `outputs` (`case_index`, `name`, `value`: the problem's named results such as `t_f`).

use super::CaseResult;
use super::cases::CaseTable;
use anyhow::{Context, Result, bail};
use rusqlite::{Connection, params, types::Value};
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// Pending results that make a commit: a group of 64 costs one commit (2-25 ms) for what
/// would take 64, and a kill loses fewer than 64 cases' work.
pub const GROUP_CASES: usize = 64;

/// Time since the last commit after which the next result commits its group, so that
/// slow cases (more than this apart) are committed one by one as before: a kill then loses
/// no finished case of theirs.
pub const GROUP_SECONDS: f64 = 0.5;

/// The format written to the `sweep` table (a file of another format is not resumed).
const FORMAT: &str = "dymos-sweep 2";

/// A row of `results` as the CSV summary reads it: case, status, objective, iterations,
/// seconds.
type ResultRow = (i64, String, Option<f64>, Option<i64>, f64);

/// An open results file.
pub struct Store {
    conn: Connection,
    path: PathBuf,
    /// Finished cases not yet committed, in arrival order.
    pending: Vec<CaseResult>,
    /// When the last group was committed (or the file opened).
    last_commit: Instant,
}

/// What identifies a batch, so that `--resume` continues the same one: the problem, the
/// settings shared by every case, and the case table.
pub struct BatchKey<'a> {
    /// The problem's name (or the problem file's path).
    pub problem: &'a str,
    /// Everything else that changes a case's answer (fixed options, solver settings), as text.
    pub settings: &'a str,
    /// The cases.
    pub table: &'a CaseTable,
}

/// An SQL identifier for a column name (quoted, a quote doubled).
fn ident(name: &str) -> String {
    format!("\"{}\"", name.replace('"', "\"\""))
}

/// A case value as SQLite stores it: a number when it reads as one, else text.
fn sql_value(v: &str) -> Value {
    match v.parse::<f64>() {
        Ok(x) if x.is_finite() => Value::Real(x),
        _ => Value::Text(v.to_string()),
    }
}

impl Store {
    /// Create a new results file at `path` for `key` (an existing file is refused: it may
    /// hold a batch's results; `--resume` continues it).
    pub fn create(path: &Path, key: &BatchKey) -> Result<Self> {
        if path.exists() {
            bail!(
                "--out {}: the file exists; add --resume to continue the batch it holds, or remove it",
                path.display()
            );
        }
        if key.table.names.iter().any(|n| n == "case_index") {
            bail!("'case_index' is the results file's own column; it cannot be swept");
        }
        let mut conn =
            Connection::open(path).with_context(|| format!("--out {}", path.display()))?;
        let columns: String = key
            .table
            .names
            .iter()
            .map(|n| format!(", {}", ident(n)))
            .collect();
        let tx = conn.transaction()?;
        tx.execute_batch(&format!(
            "CREATE TABLE sweep (key TEXT PRIMARY KEY, value TEXT NOT NULL);
             CREATE TABLE cases (case_index INTEGER PRIMARY KEY{columns});
             CREATE TABLE results (case_index INTEGER PRIMARY KEY REFERENCES cases,
                 status TEXT NOT NULL, success INTEGER NOT NULL, objective REAL,
                 iterations INTEGER, seconds REAL NOT NULL, message TEXT NOT NULL,
                 warm_from INTEGER);
             CREATE TABLE outputs (case_index INTEGER NOT NULL REFERENCES cases,
                 name TEXT NOT NULL, value REAL, PRIMARY KEY (case_index, name));"
        ))?;
        for (k, v) in [
            ("format", FORMAT),
            ("problem", key.problem),
            ("settings", key.settings),
        ] {
            tx.execute("INSERT INTO sweep VALUES (?1, ?2)", params![k, v])?;
        }
        {
            let marks: String = key.table.names.iter().map(|_| ", ?").collect();
            let mut ins = tx.prepare(&format!("INSERT INTO cases VALUES (?{marks})"))?;
            for (i, row) in key.table.rows.iter().enumerate() {
                let mut vals = vec![Value::Integer(i as i64)];
                vals.extend(row.iter().map(|v| sql_value(v)));
                ins.execute(rusqlite::params_from_iter(vals))?;
            }
        }
        tx.commit()?;
        Ok(Store::new(conn, path))
    }

    /// Open the results file of an earlier run of the same batch, and the cases it has
    /// finished; a file of another problem, other settings or another case table is refused.
    pub fn resume(path: &Path, key: &BatchKey) -> Result<(Self, BTreeSet<usize>)> {
        if !path.is_file() {
            return Ok((Self::create(path, key)?, BTreeSet::new()));
        }
        let at = || format!("--resume: {}", path.display());
        let conn = Connection::open(path).with_context(at)?;
        let meta = |k: &str| -> Result<String> {
            conn.query_row("SELECT value FROM sweep WHERE key = ?1", [k], |r| r.get(0))
                .with_context(|| format!("{}: not a dymos sweep results file", at()))
        };
        if meta("format")? != FORMAT {
            bail!("{}: written in another format", at());
        }
        for (k, want) in [("problem", key.problem), ("settings", key.settings)] {
            let got = meta(k)?;
            if got != want {
                bail!(
                    "{}: the file holds a batch of {k} '{got}', this one is '{want}'; resume with the same problem and options, or write to another --out",
                    at()
                );
            }
        }
        let names: Vec<String> = {
            let st = conn.prepare("SELECT * FROM cases LIMIT 0")?;
            st.column_names().skip(1).map(|s| s.to_string()).collect()
        };
        let mut st = conn.prepare("SELECT * FROM cases ORDER BY case_index")?;
        let rows: Vec<Vec<Value>> = st
            .query_map([], |r| {
                (1..=names.len()).map(|j| r.get::<_, Value>(j)).collect()
            })?
            .collect::<Result<_, _>>()?;
        drop(st);
        let same = names == key.table.names
            && rows.len() == key.table.rows.len()
            && rows
                .iter()
                .zip(&key.table.rows)
                .all(|(got, want)| got.iter().zip(want).all(|(g, w)| *g == sql_value(w)));
        if !same {
            bail!(
                "{}: the file holds another case table ({} cases of {}); resume with the same --grid or --cases, or write to another --out",
                at(),
                rows.len(),
                names.join(", ")
            );
        }
        let done = {
            let mut st = conn.prepare("SELECT case_index FROM results")?;
            st.query_map([], |r| r.get::<_, i64>(0))?
                .map(|r| r.map(|i| i as usize))
                .collect::<Result<BTreeSet<_>, _>>()?
        };
        Ok((Store::new(conn, path), done))
    }

    /// A store over an open file, nothing pending.
    fn new(conn: Connection, path: &Path) -> Self {
        Store {
            conn,
            path: path.to_path_buf(),
            pending: Vec::new(),
            last_commit: Instant::now(),
        }
    }

    /// Record one finished case: it joins the pending group, which is committed when it
    /// holds [`GROUP_CASES`] results or [`GROUP_SECONDS`] have passed since the last
    /// commit. An error is the commit's (the group stays pending for [`flush`](Self::flush)).
    pub fn write(&mut self, r: CaseResult) -> Result<()> {
        self.pending.push(r);
        if self.pending.len() >= GROUP_CASES
            || self.last_commit.elapsed() >= Duration::from_secs_f64(GROUP_SECONDS)
        {
            self.flush()?;
        }
        Ok(())
    }

    /// Commit the pending results, each result row with its named outputs, in one
    /// transaction (in case order, so the file's rows do not depend on the order the cases
    /// finished in). On an error nothing of the group is written and it stays pending.
    pub fn flush(&mut self) -> Result<()> {
        if self.pending.is_empty() {
            return Ok(());
        }
        self.pending.sort_by_key(|r| r.index);
        let tx = self.conn.transaction()?;
        {
            let mut row =
                tx.prepare("INSERT INTO results VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)")?;
            let mut out = tx.prepare("INSERT INTO outputs VALUES (?1, ?2, ?3)")?;
            for r in &self.pending {
                row.execute(params![
                    r.index as i64,
                    r.status,
                    r.success,
                    r.objective,
                    r.iterations.map(|n| n as i64),
                    r.seconds,
                    r.message,
                    r.warm_from.map(|n| n as i64)
                ])?;
                for (name, value) in &r.outputs {
                    out.execute(params![r.index as i64, name, value])?;
                }
            }
        }
        tx.commit()
            .with_context(|| format!("writing {}", self.path.display()))?;
        self.pending.clear();
        self.last_commit = Instant::now();
        Ok(())
    }

    /// `(case, converged, objective)` of every finished case, in case order.
    pub fn objectives(&self) -> Result<Vec<(usize, bool, Option<f64>)>> {
        let mut st = self
            .conn
            .prepare("SELECT case_index, success, objective FROM results ORDER BY case_index")?;
        let rows = st
            .query_map([], |r| {
                Ok((r.get::<_, i64>(0)? as usize, r.get(1)?, r.get(2)?))
            })?
            .collect::<Result<_, _>>()?;
        Ok(rows)
    }

    /// Write the CSV summary of every finished case to `csv`: `case`, the swept options, then
    /// `status`, `objective`, `iterations`, `seconds`, then the named outputs (the union of
    /// their names in order of first appearance; `result.NAME` for one named as a swept
    /// option), one row per case in case order.
    pub fn write_csv(&self, table: &CaseTable, csv: &Path) -> Result<usize> {
        let mut outputs: Vec<String> = Vec::new();
        {
            let mut st = self
                .conn
                .prepare("SELECT name FROM outputs ORDER BY case_index, rowid")?;
            for n in st.query_map([], |r| r.get::<_, String>(0))? {
                let n = n?;
                if !outputs.contains(&n) {
                    outputs.push(n);
                }
            }
        }
        let mut text = String::from("case");
        for n in table.names.iter().chain(
            ["status", "objective", "iterations", "seconds"]
                .iter()
                .map(|s| s.to_string())
                .collect::<Vec<_>>()
                .iter(),
        ) {
            text += &format!(",{n}");
        }
        for n in &outputs {
            // A named result of a swept option's name (the brachistochrone's `x_f`) gets its
            // own column name, so that no two columns share one.
            match table.names.contains(n) {
                true => text += &format!(",result.{n}"),
                false => text += &format!(",{n}"),
            }
        }
        text.push('\n');
        let mut st = self.conn.prepare(
            "SELECT case_index, status, objective, iterations, seconds FROM results ORDER BY case_index",
        )?;
        let mut out_of = self
            .conn
            .prepare("SELECT name, value FROM outputs WHERE case_index = ?1")?;
        let rows: Vec<ResultRow> = st
            .query_map([], |r| {
                Ok((r.get(0)?, r.get(1)?, r.get(2)?, r.get(3)?, r.get(4)?))
            })?
            .collect::<Result<_, _>>()?;
        let num = |x: Option<f64>| x.map_or(String::new(), |x| format!("{x}"));
        for (i, status, obj, iters, secs) in &rows {
            let vals: Vec<(String, Option<f64>)> = out_of
                .query_map([i], |r| Ok((r.get(0)?, r.get(1)?)))?
                .collect::<Result<_, _>>()?;
            text += &i.to_string();
            for v in &table.rows[*i as usize] {
                text += &format!(",{v}");
            }
            text += &format!(
                ",{status},{},{},{secs:.3}",
                num(*obj),
                iters.map_or(String::new(), |n| n.to_string())
            );
            for n in &outputs {
                let v = vals.iter().find(|(m, _)| m == n).and_then(|(_, v)| *v);
                text += &format!(",{}", num(v));
            }
            text.push('\n');
        }
        std::fs::write(csv, text).with_context(|| format!("writing {}", csv.display()))?;
        Ok(rows.len())
    }
}

/// A store dropped with results pending (an error path that returned before
/// [`Store::flush`]) commits them, so that what was solved is kept; an error here has no
/// one to go to, and the group is then solved again by `--resume`.
impl Drop for Store {
    fn drop(&mut self) {
        let _ = self.flush();
    }
}
