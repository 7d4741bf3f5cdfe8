//! `rot diff A B`: the angle between two rotations (the geodesic distance, 2·atan2(‖v‖, |w|) of A⁻¹B)
//! and the axis of A⁻¹B, and for poses the distance ‖t_B − t_A‖; with `--max-angle` and
//! `--max-distance`, a check for Makefiles.

use super::convert::{form_options, input_form, warn};
use super::stream::{self, Input, Records};
use crate::cli::DiffArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormOptions};
use crate::io::{Item, Shape};
use crate::literal::{parse_operand, Operand};
use crate::rotation::{from_radians, Angle, Pose};
use crate::value::{parse_plain, parse_value};

const DISTANCE: Item = Item {
    label: "distance",
    key: "distance",
    columns: &["distance"],
    names: &["distance"],
    shape: Shape::Number,
};

/// A limit given on the command line: its value (radians for an angle) and its text, for messages.
type Limit = Option<(f64, String)>;

/// Runs `rot diff`.
pub fn run(args: &DiffArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let options = form_options(r);
    let [a, b] = &args.operands[..] else {
        return Err(Error::Usage(
            "rot diff compares two rotations or poses: A B".to_string(),
        ));
    };
    let (a, b) = (
        parse_operand(a, r.seq, &options)?,
        parse_operand(b, r.seq, &options)?,
    );
    for op in [a, b] {
        if let Operand::Literal(l) = op {
            warn(diag, Location::Arguments, l.warning)?;
        }
    }
    let (angle_flag, max_angle) = match &args.max {
        Some(text) => ("--max", Some(text)),
        None => ("--max-angle", args.max_angle.as_ref()),
    };
    let max_angle: Limit = match max_angle {
        None => None,
        Some(text) => {
            let v = parse_value(text).map_err(|e| Error::Usage(format!("{angle_flag}: {e}")))?;
            let angle = Angle {
                value: v.number,
                unit: v.unit.unwrap_or(options.unit),
            };
            Some((angle.to_radians(), text.clone()))
        }
    };
    let max_distance: Limit = match &args.max_distance {
        None => None,
        Some(text) => Some((
            parse_plain(text).map_err(|e| Error::Usage(format!("--max-distance: {e}")))?,
            text.clone(),
        )),
    };
    let stream = matches!(a, Operand::Stream) || matches!(b, Operand::Stream);
    if matches!((a, b), (Operand::Stream, Operand::Stream)) {
        return Err(Error::Usage(
            "- may stand for one of A and B, not both".to_string(),
        ));
    }
    let (from, scalar_last) = input_form(args.from, &args.stream, stream, r, Some(Form::Quat))?;
    let read_options = FormOptions {
        scalar_last,
        ..options
    };
    let poses = [a, b].iter().any(|op| match op {
        Operand::Literal(l) => l.is_pose,
        Operand::Stream => from.is_pose(),
    }) || max_distance.is_some();
    let input = if stream {
        Input::Stream
    } else {
        Input::Nothing
    };
    let mut outputs = vec![Item::ANGLE, Item::AXIS];
    if poses {
        outputs.push(DISTANCE);
    }
    let records = Records::open(
        &args.stream,
        input,
        Item::of(from, scalar_last),
        outputs,
        r.precision,
    )?;
    let (mut count, mut over_angle, mut over_distance) = (0usize, 0usize, 0usize);
    let (mut last_angle, mut last_distance) = (0.0, 0.0);
    stream::run(
        records,
        args.stream.on_error,
        diag,
        |values, at, diag, results| {
            let read = |diag: &mut Diagnostics| -> Result<Pose, Error> {
                let (pose, warning) = from
                    .read(values, &read_options)
                    .map_err(|e| super::convert::record_error(e, at))?;
                warn(diag, at, warning)?;
                Ok(pose)
            };
            let (pa, pb) = match (a, b) {
                (Operand::Literal(la), Operand::Literal(lb)) => (la.pose, lb.pose),
                (Operand::Stream, Operand::Literal(lb)) => (read(diag)?, lb.pose),
                (Operand::Literal(la), Operand::Stream) => (la.pose, read(diag)?),
                (Operand::Stream, Operand::Stream) => unreachable!("refused above"),
            };
            let (angle, axis) = pa.rotation.angle_to(&pb.rotation);
            let distance = pa.distance_to(&pb);
            count += 1;
            (last_angle, last_distance) = (angle, distance);
            over_angle += usize::from(max_angle.as_ref().is_some_and(|(m, _)| angle > *m));
            over_distance += usize::from(max_distance.as_ref().is_some_and(|(m, _)| distance > *m));
            results[0] = from_radians(angle, options.unit);
            results[1..4].copy_from_slice(&axis);
            if poses {
                results[4] = distance;
            }
            Ok(())
        },
    )?;
    let mut problems = Vec::new();
    if let Some((_, text)) = max_angle.filter(|_| over_angle > 0) {
        problems.push(if stream {
            format!("{over_angle} of {count} angles exceed {angle_flag} {text}")
        } else {
            format!(
                "the angle between the rotations, {last_angle} rad ({}°), exceeds {angle_flag} {text}",
                from_radians(last_angle, crate::rotation::AngleUnit::Degrees)
            )
        });
    }
    if let Some((_, text)) = max_distance.filter(|_| over_distance > 0) {
        problems.push(if stream {
            format!("{over_distance} of {count} distances exceed --max-distance {text}")
        } else {
            format!(
                "the distance between the poses, {last_distance}, exceeds --max-distance {text}"
            )
        });
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error::input(Location::Arguments, problems.join("; ")))
    }
}
