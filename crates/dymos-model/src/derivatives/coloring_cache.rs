//! The coloring cache: a total Jacobian whose sparsity has not changed reuses its coloring.
//!
//! Colorings are keyed on a stable hash of the sparsity pattern, the requested mode and
//! [`COLORING_FORMAT`]. They are kept in memory for the life of the process (repeated
//! solves, the `--compare-derivatives` loop, benches) and, when a directory is set with
//! [`ColoringCache::set_dir`], on disk as `coloring-<key>.json`. Nothing loaded is trusted
//! blindly: a colouring from memory must be of an equal pattern, and one read from disk is
//! rebuilt from its colors and validated against the pattern
//! ([`Coloring::from_colors`]); a file that is corrupt or does not fit is ignored with a
//! warning and overwritten with the recomputed coloring.

use dymos_sparse::{Coloring, ColoringMode, Fnv64, Pattern};
use serde_json::{Value, json};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Mutex, MutexGuard};

/// Version of the cache key and of the file format; bump it when the coloring algorithms
/// or the format change, so that old entries are not used.
pub const COLORING_FORMAT: u64 = 1;

/// Where the coloring of a total Jacobian came from.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum ColoringSource {
    /// Computed by this setup.
    #[default]
    Computed,
    /// Reused from the in-process cache.
    Memory,
    /// Read from this cache file (and validated).
    Disk(PathBuf),
}

impl std::fmt::Display for ColoringSource {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ColoringSource::Computed => f.write_str("computed"),
            ColoringSource::Memory => f.write_str("cached (memory)"),
            ColoringSource::Disk(p) => write!(f, "cached ({})", p.display()),
        }
    }
}

/// The process-wide settings and in-memory store of the coloring cache.
#[derive(Debug)]
pub struct ColoringCache;

struct State {
    enabled: bool,
    dir: Option<PathBuf>,
    memory: BTreeMap<u64, Coloring>,
}

static STATE: Mutex<State> = Mutex::new(State {
    enabled: true,
    dir: None,
    memory: BTreeMap::new(),
});

fn state() -> MutexGuard<'static, State> {
    STATE.lock().unwrap_or_else(|e| e.into_inner())
}

/// The result of a cache lookup-or-compute.
pub(crate) struct Cached {
    pub coloring: Coloring,
    pub source: ColoringSource,
    /// Why a cache file was not used (or could not be written).
    pub warning: Option<String>,
}

impl ColoringCache {
    /// Turn the cache on or off (memory and disk; on by default). Off, every setup
    /// computes its coloring.
    pub fn set_enabled(on: bool) {
        state().enabled = on;
    }

    /// Also keep colorings on disk in `dir` (created when first written); `None` (the
    /// default): memory only.
    pub fn set_dir(dir: Option<PathBuf>) {
        state().dir = dir;
    }

    /// Forget the colorings kept in memory.
    pub fn clear_memory() {
        state().memory.clear();
    }

    /// The cache key of `pattern` colored in `mode` (`None`: the automatic choice).
    pub fn key(pattern: &Pattern, mode: Option<ColoringMode>) -> u64 {
        let tag = match mode {
            None => 0,
            Some(ColoringMode::ForwardUncolored) => 1,
            Some(ColoringMode::ReverseUncolored) => 2,
            Some(ColoringMode::Forward) => 3,
            Some(ColoringMode::Reverse) => 4,
            Some(ColoringMode::Bidirectional) => 5,
        };
        let mut h = Fnv64::default();
        h.word(COLORING_FORMAT)
            .word(tag)
            .word(pattern.fingerprint());
        h.finish()
    }

    /// The file name of a key: `coloring-<16 hex digits>.json`.
    pub fn file_name(key: u64) -> String {
        format!("coloring-{key:016x}.json")
    }

