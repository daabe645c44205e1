//! Physical units for model variables, modelled on OpenMDAO's `openmdao.utils.units`.
//!
//! A unit string such as `"kg*m/s**2"` parses into a [`Unit`]: a scale factor and an additive
//! offset relative to the SI base units, plus integer exponents over the eight base dimensions
//! of [`DIMENSION_NAMES`]. As in OpenMDAO, angle is a dimension of its own: `rad` and `deg`
//! convert into each other, but neither is compatible with `unitless`.
//!
//! Syntax: unit names joined by `*` and `/` (left to right, as in Python), integer exponents
//! written `**n` or `^n` (negative allowed, optionally parenthesised: `m**(-1)`), numeric factors
//! (`1/s`, `1000*m`) and parentheses. A prefix (`k`, `M`, `m`, `c`, `u` or `mu`, ...) may precede
//! any unit without an offset; a full unit name always wins over a prefixed reading (`min` is the
//! minute, `mi` the mile, `cd` the candela), and `g` is the gram. Units with an offset (`degC`,
//! `degF`) can only be used alone: `degC/s` is refused, as in OpenMDAO.
//!
//! [`conversion`] follows OpenMDAO's `unit_conversion`: it returns `(scale, offset)` with
//! `to = (from + offset) * scale`. In the `Option<&str>` API `None` means "no units"; it converts
//! to and from anything with the identity, like OpenMDAO's connection of a unitless output to an
//! input with units (which only warns). The unit `"unitless"` is a real dimensionless unit, so it
//! is *not* compatible with `"m"`.
//!
//! # Example
//!
//! ```
//! use dymos_model::units::{conversion, convert, is_compatible, parse_unit};
//!
//! assert_eq!(conversion(Some("ft"), Some("m")).unwrap(), (0.3048, 0.0));
//! let boiling = convert(100.0, Some("degC"), Some("degF")).unwrap();
//! assert!((boiling - 212.0).abs() < 1e-12);
//! assert!(parse_unit("m/s").unwrap().is_compatible(&parse_unit("kn").unwrap()));
//! assert!(!is_compatible(Some("m/s"), Some("kg")));
//! assert!(conversion(Some("m/s"), Some("kg")).is_err());
//! ```

use std::f64::consts::PI;
use std::fmt;
use std::str::FromStr;

/// Number of base dimensions.
pub const NUM_DIMS: usize = 8;

/// Names of the base dimensions, in the order used by [`Dims`].
#[rustfmt::skip]
pub const DIMENSION_NAMES: [&str; NUM_DIMS] =
    ["length", "mass", "time", "temperature", "angle", "current", "amount", "luminous"];

/// Exponents of the base dimensions (ordered as [`DIMENSION_NAMES`]) of a unit.
pub type Dims = [i32; NUM_DIMS];

/// SI base unit of each dimension.
const BASE_UNITS: [&str; NUM_DIMS] = ["m", "kg", "s", "K", "rad", "A", "mol", "cd"];

/// Prefixes and their multipliers (OpenMDAO's SI list, plus `mu` for micro).
#[rustfmt::skip]
const PREFIXES: &[(&str, f64)] = &[
    ("Y", 1e24), ("Z", 1e21), ("E", 1e18), ("P", 1e15), ("T", 1e12), ("G", 1e9), ("M", 1e6),
    ("k", 1e3), ("h", 1e2), ("da", 1e1), ("d", 1e-1), ("c", 1e-2), ("m", 1e-3), ("u", 1e-6),
    ("mu", 1e-6), ("n", 1e-9), ("p", 1e-12), ("f", 1e-15), ("a", 1e-18),
];

