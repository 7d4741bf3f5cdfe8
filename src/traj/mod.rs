//! Trajectories compared: two files of poses paired by time or by index ([`associate`]) and walked
//! pair by pair ([`paired`]), an estimate aligned to a reference (Umeyama 1991, as evo), the steps of
//! relative errors ([`relative`]) and the statistics of the errors ([`stats`]), all as evo defines
//! them.

pub mod associate;
pub mod paired;
pub mod plot;
pub mod relative;
pub mod stats;

use crate::cli::Relation;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormOptions};
use crate::io::stamp::StampUnit;
use crate::io::Format;
use crate::plan::{Holds, Input, ReadSpec, Source};
use crate::rotation::{from_radians, AngleUnit, Pose};
use crate::value::Value;

/// A trajectory read whole.
#[derive(Clone, Debug, Default)]
pub struct Trajectory {
    /// Where it came from, for messages ("gt.txt", "standard input").
    pub name: String,
    /// Its format.
    pub format: Option<Format>,
    /// The form its poses were read in.
    pub form: Option<Form>,
    /// How many poses it has.
    pub count: usize,
    /// How far its rotation matrices (of pose34 or 4×4 poses, as KITTI's) are from rotations, at
    /// most, in radians: 0 for other forms.
    pub matrix_error: f64,
    /// Its poses, in the order read (none where it was too long to hold: [`Reading::hold`]).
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
        self.count
    }

    /// Whether it has no poses.
    pub fn is_empty(&self) -> bool {
        self.count == 0
    }

    /// Whether its poses are held (else only their count and times).
    pub fn is_held(&self) -> bool {
        self.poses.len() == self.count
    }

    /// Lets go of its poses and timestamps as written.
    fn release(&mut self) {
        self.poses = Vec::new();
        self.stamp_text = Vec::new();
        self.stamp_ends = Vec::new();
    }

    /// The timestamp of pose `i` as written, and its unit.
    pub fn stamp_text(&self, i: usize) -> Option<(&[u8], StampUnit)> {
        let unit = self.stamp_unit?;
        let start = if i == 0 { 0 } else { self.stamp_ends[i - 1] };
        Some((&self.stamp_text[start..*self.stamp_ends.get(i)?], unit))
    }

    /// The unit of its timestamps as written.
    pub fn stamp_unit(&self) -> Option<StampUnit> {
        self.stamp_unit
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

/// The pose of `poses` (timestamps `stamps`, increasing) at `time`, between the two around it as
/// evo's `interpolate`: the first at or after it and the one before, the fraction of the time
/// between them clamped to [0, 1] (so a time outside gives the end pose).
pub fn pose_at_time(poses: &[Pose], stamps: &[f64], time: f64) -> Pose {
    if stamps.len() == 1 {
        return poses[0];
    }
    let (next, fraction) = bracket(stamps, time);
    poses[next - 1].interpolate(&poses[next], fraction)
}

/// Where `time` falls among two or more increasing `stamps`, as [`pose_at_time`] takes it: the
/// index of the first at or after it (at least 1, at most the last), and the fraction of the time
/// from the one before, clamped to [0, 1].
pub fn bracket(stamps: &[f64], time: f64) -> (usize, f64) {
    let next = stamps
        .partition_point(|&s| s < time)
        .clamp(1, stamps.len() - 1);
    let (t0, t1) = (stamps[next - 1], stamps[next]);
    let fraction = if t1 > t0 {
        (time - t0) / (t1 - t0)
    } else {
        0.0
    };
    (next, fraction.clamp(0.0, 1.0))
}

/// The time from the timestamp `a` to `b` (as written, in `unit`) in seconds: from their decimals
/// exactly (a double of 1.3·10⁹ s keeps only microseconds), else from their doubles where one is no
/// plain decimal.
pub fn between(a: &[u8], b: &[u8], unit: StampUnit) -> f64 {
    crate::io::stamp::seconds_between(a, b, unit).unwrap_or_else(|| {
        let s = |t: &[u8]| seconds(t, unit).unwrap_or(f64::NAN);
        s(b) - s(a)
    })
}

/// A timestamp as evo reads it: the decimal as a double, in seconds (nanoseconds divided by 1e9).
pub fn seconds(text: &[u8], unit: StampUnit) -> Option<f64> {
    let x: f64 = std::str::from_utf8(text).ok()?.trim().parse().ok()?;
    Some(match unit {
        StampUnit::Seconds => x,
        StampUnit::Nanoseconds => x / 1e9,
    })
}

/// How a trajectory is read by [`read`].
#[derive(Clone, Copy, Debug)]
pub struct Reading {
    /// Keep its poses and timestamps as written where it has no more poses than this (else only
    /// their count and times in seconds: what pairing needs).
    pub hold: usize,
    /// It is one of two inputs, whose messages name it.
    pub named: bool,
}

/// Reads the trajectory `spec` opens as `how` says, every record checked: poses in the form its
/// format or names say (or `from`), with `options`; a bad record ends the run. Its warnings go to
/// `diag` (none where it is read again).
pub fn read(
    spec: &ReadSpec,
    from: Option<Form>,
    options: &FormOptions,
    how: Reading,
    mut diag: Option<&mut Diagnostics>,
) -> Result<Trajectory, Error> {
    let (format, poses) = Poses::open(spec, from, options, how.named)?;
    let mut t = Trajectory {
        name: spec.what(),
        format: Some(format),
        ..Trajectory::default()
    };
    let Some(mut poses) = poses else {
        return Ok(t); // an empty input
    };
    t.form = Some(poses.form);
    let matrices = matches!(poses.form, Form::Pose | Form::Pose34);
    let mut stamps: Vec<f64> = Vec::new();
    let mut missing: Option<Location> = None;
    while let Some(at) = poses.next(diag.as_deref_mut())? {
        match poses.stamp() {
            Some((text, unit)) => {
                let s = seconds(text, unit)
                    .filter(|s| s.is_finite())
                    .ok_or_else(|| {
                        Error::input(
                            at,
                            format!(
                                "the timestamp '{}' is not a number",
                                String::from_utf8_lossy(text)
                            ),
                        )
                    })?;
                stamps.push(s);
                if t.count < how.hold {
                    t.stamp_text.extend_from_slice(text);
                    t.stamp_ends.push(t.stamp_text.len());
                }
                t.stamp_unit = Some(unit);
            }
            None => {
                missing.get_or_insert(at);
            }
        }
        if matrices {
            t.matrix_error = t.matrix_error.max(poses.error);
        }
        if t.count < how.hold {
            t.poses.push(*poses.pose());
        } else if t.count == how.hold {
            t.release();
        }
        t.count += 1;
    }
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

/// The poses of a trajectory input, read one at a time.
pub struct Poses {
    input: Input,
    form: Form,
    options: FormOptions,
    /// The name its messages give it, where they give one.
    name: Option<&'static str>,
    values: Vec<Value>,
    pose: Pose,
    /// The input's own error of the pose read last, in radians of rotation.
    error: f64,
    ended: bool,
}

impl Poses {
    /// Opens the trajectory `spec` names (one of two inputs, whose messages name it, where
    /// `named`): its format, and its poses (none where it is empty).
    pub fn open(
        spec: &ReadSpec,
        from: Option<Form>,
        options: &FormOptions,
        named: bool,
    ) -> Result<(Format, Option<Poses>), Error> {
        let input = match spec.open(Source::Stream, Holds::given(from)) {
            Err(Error::Usage(m)) if named && m == crate::plan::NO_FORM => {
                return Err(Error::usage(format!(
                    "{}: neither its lines nor its name say its format: give it with -i (tum, \
                     kitti, euroc, csv, json; -i euroc,tum for each its own)",
                    spec.what()
                )))
            }
            opened => opened?,
        };
        let format = input.format;
        let Some(form) = input.form else {
            return Ok((format, None));
        };
        if !form.is_pose() {
            return Err(Error::usage(format!(
                "{} holds rotations ({form}), not poses: trajectories are compared as poses (a \
                 TUM, KITTI or EuRoC file, or CSV or JSON of a pose form: {})",
                spec.what(),
                crate::form::layout::pose_forms()
            )));
        }
        let poses = Poses {
            input,
            form,
            options: *options,
            name: named.then(|| Location::intern(&spec.what())),
            values: Vec::with_capacity(16),
            pose: Pose::identity(),
            error: 0.0,
            ended: false,
        };
        Ok((format, Some(poses)))
    }

    /// Goes to the next record: its location, or none at the end.
    fn advance(&mut self) -> Result<Option<Location>, Error> {
        let name = self.name;
        let place = |at: Location| match (at, name) {
            (Location::Line(n), Some(name)) => Location::Of(n, name),
            (at, _) => at,
        };
        let at = self
            .input
            .reader
            .next_record(&mut ())
            .map_err(|e| e.relocated(place))?;
        Ok(at.map(place))
    }

    /// Goes past the next pose without reading it (where it was read before): false at the end.
    pub fn skip(&mut self) -> Result<bool, Error> {
        let more = self.advance()?.is_some();
        self.ended = !more;
        Ok(more)
    }

    /// Reads the next pose, its warnings given to `diag` (none where it was read before): its
    /// location, or none at the end.
    pub fn next(&mut self, mut diag: Option<&mut Diagnostics>) -> Result<Option<Location>, Error> {
        let Some(at) = self.advance()? else {
            self.ended = true;
            return Ok(None);
        };
        let reader = &mut self.input.reader;
        reader.values(&mut self.values).map_err(|e| e.at(at))?;
        while let Some(w) = reader.warning() {
            if let Some(diag) = diag.as_deref_mut() {
                diag.warn(at, w)?;
            }
        }
        let mut read = self
            .form
            .read(&self.values, &self.options)
            .map_err(|e| crate::codec::form_error(e, at))?;
        if let Some(diag) = diag {
            diag.warn_if(at, read.warning.take())?;
        }
        self.pose = read.pose;
        self.error = read.error;
        Ok(Some(at))
    }

    /// The pose read last.
    pub fn pose(&self) -> &Pose {
        &self.pose
    }

    /// The timestamp of the record read last, as written, and its unit (none after the end).
    pub fn stamp(&self) -> Option<(&[u8], StampUnit)> {
        if self.ended {
            return None;
        }
        self.input.reader.record().stamp
    }

    /// The form of its poses.
    pub fn form(&self) -> Form {
        self.form
    }
}
