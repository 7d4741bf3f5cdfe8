//! `rot apply LITERAL [x y z]`: moves points by a pose, R p + t, or (`--vector`, or a rotation) turns
//! vectors, R v (equal to p v p* of §3.3.3), given as values or read from a stream.

use super::convert::{form_options, warn};
use super::stream::{self, Input, Records};
use crate::cli::ApplyArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::io::Item;
use crate::literal::{parse_operand, Operand};

/// Runs `rot apply`.
pub fn run(args: &ApplyArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let Operand::Literal(literal) = parse_operand(&args.rotation_literal, r.seq, &form_options(r))?
    else {
        return Err(Error::Usage(
            "the rotation or pose of rot apply is a literal; the stream holds the vectors"
                .to_string(),
        ));
    };
    warn(diag, Location::Arguments, literal.warning)?;
    let pose = literal.pose;
    let input = Input::values_or_stream(&args.values);
    let records = Records::open(
        &args.stream,
        input,
        Item::VECTOR,
        vec![Item::VECTOR],
        r.precision,
    )?;
    stream::run(
        records,
        args.stream.on_error,
        diag,
        |values, at, _, results| {
            let [x, y, z] = values[..] else {
                return Err(Error::Input {
                    at,
                    kind: "wrong number of values",
                    message: format!("a vector takes 3 values (x y z), got {}", values.len()),
                });
            };
            if x.unit.is_some() || y.unit.is_some() || z.unit.is_some() {
                return Err(Error::Input {
                    at,
                    kind: "bad value",
                    message: "a vector's values are not angles and take no unit".to_string(),
                });
            }
            let v = [x.number, y.number, z.number];
            results.copy_from_slice(&if args.vector {
                pose.apply_vector(v)
            } else {
                pose.apply(v)
            });
            Ok(())
        },
    )
}
