//! What the commands that compare two trajectories share (`rot ape`, `rot rpe`): reading both,
//! pairing them by time or index, aligning EST to GT, the error of a relative pose as evo's pose
//! relations, and the statistics written, with their limits.

use crate::cli::{Align, EvalArgs, OutputArgs, Relation, RotationArgs, StreamArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::FormOptions;
use crate::format::shortest;
use crate::io::stamp::StampUnit;
use crate::io::{Format, Item};
use crate::plan::{Plan, ReadSpec};
use crate::rotation::{from_radians, umeyama, AngleUnit, Pose, Similarity};
use crate::stream;
use crate::traj::associate::{by_index, by_time, Pairs};
use crate::traj::stats::Statistics;
use crate::traj::{load, Trajectory};
use std::path::Path;

const STATISTICS: [Item; 8] = [
    Item::number(&["pairs"]),
    Item::number(&["rmse"]),
    Item::number(&["mean"]),
    Item::number(&["median"]),
    Item::number(&["std"]),
    Item::number(&["min"]),
    Item::number(&["max"]),
    Item::number(&["sse"]),
];

/// The trajectory format of a file of plain lines that says none (evo's TUM and KITTI files have no
/// header): 8 numbers a line are TUM's, 12 KITTI's. None for anything else, which is then read as it
/// says.
fn poses_by_count(path: &Path) -> Option<Format> {
    use std::io::BufRead;
    if path.as_os_str() == "-" {
        return None;
    }
    let file = std::io::BufReader::new(std::fs::File::open(path).ok()?);
    let line = file
        .lines()
        .map_while(Result::ok)
        .find(|l| !l.trim().is_empty() && !l.starts_with('#'))?;
    let words: Vec<&str> = line.split_whitespace().collect();
    if !words.iter().all(|w| w.parse::<f64>().is_ok()) {
        return None;
    }
    match words.len() {
        8 => Some(Format::Tum),
        12 => Some(Format::Kitti),
        _ => None,
    }
}

/// How GT and EST are opened: in the formats `-i` gives (one for both, or one each), else as each
/// says.
pub fn specs(
    files: &[std::path::PathBuf],
    compare: &crate::cli::CompareArgs,
) -> Result<[ReadSpec; 2], Error> {
    let (gt_format, est_format) = match compare.input[..] {
        [] => (None, None),
        [f] => (Some(f), Some(f)),
        [a, b] => (Some(a), Some(b)),
        _ => {
            return Err(Error::usage(
                "-i takes one format for both trajectories, or two (-i euroc,tum)",
            ))
        }
    };
    if files.iter().all(|f| f.as_os_str() == "-") {
        return Err(Error::usage(
            "GT and EST cannot both be standard input: give one of them as a file",
        ));
    }
    let spec = |path: &std::path::PathBuf, format: Option<Format>| -> Result<_, Error> {
        let format = format.or_else(|| poses_by_count(path));
        ReadSpec::of_file(path.clone(), format, compare.stamp_unit, false)
    };
    Ok([spec(&files[0], gt_format)?, spec(&files[1], est_format)?])
}

/// Reads GT and EST whole.
pub fn load_pair(
    files: &[std::path::PathBuf],
    compare: &crate::cli::CompareArgs,
    diag: &mut Diagnostics,
) -> Result<(Trajectory, Trajectory), Error> {
    let options = FormOptions {
        tolerance: RotationArgs::default().tolerance,
        ..FormOptions::default()
    };
    let [gt_spec, est_spec] = specs(files, compare)?;
    let gt = load(&gt_spec, None, &options, diag)?;
    let est = load(&est_spec, None, &options, diag)?;
    for t in [&gt, &est] {
        if t.is_empty() {
            return Err(Error::input(
                Location::Arguments,
                format!("{} has no poses to compare", t.name),
            ));
        }
    }
    Ok((gt, est))
}

/// Pairs the poses of GT and EST by time, or by index where asked or where either has no
/// timestamps; warns where fewer than half of the shorter's poses paired, and fails where none did.
pub fn pair(
    gt: &Trajectory,
    est: &Trajectory,
    compare: &crate::cli::CompareArgs,
    diag: &mut Diagnostics,
) -> Result<Pairs, Error> {
    if compare.interpolate && (gt.stamps.is_none() || est.stamps.is_none()) {
        return Err(Error::usage(
            "--interpolate pairs by time, which needs timestamps in both files",
        ));
    }
    let pairs = match (&gt.stamps, &est.stamps, compare.by_index) {
        (Some(a), Some(b), false) => by_time(a, b, compare.max_dt, compare.offset),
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
                shortest(compare.max_dt),
                shortest(compare.offset)
            ),
        ));
    }
    if pairs.len() * 2 < shorter {
        diag.note(&format!(
            "only {} of the {shorter} poses of the shorter trajectory paired within --max-dt {} s; \
             check --offset and the timestamps' unit",
            pairs.len(),
            shortest(compare.max_dt)
        ))?;
    }
    Ok(pairs)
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
    if long_stamps.windows(2).any(|w| w[1] < w[0]) {
        return Err(Error::input(
            Location::Arguments,
            format!(
                "--interpolate needs {}'s timestamps in order, which they are not",
                long.name
            ),
        ));
    }
    for (k, &i) in short_ids.iter().enumerate() {
        long_poses[k] =
            crate::traj::pose_at_time(&long.poses, long_stamps, short_stamps[i] + shift);
    }
    Ok(())
}

