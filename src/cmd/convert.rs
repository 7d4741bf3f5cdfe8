//! `rot convert`: from one form to others, for values on the command line or a stream; and the
//! reading and writing of rotations that `invert` and `compose` share with it.

use super::stream::{self, Input, Records};
use crate::cli::{ConvertArgs, RotationArgs, SignPolicy, StreamArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormError, FormName, FormOptions, OutputName};
use crate::io::{Item, Shape};
use crate::rotation::{from_radians, AngleUnit, EulerSequence, Pose, QuatSign, Warning};
use crate::value::Value;

/// What one output of a rotation is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Output {
    /// A form.
    Form(Form),
    /// q⁺ (§3.3.4).
    QuatLeft,
    /// q⊕ (§3.3.4).
    QuatRight,
}

const QUAT_LEFT: Item = Item {
    label: "quat-left",
    key: "quat_left",
    columns: &[
        "ql11", "ql12", "ql13", "ql14", "ql21", "ql22", "ql23", "ql24", "ql31", "ql32", "ql33",
        "ql34", "ql41", "ql42", "ql43", "ql44",
    ],
    names: &[
        "ql11", "ql12", "ql13", "ql14", "ql21", "ql22", "ql23", "ql24", "ql31", "ql32", "ql33",
        "ql34", "ql41", "ql42", "ql43", "ql44",
    ],
    shape: Shape::Rows(4),
};

const QUAT_RIGHT: Item = Item {
    label: "quat-right",
    key: "quat_right",
    columns: &[
        "qr11", "qr12", "qr13", "qr14", "qr21", "qr22", "qr23", "qr24", "qr31", "qr32", "qr33",
        "qr34", "qr41", "qr42", "qr43", "qr44",
    ],
    names: &[
        "qr11", "qr12", "qr13", "qr14", "qr21", "qr22", "qr23", "qr24", "qr31", "qr32", "qr33",
        "qr34", "qr41", "qr42", "qr43", "qr44",
    ],
    shape: Shape::Rows(4),
};

impl Output {
    fn item(&self, scalar_last: bool) -> Item {
        match self {
            Output::Form(f) => Item::of(*f, scalar_last),
            Output::QuatLeft => QUAT_LEFT,
            Output::QuatRight => QUAT_RIGHT,
        }
    }
}

/// The options of forms, from the command line.
pub(super) fn form_options(r: &RotationArgs) -> FormOptions {
    FormOptions {
        unit: if r.degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
        scalar_last: r.scalar_last,
        tolerance: r.tolerance,
        gimbal_tolerance: r.gimbal_tolerance,
        quat_sign: QuatSign::Positive,
    }
}

/// The form read, and whether its quaternions are scalar-last: `from`, or the poses of a trajectory
/// input (which imply their form); `default` where neither says.
pub(super) fn input_form(
    from: Option<FormName>,
    stream: &StreamArgs,
    from_stream: bool,
    r: &RotationArgs,
    default: Option<Form>,
) -> Result<(Form, bool), Error> {
    let format = stream::input_format(stream, from_stream);
    match (format.trajectory_form(), from) {
        (Some(form), None) => Ok(form),
        (Some((form, _)), Some(_)) => Err(Error::Usage(format!(
            "{} input holds {form} poses; drop --from",
            format.name()
        ))),
        (None, Some(name)) => Ok((name.resolve(r.seq), r.scalar_last)),
        (None, None) => default.map(|f| (f, r.scalar_last)).ok_or_else(|| {
            Error::Usage(
                "--from FORM is needed (or a trajectory input: -i tum, kitti or euroc)".to_string(),
            )
        }),
    }
}

/// The outputs, whether their quaternions are scalar-last, and whether `--to all` was asked for: the
/// poses of a trajectory output format, else `to`, else the poses of a trajectory input (as the file
/// has them), else `default`.
pub(super) fn output_forms(
    to: &[OutputName],
    stream: &StreamArgs,
    from_stream: bool,
    r: &RotationArgs,
    default: &[OutputName],
) -> Result<(Vec<Output>, bool, bool), Error> {
    let named = stream::output_format(stream);
    if let Some((format, (form, scalar_last))) =
        named.and_then(|f| f.trajectory_form().map(|t| (f, t)))
    {
        if !to.is_empty() {
            return Err(Error::Usage(format!(
                "{} output holds {form} poses; drop --to",
                format.name()
            )));
        }
        return Ok((vec![Output::Form(form)], scalar_last, false));
    }
    if to.is_empty() {
        let input = stream::input_format(stream, from_stream).trajectory_form();
        if let Some((form, scalar_last)) = input {
            return Ok((vec![Output::Form(form)], scalar_last, false));
        }
    }
    let names = if to.is_empty() { default } else { to };
    if names.is_empty() {
        return Err(Error::Usage(
            "--to FORM is needed (or a trajectory output: -o tum, kitti or euroc)".to_string(),
        ));
    }
    let (outputs, all) = outputs(names, r.seq);
    Ok((outputs, r.scalar_last, all))
}

