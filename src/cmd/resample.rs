//! `rot resample FILE --at TIMES | --rate HZ`: a trajectory's poses at other times, each between
//! the two poses around it (slerp of the rotation, linear translation, as evo interpolates), never
//! extrapolated.

use super::compare::output_plan;
use crate::cli::ResampleArgs;
use crate::codec::Codec;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{FormOptions, Output};
use crate::format::shortest;
use crate::io::stamp::StampUnit;
use crate::io::{Fields, Record};
use crate::plan::ReadSpec;
use crate::rotation::Pose;
use crate::stream;
use crate::traj::{load, pose_at_time, Trajectory};
use std::path::Path;

/// The times to resample at: each as written, with its unit, and in seconds.
struct Times {
    text: Vec<String>,
    unit: StampUnit,
    seconds: Vec<f64>,
}

/// The times of `path`: a trajectory's, or the first number of each line of a file of timestamps.
fn times_of(path: &Path, stamp_unit: Option<StampUnit>) -> Result<Times, Error> {
    let spec = ReadSpec::of_file(path.to_path_buf(), None, stamp_unit, false)?;
    let name = spec.what();
    if let Ok(t) = load(
        &spec,
        None,
        &FormOptions::default(),
        &mut Diagnostics::silent(),
    ) {
        if let (Some(seconds), Some(unit)) = (&t.stamps, t.stamp_unit()) {
            let text = (0..t.len())
                .map(|i| String::from_utf8_lossy(t.stamp_text(i).expect("stamped").0).into_owned())
                .collect();
            return Ok(Times {
                text,
                unit,
                seconds: seconds.clone(),
            });
        }
    }
    let content = std::fs::read_to_string(path).map_err(|source| Error::Read {
        what: name.clone(),
        source,
    })?;
    let mut times = Times {
        text: Vec::new(),
        unit: stamp_unit.unwrap_or(StampUnit::Seconds),
        seconds: Vec::new(),
    };
    for (n, line) in content.lines().enumerate() {
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        let first = line
            .split(|c: char| c.is_whitespace() || c == ',')
            .next()
            .unwrap_or("");
        let Ok(x) = first.parse::<f64>() else {
            return Err(Error::input(
                Location::Line(n as u64 + 1),
                format!("{name}: '{first}' is not a timestamp: --at takes a trajectory, or a file of timestamps (one a line)"),
            ));
        };
        times.text.push(first.to_string());
        times.seconds.push(match times.unit {
            StampUnit::Seconds => x,
            StampUnit::Nanoseconds => x / 1e9,
        });
    }
    Ok(times)
}

/// The most times `--rate` may make.
const MOST_TIMES: f64 = 1e8;

/// Evenly spaced times from the first pose's to the last's, `rate` a second: each written as the
/// first pose's timestamp plus k/rate seconds, exactly (the first is the first pose's as written).
fn times_at_rate(t: &Trajectory, stamps: &[f64], rate: f64) -> Result<Times, Error> {
    let (first, last) = (stamps[0], stamps[stamps.len() - 1]);
    let count = ((last - first) * rate).floor() + 1.0;
    let (first_text, unit) = t.stamp_text(0).expect("stamped");
    if count.is_nan() || count > MOST_TIMES {
        let (last_text, _) = t.stamp_text(t.len() - 1).expect("stamped");
        let span =
            crate::io::stamp::seconds_between(first_text, last_text, unit).unwrap_or(last - first);
        return Err(Error::usage(format!(
            "--rate {} makes {} times over the {} s of the trajectory; at most {}",
            shortest(rate),
            shortest(count),
            shortest(span),
            shortest(MOST_TIMES)
        )));
    }
    let mut times = Times {
        text: Vec::new(),
        unit,
        seconds: Vec::new(),
    };
    for k in 0..count as u64 {
        let offset = k as f64 / rate;
        let s = first + offset;
        if s > last {
            break;
        }
        times.text.push(match k {
            0 => String::from_utf8_lossy(first_text).into_owned(),
            _ => crate::io::stamp::plus_seconds(first_text, unit, offset)
                .unwrap_or_else(|| shortest(s)),
        });
        times.seconds.push(s);
    }
    Ok(times)
}

/// The pose of `t` at time `time`; none outside its time span.
fn pose_at(t: &Trajectory, stamps: &[f64], time: f64) -> Option<Pose> {
    let inside = stamps[0] <= time && time <= stamps[stamps.len() - 1];
    inside.then(|| pose_at_time(&t.poses, stamps, time))
}

/// Runs `rot resample`.
pub fn run(args: &ResampleArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let spec = ReadSpec::of_file(args.file.clone(), args.input, args.stamp_unit, false)?;
    let t = load(&spec, None, &FormOptions::default(), diag)?;
    let name = t.name.clone();
    let Some(stamps) = t.stamps.clone() else {
        return Err(Error::usage(format!(
            "{name} has no timestamps to resample between"
        )));
    };
    if t.len() < 2 {
        return Err(Error::input(
            Location::Arguments,
            format!(
                "{name} has {} pose: resampling needs two to go between",
                t.len()
            ),
        ));
    }
    if let Some(i) = stamps.windows(2).position(|w| w[1] <= w[0]) {
        return Err(Error::input(
            Location::Arguments,
            format!("{name}: pose {} is not after the one before it: resampling needs increasing timestamps", i + 2),
        ));
    }
    let times = match (&args.at, args.rate) {
        (Some(path), _) => times_of(path, args.stamp_unit)?,
        (None, Some(rate)) if rate > 0.0 => times_at_rate(&t, &stamps, rate)?,
        _ => {
            return Err(Error::usage(
                "--rate is a number of poses a second, above 0",
            ))
        }
    };
    let format = t.format.expect("read");
    let form = t.form.expect("poses");
    let plan = output_plan(&args.write, None)?;
    let poses: Vec<(usize, Pose)> = times
        .seconds
        .iter()
        .enumerate()
        .filter_map(|(i, &s)| pose_at(&t, &stamps, s).map(|p| (i, p)))
        .collect();
    if times.seconds.is_empty() {
        diag.note("there are no times to resample at: nothing is written")?;
    }
    let outside = times.seconds.len() - poses.len();
    if outside > 0 {
        diag.note(&format!(
            "{outside} of the {} times are outside {name}'s ({} to {} s) and are left out: poses are never extrapolated",
            times.seconds.len(),
            shortest(stamps[0]),
            shortest(stamps[stamps.len() - 1])
        ))?;
    }
    // Another trajectory format (-o euroc) writes its own form of the poses.
    let out_form = plan
        .write
        .named_format()
        .and_then(crate::form::Form::of_trajectory)
        .unwrap_or(form);
    let mut codec = Codec::new(form, vec![Output::Form(out_form)], plan.options, plan.sign);
    let mut writer = plan
        .write
        .open_stamped(Some(times.unit), format, codec.items())?;
    let mut run = plan.run(diag, None);
    let record = |k: u64| Record {
        fields: Fields::None,
        stamp: Some((times.text[poses[k as usize].0].as_bytes(), times.unit)),
    };
    stream::emit(
        &mut run,
        &mut writer,
        poses.len() as u64,
        codec.width(),
        record,
        |k, diag, out| {
            codec.write(
                &poses[k as usize].1,
                f64::EPSILON,
                Location::Arguments,
                diag,
                out,
            )
        },
    )
}
