//! Two trajectories paired pose by pose, and walked pair by pair in order as often as a command needs
//! (once to align, once to measure). Trajectories of up to [`HOLD`] poses are read once and held;
//! longer files are read again for each walk, so that only their timestamps and the pairs' indices
//! are held (with `--interpolate`, the two poses around each time are read as the walk goes). They
//! are held whatever their length where they cannot be read again (standard input, a pipe), where
//! timestamps out of order pair poses out of order, or where the command asks (all pairs of RPE by
//! path or angle).

use super::associate::{by_index, by_time, Pairs};
use super::{bracket, pose_at_time, read, Poses, Reading, Trajectory};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormOptions};
use crate::format::shortest;
use crate::io::stamp::{decimals, plus_seconds_in, push_plus_seconds, StampUnit};
use crate::io::Format;
use crate::plan::ReadSpec;
use crate::rotation::Pose;

/// The most poses of a trajectory read once and held: longer ones (from files) are read again for
/// each walk, holding only their timestamps and the pairs' indices, so that memory stays flat.
pub const HOLD: usize = 1 << 16;

/// How two trajectories are paired.
#[derive(Clone, Copy, Debug)]
pub struct Pairing {
    /// Poses further apart in time are not paired, in seconds.
    pub max_dt: f64,
    /// Seconds added to EST's timestamps before pairing.
    pub offset: f64,
    /// Pair by place in the files rather than by time.
    pub by_index: bool,
    /// Pair each pose of the shorter with the longer interpolated at its time.
    pub interpolate: bool,
}

/// One pair of poses.
#[derive(Clone, Copy)]
pub struct Pair<'a> {
    /// GT's pose.
    pub gt: &'a Pose,
    /// EST's pose.
    pub est: &'a Pose,
    /// The time of the pair as written, and its unit: GT's, or where GT was interpolated at EST's
    /// times, EST's plus the offset (the time of GT the pose was compared at).
    pub time: Option<(&'a [u8], StampUnit)>,
}

/// Two trajectories paired.
pub struct Paired {
    /// What GT is called in messages.
    pub gt_name: String,
    /// What EST is called.
    pub est_name: String,
    /// GT's format.
    pub gt_format: Format,
    /// The form of GT's poses.
    pub gt_form: Form,
    len: usize,
    unit: Option<StampUnit>,
    how: How,
}

enum How {
    /// The paired poses, held.
    Held {
        gt: Vec<Pose>,
        est: Vec<Pose>,
        times: Option<Times>,
    },
    /// The files, read again for each walk, and the indices of the pairs (both increasing).
    Files {
        specs: Box<[ReadSpec; 2]>,
        pairs: Pairs,
        options: FormOptions,
        /// With `--interpolate`: which is the longer, interpolated; its indices in `pairs` are those
        /// of the first pose at or after each time, and these the fractions from the one before.
        interpolated: Option<Interpolated>,
    },
}

/// The longer trajectory's poses interpolated at the shorter's times, read again.
struct Interpolated {
    /// GT is the longer (its poses interpolated at EST's times), else EST.
    gt: bool,
    fractions: Vec<f64>,
    /// GT's times are EST's plus this offset, written in GT's unit.
    offset: f64,
    unit: Option<StampUnit>,
}

/// The times of the pairs as written, one after another, with the end of each.
struct Times {
    text: Vec<u8>,
    ends: Vec<usize>,
}

impl Times {
    fn get(&self, k: usize) -> &[u8] {
        let start = if k == 0 { 0 } else { self.ends[k - 1] };
        &self.text[start..self.ends[k]]
    }
}

