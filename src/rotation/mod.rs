//! The rotation core: one [`Rotation`] type and the exact conversions from and to every form.
//!
//! All rotation mathematics of `rot` lives in this module. A rotation is an element of SO(3) read
//! actively (§2.2): it turns a vector, `v = R v′`. It is stored as a unit quaternion `q = [s, v]`
//! (§3.3.2) whose sign is the one it was made with; outputs choose a sign by policy ([`QuatSign`]).
//!
//! Each form has a validating constructor (`from_*`), which returns a [`Warning`] when the input was
//! accepted but is not what it claims to be, and an exact extraction (`to_*`). The delicate extractions
//! (matrix → quaternion, angles, Euler angles) are our own and hold a few ulp everywhere, including next
//! to the singularities, where nalgebra's built-ins do not.

mod angle;
mod atan;
mod axes;
mod axis_angle;
mod dd;
mod euler;
mod matrix;
mod mean;
mod ops;
mod planar;
mod pose;
mod quat;
mod random;
mod rotvec;
mod twist;
mod umeyama;

pub use angle::{from_radians, unwrapped, Angle, AngleUnit};
pub use axes::{AxisMap, Reexpression};
pub use euler::{Axis, EulerAngles, EulerSequence, ParseSequenceError};
pub use matrix::matrix_defects;
pub use mean::{Average, Mean, MeanError};
pub(crate) use ops::dot;
pub use ops::hat;
pub use planar::matrix2_defects;
pub use pose::Pose;
pub use quat::{quat_norm, QuatSign};
pub use random::Draw;
pub use umeyama::{umeyama, yaw_between, AlignError, Moments, Similarity};

use crate::format::{short, shortest};
use dd::Dd;
use std::fmt;

/// A rotation read from values that need not describe one exactly (a matrix, a quaternion): the
/// rotation they are nearest to, how far off they were, and the warning that deserves.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reading {
    /// The rotation nearest to the values.
    pub rotation: Rotation,
    /// The input's own error, in radians of rotation: what its distance from a rotation says the
    /// values may be off by, and at least one ulp (f64::EPSILON) for values that are exact.
    pub error: f64,
    /// A warning where the values were off by more than the tolerance.
    pub warning: Option<Warning>,
}

/// A rotation: one element of SO(3), read actively.
#[derive(Clone, Copy, Debug)]
pub struct Rotation {
    held: Held,
}

impl PartialEq for Rotation {
    /// The same rotation, with the same quaternion sign (a turn in the plane: the same complex
    /// number, whatever angle it keeps; held in the plane and in space: the same quaternion).
    fn eq(&self, other: &Rotation) -> bool {
        match (self.held, other.held) {
            (Held::Plane(a), Held::Plane(b)) => a.cs() == b.cs(),
            _ => self.wxyz() == other.wxyz(),
        }
    }
}

/// How a rotation is held: a unit quaternion, or, for a turn about z made in the plane (a planar
/// form's values, and what planar operations make of them), the unit complex number of §3.3.1, so
/// that planar values go through the core without a detour through half angles.
#[derive(Clone, Copy, Debug)]
enum Held {
    /// The unit quaternion, with the sign it was made with, as double-doubles: the high parts are
    /// the quaternion rounded (unit to rounding), the low parts what a computation in double-double
    /// (Euler angles, a composition, a normalization) kept beyond it, zero where there was nothing.
    Space([Dd; 4]),
    /// The turn by θ about z as (cos θ, sin θ) in double-double (as read where it was read unit to
    /// 2 ε), with θ where it is known.
    Plane(planar::Turn),
}

