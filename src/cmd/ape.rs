//! `rot ape GT EST`: the absolute pose error of an estimate against a reference, as evo_ape defines
//! it: the trajectories paired by time (or index), EST aligned to GT, one error per pair, and their
//! statistics; with limits, a check.

use super::compare::{error, evaluated, report};
use crate::cli::ApeArgs;
use crate::diag::{Diagnostics, Error};

/// Runs `rot ape`.
pub fn run(args: &ApeArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let args = &args.eval;
    let c = evaluated(args, diag)?;
    let errors: Vec<f64> =
        c.gt.iter()
            .zip(&c.est)
            .map(|(g, e)| error(args.relation, g, e, c.unit))
            .collect();
    let at: Vec<usize> = (0..errors.len()).collect();
    report(args, &c, &errors, &at, diag)
}