impl Paired {
    /// Reads GT and EST from `specs` and pairs them as `pairing` says, noting on `diag` what was
    /// left out; with `hold`, holds the paired poses (else only where they must be).
    pub fn new(
        specs: [ReadSpec; 2],
        pairing: Pairing,
        options: &FormOptions,
        hold: bool,
        diag: &mut Diagnostics,
    ) -> Result<Paired, Error> {
        // Held whole where they must be, else up to HOLD poses each.
        let rereadable = !hold && specs.iter().all(ReadSpec::rereadable);
        let reading = Reading {
            hold: if rereadable { HOLD } else { usize::MAX },
            named: true,
        };
        let gt = read(&specs[0], None, options, reading, Some(diag))?;
        let est = read(&specs[1], None, options, reading, Some(diag))?;
        for t in [&gt, &est] {
            if t.is_empty() {
                return Err(Error::input(
                    Location::Arguments,
                    format!("{} has no poses to compare", t.name),
                ));
            }
        }
        for t in [&gt, &est] {
            if t.matrix_error > 1e-9 {
                diag.inform(&format!(
                    "{}: its rotation matrices are rotations only to about {} rad (as their digits \
                     are written); rot compares the rotations nearest them, evo the matrices as \
                     written, so errors that involve the rotations (RPE's, and --relation angle, \
                     full and rot) can differ from evo's well beyond rounding",
                    t.name,
                    crate::format::short(t.matrix_error)
                ));
            }
        }
        let pairs = pair(&gt, &est, pairing, diag)?;
        if gt.is_held() && est.is_held() {
            return Paired::held(gt, est, pairs, pairing);
        }
        let increasing = |ids: &[usize]| ids.windows(2).all(|w| w[0] <= w[1]);
        let (pairs, interpolated) = match pairing.interpolate {
            true => interpolated(&gt, &est, pairs, pairing.offset)?,
            false => (pairs, None),
        };
        if increasing(&pairs.first) && increasing(&pairs.second) {
            return Ok(Paired {
                len: pairs.len(),
                unit: gt.stamp_unit(),
                how: How::Files {
                    specs: Box::new(specs),
                    pairs,
                    options: *options,
                    interpolated,
                },
                ..Paired::named(&gt, &est)
            });
        }
        let pairs = match pairing.interpolate {
            // The pairs found by time again (those the held path interpolates from).
            true => pair(&gt, &est, pairing, &mut Diagnostics::silent())?,
            false => pairs,
        };
        // Timestamps out of order pair poses out of order: read again whole (the warnings were
        // given the first time).
        let again = |spec| {
            let how = Reading {
                hold: usize::MAX,
                named: true,
            };
            read(spec, None, options, how, None)
        };
        let (gt, est) = (again(&specs[0])?, again(&specs[1])?);
        Paired::held(gt, est, pairs, pairing)
    }

    /// The names, formats and form of GT and EST, with no pairs.
    fn named(gt: &Trajectory, est: &Trajectory) -> Paired {
        Paired {
            gt_name: gt.name.clone(),
            est_name: est.name.clone(),
            gt_format: gt.format.expect("read"),
            gt_form: gt.form.expect("poses"),
            len: 0,
            unit: None,
            how: How::Held {
                gt: Vec::new(),
                est: Vec::new(),
                times: None,
            },
        }
    }

    /// The paired poses of `gt` and `est` held, the longer's interpolated with `--interpolate`.
    fn held(
        gt: Trajectory,
        est: Trajectory,
        pairs: Pairs,
        pairing: Pairing,
    ) -> Result<Paired, Error> {
        let mut gt_poses: Vec<Pose> = pairs.first.iter().map(|&i| gt.poses[i]).collect();
        let mut est_poses: Vec<Pose> = pairs.second.iter().map(|&i| est.poses[i]).collect();
        // Where GT is the one interpolated, at EST's times (evo's interpolation sync interpolates the
        // longer, the first where they are as long).
        let gt_interpolated = pairing.interpolate && est.len() <= gt.len();
        if pairing.interpolate {
            interpolate_longer(
                &gt,
                &est,
                &pairs,
                pairing.offset,
                &mut gt_poses,
                &mut est_poses,
            )?;
        }
        let (t, ids) = if gt_interpolated {
            (&est, &pairs.second)
        } else {
            (&gt, &pairs.first)
        };
        // EST's times, moved by the offset, are written in GT's unit.
        let (from, unit) = (t.stamp_unit(), gt.stamp_unit().or(t.stamp_unit()));
        let times = from.zip(unit).map(|(from, unit)| {
            let mut times = Times {
                text: Vec::new(),
                ends: Vec::new(),
            };
            let moved = gt_interpolated && (pairing.offset != 0.0 || from != unit);
            for &i in ids {
                let (text, _) = t.stamp_text(i).expect("every pose has its timestamp");
                let at_least = decimals(pairing.offset);
                match moved
                    .then(|| plus_seconds_in(text, from, pairing.offset, at_least, unit))
                    .flatten()
                {
                    Some(moved) => times.text.extend_from_slice(moved.as_bytes()),
                    None => times.text.extend_from_slice(text),
                }
                times.ends.push(times.text.len());
            }
            times
        });
        Ok(Paired {
            len: pairs.len(),
            unit,
            how: How::Held {
                gt: gt_poses,
                est: est_poses,
                times,
            },
            ..Paired::named(&gt, &est)
        })
    }

