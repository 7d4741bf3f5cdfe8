//! `rot rpe GT EST`: the relative pose error of an estimate against a reference, as evo_rpe defines
//! it: for each pair of steps, E = (GTᵢ⁻¹·GTⱼ)⁻¹·(ESTᵢ⁻¹·ESTⱼ), and the statistics of its errors.

use super::compare::{evaluated, report, wants_plot, PerPose};
use crate::cli::{DeltaUnit, RpeArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::rotation::Pose;
use crate::traj::error;
use crate::traj::plot::Plot;
use crate::traj::relative::{all_pairs, Delta, Steps};

/// Runs `rot rpe`.
pub fn run(args: &RpeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let delta = match args.delta_unit {
        DeltaUnit::Frames if args.delta.fract() != 0.0 || args.delta < 1.0 => {
            return Err(Error::usage(
                "--delta in frames is a whole number of poses, at least 1",
            ))
        }
        DeltaUnit::Frames => Delta::Frames(args.delta as usize),
        DeltaUnit::M => Delta::Path(args.delta),
        DeltaUnit::Rad if args.delta > std::f64::consts::PI => {
            return Err(Error::usage("--delta in rad is an angle from 0 to π"))
        }
        DeltaUnit::Rad => Delta::Angle(args.delta),
        DeltaUnit::Deg if args.delta > 180.0 => {
            return Err(Error::usage("--delta in deg is an angle from 0 to 180"))
        }
        DeltaUnit::Deg => Delta::Angle(args.delta.to_radians()),
    };
    let eval = &args.eval;
    // The all-pairs steps by path or angle look ahead: they need the poses held.
    let steps = Steps::new(delta, args.all_pairs);
    let plot = wants_plot(eval)?;
    let c = evaluated(eval, steps.is_none(), diag)?;
    let mut plot = plot.then(|| Plot::new(c.paired.len()));
    let relative = |(gt_i, est_i): (Pose, Pose), gt_j: &Pose, est_j: &Pose| {
        let q = gt_i.inverse().compose(gt_j);
        let p = est_i.inverse().compose(est_j);
        error(eval.relation, &q, &p, c.unit)
    };
    let mut errors = Vec::new();
    let mut per_pose = PerPose::open(eval, &c, diag)?;
    // The steps are found along EST aligned, as evo's (pairs_from_reference false); each error is
    // written at the time of the step's end, as evo's delta_ids.
    match steps {
        Some(mut steps) => c.paired.walk(None, |p| {
            let est = c.aligned(p.est);
            if let Some(plot) = plot.as_mut() {
                plot.pose(p.gt, &est);
            }
            if let Some(start) = steps.push(&est, (*p.gt, est)) {
                let e = relative(start, p.gt, &est);
                errors.push(e);
                if let Some(plot) = plot.as_mut() {
                    plot.error(p.time, e, &est);
                }
                if let Some(w) = per_pose.as_mut() {
                    w.write(p.time, e)?;
                }
            }
            Ok(())
        })?,
        None => {
            let (gt, est) = c.paired.held_poses().expect("held where asked");
            let est: Vec<Pose> = est.iter().map(|p| c.aligned(p)).collect();
            if let Some(plot) = plot.as_mut() {
                gt.iter().zip(&est).for_each(|(g, e)| plot.pose(g, e));
            }
            for (i, j) in all_pairs(&est, delta) {
                let e = relative((gt[i], est[i]), &gt[j], &est[j]);
                errors.push(e);
                if let Some(plot) = plot.as_mut() {
                    plot.error(c.paired.held_time(j), e, &est[j]);
                }
                if let Some(w) = per_pose.as_mut() {
                    w.write(c.paired.held_time(j), e)?;
                }
            }
        }
    }
    per_pose.map_or(Ok(()), PerPose::finish)?;
    if errors.is_empty() {
        return Err(Error::input(
            Location::Arguments,
            format!(
                "--delta {} ({}) finds no pair of poses among the {} paired: give another step",
                args.delta,
                match args.delta_unit {
                    DeltaUnit::Frames => "poses",
                    DeltaUnit::M => "m of path",
                    DeltaUnit::Rad => "rad",
                    DeltaUnit::Deg => "°",
                },
                c.paired.len()
            ),
        ));
    }
    let metric = format!(
        "RPE, steps of {} {}{}",
        crate::format::shortest(args.delta),
        match args.delta_unit {
            DeltaUnit::Frames if args.delta == 1.0 => "pose",
            DeltaUnit::Frames => "poses",
            DeltaUnit::M => "m",
            DeltaUnit::Rad => "rad",
            DeltaUnit::Deg => "°",
        },
        if args.all_pairs { ", all pairs" } else { "" }
    );
    report(eval, &c, &mut errors, (metric, plot), diag)
}
