//! `rot invert`: the inverse Rᵀ (§2.2) of rotations given as values or read from a stream.

use super::convert::{outputs, Converter};
use super::stream::{self, Input, Records};
use crate::cli::InvertArgs;
use crate::diag::{Diagnostics, Error};
use crate::form::OutputName;

/// Runs `rot invert`.
pub fn run(args: &InvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let from = args.from.resolve(r.seq);
    let names = if args.to.is_empty() {
        vec![OutputName::Form(args.from)]
    } else {
        args.to.clone()
    };
    let (to, all) = outputs(&names, r.seq);
    if all {
        return Err(Error::Usage("--to all is for rot convert".to_string()));
    }
    let mut converter = Converter::new(from, to, r, args.stream.quat_sign);
    let input = Input::values_or_stream(&args.values);
    let records = Records::open(
        &args.stream,
        input,
        converter.input(),
        converter.items(),
        r.precision,
    )?;
    stream::run(
        records,
        args.stream.on_error,
        diag,
        |values, at, diag, results| {
            let rotation = converter.read(values, at, diag)?;
            converter.write(&rotation.inverse(), at, diag, results)
        },
    )
}
