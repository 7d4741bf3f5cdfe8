//! The forms a rotation or a pose is written in: their names, their values in order, and the reading
//! and writing of those values through the core. Every form reads to a [`Pose`]; a rotation form reads
//! to the pose with no translation and writes only the rotation.

use crate::rotation::{
    Angle, AngleUnit, EulerSequence, ParseSequenceError, Pose, QuatSign, Rotation, RotationError,
    Warning,
};
use crate::value::Value;
use std::fmt;

/// A form of a rotation, with everything needed to read or write its values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Form {
    /// r11 r12 r13 r21 r22 r23 r31 r32 r33, row-major.
    Matrix,
    /// w x y z (or x y z w with `scalar_last`).
    Quat,
    /// x y z θ: the axis (any length), then the angle.
    AxisAngle,
    /// θx θy θz = θ n.
    Rotvec,
    /// Three angles in the order of the sequence.
    Euler(EulerSequence),
    /// The 4×4 transform [R t; 0ᵀ 1], row-major; the last row must be 0 0 0 1.
    Pose,
    /// The first three rows of the transform, row-major, as KITTI odometry files hold them.
    Pose34,
    /// tx ty tz, then the quaternion (w x y z, or x y z w with `scalar_last`).
    Tq,
    /// tx ty tz, then Euler angles in the order of the sequence.
    TEuler(EulerSequence),
}

const POSE_NAMES: [&str; 16] = [
    "r11", "r12", "r13", "tx", "r21", "r22", "r23", "ty", "r31", "r32", "r33", "tz", "p41", "p42",
    "p43", "p44",
];

/// The names `--from` and `--to` take, with their values in order, for help texts. Every name listed
/// here is parsed by [`FormName`] (a test checks).
pub const FORMS_HELP: &str = "\
Forms (values in this order):
  matrix, mat, dcm       r11 r12 r13 r21 r22 r23 r31 r32 r33 (row-major)
  quat, quaternion, q    w x y z; x y z w with --scalar-last
  axis-angle, aa         x y z angle (the axis may have any length)
  rotvec, rv             x y z = angle times the unit axis
  euler                  three angles in the order of --seq (default ZYX: yaw pitch roll)
  ypr                    yaw pitch roll: Euler ZYX, whatever --seq says
  rpy                    roll pitch yaw about the fixed axes: Euler xyz, the same rotation as ypr
  ZYX, xyz, ZXZ, ...     Euler angles in that sequence (uppercase intrinsic, lowercase extrinsic)
  pose, transform        the 4×4 T = [R t; 0 0 0 1], row-major: r11 r12 r13 tx ... r33 tz 0 0 0 1
  pose34, kitti          the first three rows of T (12 values), as KITTI trajectory files hold them
  tq                     tx ty tz, then the quaternion (w x y z; x y z w with --scalar-last)
  t-euler                tx ty tz, then Euler angles in --seq (ROS's x y z yaw pitch roll: ZYX)
Output only (--to):
  quat-left, quat-right  the 4×4 multiplication matrices q⁺ and q⊕ (q_a q_b = q_a⁺ q_b = q_b⊕ q_a)
  all                    everything about one rotation, labelled, for a person";

/// Why a form name is not one.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FormNameError {
    /// Not a name of a form.
    #[error("unknown form '{0}'; expected matrix, quat, axis-angle, rotvec, euler, ypr, rpy, an Euler sequence such as ZYX or xyz, or a pose form: pose, pose34, tq, t-euler")]
    Unknown(String),
    /// A three-letter name of x, y and z that is not a valid sequence.
    #[error(transparent)]
    Sequence(#[from] ParseSequenceError),
}

/// A form as named on the command line: `euler` waits for `--seq`, every other name is a form.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum FormName {
    /// A form named completely.
    Form(Form),
    /// `euler`: Euler angles in the sequence of `--seq`.
    Euler,
    /// `t-euler`: a translation and Euler angles in the sequence of `--seq`.
    TEuler,
}

impl FormName {
    /// The form this name stands for, `euler` taking the sequence `seq`.
    pub fn resolve(self, seq: EulerSequence) -> Form {
        match self {
            FormName::Form(f) => f,
            FormName::Euler => Form::Euler(seq),
            FormName::TEuler => Form::TEuler(seq),
        }
    }
}

impl std::str::FromStr for FormName {
    type Err = FormNameError;

