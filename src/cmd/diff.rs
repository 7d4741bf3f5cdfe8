//! `rot diff A B`: the angle between two rotations (the geodesic distance, 2·atan2(‖v‖, |w|) of A⁻¹B)
//! and the axis of A⁻¹B; with `--max`, a check for Makefiles.

use super::convert::{form_options, warn};
use super::stream::{self, Input, Records};
use crate::cli::DiffArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormName};
use crate::io::{Item, Shape};
use crate::literal::{parse_operand, Operand};
use crate::rotation::{from_radians, Angle, Rotation};
use crate::value::parse_value;

const ANGLE: Item = Item {
    label: "angle",
    key: "angle",
    columns: &["angle"],
    names: &["angle"],
    shape: Shape::Number,
};

const AXIS: Item = Item {
    label: "axis",
    key: "axis",
    columns: &["ax", "ay", "az"],
    names: &["x", "y", "z"],
    shape: Shape::Array,
};

/// Runs `rot diff`.
pub fn run(args: &DiffArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let options = form_options(r);
    let [a, b] = &args.operands[..] else {
        return Err(Error::Usage(
            "rot diff compares two rotations: A B".to_string(),
        ));
    };
    let (a, b) = (
        parse_operand(a, r.seq, &options)?,
        parse_operand(b, r.seq, &options)?,
    );
    for op in [a, b] {
        if let Operand::Rotation(_, w) = op {
            warn(diag, Location::Arguments, w)?;
        }
    }
    let max = match &args.max {
        None => None,
        Some(text) => {
            let v = parse_value(text).map_err(|e| Error::Usage(format!("--max: {e}")))?;
            let angle = Angle {
                value: v.number,
                unit: v.unit.unwrap_or(options.unit),
            };
            Some((angle.to_radians(), text.clone()))
        }
    };
    let stream = matches!(a, Operand::Stream) || matches!(b, Operand::Stream);
    if matches!((a, b), (Operand::Stream, Operand::Stream)) {
        return Err(Error::Usage(
            "- may stand for one of A and B, not both".to_string(),
        ));
    }
    let from = args
        .from
        .unwrap_or(FormName::Form(Form::Quat))
        .resolve(r.seq);
    let input = if stream {
        Input::Stream
    } else {
        Input::Nothing
    };
    let records = Records::open(
        &args.stream,
        input,
        Item::of(from, r.scalar_last),
        vec![ANGLE, AXIS],
        r.precision,
    )?;
    let (mut count, mut over, mut last) = (0usize, 0usize, 0.0);
    stream::run(
        records,
        args.stream.on_error,
        diag,
        |values, at, diag, results| {
            let read = |diag: &mut Diagnostics| -> Result<Rotation, Error> {
                let (rotation, warning) = from
                    .read(values, &options)
                    .map_err(|e| super::convert::record_error(e, at))?;
                warn(diag, at, warning)?;
                Ok(rotation)
            };
            let (ra, rb) = match (a, b) {
                (Operand::Rotation(ra, _), Operand::Rotation(rb, _)) => (ra, rb),
                (Operand::Stream, Operand::Rotation(rb, _)) => (read(diag)?, rb),
                (Operand::Rotation(ra, _), Operand::Stream) => (ra, read(diag)?),
                (Operand::Stream, Operand::Stream) => unreachable!("refused above"),
            };
            let (angle, axis) = ra.angle_to(&rb);
            count += 1;
            last = angle;
            if max.as_ref().is_some_and(|(m, _)| angle > *m) {
                over += 1;
            }
            results[0] = from_radians(angle, options.unit);
            results[1..].copy_from_slice(&axis);
            Ok(())
        },
    )?;
    match max {
        Some((_, text)) if over > 0 => Err(Error::input(
            Location::Arguments,
            if stream {
                format!("{over} of {count} angles exceed --max {text}")
            } else {
                format!(
                    "the angle between the rotations, {last} rad ({}°), exceeds --max {text}",
                    from_radians(last, crate::rotation::AngleUnit::Degrees)
                )
            },
        )),
        _ => Ok(()),
    }
}
