//! The commands: one module each, all reporting through one [`Diagnostics`].

mod convert;
mod stream;

use crate::cli::{Cli, Command};
use crate::diag::{message, Diagnostics};

/// Runs a parsed command line and returns its exit status.
pub fn run(cli: &Cli) -> u8 {
    let (result, diag) = match &cli.command {
        Command::Convert(args) => {
            let mut diag = Diagnostics::new(args.rotation.quiet, args.rotation.strict);
            (convert::run(args, &mut diag), diag)
        }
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
