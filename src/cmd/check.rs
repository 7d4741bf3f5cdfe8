//! `rot check --from FORM [VALUES]`: what the input is. For a matrix its orthogonality error and
//! determinant, for a quaternion its norm; for every form the axis and angle, the Euler angles in
//! `--seq` with the distance to gimbal lock, and a verdict: exit 0 when every record is a rotation
//! within `--tolerance`, 1 when not.

use super::convert::{form_options, record_error};
use super::stream::{self, Input, Records};
use crate::cli::CheckArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::Form;
use crate::io::{Item, Shape};
use crate::rotation::{from_radians, matrix_defects, quat_norm, EulerSequence, Rotation};

const VALID: Item = Item {
    label: "valid",
    key: "valid",
    columns: &["valid"],
    names: &["valid"],
    shape: Shape::Flag,
};
const ORTHOGONALITY: Item = Item {
    label: "orthogonality",
    key: "orthogonality",
    columns: &["orthogonality"],
    names: &["orthogonality"],
    shape: Shape::Number,
};
const DET: Item = Item {
    label: "det",
    key: "det",
    columns: &["det"],
    names: &["det"],
    shape: Shape::Number,
};
const NORM: Item = Item {
    label: "norm",
    key: "norm",
    columns: &["norm"],
    names: &["norm"],
    shape: Shape::Number,
};
const LOCK: Item = Item {
    label: "lock distance",
    key: "lock_distance",
    columns: &["lock_distance"],
    names: &["lock_distance"],
    shape: Shape::Number,
};

/// Runs `rot check`.
pub fn run(args: &CheckArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let from = args.from.resolve(r.seq);
    let options = form_options(r);
    let mut items = vec![VALID];
    match from {
        Form::Matrix => items.extend([ORTHOGONALITY, DET]),
        Form::Quat => items.push(NORM),
        _ => {}
    }
    items.extend([
        Item::AXIS,
        Item::ANGLE,
        Item::of(Form::Euler(r.seq), false),
        LOCK,
    ]);
    let input = Input::values_or_stream(&args.values);
    let records = Records::open(
        &args.stream,
        input,
        Item::of(from, r.scalar_last),
        items,
        r.precision,
    )?
    .labelled();
    let (mut invalid, mut count) = (0usize, 0usize);
    let quiet = crate::form::FormOptions {
        tolerance: f64::INFINITY,
        ..options
    };
    stream::run(
        records,
        args.stream.on_error,
        diag,
        |values, at, _, results| {
            count += 1;
            let mut x = [0.0; 9];
            for (x, v) in x.iter_mut().zip(values) {
                *x = v.number;
            }
            let n = values.len();
            let mut k = 1;
            let mut valid = true;
            match from {
                Form::Matrix if n == 9 => {
                    let (error, det) = matrix_defects([
                        [x[0], x[1], x[2]],
                        [x[3], x[4], x[5]],
                        [x[6], x[7], x[8]],
                    ]);
                    if !error.is_finite() || !det.is_finite() {
                        return Err(too_large(at));
                    }
                    valid = det > 0.0 && error <= options.tolerance;
                    results[1] = error;
                    results[2] = det;
                    k = 3;
                }
                Form::Quat if n == 4 => {
                    let norm = quat_norm([x[0], x[1], x[2], x[3]]);
                    if !norm.is_finite() {
                        return Err(too_large(at));
                    }
                    valid = (norm - 1.0).abs() <= options.tolerance;
                    results[1] = norm;
                    k = 2;
                }
                _ => {}
            }
            let (pose, _) = from.read(values, &quiet).map_err(|e| record_error(e, at))?;
            report(&pose.rotation, r.seq, options.unit, &mut results[k..]);
            results[0] = if valid { 1.0 } else { 0.0 };
            if !valid {
                invalid += 1;
            }
            Ok(())
        },
    )?;
    if invalid > 0 {
        return Err(Error::input(
            Location::Arguments,
            if count == 1 {
                format!(
                    "not a rotation within the tolerance {}",
                    crate::rotation::short(options.tolerance)
                )
            } else {
                format!(
                    "{invalid} of {count} records are not rotations within the tolerance {}",
                    crate::rotation::short(options.tolerance)
                )
            },
        ));
    }
    Ok(())
}

fn too_large(at: Location) -> Error {
    Error::Input {
        at,
        kind: "bad value",
        message: "the values are too large to check".to_string(),
    }
}

/// Axis, angle, Euler angles and the distance to gimbal lock, in `unit`.
fn report(
    rotation: &Rotation,
    seq: EulerSequence,
    unit: crate::rotation::AngleUnit,
    out: &mut [f64],
) {
    let (axis, angle) = rotation.to_axis_angle(unit);
    out[..3].copy_from_slice(&axis);
    out[3] = angle;
    let e = rotation.to_euler(seq, unit);
    out[4..7].copy_from_slice(&e.angles);
    out[7] = from_radians(e.lock_distance(), unit);
}
