//! What `rot` knows about each form, one row each: the names it is called by, the names of its values
//! and which are angles or translations, its CSV columns, its JSON key and shape, its help line. The
//! help text, the form lists of errors and completions, and the layout of every stream derive from
//! these rows (`layout.rs`); a new form is one row here plus its conversions (`values.rs`,
//! `src/rotation/`).

use super::QuatOrder;
use crate::io::{Item, Shape};
use crate::rotation::EulerSequence;

/// The kinds of form, one row of [`TABLE`] each.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Kind {
    /// The 3×3 rotation matrix.
    Matrix,
    /// A unit quaternion.
    Quat,
    /// An axis and an angle.
    AxisAngle,
    /// The rotation vector θ n.
    Rotvec,
    /// Euler angles in a sequence.
    Euler,
    /// The 4×4 homogeneous transform.
    Pose,
    /// The first three rows of the 4×4 transform.
    Pose34,
    /// A translation and a quaternion.
    Tq,
    /// A translation and Euler angles.
    TEuler,
    /// The exponential coordinates of a pose: the rotation vector, then v of log T.
    Twist,
    /// The angle of a turn in the plane (about z).
    Angle,
    /// The unit complex number cos θ + i sin θ of a turn in the plane.
    Complex,
    /// The 2×2 rotation matrix of a turn in the plane.
    Matrix2,
    /// A pose in the plane: x, y and the angle θ (ROS's Pose2D).
    Pose2,
    /// The 3×3 homogeneous transform of a pose in the plane.
    Pose2Matrix,
}

/// What one value of a form is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A plain number (a matrix entry, a quaternion component, an axis component).
    Number,
    /// An angle, which may carry a unit.
    Angle,
    /// A component of the translation.
    Translation,
    /// An entry of the last row of a homogeneous transform, which must be 0 0 0 1 (0 0 1 in the
    /// plane).
    LastRow,
}

/// What a name of a form fixes beyond its kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Fixed {
    /// Nothing: the Euler sequence comes from `--seq`, the quaternion order from `--scalar-last`.
    Flags,
    /// This Euler sequence, whatever `--seq` says.
    Sequence(EulerSequence),
    /// This quaternion order, whatever `--scalar-last` says.
    Order(QuatOrder),
}

/// How a name shows in the help.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Listed {
    /// A line of its own, with this text.
    Line(&'static str),
    /// After the name before it, on its line.
    Alias,
    /// Accepted, but not listed (a spelling people type).
    Hidden,
}

/// A name of a form.
#[derive(Clone, Copy, Debug)]
pub struct Name {
    /// The name, lowercase with `-` between words (input is matched case-insensitively, `_` as `-`).
    pub name: &'static str,
    /// What it fixes.
    pub fixed: Fixed,
    /// How it shows in the help.
    pub listed: Listed,
}

/// One value of a form.
#[derive(Clone, Copy, Debug)]
pub struct ValueSpec {
    /// Its name in messages and JSON objects.
    pub name: &'static str,
    /// Its default CSV column.
    pub column: &'static str,
    /// What it is.
    pub role: Role,
}

/// One row: everything about one kind of form. Names, columns and key are those of the default
/// parameters (quaternions w first, Euler ZYX); [`super::Form::item`] adjusts them for the others.
#[derive(Debug)]
pub struct Row {
    pub kind: Kind,
    /// Its names: the first is the canonical one.
    pub names: &'static [Name],
    /// Its values, in order.
    pub values: &'static [ValueSpec],
    /// Its key in a JSON object.
    pub key: &'static str,
    /// How its values are laid out in JSON.
    pub shape: Shape,
    /// What `rot check` measures of its values besides the rotation.
    pub checks: Checks,
}

/// What `rot check` measures of a form's values besides the rotation they give.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Checks {
    /// A matrix block whose rows start at these values: its ‖RᵀR − I‖ and det.
    Matrix([usize; 3]),
    /// A quaternion from this value on: its norm.
    Quat(usize),
    /// A 2×2 matrix block whose rows start at these values: its ‖MᵀM − I‖ and det.
    Matrix2([usize; 2]),
    /// A complex number from this value on: its norm.
    Complex(usize),
    /// Nothing: any values of the form give a rotation.
    None,
}

const fn name(name: &'static str, fixed: Fixed, listed: Listed) -> Name {
    Name {
        name,
        fixed,
        listed,
    }
}

const fn v(name: &'static str, column: &'static str, role: Role) -> ValueSpec {
    ValueSpec { name, column, role }
}

