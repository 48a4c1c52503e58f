//! `omnimod-sim`: the kinematic, contact and multibody models on the command line, for teachers and scripts.
//! Prints one JSON object on stdout. A bad command line (clap's refusal) prints its
//! reason and the usage line on stderr, bad input one line; both exit with code 2.

mod args;
mod cli;
mod commands;
mod compare_out;
mod csv_out;
mod exercise_cmd;
mod grade_cmd;
mod grade_csv;
mod manifest;
mod scorm;

use std::io::Write;
use std::process::ExitCode;

use clap::Parser;

use cli::{Cli, Cmd};

fn main() -> ExitCode {
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return refuse_command_line(&e),
    };
    let result = match &cli.command {
        Cmd::Exercise(command) => exercise_cmd::run(command),
        command => commands::run_command(command),
    };
    match result {
        Ok(value) => emit(&mut std::io::stdout(), &format!("{value}\n")),
        Err(message) => {
            let _ = writeln!(std::io::stderr(), "omnimod-sim: error: {message}");
            ExitCode::from(2)
        }
    }
}

/// `--help` and `--version` go to stdout; a refusal prints its reason and usage.
fn refuse_command_line(e: &clap::Error) -> ExitCode {
    if e.kind() == clap::error::ErrorKind::DisplayVersion {
        // Every command's `--version` names the program, not the subcommand.
        return emit(
            &mut std::io::stdout(),
            concat!("omnimod-sim ", env!("CARGO_PKG_VERSION"), "\n"),
        );
    }
    if !e.use_stderr() {
        return emit(&mut std::io::stdout(), &e.render().to_string());
    }
    let argv: Vec<std::ffi::OsString> = std::env::args_os().skip(1).collect();
    let (usage, command) = cli::usage(&argv);
    let text = format!(
        "omnimod-sim: error: {}\n{usage}\nFor more information, try '{command} --help'.\n",
        cli::reason(e)
    );
    let _ = std::io::stderr().write_all(text.as_bytes());
    ExitCode::from(2)
}

/// Writes to stdout; a closed pipe (`| head`) is not worth a panic.
fn emit(out: &mut impl Write, text: &str) -> ExitCode {
    match out.write_all(text.as_bytes()).and_then(|()| out.flush()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(_) => ExitCode::from(1),
    }
}