    /// How many pairs.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// The unit of the pairs' times, where they have them.
    pub fn stamp_unit(&self) -> Option<StampUnit> {
        self.unit
    }

    /// The paired poses of GT and EST, where they are held.
    pub fn held_poses(&self) -> Option<(&[Pose], &[Pose])> {
        match &self.how {
            How::Held { gt, est, .. } => Some((gt, est)),
            How::Files { .. } => None,
        }
    }

    /// The time of pair `k`, where the pairs are held.
    pub fn held_time(&self, k: usize) -> Option<(&[u8], StampUnit)> {
        match &self.how {
            How::Held { times, .. } => Some((times.as_ref()?.get(k), self.unit?)),
            How::Files { .. } => None,
        }
    }

    /// Walks the first `first` pairs (all of them where none is given) in order, `each` called on
    /// every one. (The files' warnings were given when they were first read.)
    pub fn walk(
        &self,
        first: Option<usize>,
        mut each: impl FnMut(Pair) -> Result<(), Error>,
    ) -> Result<(), Error> {
        let n = first.map_or(self.len, |k| k.min(self.len));
        match &self.how {
            How::Held { gt, est, .. } => {
                for k in 0..n {
                    let pair = Pair {
                        gt: &gt[k],
                        est: &est[k],
                        time: self.held_time(k),
                    };
                    each(pair)?;
                }
                Ok(())
            }
            How::Files {
                specs,
                pairs,
                options,
                interpolated,
            } => {
                let again = |spec| -> Result<Cursor, Error> {
                    let (_, poses) = Poses::open(spec, None, options, true)?;
                    Ok(Cursor {
                        poses: poses.ok_or_else(|| changed(spec))?,
                        next: 0,
                        before: Pose::identity(),
                    })
                };
                let mut gt = again(&specs[0])?;
                let mut est = again(&specs[1])?;
                let Some(i) = interpolated else {
                    for k in 0..n {
                        gt.to(pairs.first[k], &specs[0])?;
                        est.to(pairs.second[k], &specs[1])?;
                        let pair = Pair {
                            gt: gt.poses.pose(),
                            est: est.poses.pose(),
                            time: gt.poses.stamp(),
                        };
                        each(pair)?;
                    }
                    return Ok(());
                };
                let mut moved = Vec::new();
                let at_least = decimals(i.offset);
                for k in 0..n {
                    let f = i.fractions[k];
                    let pose = if i.gt {
                        gt.around(pairs.first[k], &specs[0])?;
                        est.to(pairs.second[k], &specs[1])?;
                        gt.before.interpolate(gt.poses.pose(), f)
                    } else {
                        gt.to(pairs.first[k], &specs[0])?;
                        est.around(pairs.second[k], &specs[1])?;
                        est.before.interpolate(est.poses.pose(), f)
                    };
                    // GT's time: its own, or where it was interpolated EST's plus the offset.
                    let time = match (i.gt, est.poses.stamp(), i.unit) {
                        (false, _, _) => gt.poses.stamp(),
                        (true, Some((text, from)), Some(to)) if i.offset != 0.0 || from != to => {
                            moved.clear();
                            if push_plus_seconds(&mut moved, text, from, i.offset, at_least, to)
                                .is_none()
                            {
                                moved.extend_from_slice(text);
                            }
                            Some((&moved[..], to))
                        }
                        (true, stamp, _) => stamp,
                    };
                    let pair = if i.gt {
                        Pair {
                            gt: &pose,
                            est: est.poses.pose(),
                            time,
                        }
                    } else {
                        Pair {
                            gt: gt.poses.pose(),
                            est: &pose,
                            time,
                        }
                    };
                    each(pair)?;
                }
                Ok(())
            }
        }
    }
}

