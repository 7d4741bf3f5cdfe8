//! Trajectories compared: two files of poses read whole, paired by time or by index
//! ([`associate`]), an estimate aligned to a reference (Umeyama 1991, as evo), and the statistics of
//! the errors ([`stats`]), all as evo defines them.

pub mod associate;
pub mod relative;
pub mod stats;

use crate::cli::OnError;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormOptions};
use crate::io::stamp::StampUnit;
use crate::io::Format;
use crate::plan::{Holds, ReadSpec, Source};
use crate::rotation::Pose;
use crate::stream::{reduce, Run};

/// A trajectory read whole.
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// Where it came from, for messages ("gt.txt", "standard input").
    pub name: String,
    /// Its format.
    pub format: Option<Format>,
    /// The form its poses were read in.
    pub form: Option<Form>,
    /// Its poses, in the order read.
    pub poses: Vec<Pose>,
    /// Its timestamps in seconds, as evo reads them (a double of the decimal, nanoseconds over 1e9),
    /// where the file has them.
    pub stamps: Option<Vec<f64>>,
    /// The timestamps as written, one after another, with the end of each and their unit.
    stamp_text: Vec<u8>,
    stamp_ends: Vec<usize>,
    stamp_unit: Option<StampUnit>,
}

impl Trajectory {
    /// How many poses it has.
    pub fn len(&self) -> usize {
        self.poses.len()
    }

    /// Whether it has no poses.
    pub fn is_empty(&self) -> bool {
        self.poses.is_empty()
    }

    /// The timestamp of pose `i` as written, and its unit.
    pub fn stamp_text(&self, i: usize) -> Option<(&[u8], StampUnit)> {
        let unit = self.stamp_unit?;
        let start = if i == 0 { 0 } else { self.stamp_ends[i - 1] };
        Some((&self.stamp_text[start..self.stamp_ends[i]], unit))
    }

    /// The unit of its timestamps as written.
    pub fn stamp_unit(&self) -> Option<StampUnit> {
        self.stamp_unit
    }
}

/// The pose of `poses` (timestamps `stamps`, increasing) at `time`, between the two around it as
/// evo's `interpolate`: the first at or after it and the one before, the fraction of the time
/// between them clamped to [0, 1] (so a time outside gives the end pose).
pub fn pose_at_time(poses: &[Pose], stamps: &[f64], time: f64) -> Pose {
    let n = stamps.len();
    if n == 1 {
        return poses[0];
    }
    let next = stamps.partition_point(|&s| s < time).clamp(1, n - 1);
    let (t0, t1) = (stamps[next - 1], stamps[next]);
    let fraction = if t1 > t0 {
        (time - t0) / (t1 - t0)
    } else {
        0.0
    };
    poses[next - 1].interpolate(&poses[next], fraction.clamp(0.0, 1.0))
}

/// A timestamp as evo reads it: the decimal as a double, in seconds (nanoseconds divided by 1e9).
fn seconds(text: &[u8], unit: StampUnit) -> Option<f64> {
    let x: f64 = std::str::from_utf8(text).ok()?.trim().parse().ok()?;
    Some(match unit {
        StampUnit::Seconds => x,
        StampUnit::Nanoseconds => x / 1e9,
    })
}

/// Reads the whole trajectory `spec` opens: poses in the form its format or names say (or `from`),
/// with `options`; a bad record ends the run.
pub fn load(
    spec: &ReadSpec,
    from: Option<Form>,
    options: &FormOptions,
    diag: &mut Diagnostics,
) -> Result<Trajectory, Error> {
    let mut input = spec.open(Source::Stream, Holds::given(from))?;
    let trajectory = Trajectory {
        name: spec.what(),
        format: Some(input.format),
        ..Trajectory::default()
    };
    let Some(form) = input.form else {
        return Ok(trajectory); // an empty input
    };
    let trajectory = Trajectory {
        form: Some(form),
        ..trajectory
    };
    if !form.is_pose() {
        return Err(Error::usage(format!(
            "{} holds rotations ({form}), not poses: trajectories are compared as poses (a TUM, \
             KITTI or EuRoC file, or CSV or JSON of a pose form: tq, pose34, pose, t-euler)",
            trajectory.name
        )));
    }
    let mut run = Run::new(diag, OnError::Fail);
    let mut stamps: Vec<f64> = Vec::new();
    let mut missing: Option<Location> = None;
    let mut t = reduce(
        &mut run,
        &mut input.reader,
        trajectory,
        |t, values, record, at, diag| {
            let mut read = form
                .read(values, options)
                .map_err(|e| crate::codec::form_error(e, at))?;
            diag.warn_if(at, read.warning.take())?;
            match record.stamp {
                Some((text, unit)) => {
                    let s = seconds(text, unit).ok_or_else(|| {
                        Error::input(
                            at,
                            format!(
                                "the timestamp '{}' is not a number",
                                String::from_utf8_lossy(text)
                            ),
                        )
                    })?;
                    stamps.push(s);
                    t.stamp_text.extend_from_slice(text);
                    t.stamp_ends.push(t.stamp_text.len());
                    t.stamp_unit = Some(unit);
                }
                None => {
                    missing.get_or_insert(at);
                }
            }
            t.poses.push(read.pose);
            Ok(())
        },
    )?;
    match (missing, stamps.len()) {
        (_, 0) => {}
        (None, _) => t.stamps = Some(stamps),
        (Some(at), _) => {
            return Err(Error::input(
                at,
                format!("{}: this pose has no timestamp, and others do", t.name),
            ))
        }
    }
    Ok(t)
}