/// Reads rotations or poses in one form and writes them in others, with the sign policy of the stream.
pub(super) struct Converter {
    from: Form,
    to: Vec<Output>,
    /// How input values are read: as `options`, but for where a quaternion's scalar is.
    input_options: FormOptions,
    options: FormOptions,
    sign: SignPolicy,
    previous: Option<[f64; 4]>,
}

impl Converter {
    /// Reads `from` (scalar-last as `from.1` says) and writes `to` (as `to.1` says).
    pub(super) fn new(
        (from, input_scalar_last): (Form, bool),
        (to, scalar_last): (Vec<Output>, bool),
        r: &RotationArgs,
        sign: SignPolicy,
    ) -> Converter {
        let options = FormOptions {
            scalar_last,
            ..form_options(r)
        };
        Converter {
            from,
            to,
            input_options: FormOptions {
                scalar_last: input_scalar_last,
                ..options
            },
            options,
            sign,
            previous: None,
        }
    }

    /// The items the outputs are written as.
    pub(super) fn items(&self) -> Vec<Item> {
        self.to
            .iter()
            .map(|o| o.item(self.options.scalar_last))
            .collect()
    }

    /// The item of the input rotations.
    pub(super) fn input(&self) -> Item {
        Item::of(self.from, self.input_options.scalar_last)
    }

    /// The pose of one record's values (a rotation form: with no translation), its warning reported.
    #[inline(always)]
    pub(super) fn read(
        &self,
        values: &[Value],
        at: Location,
        diag: &mut Diagnostics,
    ) -> Result<Pose, Error> {
        let (pose, warning) = self
            .from
            .read(values, &self.input_options)
            .map_err(|e| record_error(e, at))?;
        warn(diag, at, warning)?;
        Ok(pose)
    }

    /// Refuses to write a pose in a rotation form, which would drop its translation, unless
    /// `rotation_only` says so; `poses` is whether the results are poses.
    pub(super) fn check_rotation_only(
        &self,
        poses: bool,
        rotation_only: bool,
    ) -> Result<(), Error> {
        let dropped = self.to.iter().find_map(|o| match o {
            Output::Form(f) if f.is_pose() => None,
            Output::Form(f) => Some(f.to_string()),
            Output::QuatLeft => Some("quat-left".to_string()),
            Output::QuatRight => Some("quat-right".to_string()),
        });
        match dropped {
            Some(form) if poses && !rotation_only => Err(Error::Usage(format!(
                "{form} holds only the rotation of a pose; add --rotation-only to drop the translation, or write a pose form (pose, pose34, tq, t-euler)"
            ))),
            _ => Ok(()),
        }
    }