    fn from_str(name: &str) -> Result<FormName, FormNameError> {
        if name.len() == 3 && name.bytes().all(|b| b"xyzXYZ".contains(&b)) {
            return Ok(FormName::Form(Form::Euler(name.parse()?)));
        }
        Ok(FormName::Form(
            match name.to_ascii_lowercase().replace('_', "-").as_str() {
                "matrix" | "mat" | "dcm" => Form::Matrix,
                "quat" | "quaternion" | "q" => Form::Quat,
                "axis-angle" | "axisangle" | "aa" => Form::AxisAngle,
                "rotvec" | "rotation-vector" | "rv" => Form::Rotvec,
                "euler" => return Ok(FormName::Euler),
                "ypr" => Form::Euler(EulerSequence::ZYX),
                "rpy" => Form::Euler("xyz".parse().expect("a valid sequence")),
                "pose" | "transform" => Form::Pose,
                "pose34" | "kitti" => Form::Pose34,
                "tq" => Form::Tq,
                "t-euler" | "teuler" => return Ok(FormName::TEuler),
                _ => return Err(FormNameError::Unknown(name.to_string())),
            },
        ))
    }
}

/// What `--to` names: a form, the quaternion multiplication matrices of §3.3.4, or everything about
/// the rotation for a person.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OutputName {
    /// A form.
    Form(FormName),
    /// q⁺, the left multiplication matrix: q_a q_b = q_a⁺ q_b (4×4, row-major).
    QuatLeft,
    /// q⊕, the right multiplication matrix: q_a q_b = q_b⊕ q_a (4×4, row-major).
    QuatRight,
    /// Every form, labelled, for a person.
    All,
}

impl std::str::FromStr for OutputName {
    type Err = FormNameError;

    fn from_str(name: &str) -> Result<OutputName, FormNameError> {
        match name.to_ascii_lowercase().replace('_', "-").as_str() {
            "quat-left" => Ok(OutputName::QuatLeft),
            "quat-right" => Ok(OutputName::QuatRight),
            "all" => Ok(OutputName::All),
            _ => name.parse().map(OutputName::Form),
        }
    }
}

impl Form {
    /// How many values the form has.
    pub fn value_count(&self) -> usize {
        match self {
            Form::Matrix => 9,
            Form::Quat | Form::AxisAngle => 4,
            Form::Rotvec | Form::Euler(_) => 3,
            Form::Pose => 16,
            Form::Pose34 => 12,
            Form::Tq => 7,
            Form::TEuler(_) => 6,
        }
    }

    /// Whether the form holds a translation as well as a rotation.
    pub fn is_pose(&self) -> bool {
        matches!(self, Form::Pose | Form::Pose34 | Form::Tq | Form::TEuler(_))
    }

