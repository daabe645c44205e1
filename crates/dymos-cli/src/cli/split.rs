//! The split of `dymos run`'s command line into what clap parses and the problem-specific
//! `--key value` options.

use super::Cli;
use clap::CommandFactory;
use std::collections::BTreeMap;
use std::ffi::OsString;

/// Misuse found while splitting the command line.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct SplitError(pub String);

impl std::fmt::Display for SplitError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SplitError {}

/// Split `args` (the whole command line, program name first) into what clap parses and the
/// problem-specific `--key value` options of `dymos run`.
///
/// The long options that `run` knows are read from the clap definition itself, so a new
/// flag never needs a second list here. Anything else of the form `--key value` or
/// `--key=value` after `run` is a problem option. Arguments after `--` are left to clap.
pub fn split_problem_options(
    args: Vec<OsString>,
) -> Result<(Vec<OsString>, BTreeMap<String, String>), SplitError> {
    let mut extra = BTreeMap::new();
    // The subcommand is the first argument after the program name that is not a flag.
    let Some(run_at) = args
        .iter()
        .skip(1)
        .position(|a| !a.to_string_lossy().starts_with('-'))
        .map(|i| i + 1)
    else {
        return Ok((args, extra));
    };
    let sub = args[run_at].to_string_lossy().into_owned();
    if sub != "run" && sub != "coloring" && sub != "check" && sub != "sweep" {
        return Ok((args, extra));
    }
    let cmd = Cli::command();
    let run = cmd
        .find_subcommand(&sub)
        .expect("the run, coloring, check and sweep subcommands exist");
    let known = |name: &str| -> Option<bool> {
        if name == "help" || name == "version" {
            return Some(false);
        }
        run.get_arguments()
            .find(|a| a.get_long() == Some(name))
            .map(|a| a.get_action().takes_values())
    };
    let mut kept: Vec<OsString> = args[..=run_at].to_vec();
    let mut it = args.into_iter().skip(run_at + 1);
    while let Some(arg) = it.next() {
        let s = arg.to_string_lossy().into_owned();
        if s == "--" {
            kept.push(arg);
            kept.extend(it);
            break;
        }
        let Some(body) = s.strip_prefix("--") else {
            kept.push(arg);
            continue;
        };
        let (name, inline) = match body.split_once('=') {
            Some((n, v)) => (n.to_string(), Some(v.to_string())),
            None => (body.to_string(), None),
        };
        match known(&name) {
            Some(takes_value) => {
                kept.push(arg);
                if takes_value && inline.is_none() {
                    kept.extend(it.next());
                }
            }
            None => {
                let value = match inline {
                    Some(v) => v,
                    None => match it.next() {
                        Some(v) => v.to_string_lossy().into_owned(),
                        None => {
                            return Err(SplitError(format!(
                                "problem option '--{name}' needs a value"
                            )));
                        }
                    },
                };
                if name.is_empty() {
                    return Err(SplitError(format!("empty option name in '{s}'")));
                }
                if extra.insert(name.clone(), value).is_some() {
                    return Err(SplitError(format!("problem option '--{name}' given twice")));
                }
            }
        }
    }
    Ok((kept, extra))
}

/// The long flags of `dymos run` (`--solver`, ...), from the clap definition.
pub fn run_flags() -> Vec<String> {
    let cmd = Cli::command();
    let run = cmd
        .find_subcommand("run")
        .expect("the run subcommand exists");
    run.get_arguments()
        .filter_map(|a| a.get_long())
        .map(|l| format!("--{l}"))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::cli::Cli;

    fn split(s: &str) -> Result<(Vec<String>, BTreeMap<String, String>), SplitError> {
        let args = s.split_whitespace().map(OsString::from).collect();
        split_problem_options(args).map(|(k, e)| {
            (
                k.into_iter()
                    .map(|a| a.to_string_lossy().into_owned())
                    .collect(),
                e,
            )
        })
    }

    #[test]
    fn known_flags_stay_and_unknown_pairs_move() {
        let (kept, extra) =
            split("dymos run sellar --mda nlbgs --solver pounce --partials=analytic -q").unwrap();
        assert_eq!(kept, ["dymos", "run", "sellar", "--solver", "pounce", "-q"]);
        assert_eq!(extra["mda"], "nlbgs");
        assert_eq!(extra["partials"], "analytic");
    }

    #[test]
    fn value_of_a_known_flag_is_not_taken_for_an_option() {
        let (kept, extra) = split("dymos run hs071 --json - --tol 1e-6").unwrap();
        assert_eq!(
            kept,
            ["dymos", "run", "hs071", "--json", "-", "--tol", "1e-6"]
        );
        assert!(extra.is_empty());
    }

    #[test]
    fn other_commands_are_untouched() {
        let (kept, extra) = split("dymos list --foo bar").unwrap();
        assert_eq!(kept.len(), 4);
        assert!(extra.is_empty());
    }

    #[test]
    fn missing_value_and_duplicates_are_errors() {
        assert!(split("dymos run sellar --mda").is_err());
        assert!(split("dymos run sellar --mda a --mda b").is_err());
    }

    #[test]
    fn clap_definition_is_valid() {
        Cli::command().debug_assert();
    }
}
