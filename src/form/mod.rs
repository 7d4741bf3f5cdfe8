//! The forms a rotation or a pose is written in, and the names they are called by. What each form is
//! (its values, columns, key, help) is one row of [`table::TABLE`]; the reading and writing of its
//! values through the core is in `values.rs`. Every form reads to a [`Pose`](crate::rotation::Pose);
//! a rotation form reads to the pose with no translation and writes only the rotation.

pub mod infer;
pub mod layout;
pub mod order;
pub mod table;
mod values;

pub use order::AngleOrder;
pub use table::{Checks, Fixed, Kind, Role};
pub use values::{angle_of, Defects, FormError, FormOptions, Read};

use crate::io::{Format, Item};
use crate::rotation::{EulerSequence, ParseSequenceError};
use crate::suggest::closest;
use std::fmt;

/// Where the scalar of a quaternion stands.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum QuatOrder {
    /// w x y z: the seed's [s, v] (§3.3.2), Eigen's constructor, `rot`'s default.
    ScalarFirst,
    /// x y z w: ROS, TUM files, scipy, Eigen's `coeffs()`.
    ScalarLast,
}

/// A form, with everything needed to read or write its values.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Form {
    /// r11 r12 r13 r21 r22 r23 r31 r32 r33, row-major.
    Matrix,
    /// The quaternion, in this order.
    Quat(QuatOrder),
    /// x y z θ: the axis (any length), then the angle.
    AxisAngle,
    /// θx θy θz = θ n.
    Rotvec,
    /// Three angles in the order of the sequence, or by axis in an [`AngleOrder`] (the form `euler`
    /// with `--angle-order`).
    Euler(EulerSequence, Option<AngleOrder>),
    /// The 4×4 transform [R t; 0ᵀ 1], row-major; the last row must be 0 0 0 1.
    Pose,
    /// The first three rows of the transform, row-major, as KITTI odometry files hold them.
    Pose34,
    /// tx ty tz, then the quaternion in this order.
    Tq(QuatOrder),
    /// tx ty tz, then Euler angles in the order of the sequence, or by axis.
    TEuler(EulerSequence, Option<AngleOrder>),
    /// The exponential coordinates rx ry rz vx vy vz: the rotation vector φ, then v = J(φ)⁻¹ t.
    Twist,
    /// θ: a turn in the plane, about z.
    Angle,
    /// c s: the unit complex number cos θ + i sin θ (§3.3.1).
    Complex,
    /// m11 m12 m21 m22: the 2×2 rotation matrix, row-major.
    Matrix2,
    /// x y θ: a pose in the plane.
    Pose2,
    /// The 3×3 homogeneous [R t; 0ᵀ 1] of a pose in the plane, row-major; the last row must be 0 0 1.
    Pose2Matrix,
}

impl Form {
    /// The form of the poses a trajectory format holds (TUM's quaternions are x y z w, EuRoC's
    /// w x y z); none for the other formats.
    pub fn of_trajectory(format: Format) -> Option<Form> {
        match format {
            Format::Tum => Some(Form::Tq(QuatOrder::ScalarLast)),
            Format::Euroc => Some(Form::Tq(QuatOrder::ScalarFirst)),
            Format::Kitti => Some(Form::Pose34),
            Format::Text | Format::Csv | Format::Json => None,
        }
    }

    /// Every form: each kind with each of its parameters.
    pub fn all() -> impl Iterator<Item = Form> {
        let orders = [QuatOrder::ScalarFirst, QuatOrder::ScalarLast];
        table::TABLE
            .iter()
            .flat_map(move |row| -> Box<dyn Iterator<Item = Form>> {
                match row.kind {
                    Kind::Matrix => Box::new(std::iter::once(Form::Matrix)),
                    Kind::Quat => Box::new(orders.into_iter().map(Form::Quat)),
                    Kind::AxisAngle => Box::new(std::iter::once(Form::AxisAngle)),
                    Kind::Rotvec => Box::new(std::iter::once(Form::Rotvec)),
                    Kind::Euler => Box::new(EulerSequence::all().map(|s| Form::Euler(s, None))),
                    Kind::Pose => Box::new(std::iter::once(Form::Pose)),
                    Kind::Pose34 => Box::new(std::iter::once(Form::Pose34)),
                    Kind::Tq => Box::new(orders.into_iter().map(Form::Tq)),
                    Kind::TEuler => Box::new(EulerSequence::all().map(|s| Form::TEuler(s, None))),
                    Kind::Twist => Box::new(std::iter::once(Form::Twist)),
                    Kind::Angle => Box::new(std::iter::once(Form::Angle)),
                    Kind::Complex => Box::new(std::iter::once(Form::Complex)),
                    Kind::Matrix2 => Box::new(std::iter::once(Form::Matrix2)),
                    Kind::Pose2 => Box::new(std::iter::once(Form::Pose2)),
                    Kind::Pose2Matrix => Box::new(std::iter::once(Form::Pose2Matrix)),
                }
            })
    }

