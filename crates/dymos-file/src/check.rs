//! Checks over the whole file tree, before anything is posed: no number is NaN (TOML
//! allows `nan`, no option means anything by it), and every unit string parses.

use crate::error::FileError;
use crate::locate::{KeyPath, Seg};
use crate::parse::Parsed;

/// Every value of the file (after overrides) with its key path.
fn walk<'a>(v: &'a toml::Value, path: &mut KeyPath, out: &mut Vec<(KeyPath, &'a toml::Value)>) {
    out.push((path.clone(), v));
    match v {
        toml::Value::Table(t) => {
            for (k, x) in t {
                path.push(Seg::Key(k.clone()));
                walk(x, path, out);
                path.pop();
            }
        }
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                path.push(Seg::Index(i));
                walk(x, path, out);
                path.pop();
            }
        }
        _ => {}
    }
}

/// Whether `path` holds a unit string: any `units` key, and the values of `ode.inputs`.
fn is_units(path: &[Seg]) -> bool {
    match path {
        [.., Seg::Key(k)] if k == "units" => true,
        [.., Seg::Key(o), Seg::Key(i), Seg::Key(_)] => o == "ode" && i == "inputs",
        _ => false,
    }
}

/// Refuse NaN anywhere and unit strings that do not parse.
pub(crate) fn check_tree(p: &Parsed, tree: &toml::Value) -> Result<(), FileError> {
    let mut all = Vec::new();
    walk(tree, &mut Vec::new(), &mut all);
    for (path, v) in all {
        match v {
            toml::Value::Float(x) if x.is_nan() => {
                return Err(FileError::Invalid {
                    at: p.at(&path),
                    key: p.key(&path),
                    message:
                        "is NaN, which no option accepts; give a number (inf or -inf for no bound)"
                            .into(),
                });
            }
            toml::Value::String(s) if is_units(&path) => {
                if let Some(u) = units(s)
                    && let Err(e) = dymos_model::units::parse_unit(u)
                {
                    return Err(FileError::Invalid {
                        at: p.at(&path),
                        key: p.key(&path),
                        message: format!(
                            "units '{s}' do not parse: {e}; write units as in OpenMDAO (m/s, m/s**2, deg, kg*m**2, ...), or \"\" for none"
                        ),
                    });
                }
            }
            _ => {}
        }
    }
    Ok(())
}

/// Units as the phase API takes them: `None` for `""` and `"unitless"`.
pub(crate) fn units(s: &str) -> Option<&str> {
    let t = s.trim();
    (!t.is_empty() && t != "unitless" && t != "None").then_some(t)
}