/// The transform S with S·EST ≈ GT over the pairs (the first `first` of them, where given).
pub fn alignment(
    align: Align,
    gt: &[Pose],
    est: &[Pose],
    first: Option<usize>,
) -> Result<Similarity, Error> {
    let n = first.map_or(gt.len(), |k| k.min(gt.len()));
    match align {
        Align::None => Ok(Similarity::identity()),
        Align::Origin => Ok(Similarity {
            rotation: gt[0].compose(&est[0].inverse()).rotation,
            translation: gt[0].compose(&est[0].inverse()).translation,
            scale: 1.0,
        }),
        Align::Se3 | Align::Sim3 => {
            let positions = |poses: &[Pose]| -> Vec<[f64; 3]> {
                poses[..n].iter().map(|p| p.translation).collect()
            };
            umeyama(&positions(est), &positions(gt), align == Align::Sim3).map_err(|e| {
                Error::input(
                    Location::Arguments,
                    format!("cannot align the trajectories: {e}"),
                )
            })
        }
    }
}

/// The error of one pair, as evo's pose relation: of E = EST⁻¹·GT (`est` and `gt` may be relative
/// poses themselves, as RPE's).
pub fn error(relation: Relation, gt: &Pose, est: &Pose, unit: AngleUnit) -> f64 {
    match relation {
        Relation::Trans => gt.distance_to(est),
        Relation::Angle => from_radians(gt.rotation.angle_to(&est.rotation).0, unit),
        Relation::Full | Relation::Rot => {
            let e = est.inverse().compose(gt);
            let r = e.rotation.to_matrix();
            let mut sum = 0.0;
            for (i, row) in r.iter().enumerate() {
                for (j, x) in row.iter().enumerate() {
                    let d = x - if i == j { 1.0 } else { 0.0 };
                    sum += d * d;
                }
            }
            if relation == Relation::Full {
                sum += e.translation.iter().map(|t| t * t).sum::<f64>();
            }
            sum.sqrt()
        }
    }
}

/// The paired poses of GT and EST, EST aligned, and the plan of the output: the start of `ape` and
/// `rpe`.
pub struct Compared {
    pub plan: Plan,
    /// GT's poses of the pairs.
    pub gt: Vec<Pose>,
    /// EST's poses of the pairs, aligned.
    pub est: Vec<Pose>,
    /// The alignment S, S·EST ≈ GT.
    pub similarity: Similarity,
    /// The time of each pair as written, where the files have timestamps.
    pub times: Option<PairTimes>,
    /// The unit of angles.
    pub unit: AngleUnit,
}

/// The time of each pair, as written: GT's, or with `--interpolate` where GT was interpolated at
/// EST's times, EST's plus the offset (the time of GT the pose was compared at).
pub struct PairTimes {
    unit: StampUnit,
    text: Vec<u8>,
    ends: Vec<usize>,
}

impl PairTimes {
    /// The time of pair `k`, as written, and its unit.
    pub fn get(&self, k: usize) -> (&[u8], StampUnit) {
        let start = if k == 0 { 0 } else { self.ends[k - 1] };
        (&self.text[start..self.ends[k]], self.unit)
    }
}

fn pair_times(
    gt: &Trajectory,
    est: &Trajectory,
    pairs: &Pairs,
    compare: &crate::cli::CompareArgs,
) -> Option<PairTimes> {
    let gt_interpolated = compare.interpolate && est.len() <= gt.len();
    let (t, ids) = if gt_interpolated {
        (est, &pairs.second)
    } else {
        (gt, &pairs.first)
    };
    let unit = t.stamp_unit()?;
    let mut times = PairTimes {
        unit,
        text: Vec::new(),
        ends: Vec::new(),
    };
    for &i in ids {
        let (text, _) = t.stamp_text(i)?;
        match (gt_interpolated && compare.offset != 0.0)
            .then(|| crate::io::stamp::plus_seconds(text, unit, compare.offset))
            .flatten()
        {
            Some(moved) => times.text.extend_from_slice(moved.as_bytes()),
            None => times.text.extend_from_slice(text),
        }
        times.ends.push(times.text.len());
    }
    Some(times)
}

