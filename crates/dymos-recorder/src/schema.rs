//! The SQL schema (version [`SCHEMA_VERSION`]) and the encoding of vectors.
//!
//! Tables:
//!
//! | table | one row per | columns |
//! | --- | --- | --- |
//! | `meta` | file | `format` (always [`FORMAT`]), `version` |
//! | `run` | file (`id = 1`) | `problem`, `solver`, `deriv_mode`, `dymos_version`, `started_unix_s` |
//! | `run_options` | option | `name`, `value` |
//! | `nlp_names` | NLP variable or constraint entry | `kind` (`x` or `g`), `idx`, `name` |
//! | `attempts` | solve of the run (the first attempt, each recovery retry) | `attempt` (key, from 0), `description`, `backend` |
//! | `iterations` | solver iteration | `attempt`, `iter` (key together), `objective`, `inf_pr`, `inf_du`, `mu`, `alpha_pr`, `elapsed_s`, `x`, `g` |
//! | `final_case` | file (`id = 1`) | `status`, `success` (0/1), `objective`, `iterations` |
//! | `final_values` | named result | `name`, `value` |
//! | `columns` | timeseries column | `kind` (`solution` or `simulation`), `pos`, `name`, `units`, `data` |
//!
//! Vectors (`x`, `g`, `data`) are BLOBs of little-endian IEEE-754 doubles, 8 bytes per
//! value; `x` and `g` are NULL when the iterate was not available. `x` and `g` are in model
//! units, in the order of `nlp_names`.
//!
//! Version 2 added the `attempts` table and the `attempt` column of `iterations`: a run
//! whose first solve fails is retried (recovery), and each retry counts its iterations from
//! 0 again; in version 1 a retry's iterations replaced the first attempt's. Version 1
//! files are still read, as one attempt (every iteration in attempt 0, no `attempts` rows).

/// The version of the schema this build writes (and the newest it reads).
pub const SCHEMA_VERSION: i64 = 2;

/// The oldest schema version this build reads.
pub const OLDEST_READABLE: i64 = 1;

/// The `meta.format` text that marks a dymos-rs recording.
pub const FORMAT: &str = "dymos-rs case recording";

/// The statements that create an empty recording.
pub(crate) const CREATE: &str = "
CREATE TABLE meta (format TEXT NOT NULL, version INTEGER NOT NULL);
CREATE TABLE run (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    problem TEXT NOT NULL, solver TEXT NOT NULL, deriv_mode TEXT NOT NULL,
    dymos_version TEXT NOT NULL, started_unix_s REAL NOT NULL);
CREATE TABLE run_options (name TEXT PRIMARY KEY, value TEXT NOT NULL);
CREATE TABLE nlp_names (kind TEXT NOT NULL, idx INTEGER NOT NULL, name TEXT NOT NULL,
    PRIMARY KEY (kind, idx));
CREATE TABLE attempts (attempt INTEGER PRIMARY KEY, description TEXT NOT NULL,
    backend TEXT NOT NULL);
CREATE TABLE iterations (
    attempt INTEGER NOT NULL DEFAULT 0, iter INTEGER NOT NULL, objective REAL, inf_pr REAL,
    inf_du REAL, mu REAL, alpha_pr REAL, elapsed_s REAL, x BLOB, g BLOB,
    PRIMARY KEY (attempt, iter));
CREATE TABLE final_case (
    id INTEGER PRIMARY KEY CHECK (id = 1),
    status TEXT NOT NULL, success INTEGER NOT NULL, objective REAL, iterations INTEGER NOT NULL);
CREATE TABLE final_values (name TEXT PRIMARY KEY, value REAL);
CREATE TABLE columns (kind TEXT NOT NULL, pos INTEGER NOT NULL, name TEXT NOT NULL,
    units TEXT, data BLOB NOT NULL, PRIMARY KEY (kind, pos));
";

/// Encode a vector as a BLOB.
pub(crate) fn encode(v: &[f64]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// Decode a BLOB written by [`encode`]; `None` when its length is not a multiple of 8.
pub(crate) fn decode(b: &[u8]) -> Option<Vec<f64>> {
    if !b.len().is_multiple_of(8) {
        return None;
    }
    Some(
        b.chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap_or([0; 8])))
            .collect(),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vectors_round_trip_bit_for_bit() {
        let v = [
            0.0,
            -1.5,
            f64::MAX,
            f64::MIN_POSITIVE,
            f64::INFINITY,
            1e-300,
        ];
        assert_eq!(decode(&encode(&v)).unwrap(), v);
        let nan = decode(&encode(&[f64::NAN])).unwrap();
        assert!(nan[0].is_nan());
        assert!(decode(&[0u8; 7]).is_none());
        assert_eq!(decode(&[]).unwrap(), Vec::<f64>::new());
    }
}
