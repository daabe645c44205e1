//! The case table of a sweep: named columns and one row of values per case, from
//! `--grid name=lo:hi:n` specifications (their Cartesian product) or a CSV file.

use anyhow::{Context, Result, bail};
use std::path::Path;

/// The cases of a batch: `names` are the swept options, each row gives one value per name
/// (as text, passed to the problem as `dymos run` passes `--NAME VALUE`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct CaseTable {
    /// The swept option names, in column order.
    pub names: Vec<String>,
    /// One row per case; case `i` is `rows[i]`.
    pub rows: Vec<Vec<String>>,
}

/// The most cases a table may hold (a grid of many dimensions grows fast; past this a typo
/// such as `n = 1000` in three grids is far more likely than intent).
pub const MAX_CASES: usize = 1_000_000;

impl CaseTable {
    /// The Cartesian product of the grids `name=lo:hi:n` (`n` values evenly spaced from `lo`
    /// to `hi`, both included); the first grid varies slowest.
    pub fn from_grids(specs: &[String]) -> Result<Self> {
        let mut names = Vec::new();
        let mut axes = Vec::new();
        for spec in specs {
            let (name, values) = parse_grid(spec)?;
            check_name(&name, &names, "--grid")?;
            names.push(name);
            axes.push(values);
        }
        let total = axes
            .iter()
            .try_fold(1usize, |acc, a| acc.checked_mul(a.len()))
            .filter(|&n| n <= MAX_CASES);
        let Some(total) = total else {
            bail!("--grid: the grids make more than {MAX_CASES} cases; use fewer points");
        };
        let mut rows = Vec::with_capacity(total);
        for k in 0..total {
            let mut rest = k;
            let mut row = vec![String::new(); axes.len()];
            for (j, axis) in axes.iter().enumerate().rev() {
                row[j] = axis[rest % axis.len()].clone();
                rest /= axis.len();
            }
            rows.push(row);
        }
        Ok(CaseTable { names, rows })
    }

    /// The cases of a CSV file: a header row of option names, then one row of values per
    /// case (no quoting; blank lines and lines starting with `#` are skipped).
    pub fn from_csv(path: &Path) -> Result<Self> {
        let text = std::fs::read_to_string(path)
            .with_context(|| format!("--cases: reading {}", path.display()))?;
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let at = |line: usize| format!("--cases {}:{line}", path.display());
        let Some((hl, header)) = lines.next() else {
            bail!(
                "--cases {}: no header row (the first line names the options, e.g. x_f,segments)",
                path.display()
            );
        };
        let mut names: Vec<String> = Vec::new();
        for field in fields(header, &at(hl))? {
            check_name(&field, &names, &at(hl))?;
            names.push(field);
        }
        let mut rows = Vec::new();
        for (line, l) in lines {
            let row = fields(l, &at(line))?;
            if row.len() != names.len() {
                bail!(
                    "{}: {} values for {} columns ({})",
                    at(line),
                    row.len(),
                    names.len(),
                    names.join(", ")
                );
            }
            if let Some(j) = row.iter().position(String::is_empty) {
                bail!("{}: the value of '{}' is empty", at(line), names[j]);
            }
            rows.push(row);
        }
        if rows.is_empty() {
            bail!("--cases {}: no cases after the header row", path.display());
        }
        if rows.len() > MAX_CASES {
            bail!("--cases {}: more than {MAX_CASES} cases", path.display());
        }
        Ok(CaseTable { names, rows })
    }

    /// Case `i` as `(name, value)` pairs.
    pub fn case(&self, i: usize) -> impl Iterator<Item = (&str, &str)> {
        self.names
            .iter()
            .map(String::as_str)
            .zip(self.rows[i].iter().map(String::as_str))
    }

    /// Case `i` as `name=value` joined by spaces, for messages.
    pub fn label(&self, i: usize) -> String {
        self.case(i)
            .map(|(n, v)| format!("{n}={v}"))
            .collect::<Vec<_>>()
            .join(" ")
    }
}

/// The comma-separated fields of a CSV line, trimmed; a quote is refused (not supported).
fn fields(line: &str, at: &str) -> Result<Vec<String>> {
    if line.contains('"') {
        bail!("{at}: quoted fields are not supported; write plain values separated by commas");
    }
    Ok(line.split(',').map(|f| f.trim().to_string()).collect())
}

/// A column name: not empty, not given twice, no `=` or spaces.
fn check_name(name: &str, seen: &[String], at: &str) -> Result<()> {
    if name.is_empty() {
        bail!("{at}: an empty option name");
    }
    if name.contains(['=', ' ', '\t']) {
        bail!("{at}: '{name}' is not an option name (no '=' or spaces)");
    }
    if seen.iter().any(|s| s == name) {
        bail!("{at}: option '{name}' is swept twice");
    }
    Ok(())
}