/// Named units as `(name, factor, definition, offset)`: the unit is `factor * definition`, and a
/// value `x` of it is `(x + offset) * total_factor` in base units. Exact NIST/SI definitions.
#[rustfmt::skip]
const UNITS: &[(&str, f64, &str, f64)] = &[
    ("unitless", 1.0, "1", 0.0), ("g", 1.0, "kg/1000", 0.0), ("Hz", 1.0, "1/s", 0.0),
    ("N", 1.0, "kg*m/s**2", 0.0), ("Pa", 1.0, "N/m**2", 0.0), ("J", 1.0, "N*m", 0.0),
    ("W", 1.0, "J/s", 0.0), ("C", 1.0, "A*s", 0.0), ("V", 1.0, "W/A", 0.0),
    ("ohm", 1.0, "V/A", 0.0),
    // Temperature: only degC and degF carry offsets.
    ("degK", 1.0, "K", 0.0), ("degC", 1.0, "K", 273.15), ("degR", 5.0 / 9.0, "K", 0.0),
    ("degF", 1.0, "degR", 459.67),
    // Angle and time.
    ("deg", PI / 180.0, "rad", 0.0), ("rev", 2.0 * PI, "rad", 0.0), ("rpm", 1.0, "rev/min", 0.0),
    ("min", 60.0, "s", 0.0), ("h", 3600.0, "s", 0.0), ("d", 86400.0, "s", 0.0),
    ("yr", 365.25, "d", 0.0),
    // Length, speed, volume.
    ("inch", 0.0254, "m", 0.0), ("ft", 0.3048, "m", 0.0), ("mi", 1609.344, "m", 0.0),
    ("nmi", 1852.0, "m", 0.0), ("NM", 1.0, "nmi", 0.0), ("kn", 1.0, "nmi/h", 0.0),
    ("knot", 1.0, "kn", 0.0), ("L", 1.0, "m**3/1000", 0.0),
    // Mass, force, pressure, energy, power.
    ("t", 1000.0, "kg", 0.0), ("lbm", 0.45359237, "kg", 0.0), ("lb", 1.0, "lbm", 0.0),
    ("lbf", 4.4482216152605, "N", 0.0), ("slug", 1.0, "lbf*s**2/ft", 0.0),
    ("psi", 1.0, "lbf/inch**2", 0.0), ("psf", 1.0, "lbf/ft**2", 0.0),
    ("atm", 101325.0, "Pa", 0.0), ("bar", 1e5, "Pa", 0.0), ("hp", 550.0, "ft*lbf/s", 0.0),
    ("Btu", 1055.05585262, "J", 0.0), ("cal", 4.184, "J", 0.0),
];

/// Errors from parsing unit strings or converting between units.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum UnitError {
    /// A name in the unit string is neither a known unit nor a prefixed known unit.
    #[error("unknown unit '{token}' in '{unit}'{}", did_you_mean(.suggestion))]
    Unknown {
        /// The whole unit string.
        unit: String,
        /// The unrecognised name.
        token: String,
        /// The closest known unit name, if any is close.
        suggestion: Option<String>,
    },
    /// The two units have different dimensions.
    #[error(
        "cannot convert '{from}' to '{to}': dimensions {from_dims} and {to_dims} differ; \
         use a compatible unit or add a conversion component"
    )]
    Incompatible {
        /// Source unit string.
        from: String,
        /// Target unit string.
        to: String,
        /// Dimensions of the source unit, e.g. `length/time`.
        from_dims: String,
        /// Dimensions of the target unit.
        to_dims: String,
    },
    /// A unit with an offset (`degC`, `degF`) was combined with something else.
    #[error(
        "invalid unit '{unit}': '{token}' has a non-zero offset and cannot be multiplied, \
         divided or raised to a power; use 'K' or 'degR' for temperature differences"
    )]
    Offset {
        /// The whole unit string.
        unit: String,
        /// The unit with an offset.
        token: String,
    },
    /// The unit string is malformed.
    #[error("invalid unit '{unit}': {message}")]
    Syntax {
        /// The whole unit string.
        unit: String,
        /// What is wrong with it.
        message: String,
    },
}

