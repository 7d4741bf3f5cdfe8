//! `rot diff A B`: the angle between two rotations (the geodesic distance, 2·atan2(‖v‖, |w|) of A⁻¹B)
//! and the axis of A⁻¹B, and for poses the distance ‖t_B − t_A‖; with `--max-angle` and
//! `--max-distance`, a check for Makefiles.

use super::compare::{two_files, TwoFiles};
use crate::cli::{DiffArgs, OutputArgs};
use crate::codec::form_error;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::FormOptions;
use crate::format::shortest;
use crate::io::{Fields, Format, Item, Record};
use crate::literal::{parse_operand, Operand};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{from_radians, AngleUnit, Pose};
use crate::stream;
use crate::value::parse_plain;

const DISTANCE: Item = Item::number(&["distance"]);
/// The signed angle θ ∈ (−π, π] of A⁻¹B, where A and B are in the plane.
const THETA: Item = Item::number(&["theta"]);

/// A limit given on the command line: its flag, its value (radians for an angle) and its text.
struct Limit {
    flag: &'static str,
    value: f64,
    text: String,
}

/// How far past its limit a value went: how many did, and the largest, with its record.
#[derive(Default)]
struct Over {
    count: usize,
    worst: Option<(f64, Location)>,
}

impl Over {
    fn add(&mut self, limit: &Option<Limit>, x: f64, at: Location) {
        if limit.as_ref().is_some_and(|l| x > l.value) {
            self.count += 1;
            if self.worst.is_none_or(|(w, _)| x > w) {
                self.worst = Some((x, at));
            }
        }
    }
}

/// The limits `--max-angle` (or `--max`) and `--max-distance` of `args`.
fn limits(
    args: &DiffArgs,
    options: &FormOptions,
    diag: &mut Diagnostics,
) -> Result<(Option<Limit>, Option<Limit>), Error> {
    let max_angle = match (&args.max, &args.max_angle) {
        (Some(text), _) => Some(("--max", text)),
        (None, Some(text)) => Some(("--max-angle", text)),
        (None, None) => None,
    };
    let max_angle = match max_angle {
        None => None,
        Some((flag, text)) => {
            let angle = super::angle_option(flag, text, options, diag)?;
            Some(Limit {
                flag,
                value: angle.to_radians(),
                text: text.clone(),
            })
        }
    };
    let max_distance = match &args.max_distance {
        None => None,
        Some(text) => Some(Limit {
            flag: "--max-distance",
            value: parse_plain(text).map_err(|e| Error::usage(format!("--max-distance: {e}")))?,
            text: text.clone(),
        }),
    };
    Ok((max_angle, max_distance))
}

/// A value past its limit as a message shows it: an angle in radians and degrees.
fn shown(value: f64, angle: bool) -> String {
    if angle {
        let degrees = shortest(from_radians(value, AngleUnit::Degrees));
        format!("{} rad ({degrees}°)", shortest(value))
    } else {
        shortest(value)
    }
}