    /// Writes the outputs of `pose` into `results`.
    #[inline(always)]
    pub(super) fn write(
        &mut self,
        pose: &Pose,
        at: Location,
        diag: &mut Diagnostics,
        results: &mut [f64],
    ) -> Result<(), Error> {
        let rotation = &pose.rotation;
        let mut options = self.options;
        options.quat_sign = match (self.sign, self.previous) {
            (SignPolicy::Positive, _) | (SignPolicy::Continuous, None) => QuatSign::Positive,
            (SignPolicy::Continuous, Some(q)) => QuatSign::Near(q),
            (SignPolicy::Keep, _) if matches!(self.from, Form::Quat | Form::Tq) => QuatSign::Keep,
            (SignPolicy::Keep, _) => QuatSign::Positive,
        };
        let mut offset = 0;
        for output in &self.to {
            let out = &mut results[offset..];
            match output {
                Output::Form(form) => {
                    let n = form.value_count();
                    warn(diag, at, form.write(pose, &options, &mut out[..n]))?;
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

pub(super) fn warn(
    diag: &mut Diagnostics,
    at: Location,
    warning: Option<Warning>,
) -> Result<(), Error> {
    warning.map_or(Ok(()), |w| diag.warn(at, w))
}

/// A form's error as the error of the record at `at`.
pub(super) fn record_error(e: FormError, at: Location) -> Error {
    let kind = match e {
        FormError::Count { .. } => "wrong number of values",
        FormError::Unit { .. } => "bad value",
        FormError::Rotation(_) => "not a rotation",
        FormError::LastRow(_) => "not a pose",
    };
    Error::Input {
        at,
        kind,
        message: e.to_string(),
    }
}

/// The outputs `--to` names, `euler` taking `seq`; `all` is told apart.
pub(super) fn outputs(names: &[OutputName], seq: EulerSequence) -> (Vec<Output>, bool) {
    let all = names.contains(&OutputName::All);
    let outputs = names
        .iter()
        .filter_map(|n| match n {
            OutputName::Form(f) => Some(Output::Form(f.resolve(seq))),
            OutputName::QuatLeft => Some(Output::QuatLeft),
            OutputName::QuatRight => Some(Output::QuatRight),
            OutputName::All => None,
        })
        .collect();
    (outputs, all)
}

/// Runs `rot convert`.
pub fn run(args: &ConvertArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let r = &args.rotation;
    let from_stream = args.values.is_empty();
    let from = input_form(args.from, &args.stream, from_stream, r, None)?;
    let (to, scalar_last, all) = output_forms(&args.to, &args.stream, from_stream, r, &[])?;
    let converter = Converter::new(from, (to, scalar_last), r, args.stream.quat_sign);
    if all {
        return everything(args, &converter, from.0, diag);
    }
    converter.check_rotation_only(from.0.is_pose(), args.rotation_only)?;
    map(
        converter,
        &args.values,
        &args.stream,
        r.precision,
        diag,
        |r| r,
    )
}

/// Reads the rotations of `values` (or of the stream, where there are none), and writes `op` of each:
/// the loop of `convert` and `invert`.
pub(super) fn map(
    mut converter: Converter,
    values: &[String],
    stream: &StreamArgs,
    precision: Option<u8>,
    diag: &mut Diagnostics,
    op: impl Fn(Pose) -> Pose,
) -> Result<(), Error> {
    let input = Input::values_or_stream(values);
    let records = Records::open(
        stream,
        input,
        converter.input(),
        converter.items(),
        precision,
    )?;
    stream::run(
        records,
        stream.on_error,
        diag,
        |values, at, diag, results| {
            let pose = converter.read(values, at, diag)?;
            converter.write(&op(pose), at, diag, results)
        },
    )
}

/// `--to all`: every form of one rotation, labelled, for a person.
fn everything(
    args: &ConvertArgs,
    converter: &Converter,
    from: Form,
    diag: &mut Diagnostics,
) -> Result<(), Error> {
    if args.values.is_empty() || args.to.len() > 1 {
        return Err(Error::Usage(
            "--to all shows one rotation given as VALUES, and goes with no other --to form"
                .to_string(),
        ));
    }
    let at = Location::Arguments;
    let values = super::stream::parse_arguments(&args.values)?;
    let pose = converter.read(&values, at, diag)?;
    let rotation = pose.rotation;
    let r = &args.rotation;
    let mut numbers = crate::format::NumberFormat::new(r.precision.map(usize::from));
    let mut line = |label: &str, values: &[f64]| {
        let mut text = format!("{label:<22}").into_bytes();
        for (i, &x) in values.iter().enumerate() {
            if i > 0 {
                text.push(b' ');
            }
            numbers.write(&mut text, x);
        }
        String::from_utf8(text).expect("numbers are ASCII")
    };
    let mut out = Vec::new();
    if from.is_pose() {
        out.push(line("translation", &pose.translation));
    }
    let m = rotation.to_matrix();
    out.push(line("matrix", &m[0]));
    out.push(line("", &m[1]));
    out.push(line("", &m[2]));
    let [w, x, y, z] = rotation.to_quat(QuatSign::Positive);
    out.push(line("quat (w x y z)", &[w, x, y, z]));
    out.push(line("quat (x y z w)", &[x, y, z, w]));
    let (axis, angle) = rotation.to_axis_angle(AngleUnit::Radians);
    out.push(line("axis", &axis));
    out.push(line(
        "angle (rad, deg)",
        &[angle, from_radians(angle, AngleUnit::Degrees)],
    ));
    out.push(line(
        "rotvec (rad)",
        &rotation.to_rotvec(AngleUnit::Radians),
    ));
    for seq in
        std::iter::once(EulerSequence::ZYX).chain((r.seq != EulerSequence::ZYX).then_some(r.seq))
    {
        let e = rotation.to_euler(seq, AngleUnit::Degrees);
        out.push(line(&format!("euler {seq} (deg)"), &e.angles));
        out.push(line(
            &format!("euler {seq} (rad)"),
            &rotation.to_euler(seq, AngleUnit::Radians).angles,
        ));
        warn(diag, at, e.warning(r.gimbal_tolerance))?;
    }
    let mut text = out.join("\n");
    text.push('\n');
    super::write_stdout(text.as_bytes())
}
