//! Reading values in one form into poses and writing poses in others, record by record: the step
//! that `convert`, `invert` and `compose` share, with the sign policy of the stream (which carries
//! the last quaternion from record to record).

use crate::cli::SignPolicy;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormError, FormOptions, Kind, Output, Read};
use crate::io::{Item, Reader, Source};
use crate::parallel::{self, Threads};
use crate::plan::{Input, Plan};
use crate::rotation::{Pose, QuatSign};
use crate::value::Value;

/// Reads the poses of `input` and writes `op` of each in the outputs of `codec`, with the error of
/// the input and of `op` itself (`op_error`, in radians): the loop of `convert`, `invert` and
/// `compose`, on the plan's threads unless the codec carries state from record to record.
pub fn map_poses(
    plan: &Plan,
    input: &mut Input,
    codec: Codec,
    diag: &mut Diagnostics,
    op_error: f64,
    op: impl Fn(Pose) -> Pose + Sync,
) -> Result<(), Error> {
    let (mut writer, note) = plan.writer(Some(input), codec.items(), false)?;
    let mut run = plan.run(diag, note);
    run.notes
        .extend(no_translation(codec.from, &codec.to, input));
    let width = codec.width();
    let threads = match codec.carries_state() {
        true => Threads::new(1, None),
        false => Threads {
            regular: input.regular,
            ..plan.threads
        },
    };
    let (codec, op) = (&codec, &op);
    parallel::map(
        &mut run,
        &mut input.reader,
        &mut writer,
        width,
        threads,
        || {
            let mut codec = codec.clone();
            move |values: &[Value], at, diag: &mut Diagnostics, results: &mut [f64]| {
                let (pose, error) = codec.read(values, at, diag)?;
                codec.write(&op(pose), error + op_error, at, diag, results)
            }
        },
    )
}

/// The warning a run deserves where a stream of rotations is written as poses: their translation
/// is zero, which a file with positions under other names than rot's did not mean.
fn no_translation(from: Form, to: &[Output], input: &Input) -> Option<String> {
    if from.is_pose()
        || !to.iter().any(Output::is_pose)
        || matches!(input.reader, Reader::Values(_))
    {
        return None;
    }
    let position = |name: &[u8]| {
        let name: Vec<u8> = name
            .iter()
            .filter(|b| !matches!(b, b'_' | b'.'))
            .map(u8::to_ascii_lowercase)
            .collect();
        let stem = name
            .strip_suffix(b"x")
            .or_else(|| name.strip_suffix(b"y"))
            .or_else(|| name.strip_suffix(b"z"));
        let csv = stem.is_some_and(|s| [&b""[..], b"p", b"pos", b"position"].contains(&s));
        csv || [&b"position"[..], b"translation", b"pos"].contains(&&name[..])
    };
    let hint = match input.reader.source() {
        Source::Csv { names, .. } => {
            let unread: Vec<&str> = names
                .iter()
                .filter(|n| position(n.as_bytes()))
                .map(String::as_str)
                .collect();
            match unread.len() {
                0 => String::new(),
                _ => format!(
                    "; the columns {} are not read as it: a translation's columns are {}",
                    unread.join(","),
                    if from.is_planar() {
                        "x,y with theta (pose2), or with a pose2-matrix's last row p31,p32,p33"
                    } else {
                        "tx,ty,tz"
                    }
                ),
            }
        }
        Source::Json(Some(object)) => match object.keys().find(|k| position(k)) {
            Some(key) => format!(
                "; the member \"{}\" is not read as it: a pose is read from the key of a pose form ({})",
                String::from_utf8_lossy(key),
                crate::form::layout::pose_keys()
            ),
            None => String::new(),
        },
        _ => String::new(),
    };
    Some(format!(
        "the input holds rotations ({from}), not poses: the poses written have a zero translation{hint}"
    ))
}

/// Reads one form and writes others.
#[derive(Clone)]
pub struct Codec {
    from: Form,
    to: Vec<Output>,
    options: FormOptions,
    sign: SignPolicy,
    previous: Option<[f64; 4]>,
    /// With `--euler-continuity`: the Euler angles each output wrote last (none before the first).
    angles: Option<Vec<Option<[f64; 3]>>>,
}

/// A form's error as the error of the record at `at`.
pub fn form_error(e: FormError, at: Location) -> Error {
    Error::record(at, e.kind(), e)
}

impl Codec {
    /// Reads `from`, writes `to`, with the options, sign policy and Euler continuity of `plan`.
    pub fn new(from: Form, to: Vec<Output>, plan: &Plan) -> Codec {
        let angles = plan.euler_continuity.then(|| vec![None; to.len()]);
        // The sign of the quaternions written, which only `continuous` changes from record to record.
        let quat_sign = match plan.sign {
            SignPolicy::Keep if matches!(from.kind(), Kind::Quat | Kind::Tq) => QuatSign::Keep,
            _ => QuatSign::Positive,
        };
        Codec {
            from,
            to,
            options: FormOptions {
                quat_sign,
                ..plan.options
            },
            sign: plan.sign,
            previous: None,
            angles,
        }
    }

