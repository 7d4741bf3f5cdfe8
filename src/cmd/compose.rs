//! `rot compose L1 L2 ... Ln`: the product L1·L2·…·Ln (Ln acts first on a vector, as the seed's
//! T₂T₁, §2.3); with one `-` among the operands, the product for each rotation of the stream.

use super::convert::{form_options, outputs, warn, Converter};
use super::stream::{self, Input, Records};
use crate::cli::ComposeArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormName};
use crate::literal::{parse_operand, Operand};
use crate::rotation::Rotation;

/// The operands left and right of `-` (or all of them, with none), multiplied out.
pub(super) struct Operands {
    pub left: Rotation,
    pub right: Rotation,
    pub stream: bool,
}

/// Parses operands, reports their warnings, and multiplies those on each side of `-`.
pub(super) fn operands(
    texts: &[String],
    r: &crate::cli::RotationArgs,
    diag: &mut Diagnostics,
) -> Result<Operands, Error> {
    let options = form_options(r);
    let (mut left, mut right, mut stream) = (Rotation::identity(), Rotation::identity(), false);
    for text in texts {
        match parse_operand(text, r.seq, &options)? {
            Operand::Stream if stream => {
                return Err(Error::Usage(
                    "- may stand once among the operands".to_string(),
                ));
            }
            Operand::Stream => stream = true,
            Operand::Rotation(rotation, warning) => {
                warn(diag, Location::Arguments, warning)?;
                if stream {
                    right = right.compose(&rotation);
                } else {
                    left = left.compose(&rotation);
                }
            }
        }
    }
    Ok(Operands {
        left,
        right,
        stream,
    })
}

/// Runs `rot compose`.
pub fn run(args: &ComposeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let ops = operands(&args.operands, r, diag)?;
    let from = args
        .from
        .unwrap_or(FormName::Form(Form::Quat))
        .resolve(r.seq);
    let (to, all) = outputs(&args.to, r.seq);
    if all {
        return Err(Error::Usage("--to all is for rot convert".to_string()));
    }
    let mut converter = Converter::new(from, to, r, args.stream.quat_sign);
    let input = if ops.stream {
        Input::Stream
    } else {
        Input::Nothing
    };
    if !ops.stream && args.from.is_some() {
        return Err(Error::Usage(
            "--from is the form of the rotations read for -, which is not among the operands"
                .to_string(),
        ));
    }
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
            let product = if ops.stream {
                let rotation = converter.read(values, at, diag)?;
                ops.left.compose(&rotation).compose(&ops.right)
            } else {
                ops.left
            };
            converter.write(&product, at, diag, results)
        },
    )
}