    /// The kind of the form.
    pub fn kind(&self) -> Kind {
        match self {
            Form::Matrix => Kind::Matrix,
            Form::Quat(_) => Kind::Quat,
            Form::AxisAngle => Kind::AxisAngle,
            Form::Rotvec => Kind::Rotvec,
            Form::Euler(..) => Kind::Euler,
            Form::Pose => Kind::Pose,
            Form::Pose34 => Kind::Pose34,
            Form::Tq(_) => Kind::Tq,
            Form::TEuler(..) => Kind::TEuler,
            Form::Twist => Kind::Twist,
            Form::Angle => Kind::Angle,
            Form::Complex => Kind::Complex,
            Form::Matrix2 => Kind::Matrix2,
            Form::Pose2 => Kind::Pose2,
            Form::Pose2Matrix => Kind::Pose2Matrix,
        }
    }

    /// The quaternion order of a form that holds a quaternion.
    pub fn order(&self) -> Option<QuatOrder> {
        match self {
            Form::Quat(order) | Form::Tq(order) => Some(*order),
            Form::Matrix
            | Form::AxisAngle
            | Form::Rotvec
            | Form::Euler(..)
            | Form::Pose
            | Form::Pose34
            | Form::TEuler(..)
            | Form::Twist
            | Form::Angle
            | Form::Complex
            | Form::Matrix2
            | Form::Pose2
            | Form::Pose2Matrix => None,
        }
    }

    /// The sequence of a form of Euler angles.
    pub fn sequence(&self) -> Option<EulerSequence> {
        match self {
            Form::Euler(seq, _) | Form::TEuler(seq, _) => Some(*seq),
            Form::Matrix
            | Form::Quat(_)
            | Form::AxisAngle
            | Form::Rotvec
            | Form::Pose
            | Form::Pose34
            | Form::Tq(_)
            | Form::Twist
            | Form::Angle
            | Form::Complex
            | Form::Matrix2
            | Form::Pose2
            | Form::Pose2Matrix => None,
        }
    }

    /// How the form is laid out in streams: its value names, CSV columns and JSON key (those of
    /// its sequence, whatever the angle order).
    pub fn item(&self) -> &'static Item {
        layout::item(match *self {
            Form::Euler(seq, _) => Form::Euler(seq, None),
            Form::TEuler(seq, _) => Form::TEuler(seq, None),
            form => form,
        })
    }

    /// The order of the values of an Euler form read by axis.
    pub fn angle_order(&self) -> Option<AngleOrder> {
        match self {
            Form::Euler(_, order) | Form::TEuler(_, order) => *order,
            _ => None,
        }
    }

    /// How many values the form has.
    pub fn value_count(&self) -> usize {
        self.kind().row().values.len()
    }

    /// Whether the form holds a translation as well as a rotation.
    pub fn is_pose(&self) -> bool {
        self.kind().is_pose()
    }

    /// Whether the form is of the plane: a turn about z (and a translation in x y).
    pub fn is_planar(&self) -> bool {
        self.kind().is_planar()
    }

    /// Where a planar form holds its angle θ among its values (none for the others, and for the
    /// planar forms without one).
    pub fn planar_angle(&self) -> Option<usize> {
        let values = self.kind().row().values;
        self.is_planar()
            .then(|| values.iter().position(|v| v.role == Role::Angle))
            .flatten()
    }

    /// The options that read or write this form, for messages: `--from tq --scalar-last`, `--from
    /// rpy`, `--from t-euler --seq ZXZ` (the flag itself left to the caller: `tq --scalar-last`).
    pub fn option(&self) -> String {
        let name = self.kind().name();
        match self {
            Form::Quat(QuatOrder::ScalarLast) => "xyzw".to_string(),
            Form::Tq(QuatOrder::ScalarLast) => format!("{name} --scalar-last"),
            Form::Euler(seq, None) if *seq == EulerSequence::ZYX => "ypr".to_string(),
            Form::Euler(seq, None) if *seq == EulerSequence::RPY => "rpy".to_string(),
            Form::Euler(seq, None) => seq.to_string(),
            Form::TEuler(seq, None) => format!("{name} --seq {seq}"),
            Form::Euler(seq, Some(order)) | Form::TEuler(seq, Some(order)) => {
                format!("{name} --seq {seq} --angle-order {order}")
            }
            Form::Matrix
            | Form::Quat(QuatOrder::ScalarFirst)
            | Form::AxisAngle
            | Form::Rotvec
            | Form::Pose
            | Form::Pose34
            | Form::Tq(QuatOrder::ScalarFirst)
            | Form::Twist
            | Form::Angle
            | Form::Complex
            | Form::Matrix2
            | Form::Pose2
            | Form::Pose2Matrix => name.to_string(),
        }
    }
}

