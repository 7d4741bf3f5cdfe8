//! The values of each form, read into a pose through the core and written from one.

use super::order::{AngleOrder, ProperSequence};
use super::{Checks, Form, QuatOrder, Role};
use crate::diag::{ErrorKind, Warning};
use crate::format::shortest;
use crate::rotation::{
    dot, matrix2_defects, matrix_defects, quat_norm, Angle, AngleUnit, Pose, QuatSign, Reading,
    Rotation, RotationError,
};
use crate::value::Value;
use std::f64::consts::TAU;

/// How values are read and written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FormOptions {
    /// The unit of angles written without one, and of output angles.
    pub unit: AngleUnit,
    /// ‖RᵀR − I‖_F of a matrix and |‖q‖ − 1| of a quaternion above which a warning is given.
    pub tolerance: f64,
    /// The uncertainty (radians) of the first and third Euler angles above which a warning is given.
    pub gimbal_tolerance: f64,
    /// The sign of output quaternions.
    pub quat_sign: QuatSign,
    /// Matrices (and the 3×3 blocks of poses) are frame transformations C = Rᵀ, and pose matrices
    /// the transformation of coordinates [C, −C t]: `--passive`.
    pub passive: bool,
    /// A rotation or pose in space written in a planar form keeps its yaw and drops its tilt and
    /// height, with a warning, where without it a tilt or height past the tolerance is an error:
    /// `--project`.
    pub project: bool,
}

impl Default for FormOptions {
    fn default() -> FormOptions {
        FormOptions {
            unit: AngleUnit::Radians,
            tolerance: 1e-5,
            gimbal_tolerance: 1e-6,
            quat_sign: QuatSign::Positive,
            passive: false,
            project: false,
        }
    }
}

/// Why values do not give a rotation in a form.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum FormError {
    /// The wrong number of values.
    #[error("{form} takes {} value{} ({}), got {got}", form.value_count(), if form.value_count() == 1 { "" } else { "s" }, form.item().names.join(" "))]
    Count {
        form: Form,
        /// How many values there were.
        got: usize,
    },
    /// A unit on a value that is not an angle.
    #[error("value {} ({}) of {form} is not an angle and takes no unit", index + 1, form.item().names[*index])]
    Unit {
        form: Form,
        /// The place of the value, from 0.
        index: usize,
    },
    /// The values are not a rotation.
    #[error(transparent)]
    Rotation(#[from] RotationError),
    /// The last row of a homogeneous pose is not 0 0 0 1 (0 0 1 in the plane).
    #[error("the last row of a {} must be {want}, got {}", if *want == "0 0 1" { "planar pose" } else { "pose" }, got.join(" "))]
    LastRow {
        /// What it must be.
        want: &'static str,
        /// What it is.
        got: Vec<String>,
    },
    /// A rotation or pose in space, written in a planar form, that is not in the plane.
    #[error("{}", out_of_plane(*tilt, *roll_pitch, *height))]
    OutOfPlane {
        /// The angle between z and R z, in radians.
        tilt: f64,
        /// Its roll and pitch (ZYX), in radians.
        roll_pitch: [f64; 2],
        /// Its height tz (0 for a rotation).
        height: f64,
    },
    /// `--angle-order` with a sequence that turns about one axis twice.
    #[error(transparent)]
    AngleOrder(#[from] ProperSequence),
}

impl FormError {
    /// The kind of the error, for summaries.
    pub fn kind(&self) -> ErrorKind {
        match self {
            FormError::Count { .. } => ErrorKind::WrongCount,
            FormError::Unit { .. } => ErrorKind::BadValue,
            FormError::Rotation(_) => ErrorKind::NotARotation,
            FormError::LastRow { .. } => ErrorKind::NotAPose,
            FormError::OutOfPlane { .. } => ErrorKind::OutOfPlane,
            FormError::AngleOrder(_) => ErrorKind::BadValue,
        }
    }
}

/// A pose read from a form's values: how far off the values were ([`Reading::error`]) and the
/// warning they deserve.
#[derive(Clone, Debug, PartialEq)]
pub struct Read {
    /// The pose (a rotation form: with no translation).
    pub pose: Pose,
    /// The input's own error, in radians of rotation.
    pub error: f64,
    /// What was not quite right about the values.
    pub warning: Option<Warning>,
}

/// The message of [`FormError::OutOfPlane`].
fn out_of_plane(tilt: f64, [roll, pitch]: [f64; 2], height: f64) -> String {
    let degrees =
        |a: f64| crate::format::short(crate::rotation::from_radians(a, AngleUnit::Degrees));
    let mut what = Vec::new();
    if tilt > 0.0 {
        what.push(format!(
            "tilts z by {}° (roll {}°, pitch {}°, ZYX)",
            degrees(tilt),
            degrees(roll),
            degrees(pitch)
        ));
    }
    if height != 0.0 {
        what.push(format!("is {} off the plane (tz)", shortest(height)));
    }
    format!(
        "not in the plane: it {}, past the tolerance; a planar form holds a turn about z and x y; add --project to keep the yaw and drop the rest, or write a form in space",
        what.join(" and ")
    )
}

/// What `rot check` measures of a form's values before they are read: how far the matrix is from
/// orthogonal, or the quaternion from unit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Defects {
    /// A matrix (or a pose's rotation block): ‖MᵀM − I‖_F and det M.
    Matrix {
        /// ‖MᵀM − I‖_F.
        orthogonality: f64,
        /// det M.
        det: f64,
    },
    /// A quaternion (or a pose's): ‖q‖.
    Quat {
        /// ‖q‖.
        norm: f64,
    },
    /// Angles and axes, which every finite value describes a rotation with.
    None,
}