/// Why values do not describe a rotation at all.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RotationError {
    /// An input value is NaN or infinite.
    #[error("the {what} has a value that is not a finite number")]
    NotFinite {
        /// Which input it was.
        what: &'static str,
    },
    /// A matrix with det ≤ 0: a reflection, or singular.
    #[error("the matrix is not a rotation: its determinant is {det} ({})", if *det < 0.0 { "a reflection" } else { "singular" })]
    NotARotation {
        /// The determinant: negative for a reflection, zero for a singular matrix.
        det: f64,
    },
    /// A quaternion of norm zero.
    #[error("the quaternion is zero, which is no rotation")]
    ZeroQuaternion,
    /// A complex number of norm zero.
    #[error("the complex number is zero, which is no rotation")]
    ZeroComplex,
    /// An axis-angle pair with a zero axis and a non-zero angle.
    #[error("the axis is zero but the angle is not, so the axis of the turn is unknown")]
    ZeroAxis,
    /// An up direction along the forward one.
    #[error("the up direction is parallel to forward, which leaves the turn about forward unknown; give an up direction across it")]
    UpAlongForward,
    /// A direction given as the zero vector.
    #[error("the {what} is the zero vector, which has no direction")]
    ZeroDirection {
        /// Which direction it was.
        what: &'static str,
    },
}

/// Input that was accepted, but is not quite what it claims to be, or output that should be read with
/// care. Every variant says what was done about it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Warning {
    /// A matrix whose ‖RᵀR − I‖_F exceeds the tolerance; its nearest rotation was used.
    NonOrthogonal {
        /// ‖RᵀR − I‖_F of the matrix as given.
        error: f64,
        /// Its determinant (positive: a matrix with det ≤ 0 is an error).
        det: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
    /// A quaternion whose norm is off 1 by more than the tolerance; it was normalized.
    NonUnitQuaternion {
        /// The norm ‖q‖ of the quaternion as given.
        norm: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
    /// A complex number whose norm is off 1 by more than the tolerance; it was normalized.
    NonUnitComplex {
        /// The norm |c + i s| as given.
        norm: f64,
        /// The tolerance it exceeded.
        tolerance: f64,
    },
    /// A rotation or pose in space written in a planar form with `--project`: its turn about z (the
    /// yaw) is kept, and what tilts it out of the plane is dropped.
    Projected {
        /// The roll and pitch dropped (ZYX), in radians.
        roll_pitch: [f64; 2],
        /// The height tz dropped.
        height: f64,
    },
    /// Euler output whose first and third angles are uncertain by more than the gimbal tolerance: the
    /// middle angle is at or near the singularity of the sequence (gimbal lock, §3.2, §A.2), which
    /// multiplies the input's own error.
    GimbalLock {
        /// The sequence the angles were asked in.
        sequence: EulerSequence,
        /// The middle angle, in radians.
        middle: f64,
        /// Its distance to the singular value, in radians.
        distance: f64,
        /// How far the first and third angles may be off, in radians: the input's error divided by
        /// the sine of the distance (infinite at the singularity itself).
        uncertainty: f64,
        /// The input's own error, in radians of rotation ([`Reading::error`]).
        input_error: f64,
    },
}

impl Warning {
    /// A short name of the kind of warning, for summaries ("gimbal lock", ...).
    pub fn kind(&self) -> &'static str {
        match self {
            Warning::NonOrthogonal { .. } => "non-orthogonal matrix",
            Warning::NonUnitQuaternion { .. } => "non-unit quaternion",
            Warning::NonUnitComplex { .. } => "non-unit complex number",
            Warning::Projected { .. } => "projected to the plane",
            Warning::GimbalLock { .. } => "gimbal lock",
        }
    }
}