const fn n(name: &'static str) -> ValueSpec {
    v(name, name, Role::Number)
}

const fn t(name: &'static str) -> ValueSpec {
    v(name, name, Role::Translation)
}

use Fixed::{Flags, Order, Sequence};
use Listed::{Alias, Hidden, Line};
use Role::{Angle, LastRow};

const POSE_VALUES: [ValueSpec; 16] = [
    n("r11"),
    n("r12"),
    n("r13"),
    t("tx"),
    n("r21"),
    n("r22"),
    n("r23"),
    t("ty"),
    n("r31"),
    n("r32"),
    n("r33"),
    t("tz"),
    v("p41", "p41", LastRow),
    v("p42", "p42", LastRow),
    v("p43", "p43", LastRow),
    v("p44", "p44", LastRow),
];

/// Every kind of form, in the order of [`Kind`].
pub static TABLE: [Row; 15] = [
    Row {
        kind: Kind::Matrix,
        names: &[
            name(
                "matrix",
                Flags,
                Line("r11 r12 r13 r21 r22 r23 r31 r32 r33 (row-major)"),
            ),
            name("mat", Flags, Alias),
            name("dcm", Flags, Alias),
            name("rotation-matrix", Flags, Hidden),
            name("rotmat", Flags, Hidden),
        ],
        values: &[
            n("r11"),
            n("r12"),
            n("r13"),
            n("r21"),
            n("r22"),
            n("r23"),
            n("r31"),
            n("r32"),
            n("r33"),
        ],
        key: "matrix",
        shape: Shape::Rows(3),
        checks: Checks::Matrix([0, 3, 6]),
    },
    Row {
        kind: Kind::Quat,
        names: &[
            name("quat", Flags, Line("w x y z; x y z w with --scalar-last")),
            name("quaternion", Flags, Alias),
            name("q", Flags, Alias),
            name("quaternions", Flags, Hidden),
            name(
                "wxyz",
                Order(QuatOrder::ScalarFirst),
                Line("w x y z, whatever --scalar-last says"),
            ),
            name(
                "xyzw",
                Order(QuatOrder::ScalarLast),
                Line("x y z w (ROS, TUM, scipy, Eigen's coeffs()), whatever --scalar-last says"),
            ),
        ],
        values: &[
            v("w", "qw", Role::Number),
            v("x", "qx", Role::Number),
            v("y", "qy", Role::Number),
            v("z", "qz", Role::Number),
        ],
        key: "quat",
        shape: Shape::Array,
        checks: Checks::Quat(0),
    },
    Row {
        kind: Kind::AxisAngle,
        names: &[
            name(
                "axis-angle",
                Flags,
                Line("x y z angle (the axis may have any length)"),
            ),
            name("aa", Flags, Alias),
            name("axisangle", Flags, Hidden),
            name("angle-axis", Flags, Hidden),
            name("angleaxis", Flags, Hidden),
        ],
        values: &[
            v("x", "ax", Role::Number),
            v("y", "ay", Role::Number),
            v("z", "az", Role::Number),
            v("angle", "angle", Angle),
        ],
        key: "axis_angle",
        shape: Shape::AxisAngle,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Rotvec,
        names: &[
            name("rotvec", Flags, Line("x y z = angle times the unit axis")),
            name("rv", Flags, Alias),
            name("rotation-vector", Flags, Hidden),
            name("rotvector", Flags, Hidden),
            name("rot-vec", Flags, Hidden),
        ],
        values: &[
            v("x", "rx", Angle),
            v("y", "ry", Angle),
            v("z", "rz", Angle),
        ],
        key: "rotvec",
        shape: Shape::Array,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Euler,
        names: &[
            name(
                "euler",
                Flags,
                Line("three angles in the order of --seq (default ZYX: yaw pitch roll)"),
            ),
            name("euler-angles", Flags, Hidden),
            name(
                "ypr",
                Sequence(EulerSequence::ZYX),
                Line("yaw pitch roll: Euler ZYX, whatever --seq says"),
            ),
            name("yaw-pitch-roll", Sequence(EulerSequence::ZYX), Hidden),
            name(
                "rpy",
                Sequence(EulerSequence::RPY),
                Line("roll pitch yaw about the fixed axes: Euler xyz, the same rotation as ypr"),
            ),
            name("roll-pitch-yaw", Sequence(EulerSequence::RPY), Hidden),
        ],
        values: &[
            v("yaw", "yaw", Angle),
            v("pitch", "pitch", Angle),
            v("roll", "roll", Angle),
        ],
        key: "ypr",
        shape: Shape::Array,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Pose,
        names: &[
            name(
                "pose",
                Flags,
                Line("the 4×4 T = [R t; 0 0 0 1], row-major: r11 r12 r13 tx ... r33 tz 0 0 0 1"),
            ),
            name("transform", Flags, Alias),
        ],
        values: &POSE_VALUES,
        key: "pose",
        shape: Shape::Rows(4),
        checks: Checks::Matrix([0, 4, 8]),
    },
    Row {
        kind: Kind::Pose34,
        names: &[
            name(
                "pose34",
                Flags,
                Line("the first three rows of T (12 values), as KITTI trajectory files hold them"),
            ),
            name("kitti", Flags, Alias),
        ],
        values: POSE_VALUES.split_at(12).0,
        key: "pose34",
        shape: Shape::Rows(4),
        checks: Checks::Matrix([0, 4, 8]),
    },
    Row {
        kind: Kind::Tq,
        names: &[name(
            "tq",
            Flags,
            Line("tx ty tz, then the quaternion (w x y z; x y z w with --scalar-last)"),
        )],
        values: &[
            t("tx"),
            t("ty"),
            t("tz"),
            v("w", "qw", Role::Number),
            v("x", "qx", Role::Number),
            v("y", "qy", Role::Number),
            v("z", "qz", Role::Number),
        ],
        key: "tq",
        shape: Shape::Array,
        checks: Checks::Quat(3),
    },
    Row {
        kind: Kind::TEuler,
        names: &[
            name(
                "t-euler",
                Flags,
                Line("tx ty tz, then Euler angles in --seq (ROS's x y z yaw pitch roll: ZYX)"),
            ),
            name("teuler", Flags, Hidden),
        ],
        values: &[
            t("tx"),
            t("ty"),
            t("tz"),
            v("yaw", "yaw", Angle),
            v("pitch", "pitch", Angle),
            v("roll", "roll", Angle),
        ],
        key: "t_ypr",
        shape: Shape::Array,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Twist,
        names: &[
            name(
                "twist",
                Flags,
                Line("rx ry rz vx vy vz: log T in se(3), the rotation vector then v = J⁻¹t (scipy's exp coords)"),
            ),
            name("exp-coords", Flags, Alias),
            name("se3", Flags, Hidden),
        ],
        values: &[
            v("rx", "rx", Angle),
            v("ry", "ry", Angle),
            v("rz", "rz", Angle),
            t("vx"),
            t("vy"),
            t("vz"),
        ],
        key: "twist",
        shape: Shape::Array,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Angle,
        names: &[
            name(
                "angle",
                Flags,
                Line("θ: a turn in the plane, about z (output in (−π, π])"),
            ),
            name("theta", Flags, Hidden),
            name("so2", Flags, Hidden),
        ],
        values: &[v("theta", "theta", Angle)],
        key: "angle",
        shape: Shape::Number,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Complex,
        names: &[
            name(
                "complex",
                Flags,
                Line("c s: the unit complex number cos θ + i sin θ of a turn in the plane"),
            ),
            name("unit-complex", Flags, Hidden),
        ],
        values: &[n("c"), n("s")],
        key: "complex",
        shape: Shape::Array,
        checks: Checks::Complex(0),
    },
    Row {
        kind: Kind::Matrix2,
        names: &[
            name(
                "matrix2",
                Flags,
                Line("m11 m12 m21 m22: the 2×2 rotation matrix of a turn in the plane"),
            ),
            name("mat2", Flags, Alias),
            name("matrix-2d", Flags, Hidden),
        ],
        values: &[n("m11"), n("m12"), n("m21"), n("m22")],
        key: "matrix2",
        shape: Shape::Rows(2),
        checks: Checks::Matrix2([0, 2]),
    },
    Row {
        kind: Kind::Pose2,
        names: &[
            name(
                "pose2",
                Flags,
                Line("x y θ: a pose in the plane (ROS's Pose2D)"),
            ),
            name("pose2d", Flags, Alias),
            name("se2", Flags, Hidden),
        ],
        values: &[t("x"), t("y"), v("theta", "theta", Angle)],
        key: "pose2",
        shape: Shape::Array,
        checks: Checks::None,
    },
    Row {
        kind: Kind::Pose2Matrix,
        names: &[
            name(
                "pose2-matrix",
                Flags,
                Line("the 3×3 [R t; 0 0 1] of a pose in the plane, row-major: m11 m12 x m21 m22 y 0 0 1"),
            ),
            name("pose2d-matrix", Flags, Hidden),
        ],
        values: &[
            n("m11"),
            n("m12"),
            t("x"),
            n("m21"),
            n("m22"),
            t("y"),
            v("p31", "p31", LastRow),
            v("p32", "p32", LastRow),
            v("p33", "p33", LastRow),
        ],
        key: "pose2_matrix",
        shape: Shape::Rows(3),
        checks: Checks::Matrix2([0, 3]),
    },
];