impl fmt::Display for Form {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.item().label)
    }
}

/// Why a name is not one of a form (or of an output).
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum FormNameError {
    /// Not a name of a form.
    #[error("unknown form '{given}'{}; expected {}", suggestion(.closest), form_list(*.outputs))]
    Unknown {
        /// The name given.
        given: String,
        /// The name it is closest to, if any is close.
        closest: Option<&'static str>,
        /// Whether output-only names were allowed.
        outputs: bool,
    },
    /// The name of a file format, which `-i` and `-o` take.
    #[error("'{given}' is a file format, not a form: {}", format_hint(*.format))]
    Format {
        /// The name given.
        given: String,
        /// The format it names.
        format: Format,
    },
    /// A three-letter name of x, y and z that is not a valid sequence.
    #[error(transparent)]
    Sequence(#[from] ParseSequenceError),
}

/// Where a format's name goes instead of a form's.
fn format_hint(format: Format) -> String {
    let flag = format.name().to_ascii_lowercase();
    match Form::of_trajectory(format) {
        Some(form) => format!(
            "read {} files with -i {flag} and write them with -o {flag} (their poses are {}: the format says its form)",
            format.name(),
            form.option()
        ),
        None => format!("-i {flag} and -o {flag} read and write it"),
    }
}

fn suggestion(closest: &Option<&str>) -> String {
    closest.map_or(String::new(), |c| format!(" (did you mean '{c}'?)"))
}

/// The forms a name may be, for messages.
fn form_list(outputs: bool) -> String {
    let names: Vec<&str> = table::TABLE.iter().map(|row| row.kind.name()).collect();
    let mut text = format!(
        "a form: {}, an Euler sequence such as ZYX or xyz, ypr, rpy, wxyz or xyzw",
        names.join(", ")
    );
    if outputs {
        let more: Vec<&str> = table::OUTPUT_ONLY.iter().map(|o| o.0).collect();
        text.push_str(&format!(", or {} or {}", more.join(", "), table::ALL.0));
    }
    text
}

/// A form as named on the command line: its kind, and what the name fixes (`ypr` its sequence, `xyzw`
/// its order); the rest comes from `--seq` and `--scalar-last`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct FormName {
    pub kind: Kind,
    /// What the name fixes.
    pub fixed: Fixed,
}

impl FormName {
    /// The form this name stands for, with `seq` and `scalar_last` where the name leaves them open.
    pub fn resolve(self, seq: EulerSequence, scalar_last: bool) -> Form {
        self.resolve_by(seq, scalar_last, None)
    }

