//! The commands: one module each, all reporting through one [`Diagnostics`].

mod apply;
mod check;
mod compose;
mod convert;
mod diff;
mod hat;
mod invert;
mod stream;

use crate::cli::{Cli, Command};
use crate::diag::{message, Diagnostics, Error};
use std::io::Write;

/// Writes a whole text to stdout (for the commands that are not a stream of records).
fn write_stdout(text: &[u8]) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    out.write_all(text)?;
    out.flush()?;
    Ok(())
}

/// Runs a parsed command line and returns its exit status.
pub fn run(cli: &Cli) -> u8 {
    let r = cli.command.rotation();
    let mut diag = Diagnostics::new(r.quiet, r.strict);
    let result = match &cli.command {
        Command::Convert(args) => convert::run(args, &mut diag),
        Command::Compose(args) => compose::run(args, &mut diag),
        Command::Invert(args) => invert::run(args, &mut diag),
        Command::Apply(args) => apply::run(args, &mut diag),
        Command::Check(args) => check::run(args, &mut diag),
        Command::Diff(args) => diff::run(args, &mut diag),
        Command::Hat(args) => hat::run(args, &mut diag),
    };
    diag.finish();
    match result {
        Ok(()) => 0,
        Err(e) => match e.exit_code() {
            None => 0,
            Some(code) => {
                message(&format!("error: {e}"));
                code
            }
        },
    }
}
