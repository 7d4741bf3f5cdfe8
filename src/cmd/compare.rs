//! What the commands that compare two trajectories share (`rot ape`, `rot rpe`): reading both,
//! pairing them by time or index, aligning EST to GT, the error of a relative pose as evo's pose
//! relations, and the statistics written, with their limits.

use crate::cli::{Align, EvalArgs, OutputArgs, Relation, RotationArgs, StreamArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::FormOptions;
use crate::format::shortest;
use crate::io::stamp::StampUnit;
use crate::io::{Fields, Format, Item, Record, Writer};
use crate::plan::{Plan, ReadSpec};
use crate::rotation::{yaw_between, AlignError, AngleUnit, Moments, Pose, Similarity};
use crate::stream::{self, Run};
use crate::traj::paired::Paired;
use crate::traj::plot::{Labels, Plot};
use crate::traj::stats::Statistics;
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

/// How GT and EST are opened: in the formats `-i` gives (one for both, or one each), else as each
/// says.
pub fn specs(
    files: &[std::path::PathBuf],
    compare: &crate::cli::CompareArgs,
) -> Result<[ReadSpec; 2], Error> {
    fn each<T: Copy>(
        given: &[T],
        flag: &str,
        noun: &str,
        example: &str,
    ) -> Result<[Option<T>; 2], Error> {
        match given[..] {
            [] => Ok([None, None]),
            [x] => Ok([Some(x), Some(x)]),
            [a, b] => Ok([Some(a), Some(b)]),
            _ => Err(Error::usage(format!(
                "{flag} takes one {noun} for both trajectories, or two ({flag} {example})"
            ))),
        }
    }
    let [gt_format, est_format] = each(&compare.input, "-i", "format", "euroc,tum")?;
    let units = each(&compare.stamp_unit, "--stamp-unit", "unit", "s,ns")?;
    if files.iter().all(|f| f.as_os_str() == "-") {
        return Err(Error::usage(
            "GT and EST cannot both be standard input: give one of them as a file",
        ));
    }
    let spec = |k: usize, format: Option<Format>| -> Result<_, Error> {
        ReadSpec::of_file(files[k].clone(), format, units[k], false)
    };
    Ok([spec(0, gt_format)?, spec(1, est_format)?])
}

/// Two trajectory files given as operands, as `rot diff GT EST` and `rot compose A B` take them.
pub struct TwoFiles {
    /// GT (A) and EST (B).
    pub files: [std::path::PathBuf; 2],
    /// How they are read and paired.
    pub compare: crate::cli::CompareArgs,
    /// The stream options left for the output.
    pub output: StreamArgs,
}

/// Whether an operand names a trajectory file rather than a literal: no `FORM:` and a file there.
fn names_file(operand: &str) -> bool {
    !operand.contains(':') && operand != "-" && Path::new(operand).is_file()
}

/// The two trajectory files `operands` name (one may be `-`), read with `-i` (one format, or one each) and
/// `--stamp-unit` of `stream` and paired as `pair` says; none where they are literals (which
/// `pair` must then leave alone). `what` is what the command does with them ("composed").
pub fn two_files(
    operands: &[String],
    stream: &StreamArgs,
    pair: &crate::cli::PairArgs,
    what: &str,
) -> Result<Option<TwoFiles>, Error> {
    if !operands.iter().any(|o| names_file(o)) {
        if let Some(flag) = pair.given() {
            return Err(Error::usage(format!(
                "{flag} pairs the poses of two trajectory files, and no operand names a file"
            )));
        }
        return Ok(None);
    }
    check_out("--out", stream.out.as_deref())?;
    if operands.len() != 2 || !operands.iter().all(|o| names_file(o) || o == "-") {
        let missing = operands
            .iter()
            .find(|o| !names_file(o) && !o.contains(':') && *o != "-")
            .map(|o| format!(" ('{o}' is no file)"))
            .unwrap_or_default();
        return Err(Error::usage(format!(
            "trajectory files are {what} two at a time, as two files (one of them may be -, \
             standard input){missing}; literals do not mix with them"
        )));
    }
    let one_stream = [
        (stream.file.is_some(), "--file"),
        (stream.format.is_some(), "--format"),
        (!stream.columns.is_empty(), "--columns"),
        (stream.key.is_some(), "--key"),
        (stream.no_header, "--no-header"),
        (stream.keep_input, "--keep-input"),
        (stream.on_error != crate::cli::OnError::Fail, "--on-error"),
    ];
    if let Some((_, flag)) = one_stream.iter().find(|(given, _)| *given) {
        return Err(Error::usage(format!(
            "{flag} is for one stream; two trajectory files are read as they say, or as -i names \
             (-i tum, or -i euroc,tum for each its own)"
        )));
    }
    Ok(Some(TwoFiles {
        files: [operands[0].clone().into(), operands[1].clone().into()],
        compare: crate::cli::CompareArgs {
            input: stream.input.clone(),
            stamp_unit: stream.stamp_unit.clone(),
            pair: pair.clone(),
            ..crate::cli::CompareArgs::default()
        },
        output: StreamArgs {
            input: Vec::new(),
            stamp_unit: Vec::new(),
            ..stream.clone()
        },
    }))
}

/// GT and EST of `files` read and paired as `compare` says (held with `hold`, else where they must
/// be).
pub fn paired(
    files: &[std::path::PathBuf],
    compare: &crate::cli::CompareArgs,
    hold: bool,
    diag: &mut Diagnostics,
) -> Result<Paired, Error> {
    let options = FormOptions {
        tolerance: RotationArgs::default().tolerance,
        ..FormOptions::default()
    };
    Paired::new(
        specs(files, compare)?,
        compare.pair.pairing(),
        &options,
        hold,
        diag,
    )
}

/// Refuses an `--align-first` that the alignment `align` cannot take, before anything is read.
fn check_alignment(align: Align, first: Option<usize>) -> Result<(), Error> {
    match (align, first) {
        (_, Some(0)) => Err(Error::usage("--align-first takes at least 1 pair")),
        (Align::None, Some(_)) => Err(Error::usage(
            "--align-first is the number of pairs an alignment uses, and --align is none",
        )),
        (Align::Se3 | Align::Sim3, Some(1)) => Err(Error::usage(format!(
            "--align-first 1: --align {} needs 3 pairs or more, not on one line (origin and \
             posyaw align by one)",
            if align == Align::Se3 { "se3" } else { "sim3" }
        ))),
        _ => Ok(()),
    }
}

/// The transform S with S·EST ≈ GT over the pairs (the first `first` of them, where given), with a
/// warning where the pairs fix it poorly.
pub fn alignment(
    align: Align,
    paired: &Paired,
    first: Option<usize>,
    diag: &mut Diagnostics,
) -> Result<Similarity, Error> {
    let failed = |e: AlignError| {
        Error::input(
            Location::Arguments,
            format!("cannot align the trajectories: {e}"),
        )
    };
    check_alignment(align, first)?;
    if let Some(n) = first.filter(|n| *n > paired.len()) {
        diag.note(&format!(
            "--align-first {n}, and only {} poses paired: all of them are aligned",
            paired.len()
        ))?;
    }
    let first_pair = || -> Result<(Pose, Pose), Error> {
        let mut pair = None;
        paired.walk(Some(1), |p| {
            pair = Some((*p.gt, *p.est));
            Ok(())
        })?;
        pair.ok_or_else(|| failed(AlignError::TooFew(0)))
    };
    let moments = || -> Result<Moments, Error> {
        let mut m = Moments::default();
        paired.walk(first, |p| {
            m.add(p.est.translation, p.gt.translation);
            Ok(())
        })?;
        Ok(m)
    };
    // The angle by which a rotation tilts z: posyaw assumes none.
    let tilt = |r: &crate::rotation::Rotation| r.apply([0.0, 0.0, 1.0])[2].clamp(-1.0, 1.0).acos();
    let tilted = |angle: f64, diag: &mut Diagnostics| {
        if angle > 5f64.to_radians() {
            diag.note(&format!(
                "--align posyaw turns EST about z only, and the rotation that best maps it onto GT \
                 tilts z by {:.1}°: posyaw is for trajectories whose z is up in both (as \
                 visual-inertial odometry's gravity makes it); se3 may be meant",
                angle.to_degrees()
            ))
        } else {
            Ok(())
        }
    };
    match align {
        Align::None => Ok(Similarity::identity()),
        Align::Origin => {
            let (gt, est) = first_pair()?;
            let s = gt.compose(&est.inverse());
            Ok(Similarity::moving(s.rotation, 1.0, [0.0; 3], s.translation))
        }
        Align::Se3 | Align::Sim3 => {
            let m = moments()?;
            let s = m.similarity(align == Align::Sim3).map_err(failed)?;
            let spread = m.spread();
            if spread < 1e-3 {
                diag.note(&format!(
                    "the {} positions aligned lie nearly on a line (their spread across it is {} of \
                     that along it): the rotation about it is fixed by little; align with more \
                     pairs, or check the trajectories",
                    m.len(),
                    crate::format::short(spread)
                ))?;
            }
            Ok(s)
        }
        Align::Posyaw if first == Some(1) => {
            let (gt, est) = first_pair()?;
            tilted(tilt(&gt.rotation.compose(&est.rotation.inverse())), diag)?;
            let yaw = yaw_between(&est.rotation, &gt.rotation);
            Ok(Similarity::moving(
                yaw,
                1.0,
                est.translation,
                gt.translation,
            ))
        }
        Align::Posyaw => {
            let m = moments()?;
            if let Ok(rigid) = m.similarity(false) {
                tilted(tilt(&rigid.rotation), diag)?;
            }
            m.yaw().map_err(failed)
        }
    }
}

/// GT and EST paired, the alignment of EST and the plan of the output: the start of `ape`, `rpe`
/// and `align`.
pub struct Compared {
    pub plan: Plan,
    /// The pairs.
    pub paired: Paired,
    /// The alignment S, S·EST ≈ GT.
    pub similarity: Similarity,
    /// Whether EST is moved by it (not at all without an alignment: composing with the identity
    /// would round).
    moved: bool,
    /// The unit of angles.
    pub unit: AngleUnit,
}

impl Compared {
    /// A pose of EST, aligned.
    pub fn aligned(&self, est: &Pose) -> Pose {
        if self.moved {
            self.similarity.apply(est)
        } else {
            *est
        }
    }
}

/// The plan of a command's output: `-o` (else `default`, else the command's own), `--out` and the
/// report options.
pub fn output_plan(
    write: &crate::cli::WriteArgs,
    default: Option<Format>,
    degrees: bool,
) -> Result<Plan, Error> {
    let stream = StreamArgs {
        output: write.output.or(default),
        out: write.out.clone(),
        ..StreamArgs::default()
    };
    Plan::new(
        &RotationArgs {
            degrees,
            ..RotationArgs::default()
        },
        &OutputArgs::default(),
        &write.report,
        &stream,
    )
}

/// Reads, pairs and aligns the trajectories `files`, as `compare` says (holding the pairs with
/// `hold`); `plan` writes the result.
pub fn compared(
    files: &[std::path::PathBuf],
    compare: &crate::cli::CompareArgs,
    plan: Plan,
    degrees: bool,
    hold: bool,
    diag: &mut Diagnostics,
) -> Result<Compared, Error> {
    check_alignment(compare.alignment(), compare.align_first)?;
    let paired = paired(files, compare, hold, diag)?;
    let similarity = alignment(compare.alignment(), &paired, compare.align_first, diag)?;
    Ok(Compared {
        plan,
        paired,
        similarity,
        moved: compare.alignment() != Align::None,
        unit: if degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
    })
}

/// Reads, pairs and aligns the trajectories of `args`, for `ape` and `rpe`.
pub fn evaluated(args: &EvalArgs, hold: bool, diag: &mut Diagnostics) -> Result<Compared, Error> {
    check_out("--out", args.write.out.as_deref())?;
    check_out("--per-pose", args.per_pose.as_deref())?;
    let plan = output_plan(&args.write, None, false)?;
    compared(&args.files(), &args.compare, plan, args.degrees, hold, diag)
}

const ERROR: Item = Item::number(&["error"]);

/// Where `--per-pose` writes each error, at the time of its pair.
pub struct PerPose<'a> {
    writer: Writer,
    run: Run<'a>,
}

