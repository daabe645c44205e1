//! The `dymos` command: list the built-in problems and solver backends, and solve a problem
//! with a chosen backend and derivative mode. See `dymos --help`.
//!
//! Exit codes: 0 success, 1 misuse (unknown problem, solver or option; bad value),
//! 2 a solve that ended without converging (its summary is still printed).

mod attempts;
mod cases;
mod check;
mod cli;
mod coloring;
mod consistency;
mod files;
mod output;
mod preflight;
mod problem_file;
mod record;
mod redirect;
mod report;
mod run;
mod scaling;
mod sweep;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    match real_main() {
        Ok(run::Outcome::Success) => ExitCode::SUCCESS,
        Ok(run::Outcome::NotConverged) => ExitCode::from(2),
        Err(e) => {
            eprintln!("error: {}", message(&e));
            ExitCode::from(1)
        }
    }
}

fn real_main() -> anyhow::Result<run::Outcome> {
    let all: Vec<std::ffi::OsString> = std::env::args_os().collect();
    let given = cli::given_flags(&all);
    let (args, extra) = cli::split_problem_options(all)?;
    let parsed = match cli::Cli::try_parse_from(args) {
        Ok(p) => p,
        Err(e) => {
            // --help and --version are not errors; every other clap error is misuse (1).
            let _ = e.print();
            std::process::exit(if e.use_stderr() { 1 } else { 0 });
        }
    };
    match parsed.command {
        cli::Command::List => run::list(),
        cli::Command::Solvers => run::solvers(),
        cli::Command::Cases(args) => cases::cases(args),
        cli::Command::Run(mut args) => {
            args.extra = extra;
            args.given = given;
            run::run(args)
        }
        cli::Command::Check(mut args) => {
            args.extra = extra;
            check::check(args)
        }
        cli::Command::Sweep(mut args) => {
            args.extra = extra;
            args.given = given;
            sweep::sweep(args)
        }
        cli::Command::Coloring(mut args) => {
            args.extra = extra;
            coloring::coloring(args)
        }
    }
}

/// The error and its causes joined by `: `, leaving out a cause whose text the message
/// already holds (an error that prints its source, like `writing x: <OS error>`, would
/// otherwise show the OS error twice).
fn message(e: &anyhow::Error) -> String {
    let mut text = String::new();
    for cause in e.chain() {
        let c = cause.to_string();
        if text.contains(&c) {
            continue;
        }
        if !text.is_empty() {
            text += ": ";
        }
        text += &c;
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An error that prints its source (the plot writer's `writing DIR: <OS error>`) shows
    /// the OS error once, with the context added above it.
    #[test]
    fn an_os_error_is_shown_once() {
        let io = std::io::Error::from_raw_os_error(17);
        let os = io.to_string();
        let e = anyhow::Error::new(dymos_plot::PlotError::Io {
            path: "plots.png".into(),
            source: io,
        })
        .context("--plot plots.png");
        let text = message(&e);
        assert_eq!(text.matches(&os).count(), 1, "{text}");
        assert!(
            text.starts_with("--plot plots.png: writing plots.png: "),
            "{text}"
        );
    }
}