    /// The coloring of `pattern` in `mode`, from the cache when possible.
    pub(crate) fn get_or_compute(
        pattern: &Pattern,
        mode: Option<ColoringMode>,
        compute: impl FnOnce() -> Coloring,
    ) -> Cached {
        let (enabled, dir) = {
            let s = state();
            (s.enabled, s.dir.clone())
        };
        if !enabled {
            return Cached {
                coloring: compute(),
                source: ColoringSource::Computed,
                warning: None,
            };
        }
        let key = ColoringCache::key(pattern, mode);
        if let Some(c) = state().memory.get(&key)
            && c.pattern() == pattern
        {
            return Cached {
                coloring: c.clone(),
                source: ColoringSource::Memory,
                warning: None,
            };
        }
        let mut warning = None;
        let path = dir.as_ref().map(|d| d.join(ColoringCache::file_name(key)));
        if let Some(path) = &path
            && path.exists()
        {
            match load(path, pattern, mode) {
                Ok(c) => {
                    state().memory.insert(key, c.clone());
                    return Cached {
                        coloring: c,
                        source: ColoringSource::Disk(path.clone()),
                        warning: None,
                    };
                }
                Err(why) => {
                    warning = Some(format!(
                        "ignoring the coloring cache file {}: {why}; recomputing the coloring",
                        path.display()
                    ))
                }
            }
        }
        let coloring = compute();
        if let Some(path) = &path
            && let Err(e) = save(path, &coloring, mode)
        {
            let w = format!(
                "could not write the coloring cache file {}: {e}",
                path.display()
            );
            warning = Some(match warning {
                Some(before) => format!("{before}; {w}"),
                None => w,
            });
        }
        state().memory.insert(key, coloring.clone());
        Cached {
            coloring,
            source: ColoringSource::Computed,
            warning,
        }
    }
}

fn mode_name(mode: Option<ColoringMode>) -> &'static str {
    match mode {
        None => "auto",
        Some(ColoringMode::ForwardUncolored) => "fwd-uncolored",
        Some(ColoringMode::ReverseUncolored) => "rev-uncolored",
        Some(ColoringMode::Forward) => "fwd",
        Some(ColoringMode::Reverse) => "rev",
        Some(ColoringMode::Bidirectional) => "bidirectional",
    }
}

fn mode_of(name: &str) -> Option<ColoringMode> {
    ColoringMode::ALL
        .into_iter()
        .find(|&m| mode_name(Some(m)) == name)
}

/// Colors as JSON: the color, or `-1` for "not seeded".
fn colors_json(c: &[Option<usize>]) -> Value {
    Value::Array(
        c.iter()
            .map(|x| x.map_or(json!(-1), |v| json!(v)))
            .collect(),
    )
}

fn colors_from(v: &Value, what: &str) -> Result<Vec<Option<usize>>, String> {
    let a = v
        .as_array()
        .ok_or_else(|| format!("'{what}' is not an array"))?;
    a.iter()
        .map(|x| match x.as_i64() {
            Some(-1) => Ok(None),
            Some(c) if c >= 0 => Ok(Some(c as usize)),
            _ => Err(format!("'{what}' holds {x}, not a color")),
        })
        .collect()
}

fn save(path: &Path, c: &Coloring, requested: Option<ColoringMode>) -> std::io::Result<()> {
    let p = c.pattern();
    let j = json!({
        "format": COLORING_FORMAT,
        "requested": mode_name(requested),
        "mode": mode_name(Some(c.mode())),
        "nrows": p.nrows(),
        "ncols": p.ncols(),
        "nnz": p.nnz(),
        "fingerprint": format!("{:016x}", p.fingerprint()),
        "n_fwd": c.n_fwd(),
        "n_rev": c.n_rev(),
        "col_colors": colors_json(c.col_colors()),
        "row_colors": colors_json(c.row_colors()),
    });
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir)?;
    }
    // Write then rename, so that a reader never sees half a file.
    let tmp = path.with_extension(format!("json.tmp{}", std::process::id()));
    std::fs::write(&tmp, j.to_string())?;
    std::fs::rename(&tmp, path)
}