/// The plan of a command's output: `-o` (else `default`, else the command's own), `--out` and the
/// report options.
pub fn output_plan(write: &crate::cli::WriteArgs, default: Option<Format>) -> Result<Plan, Error> {
    let stream = StreamArgs {
        output: write.output.or(default),
        out: write.out.clone(),
        ..StreamArgs::default()
    };
    Plan::new(
        &RotationArgs::default(),
        &OutputArgs::default(),
        &write.report,
        &stream,
    )
}

/// Reads, pairs and aligns the trajectories `files`, as `compare` says; `plan` writes the result.
pub fn compared(
    files: &[std::path::PathBuf],
    compare: &crate::cli::CompareArgs,
    plan: Plan,
    degrees: bool,
    diag: &mut Diagnostics,
) -> Result<Compared, Error> {
    let (gt, est) = load_pair(files, compare, diag)?;
    let pairs = pair(&gt, &est, compare, diag)?;
    let mut gt_poses: Vec<Pose> = pairs.first.iter().map(|&i| gt.poses[i]).collect();
    let mut est_poses: Vec<Pose> = pairs.second.iter().map(|&i| est.poses[i]).collect();
    if compare.interpolate {
        interpolate_longer(
            &gt,
            &est,
            &pairs,
            compare.offset,
            &mut gt_poses,
            &mut est_poses,
        )?;
    }
    let s = alignment(
        compare.alignment(),
        &gt_poses,
        &est_poses,
        compare.align_first,
    )?;
    Ok(Compared {
        plan,
        gt: gt_poses,
        // (Not moved at all without an alignment: composing with the identity would round.)
        est: match compare.alignment() {
            Align::None => est_poses,
            _ => est_poses.iter().map(|p| s.apply(p)).collect(),
        },
        similarity: s,
        times: pair_times(&gt, &est, &pairs, compare),
        unit: if degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
    })
}

/// Reads, pairs and aligns the trajectories of `args`, for `ape` and `rpe`.
pub fn evaluated(args: &EvalArgs, diag: &mut Diagnostics) -> Result<Compared, Error> {
    let plan = output_plan(&args.write, None)?;
    compared(&args.files(), &args.compare, plan, args.degrees, diag)
}

const ERROR: Item = Item::number(&["error"]);

/// Writes the statistics of `errors` (and with `--per-pose` each of them, at the timestamp of GT's
/// pose `at[i]` of the pairs), and fails where they exceed the limits of `args`.
pub fn report(
    args: &EvalArgs,
    c: &Compared,
    errors: &[f64],
    at: &[usize],
    diag: &mut Diagnostics,
) -> Result<(), Error> {
    let plan = &c.plan;
    let stats = Statistics::of(errors)
        .ok_or_else(|| Error::input(Location::Arguments, "no pairs of poses to compare"))?;
    if let Some(path) = &args.per_pose {
        let spec = crate::plan::WriteSpec::new(
            &StreamArgs {
                out: Some(path.clone()),
                ..StreamArgs::default()
            },
            args.write.report.precision.map(usize::from),
        );
        let format = spec.named_format().unwrap_or(Format::Csv);
        if !matches!(format, Format::Csv | Format::Json) {
            return Err(Error::usage(format!(
                "--per-pose: {} has no place for the timestamps of the errors: write CSV or JSON \
                 (a .csv or .json file)",
                format.name()
            )));
        }
        let unit = c.times.as_ref().map(|t| t.unit);
        let mut writer = spec.open_stamped(unit, format, vec![ERROR])?;
        let mut run = plan.run(diag, None);
        let record = |i: u64| crate::io::Record {
            fields: crate::io::Fields::None,
            stamp: c.times.as_ref().map(|t| t.get(at[i as usize])),
        };
        stream::emit(
            &mut run,
            &mut writer,
            errors.len() as u64,
            1,
            record,
            |i, _, out| {
                out[0] = errors[i as usize];
                Ok(())
            },
        )?;
    }
    let (mut writer, _) = plan.writer(None, STATISTICS.to_vec(), true)?;
    let mut run = plan.run(diag, None);
    stream::generate(&mut run, &mut writer, 1, STATISTICS.len(), |_, _, out| {
        out.copy_from_slice(&stats.values());
        Ok(())
    })?;
    let mut over = Vec::new();
    for (limit, flag, value, what) in [
        (args.max_rmse, "--max-rmse", stats.rmse, "the rmse"),
        (args.max_mean, "--max-mean", stats.mean, "the mean"),
        (args.max, "--max", stats.max, "the largest error"),
    ] {
        if let Some(limit) = limit.filter(|l| value > *l) {
            over.push(format!(
                "{what}, {}, exceeds {flag} {}",
                shortest(value),
                shortest(limit)
            ));
        }
    }
    if over.is_empty() {
        Ok(())
    } else {
        Err(Error::input(Location::Arguments, over.join("; ")))
    }
}
