use clap::Parser;
use rot::cli::{protect_negative_values, Cli};
use std::process::ExitCode;

fn main() -> ExitCode {
    match Cli::try_parse_from(protect_negative_values(std::env::args_os())) {
        Ok(cli) => ExitCode::from(rot::cmd::run(&cli)),
        Err(e) => {
            // Help and version go to stdout with status 0; usage errors to stderr with 2.
            let _ = e.print();
            ExitCode::from(e.exit_code() as u8)
        }
    }
}