impl fmt::Display for Warning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Warning::NonOrthogonal {
                error,
                det,
                tolerance,
            } => write!(
                f,
                "matrix is not orthogonal: ‖RᵀR − I‖ = {} (tolerance {}), det = {}; using the \
                 nearest rotation",
                short(error),
                short(tolerance),
                shortest(det),
            ),
            Warning::NonUnitQuaternion { norm, tolerance } => write!(
                f,
                "quaternion norm is {} (off 1 by {}, tolerance {}); normalized",
                shortest(norm),
                short((norm - 1.0).abs()),
                short(tolerance)
            ),
            Warning::NonUnitComplex { norm, tolerance } => write!(
                f,
                "complex number norm is {} (off 1 by {}, tolerance {}); normalized",
                shortest(norm),
                short((norm - 1.0).abs()),
                short(tolerance)
            ),
            Warning::Projected {
                roll_pitch: [roll, pitch],
                height,
            } => {
                let mut dropped = Vec::new();
                if roll != 0.0 || pitch != 0.0 {
                    // (Sizes: to 4 digits, as the tilt they make.)
                    let size = |a: f64| {
                        format!(
                            "{} rad ({}°)",
                            short(a),
                            short(from_radians(a, AngleUnit::Degrees))
                        )
                    };
                    dropped.push(format!(
                        "roll {} and pitch {} (ZYX)",
                        size(roll),
                        size(pitch)
                    ));
                }
                if height != 0.0 {
                    dropped.push(format!("the height tz = {}", shortest(height)));
                }
                write!(
                    f,
                    "projected to the plane (--project): the turn about z is kept; dropped {}",
                    dropped.join(" and ")
                )
            }
            Warning::GimbalLock {
                sequence,
                middle,
                distance,
                uncertainty,
                input_error,
            } => {
                let singular = match (sequence.is_proper(), middle > 0.0, middle > 1.0) {
                    (false, true, _) => "90°",
                    (false, false, _) => "−90°",
                    (true, _, false) => "0°",
                    (true, _, true) => "180°",
                };
                write!(
                    f,
                    "gimbal lock: {sequence} middle angle {}",
                    fmt_angle(middle)
                )?;
                if distance == 0.0 {
                    write!(
                        f,
                        " is at the singularity: the first and third angles are not determined \
                         apart, so the third is set to 0"
                    )
                } else if uncertainty >= std::f64::consts::PI {
                    write!(
                        f,
                        " is {} rad from the singularity at {singular}, so close that the first and \
                         third angles are not determined apart: the input's own error ({}) over \
                         sin {} exceeds π; the rotation they give is as exact as the input",
                        short(distance),
                        short(input_error),
                        short(distance),
                    )
                } else {
                    write!(
                        f,
                        " is {} rad from the singularity at {singular}, where the first and third \
                         angles are uncertain by about {} rad ({}°): the input's own error ({}) over \
                         sin {}; the rotation they give is as exact as the input",
                        short(distance),
                        short(uncertainty),
                        short(from_radians(uncertainty, AngleUnit::Degrees)),
                        short(input_error),
                        short(distance),
                    )
                }
            }
        }
    }
}

/// An angle for a message: radians, and degrees in parentheses, each the shortest decimal that reads
/// back to the same number.
fn fmt_angle(radians: f64) -> String {
    format!(
        "{} rad ({}°)",
        shortest(radians),
        shortest(from_radians(radians, AngleUnit::Degrees))
    )
}

impl Rotation {
    /// The identity rotation, the turn by no angle.
    ///
    /// ```
    /// use rot::rotation::{AngleUnit, Rotation};
    ///
    /// let r = Rotation::identity();
    /// assert_eq!(r.apply([1.0, 2.0, 3.0]), [1.0, 2.0, 3.0]);
    /// assert_eq!(r.to_axis_angle(AngleUnit::Degrees), ([1.0, 0.0, 0.0], 0.0));
    /// ```
    pub fn identity() -> Rotation {
        // The turn by no angle about z: it stays in the plane when composed with planar turns.
        Rotation::turn(planar::Turn::of(Angle::radians(0.0)))
    }

    /// The rotation of a unit quaternion `[w, x, y, z]`; its sign is kept.
    fn from_unit(q: [f64; 4]) -> Rotation {
        Rotation {
            held: Held::Space(q.map(Dd::of)),
        }
    }

    /// The rotation of a quaternion as double-doubles that is unit to far below its rounding (to
    /// 2⁻⁹⁰, say); its sign is kept.
    fn from_unit_dd(q: [Dd; 4]) -> Rotation {
        Rotation {
            held: Held::Space(q),
        }
    }

    /// The rotation of a quaternion as double-doubles, normalized in double-double where its squared
    /// norm is off 1 by more than [`UNIT_DD`] (so that its high parts are the unit quaternion rounded
    /// once); its sign is kept. One unit to that (a product of such turns) is left as it is.
    fn from_dd(q: [Dd; 4]) -> Rotation {
        let q = dd::fused(
            #[inline(always)]
            || unit_dd(q),
        );
        Rotation {
            held: Held::Space(q),
        }
    }

