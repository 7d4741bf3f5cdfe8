//! `rot hat x y z`: the skew matrix v^ of §1.3 (v^ u = v × u), row-major.

use super::stream::{self, Input, Records};
use crate::cli::HatArgs;
use crate::diag::{Diagnostics, Error};
use crate::io::{Item, Shape};
use crate::rotation::hat;

const HAT: Item = Item {
    label: "hat",
    key: "hat",
    columns: &[
        "h11", "h12", "h13", "h21", "h22", "h23", "h31", "h32", "h33",
    ],
    names: &[
        "h11", "h12", "h13", "h21", "h22", "h23", "h31", "h32", "h33",
    ],
    shape: Shape::Rows(3),
};

/// Runs `rot hat`.
pub fn run(args: &HatArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let input = Input::values_or_stream(&args.values);
    let records = Records::open(
        &args.stream,
        input,
        Item::VECTOR,
        vec![HAT],
        args.rotation.precision,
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
            results.copy_from_slice(hat([x.number, y.number, z.number]).as_flattened());
            Ok(())
        },
    )
}
