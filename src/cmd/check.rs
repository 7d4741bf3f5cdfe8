//! `rot check [--from FORM] [VALUES]`: what the input is. For a matrix (or a pose's rotation block)
//! its orthogonality error and determinant, for a quaternion (or a complex number) its norm; for every
//! rotation the axis and angle, the Euler angles in `--seq` with the distance to gimbal lock (in the
//! plane, the angle θ); and a verdict: exit 0 when
//! every record is a rotation within `--tolerance`, 1 when not. Values that are no rotation at all (a
//! reflection, a singular matrix, a zero quaternion) are reported as far as they go.

use crate::cli::{CheckArgs, OutputArgs};
use crate::diag::{Diagnostics, Error, ErrorKind, Location};
use crate::form::{Checks, Defects, Form, FormOptions};
use crate::format::{short, shortest};
use crate::io::stamp::StampUnit;
use crate::io::{Item, Shape};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{from_radians, AngleUnit, EulerSequence, Pose, Rotation};
use crate::stream;
use crate::traj::{between, Poses};

const VALID: Item = Item {
    shape: Shape::Flag,
    ..Item::number(&["valid"])
};
const ORTHOGONALITY: Item = Item::number(&["orthogonality"]);
const DET: Item = Item::number(&["det"]);
const NORM: Item = Item::number(&["norm"]);
/// The angle θ ∈ (−π, π] of a turn in the plane.
const THETA: Item = Item::number(&["theta"]);
const LOCK: Item = Item {
    label: "lock distance",
    ..Item::number(&["lock_distance"])
};

/// Runs `rot check`.
pub fn run(args: &CheckArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(
        &args.rotations,
        &OutputArgs::default(),
        &args.report,
        &args.stream,
    )?;
    if args.trajectory {
        return trajectory(args, &plan, diag);
    }
    let from = args.from.from.map(|n| plan.form(n));
    let mut input = plan.open(Source::values_or_stream(&args.values), Holds::given(from))?;
    let Some(from) = input.form else {
        return Ok(()); // an empty stream, which names no form
    };
    plan.check_angle_order_used(&[from])?;
    let (seq, tolerance) = (plan.seq, plan.options.tolerance);
    let mut items = vec![VALID];
    match from.kind().row().checks {
        Checks::Matrix(_) | Checks::Matrix2(_) => items.extend([ORTHOGONALITY, DET]),
        Checks::Quat(_) | Checks::Complex(_) => items.push(NORM),
        Checks::None => {}
    }
    let first_report = items.len();
    // (Frames that take z elsewhere make the turns ones in space: reported as such.)
    let planar = from.is_planar() && plan.frames.keep_the_plane();
    if planar {
        items.push(THETA);
    } else {
        items.extend([
            Item::AXIS,
            Item::ANGLE,
            *Form::Euler(seq, None).item(),
            LOCK,
        ]);
    }
    let width = items.iter().map(Item::len).sum();
    // (A report keeps what it is about, not the input's timestamps: no note of them dropped.)
    let (mut writer, _) = plan.writer(Some(&input), items, true)?;
    let mut run = plan.run(diag, None);
    // Every reading goes through; the verdict is the report's, not a warning's.
    let quiet = FormOptions {
        tolerance: f64::INFINITY,
        ..plan.options
    };
    let (mut invalid, mut count) = (0usize, 0usize);
    // The first record that is no rotation: where, what is wrong, and whether only by the tolerance.
    let mut first_invalid: Option<(Location, String, bool)> = None;
    stream::map(
        &mut run,
        &mut input.reader,
        &mut writer,
        width,
        |values, at, _, results| {
            count += 1;
            results.fill(f64::NAN);
            let mut wrong = None;
            match from.defects(values) {
                Defects::Matrix { orthogonality, det } => {
                    if !orthogonality.is_finite() || !det.is_finite() {
                        return Err(too_large(at));
                    }
                    results[1] = orthogonality;
                    results[2] = det;
                    if orthogonality > tolerance && det > 0.0 {
                        wrong = Some((format!("‖RᵀR − I‖ = {}", short(orthogonality)), true));
                    }
                }
                Defects::Quat { norm } => {
                    if !norm.is_finite() {
                        return Err(too_large(at));
                    }
                    results[1] = norm;
                    if (norm - 1.0).abs() > tolerance && norm > 0.0 {
                        wrong = Some((
                            format!(
                                "its norm is {} (off 1 by {})",
                                shortest(norm),
                                short((norm - 1.0).abs())
                            ),
                            true,
                        ));
                    }
                }
                Defects::None => {}
            }
            match from.read(values, &quiet) {
                Ok(read) => report(
                    &plan.frames.pose(&read.pose).rotation,
                    planar,
                    seq,
                    plan.options.unit,
                    &mut results[first_report..],
                ),
                Err(e)
                    if e.kind() == ErrorKind::NotARotation || e.kind() == ErrorKind::NotAPose =>
                {
                    wrong = Some((e.to_string(), false))
                }
                Err(e) => return Err(crate::codec::form_error(e, at)),
            }
            results[0] = if wrong.is_none() { 1.0 } else { 0.0 };
            if let Some((why, tolerance)) = wrong {
                invalid += 1;
                first_invalid.get_or_insert((at, why, tolerance));
            }
            Ok(())
        },
    )?;
    let Some((at, why, by_tolerance)) = first_invalid else {
        return Ok(());
    };
    let within = format!("within the tolerance {}", short(tolerance));
    Err(Error::input(
        Location::Arguments,
        match (count == 1 && at == Location::Arguments, by_tolerance) {
            (true, true) => format!("not a rotation {within}: {why}"),
            (true, false) => why,
            (false, _) => format!(
                "{invalid} of {count} records are not rotations {within}; the first, {at}{why}"
            ),
        },
    ))
}