    /// The names of the values, in order.
    pub fn value_names(&self, scalar_last: bool) -> &'static [&'static str] {
        match self {
            Form::Matrix => &[
                "r11", "r12", "r13", "r21", "r22", "r23", "r31", "r32", "r33",
            ],
            Form::Quat if scalar_last => &["x", "y", "z", "w"],
            Form::Quat => &["w", "x", "y", "z"],
            Form::AxisAngle => &["x", "y", "z", "angle"],
            Form::Rotvec => &["x", "y", "z"],
            Form::Euler(s) if *s == EulerSequence::ZYX => &["yaw", "pitch", "roll"],
            Form::Euler(_) => &["e1", "e2", "e3"],
            Form::Pose => &POSE_NAMES,
            Form::Pose34 => &POSE_NAMES[..12],
            Form::Tq if scalar_last => &["tx", "ty", "tz", "x", "y", "z", "w"],
            Form::Tq => &["tx", "ty", "tz", "w", "x", "y", "z"],
            Form::TEuler(s) if *s == EulerSequence::ZYX => {
                &["tx", "ty", "tz", "yaw", "pitch", "roll"]
            }
            Form::TEuler(_) => &["tx", "ty", "tz", "e1", "e2", "e3"],
        }
    }

    /// The default CSV column names of the values, in order.
    pub fn columns(&self, scalar_last: bool) -> &'static [&'static str] {
        match self {
            Form::Matrix => self.value_names(scalar_last),
            Form::Quat if scalar_last => &["qx", "qy", "qz", "qw"],
            Form::Quat => &["qw", "qx", "qy", "qz"],
            Form::AxisAngle => &["ax", "ay", "az", "angle"],
            Form::Rotvec => &["rx", "ry", "rz"],
            Form::Tq if scalar_last => &["tx", "ty", "tz", "qx", "qy", "qz", "qw"],
            Form::Tq => &["tx", "ty", "tz", "qw", "qx", "qy", "qz"],
            Form::Euler(_) | Form::Pose | Form::Pose34 | Form::TEuler(_) => {
                self.value_names(scalar_last)
            }
        }
    }

    /// The key of the form in a JSON object.
    pub fn json_key(&self) -> &'static str {
        match self {
            Form::Matrix => "matrix",
            Form::Quat => "quat",
            Form::AxisAngle => "axis_angle",
            Form::Rotvec => "rotvec",
            Form::Euler(_) => "euler",
            Form::Pose => "pose",
            Form::Pose34 => "pose34",
            Form::Tq => "tq",
            Form::TEuler(_) => "t_euler",
        }
    }

    /// Whether value `index` is an angle (which may carry a unit).
    fn is_angle(&self, index: usize) -> bool {
        match self {
            Form::Matrix | Form::Quat | Form::Pose | Form::Pose34 | Form::Tq => false,
            Form::AxisAngle => index == 3,
            Form::Rotvec | Form::Euler(_) => true,
            Form::TEuler(_) => index >= 3,
        }
    }

    /// The pose that `values` describe in this form (a rotation form: with no translation).
    pub fn read(
        &self,
        values: &[Value],
        options: &FormOptions,
    ) -> Result<(Pose, Option<Warning>), FormError> {
        if values.len() != self.value_count() {
            return Err(FormError::Count {
                form: *self,
                names: self.value_names(options.scalar_last),
                got: values.len(),
            });
        }
        for (index, v) in values.iter().enumerate() {
            if v.unit.is_some() && !self.is_angle(index) {
                return Err(FormError::Unit {
                    form: *self,
                    index,
                    name: self.value_names(options.scalar_last)[index],
                });
            }
        }
        let x = |i: usize| values[i].number;
        let angle = |i: usize| Angle {
            value: values[i].number,
            unit: values[i].unit.unwrap_or(options.unit),
        };
        let plain = |r: Result<Rotation, RotationError>| r.map(|r| (r, None));
        let translation = if self.is_pose() {
            let t = match self {
                Form::Pose | Form::Pose34 => [x(3), x(7), x(11)],
                _ => [x(0), x(1), x(2)],
            };
            if t.iter().any(|c| !c.is_finite()) {
                return Err(FormError::Rotation(RotationError::NotFinite {
                    what: "translation",
                }));
            }
            t
        } else {
            [0.0; 3]
        };
        if *self == Form::Pose && [x(12), x(13), x(14), x(15)] != [0.0, 0.0, 0.0, 1.0] {
            return Err(FormError::LastRow(
                values[12..]
                    .iter()
                    .map(|v| crate::rotation::short(v.number))
                    .collect(),
            ));
        }
        let rotation = match self {
            Form::Matrix => Rotation::from_matrix(
                [[x(0), x(1), x(2)], [x(3), x(4), x(5)], [x(6), x(7), x(8)]],
                options.tolerance,
            ),
            Form::Quat if options.scalar_last => {
                Rotation::from_quat([x(3), x(0), x(1), x(2)], options.tolerance)
            }
            Form::Quat => Rotation::from_quat([x(0), x(1), x(2), x(3)], options.tolerance),
            Form::AxisAngle => plain(Rotation::from_axis_angle([x(0), x(1), x(2)], angle(3))),
            Form::Rotvec => {
                let angles = [angle(0), angle(1), angle(2)];
                let unit = angles[0].unit;
                let r = if angles.iter().all(|a| a.unit == unit) {
                    Rotation::from_rotvec(angles.map(|a| a.value), unit)
                } else {
                    Rotation::from_rotvec(angles.map(Angle::to_radians), AngleUnit::Radians)
                };
                plain(r)
            }
            Form::Euler(seq) => plain(Rotation::from_euler(*seq, [angle(0), angle(1), angle(2)])),
            Form::Pose | Form::Pose34 => Rotation::from_matrix(
                [[x(0), x(1), x(2)], [x(4), x(5), x(6)], [x(8), x(9), x(10)]],
                options.tolerance,
            ),
            Form::Tq if options.scalar_last => {
                Rotation::from_quat([x(6), x(3), x(4), x(5)], options.tolerance)
            }
            Form::Tq => Rotation::from_quat([x(3), x(4), x(5), x(6)], options.tolerance),
            Form::TEuler(seq) => plain(Rotation::from_euler(*seq, [angle(3), angle(4), angle(5)])),
        };
        let (rotation, warning) = rotation.map_err(FormError::Rotation)?;
        Ok((Pose::new(rotation, translation), warning))
    }

    /// Writes the values of `pose` in this form into `out` (which has [`Form::value_count`] places), and
    /// returns the warning the output deserves, if any (gimbal lock). A rotation form writes the rotation
    /// alone.
    pub fn write(&self, pose: &Pose, options: &FormOptions, out: &mut [f64]) -> Option<Warning> {
        let rotation = &pose.rotation;
        let [tx, ty, tz] = pose.translation;
        match self {
            Form::Matrix => {
                for (o, v) in out
                    .iter_mut()
                    .zip(rotation.to_matrix().into_iter().flatten())
                {
                    *o = v;
                }
            }
            Form::Quat => {
                let [w, x, y, z] = rotation.to_quat(options.quat_sign);
                let q = if options.scalar_last {
                    [x, y, z, w]
                } else {
                    [w, x, y, z]
                };
                out.copy_from_slice(&q);
            }
            Form::AxisAngle => {
                let ([x, y, z], angle) = rotation.to_axis_angle(options.unit);
                out.copy_from_slice(&[x, y, z, angle]);
            }
            Form::Rotvec => out.copy_from_slice(&rotation.to_rotvec(options.unit)),
            Form::Euler(seq) => {
                let e = rotation.to_euler(*seq, options.unit);
                out.copy_from_slice(&e.angles);
                return e.warning(options.gimbal_tolerance);
            }
            Form::Pose | Form::Pose34 => {
                let [r1, r2, r3] = rotation.to_matrix();
                let rows = [
                    r1[0], r1[1], r1[2], tx, r2[0], r2[1], r2[2], ty, r3[0], r3[1], r3[2], tz, 0.0,
                    0.0, 0.0, 1.0,
                ];
                let n = out.len();
                out.copy_from_slice(&rows[..n]);
            }
            Form::Tq => {
                out[..3].copy_from_slice(&pose.translation);
                return Form::Quat.write(pose, options, &mut out[3..]);
            }
            Form::TEuler(seq) => {
                out[..3].copy_from_slice(&pose.translation);
                return Form::Euler(*seq).write(pose, options, &mut out[3..]);
            }
        }
        None
    }
}

impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Form::Matrix => write!(f, "matrix"),
            Form::Quat => write!(f, "quat"),
            Form::AxisAngle => write!(f, "axis-angle"),
            Form::Rotvec => write!(f, "rotvec"),
            Form::Euler(seq) => write!(f, "euler {seq}"),
            Form::Pose => write!(f, "pose"),
            Form::Pose34 => write!(f, "pose34"),
            Form::Tq => write!(f, "tq"),
            Form::TEuler(seq) => write!(f, "t-euler {seq}"),
        }
    }
}

/// How values are read and written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormOptions {
    /// The unit of angles written without one, and of output angles.
    pub unit: AngleUnit,
    /// Quaternions are x y z w.
    pub scalar_last: bool,
    /// ‖RᵀR − I‖_F of a matrix and |‖q‖ − 1| of a quaternion above which a warning is given.
    pub tolerance: f64,
    /// Distance (radians) of an Euler middle angle to its singularity within which a warning is given.
    pub gimbal_tolerance: f64,
    /// The sign of output quaternions.
    pub quat_sign: QuatSign,
}

impl Default for FormOptions {
    fn default() -> FormOptions {
        FormOptions {
            unit: AngleUnit::Radians,
            scalar_last: false,
            tolerance: 1e-5,
            gimbal_tolerance: 1e-6,
            quat_sign: QuatSign::Positive,
        }
    }
}