/// The entries of q⁺ and q⊕, row by row, named alike in CSV and JSON.
const QUAT_LEFT: &[&str] = &[
    "ql11", "ql12", "ql13", "ql14", "ql21", "ql22", "ql23", "ql24", "ql31", "ql32", "ql33", "ql34",
    "ql41", "ql42", "ql43", "ql44",
];
const QUAT_RIGHT: &[&str] = &[
    "qr11", "qr12", "qr13", "qr14", "qr21", "qr22", "qr23", "qr24", "qr31", "qr32", "qr33", "qr34",
    "qr41", "qr42", "qr43", "qr44",
];

/// The outputs that are not forms (`--to` only): their names, help and layout.
pub static OUTPUT_ONLY: [(&str, &str, Item); 2] = [
    (
        "quat-left",
        "the 4×4 left multiplication matrix q⁺ (q_a q_b = q_a⁺ q_b)",
        Item {
            label: "quat-left",
            key: "quat_left",
            columns: QUAT_LEFT,
            names: QUAT_LEFT,
            shape: Shape::Rows(4),
        },
    ),
    (
        "quat-right",
        "the 4×4 right multiplication matrix q⊕ (q_a q_b = q_b⊕ q_a)",
        Item {
            label: "quat-right",
            key: "quat_right",
            columns: QUAT_RIGHT,
            names: QUAT_RIGHT,
            shape: Shape::Rows(4),
        },
    ),
];