/// The angle of a value, in its own unit or the default, and the warning it deserves: an angle past
/// a turn read as radians is most often degrees without their unit.
pub fn angle_of(v: Value, options: &FormOptions) -> (Angle, Option<Warning>) {
    let unit = v.unit.unwrap_or(options.unit);
    let large = v.unit.is_none() && unit == AngleUnit::Radians && v.number.abs() > TAU;
    (
        Angle {
            value: v.number,
            unit,
        },
        large.then_some(Warning::LargeAngle { value: v.number }),
    )
}

/// Where the quaternion's components stand among four values: w, x, y, z.
fn quat_indices(order: QuatOrder) -> [usize; 4] {
    match order {
        QuatOrder::ScalarFirst => [0, 1, 2, 3],
        QuatOrder::ScalarLast => [3, 0, 1, 2],
    }
}

impl Form {
    /// The pose that `values` describe in this form (a rotation form: with no translation).
    #[inline(always)]
    pub fn read(&self, values: &[Value], options: &FormOptions) -> Result<Read, FormError> {
        if values.len() != self.value_count() {
            return Err(FormError::Count {
                form: *self,
                got: values.len(),
            });
        }
        // Most values have no unit: one pass over them tells.
        if values.iter().any(|v| v.unit.is_some()) {
            self.check_units(values)?;
        }
        let x = |i: usize| values[i].number;
        let angle = |i: usize| angle_of(values[i], options).0;
        let exact = |r: Result<Rotation, RotationError>| {
            r.map(|rotation| Reading {
                rotation,
                error: f64::EPSILON,
                warning: None,
            })
        };
        let quat = |at: usize, order: QuatOrder| {
            let [w, i, j, k] = quat_indices(order).map(|n| x(at + n));
            Rotation::from_quat([w, i, j, k], options.tolerance)
        };
        let euler = |at: usize, seq, order: Option<AngleOrder>| -> Result<Reading, FormError> {
            let angles = match order {
                None => [angle(at), angle(at + 1), angle(at + 2)],
                Some(order) => order.places(seq)?.map(|(k, negated)| {
                    let a = angle(at + k);
                    Angle {
                        value: if negated { -a.value } else { a.value },
                        ..a
                    }
                }),
            };
            Ok(exact(Rotation::from_euler(seq, angles))?)
        };
        // A 3×3 block whose rows start at `rows`; a passive matrix's is C = Rᵀ (a pose's is read as
        // it is, and the pose inverted).
        let block = |[a, b, c]: [usize; 3], passive: bool| {
            let m = [
                [x(a), x(a + 1), x(a + 2)],
                [x(b), x(b + 1), x(b + 2)],
                [x(c), x(c + 1), x(c + 2)],
            ];
            if passive {
                transposed(m)
            } else {
                m
            }
        };
        let translation = |t: [usize; 3]| match t.map(x) {
            t if t.iter().all(|c| c.is_finite()) => Ok(t),
            _ => Err(FormError::Rotation(RotationError::NotFinite {
                what: "translation",
            })),
        };
        let none = [0.0; 3];
        let (reading, t) = match self {
            Form::Matrix => (
                Rotation::from_matrix(block([0, 3, 6], options.passive), options.tolerance)?,
                none,
            ),
            Form::Quat(order) => (quat(0, *order)?, none),
            Form::AxisAngle => (
                exact(Rotation::from_axis_angle([x(0), x(1), x(2)], angle(3)))?,
                none,
            ),
            Form::Rotvec => {
                let (phi, unit) = one_unit([angle(0), angle(1), angle(2)]);
                (exact(Rotation::from_rotvec(phi, unit))?, none)
            }
            Form::Euler(seq, order) => (euler(0, *seq, *order)?, none),
            Form::Pose | Form::Pose34 => {
                let t = translation([3, 7, 11])?;
                if *self == Form::Pose && [x(12), x(13), x(14), x(15)] != [0.0, 0.0, 0.0, 1.0] {
                    return Err(last_row("0 0 0 1", &values[12..]));
                }
                let reading = Rotation::from_matrix(block([0, 4, 8], false), options.tolerance)?;
                homogeneous(reading, t, options.passive)
            }
            Form::Tq(order) => (quat(3, *order)?, translation([0, 1, 2])?),
            Form::TEuler(seq, order) => (euler(3, *seq, *order)?, translation([0, 1, 2])?),
            Form::Twist => {
                let (phi, unit) = one_unit([angle(0), angle(1), angle(2)]);
                let twist = [phi[0], phi[1], phi[2], x(3), x(4), x(5)];
                let pose = Pose::from_twist(twist, unit)?;
                (
                    Reading {
                        rotation: pose.rotation,
                        error: f64::EPSILON,
                        warning: None,
                    },
                    pose.translation,
                )
            }
            Form::Angle | Form::Complex | Form::Matrix2 | Form::Pose2 | Form::Pose2Matrix => {
                self.read_planar(values, options)?
            }
        };
        let warning = match reading.warning {
            Some(w) => Some(Warning::Rotation(w)),
            None if options.unit == AngleUnit::Radians && self.kind().has_angles() => {
                self.large_angle(values, options)
            }
            None => None,
        };
        Ok(Read {
            pose: Pose::new(reading.rotation, t),
            error: reading.error,
            warning,
        })
    }

