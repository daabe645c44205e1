//! The `dymos` command: list the built-in problems and solver backends, and solve a problem
//! with a chosen backend and derivative mode. See `dymos --help`.
//!
//! Exit codes: 0 success, 1 misuse (unknown problem, solver or option; bad value),
//! 2 a solve that ended without converging (its summary is still printed).

mod cases;
mod cli;
mod coloring;
mod files;
mod output;
mod record;
mod redirect;
mod report;
mod run;

use clap::Parser;
use std::process::ExitCode;

fn main() -> ExitCode {
    match real_main() {
        Ok(run::Outcome::Success) => ExitCode::SUCCESS,
        Ok(run::Outcome::NotConverged) => ExitCode::from(2),
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}

fn real_main() -> anyhow::Result<run::Outcome> {
    let (args, extra) = cli::split_problem_options(std::env::args_os().collect())?;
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
            run::run(args)
        }
        cli::Command::Coloring(mut args) => {
            args.extra = extra;
            coloring::coloring(args)
        }
    }
}
