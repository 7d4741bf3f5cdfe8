//! `rot align-vectors [VALUES]`: the rotation R minimising Σ wᵢ ‖aᵢ − R bᵢ‖² over a stream of
//! vector pairs (Kabsch, Wahba; scipy's `align_vectors(a, b)`), through Horn's quaternion; with
//! `--points` the pose [R, t] of points a ≈ R b + t, and with `--scale` the similarity a ≈ c R b + t
//! (Umeyama). The rms residual goes with it.

use super::mean::{weight, weight_item};
use crate::cli::AlignVectorsArgs;
use crate::codec::Codec;
use crate::diag::{Diagnostics, Error, ErrorKind, Location};
use crate::form::{Form, Output, QuatOrder};
use crate::format::short;
use crate::io::{Format, Item, Reader, Shape};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{AlignError, Moments, Similarity};
use crate::stream;

/// The vector a of a pair, which R b approaches.
const A: Item = Item {
    label: "a",
    key: "a",
    columns: &["ax", "ay", "az"],
    names: &["x", "y", "z"],
    shape: Shape::Array,
};
/// The vector b of a pair, which R turns.
const B: Item = Item {
    label: "b",
    key: "b",
    columns: &["bx", "by", "bz"],
    names: &["x", "y", "z"],
    shape: Shape::Array,
};
const SCALE: Item = Item::number(&["scale"]);
const RMS: Item = Item::number(&["rms"]);

/// What a record is taken in as: a, b and the weight.
type Pair = ([f64; 3], [f64; 3], f64);

/// Runs `rot align-vectors`.
pub fn run(args: &AlignVectorsArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let mut plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?;
    let mut input = plan.open(Source::values_or_stream(&args.values), Holds::Values(A))?;
    plan.write.or_format(input.format);
    let mut also = vec![B];
    if let Some(name) = &args.weights {
        if matches!(input.reader, Reader::Text(_) | Reader::Values(_)) {
            return Err(Error::usage(
                "--weights names a CSV column or a JSON member, and text has no names; write CSV with a header (ax,ay,az,bx,by,bz,w) or JSON objects",
            ));
        }
        also.push(weight_item(name));
    }
    input.reader.also_read(&also)?;
    let mut run = plan.run(diag, None);
    // The pairs are held to measure the residual of the solution, which a closed form from the sums
    // would lose to cancellation where the fit is close.
    let pairs = stream::reduce(
        &mut run,
        &mut input.reader,
        Vec::<Pair>::new(),
        |pairs, values, _, at, _| {
            if values[..6].iter().any(|v| v.unit.is_some()) {
                return Err(Error::record(
                    at,
                    ErrorKind::BadValue,
                    "a vector's values are plain numbers, with no unit",
                ));
            }
            let n: [f64; 6] = std::array::from_fn(|k| values[k].number);
            let w = weight(values.get(6), at)?;
            if n.iter().any(|x| !x.is_finite()) {
                return Err(Error::record(
                    at,
                    ErrorKind::BadValue,
                    "a vector has a value that is not a finite number",
                ));
            }
            pairs.push(([n[0], n[1], n[2]], [n[3], n[4], n[5]], w));
            Ok(())
        },
    )?;
    let mut moments = Moments::default();
    for &(a, b, w) in &pairs {
        moments.add_weighted(b, a, w);
    }
    let solved = if args.points {
        moments
            .similarity(args.scale)
            .map(|s| (s, moments.spread(), false))
    } else {
        moments.rotation().map(|(r, spread, opposite)| {
            (
                Similarity::moving(r, 1.0, [0.0; 3], [0.0; 3]),
                spread,
                opposite,
            )
        })
    };
    let (s, spread, opposite) = solved.map_err(|e| refused(e, args.points))?;
    let count = moments.len();
    if spread == 0.0 && count > 1 {
        diag.note(
            "the vectors of each set are parallel: they fix no turn about their line, and the \
             smallest rotation taking b's direction to a's is given",
        )?;
    } else if spread < 1e-3 && count > 1 {
        diag.note(&format!(
            "the pairs lie nearly on a line (their spread across it is {} of their spread along \
             it): the turn about it is fixed by little",
            short(spread)
        ))?;
    }
    if opposite {
        let (axis, _) = s
            .rotation
            .to_axis_angle(crate::rotation::AngleUnit::Radians);
        diag.note(&format!(
            "b and a point opposite ways: every half turn about an axis perpendicular to them takes one to the other, and the one about {} is given",
            axis.map(crate::format::shortest).join(",")
        ))?;
    }
    // The rms residual √(Σ w ‖a − (c R b + t)‖² / Σ w), from the pairs held.
    let (mut squares, mut weights) = (0.0, 0.0);
    for &(a, b, w) in &pairs {
        let moved = s.point(b);
        let d: f64 = (0..3).map(|k| (a[k] - moved[k]).powi(2)).sum();
        squares += w * d;
        weights += w;
    }
    let rms = (squares / weights).sqrt();
    write(args, &plan, diag, &s, rms, count)
}

