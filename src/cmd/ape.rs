//! `rot ape GT EST`: the absolute pose error of an estimate against a reference, as evo_ape defines
//! it: the trajectories paired by time (or index), EST aligned to GT, one error per pair, and their
//! statistics; with limits, a check.

use super::compare::{error, evaluated, report, PerPose};
use crate::cli::ApeArgs;
use crate::diag::{Diagnostics, Error};

/// Runs `rot ape`.
pub fn run(args: &ApeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let args = &args.eval;
    let c = evaluated(args, false, diag)?;
    let mut errors = Vec::with_capacity(c.paired.len());
    let mut per_pose = PerPose::open(args, &c, diag)?;
    c.paired.walk(None, |p| {
        let e = error(args.relation, p.gt, &c.aligned(p.est), c.unit);
        errors.push(e);
        per_pose.as_mut().map_or(Ok(()), |w| w.write(p.time, e))
    })?;
    per_pose.map_or(Ok(()), PerPose::finish)?;
    report(args, &c, &mut errors, diag)
}