/// A trajectory read again, and the index of the pose it reads next (and the pose before the one
/// read last, where [`Cursor::around`] read it).
struct Cursor {
    poses: Poses,
    next: usize,
    before: Pose,
}

impl Cursor {
    /// Reads on to pose `i` and keeps pose `i − 1` in `before` (`i` at least 1).
    fn around(&mut self, i: usize, spec: &ReadSpec) -> Result<(), Error> {
        while self.next < i + 1 {
            if self.next + 1 < i {
                if !self.poses.skip()? {
                    return Err(changed(spec));
                }
            } else {
                self.before = *self.poses.pose();
                if self.poses.next(None)?.is_none() {
                    return Err(changed(spec));
                }
            }
            self.next += 1;
        }
        Ok(())
    }

    /// Reads on to pose `i` (the one read last where it is that).
    fn to(&mut self, i: usize, spec: &ReadSpec) -> Result<(), Error> {
        if i + 1 == self.next {
            return Ok(());
        }
        while self.next < i {
            if !self.poses.skip()? {
                return Err(changed(spec));
            }
            self.next += 1;
        }
        if self.poses.next(None)?.is_none() {
            return Err(changed(spec));
        }
        self.next += 1;
        Ok(())
    }
}

fn changed(spec: &ReadSpec) -> Error {
    Error::input(
        Location::Arguments,
        format!(
            "{} changed while it was read: it has fewer poses than the first time",
            spec.what()
        ),
    )
}

/// Pairs the poses of GT and EST by time, or by index where asked or where either has no
/// timestamps; notes where fewer than half of the shorter's poses paired, and fails where none did.
fn pair(
    gt: &Trajectory,
    est: &Trajectory,
    pairing: Pairing,
    diag: &mut Diagnostics,
) -> Result<Pairs, Error> {
    if pairing.interpolate && (gt.stamps.is_none() || est.stamps.is_none()) {
        return Err(Error::usage(
            "--interpolate pairs by time, which needs timestamps in both files",
        ));
    }
    let pairs = match (&gt.stamps, &est.stamps, pairing.by_index) {
        (Some(a), Some(b), false) => by_time(a, b, pairing.max_dt, pairing.offset),
        (a, b, by_index_asked) => {
            if !by_index_asked && a.is_some() != b.is_some() {
                let without = if a.is_none() { &gt.name } else { &est.name };
                diag.note(&format!(
                    "{without} has no timestamps: the poses are paired by their place in the files"
                ))?;
            }
            if gt.len() != est.len() {
                diag.note(&format!(
                    "paired by index, {} has {} poses and {} has {}: the last {} of the longer are left out",
                    gt.name,
                    gt.len(),
                    est.name,
                    est.len(),
                    gt.len().abs_diff(est.len())
                ))?;
            }
            by_index(gt.len(), est.len())
        }
    };
    let shorter = gt.len().min(est.len());
    if pairs.is_empty() {
        return Err(Error::input(
            Location::Arguments,
            format!(
                "no poses of {} and {} are within --max-dt {} s of each other (with --offset {} s); \
                 check the timestamps' unit (--stamp-unit) or their offset",
                gt.name,
                est.name,
                shortest(pairing.max_dt),
                shortest(pairing.offset)
            ),
        ));
    }
    let short = if est.len() < gt.len() { est } else { gt };
    if pairs.len() * 2 < shorter {
        diag.note(&format!(
            "only {} of the {shorter} poses of the shorter trajectory ({}) paired within --max-dt \
             {} s; check --offset and the timestamps' unit",
            pairs.len(),
            short.name,
            shortest(pairing.max_dt)
        ))?;
    } else if pairs.len() < shorter {
        diag.inform(&format!(
            "{} of the {shorter} poses of {} paired within --max-dt {} s; {} found none",
            pairs.len(),
            short.name,
            shortest(pairing.max_dt),
            shorter - pairs.len()
        ));
    }
    Ok(pairs)
}

