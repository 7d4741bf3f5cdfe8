//! `rot slerp A B T...`: the rotations a fraction T of the way from A to B along the shorter arc
//! (A·exp(T·log(A⁻¹B)), as scipy's `Slerp`), and for poses the translation linearly; `--steps N` for N
//! evenly spaced, A and B included.

use crate::cli::SlerpArgs;
use crate::codec::Codec;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::Output;
use crate::format::shortest;
use crate::io::{Format, Item};
use crate::literal::default_form;
use crate::plan::Plan;
use crate::stream;
use crate::value::parse_plain;

const T: Item = Item::number(&["t"]);

/// The fractions of the way from A to B that a command line asks for.
enum Fractions {
    /// As given.
    Given(Vec<f64>),
    /// k/(n − 1) for k from 0 to n − 1, exactly 1 at the end (made one at a time: n may be large).
    Steps(usize),
}

impl Fractions {
    fn len(&self) -> usize {
        match self {
            Fractions::Given(ts) => ts.len(),
            Fractions::Steps(n) => *n,
        }
    }

    fn get(&self, k: usize) -> f64 {
        match self {
            Fractions::Given(ts) => ts[k],
            Fractions::Steps(n) if k + 1 == *n => 1.0,
            Fractions::Steps(n) => k as f64 / (n - 1) as f64,
        }
    }
}

/// The fractions of the way from A to B that `args` asks for.
fn fractions(args: &SlerpArgs) -> Result<Fractions, Error> {
    let given = &args.operands[2..];
    match (args.steps, given.is_empty()) {
        (Some(_), false) => Err(Error::usage(
            "--steps gives the fractions itself: drop the T values, or --steps",
        )),
        (Some(n), true) if n < 2 => Err(Error::usage(
            "--steps is at least 2 (A and B; more between them)",
        )),
        (Some(n), true) => Ok(Fractions::Steps(n)),
        (None, true) => Err(Error::usage(
            "give the fractions T of the way from A to B (rot slerp A B 0.5), or --steps N",
        )),
        (None, false) => given
            .iter()
            .map(|text| {
                let t = parse_plain(text).map_err(|e| Error::usage(format!("T: {e}")))?;
                if (0.0..=1.0).contains(&t) {
                    Ok(t)
                } else {
                    Err(Error::usage(format!(
                        "T is a fraction of the way from A to B, from 0 to 1, not {}",
                        shortest(t)
                    )))
                }
            })
            .collect::<Result<_, _>>()
            .map(Fractions::Given),
    }
}

/// Runs `rot slerp`.
pub fn run(args: &SlerpArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?;
    plan.no_input()?;
    let ts = fractions(args)?;
    let ends = plan.literals(
        &args.operands[..2],
        diag,
        "rot slerp goes between two literals, A B: - is not one",
    )?;
    let (a, b) = (&ends[0], &ends[1]);
    let (apart, axis) = a.pose.rotation.angle_to(&b.pose.rotation);
    if std::f64::consts::PI - apart <= 4.0 * f64::EPSILON {
        diag.note(&format!(
            "A and B are half a turn apart: the two arcs between them are as short, and the one \
             about the axis {} of A⁻¹B is taken",
            axis.map(shortest).join(",")
        ))?;
    }
    // Where --to names none: a quaternion, or tq between poses (as rot mean writes them); in the
    // plane, the form of A and B.
    let default = default_form(&[a.form, b.form], a.is_pose || b.is_pose, plan.quat());
    let (to, all) = plan.outputs(&args.to.to, Format::Text, Some(Output::Form(default)))?;
    if all {
        return Err(Error::usage("--to all is for rot convert"));
    }
    let mut codec = Codec::new(plan.quat(), to, &plan);
    codec.check_rotation_only(a.is_pose || b.is_pose, args.to.rotation_only)?;
    // CSV and JSON records say their fraction; text is the values alone.
    let labelled = matches!(plan.write.named_format(), Some(Format::Csv | Format::Json));
    let mut items = Vec::new();
    if labelled {
        items.push(T);
    }
    items.extend(codec.items());
    let width = items.iter().map(Item::len).sum();
    // (Timestamps a trajectory output makes up are said.)
    let (mut writer, note) = plan.writer(None, items, false)?;
    let mut run = plan.run(diag, note);
    let error = a.error.max(b.error).max(f64::EPSILON);
    let at = usize::from(labelled);
    stream::generate(
        &mut run,
        &mut writer,
        ts.len() as u64,
        width,
        |k, diag, out| {
            let t = ts.get(k as usize);
            if labelled {
                out[0] = t;
            }
            let pose = a.pose.interpolate(&b.pose, t);
            codec.write(
                &plan.frames.pose(&pose),
                error,
                Location::Arguments,
                diag,
                &mut out[at..],
            )
        },
    )
}
