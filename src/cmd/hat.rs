//! `rot hat x y z`: the skew matrix v^ of §1.3 (v^ u = v × u), row-major.

use super::apply::vector;
use crate::cli::{HatArgs, OutputArgs, RotationArgs};
use crate::diag::{Diagnostics, Error};
use crate::io::{Item, Shape};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::hat;
use crate::stream;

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
    let plan = Plan::new(
        &RotationArgs::default(),
        &OutputArgs::default(),
        &args.report,
        &args.stream,
    )?;
    let mut input = plan.open(
        Source::values_or_stream(&args.values),
        Holds::Values(Item::VECTOR),
    )?;
    let (mut writer, note) = plan.writer(Some(&input), vec![HAT], false)?;
    let mut run = plan.run(diag, note);
    stream::map(
        &mut run,
        &mut input.reader,
        &mut writer,
        HAT.len(),
        |values, at, _, results| {
            results.copy_from_slice(hat(vector(values, at)?).as_flattened());
            Ok(())
        },
    )
}
