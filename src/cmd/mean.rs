//! `rot mean [LITERAL]...`: the chordal L2 mean of rotations (of poses: with the mean translation),
//! of literals or of a stream's records, weighted by a column or member (`--weights`), one record
//! out; `--spread` adds how far they are from it.

use crate::cli::MeanArgs;
use crate::codec::Codec;
use crate::diag::{Diagnostics, Error, ErrorKind, Location};
use crate::form::{Form, Output};
use crate::format::short;
use crate::io::{Item, Shape};
use crate::literal::default_form;
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{from_radians, Mean, MeanError, Pose};
use crate::stream;
use crate::value::Value;

const MAX_ANGLE: Item = Item {
    label: "max angle",
    ..Item::number(&["max_angle"])
};
const RMS_ANGLE: Item = Item {
    label: "rms angle",
    ..Item::number(&["rms_angle"])
};
const COUNT: Item = Item::number(&["count"]);

/// What the records add up to: the mean so far, the largest error of an input, whether any was a
/// pose, and (for `--spread`) each rotation with its weight.
struct Sums {
    mean: Mean,
    error: f64,
    poses: bool,
    held: Option<Vec<(Pose, f64)>>,
}

impl Sums {
    fn add(&mut self, pose: Pose, weight: f64, error: f64) -> Result<(), MeanError> {
        self.mean.add(&pose, weight)?;
        self.error = self.error.max(error);
        if let Some(held) = &mut self.held {
            if weight > 0.0 {
                held.push((pose, weight));
            }
        }
        Ok(())
    }
}

/// The item of the weights named `name`: a CSV column or a JSON member of one number.
pub(super) fn weight_item(name: &str) -> Item {
    let name: &'static str = Location::intern(name);
    let names: &'static [&'static str; 1] = Box::leak(Box::new([name]));
    Item {
        label: "weight",
        key: name,
        columns: names,
        names,
        shape: Shape::Number,
    }
}

/// The weight of a record: its `--weights` value (none: 1), a plain number at least 0.
pub(super) fn weight(value: Option<&Value>, at: Location) -> Result<f64, Error> {
    let bad = |message: String| Error::record(at, ErrorKind::BadValue, message);
    match value {
        None => Ok(1.0),
        Some(v) if v.unit.is_some() => {
            Err(bad("a weight is a plain number, with no unit".to_string()))
        }
        Some(v) if v.number >= 0.0 && v.number.is_finite() => Ok(v.number),
        Some(v) => Err(bad(MeanError::BadWeight(v.number).to_string())),
    }
}

/// Runs `rot mean`.
pub fn run(args: &MeanArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let mut plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?;
    let mut sums = Sums {
        mean: Mean::default(),
        error: f64::EPSILON,
        poses: false,
        held: args.spread.then(Vec::new),
    };
    let given = args.from.from.map(|n| plan.form(n));
    let weighed = |e: MeanError, at: Location| Error::record(at, ErrorKind::BadValue, e);
    // The form written where --to names none: the stream's, or the literals' (`default_form`).
    let form = if args.literals.is_empty() {
        let mut input = plan.open(Source::Stream, Holds::given(given))?;
        plan.write.or_format(input.format);
        let Some(form) = input.form else {
            return Err(MeanError::Empty.into_error());
        };
        plan.check_angle_order_used(&[form])?;
        let width = form.value_count();
        if let Some(name) = &args.weights {
            if matches!(input.reader, crate::io::Reader::Text(_)) {
                return Err(Error::usage(
                    "--weights names a CSV column or a JSON member, and text has no names; write CSV with a header or JSON objects",
                ));
            }
            input.reader.also_read(&[weight_item(name)])?;
        }
        let codec = Codec::new(form, Vec::new(), &plan);
        sums.poses = form.is_pose();
        let mut run = plan.run(diag, None);
        sums = stream::reduce(
            &mut run,
            &mut input.reader,
            sums,
            |sums, values, _, at, diag| {
                let (pose, error) = codec.read(&values[..width], at, diag)?;
                let weight = weight(values.get(width), at)?;
                sums.add(pose, weight, error).map_err(|e| weighed(e, at))
            },
        )?;
        form
    } else {
        if args.weights.is_some() {
            return Err(Error::usage(
                "--weights names a column or member of the stream; literals are weighed alike",
            ));
        }
        if given.is_some() {
            return Err(Error::usage(
                "--from is for the stream; a literal names its own form (quat:..., rz:...)",
            ));
        }
        plan.no_input()?;
        let literals = plan.literals(
            &args.literals,
            diag,
            "rot mean averages literals or, with none, the stream: - is not one",
        )?;
        for literal in &literals {
            sums.poses |= literal.is_pose;
            sums.add(literal.pose, 1.0, literal.error)
                .map_err(|e| weighed(e, Location::Arguments))?;
        }
        let forms: Vec<Option<Form>> = literals.iter().map(|l| l.form).collect();
        default_form(&forms, sums.poses, plan.quat())
    };
    let average = sums.mean.average().map_err(MeanError::into_error)?;
    if average.gap < 1e-6 {
        diag.note(&format!(
            "the mean is barely determined: the rotations are spread so evenly that it is known to \
             about {} rad (ε over the gap {} between the two largest eigenvalues of Σ w q qᵀ)",
            short(f64::EPSILON / average.gap),
            short(average.gap)
        ))?;
    }
    write(args, &plan, diag, &sums, average.pose, average.count, form)
}

impl MeanError {
    fn into_error(self) -> Error {
        match self {
            MeanError::Empty => Error::input(
                Location::Arguments,
                "there are no rotations to average (an empty input, or weights all 0)",
            ),
            e => Error::input(Location::Arguments, e),
        }
    }
}

/// Writes the mean `pose` of `count` records in the outputs `--to` names (else `form`), with the
/// spread where asked.
fn write(
    args: &MeanArgs,
    plan: &Plan,
    diag: &mut Diagnostics,
    sums: &Sums,
    pose: Pose,
    count: u64,
    form: Form,
) -> Result<(), Error> {
    let (to, all) = plan.outputs(
        &args.to.to,
        crate::io::Format::Text,
        Some(Output::Form(form)),
    )?;
    if all {
        return Err(Error::usage("--to all is for rot convert"));
    }
    let mut codec = Codec::new(plan.quat(), to, plan);
    codec.check_rotation_only(sums.poses, args.to.rotation_only)?;
    let mut items = codec.items();
    let spread = sums.held.as_ref().map(|held| {
        let (mut largest, mut squares, mut weights) = (0.0f64, 0.0, 0.0);
        for (p, w) in held {
            let angle = p.rotation.angle_to(&pose.rotation).0;
            largest = largest.max(angle);
            squares += w * angle * angle;
            weights += w;
        }
        let unit = plan.options.unit;
        [
            from_radians(largest, unit),
            from_radians((squares / weights).sqrt(), unit),
            count as f64,
        ]
    });
    if spread.is_some() {
        items.extend([MAX_ANGLE, RMS_ANGLE, COUNT]);
    }
    let width = items.iter().map(Item::len).sum();
    // (Timestamps a trajectory output makes up are said.)
    let (mut writer, note) = plan.writer(None, items, spread.is_some())?;
    let mut run = plan.run(diag, note);
    let rotation_width = codec.width();
    stream::generate(&mut run, &mut writer, 1, width, |_, diag, out| {
        codec.write(
            &plan.frames.pose(&pose),
            sums.error,
            Location::Arguments,
            diag,
            &mut out[..rotation_width],
        )?;
        if let Some(spread) = spread {
            out[rotation_width..].copy_from_slice(&spread);
        }
        Ok(())
    })
}