    /// The turn about z and the translation (x, y, 0) of a planar form's values (apart from the
    /// forms in space, which the streams of most runs are: their reading stays as short).
    #[inline(never)]
    fn read_planar(
        &self,
        values: &[Value],
        options: &FormOptions,
    ) -> Result<(Reading, [f64; 3]), FormError> {
        let x = |i: usize| values[i].number;
        let turn = |i: usize| {
            Rotation::from_angle(angle_of(values[i], options).0).map(|rotation| Reading {
                rotation,
                error: f64::EPSILON,
                warning: None,
            })
        };
        // The 2×2 block whose rows start at `rows`, transposed where passive.
        let block = |[a, b]: [usize; 2], passive: bool| {
            let m = [[x(a), x(a + 1)], [x(b), x(b + 1)]];
            if passive {
                [[m[0][0], m[1][0]], [m[0][1], m[1][1]]]
            } else {
                m
            }
        };
        let translation = |a: usize, b: usize| match [x(a), x(b)] {
            [tx, ty] if tx.is_finite() && ty.is_finite() => Ok([tx, ty, 0.0]),
            _ => Err(FormError::Rotation(RotationError::NotFinite {
                what: "translation",
            })),
        };
        let tolerance = options.tolerance;
        Ok(match self {
            Form::Angle => (turn(0)?, [0.0; 3]),
            Form::Complex => (Rotation::from_complex([x(0), x(1)], tolerance)?, [0.0; 3]),
            Form::Matrix2 => (
                Rotation::from_matrix2(block([0, 2], options.passive), tolerance)?,
                [0.0; 3],
            ),
            Form::Pose2 => (turn(2)?, translation(0, 1)?),
            Form::Pose2Matrix => {
                let t = translation(2, 5)?;
                if [x(6), x(7), x(8)] != [0.0, 0.0, 1.0] {
                    return Err(last_row("0 0 1", &values[6..]));
                }
                let reading = Rotation::from_matrix2(block([0, 3], false), tolerance)?;
                homogeneous(reading, t, options.passive)
            }
            _ => unreachable!("{self} is not planar"),
        })
    }

