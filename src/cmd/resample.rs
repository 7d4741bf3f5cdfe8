//! `rot resample FILE --at TIMES | --rate HZ`: a trajectory's poses at other times, each between
//! the two poses around it (slerp of the rotation, linear translation, as evo interpolates), never
//! extrapolated. The trajectory and the times are both read once, in time order, holding only the
//! two poses around the time.

use super::compare::output_plan;
use crate::cli::ResampleArgs;
use crate::codec::Codec;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormOptions, Output};
use crate::format::shortest;
use crate::io::stamp::{decimals, push_plus_seconds, StampUnit};
use crate::io::{Fields, Record};
use crate::plan::ReadSpec;
use crate::rotation::Pose;
use crate::traj::{between, seconds, Poses};
use std::io::BufRead;
use std::path::Path;

/// The most times `--rate` may make.
const MOST_TIMES: u64 = 100_000_000;

/// Where the times to resample at come from.
enum Times {
    /// Another trajectory's timestamps (its first record read, and not yet taken where `pending`).
    Trajectory { poses: Box<Poses>, pending: bool },
    /// A file of timestamps, the first number of each line (lines starting with # skipped).
    Lines {
        lines: Box<dyn BufRead>,
        line: String,
        number: u64,
    },
    /// Evenly spaced, from the first pose's timestamp as written, each with `decimals` decimals.
    Rate {
        first: Vec<u8>,
        rate: f64,
        k: u64,
        decimals: u32,
    },
}

/// One time: as written, and in seconds.
struct Time {
    text: Vec<u8>,
    seconds: f64,
}

impl Times {
    /// The times of `path`: a trajectory's, or a file of timestamps; and their unit.
    fn of(path: &Path, stamp_unit: Option<StampUnit>) -> Result<(Times, StampUnit), Error> {
        let spec = ReadSpec::of_file(path.to_path_buf(), None, stamp_unit, false)?;
        if let Ok((_, Some(mut poses))) = Poses::open(&spec, None, &FormOptions::default(), false) {
            let first = poses.next(None).ok().flatten().and(poses.stamp());
            if let Some((_, unit)) = first {
                let times = Times::Trajectory {
                    poses: Box::new(poses),
                    pending: true,
                };
                return Ok((times, unit));
            }
        }
        let file = std::fs::File::open(path).map_err(|source| Error::Read {
            what: spec.what(),
            source,
        })?;
        let times = Times::Lines {
            lines: Box::new(std::io::BufReader::new(file)),
            line: String::new(),
            number: 0,
        };
        Ok((times, stamp_unit.unwrap_or(StampUnit::Seconds)))
    }

    /// The next time into `time`: false after the last.
    fn next(&mut self, name: &str, unit: StampUnit, time: &mut Time) -> Result<bool, Error> {
        time.text.clear();
        match self {
            Times::Trajectory { poses, pending } => {
                if !std::mem::take(pending) && poses.next(None)?.is_none() {
                    return Ok(false);
                }
                let (text, _) = poses.stamp().ok_or_else(|| {
                    Error::input(
                        Location::Arguments,
                        format!("{name}: a pose has no timestamp, and others do"),
                    )
                })?;
                time.text.extend_from_slice(text);
            }
            Times::Lines {
                lines,
                line,
                number,
            } => loop {
                line.clear();
                let read = lines.read_line(line).map_err(|source| Error::Read {
                    what: name.to_string(),
                    source,
                })?;
                if read == 0 {
                    return Ok(false);
                }
                *number += 1;
                let trimmed = line.trim();
                if trimmed.is_empty() || trimmed.starts_with('#') {
                    continue;
                }
                let first = trimmed
                    .split(|c: char| c.is_whitespace() || c == ',')
                    .next()
                    .unwrap_or("");
                if !first.parse::<f64>().is_ok_and(f64::is_finite) {
                    return Err(Error::input(
                        Location::Line(*number),
                        format!(
                            "{name}: '{first}' is not a timestamp: --at takes a trajectory, or a \
                             file of timestamps (one a line)"
                        ),
                    ));
                }
                time.text.extend_from_slice(first.as_bytes());
                break;
            },
            Times::Rate {
                first,
                rate,
                k,
                decimals,
            } => {
                let offset = *k as f64 / *rate;
                match push_plus_seconds(&mut time.text, first, unit, offset, *decimals, unit) {
                    Some(()) => {}
                    None => {
                        let s = seconds(first, unit).unwrap_or(f64::NAN) + offset;
                        time.text.extend_from_slice(shortest(s).as_bytes());
                    }
                }
                *k += 1;
            }
        }
        time.seconds = seconds(&time.text, unit)
            .filter(|s| s.is_finite())
            .ok_or_else(|| {
                Error::input(
                    Location::Arguments,
                    format!(
                        "{name}: the time '{}' is not a number to resample at",
                        String::from_utf8_lossy(&time.text)
                    ),
                )
            })?;
        Ok(true)
    }
}