/// Why values do not give a rotation in a form.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FormError {
    /// The wrong number of values.
    #[error("{form} takes {} values ({}), got {got}", names.len(), names.join(" "))]
    Count {
        /// The form.
        form: Form,
        /// The names of its values.
        names: &'static [&'static str],
        /// How many values there were.
        got: usize,
    },
    /// A unit on a value that is not an angle.
    #[error("value {} ({name}) of {form} is not an angle and takes no unit", index + 1)]
    Unit {
        /// The form.
        form: Form,
        /// The place of the value, from 0.
        index: usize,
        /// Its name.
        name: &'static str,
    },
    /// The values are not a rotation.
    #[error(transparent)]
    Rotation(#[from] RotationError),
    /// The last row of a 4×4 pose is not 0 0 0 1.
    #[error("the last row of a pose must be 0 0 0 1, got {}", .0.join(" "))]
    LastRow(Vec<String>),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_and_aliases() {
        let zxz: EulerSequence = "ZXZ".parse().unwrap();
        let p = |s: &str| s.parse::<FormName>().unwrap().resolve(zxz);
        assert_eq!(p("DCM"), Form::Matrix);
        assert_eq!(p("Quaternion"), Form::Quat);
        assert_eq!(p("axis_angle"), Form::AxisAngle);
        assert_eq!(p("rotation-vector"), Form::Rotvec);
        assert_eq!(p("euler"), Form::Euler(zxz));
        assert_eq!(p("ypr"), Form::Euler(EulerSequence::ZYX));
        assert_eq!(p("xyz"), Form::Euler("xyz".parse().unwrap()));
        assert!(matches!(
            "Xyz".parse::<FormName>(),
            Err(FormNameError::Sequence(_))
        ));
        assert!(matches!(
            "euler3".parse::<FormName>(),
            Err(FormNameError::Unknown(_))
        ));
    }

    #[test]
    fn every_name_in_the_help_parses() {
        let names: Vec<&str> = FORMS_HELP
            .lines()
            .skip(1)
            .take_while(|l| l.starts_with("  "))
            .flat_map(|l| l[2..23].split(", ").map(str::trim))
            .filter(|n| *n != "...")
            .collect();
        assert_eq!(names.len(), 22, "{names:?}");
        for n in names {
            assert!(n.parse::<FormName>().is_ok(), "{n}");
        }
    }

    #[test]
    fn units_only_on_angles() {
        let o = FormOptions::default();
        let deg = |x| Value {
            number: x,
            unit: Some(AngleUnit::Degrees),
        };
        let v = [
            Value::plain(1.0),
            Value::plain(0.0),
            deg(0.0),
            Value::plain(0.0),
        ];
        assert_eq!(
            Form::Quat.read(&v, &o),
            Err(FormError::Unit {
                form: Form::Quat,
                index: 2,
                name: "y"
            })
        );
        let v = [
            Value::plain(0.0),
            Value::plain(0.0),
            Value::plain(1.0),
            deg(90.0),
        ];
        let (r, _) = Form::AxisAngle.read(&v, &o).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(r.rotation.to_quat(QuatSign::Positive), [h, 0.0, 0.0, h]);
    }

    use crate::rotation::EulerSequence;
    use proptest::prelude::*;

    /// Finite numbers of every magnitude, from subnormal to the largest, with the small ones common.
    fn number() -> impl Strategy<Value = f64> {
        prop_oneof![
            -2.0f64..2.0,
            prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO,
            Just(0.0),
            Just(1.0),
            Just(-1.0),
        ]
    }

    fn all_forms() -> Vec<Form> {
        let mut forms = vec![Form::Matrix, Form::Quat, Form::AxisAngle, Form::Rotvec];
        forms.extend(EulerSequence::all().map(Form::Euler));
        forms.extend([Form::Pose, Form::Pose34, Form::Tq]);
        forms.extend(EulerSequence::all().map(Form::TEuler));
        forms
    }

    fn any_form() -> impl Strategy<Value = Form> {
        prop::sample::select(all_forms())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20000))]

        /// Whatever finite values come in, a rotation comes out whose every form is finite and in
        /// range, or an error does; never a panic, never NaN.
        #[test]
        fn any_values_give_finite_output_or_an_error(
            from in any_form(), values in prop::collection::vec(number(), 16), degrees: bool,
        ) {
            let options = FormOptions {
                unit: if degrees { AngleUnit::Degrees } else { AngleUnit::Radians },
                ..FormOptions::default()
            };
            let values: Vec<Value> = values[..from.value_count()].iter().map(|&x| Value::plain(x)).collect();
            if let Ok((pose, _)) = from.read(&values, &options) {
                let q = pose.rotation.to_quat(QuatSign::Keep);
                let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
                prop_assert!((n - 1.0).abs() < 1e-15, "{q:?}");
                for to in all_forms() {
                    let mut out = [0.0; 16];
                    to.write(&pose, &options, &mut out[..to.value_count()]);
                    prop_assert!(out.iter().all(|x| x.is_finite()), "{to}: {out:?}");
                }
            }
        }
    }
}
