//! `rot convert`: from one form to others, for values on the command line or a stream.

use super::write_stdout;
use crate::cli::ConvertArgs;
use crate::codec::{form_error, map_poses, Codec};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, OutputName};
use crate::io::values::parse_arguments;
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{AngleUnit, EulerSequence, QuatSign};

/// Runs `rot convert`.
pub fn run(args: &ConvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?
        .with_threads(&args.threads);
    let from = args.from.from.map(|n| plan.form(n));
    if args.to.to.contains(&OutputName::All) {
        return everything(args, &plan, from, diag);
    }
    let mut input = plan.open(Source::values_or_stream(&args.values), Holds::given(from))?;
    let (to, _) = plan.outputs(&args.to.to, input.format, None)?;
    let Some(from) = input.form else {
        return Ok(()); // an empty stream, which names no form
    };
    let codec = Codec::new(from, to, &plan);
    codec.check_rotation_only(from.is_pose(), args.to.rotation_only)?;
    codec.check_angle_order_used(&plan)?;
    let frames = plan.frames;
    map_poses(&plan, &mut input, codec, diag, 0.0, |p| frames.pose(&p))
}

/// `--to all`: every form of one rotation, labelled, for a person.
fn everything(
    args: &ConvertArgs,
    plan: &Plan,
    from: Option<Form>,
    diag: &mut Diagnostics,
) -> Result<(), Error> {
    if args.values.is_empty() || args.to.to.len() > 1 {
        return Err(Error::usage(
            "--to all shows one rotation given as VALUES, and goes with no other --to form",
        ));
    }
    let Some(from) = from else {
        return Err(Error::usage(
            "--from FORM is needed: values do not say their form",
        ));
    };
    let at = Location::Arguments;
    let values = parse_arguments(&args.values)?;
    let mut read = from
        .read(&values, &plan.options)
        .map_err(|e| form_error(e, at))?;
    diag.warn_if(at, read.warning.take())?;
    let pose = plan.frames.pose(&read.pose);
    let rotation = pose.rotation;
    let mut numbers = crate::format::NumberFormat::new(args.report.precision.map(usize::from));
    let mut line = |label: &str, values: &[f64]| {
        // A label as long as the column still ends with a space.
        let mut text = format!("{label:<21} ").into_bytes();
        for (i, &x) in values.iter().enumerate() {
            if i > 0 {
                text.push(b' ');
            }
            numbers.write(&mut text, x);
        }
        String::from_utf8(text).expect("numbers are ASCII")
    };
    let mut out = Vec::new();
    if from.is_pose() {
        out.push(line("translation", &pose.translation));
    }
    let m = plan.options.matrix(&rotation);
    let label = if plan.options.passive {
        "matrix C = Rᵀ"
    } else {
        "matrix"
    };
    out.push(line(label, &m[0]));
    out.push(line("", &m[1]));
    out.push(line("", &m[2]));
    let [w, x, y, z] = rotation.to_quat(QuatSign::Positive);
    out.push(line("quat (w x y z)", &[w, x, y, z]));
    out.push(line("quat (x y z w)", &[x, y, z, w]));
    let (axis, angle) = rotation.to_axis_angle(AngleUnit::Radians);
    out.push(line("axis", &axis));
    out.push(line(
        "angle (rad, deg)",
        &[angle, rotation.to_axis_angle(AngleUnit::Degrees).1],
    ));
    out.push(line(
        "rotvec (rad)",
        &rotation.to_rotvec(AngleUnit::Radians),
    ));
    if rotation.tilt() == 0.0 {
        // A turn about z: in the plane too.
        out.push(line(
            "theta (rad, deg)",
            &[
                rotation.to_angle(AngleUnit::Radians),
                rotation.to_angle(AngleUnit::Degrees),
            ],
        ));
        out.push(line("complex (c s)", &rotation.to_complex()));
    }
    for seq in std::iter::once(EulerSequence::ZYX)
        .chain((plan.seq != EulerSequence::ZYX).then_some(plan.seq))
    {
        let e = rotation.to_euler(seq, AngleUnit::Degrees);
        // The sequence of --seq by axis, where --angle-order says so.
        let order = plan.angle_order.filter(|_| seq == plan.seq);
        let ordered = |unit, angles| match order {
            Some(order) => order.written(seq, angles, unit),
            None => angles,
        };
        let order = order.map_or(String::new(), |o| format!(", {o}"));
        out.push(line(
            &format!("euler {seq} (deg{order})"),
            &ordered(AngleUnit::Degrees, e.angles),
        ));
        out.push(line(
            &format!("euler {seq} (rad{order})"),
            &ordered(
                AngleUnit::Radians,
                rotation.to_euler(seq, AngleUnit::Radians).angles,
            ),
        ));
        diag.warn_if(at, e.warning(plan.options.gimbal_tolerance, read.error))?;
    }
    let mut text = out.join("\n");
    text.push('\n');
    write_stdout(text.as_bytes())
}
