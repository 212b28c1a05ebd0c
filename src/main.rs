//! `flexhub`: the command-line front end of the flexhub workspace.
//!
//! Every subcommand prints CSV to stdout. Bad input gives one line on
//! stderr and exit code 2 (usage errors from `clap` also exit with 2).

mod cli;
mod commands;
mod values;

use clap::Parser;
use std::io::Write;
use std::process::ExitCode;

fn main() -> ExitCode {
    let args = cli::Cli::parse();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let result = match args.command {
        cli::Command::Exact(a) => commands::exact::run(&a, &mut out),
        cli::Command::Shape(a) => commands::shape::run(&a, &mut out),
        cli::Command::Modal(a) => commands::modal::run(&a, &mut out),
        cli::Command::Spinup(a) => commands::spinup::run(&a, &mut out),
        cli::Command::Chain(a) => commands::chain::run(&a, &mut out),
        cli::Command::Campbell(a) => commands::campbell::run(&a, &mut out),
        cli::Command::Advise(a) => commands::advise::run(&a, &mut out),
        cli::Command::Simulate(a) => commands::simulate::run(&a, &mut out),
        cli::Command::Report(a) => commands::report::run(&a),
    };
    match result.and_then(|()| out.flush().map_err(cli::CliError::from)) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // A closed pipe (`| head`) is not an error worth reporting.
            if let cli::CliError::Io(io) = &e {
                if io.kind() == std::io::ErrorKind::BrokenPipe {
                    return ExitCode::SUCCESS;
                }
            }
            eprintln!("flexhub: error: {e}");
            ExitCode::from(2)
        }
    }
}