impl PerPose<'_> {
    /// The writer of `--per-pose`, where it is asked for.
    pub fn open<'a>(
        args: &EvalArgs,
        c: &Compared,
        diag: &'a mut Diagnostics,
    ) -> Result<Option<PerPose<'a>>, Error> {
        let Some(path) = &args.per_pose else {
            return Ok(None);
        };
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
        let writer = spec.open_stamped(c.paired.stamp_unit(), format, vec![ERROR])?;
        Ok(Some(PerPose {
            writer,
            run: c.plan.run(diag, None),
        }))
    }

    /// Writes `error` at `time`.
    pub fn write(&mut self, time: Option<(&[u8], StampUnit)>, error: f64) -> Result<(), Error> {
        let record = Record {
            fields: Fields::None,
            stamp: time,
        };
        self.run.write(
            &record,
            &mut self.writer,
            Location::Arguments,
            Some(&[error]),
        )
    }

    /// Writes out what is left.
    pub fn finish(mut self) -> Result<(), Error> {
        self.run.end(Some(&mut self.writer), Ok(()))
    }
}

/// Checks the file of `--plot`, before anything is read: whether a picture is asked for.
pub fn wants_plot(args: &EvalArgs) -> Result<bool, Error> {
    let Some(path) = &args.plot else {
        return Ok(false);
    };
    if path.as_os_str() == "-"
        || !path
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case("svg"))
    {
        return Err(Error::usage(format!(
            "--plot draws SVG into a file named .svg, not {}",
            path.display()
        )));
    }
    check_out("--plot", Some(path))?;
    Ok(true)
}

