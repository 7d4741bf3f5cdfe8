//! `rot apply LITERAL [x y z]`: moves points by a pose, R p + t, or (`--vector`, or a rotation) turns
//! vectors, R v (equal to p v p* of §3.3.3), given as values or read from a stream; a planar literal
//! moves points of the plane, x y.

use crate::cli::{ApplyArgs, OutputArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::io::Item;
use crate::literal::{parse_operand, Operand};
use crate::plan::{Holds, Plan, Source};
use crate::stream;
use crate::value::Value;

/// A vector of the plane, x y.
const PLANE_VECTOR: Item = Item {
    label: "a vector of the plane",
    key: "vector",
    columns: &["x", "y"],
    names: &["x", "y"],
    shape: crate::io::Shape::Array,
};

/// The vector of a record's values (x y z, or x y of the plane with z = 0; they take no unit).
pub(super) fn vector(values: &[Value], at: Location) -> Result<[f64; 3], Error> {
    if values.iter().any(|v| v.unit.is_some()) {
        return Err(Error::record(
            at,
            crate::diag::ErrorKind::BadValue,
            "a vector's values are not angles and take no unit",
        ));
    }
    Ok([
        values[0].number,
        values[1].number,
        values.get(2).map_or(0.0, |v| v.number),
    ])
}

/// Runs `rot apply`.
pub fn run(args: &ApplyArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(
        &args.rotations,
        &OutputArgs::default(),
        &args.report,
        &args.stream,
    )?;
    let Operand::Literal(literal) = parse_operand(&args.literal, plan.names(), &plan.options)?
    else {
        return Err(Error::usage(
            "the rotation or pose of rot apply is a literal; the stream holds the vectors",
        ));
    };
    diag.warn_if(Location::Arguments, literal.warning)?;
    let (pose, frames) = (literal.pose, plan.frames);
    let planar = literal.form.is_some_and(|f| f.is_planar());
    let item = if planar { PLANE_VECTOR } else { Item::VECTOR };
    let mut input = plan.open(Source::values_or_stream(&args.values), Holds::Values(item))?;
    let (mut writer, note) = plan.writer(Some(&input), vec![item], false)?;
    let mut run = plan.run(diag, note);
    stream::map(
        &mut run,
        &mut input.reader,
        &mut writer,
        item.len(),
        |values, at, _, results| {
            let v = vector(values, at)?;
            let moved = frames.world_point(if args.vector {
                pose.apply_vector(v)
            } else {
                pose.apply(v)
            });
            if planar && moved[2] != 0.0 {
                return Err(Error::usage(
                    "--world and --body take the plane's z elsewhere: the points moved leave the plane; apply a literal in space to x y 0",
                ));
            }
            results.copy_from_slice(&moved[..item.len()]);
            Ok(())
        },
    )
}