/// `name=lo:hi:n` as the name and its `n` values (formatted as the shortest text that reads
/// back as the same number, so a case runs exactly as `dymos run --NAME VALUE` would).
fn parse_grid(spec: &str) -> Result<(String, Vec<String>)> {
    let usage =
        "expected NAME=LO:HI:N, e.g. --grid x_f=5:15:21 (N evenly spaced values from LO to HI)";
    let Some((name, range)) = spec.split_once('=') else {
        bail!("--grid {spec}: {usage}");
    };
    let name = name.trim().to_string();
    let parts: Vec<&str> = range.split(':').map(str::trim).collect();
    let [lo, hi, n] = parts[..] else {
        bail!("--grid {spec}: {usage}");
    };
    let number = |s: &str, what: &str| -> Result<f64> {
        match s.parse::<f64>() {
            Ok(x) if x.is_finite() => Ok(x),
            _ => bail!("--grid {spec}: {what} '{s}' is not a finite number; {usage}"),
        }
    };
    let (lo, hi) = (number(lo, "LO")?, number(hi, "HI")?);
    let n: usize = match n.parse() {
        Ok(n) if n >= 1 => n,
        _ => bail!("--grid {spec}: N '{n}' is not a whole number of points, 1 or more; {usage}"),
    };
    if n == 1 && lo != hi {
        bail!("--grid {spec}: one point (N = 1) needs LO = HI");
    }
    if n > MAX_CASES {
        bail!("--grid {spec}: more than {MAX_CASES} points");
    }
    let values = (0..n)
        .map(|i| match i {
            0 => lo,
            i if i == n - 1 => hi,
            i => lo + (hi - lo) * i as f64 / (n - 1) as f64,
        })
        .map(|x| format!("{x}"))
        .collect();
    Ok((name, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_grid_is_evenly_spaced_with_both_ends() {
        let t = CaseTable::from_grids(&["x_f=5:15:5".into()]).unwrap();
        assert_eq!(t.names, ["x_f"]);
        let v: Vec<&str> = t.rows.iter().map(|r| r[0].as_str()).collect();
        assert_eq!(v, ["5", "7.5", "10", "12.5", "15"]);
    }

    #[test]
    fn two_grids_make_their_product_with_the_first_slowest() {
        let t = CaseTable::from_grids(&["a=0:1:2".into(), "b=1:3:3".into()]).unwrap();
        let rows: Vec<String> = (0..t.rows.len()).map(|i| t.label(i)).collect();
        assert_eq!(
            rows,
            [
                "a=0 b=1", "a=0 b=2", "a=0 b=3", "a=1 b=1", "a=1 b=2", "a=1 b=3"
            ]
        );
    }

    #[test]
    fn bad_grids_are_refused_with_the_reason() {
        for (spec, says) in [
            ("x_f", "expected NAME=LO:HI:N"),
            ("x_f=5:15", "expected NAME=LO:HI:N"),
            ("x_f=a:15:3", "LO 'a' is not a finite number"),
            ("x_f=5:inf:3", "HI 'inf' is not a finite number"),
            ("x_f=5:15:0", "N '0' is not a whole number"),
            ("x_f=5:15:2.5", "N '2.5' is not a whole number"),
            ("x_f=5:15:1", "needs LO = HI"),
            ("=5:15:3", "empty option name"),
        ] {
            let e = CaseTable::from_grids(&[spec.into()])
                .unwrap_err()
                .to_string();
            assert!(e.contains(says), "{spec}: {e}");
        }
        let e = CaseTable::from_grids(&["a=0:1:2".into(), "a=0:1:3".into()]).unwrap_err();
        assert!(e.to_string().contains("swept twice"), "{e}");
    }

    #[test]
    fn a_csv_gives_one_case_a_row() {
        let dir = std::env::temp_dir().join(format!("dymos-sweep-cases-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("c.csv");
        std::fs::write(&p, "# cases\nx_f, segments\n5,10\n\n7.5 ,20\n").unwrap();
        let t = CaseTable::from_csv(&p).unwrap();
        assert_eq!(t.names, ["x_f", "segments"]);
        assert_eq!(t.rows, [["5", "10"], ["7.5", "20"]]);
        std::fs::write(&p, "x_f,segments\n5\n").unwrap();
        let e = CaseTable::from_csv(&p).unwrap_err().to_string();
        assert!(e.contains("c.csv:2: 1 values for 2 columns"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
