//! `rot compose L1 L2 ... Ln`: the product L1·L2·…·Ln of rotations or poses (Ln acts first on a vector,
//! as the seed's T₂T₁, §2.3); with one `-` among the operands, the product for each record of the
//! stream.

use super::convert::{form_options, input_form, output_forms, warn, Converter};
use super::stream::{self, Input, Records};
use crate::cli::ComposeArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormName, OutputName};
use crate::literal::{parse_operand, Operand};
use crate::rotation::Pose;

/// The operands left and right of `-` (or all of them, with none), multiplied out.
pub(super) struct Operands {
    pub left: Pose,
    pub right: Pose,
    pub stream: bool,
    /// Whether a literal was written as a pose.
    pub poses: bool,
}

/// Parses operands, reports their warnings, and multiplies those on each side of `-`.
pub(super) fn operands(
    texts: &[String],
    r: &crate::cli::RotationArgs,
    diag: &mut Diagnostics,
) -> Result<Operands, Error> {
    let options = form_options(r);
    let (mut left, mut right, mut stream, mut poses) =
        (Pose::identity(), Pose::identity(), false, false);
    for text in texts {
        match parse_operand(text, r.seq, &options)? {
            Operand::Stream if stream => {
                return Err(Error::Usage(
                    "- may stand once among the operands".to_string(),
                ));
            }
            Operand::Stream => stream = true,
            Operand::Literal(literal) => {
                warn(diag, Location::Arguments, literal.warning)?;
                poses |= literal.is_pose;
                if stream {
                    right = right.compose(&literal.pose);
                } else {
                    left = left.compose(&literal.pose);
                }
            }
        }
    }
    Ok(Operands {
        left,
        right,
        stream,
        poses,
    })
}

/// Runs `rot compose`.
pub fn run(args: &ComposeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let ops = operands(&args.operands, r, diag)?;
    let from = input_form(args.from, &args.stream, ops.stream, r, Some(Form::Quat))?;
    let quat = [OutputName::Form(FormName::Form(Form::Quat))];
    let (to, scalar_last, all) = output_forms(&args.to, &args.stream, ops.stream, r, &quat)?;
    if all {
        return Err(Error::Usage("--to all is for rot convert".to_string()));
    }
    let mut converter = Converter::new(from, (to, scalar_last), r, args.stream.quat_sign);
    converter.check_rotation_only(
        ops.poses || (ops.stream && from.0.is_pose()),
        args.rotation_only,
    )?;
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
                let pose = converter.read(values, at, diag)?;
                ops.left.compose(&pose).compose(&ops.right)
            } else {
                ops.left
            };
            converter.write(&product, at, diag, results)
        },
    )
}