    /// Refuses a unit on a value that is not an angle.
    #[cold]
    fn check_units(&self, values: &[Value]) -> Result<(), FormError> {
        let specs = self.kind().row().values;
        match values
            .iter()
            .zip(specs)
            .position(|(v, spec)| v.unit.is_some() && spec.role != Role::Angle)
        {
            Some(index) => Err(FormError::Unit { form: *self, index }),
            None => Ok(()),
        }
    }

    /// The warning of the first angle past a turn, read as radians: most often degrees without their
    /// unit.
    fn large_angle(&self, values: &[Value], options: &FormOptions) -> Option<Warning> {
        let specs = self.kind().row().values;
        values
            .iter()
            .zip(specs)
            .filter(|(_, spec)| spec.role == Role::Angle)
            .find_map(|(v, _)| angle_of(*v, options).1)
    }

    /// How far the values are from a rotation, for `rot check` (the values are of the right count).
    pub fn defects(&self, values: &[Value]) -> Defects {
        let x = |i: usize| values[i].number;
        let matrix = |rows: [usize; 3]| {
            let (orthogonality, det) = matrix_defects(rows.map(|r| [x(r), x(r + 1), x(r + 2)]));
            Defects::Matrix { orthogonality, det }
        };
        let quat = |at: usize| Defects::Quat {
            norm: quat_norm([x(at), x(at + 1), x(at + 2), x(at + 3)]),
        };
        match self.kind().row().checks {
            Checks::Matrix(rows) => matrix(rows),
            Checks::Quat(at) => quat(at),
            Checks::Matrix2([a, b]) => {
                let (orthogonality, det) = matrix2_defects([[x(a), x(a + 1)], [x(b), x(b + 1)]]);
                Defects::Matrix { orthogonality, det }
            }
            Checks::Complex(at) => Defects::Quat {
                norm: quat_norm([x(at), x(at + 1), 0.0, 0.0]),
            },
            Checks::None => Defects::None,
        }
    }

    /// Writes the values of `pose` in this form into `out` (which has [`Form::value_count`] places),
    /// and returns the warning the output deserves, if any: gimbal lock, judged against the input's
    /// own error `input_error`, or a projection to the plane. A rotation form writes the rotation
    /// alone. A planar form refuses a pose in space that is not in the plane, unless
    /// [`FormOptions::project`] says to project it.
    #[inline(always)]
    pub fn write(
        &self,
        pose: &Pose,
        input_error: f64,
        options: &FormOptions,
        out: &mut [f64],
    ) -> Result<Option<crate::rotation::Warning>, FormError> {
        if self.is_planar() {
            let projected = in_plane(pose, self.is_pose(), options)?;
            self.write_planar(pose, options, out);
            return Ok(projected);
        }
        Ok(self.write_space(pose, input_error, options, out))
    }