/// Refuses a file to write (of `flag`) in a directory that is not there, before anything is read.
pub fn check_out(flag: &str, path: Option<&Path>) -> Result<(), Error> {
    let dir = path
        .and_then(Path::parent)
        .filter(|d| !d.as_os_str().is_empty());
    match dir.filter(|d| !d.is_dir()) {
        Some(dir) => Err(Error::usage(format!(
            "{flag} {}: there is no directory {}",
            path.map_or(String::new(), |p| p.display().to_string()),
            dir.display()
        ))),
        None => Ok(()),
    }
}

/// Writes the statistics of `errors` (which it sorts) and the picture of `--plot` (of the metric
/// `metric`), and fails where they exceed the limits of `args`.
pub fn report(
    args: &EvalArgs,
    c: &Compared,
    errors: &mut [f64],
    (metric, plot): (String, Option<Plot>),
    diag: &mut Diagnostics,
) -> Result<(), Error> {
    let plan = &c.plan;
    let stats = Statistics::of(errors)
        .ok_or_else(|| Error::input(Location::Arguments, "no pairs of poses to compare"))?;
    if let (Some(plot), Some(path)) = (plot, &args.plot) {
        let relation = match args.relation {
            Relation::Trans => "trans",
            Relation::Angle => "angle",
            Relation::Full => "full",
            Relation::Rot => "rot",
        };
        let align = match args.compare.alignment() {
            Align::None => String::new(),
            a => format!(", aligned {}", format!("{a:?}").to_lowercase()),
        };
        let labels = Labels {
            aligned: c.moved,
            title: format!(
                "{metric} ({relation}{align}): {} against {}, {} pairs",
                c.paired.est_name, c.paired.gt_name, stats.pairs
            ),
            unit: match args.relation {
                Relation::Trans => "m",
                Relation::Angle if c.unit == AngleUnit::Degrees => "°",
                Relation::Angle => "rad",
                Relation::Full | Relation::Rot => "",
            },
        };
        plot.write(path, &labels, &stats)?;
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