/// The trajectory, read on as the times go: the two poses around the time, with their times.
struct Around {
    poses: Poses,
    name: String,
    /// The pose before (or at) the time, and the one after it.
    a: (f64, Pose),
    b: (f64, Pose),
    /// How many poses were read.
    read: usize,
    ended: bool,
    /// The first pose's timestamp as written, and its unit.
    first: Vec<u8>,
    unit: StampUnit,
}

impl Around {
    /// Reads the next pose into `b` (the old `b` into `a`): false at the end.
    fn step(&mut self, diag: &mut Diagnostics) -> Result<bool, Error> {
        let Some(at) = self.poses.next(Some(diag))? else {
            self.ended = true;
            return Ok(false);
        };
        let t = match self.poses.stamp() {
            None if self.read == 0 => {
                return Err(Error::usage(format!(
                    "{} has no timestamps to resample between",
                    self.name
                )))
            }
            Some((text, unit)) => {
                if self.read == 0 {
                    self.first.extend_from_slice(text);
                    self.unit = unit;
                }
                seconds(text, unit).filter(|t| t.is_finite())
            }
            None => None,
        }
        .ok_or_else(|| {
            Error::input(
                at,
                format!("{}: this pose has no timestamp to resample by", self.name),
            )
        })?;
        if self.read > 0 && t <= self.b.0 {
            return Err(Error::input(
                at,
                format!(
                    "{}: pose {} is not after the one before it: resampling needs increasing \
                     timestamps",
                    self.name,
                    self.read + 1
                ),
            ));
        }
        self.a = self.b;
        self.b = (t, *self.poses.pose());
        self.read += 1;
        Ok(true)
    }

    /// The pose at `time` (seconds, not before the first pose's), as evo interpolates: between the
    /// first pose at or after it and the one before; none past the last pose.
    fn at(&mut self, time: f64, diag: &mut Diagnostics) -> Result<Option<Pose>, Error> {
        while self.b.0 < time {
            if self.ended || !self.step(diag)? {
                return Ok(None);
            }
        }
        let ((t0, p0), (t1, p1)) = (self.a, self.b);
        let fraction = if t1 > t0 {
            (time - t0) / (t1 - t0)
        } else {
            0.0
        };
        Ok(Some(p0.interpolate(&p1, fraction.clamp(0.0, 1.0))))
    }
}

/// Refuses a `rate` that makes more than [`MOST_TIMES`] times from the timestamp `first` to `last`
/// (as written, in `unit`; of `name`, or of its first part where `whole` is false).
fn check_rate(
    rate: f64,
    (first, last): (&[u8], &[u8]),
    unit: StampUnit,
    whole: bool,
) -> Result<(), Error> {
    let span = between(first, last, unit);
    let count = (span * rate).floor() + 1.0;
    if count.is_nan() || count > MOST_TIMES as f64 {
        return Err(Error::usage(format!(
            "--rate {} makes {} times over the {}{} s of the trajectory; at most {MOST_TIMES}",
            shortest(rate),
            shortest(count),
            if whole { "" } else { "first " },
            shortest(span)
        )));
    }
    Ok(())
}

/// Refuses a `rate` that makes too many times over the trajectory `spec` opens, read through for
/// its first and last timestamps.
fn check_rate_of(spec: &ReadSpec, rate: f64) -> Result<(), Error> {
    let (_, Some(mut poses)) = Poses::open(spec, None, &FormOptions::default(), false)? else {
        return Ok(());
    };
    let (mut first, mut last, mut unit) = (None, Vec::new(), StampUnit::Seconds);
    while poses.next(None)?.is_some() {
        if let Some((text, u)) = poses.stamp() {
            first.get_or_insert_with(|| text.to_vec());
            last.clear();
            last.extend_from_slice(text);
            unit = u;
        }
    }
    match first {
        Some(first) => check_rate(rate, (&first, &last), unit, true),
        None => Ok(()),
    }
}

