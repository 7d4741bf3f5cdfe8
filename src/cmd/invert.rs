//! `rot invert`: the inverse Rᵀ (§2.2) of rotations, and [Rᵀ −Rᵀt; 0ᵀ 1] of poses, given as values or
//! read from a stream.

use super::convert::{input_form, map, output_forms, Converter};
use crate::cli::InvertArgs;
use crate::diag::{Diagnostics, Error};
use crate::form::{FormName, OutputName};

/// Runs `rot invert`.
pub fn run(args: &InvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let from_stream = args.values.is_empty();
    let from = input_form(args.from, &args.stream, from_stream, r, None)?;
    let same = [OutputName::Form(FormName::Form(from.0))];
    let (to, scalar_last, all) = output_forms(&args.to, &args.stream, from_stream, r, &same)?;
    if all {
        return Err(Error::Usage("--to all is for rot convert".to_string()));
    }
    let converter = Converter::new(from, (to, scalar_last), r, args.stream.quat_sign);
    converter.check_rotation_only(from.0.is_pose(), args.rotation_only)?;
    map(
        converter,
        &args.values,
        &args.stream,
        r.precision,
        diag,
        |p| p.inverse(),
    )
}