fn did_you_mean(suggestion: &Option<String>) -> String {
    suggestion
        .as_ref()
        .map_or_else(String::new, |s| format!("; did you mean '{s}'?"))
}

/// A physical unit: `value_in_base = (value + offset) * factor`, with dimensions [`Unit::dims`].
///
/// Equality compares factor, offset and dimensions (not the name), like OpenMDAO.
#[derive(Debug, Clone)]
pub struct Unit {
    name: String,
    factor: f64,
    offset: f64,
    dims: Dims,
}

impl PartialEq for Unit {
    fn eq(&self, other: &Self) -> bool {
        self.factor == other.factor && self.offset == other.offset && self.dims == other.dims
    }
}

impl Unit {
    fn new(name: &str, factor: f64, offset: f64, dims: Dims) -> Self {
        Unit {
            name: name.to_string(),
            factor,
            offset,
            dims,
        }
    }

    /// The unit string this unit was parsed from (trimmed).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// Multiplier to the SI base units (applied after the offset).
    pub fn factor(&self) -> f64 {
        self.factor
    }

    /// Additive offset applied before [`Unit::factor`]; non-zero only for `degC` and `degF`.
    pub fn offset(&self) -> f64 {
        self.offset
    }

    /// Exponents of the base dimensions.
    pub fn dims(&self) -> Dims {
        self.dims
    }

    /// Whether all dimension exponents are zero (angles are *not* dimensionless).
    pub fn is_dimensionless(&self) -> bool {
        self.dims.iter().all(|&d| d == 0)
    }

    /// Whether `other` has the same dimensions, so that a conversion exists.
    pub fn is_compatible(&self, other: &Unit) -> bool {
        self.dims == other.dims
    }

    /// The dimensions as text, e.g. `length/time**2`, or `dimensionless`.
    pub fn dimension_string(&self) -> String {
        let part = |sign: i32| {
            let dims = DIMENSION_NAMES.iter().zip(self.dims);
            let named = dims
                .filter(|(_, d)| d * sign > 0)
                .map(|(n, d)| match d.abs() {
                    1 => n.to_string(),
                    p => format!("{n}**{p}"),
                });
            named.collect::<Vec<_>>()
        };
        let (num, den) = (part(1), part(-1));
        match (num.is_empty(), den.is_empty()) {
            (true, true) => "dimensionless".to_string(),
            (_, true) => num.join("*"),
            (true, _) => format!("1/{}", den.join("/")),
            _ => format!("{}/{}", num.join("*"), den.join("/")),
        }
    }

    /// The `(scale, offset)` pair converting values of `self` into `other`:
    /// `to = (from + offset) * scale` (OpenMDAO's `conversion_tuple_to`).
    pub fn conversion_to(&self, other: &Unit) -> Result<(f64, f64), UnitError> {
        if !self.is_compatible(other) {
            return Err(UnitError::Incompatible {
                from: self.name.clone(),
                to: other.name.clone(),
                from_dims: self.dimension_string(),
                to_dims: other.dimension_string(),
            });
        }
        if self.factor == other.factor && self.offset == other.offset {
            return Ok((1.0, 0.0));
        }
        let scale = self.factor / other.factor;
        Ok((
            scale,
            self.offset - other.offset * other.factor / self.factor,
        ))
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.name)
    }
}

impl FromStr for Unit {
    type Err = UnitError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        parse_unit(s)
    }
}

/// Parses a unit string such as `"m/s**2"`, `"kg*m/s^2"`, `"1/s"` or `"kN"`.
///
/// Unknown names give [`UnitError::Unknown`] with the nearest known name as a suggestion.
pub fn parse_unit(s: &str) -> Result<Unit, UnitError> {
    let input = s.trim();
    let syntax = |message: String| UnitError::Syntax {
        unit: input.to_string(),
        message,
    };
    let toks = tokenize(input).map_err(syntax)?;
    if toks.is_empty() {
        return Err(syntax("empty unit string".into()));
    }
    let mut p = Parser {
        toks,
        pos: 0,
        input,
    };
    let mut unit = p.expr()?;
    if p.peek().is_some() {
        return Err(syntax(format!("unexpected {}", p.found())));
    }
    if !unit.factor.is_finite() || unit.factor == 0.0 {
        return Err(syntax("scale factor must be finite and non-zero".into()));
    }
    unit.name = input.to_string();
    Ok(unit)
}

