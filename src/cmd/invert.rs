//! `rot invert`: the inverse Rᵀ (§2.2) of rotations, and [Rᵀ −Rᵀt; 0ᵀ 1] of poses, given as values or
//! read from a stream.

use crate::cli::InvertArgs;
use crate::codec::{map_poses, Codec};
use crate::diag::{Diagnostics, Error};
use crate::form::Output;
use crate::plan::{Holds, Plan, Source};

/// Runs `rot invert`.
pub fn run(args: &InvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(&args.rotations, &args.output, &args.report, &args.stream)?
        .with_threads(&args.threads);
    let from = args.from.from.map(|n| plan.form(n));
    let mut input = plan.open(Source::values_or_stream(&args.values), Holds::given(from))?;
    let Some(from) = input.form else {
        return Ok(()); // an empty stream, which names no form
    };
    let (to, all) = plan.outputs(&args.to.to, input.format, Some(Output::Form(from)))?;
    if all {
        return Err(Error::usage("--to all is for rot convert"));
    }
    let codec = Codec::new(from, to, &plan);
    codec.check_rotation_only(from.is_pose(), args.to.rotation_only)?;
    codec.check_angle_order_used(&plan)?;
    // The frames are those of the inverse, the pose written: a world-to-camera pose read (COLMAP's)
    // is written camera-to-world with the camera's axes changed by --body.
    let frames = plan.frames;
    map_poses(&plan, &mut input, codec, diag, 0.0, |p| {
        frames.pose(&p.inverse())
    })
}