/// The error of pairs that fix no alignment.
fn refused(e: AlignError, points: bool) -> Error {
    let message = match e {
        AlignError::TooFew(0) => "there are no pairs to align (an empty input, or weights all 0)".to_string(),
        AlignError::TooFew(n) if points => format!(
            "points fix a rotation from three not on a line; {n} is too few (without --points one pair of vectors does)"
        ),
        AlignError::Degenerate(n) if points => format!(
            "the {n} points lie on a line or at one point, which leaves the turn about it unknown"
        ),
        AlignError::Degenerate(1) => {
            "the one pair has a zero vector, which has no direction to turn: it fixes no rotation"
                .to_string()
        }
        AlignError::Degenerate(n) => format!(
            "the {n} pairs fix no single rotation (two are as good: a reflected or symmetric set)"
        ),
        e => e.to_string(),
    };
    Error::input(Location::Arguments, message)
}

/// Writes the alignment in the `--to` form (quat, or tq with --points), the scale before it, and
/// the rms residual after it in CSV and JSON (on stderr with text).
fn write(
    args: &AlignVectorsArgs,
    plan: &Plan,
    diag: &mut Diagnostics,
    s: &Similarity,
    rms: f64,
    count: usize,
) -> Result<(), Error> {
    let default = if args.points {
        Form::Tq(QuatOrder::ScalarFirst)
    } else {
        plan.quat()
    };
    let (to, all) = plan.outputs(&args.to.to, Format::Text, Some(Output::Form(default)))?;
    if all {
        return Err(Error::usage("--to all is for rot convert"));
    }
    if let Some(format) = plan
        .write
        .named_format()
        .filter(|f| Form::of_trajectory(*f).is_some())
    {
        return Err(Error::usage(format!(
            "rot align-vectors writes one rotation, not a trajectory ({} is a trajectory format): write text, CSV or JSON",
            format.name()
        )));
    }
    let mut codec = Codec::new(plan.quat(), to, plan);
    codec.check_rotation_only(args.points, args.to.rotation_only)?;
    let labelled = matches!(plan.write.named_format(), Some(Format::Csv | Format::Json));
    let mut items = Vec::new();
    if args.scale {
        items.push(SCALE);
    }
    items.extend(codec.items());
    if labelled {
        items.push(RMS);
    }
    let width = items.iter().map(Item::len).sum();
    let at = usize::from(args.scale);
    let end = at + codec.width();
    let (mut writer, _) = plan.writer(None, items, false)?;
    let mut run = plan.run(diag, None);
    let pose = s.pose();
    stream::generate(&mut run, &mut writer, 1, width, |_, diag, out| {
        if args.scale {
            out[0] = s.scale;
        }
        codec.write(
            &plan.frames.pose(&pose),
            f64::EPSILON,
            Location::Arguments,
            diag,
            &mut out[at..end],
        )?;
        if labelled {
            out[end] = rms;
        }
        Ok(())
    })?;
    if !labelled {
        let pairs = if count == 1 { "pair" } else { "pairs" };
        diag.inform(&format!(
            "rms residual {} over {count} {pairs}",
            crate::format::shortest(rms)
        ));
    }
    Ok(())
}