/// `rot diff GT EST` of two trajectory files: for each pair of poses (paired by time as `rot ape`
/// pairs them, or by index), GT's timestamp, the angle and axis of GTᵢ⁻¹·ESTⱼ and the distance
/// between their positions; CSV unless `-o` or `--out` say otherwise.
fn trajectories(args: &DiffArgs, two: TwoFiles, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(
        &args.rotations,
        &OutputArgs::default(),
        &args.report,
        &two.output,
    )?;
    let options = plan.options;
    let limits = limits(args, &options, diag)?;
    let paired = super::compare::paired(&two.files, &two.compare, false, diag)?;
    let items = vec![Item::ANGLE, Item::AXIS, DISTANCE];
    let mut writer = plan
        .write
        .open_stamped(paired.stamp_unit(), Format::Csv, items)?;
    let format = plan.write.named_format().unwrap_or(Format::Csv);
    let mut run = plan.run(diag, None);
    if paired.stamp_unit().is_some() && !matches!(format, Format::Csv | Format::Json) {
        run.notes.push(format!(
            "the pairs' timestamps are dropped: {} output has none (write CSV or JSON to keep them)",
            format.name()
        ));
    }
    // For each limit, how many went over, and the largest with its pair and its time as written.
    let mut over = [
        (0usize, None::<(f64, usize)>, Vec::new()),
        (0, None, Vec::new()),
    ];
    let mut out = [0.0; 7];
    let mut k = 0;
    let walked = paired.walk(None, |p| {
        let (gt, est) = (plan.frames.pose(p.gt), plan.frames.pose(p.est));
        let (angle, axis) = gt.rotation.angle_to(&est.rotation);
        let distance = gt.distance_to(&est);
        for ((limit, x), (count, worst, time)) in [(&limits.0, angle), (&limits.1, distance)]
            .into_iter()
            .zip(&mut over)
        {
            if limit.as_ref().is_some_and(|l| x > l.value) {
                *count += 1;
                if worst.is_none_or(|(w, _)| x > w) {
                    *worst = Some((x, k));
                    time.clear();
                    time.extend_from_slice(p.time.map_or(&b""[..], |(t, _)| t));
                }
            }
        }
        k += 1;
        out[0] = from_radians(angle, options.unit);
        out[1..4].copy_from_slice(&axis);
        out[4] = distance;
        let record = Record {
            fields: Fields::None,
            stamp: p.time,
        };
        run.write(&record, &mut writer, Location::Arguments, Some(&out[..5]))
    });
    run.end(Some(&mut writer), walked)?;
    let mut problems = Vec::new();
    for ((limit, what, angle), (count, worst, time)) in
        [(&limits.0, "angle", true), (&limits.1, "distance", false)]
            .into_iter()
            .zip(&over)
    {
        let (Some(limit), Some((worst, k))) = (limit, worst) else {
            continue;
        };
        let at = if time.is_empty() {
            format!("pair {}", k + 1)
        } else {
            format!(
                "{}'s pose at {}",
                paired.gt_name,
                String::from_utf8_lossy(time)
            )
        };
        problems.push(format!(
            "{count} of {} {what}s exceed {} {}; the largest, {}, at {at}",
            paired.len(),
            limit.flag,
            limit.text,
            shown(*worst, angle)
        ));
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error::input(Location::Arguments, problems.join("; ")))
    }
}

