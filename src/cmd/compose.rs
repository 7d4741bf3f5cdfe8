//! `rot compose L1 L2 ... Ln`: the product L1·L2·…·Ln of rotations or poses (Ln acts first on a vector,
//! as the seed's T₂T₁, §2.3); with one `-` among the operands, the product for each record of the
//! stream.

use super::compare::{two_files, TwoFiles};
use crate::cli::ComposeArgs;
use crate::codec::{map_poses, Codec};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::Output;
use crate::literal::{default_form, parse_operand, Operand};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::Pose;
use crate::stream;

/// The operands left and right of `-` (or all of them, with none), multiplied out.
struct Operands {
    left: Pose,
    right: Pose,
    stream: bool,
    /// Whether a literal was written as a pose.
    poses: bool,
    /// The literals' own errors, added up.
    error: f64,
    /// The literals' forms (none for one in space with no form).
    forms: Vec<Option<crate::form::Form>>,
}

/// Parses operands, reports their warnings, and multiplies those on each side of `-`.
fn operands(texts: &[String], plan: &Plan, diag: &mut Diagnostics) -> Result<Operands, Error> {
    let mut ops = Operands {
        left: Pose::identity(),
        right: Pose::identity(),
        stream: false,
        poses: false,
        error: 0.0,
        forms: Vec::new(),
    };
    for text in texts {
        match parse_operand(text, plan.names(), &plan.options)? {
            Operand::Stream if ops.stream => {
                return Err(Error::usage("- may stand once among the operands"));
            }
            Operand::Stream => ops.stream = true,
            Operand::Literal(literal) => {
                diag.warn_if(Location::Arguments, literal.warning)?;
                ops.poses |= literal.is_pose;
                ops.error += literal.error;
                ops.forms.push(literal.form);
                if ops.stream {
                    ops.right = ops.right.compose(&literal.pose);
                } else {
                    ops.left = ops.left.compose(&literal.pose);
                }
            }
        }
    }
    Ok(ops)
}

/// `rot compose A B` of two trajectory files: the product Aᵢ·Bⱼ of each pair of poses (paired by
/// time as `rot ape` pairs them, or by index), written in A's format with A's timestamps (with
/// `--interpolate` where A was interpolated, B's plus the offset, in A's unit).
fn trajectories(args: &ComposeArgs, two: TwoFiles, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(&args.rotations, &args.output, &args.report, &two.output)?;
    let paired = super::compare::paired(&two.files, &two.compare, false, diag)?;
    let (form, format) = (paired.gt_form, paired.gt_format);
    let to = match &args.to.to[..] {
        [] => form,
        [crate::form::OutputName::Form(name)] => plan.form(*name),
        _ => {
            return Err(Error::usage(
                "the product of two trajectories is written in one pose form (--to tq), or A's",
            ))
        }
    };
    let mut codec = Codec::new(form, vec![Output::Form(to)], &plan);
    codec.check_rotation_only(true, args.to.rotation_only)?;
    let mut writer = plan
        .write
        .open_stamped(paired.stamp_unit(), format, codec.items())?;
    let mut run = plan.run(diag, None);
    let mut out = vec![0.0; codec.width()];
    let walked = paired.walk(None, |p| {
        let product = plan.frames.pose(&p.gt.compose(p.est));
        codec.write(
            &product,
            f64::EPSILON,
            Location::Arguments,
            run.diag,
            &mut out,
        )?;
        let record = crate::io::Record {
            fields: crate::io::Fields::None,
            stamp: p.time,
        };
        run.write(&record, &mut writer, Location::Arguments, Some(&out))
    });
    run.end(Some(&mut writer), walked)
}

/// Runs `rot compose`.
pub fn run(args: &ComposeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    if let Some(two) = two_files(&args.operands, &args.stream, &args.pair, "composed")? {
        return trajectories(args, two, diag);
    }
    let plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?
        .with_threads(&args.threads);
    let ops = operands(&args.operands, &plan, diag)?;
    // Where --to names none: a quaternion (tq for poses), or in the plane the literals' form.
    let default = |more: Option<crate::form::Form>| {
        let forms: Vec<_> = ops.forms.iter().copied().chain(more.map(Some)).collect();
        let poses = ops.poses || more.is_some_and(|f| f.is_pose());
        let form = default_form(&forms, poses, plan.quat());
        // In space a stream's product is a quaternion (tq is asked for, with --to).
        Some(Output::Form(if form.is_planar() {
            form
        } else {
            plan.quat()
        }))
    };
    if !ops.stream {
        if args.from.from.is_some() {
            return Err(Error::usage(
                "--from is the form of the rotations read for -, which is not among the operands",
            ));
        }
        plan.no_input()?;
        let (to, all) = plan.outputs(&args.to.to, crate::io::Format::Text, default(None))?;
        if all {
            return Err(Error::usage("--to all is for rot convert"));
        }
        let mut codec = Codec::new(plan.quat(), to, &plan);
        codec.check_rotation_only(ops.poses, args.to.rotation_only)?;
        let (mut writer, _) = plan.writer(None, codec.items(), false)?;
        let width = codec.width();
        let mut run = plan.run(diag, None);
        let error = ops.error.max(f64::EPSILON);
        return stream::generate(&mut run, &mut writer, 1, width, |_, diag, results| {
            codec.write(
                &plan.frames.pose(&ops.left),
                error,
                Location::Arguments,
                diag,
                results,
            )
        });
    }
    let from = args.from.from.map(|n| plan.form(n));
    let mut input = plan.open(
        Source::Stream,
        Holds::Form {
            given: from,
            // Text names no form: planar literals compose with planar values.
            fallback: Some(match default(None) {
                Some(Output::Form(f)) if f.is_planar() => f,
                _ => plan.quat(),
            }),
        },
    )?;
    let (to, all) = plan.outputs(&args.to.to, input.format, default(input.form))?;
    if all {
        return Err(Error::usage("--to all is for rot convert"));
    }
    let Some(from) = input.form else {
        return Ok(()); // an empty stream, which names no form
    };
    let codec = Codec::new(from, to, &plan);
    codec.check_rotation_only(ops.poses || from.is_pose(), args.to.rotation_only)?;
    let frames = plan.frames;
    map_poses(&plan, &mut input, codec, diag, ops.error, |pose| {
        frames.pose(&ops.left.compose(&pose).compose(&ops.right))
    })
}