/// The pairs of `--interpolate` read again: for the longer trajectory (GT where they are as long),
/// the index of the first pose at or after each time of the shorter (less the offset for EST, plus
/// it for GT) and the fraction from the one before, as [`interpolate_longer`] takes them.
fn interpolated(
    gt: &Trajectory,
    est: &Trajectory,
    mut pairs: Pairs,
    offset: f64,
) -> Result<(Pairs, Option<Interpolated>), Error> {
    let (Some(gt_stamps), Some(est_stamps)) = (&gt.stamps, &est.stamps) else {
        return Err(Error::usage(
            "--interpolate pairs by time, which needs timestamps in both files",
        ));
    };
    let gt_longer = est.len() <= gt.len();
    let (long, long_stamps, short_stamps, short_ids, long_ids, shift) = if gt_longer {
        (
            gt,
            gt_stamps,
            est_stamps,
            &pairs.second,
            &mut pairs.first,
            offset,
        )
    } else {
        (
            est,
            est_stamps,
            gt_stamps,
            &pairs.first,
            &mut pairs.second,
            -offset,
        )
    };
    in_order(long, long_stamps)?;
    let mut fractions = Vec::with_capacity(short_ids.len());
    for (k, &i) in short_ids.iter().enumerate() {
        let (next, fraction) = if long_stamps.len() == 1 {
            (0, 1.0) // the one pose (read as the pose "after" the time)
        } else {
            bracket(long_stamps, short_stamps[i] + shift)
        };
        long_ids[k] = next;
        fractions.push(fraction);
    }
    let interpolated = Interpolated {
        gt: gt_longer,
        fractions,
        offset,
        unit: gt.stamp_unit(),
    };
    Ok((pairs, Some(interpolated)))
}

/// Refuses `--interpolate` where the longer trajectory's timestamps are out of order.
fn in_order(long: &Trajectory, stamps: &[f64]) -> Result<(), Error> {
    if stamps.windows(2).any(|w| w[1] < w[0]) {
        return Err(Error::input(
            Location::Arguments,
            format!(
                "--interpolate needs {}'s timestamps in order, which they are not",
                long.name
            ),
        ));
    }
    Ok(())
}

/// evo's interpolation sync: the longer trajectory's poses (the first's where they are as long)
/// replaced by those interpolated at the shorter's paired times (EST's less the offset, GT's plus it).
fn interpolate_longer(
    gt: &Trajectory,
    est: &Trajectory,
    pairs: &Pairs,
    offset: f64,
    gt_poses: &mut [Pose],
    est_poses: &mut [Pose],
) -> Result<(), Error> {
    let (Some(gt_stamps), Some(est_stamps)) = (&gt.stamps, &est.stamps) else {
        return Err(Error::usage(
            "--interpolate pairs by time, which needs timestamps in both files",
        ));
    };
    let second_longer = est.len() > gt.len();
    let (long, long_stamps, short_stamps, short_ids, long_poses, shift) = if second_longer {
        (est, est_stamps, gt_stamps, &pairs.first, est_poses, -offset)
    } else {
        (gt, gt_stamps, est_stamps, &pairs.second, gt_poses, offset)
    };
    in_order(long, long_stamps)?;
    for (k, &i) in short_ids.iter().enumerate() {
        long_poses[k] = pose_at_time(&long.poses, long_stamps, short_stamps[i] + shift);
    }
    Ok(())
}