    /// Whether what a record gives depends on the records before it: the sign of a quaternion
    /// near the last (`--quat-sign continuous`), Euler angles near the last (`--euler-continuity`).
    pub fn carries_state(&self) -> bool {
        self.sign == SignPolicy::Continuous || self.angles.is_some()
    }

    /// Refuses an `--angle-order` that neither the form read nor those written take.
    pub fn check_angle_order_used(&self, plan: &Plan) -> Result<(), Error> {
        let outputs = self.to.iter().filter_map(|o| match o {
            Output::Form(f) => Some(*f),
            _ => None,
        });
        plan.check_angle_order_used(&outputs.chain([self.from]).collect::<Vec<_>>())
    }

    /// The items the outputs are written as.
    pub fn items(&self) -> Vec<Item> {
        self.to.iter().map(|o| *o.item()).collect()
    }

    /// How many values the outputs have, together.
    pub fn width(&self) -> usize {
        self.to.iter().map(|o| o.item().len()).sum()
    }

    /// The pose of one record's values (a rotation form: with no translation) and the input's own
    /// error (in radians of rotation), its warning reported.
    #[inline(always)]
    pub fn read(
        &self,
        values: &[Value],
        at: Location,
        diag: &mut Diagnostics,
    ) -> Result<(Pose, f64), Error> {
        let Read {
            pose,
            error,
            warning,
        } = self
            .from
            .read(values, &self.options)
            .map_err(|e| form_error(e, at))?;
        diag.warn_if(at, warning)?;
        Ok((pose, error))
    }

    /// Refuses to write a pose in a rotation form, which would drop its translation, unless
    /// `rotation_only` says so; `poses` is whether the results are poses.
    pub fn check_rotation_only(&self, poses: bool, rotation_only: bool) -> Result<(), Error> {
        let dropped = self.to.iter().find(|o| !o.is_pose());
        match dropped {
            Some(output) if poses && !rotation_only => Err(Error::usage(format!(
                "{} holds only the rotation of a pose; add --rotation-only to drop the translation, or write a pose form ({})",
                output.item().label,
                crate::form::layout::pose_forms()
            ))),
            _ => Ok(()),
        }
    }

    /// Writes the outputs of `pose` into `results`; `input_error` is the input's own error, which
    /// gimbal lock amplifies.
    #[inline(always)]
    pub fn write(
        &mut self,
        pose: &Pose,
        input_error: f64,
        at: Location,
        diag: &mut Diagnostics,
        results: &mut [f64],
    ) -> Result<(), Error> {
        let rotation = &pose.rotation;
        if let Some(q) = self.previous {
            self.options.quat_sign = QuatSign::Near(q); // continuous
        }
        let options = &self.options;
        let mut offset = 0;
        for (i, output) in self.to.iter().enumerate() {
            let out = &mut results[offset..];
            match output {
                Output::Form(form) => {
                    let n = form.value_count();
                    let warning = form
                        .write(pose, input_error, options, &mut out[..n])
                        .map_err(|e| form_error(e, at))?;
                    diag.warn_if(at, warning)?;
                    if let Some(angles) = &mut self.angles {
                        // A planar angle (of angle and pose2) unwraps alone.
                        if let Some(k) = form.planar_angle() {
                            let now = out[k];
                            let near = angles[i].map_or(now, |[last, ..]| {
                                crate::rotation::unwrapped(now, last, options.unit)
                            });
                            out[k] = near;
                            angles[i] = Some([near, 0.0, 0.0]);
                        }
                        if let Some(seq) = form.sequence() {
                            let at = if form.is_pose() { 3 } else { 0 };
                            let slots = &mut out[at..at + 3];
                            let middle = match form.angle_order() {
                                Some(order) => order.places(seq).map_or(1, |p| p[1].0),
                                None => 1,
                            };
                            let now = [slots[0], slots[1], slots[2]];
                            let near = match angles[i] {
                                None => now,
                                Some(last) => seq.nearest(now, last, middle, options.unit),
                            };
                            slots.copy_from_slice(&near);
                            angles[i] = Some(near);
                        }
                    }
                    offset += n;
                }
                Output::QuatLeft | Output::QuatRight => {
                    let m = if *output == Output::QuatLeft {
                        rotation.quat_left()
                    } else {
                        rotation.quat_right()
                    };
                    out[..16].copy_from_slice(m.as_flattened());
                    offset += 16;
                }
            }
        }
        if self.sign == SignPolicy::Continuous {
            self.previous = Some(rotation.to_quat(options.quat_sign));
        }
        Ok(())
    }
}
