//! `rot rpe GT EST`: the relative pose error of an estimate against a reference, as evo_rpe defines
//! it: for each pair of steps, E = (GTᵢ⁻¹·GTⱼ)⁻¹·(ESTᵢ⁻¹·ESTⱼ), and the statistics of its errors.

use super::compare::{error, evaluated, report};
use crate::cli::{DeltaUnit, RpeArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::traj::relative::{pairs, Delta};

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
    let c = evaluated(eval, diag)?;
    // The steps are found along EST, as evo's (pairs_from_reference false).
    let steps = pairs(&c.est, delta, args.all_pairs);
    if steps.is_empty() {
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
                c.est.len()
            ),
        ));
    }
    let errors: Vec<f64> = steps
        .iter()
        .map(|&(i, j)| {
            let q = c.gt[i].inverse().compose(&c.gt[j]);
            let p = c.est[i].inverse().compose(&c.est[j]);
            error(eval.relation, &q, &p, c.unit)
        })
        .collect();
    // Each error at the time of the step's end, as evo's delta_ids.
    let at: Vec<usize> = steps.iter().map(|&(_, j)| j).collect();
    report(eval, &c, &errors, &at, diag)
}