fn no_units(u: Option<&str>) -> Option<&str> {
    u.filter(|s| !s.trim().is_empty())
}

/// The `(scale, offset)` pair with `value_to = (value_from + offset) * scale`, as OpenMDAO's
/// `unit_conversion(old_units, new_units)` defines it.
///
/// `None` (or an empty string) means no units: `None` to `None`, and `None` to or from any valid
/// unit, is the identity `(1.0, 0.0)`. Errors for unknown or malformed units and for dimension
/// mismatches ([`UnitError::Incompatible`]).
pub fn conversion(from: Option<&str>, to: Option<&str>) -> Result<(f64, f64), UnitError> {
    match (no_units(from), no_units(to)) {
        (Some(a), Some(b)) => parse_unit(a)?.conversion_to(&parse_unit(b)?),
        (Some(u), None) | (None, Some(u)) => parse_unit(u).map(|_| (1.0, 0.0)),
        (None, None) => Ok((1.0, 0.0)),
    }
}

/// Converts `value` from unit `from` to unit `to` with [`conversion`].
pub fn convert(value: f64, from: Option<&str>, to: Option<&str>) -> Result<f64, UnitError> {
    let (scale, offset) = conversion(from, to)?;
    Ok((value + offset) * scale)
}

/// Whether a connection between `a` and `b` is allowed: true when either is `None` (and the other,
/// if any, is a valid unit), otherwise true exactly when both parse and have equal dimensions.
pub fn is_compatible(a: Option<&str>, b: Option<&str>) -> bool {
    match (no_units(a), no_units(b)) {
        (Some(a), Some(b)) => {
            matches!((parse_unit(a), parse_unit(b)), (Ok(x), Ok(y)) if x.is_compatible(&y))
        }
        (Some(u), None) | (None, Some(u)) => parse_unit(u).is_ok(),
        (None, None) => true,
    }
}

fn lookup(name: &str) -> Option<Unit> {
    if let Some(i) = BASE_UNITS.iter().position(|&b| b == name) {
        return Some(Unit::new(
            name,
            1.0,
            0.0,
            std::array::from_fn(|k| i32::from(k == i)),
        ));
    }
    let &(_, factor, def, offset) = UNITS.iter().find(|u| u.0 == name)?;
    let base = parse_unit(def).expect("built-in unit definitions are valid");
    Some(Unit::new(name, factor * base.factor, offset, base.dims))
}

/// A full unit name wins; otherwise one prefix on a unit without an offset (no stacking).
fn lookup_prefixed(name: &str) -> Option<Unit> {
    lookup(name).or_else(|| {
        PREFIXES.iter().find_map(|&(prefix, mult)| {
            let unit = lookup(name.strip_prefix(prefix)?).filter(|u| u.offset == 0.0)?;
            Some(Unit::new(name, mult * unit.factor, 0.0, unit.dims))
        })
    })
}

/// A case-insensitive match, else the first name within edit distance 2.
fn suggest(token: &str) -> Option<String> {
    let names = || BASE_UNITS.iter().copied().chain(UNITS.iter().map(|u| u.0));
    if let Some(n) = names().find(|n| n.eq_ignore_ascii_case(token)) {
        return Some(n.to_string());
    }
    let (dist, name) = names()
        .map(|n| (levenshtein(n, token), n))
        .min_by_key(|p| p.0)?;
    (dist <= 2 && dist < token.chars().count()).then(|| name.to_string())
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diag = std::mem::replace(&mut row[0], i + 1);
        for (j, &cb) in b.iter().enumerate() {
            let next = (diag + usize::from(ca != cb))
                .min(row[j] + 1)
                .min(row[j + 1] + 1);
            diag = std::mem::replace(&mut row[j + 1], next);
        }
    }
    row[b.len()]
}