    /// The rotation of a turn in the plane.
    fn turn(turn: planar::Turn) -> Rotation {
        Rotation {
            held: Held::Plane(turn),
        }
    }

    /// The turn of a rotation held in the plane.
    fn held_turn(&self) -> Option<planar::Turn> {
        match self.held {
            Held::Plane(turn) => Some(turn),
            Held::Space(_) => None,
        }
    }

    /// The complex number (cos θ, sin θ) of a rotation held in the plane.
    fn held_plane(&self) -> Option<[f64; 2]> {
        self.held_turn().map(|t| t.cs())
    }

    /// The rotation of a quaternion that is unit to rounding, normalized.
    ///
    /// Normalizing a product such as (√½, 0, √½, 0)⊗(√½, √½, 0, 0) gives exact halves, so quarter turns
    /// written in degrees come out exact in every form.
    fn from_product(q: [f64; 4]) -> Rotation {
        Rotation::from_unit(normalized(q))
    }

    /// The quaternion components `[w, x, y, z]` with the sign the rotation was made with (a turn
    /// held in the plane: lifted, with w ≥ 0).
    fn wxyz(&self) -> [f64; 4] {
        match self.held {
            Held::Space(q) => q.map(|c| c.hi),
            Held::Plane(turn) => turn.lift_dd().map(Dd::value),
        }
    }

    /// The angle θ ∈ [0, π] (radians) of the turn, its quaternion's vector part v (of the sign with
    /// w ≥ 0) and ‖v‖, all in double-double; none for the identity. θ = 2·atan2(‖v‖, w) keeps full
    /// relative precision near 0 and near π. (v and ‖v‖ are both scaled by 2⁶⁰⁰ where v is tiny:
    /// their ratio is what the callers need.)
    #[inline(always)]
    fn turn_dd(&self) -> Option<(Dd, [Dd; 3], Dd)> {
        let [w, v @ ..] = quat::positive_dd(self.wxyz_dd());
        if v.iter().all(|c| c.hi == 0.0) {
            return None;
        }
        // A vector part below 1e-140 is scaled by 2⁶⁰⁰ (exactly) so that its squares keep their
        // digits.
        let big = v.iter().fold(0.0f64, |m, c| m.max(c.hi.abs()));
        let s = if big < 1e-140 { TWO_POW_600 } else { 1.0 };
        let [a, b, c] = v.map(|c| c.scaled(s));
        let n = (a.square() + b.square() + c.square()).sqrt();
        let angle = atan::atan2_of(n.scaled(1.0 / s), w).scaled(2.0);
        Some((angle, [a, b, c], n))
    }

    /// [`Rotation::wxyz`] with the low parts a computation in double-double kept.
    fn wxyz_dd(&self) -> [Dd; 4] {
        match self.held {
            Held::Space(q) => q,
            Held::Plane(turn) => turn.lift_dd(),
        }
    }
}

/// 2⁻⁴⁰.
const TWO_POW_M40: f64 = 9.094_947_017_729_282e-13;
/// How far from 1 the squared norm of a quaternion or complex number held in double-double may be
/// and it still be taken as unit (2⁻⁹⁶): its parts are then within 2⁻⁹⁷ of the unit number's, far
/// inside the 2⁻⁷⁰ that correct rounding asks of them. (Products of such numbers stay that close,
/// and are not normalized again.)
const UNIT_DD: f64 = 1.262_177_448_353_619e-29;