fn too_large(at: Location) -> Error {
    Error::record(at, ErrorKind::BadValue, "the values are too large to check")
}

/// Axis, angle, Euler angles and the distance to gimbal lock, in `unit`; in the plane, the angle.
fn report(rotation: &Rotation, planar: bool, seq: EulerSequence, unit: AngleUnit, out: &mut [f64]) {
    if planar {
        out[0] = rotation.to_angle(unit);
        return;
    }
    let (axis, angle) = rotation.to_axis_angle(unit);
    out[..3].copy_from_slice(&axis);
    out[3] = angle;
    let e = rotation.to_euler(seq, unit);
    out[4..7].copy_from_slice(&e.angles);
    out[7] = from_radians(e.lock_distance(), unit);
}

const POSES: Item = Item::number(&["poses"]);
const DURATION: Item = Item::number(&["duration"]);
const PATH: Item = Item::number(&["path_length"]);
const RATE: Item = Item::number(&["rate"]);
const GAP: Item = Item::number(&["largest_gap"]);
const GAPS: Item = Item::number(&["gaps"]);
const REPEATED: Item = Item::number(&["repeated"]);
const BACKWARDS: Item = Item::number(&["backwards"]);

/// `rot check --trajectory`: the stream as a trajectory, in one record, read pose by pose (in
/// constant memory).
fn trajectory(args: &CheckArgs, plan: &Plan, diag: &mut Diagnostics) -> Result<(), Error> {
    if !args.values.is_empty() {
        return Err(Error::usage("--trajectory checks a stream, not VALUES"));
    }
    let from = args.from.from.map(|n| plan.form(n));
    let spec = plan.read.clone().as_trajectory();
    let name = spec.what();
    let no_stamps = || {
        Error::input(
            Location::Arguments,
            format!("{name} has no timestamps to check as a trajectory"),
        )
    };
    let (_, poses) = Poses::open(&spec, from, &plan.options, false)?;
    let mut poses = poses.ok_or_else(no_stamps)?;
    // The first timestamp and the one before, as written; the first that repeats or goes back.
    let (mut first, mut before, mut unit) = (Vec::new(), Vec::new(), StampUnit::Seconds);
    let mut first_bad: Option<(usize, Vec<u8>)> = None;
    let (mut n, mut repeated, mut backwards, mut gaps) = (0usize, 0usize, 0usize, 0usize);
    let (mut gap_at, mut gap, mut path) = (0usize, 0.0f64, 0.0f64);
    let mut last = Pose::identity();
    // Times between poses from the timestamps as written, exactly (traj::between).
    while let Some(at) = poses.next(Some(diag))? {
        let Some((text, u)) = poses.stamp() else {
            return Err(if n == 0 {
                no_stamps()
            } else {
                Error::input(
                    at,
                    format!("{name}: this pose has no timestamp, and others do"),
                )
            });
        };
        if n == 0 {
            first.extend_from_slice(text);
            unit = u;
        } else {
            let d = between(&before, text, unit);
            repeated += usize::from(d == 0.0);
            backwards += usize::from(d < 0.0);
            if d <= 0.0 && first_bad.is_none() {
                first_bad = Some((n, text.to_vec()));
            }
            if d > gap {
                (gap_at, gap) = (n - 1, d);
            }
            gaps += usize::from(args.max_gap.is_some_and(|limit| d > limit));
            path += last.distance_to(poses.pose());
        }
        before.clear();
        before.extend_from_slice(text);
        last = *poses.pose();
        n += 1;
    }
    if n == 0 {
        return Err(no_stamps());
    }
    let duration = between(&first, &before, unit);
    let rate = if duration > 0.0 {
        (n - 1) as f64 / duration
    } else {
        0.0
    };
    let items = vec![POSES, DURATION, PATH, RATE, GAP, GAPS, REPEATED, BACKWARDS];
    let (mut writer, _) = plan.writer(None, items, true)?;
    let mut run = plan.run(diag, None);
    let values = [
        n as f64,
        duration,
        path,
        rate,
        gap,
        gaps as f64,
        repeated as f64,
        backwards as f64,
    ];
    stream::generate(&mut run, &mut writer, 1, values.len(), |_, _, out| {
        out.copy_from_slice(&values);
        Ok(())
    })?;
    let mut problems = Vec::new();
    if let Some((i, text)) = first_bad {
        problems.push(format!(
            "{repeated} timestamps repeat the one before and {backwards} go back; the first at pose {} ({})",
            i + 1,
            String::from_utf8_lossy(&text)
        ));
    }
    if let Some(limit) = args.max_gap.filter(|_| gaps > 0) {
        problems.push(format!(
            "{gaps} gaps exceed --max-gap {} s; the largest, {} s, before pose {}",
            crate::format::shortest(limit),
            crate::format::shortest(gap),
            gap_at + 2
        ));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error::input(Location::Arguments, problems.join("; ")))
    }
}