fn load(path: &Path, p: &Pattern, requested: Option<ColoringMode>) -> Result<Coloring, String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let j: Value = serde_json::from_str(&text).map_err(|e| format!("not JSON ({e})"))?;
    let field = |k: &str| j.get(k).ok_or_else(|| format!("no '{k}'"));
    let num = |k: &str| {
        field(k)?
            .as_u64()
            .ok_or_else(|| format!("'{k}' is not a count"))
    };
    if num("format")? != COLORING_FORMAT {
        return Err(format!(
            "format {} is not {COLORING_FORMAT}",
            num("format")?
        ));
    }
    if field("requested")?.as_str() != Some(mode_name(requested)) {
        return Err(format!("it is for mode {}", field("requested")?));
    }
    let shape = (num("nrows")?, num("ncols")?, num("nnz")?);
    if shape != (p.nrows() as u64, p.ncols() as u64, p.nnz() as u64) {
        return Err(format!(
            "it is for a {}x{} Jacobian with {} nonzeros, not {}x{} with {}",
            shape.0,
            shape.1,
            shape.2,
            p.nrows(),
            p.ncols(),
            p.nnz()
        ));
    }
    if field("fingerprint")?.as_str() != Some(&format!("{:016x}", p.fingerprint())) {
        return Err("it is for another sparsity pattern".into());
    }
    let mode = field("mode")?
        .as_str()
        .and_then(mode_of)
        .ok_or("'mode' is not a mode")?;
    let cols = colors_from(field("col_colors")?, "col_colors")?;
    let rows = colors_from(field("row_colors")?, "row_colors")?;
    Coloring::from_colors(mode, p.clone(), cols, rows).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pattern no other test colors (a tridiagonal of an unusual size).
    fn pattern() -> Pattern {
        let n: usize = 1013;
        let e = (0..n).flat_map(|i| [(i, i), (i, i.saturating_sub(1)), (i, (i + 1).min(n - 1))]);
        Pattern::new(n, n, e).unwrap()
    }

    #[test]
    fn a_second_lookup_reuses_the_coloring_and_a_file_is_validated() {
        let p = pattern();
        let mode = Some(ColoringMode::Forward);
        let first = ColoringCache::get_or_compute(&p, mode, || Coloring::forward(&p));
        let mut called = false;
        let second = ColoringCache::get_or_compute(&p, mode, || {
            called = true;
            Coloring::forward(&p)
        });
        if state().enabled {
            assert!(!called);
            assert_eq!(second.source, ColoringSource::Memory);
        }
        assert_eq!(second.coloring.n_fwd(), first.coloring.n_fwd());
        assert_eq!(first.coloring.n_fwd(), 3);

        // The file format round-trips, and a file for another pattern is refused.
        let dir = std::env::temp_dir().join(format!("dymos-cache-unit-{}", std::process::id()));
        let path = dir.join(ColoringCache::file_name(ColoringCache::key(&p, mode)));
        save(&path, &first.coloring, mode).unwrap();
        let back = load(&path, &p, mode).unwrap();
        assert_eq!(back.col_colors(), first.coloring.col_colors());
        // Same shape and nonzero count, one nonzero moved.
        let moved = p.entries().map(|e| if e == (0, 0) { (0, 5) } else { e });
        let other = Pattern::new(1013, 1013, moved).unwrap();
        assert_eq!(other.nnz(), p.nnz());
        let why = load(&path, &other, mode).unwrap_err();
        assert!(why.contains("another sparsity"), "{why}");
        let diagonal = Pattern::new(1013, 1013, (0..1013).map(|i| (i, i))).unwrap();
        let why = load(&path, &diagonal, mode).unwrap_err();
        assert!(why.contains("nonzeros"), "{why}");
        assert!(load(&path, &p, None).unwrap_err().contains("mode"));
        let _ = std::fs::remove_dir_all(&dir);
    }
}
