//! `rot invert`: the inverse Rᵀ (§2.2) of rotations given as values or read from a stream.

use super::convert::{map, outputs, Converter};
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
    let converter = Converter::new(from, to, r, args.stream.quat_sign);
    map(
        converter,
        &args.values,
        &args.stream,
        r.precision,
        diag,
        |r| r.inverse(),
    )
}