/// Splits into names, numbers (`1`, `2.54e-2`) and the operators `* / ** ^ ( ) - +`.
fn tokenize(s: &str) -> Result<Vec<&str>, String> {
    let b = s.as_bytes();
    let run = |mut j: usize, ok: fn(u8) -> bool| {
        while j < b.len() && ok(b[j]) {
            j += 1;
        }
        j
    };
    let (mut i, mut out) = (0, Vec::new());
    while i < b.len() {
        let start = i;
        i = match b[i] {
            b' ' | b'\t' => {
                i += 1;
                continue;
            }
            b'*' if b.get(i + 1) == Some(&b'*') => i + 2,
            b'*' | b'^' | b'/' | b'(' | b')' | b'-' | b'+' => i + 1,
            c if c.is_ascii_alphabetic() || c == b'_' => {
                run(i, |c| c.is_ascii_alphanumeric() || c == b'_')
            }
            c if c.is_ascii_digit() || c == b'.' => {
                let end = run(i, |c| c.is_ascii_digit() || c == b'.');
                let sign = usize::from(matches!(b.get(end + 1), Some(b'+' | b'-')));
                let has_exp = matches!(b.get(end), Some(b'e' | b'E'))
                    && b.get(end + 1 + sign).is_some_and(u8::is_ascii_digit);
                if has_exp {
                    run(end + 1 + sign, |c| c.is_ascii_digit())
                } else {
                    end
                }
            }
            _ => {
                let ch = s[start..].chars().next().unwrap_or('?');
                return Err(format!("unexpected character '{ch}'"));
            }
        };
        out.push(&s[start..i]);
    }
    Ok(out)
}