    /// Writes a planar form: the turn about z of the rotation (its yaw), and x y.
    #[inline]
    fn write_planar(&self, pose: &Pose, options: &FormOptions, out: &mut [f64]) {
        let [x, y, _] = pose.translation;
        let angle = || pose.rotation.to_angle(options.unit);
        let [c, s] = match self {
            Form::Angle | Form::Pose2 => [0.0; 2],
            _ => pose.rotation.to_complex(),
        };
        match self {
            Form::Angle => out[0] = angle(),
            Form::Complex => out.copy_from_slice(&[c, s]),
            Form::Matrix2 if options.passive => out.copy_from_slice(&[c, s, -s, c]),
            Form::Matrix2 => out.copy_from_slice(&[c, -s, s, c]),
            Form::Pose2 => out.copy_from_slice(&[x, y, angle()]),
            Form::Pose2Matrix if options.passive => {
                // The transformation of coordinates [C, −C t] of the pose in the plane (projected
                // first, then inverted).
                let [px, py] = [dot([c, s], [x, y]), dot([-s, c], [x, y])];
                out.copy_from_slice(&[c, s, -px, -s, c, -py, 0.0, 0.0, 1.0]);
            }
            Form::Pose2Matrix => out.copy_from_slice(&[c, -s, x, s, c, y, 0.0, 0.0, 1.0]),
            _ => unreachable!("{self} is not planar"),
        }
    }

    /// Writes a form in space.
    #[inline(always)]
    fn write_space(
        &self,
        pose: &Pose,
        input_error: f64,
        options: &FormOptions,
        out: &mut [f64],
    ) -> Option<crate::rotation::Warning> {
        let rotation = &pose.rotation;
        let quat = |order: QuatOrder, out: &mut [f64]| {
            let q = rotation.to_quat(options.quat_sign);
            for (n, i) in quat_indices(order).into_iter().enumerate() {
                out[i] = q[n];
            }
        };
        let euler = |seq, order: Option<AngleOrder>, out: &mut [f64]| {
            let e = rotation.to_euler(seq, options.unit);
            out.copy_from_slice(&match order {
                Some(order) => order.written(seq, e.angles, options.unit),
                None => e.angles,
            });
            e.warning(options.gimbal_tolerance, input_error)
        };
        match self {
            Form::Matrix => {
                for (o, v) in out
                    .iter_mut()
                    .zip(options.matrix(rotation).into_iter().flatten())
                {
                    *o = v;
                }
            }
            Form::Quat(order) => quat(*order, out),
            Form::AxisAngle => {
                let ([x, y, z], angle) = rotation.to_axis_angle(options.unit);
                out.copy_from_slice(&[x, y, z, angle]);
            }
            Form::Rotvec => out.copy_from_slice(&rotation.to_rotvec(options.unit)),
            Form::Euler(seq, order) => return euler(*seq, *order, out),
            Form::Pose | Form::Pose34 => {
                let pose = if options.passive {
                    pose.inverse()
                } else {
                    *pose
                };
                let [r1, r2, r3] = pose.rotation.to_matrix();
                let [tx, ty, tz] = pose.translation;
                let rows = [
                    r1[0], r1[1], r1[2], tx, r2[0], r2[1], r2[2], ty, r3[0], r3[1], r3[2], tz, 0.0,
                    0.0, 0.0, 1.0,
                ];
                let n = out.len();
                out.copy_from_slice(&rows[..n]);
            }
            Form::Tq(order) => {
                out[..3].copy_from_slice(&pose.translation);
                quat(*order, &mut out[3..]);
            }
            Form::TEuler(seq, order) => {
                out[..3].copy_from_slice(&pose.translation);
                return euler(*seq, *order, &mut out[3..]);
            }
            Form::Twist => out.copy_from_slice(&pose.to_twist(options.unit)),
            Form::Angle | Form::Complex | Form::Matrix2 | Form::Pose2 | Form::Pose2Matrix => {
                unreachable!("{self} is planar")
            }
        }
        None
    }
}