    /// The form this name stands for, with `seq`, `scalar_last` and the angle order `by_axis` where
    /// the name leaves them open (`euler` and `t-euler` take both the sequence and the order; `ypr`
    /// and `ZXZ` say theirs).
    pub fn resolve_by(
        self,
        seq: EulerSequence,
        scalar_last: bool,
        by_axis: Option<AngleOrder>,
    ) -> Form {
        let order = match (self.fixed, scalar_last) {
            (Fixed::Order(o), _) => o,
            (_, true) => QuatOrder::ScalarLast,
            (_, false) => QuatOrder::ScalarFirst,
        };
        let (seq, by_axis) = match self.fixed {
            Fixed::Sequence(s) => (s, None),
            _ => (seq, by_axis),
        };
        match self.kind {
            Kind::Matrix => Form::Matrix,
            Kind::Quat => Form::Quat(order),
            Kind::AxisAngle => Form::AxisAngle,
            Kind::Rotvec => Form::Rotvec,
            Kind::Euler => Form::Euler(seq, by_axis),
            Kind::Pose => Form::Pose,
            Kind::Pose34 => Form::Pose34,
            Kind::Tq => Form::Tq(order),
            Kind::TEuler => Form::TEuler(seq, by_axis),
            Kind::Twist => Form::Twist,
            Kind::Angle => Form::Angle,
            Kind::Complex => Form::Complex,
            Kind::Matrix2 => Form::Matrix2,
            Kind::Pose2 => Form::Pose2,
            Kind::Pose2Matrix => Form::Pose2Matrix,
        }
    }

    /// Parses a name; `outputs` says whether the error should list the output-only names too.
    fn parse(text: &str, outputs: bool) -> Result<FormName, FormNameError> {
        if text.len() == 3 && text.bytes().all(|b| b"xyzXYZ".contains(&b)) {
            let seq: EulerSequence = text.parse()?;
            return Ok(FormName {
                kind: Kind::Euler,
                fixed: Fixed::Sequence(seq),
            });
        }
        let wanted = normal(text);
        for row in &table::TABLE {
            if let Some(n) = row.names.iter().find(|n| n.name == wanted) {
                return Ok(FormName {
                    kind: row.kind,
                    fixed: n.fixed,
                });
            }
        }
        if let Some(format) = [
            Format::Tum,
            Format::Euroc,
            Format::Csv,
            Format::Json,
            Format::Text,
        ]
        .into_iter()
        .find(|f| f.name().eq_ignore_ascii_case(text))
        {
            return Err(FormNameError::Format {
                given: text.to_string(),
                format,
            });
        }
        let mut candidates: Vec<&'static str> = layout::every_name().collect();
        if outputs {
            candidates.extend(table::OUTPUT_ONLY.iter().map(|o| o.0));
            candidates.push(table::ALL.0);
        }
        Err(FormNameError::Unknown {
            given: text.to_string(),
            closest: closest(&wanted, candidates),
            outputs,
        })
    }
}

/// A name as it is matched: lowercase, `_` as `-`.
fn normal(text: &str) -> String {
    text.to_ascii_lowercase().replace('_', "-")
}

impl std::str::FromStr for FormName {
    type Err = FormNameError;

    fn from_str(name: &str) -> Result<FormName, FormNameError> {
        FormName::parse(name, false)
    }
}

/// What `--to` names: a form, the quaternion multiplication matrices of §3.3.4, or everything about
/// the rotation for a person.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum OutputName {
    Form(FormName),
    /// An output that is not a form.
    Other(Output),
    /// Every form, labelled, for a person.
    All,
}

impl std::str::FromStr for OutputName {
    type Err = FormNameError;

    fn from_str(name: &str) -> Result<OutputName, FormNameError> {
        let wanted = normal(name);
        if wanted == table::ALL.0 {
            return Ok(OutputName::All);
        }
        match table::OUTPUT_ONLY.iter().position(|o| o.0 == wanted) {
            Some(0) => Ok(OutputName::Other(Output::QuatLeft)),
            Some(_) => Ok(OutputName::Other(Output::QuatRight)),
            None => FormName::parse(name, true).map(OutputName::Form),
        }
    }
}

/// One output of a record: a form, or one of the quaternion multiplication matrices (§3.3.4).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Output {
    Form(Form),
    /// q⁺: q_a q_b = q_a⁺ q_b (4×4, row-major).
    QuatLeft,
    /// q⊕: q_a q_b = q_b⊕ q_a (4×4, row-major).
    QuatRight,
}