/// Runs `rot diff`.
pub fn run(args: &DiffArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    if let Some(two) = two_files(&args.operands, &args.stream, &args.pair, "compared")? {
        return trajectories(args, two, diag);
    }
    let plan = Plan::new(
        &args.rotations,
        &OutputArgs::default(),
        &args.report,
        &args.stream,
    )?;
    let options = plan.options;
    let [a, b] = &args.operands[..] else {
        return Err(Error::usage(
            "rot diff compares two rotations or poses: A B",
        ));
    };
    let (a, b) = (
        parse_operand(a, plan.names(), &options)?,
        parse_operand(b, plan.names(), &options)?,
    );
    for op in [&a, &b] {
        if let Operand::Literal(l) = op {
            diag.warn_if(Location::Arguments, l.warning.clone())?;
        }
    }
    let (max_angle, max_distance) = limits(args, &options, diag)?;
    let stream = matches!(a, Operand::Stream) || matches!(b, Operand::Stream);
    if matches!((&a, &b), (Operand::Stream, Operand::Stream)) {
        return Err(Error::usage("- may stand for one of A and B, not both"));
    }
    let from = args.from.from.map(|n| plan.form(n));
    let input = if stream {
        Some(
            plan.open(
                Source::Stream,
                Holds::Form {
                    given: from,
                    // Text names no form: a planar literal compares with planar values.
                    fallback: Some(
                        [&a, &b]
                            .iter()
                            .find_map(|op| match op {
                                Operand::Literal(l) => l.form.filter(|f| f.is_planar()),
                                Operand::Stream => None,
                            })
                            .unwrap_or(plan.quat()),
                    ),
                },
            )?,
        )
    } else {
        if from.is_some() {
            return Err(Error::usage(
                "--from is the form of the rotations read for -, which is not among the operands",
            ));
        }
        plan.no_input()?;
        None
    };
    let from = input.as_ref().map(|i| i.form).unwrap_or(Some(plan.quat()));
    let Some(from) = from else {
        return Ok(()); // an empty stream, which names no form
    };
    let poses = [&a, &b].iter().any(|op| match op {
        Operand::Literal(l) => l.is_pose,
        Operand::Stream => from.is_pose(),
    }) || max_distance.is_some();
    // In the plane the turn of A⁻¹B is an angle with its sign, about z.
    let planar = plan.frames.keep_the_plane()
        && [&a, &b].iter().all(|op| match op {
            Operand::Literal(l) => l.form.is_some_and(|f| f.is_planar()),
            Operand::Stream => from.is_planar(),
        });
    let mut outputs = if planar {
        vec![THETA]
    } else {
        vec![Item::ANGLE, Item::AXIS]
    };
    if poses {
        outputs.push(DISTANCE);
    }
    let width = outputs.iter().map(Item::len).sum();
    let (mut writer, note) = plan.writer(input.as_ref(), outputs, false)?;
    let mut run = plan.run(diag, note);
    let (mut count, mut over_angle, mut over_distance) = (0usize, Over::default(), Over::default());
    let frames = plan.frames;
    let mut compare = |pa: Pose, pb: Pose, at: Location, results: &mut [f64]| {
        let (pa, pb) = (frames.pose(&pa), frames.pose(&pb));
        let (angle, axis) = pa.rotation.angle_to(&pb.rotation);
        let distance = pa.distance_to(&pb);
        count += 1;
        over_angle.add(&max_angle, angle, at);
        over_distance.add(&max_distance, distance, at);
        let at = if planar {
            let turn = pa.rotation.inverse().compose(&pb.rotation);
            results[0] = turn.to_angle(options.unit);
            1
        } else {
            results[0] = from_radians(angle, options.unit);
            results[1..4].copy_from_slice(&axis);
            4
        };
        if poses {
            results[at] = distance;
        }
    };
    match input {
        Some(mut input) => stream::map(
            &mut run,
            &mut input.reader,
            &mut writer,
            width,
            |values, at, diag, results| {
                let mut read = from.read(values, &options).map_err(|e| form_error(e, at))?;
                diag.warn_if(at, read.warning.take())?;
                let (pa, pb) = match (&a, &b) {
                    (Operand::Stream, Operand::Literal(lb)) => (read.pose, lb.pose),
                    (Operand::Literal(la), _) => (la.pose, read.pose),
                    (Operand::Stream, Operand::Stream) => unreachable!("refused above"),
                };
                compare(pa, pb, at, results);
                Ok(())
            },
        ),
        None => {
            let (Operand::Literal(la), Operand::Literal(lb)) = (&a, &b) else {
                unreachable!("no stream");
            };
            stream::generate(&mut run, &mut writer, 1, width, |_, _, results| {
                compare(la.pose, lb.pose, Location::Arguments, results);
                Ok(())
            })
        }
    }?;
    let mut problems = Vec::new();
    for (limit, over, what, unit) in [
        (&max_angle, &over_angle, "angle", true),
        (&max_distance, &over_distance, "distance", false),
    ] {
        let (Some(limit), Some((worst, at))) = (limit, over.worst) else {
            continue;
        };
        let value = shown(worst, unit);
        problems.push(match at {
            Location::Arguments => format!(
                "the {what} between the {}, {value}, exceeds {} {}",
                if poses { "poses" } else { "rotations" },
                limit.flag,
                limit.text
            ),
            _ => format!(
                "{} of {count} {what}s exceed {} {}; the largest, {at}{value}",
                over.count, limit.flag, limit.text
            ),
        });
    }
    if problems.is_empty() {
        Ok(())
    } else {
        Err(Error::input(Location::Arguments, problems.join("; ")))
    }
}