/// The rotation and translation of a homogeneous pose read: with `--passive` the values are the
/// transformation of coordinates [C, c], which maps world coordinates to the body's, and the pose
/// is its inverse.
fn homogeneous(reading: Reading, t: [f64; 3], passive: bool) -> (Reading, [f64; 3]) {
    if passive {
        let pose = Pose::new(reading.rotation, t).inverse();
        (
            Reading {
                rotation: pose.rotation,
                ..reading
            },
            pose.translation,
        )
    } else {
        (reading, t)
    }
}

/// The error of a last row that is not `want`.
fn last_row(want: &'static str, row: &[Value]) -> FormError {
    FormError::LastRow {
        want,
        got: row.iter().map(|v| shortest(v.number)).collect(),
    }
}

/// Whether `pose` may be written in a planar form: a rotation about z (within the tolerance, in
/// radians of tilt) and, where the form holds a translation, at height 0 (within the tolerance, in
/// the translation's unit: a height is dropped only where it is below what is noise at any scale).
/// Past them it is an error, or with `--project` a warning of what is dropped.
fn in_plane(
    pose: &Pose,
    with_height: bool,
    options: &FormOptions,
) -> Result<Option<crate::rotation::Warning>, FormError> {
    let tilt = pose.rotation.tilt();
    let t = pose.translation;
    let height = if with_height { t[2] } else { 0.0 };
    if tilt <= options.tolerance && height.abs() <= options.tolerance {
        return Ok(None);
    }
    let ypr = pose
        .rotation
        .to_euler(crate::rotation::EulerSequence::ZYX, AngleUnit::Radians);
    let roll_pitch = [ypr.angles[2], ypr.angles[1]];
    if options.project {
        Ok(Some(crate::rotation::Warning::Projected {
            roll_pitch,
            height,
        }))
    } else {
        Err(FormError::OutOfPlane {
            tilt,
            roll_pitch,
            height,
        })
    }
}

/// The components of a rotation vector in one unit (a zero is zero in any), so that degrees are
/// reduced exactly: theirs where they share one, else radians.
fn one_unit(angles: [Angle; 3]) -> ([f64; 3], AngleUnit) {
    let unit = angles
        .iter()
        .find(|a| a.value != 0.0)
        .map_or(angles[0].unit, |a| a.unit);
    if angles.iter().all(|a| a.unit == unit || a.value == 0.0) {
        (angles.map(|a| a.value), unit)
    } else {
        (angles.map(Angle::to_radians), AngleUnit::Radians)
    }
}

fn transposed(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
    std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
}

