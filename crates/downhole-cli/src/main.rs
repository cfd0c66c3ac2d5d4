//! The `downhole` binary: parse the command line, dispatch, map errors to exit codes (see
//! the library docs of `downhole_cli` for the commands).

use clap::Parser;
use clap::error::ErrorKind;
use downhole_cli::cli::{Cli, Command};
use downhole_cli::error::CliResult;
use downhole_cli::{params_cmd, run_cmd, stability_cmd, sweep_cmd};
use std::process::ExitCode;

/// The first paragraph of a clap error, joined into one line.
fn one_line(text: &str) -> String {
    text.trim_start()
        .split("\n\n")
        .next()
        .unwrap_or_default()
        .lines()
        .map(str::trim)
        .collect::<Vec<_>>()
        .join(" ")
}

fn dispatch(cli: &Cli) -> CliResult<()> {
    match &cli.command {
        Command::Run(a) => run_cmd::execute(a),
        Command::Sweep(a) => sweep_cmd::execute(a),
        Command::Params(a) => params_cmd::execute(a),
        Command::Stability(a) => stability_cmd::execute(a),
    }
}

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            return match e.kind() {
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
                    print!("{e}");
                    ExitCode::SUCCESS
                }
                ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
                    eprint!("{e}");
                    ExitCode::from(2)
                }
                _ => {
                    eprintln!("{} (see `downhole --help`)", one_line(&e.to_string()));
                    ExitCode::from(2)
                }
            };
        }
    };
    match dispatch(&cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