struct Parser<'a> {
    toks: Vec<&'a str>,
    pos: usize,
    input: &'a str,
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Option<&'a str> {
        self.toks.get(self.pos).copied()
    }

    fn eat(&mut self, tok: &[&str]) -> bool {
        let hit = self.peek().is_some_and(|t| tok.contains(&t));
        self.pos += usize::from(hit);
        hit
    }

    fn syntax(&self, message: String) -> UnitError {
        UnitError::Syntax {
            unit: self.input.to_string(),
            message,
        }
    }

    fn found(&self) -> String {
        self.peek()
            .map_or_else(|| "end of input".into(), |t| format!("'{t}'"))
    }

    fn no_offset(&self, u: &Unit) -> Result<(), UnitError> {
        if u.offset == 0.0 {
            return Ok(());
        }
        Err(UnitError::Offset {
            unit: self.input.to_string(),
            token: u.name.clone(),
        })
    }

    /// expr := factor (('*' | '/') factor)*
    fn expr(&mut self) -> Result<Unit, UnitError> {
        let mut acc = self.factor()?;
        while let Some(op @ ("*" | "/")) = self.peek() {
            self.pos += 1;
            let rhs = self.factor()?;
            self.no_offset(&acc)?;
            self.no_offset(&rhs)?;
            let sign = if op == "*" { 1 } else { -1 };
            let factor = if sign > 0 {
                acc.factor * rhs.factor
            } else {
                acc.factor / rhs.factor
            };
            let dims = std::array::from_fn(|k| acc.dims[k] + sign * rhs.dims[k]);
            acc = Unit::new("", factor, 0.0, dims);
        }
        Ok(acc)
    }

    /// factor := atom (('**' | '^') ['('] ['-' | '+'] integer [')'])?
    fn factor(&mut self) -> Result<Unit, UnitError> {
        let base = self.atom()?;
        if !self.eat(&["**", "^"]) {
            return Ok(base);
        }
        let paren = self.eat(&["("]);
        let sign = if self.eat(&["-"]) {
            -1
        } else {
            self.eat(&["+"]);
            1
        };
        let n = match self.peek().map(str::parse::<f64>) {
            Some(Ok(v)) if v.fract() == 0.0 && v <= 64.0 => sign * v as i32,
            Some(Ok(v)) => return Err(self.syntax(format!("exponent {v} is not an integer"))),
            _ => return Err(self.syntax(format!("expected exponent, found {}", self.found()))),
        };
        self.pos += 1;
        if paren && !self.eat(&[")"]) {
            return Err(self.syntax(format!(
                "expected ')' after exponent, found {}",
                self.found()
            )));
        }
        self.no_offset(&base)?;
        Ok(Unit {
            factor: base.factor.powi(n),
            dims: base.dims.map(|d| d * n),
            ..base
        })
    }

    /// atom := number | name | '(' expr ')'
    fn atom(&mut self) -> Result<Unit, UnitError> {
        let Some(tok) = self.peek() else {
            return Err(self.syntax("expected a unit, found end of input".into()));
        };
        let first = tok.as_bytes()[0];
        if first.is_ascii_digit() || first == b'.' {
            let v = tok
                .parse()
                .map_err(|_| self.syntax(format!("bad number '{tok}'")))?;
            self.pos += 1;
            return Ok(Unit::new(tok, v, 0.0, [0; NUM_DIMS]));
        }
        if first.is_ascii_alphabetic() || first == b'_' {
            self.pos += 1;
            return lookup_prefixed(tok).ok_or_else(|| UnitError::Unknown {
                unit: self.input.to_string(),
                token: tok.to_string(),
                suggestion: suggest(tok),
            });
        }
        if !self.eat(&["("]) {
            return Err(self.syntax(format!("expected a unit, found {}", self.found())));
        }
        let inner = self.expr()?;
        if !self.eat(&[")"]) {
            return Err(self.syntax(format!("expected ')', found {}", self.found())));
        }
        Ok(inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn conv(from: &str, to: &str) -> (f64, f64) {
        conversion(Some(from), Some(to)).unwrap()
    }

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1.0)
    }

    #[test]
    fn every_listed_unit_parses() {
        let listed = concat!(
            "m km ft s min h kg lbm slug N lbf Pa psi atm J W K degR degC degF rad deg m/s ",
            "ft/s kn mi nmi m/s**2 m/s^2 kg/m**3 slug/ft**3 1/s rad/s deg/s N*m kg*m/s**2 g ",
            "Hz unitless m**2 kW MPa mm cm um mum us dam hPa kN mg kmol mA ",
        );
        for u in listed.split_whitespace() {
            assert!(parse_unit(u).is_ok(), "{u}: {:?}", parse_unit(u));
        }
        for &(name, ..) in UNITS {
            assert!(parse_unit(name).is_ok(), "built-in {name}");
        }
    }

    #[test]
    fn exact_standard_factors() {
        assert_eq!(conv("ft", "m"), (0.3048, 0.0));
        assert_eq!(conv("lbf", "N"), (4.4482216152605, 0.0));
        assert_eq!(conv("lbm", "kg"), (0.45359237, 0.0));
        assert_eq!(conv("nmi", "m"), (1852.0, 0.0));
        assert!(close(conv("mi", "km").0, 1.609344, 1e-15));
        assert!(close(conv("inch", "m").0, 0.0254, 1e-15));
        assert!(close(conv("m/s", "ft/s").0, 3.280839895013123, 1e-15));
        assert!(close(conv("kn", "m/s").0, 0.5144444444444444, 1e-15));
        assert!(close(conv("slug", "kg").0, 14.5939029372, 1e-11));
        assert!(close(conv("slug/ft**3", "kg/m**3").0, 515.378818, 2e-9));
        assert!(close(conv("psi", "Pa").0, 6894.757293168, 1e-12));
        assert!(close(conv("atm", "psi").0, 14.69594877551345, 1e-12));
        assert!(close(conv("h", "min").0, 60.0, 1e-15));
        assert!(close(conv("kW", "W").0, 1000.0, 1e-15));
        assert!(close(conv("MPa", "Pa").0, 1e6, 1e-15));
        assert!(close(conv("g", "kg").0, 1e-3, 1e-15));
        assert!(close(conv("deg/s", "rad/s").0, PI / 180.0, 1e-15));
        assert!(close(conv("degR", "K").0, 5.0 / 9.0, 1e-15));
        assert!(close(conv("hp", "W").0, 745.6998715822702, 1e-14));
    }

    #[test]
    fn equivalent_spellings() {
        for (a, b) in [
            ("N*m", "J"),
            ("kg*m/s**2", "N"),
            ("m/s^2", "m/s**2"),
            ("m/s/s", "m/s**2"),
            ("Hz", "1/s"),
            ("m**-1", "1/m"),
            ("m^(-2)", "1/m**2"),
            ("kg/(m*s**2)", "Pa"),
            ("N/m**2", "Pa"),
            ("W*s", "J"),
            ("1000*m", "km"),
            ("mum", "um"),
        ] {
            let (s, o) = conv(a, b);
            assert!(close(s, 1.0, 1e-15) && o == 0.0, "{a} -> {b}: {s} {o}");
        }
        assert!(close(conv("km**-1", "m**-1").0, 1e-3, 1e-15));
        assert!(close(conv("1/s", "1/min").0, 60.0, 1e-15));
        assert_eq!(
            parse_unit("m**-1").unwrap().dims(),
            [-1, 0, 0, 0, 0, 0, 0, 0]
        );
    }

    #[test]
    fn temperatures_with_offsets() {
        let (s, o) = conv("degC", "degF");
        assert!(close(s, 1.8, 1e-15) && close(o, 160.0 / 9.0, 1e-14));
        let f = |v: f64, a: &str, b: &str| convert(v, Some(a), Some(b)).unwrap();
        assert!(close(f(100.0, "degC", "degF"), 212.0, 1e-14));
        assert!(close(f(0.0, "degC", "degF"), 32.0, 1e-14));
        assert!(close(f(-40.0, "degF", "degC"), -40.0, 1e-14));
        assert!(close(f(32.0, "degF", "K"), 273.15, 1e-14));
        assert!(close(f(0.0, "K", "degC"), -273.15, 1e-14));
        assert!(close(f(491.67, "degR", "degF"), 32.0, 1e-14));
        assert_eq!(conv("degC", "K"), (1.0, 273.15));
        let err = parse_unit("degC/s").unwrap_err();
        assert!(matches!(err, UnitError::Offset { ref token, .. } if token == "degC"));
        assert!(parse_unit("kdegC").is_err() && parse_unit("degF**2").is_err());
    }

    #[test]
    fn round_trips_are_identity() {
        let pairs = [
            ("ft", "m"),
            ("m/s", "kn"),
            ("degC", "degF"),
            ("degF", "K"),
            ("slug/ft**3", "kg/m**3"),
            ("psi", "atm"),
            ("deg/s", "rad/s"),
            ("lbf", "kN"),
            ("nmi/h", "ft/s"),
        ];
        for (a, b) in pairs {
            let (s1, o1) = conv(a, b);
            let (s2, o2) = conv(b, a);
            assert!((s1 * s2 - 1.0).abs() <= 1e-14, "{a} <-> {b}");
            assert!(
                (o1 + o2 / s1).abs() <= 1e-14 * o1.abs().max(1.0),
                "{a} <-> {b}"
            );
            for v in [-40.0, 1.0, 123.456] {
                let back = convert(convert(v, Some(a), Some(b)).unwrap(), Some(b), Some(a));
                // Affine offsets lose absolute precision relative to the offset's magnitude.
                let tol = 1e-14 * v.abs().max(o1.abs()).max(1.0);
                assert!((back.unwrap() - v).abs() <= tol, "{a} <-> {b} at {v}");
            }
        }
    }

    #[test]
    fn none_and_unitless() {
        assert_eq!(conversion(None, None).unwrap(), (1.0, 0.0));
        assert_eq!(conversion(None, Some("m")).unwrap(), (1.0, 0.0));
        assert_eq!(conversion(Some("degC"), None).unwrap(), (1.0, 0.0));
        assert!(conversion(None, Some("furlong")).is_err());
        assert!(is_compatible(None, Some("m")) && is_compatible(Some("kg"), None));
        assert!(is_compatible(None, None) && !is_compatible(None, Some("bogus")));
        assert!(is_compatible(Some("rad"), Some("deg")));
        assert!(!is_compatible(Some("rad"), Some("unitless")));
        assert!(conversion(Some("rad"), Some("unitless")).is_err());
        assert!(parse_unit("unitless").unwrap().is_dimensionless());
        assert!(!parse_unit("rad").unwrap().is_dimensionless());
    }

    #[test]
    fn incompatible_error_message() {
        let err = conversion(Some("m/s"), Some("kg")).unwrap_err();
        assert_eq!(
            err.to_string(),
            "cannot convert 'm/s' to 'kg': dimensions length/time and mass differ; \
             use a compatible unit or add a conversion component"
        );
        let err = conversion(Some("N"), Some("1/s")).unwrap_err();
        assert!(
            err.to_string().contains("length*mass/time**2 and 1/time"),
            "{err}"
        );
        assert!(!is_compatible(Some("m/s"), Some("kg")));
    }

    #[test]
    fn unknown_unit_suggests_near_name() {
        let err = parse_unit("fot/s").unwrap_err();
        assert_eq!(
            err,
            UnitError::Unknown {
                unit: "fot/s".into(),
                token: "fot".into(),
                suggestion: Some("ft".into())
            }
        );
        assert_eq!(
            err.to_string(),
            "unknown unit 'fot' in 'fot/s'; did you mean 'ft'?"
        );
        let hz = parse_unit("hz").unwrap_err();
        assert!(matches!(hz, UnitError::Unknown { suggestion: Some(ref s), .. } if s == "Hz"));
        let psi = parse_unit("psii").unwrap_err();
        assert!(psi.to_string().ends_with("did you mean 'psi'?"), "{psi}");
        let far = parse_unit("xyzzyq").unwrap_err();
        assert_eq!(far.to_string(), "unknown unit 'xyzzyq' in 'xyzzyq'");
    }

    #[test]
    fn syntax_errors() {
        for bad in [
            "", "m**", "m/", "(m", "m**1.5", "m**x", "2 m", "m**(2", "m$", "0*m", "*m",
        ] {
            let err = parse_unit(bad).unwrap_err();
            assert!(matches!(err, UnitError::Syntax { .. }), "{bad}: {err:?}");
        }
    }

    #[test]
    fn unit_api() {
        let u: Unit = " kg*m/s**2 ".parse().unwrap();
        assert_eq!(u.name(), "kg*m/s**2");
        assert_eq!(u.to_string(), "kg*m/s**2");
        assert_eq!(u, parse_unit("N").unwrap());
        assert_eq!(u.dims(), [1, 1, -2, 0, 0, 0, 0, 0]);
        assert_eq!(u.dimension_string(), "length*mass/time**2");
        assert_eq!(parse_unit("degF").unwrap().offset(), 459.67);
        assert!(close(parse_unit("km").unwrap().factor(), 1000.0, 1e-15));
        // Full names win over prefixed readings.
        assert!(
            close(conv("min", "s").0, 60.0, 1e-15) && close(conv("mi", "m").0, 1609.344, 1e-15)
        );
        assert!(close(conv("ms", "s").0, 1e-3, 1e-15) && close(conv("dam", "m").0, 10.0, 1e-15));
        assert_eq!(parse_unit("cd").unwrap().dims(), [0, 0, 0, 0, 0, 0, 0, 1]);
    }
}