/// A quaternion or complex number `v` in double-double (of a norm between 2⁻⁴ and 2⁴, say) divided
/// by its norm in double-double, so that its high parts are the unit number rounded once; as it is
/// where its squared norm is within [`UNIT_DD`] of 1 already (a product of such numbers). Inlined
/// into [`dd::fused`].
#[inline(always)]
pub(crate) fn unit_dd<const N: usize>(v: [Dd; N]) -> [Dd; N] {
    // The squares summed in pairs, (a² + b²) + (c² + d²).
    const { assert!(N >= 2 && N % 2 == 0) };
    let mut n2 = v[0].square() + v[1].square();
    for i in (2..N).step_by(2) {
        n2 = n2 + (v[i].square() + v[i + 1].square());
    }
    let epsilon = (n2 - Dd::of(1.0)).value();
    if epsilon.abs() <= UNIT_DD {
        return v;
    }
    // A number unit to rounding needs no square root or division.
    let k = if epsilon.abs() < TWO_POW_M40 {
        Dd::inverse_sqrt_near_one(epsilon)
    } else {
        Dd::of(1.0).div(n2.sqrt())
    };
    v.map(|x| x * k)
}
/// 2⁶⁰⁰.
const TWO_POW_600: f64 = f64::from_bits((1023 + 600) << 52);

/// The Euclidean norm of `v`, correctly rounded but for a hair, without overflow or underflow for any
/// finite input.
///
/// The sum of squares is carried with its rounding errors (fma, TwoSum) and the square root is
/// corrected by one Newton step, so a norm costs no more than half an ulp: at a half turn, an ulp of
/// relative error in θ is already 1.4 eps of rotation.
pub(crate) fn norm(v: &[f64]) -> f64 {
    norm_dd(v).0
}

/// The norm as a double-double `(hi, lo)`: hi is [`norm`], lo what rounding it left out.
pub(crate) fn norm_dd(v: &[f64]) -> (f64, f64) {
    let m = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if m == 0.0 || !m.is_finite() {
        return (m, 0.0);
    }
    // Scaling by powers of two is exact.
    let scale = if m > 1e150 {
        2f64.powi(-600)
    } else if m < 1e-150 {
        2f64.powi(600)
    } else {
        1.0
    };
    let (mut sum, mut err) = (0.0f64, 0.0f64);
    for x in v {
        let x = x * scale;
        let sq = x * x;
        let s = sum + sq;
        let b = s - sum;
        err += (sum - (s - b)) + (sq - b) + x.mul_add(x, -sq);
        sum = s;
    }
    let r = sum.sqrt();
    let correction = ((-r).mul_add(r, sum) + err) / (2.0 * r);
    let hi = r + correction;
    ((hi) / scale, (correction - (hi - r)) / scale)
}

/// Σ x, carried with its rounding error (Neumaier): the sums of statistics and of point sets.
pub(crate) fn compensated_sum(xs: impl IntoIterator<Item = f64>) -> f64 {
    let mut sum = Sum::default();
    for x in xs {
        sum.add(x);
    }
    sum.value()
}

/// A sum carried with its rounding errors (Neumaier's), for sums taken one term at a time.
#[derive(Clone, Copy, Debug, Default)]
pub(crate) struct Sum {
    s: f64,
    c: f64,
}

impl Sum {
    /// Adds `x`.
    #[inline]
    pub(crate) fn add(&mut self, x: f64) {
        let t = self.s + x;
        self.c += if self.s.abs() >= x.abs() {
            (self.s - t) + x
        } else {
            (x - t) + self.s
        };
        self.s = t;
    }

    /// The sum.
    pub(crate) fn value(&self) -> f64 {
        self.s + self.c
    }
}

/// `q` divided by its norm. Every extraction is independent of the scale of the quaternion, so the
/// norm need not be correctly rounded: the plain one, guarded against overflow and underflow.
#[inline]
pub(crate) fn normalized<const N: usize>(q: [f64; N]) -> [f64; N] {
    divided(q, plain_norm(&q))
}

/// `q / n`, by one division and N multiplications where 1/n is finite (n is not subnormal).
#[inline]
pub(crate) fn divided<const N: usize>(q: [f64; N], n: f64) -> [f64; N] {
    if n > 1e-300 {
        let k = 1.0 / n;
        q.map(|c| c * k)
    } else {
        q.map(|c| c / n)
    }
}

