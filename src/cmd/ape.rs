//! `rot ape GT EST`: the absolute pose error of an estimate against a reference, as evo_ape defines
//! it: the trajectories paired by time (or index), EST aligned to GT, one error per pair, and their
//! statistics; with limits, a check.

use super::compare::{evaluated, report, wants_plot, PerPose};
use crate::cli::ApeArgs;
use crate::diag::{Diagnostics, Error};
use crate::traj::error;
use crate::traj::plot::Plot;

/// Runs `rot ape`.
pub fn run(args: &ApeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let args = &args.eval;
    let plot = wants_plot(args)?;
    let c = evaluated(args, false, diag)?;
    let mut errors = Vec::with_capacity(c.paired.len());
    let mut plot = plot.then(|| Plot::new(c.paired.len()));
    let mut per_pose = PerPose::open(args, &c, diag)?;
    c.paired.walk(None, |p| {
        let est = c.aligned(p.est);
        let e = error(args.relation, p.gt, &est, c.unit);
        errors.push(e);
        if let Some(plot) = plot.as_mut() {
            plot.pose(p.gt, &est);
            plot.error(p.time, e, &est);
        }
        per_pose.as_mut().map_or(Ok(()), |w| w.write(p.time, e))
    })?;
    per_pose.map_or(Ok(()), PerPose::finish)?;
    report(args, &c, &mut errors, ("APE".to_string(), plot), diag)
}