impl Output {
    /// How the output is laid out in streams.
    pub fn item(&self) -> &'static Item {
        match self {
            Output::Form(f) => f.item(),
            Output::QuatLeft => &table::OUTPUT_ONLY[0].2,
            Output::QuatRight => &table::OUTPUT_ONLY[1].2,
        }
    }

    /// Whether the output holds a pose's translation.
    pub fn is_pose(&self) -> bool {
        matches!(self, Output::Form(f) if f.is_pose())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn form(s: &str) -> Form {
        let zxz: EulerSequence = "ZXZ".parse().unwrap();
        s.parse::<FormName>().unwrap().resolve(zxz, false)
    }

    #[test]
    fn names_and_aliases() {
        let zxz: EulerSequence = "ZXZ".parse().unwrap();
        assert_eq!(form("DCM"), Form::Matrix);
        assert_eq!(form("Quaternion"), Form::Quat(QuatOrder::ScalarFirst));
        assert_eq!(form("xyzw"), Form::Quat(QuatOrder::ScalarLast));
        assert_eq!(
            "quat".parse::<FormName>().unwrap().resolve(zxz, true),
            Form::Quat(QuatOrder::ScalarLast)
        );
        assert_eq!(
            "wxyz".parse::<FormName>().unwrap().resolve(zxz, true),
            Form::Quat(QuatOrder::ScalarFirst)
        );
        assert_eq!(form("axis_angle"), Form::AxisAngle);
        assert_eq!(form("angle-axis"), Form::AxisAngle);
        assert_eq!(form("rotation-vector"), Form::Rotvec);
        assert_eq!(form("rotvector"), Form::Rotvec);
        assert_eq!(form("euler"), Form::Euler(zxz, None));
        assert_eq!(form("ypr"), Form::Euler(EulerSequence::ZYX, None));
        assert_eq!(form("rpy"), Form::Euler(EulerSequence::RPY, None));
        assert_eq!(form("xyz"), Form::Euler("xyz".parse().unwrap(), None));
        assert_eq!(form("t-euler"), Form::TEuler(zxz, None));
        assert!(matches!(
            "Xyz".parse::<FormName>(),
            Err(FormNameError::Sequence(_))
        ));
    }

    #[test]
    fn every_form_is_read_by_the_options_it_names() {
        for form in Form::all() {
            let option = form.option();
            let mut words = option.split(' ');
            let name: FormName = words.next().unwrap().parse().unwrap();
            let (mut seq, mut scalar_last) = (EulerSequence::ZYX, false);
            while let Some(flag) = words.next() {
                match flag {
                    "--scalar-last" => scalar_last = true,
                    "--seq" => seq = words.next().unwrap().parse().unwrap(),
                    other => panic!("{other}"),
                }
            }
            assert_eq!(name.resolve(seq, scalar_last), form, "{option}");
        }
    }

    #[test]
    fn unknown_names_suggest_the_closest() {
        let err = |s: &str| s.parse::<FormName>().unwrap_err().to_string();
        assert!(
            err("quaterion").starts_with("unknown form 'quaterion' (did you mean 'quaternion'?)")
        );
        assert!(err("eular").starts_with("unknown form 'eular' (did you mean 'euler'?)"));
        assert!(err("matrx").contains("(did you mean 'matrix'?)"));
        assert!(err("foo").starts_with("unknown form 'foo'; expected a form: matrix, quat"));
        let out = "quat_lefft".parse::<OutputName>().unwrap_err().to_string();
        assert!(out.contains("(did you mean 'quat-left'?)"), "{out}");
        assert_eq!("ALL".parse::<OutputName>(), Ok(OutputName::All));
    }

    #[test]
    fn every_name_in_the_help_parses() {
        let help = layout::forms_help();
        let forms = help.split("\n\n").next().unwrap();
        let mut count = 0;
        for line in forms.lines().skip(1) {
            for name in line[2..24]
                .split(", ")
                .map(str::trim)
                .filter(|n| *n != "...")
            {
                assert!(name.parse::<FormName>().is_ok(), "{name}");
                count += 1;
            }
        }
        assert_eq!(count, layout::listed_names().count() + 3, "{help}");
    }
}