/// The norm as sqrt of the sum of squares, where that cannot overflow or underflow; [`norm`] elsewhere.
#[inline]
pub(crate) fn plain_norm(v: &[f64]) -> f64 {
    let sum: f64 = v.iter().map(|x| x * x).sum();
    if (1e-280..1e280).contains(&sum) {
        sum.sqrt()
    } else {
        norm(v)
    }
}

/// The rotation matrix of a quaternion held in double-double, each entry rounded once; the
/// quaternion need not be unit (its norm is divided out), and equal products cancel exactly, so
/// that the quarter turns have exact zeros and ones.
pub(crate) fn quaternion_matrix_dd(q: [Dd; 4]) -> [[f64; 3]; 3] {
    dd::fused(
        #[inline(always)]
        || quaternion_matrix_in(q),
    )
}

/// [`quaternion_matrix_dd`], inlined into [`dd::fused`].
#[inline(always)]
fn quaternion_matrix_in([w, x, y, z]: [Dd; 4]) -> [[f64; 3]; 3] {
    let (ww, xx, yy, zz) = (w.square(), x.square(), y.square(), z.square());
    let n = (ww + xx) + (yy + zz);
    let (xy, xz, yz, wx, wy, wz) = (x * y, x * z, y * z, w * x, w * y, w * z);
    let k = Dd::of(1.0).div(n);
    let d = k.scaled(2.0);
    // Each entry a sum of products, exactly 0 where its exact value is ([`dd::cancelled`]).
    let e = |p: Dd, q: Dd, f: Dd| (dd::cancelled(p, q) * f).value();
    [
        [e(ww + xx, -(yy + zz), k), e(xy, -wz, d), e(xz, wy, d)],
        [e(xy, wz, d), e(ww - xx, yy - zz, k), e(yz, -wx, d)],
        [e(xz, -wy, d), e(yz, wx, d), e(ww - xx, zz - yy, k)],
    ]
}

/// The rotation matrix of a quaternion, R = v vᵀ + s² I + 2s v^ + (v^)² (§3.3.4), divided by ‖q‖².
///
/// The division makes the result independent of the scale of `q`, so a quaternion that is unit only to
/// rounding, such as (√½, 0, 0, √½), gives exact zeros and ones where they belong.
///
/// (In f64: for the refinement of a matrix's quaternion; what is written is [`quaternion_matrix_dd`].)
pub(crate) fn quaternion_matrix([w, x, y, z]: [f64; 4]) -> [[f64; 3]; 3] {
    let (ww, xx, yy, zz) = (w * w, x * x, y * y, z * z);
    let n = (ww + xx) + (yy + zz);
    let (xy, xz, yz, wx, wy, wz) = (x * y, x * z, y * z, w * x, w * y, w * z);
    let d = 2.0 / n;
    [
        [((ww + xx) - (yy + zz)) / n, (xy - wz) * d, (xz + wy) * d],
        [(xy + wz) * d, ((ww - xx) + (yy - zz)) / n, (yz - wx) * d],
        [(xz - wy) * d, (yz + wx) * d, ((ww - xx) - (yy - zz)) / n],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn norm_survives_extreme_scales() {
        assert_eq!(norm(&[3.0, 4.0]), 5.0);
        assert_eq!(
            norm(&[3.0 * 2f64.powi(700), 4.0 * 2f64.powi(700)]),
            5.0 * 2f64.powi(700)
        );
        assert_eq!(
            norm(&[3.0 * 2f64.powi(-700), 4.0 * 2f64.powi(-700)]),
            5.0 * 2f64.powi(-700)
        );
        assert_eq!(norm(&[5e-324, 0.0]), 5e-324);
        assert_eq!(
            norm(&[1.7976931348623157e308, 0.0, 0.0]),
            1.7976931348623157e308
        );
        assert_eq!(norm(&[0.0, -0.0]), 0.0);
    }

    #[test]
    fn quaternion_matrix_is_exact_for_quarter_turns() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(
            quaternion_matrix([h, 0.0, 0.0, h]),
            [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
        );
        assert_eq!(
            quaternion_matrix([0.5, -0.5, 0.5, 0.5]),
            [[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]]
        );
    }
}