impl FormOptions {
    /// The matrix a rotation is written as: R, or with `--passive` C = Rᵀ.
    pub fn matrix(&self, rotation: &Rotation) -> [[f64; 3]; 3] {
        let m = rotation.to_matrix();
        if self.passive {
            transposed(m)
        } else {
            m
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::EulerSequence;

    #[test]
    fn units_only_on_angles() {
        let o = FormOptions::default();
        let deg = |x| Value {
            number: x,
            unit: Some(AngleUnit::Degrees),
        };
        let q = Form::Quat(QuatOrder::ScalarFirst);
        let v = [
            Value::plain(1.0),
            Value::plain(0.0),
            deg(0.0),
            Value::plain(0.0),
        ];
        assert_eq!(q.read(&v, &o), Err(FormError::Unit { form: q, index: 2 }));
        assert_eq!(
            q.read(&v, &o).unwrap_err().to_string(),
            "value 3 (y) of quat is not an angle and takes no unit"
        );
        let v = [
            Value::plain(0.0),
            Value::plain(0.0),
            Value::plain(1.0),
            deg(90.0),
        ];
        let r = Form::AxisAngle.read(&v, &o).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(
            r.pose.rotation.to_quat(QuatSign::Positive),
            [h, 0.0, 0.0, h]
        );
        assert_eq!(r.error, f64::EPSILON);
    }

    #[test]
    fn quaternion_orders() {
        let o = FormOptions::default();
        let v = [0.0, 0.0, 0.6, 0.8].map(Value::plain);
        let last = Form::Quat(QuatOrder::ScalarLast).read(&v, &o).unwrap();
        assert_eq!(
            last.pose.rotation.to_quat(QuatSign::Keep),
            [0.8, 0.0, 0.0, 0.6]
        );
        let mut out = [0.0; 4];
        let write = |form: Form, out: &mut [f64]| form.write(&last.pose, 0.0, &o, out).unwrap();
        write(Form::Quat(QuatOrder::ScalarLast), &mut out);
        assert_eq!(out, [0.0, 0.0, 0.6, 0.8]);
        write(Form::Quat(QuatOrder::ScalarFirst), &mut out);
        assert_eq!(out, [0.8, 0.0, 0.0, 0.6]);
    }

    #[test]
    fn angles_past_a_turn_in_radians_are_warned_about() {
        let o = FormOptions::default();
        let ypr = Form::Euler(EulerSequence::ZYX, None);
        let r = ypr.read(&[90.0, 0.0, 0.0].map(Value::plain), &o).unwrap();
        assert_eq!(r.warning, Some(Warning::LargeAngle { value: 90.0 }));
        let r = ypr.read(&[6.0, -6.2, 0.0].map(Value::plain), &o).unwrap();
        assert_eq!(r.warning, None);
        let deg = FormOptions {
            unit: AngleUnit::Degrees,
            ..o
        };
        assert_eq!(
            ypr.read(&[90.0, 0.0, 0.0].map(Value::plain), &deg)
                .unwrap()
                .warning,
            None
        );
    }

    #[test]
    fn defects_of_matrices_and_quaternions() {
        let v = |xs: &[f64]| xs.iter().map(|&x| Value::plain(x)).collect::<Vec<_>>();
        let reflection = v(&[1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, -1.0]);
        assert_eq!(
            Form::Matrix.defects(&reflection),
            Defects::Matrix {
                orthogonality: 0.0,
                det: -1.0
            }
        );
        let tq = v(&[1.0, 2.0, 3.0, 2.0, 0.0, 0.0, 0.0]);
        assert_eq!(
            Form::Tq(QuatOrder::ScalarFirst).defects(&tq),
            Defects::Quat { norm: 2.0 }
        );
        let pose34 = v(&[1.0, 0.0, 0.0, 5.0, 0.0, 2.0, 0.0, 6.0, 0.0, 0.0, 1.0, 7.0]);
        let Defects::Matrix { det, .. } = Form::Pose34.defects(&pose34) else {
            panic!()
        };
        assert_eq!(det, 2.0);
    }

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

    fn any_form() -> impl Strategy<Value = Form> {
        prop::sample::select(Form::all().collect::<Vec<_>>())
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
            if let Ok(read) = from.read(&values, &options) {
                let q = read.pose.rotation.to_quat(QuatSign::Keep);
                let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
                prop_assert!((n - 1.0).abs() < 1e-15, "{q:?}");
                prop_assert!(read.error >= f64::EPSILON && read.error.is_finite());
                for to in Form::all() {
                    // (A twist's v is up to π/2 times |t|: past the largest double for a
                    // translation past 1.1e308.)
                    if to == Form::Twist && read.pose.translation.iter().any(|t| t.abs() > 1e307) {
                        continue;
                    }
                    let mut out = [0.0; 16];
                    let written = to.write(&read.pose, read.error, &options, &mut out[..to.value_count()]);
                    if let Err(e) = written {
                        // Only a planar form refuses, what is not in the plane.
                        prop_assert!(to.is_planar() && matches!(e, FormError::OutOfPlane { .. }), "{to}: {e}");
                        continue;
                    }
                    prop_assert!(out.iter().all(|x| x.is_finite()), "{to}: {out:?}");
                }
            }
        }
    }
}
