//! `rot random`: rotations drawn uniformly at random, reproducible with `--seed`, within
//! `--max-angle` of the identity where it is given.

use crate::cli::RandomArgs;
use crate::codec::Codec;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::Output;
use crate::io::Format;
use crate::plan::Plan;
use crate::rotation::{Draw, Pose};
use crate::stream;

/// Runs `rot random`.
pub fn run(args: &RandomArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?;
    plan.no_input()?;
    let max = match &args.max_angle {
        None => None,
        Some(text) => {
            let angle = super::angle_option("--max-angle", text, &plan.options, diag)?;
            let radians = angle.to_radians();
            if !(radians > 0.0 && radians.is_finite()) {
                return Err(Error::usage(format!(
                    "--max-angle is an angle above 0, not {text}"
                )));
            }
            if radians >= std::f64::consts::PI {
                diag.inform(&format!(
                    "--max-angle {text} is half a turn or more, which every rotation is within: \
                     drawn from all of them"
                ));
            }
            Some(angle)
        }
    };
    // Without --seed, one from the clock: a different sequence each run.
    let seed = args.seed.unwrap_or_else(|| {
        let t = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .unwrap_or_default();
        t.as_nanos() as u64 ^ u64::from(std::process::id()).rotate_left(32)
    });
    let mut draw = Draw::new(seed, max);
    let quat = Some(Output::Form(plan.quat()));
    let (to, all) = plan.outputs(&args.to.to, Format::Text, quat)?;
    if all {
        return Err(Error::usage("--to all is for rot convert"));
    }
    // Written in a planar form, the rotations are turns about z, uniform in angle.
    let planar = to
        .iter()
        .any(|o| matches!(o, Output::Form(f) if f.is_planar()));
    let mut codec = Codec::new(plan.quat(), to, &plan);
    let items = codec.items();
    let width = codec.width();
    // (Timestamps a trajectory output makes up are said.)
    let (mut writer, note) = plan.writer(None, items, false)?;
    let mut run = plan.run(diag, note);
    stream::generate(&mut run, &mut writer, args.count, width, |_, diag, out| {
        let pose = Pose::from(if planar {
            draw.planar()
        } else {
            draw.rotation()
        });
        codec.write(
            &plan.frames.pose(&pose),
            f64::EPSILON,
            Location::Arguments,
            diag,
            out,
        )
    })
}
