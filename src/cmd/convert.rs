//! `rot convert`: from one form to others, for values on the command line or a stream; and the
//! reading and writing of rotations that `invert` and `compose` share with it.

use super::stream::{self, Input, Records};
use crate::cli::{ConvertArgs, RotationArgs, SignPolicy, StreamArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{Form, FormError, FormOptions, OutputName};
use crate::io::{Item, Shape};
use crate::rotation::{from_radians, AngleUnit, EulerSequence, QuatSign, Rotation, Warning};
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

/// Reads rotations in one form and writes them in others, with the sign policy of the stream.
pub(super) struct Converter {
    from: Form,
    to: Vec<Output>,
    options: FormOptions,
    sign: SignPolicy,
    previous: Option<[f64; 4]>,
}

impl Converter {
    pub(super) fn new(
        from: Form,
        to: Vec<Output>,
        r: &RotationArgs,
        sign: SignPolicy,
    ) -> Converter {
        Converter {
            from,
            to,
            options: form_options(r),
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
        Item::of(self.from, self.options.scalar_last)
    }

    /// The rotation of one record's values, its warning reported.
    #[inline(always)]
    pub(super) fn read(
        &self,
        values: &[Value],
        at: Location,
        diag: &mut Diagnostics,
    ) -> Result<Rotation, Error> {
        let (rotation, warning) = self
            .from
            .read(values, &self.options)
            .map_err(|e| record_error(e, at))?;
        warn(diag, at, warning)?;
        Ok(rotation)
    }

    /// Writes the outputs of `rotation` into `results`.
    #[inline(always)]
    pub(super) fn write(
        &mut self,
        rotation: &Rotation,
        at: Location,
        diag: &mut Diagnostics,
        results: &mut [f64],
    ) -> Result<(), Error> {
        let mut options = self.options;
        options.quat_sign = match (self.sign, self.previous) {
            (SignPolicy::Positive, _) | (SignPolicy::Continuous, None) => QuatSign::Positive,
            (SignPolicy::Continuous, Some(q)) => QuatSign::Near(q),
            (SignPolicy::Keep, _) if self.from == Form::Quat => QuatSign::Keep,
            (SignPolicy::Keep, _) => QuatSign::Positive,
        };
        let mut offset = 0;
        for output in &self.to {
            let out = &mut results[offset..];
            match output {
                Output::Form(form) => {
                    let n = form.value_count();
                    warn(diag, at, form.write(rotation, &options, &mut out[..n]))?;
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
    let from = args.from.resolve(r.seq);
    let (to, all) = outputs(&args.to, r.seq);
    let converter = Converter::new(from, to, r, args.stream.quat_sign);
    if all {
        return everything(args, &converter, diag);
    }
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
    op: impl Fn(Rotation) -> Rotation,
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
            let rotation = converter.read(values, at, diag)?;
            converter.write(&op(rotation), at, diag, results)
        },
    )
}

/// `--to all`: every form of one rotation, labelled, for a person.
fn everything(
    args: &ConvertArgs,
    converter: &Converter,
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
    let rotation = converter.read(&values, at, diag)?;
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