/// Runs `rot resample`.
pub fn run(args: &ResampleArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let spec = ReadSpec::of_file(args.file.clone(), args.input, args.stamp_unit, false)?;
    let name = spec.what();
    // Too high a rate is refused before anything is written: a file is read through for its span
    // first (standard input is checked as it is read).
    if let Some(rate) = args.rate.filter(|_| spec.rereadable()) {
        check_rate_of(&spec, rate)?;
    }
    super::compare::check_out("--out", args.write.out.as_deref())?;
    let (format, poses) = Poses::open(&spec, None, &FormOptions::default(), false)?;
    let too_few = |n: usize| {
        Error::input(
            Location::Arguments,
            format!("{name} has {n} pose: resampling needs two to go between"),
        )
    };
    let Some(poses) = poses else {
        return Err(too_few(0));
    };
    let form = poses.form();
    let mut around = Around {
        poses,
        name: name.clone(),
        a: (0.0, Pose::identity()),
        b: (0.0, Pose::identity()),
        read: 0,
        ended: false,
        first: Vec::new(),
        unit: StampUnit::Seconds,
    };
    if !around.step(diag)? {
        return Err(too_few(0));
    }
    let (first_text, unit, first_time) = (around.first.clone(), around.unit, around.b.0);
    if !around.step(diag)? {
        return Err(too_few(1));
    }
    let mut checked = 0;
    let (mut times, times_unit) = match (&args.at, args.rate) {
        (Some(path), _) => Times::of(path, args.stamp_unit)?,
        (None, Some(rate)) => (
            Times::Rate {
                first: first_text,
                rate,
                k: 0,
                decimals: decimals(1.0 / rate),
            },
            unit,
        ),
        (None, None) => return Err(Error::usage("give --at TIMES or --rate HZ")),
    };
    let times_name = args
        .at
        .as_ref()
        .map_or(String::new(), |p| p.display().to_string());
    let plan = output_plan(&args.write, None, false)?;
    // Another trajectory format (-o euroc) writes its own form of the poses.
    let out_form = plan
        .write
        .named_format()
        .and_then(Form::of_trajectory)
        .unwrap_or(form);
    let mut codec = Codec::new(form, vec![Output::Form(out_form)], &plan);
    let mut writer = plan
        .write
        .open_stamped(Some(times_unit), format, codec.items())?;
    let mut out = vec![0.0; codec.width()];
    let (mut count, mut before, mut after, mut last) = (0u64, 0u64, 0u64, f64::NEG_INFINITY);
    let mut time = Time {
        text: Vec::new(),
        seconds: 0.0,
    };
    let mut run = plan.run(diag, None);
    let walked = (|| -> Result<(), Error> {
        while times.next(&times_name, times_unit, &mut time)? {
            count += 1;
            if time.seconds < last {
                return Err(Error::input(
                    Location::Arguments,
                    format!(
                        "{times_name}: the time {} is before the one before it: the times are \
                         resampled at in order (sort them: sort -n)",
                        String::from_utf8_lossy(&time.text)
                    ),
                ));
            }
            last = time.seconds;
            if time.seconds < first_time {
                before += 1;
                continue;
            }
            let pose = around.at(time.seconds, run.diag)?;
            if let (Times::Rate { first, rate, .. }, Some((text, _))) =
                (&times, around.poses.stamp())
            {
                if around.read != checked && !spec.rereadable() {
                    check_rate(*rate, (first, text), unit, false)?;
                    checked = around.read;
                }
            }
            let Some(pose) = pose else {
                if matches!(times, Times::Rate { .. }) {
                    count -= 1; // evenly spaced times end with the trajectory
                    break;
                }
                after += 1;
                continue;
            };
            codec.write(&pose, f64::EPSILON, Location::Arguments, run.diag, &mut out)?;
            let record = Record {
                fields: Fields::None,
                stamp: Some((&time.text, times_unit)),
            };
            run.write(&record, &mut writer, Location::Arguments, Some(&out))?;
        }
        Ok(())
    })();
    run.end(Some(&mut writer), walked)?;
    if count == 0 {
        diag.note("there are no times to resample at: nothing is written")?;
    }
    if before + after > 0 {
        // The last pose's time, where the times ended before it was read.
        while !around.ended && around.step(diag)? {}
        diag.note(&format!(
            "{} of the {count} times are outside {name}'s ({} to {} s) and are left out: poses \
             are never extrapolated",
            before + after,
            shortest(first_time),
            shortest(around.b.0)
        ))?;
    }
    Ok(())
}