/// `--to all`, the one output that is not a record.
pub const ALL: (&str, &str) = (
    "all",
    "everything about one rotation, labelled, for a person",
);

impl Kind {
    /// The row of this kind.
    pub fn row(self) -> &'static Row {
        &TABLE[self as usize]
    }

    /// Whether its forms hold a translation as well as a rotation.
    pub fn is_pose(self) -> bool {
        self.row()
            .values
            .iter()
            .any(|v| v.role == Role::Translation)
    }

    /// Whether some of its values are angles (what its row's roles say; a test checks).
    pub fn has_angles(self) -> bool {
        match self {
            Kind::AxisAngle
            | Kind::Rotvec
            | Kind::Euler
            | Kind::TEuler
            | Kind::Twist
            | Kind::Angle
            | Kind::Pose2 => true,
            Kind::Matrix
            | Kind::Quat
            | Kind::Pose
            | Kind::Pose34
            | Kind::Tq
            | Kind::Complex
            | Kind::Matrix2
            | Kind::Pose2Matrix => false,
        }
    }

    /// Whether its forms are of the plane (SO(2), SE(2)): a turn about z, and a translation in x y.
    pub fn is_planar(self) -> bool {
        matches!(
            self,
            Kind::Angle | Kind::Complex | Kind::Matrix2 | Kind::Pose2 | Kind::Pose2Matrix
        )
    }

    /// Its canonical name.
    pub fn name(self) -> &'static str {
        self.row().names[0].name
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form::layout::every_name;
    use crate::form::Form;

    #[test]
    fn rows_are_in_the_order_of_their_kinds() {
        for (i, row) in TABLE.iter().enumerate() {
            assert_eq!(row.kind as usize, i, "{:?}", row.kind);
            assert!(matches!(row.names[0].listed, Line(_)), "{:?}", row.kind);
            let angles = row.values.iter().any(|v| v.role == Role::Angle);
            assert_eq!(row.kind.has_angles(), angles, "{:?}", row.kind);
            assert_eq!(
                row.values.len(),
                Form::all()
                    .find(|f| f.kind() == row.kind)
                    .unwrap()
                    .value_count()
            );
        }
    }

    #[test]
    fn names_are_unique_and_never_a_sequence() {
        let names: Vec<&str> = every_name().collect();
        for (i, a) in names.iter().enumerate() {
            assert!(!names[..i].contains(a), "{a} twice");
            assert!(a.parse::<EulerSequence>().is_err(), "{a}");
            assert_eq!(*a, a.to_ascii_lowercase().replace('_', "-"), "{a}");
        }
    }
}
