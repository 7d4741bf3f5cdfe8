//! The commands: one module each, all reporting through one [`Diagnostics`].

mod align;
mod align_vectors;
mod ape;
mod apply;
mod check;
mod compare;
mod compose;
mod convert;
mod diff;
pub mod generate;
mod hat;
mod identify;
mod invert;
mod mean;
mod random;
mod resample;
mod rpe;
mod slerp;

use crate::cli::{Cli, Command};
use crate::diag::{message, Diagnostics, Error};
use std::io::Write;

/// The angle an option gives (radians unless --degrees or a suffix), its warning reported.
fn angle_option(
    flag: &str,
    text: &str,
    options: &crate::form::FormOptions,
    diag: &mut Diagnostics,
) -> Result<crate::rotation::Angle, Error> {
    let v = crate::value::parse_value(text).map_err(|e| Error::usage(format!("{flag}: {e}")))?;
    let (angle, warning) = crate::form::angle_of(v, options);
    diag.warn_if(crate::diag::Location::Arguments, warning)?;
    Ok(angle)
}

/// Writes a whole text to stdout (for what is not a stream of records).
fn write_stdout(text: &[u8]) -> Result<(), Error> {
    let mut out = std::io::stdout().lock();
    out.write_all(text)?;
    out.flush()?;
    Ok(())
}

/// Runs a parsed command line and returns its exit status.
pub fn run(cli: &Cli) -> u8 {
    let result = match (&cli.generate, &cli.command) {
        (Some(what), None) => generate::generate(what).and_then(|text| write_stdout(&text)),
        (Some(_), Some(_)) => Err(Error::usage("--generate goes without a command")),
        (None, Some(command)) => return run_command(command),
        (None, None) => Err(Error::usage("no command given; see rot --help")),
    };
    finish(result, &mut Diagnostics::default())
}

fn run_command(command: &Command) -> u8 {
    let report = command.report();
    let mut diag = Diagnostics::new(report.quiet, report.strict);
    let result = match command {
        Command::Convert(args) => convert::run(args, &mut diag),
        Command::Compose(args) => compose::run(args, &mut diag),
        Command::Invert(args) => invert::run(args, &mut diag),
        Command::Apply(args) => apply::run(args, &mut diag),
        Command::Check(args) => check::run(args, &mut diag),
        Command::Diff(args) => diff::run(args, &mut diag),
        Command::Hat(args) => hat::run(args, &mut diag),
        Command::Slerp(args) => slerp::run(args, &mut diag),
        Command::Mean(args) => mean::run(args, &mut diag),
        Command::Random(args) => random::run(args, &mut diag),
        Command::AlignVectors(args) => align_vectors::run(args, &mut diag),
        Command::Identify(args) => identify::run(args, &mut diag),
        Command::Ape(args) => ape::run(args, &mut diag),
        Command::Rpe(args) => rpe::run(args, &mut diag),
        Command::Align(args) => align::run(args, &mut diag),
        Command::Resample(args) => resample::run(args, &mut diag),
    };
    finish(result, &mut diag)
}

/// Prints the summaries of `diag` and the error, if any, and returns the exit status.
fn finish(result: Result<(), Error>, diag: &mut Diagnostics) -> u8 {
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
