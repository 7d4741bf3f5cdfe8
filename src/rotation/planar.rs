//! Rotations in the plane, SO(2) (§3.3.1): the turn by θ about z is the unit complex number
//! z = cos θ + i sin θ, and the product of two complex numbers composes their turns.
//!
//! A turn made in the plane is held as its complex number and, where it was made from one, its
//! angle ([`Turn`], in [`super::Held::Plane`]), so that planar values and planar operations
//! (composition, inversion, turning a vector, the angle between two turns, slerp) never take the
//! detour through the half angles of a quaternion, which would cost an ulp each way, and angles
//! come back to the bit. Where a planar turn meets a rotation in space it is lifted to its quaternion
//! (cos θ/2, 0, 0, sin θ/2); a rotation in space is projected back to the plane by its yaw.

use super::angle::{from_radians, Angle, AngleUnit};
use super::atan::atan2_of;
use super::dd::{cancelled, fused, Dd};
use super::matrix::{matrix_defects, scale, unit_exponent, Matrix};
use super::ops::dot;
use super::{
    norm, norm_dd, unit_dd, Axis, EulerSequence, Reading, Rotation, RotationError, Warning,
};
use std::f64::consts::PI;

/// A turn in the plane: its complex number (cos θ, sin θ) as double-doubles, and θ itself (in
/// (−π, π], or (−180°, 180°], in the unit it was given in) where it is known: where the turn was
/// made from an angle, and what inversion, composition and slerp of such turns make. Angles then
/// come back to the bit, and sums of angles are rounded once (10° + 20° is 30°), where the complex
/// number alone would give them to an ulp.
///
/// The complex number is unit to 2⁻⁹⁶ (its high parts are the unit number rounded once), except
/// where it was read unit to 2 ε: then it is held as it was given (low parts 0), so that it reads
/// back to itself, and the quaternion divides its norm out; the angle atan2(s, c) needs no unit
/// number.
#[derive(Clone, Copy, Debug)]
pub(super) struct Turn {
    cs: [Dd; 2],
    /// θ, or NaN where it is not known (a turn made from a complex number or a matrix).
    angle: Angle,
}

impl Turn {
    /// The turn by `angle` (finite): its angle kept where it is in range (degrees are brought
    /// into range exactly, radians past ±π are not kept).
    pub(super) fn of(angle: Angle) -> Turn {
        let (s, c) = angle.sin_cos_dd();
        let kept = match angle.unit {
            AngleUnit::Degrees => {
                let r = angle.value % 360.0;
                // Exact (Sterbenz), as the remainder is.
                let r = if r > 180.0 {
                    r - 360.0
                } else if r <= -180.0 {
                    r + 360.0
                } else {
                    r
                };
                // (0 for −0: the identity reads back as 0.)
                Angle::degrees(r + 0.0)
            }
            AngleUnit::Radians if angle.value.abs() <= PI => Angle::radians(angle.value + 0.0),
            AngleUnit::Radians => Angle::radians(f64::NAN),
        };
        Turn {
            cs: [c, s],
            angle: kept,
        }
    }

    /// The turn of the complex number (c, s) as double-doubles, unit to rounding (as the type
    /// says); its angle not known.
    fn of_complex(cs: [Dd; 2]) -> Turn {
        Turn {
            cs,
            angle: Angle::radians(f64::NAN),
        }
    }

    /// The complex number (cos θ, sin θ), each part rounded once (a complex number read unit to
    /// 2 ε: as it was read).
    pub(super) fn cs(&self) -> [f64; 2] {
        self.cs.map(Dd::value)
    }

    /// The angle, where it is known.
    fn angle(&self) -> Option<Angle> {
        (!self.angle.value.is_nan()).then_some(self.angle)
    }

    /// Whether this is the identity, the complex number 1 exactly.
    fn is_identity(&self) -> bool {
        self.cs == [Dd::of(1.0), Dd::ZERO]
    }

    /// Its quaternion (cos θ/2, 0, 0, sin θ/2), w ≥ 0, in double-double: from θ where it is known
    /// (θ in (−π, π], so the half angle's cosine is not negative), else from the complex number.
    ///
    /// (1 + c, s) and (s, 1 − c) of the unit number (c, s) (one held as read divided by its norm
    /// first) both point along (cos θ/2, sin θ/2) (they are 2 cos θ/2 and 2 sin θ/2 times it), the
    /// first without cancellation where c ≥ 0 and the second where c < 0; the pair is divided by
    /// its norm in double-double.
    pub(super) fn lift_dd(&self) -> [Dd; 4] {
        if let Some(angle) = self.angle() {
            let (s, c) = angle.half_sin_cos_dd();
            return [c, Dd::ZERO, Dd::ZERO, s];
        }
        fused(
            #[inline(always)]
            || {
                let [c, s] = unit_dd(self.cs);
                let one = Dd::of(1.0);
                let (w, z) = if c.hi >= 0.0 {
                    (one + c, s)
                } else if s.hi >= 0.0 {
                    (s, one - c)
                } else {
                    // −(s, 1 − c): the same turn, with w ≥ 0.
                    (-s, c - one)
                };
                // (Its squared norm is 2 ± 2c ≥ 2: never taken as unit already.)
                let [w, z] = unit_dd([w, z]);
                [w, Dd::ZERO, Dd::ZERO, z]
            },
        )
    }

    /// The inverse: the conjugate, and −θ (a half turn of 180° stays 180°).
    pub(super) fn inverse(&self) -> Turn {
        let [c, s] = self.cs;
        Turn {
            cs: [c, -s],
            angle: match self.angle() {
                Some(a) if a.unit == AngleUnit::Degrees && a.value == 180.0 => a,
                Some(a) => Angle {
                    value: -a.value + 0.0,
                    ..a
                },
                None => self.angle,
            },
        }
    }

    /// θ₁ + θ₂ of two turns whose angles are known in one unit, rounded once and brought into
    /// range; none otherwise.
    fn sum(&self, other: &Turn) -> Option<Angle> {
        let (a, b) = (self.angle()?, other.angle()?);
        // A turn by 0 (the identity) in another unit adds nothing; other mixed units add in
        // radians.
        let (a, b) = match (a.value == 0.0, b.value == 0.0) {
            (true, _) => return Some(b),
            (_, true) => return Some(a),
            _ if a.unit != b.unit => (
                Angle::radians(a.to_radians()),
                Angle::radians(b.to_radians()),
            ),
            _ => (a, b),
        };
        Some(match a.unit {
            // A sum past a half turn is brought back exactly by [`Turn::of`].
            AngleUnit::Degrees => Angle::degrees(a.value + b.value),
            AngleUnit::Radians => {
                let sum = super::angle::wrapped_sum(Dd::of(a.value), Dd::of(b.value));
                Angle::radians(sum.value())
            }
        })
    }
}

/// 2⁻⁷².
const TWO_POW_M72: f64 = 2.117_582_368_135_751e-22;

/// The turn of the complex number `cs` (of a norm between 2⁻⁴ and 2⁴, its parts double-doubles),
/// held as it was given where it is unit to 2 ε and its parts are doubles (as every complex
/// number `rot` writes), so that it reads back to itself; else normalized in double-double.
fn turn_of(cs: [Dd; 2], n: f64) -> Rotation {
    let given = (n - 1.0).abs() <= 2.0 * f64::EPSILON && cs.iter().all(|x| x.lo == 0.0);
    let cs = if given {
        cs
    } else {
        fused(
            #[inline(always)]
            || unit_dd(cs),
        )
    };
    Rotation::turn(Turn::of_complex(cs))
}

/// An angle in radians as a double-double (hi, lo), in `unit`, rounded once. In degrees a result
/// of −180° is written 180°: the angles it rounds from are as near to 180°, the same turn. (In
/// radians −fl(π) is a turn just short of a half turn, which fl(π) is not: only an exact half turn
/// is made +fl(π), by the callers.)
fn in_unit((hi, lo): (f64, f64), unit: AngleUnit) -> f64 {
    let a = match unit {
        AngleUnit::Radians => hi + lo,
        AngleUnit::Degrees => {
            // (hi + lo)·180/π with one rounding: the product's error by fma, the low parts after.
            const D180_PI: (f64, f64) = (57.29577951308232, -1.9878495670576283e-15);
            let p = hi * D180_PI.0;
            let e = hi.mul_add(D180_PI.0, -p) + (hi * D180_PI.1 + lo * D180_PI.0);
            p + e
        }
    };
    if a == -180.0 && unit == AngleUnit::Degrees {
        180.0
    } else {
        a
    }
}

impl Rotation {
    /// The turn by `angle` about z, held in the plane as (cos θ, sin θ) (degrees reduced exactly, so
    /// that `90deg` is (0, 1)).
    ///
    /// ```
    /// use rot::rotation::{Angle, AngleUnit, Rotation};
    ///
    /// let r = Rotation::from_angle(Angle::degrees(90.0))?;
    /// assert_eq!(r.to_complex(), [0.0, 1.0]);
    /// assert_eq!(r.apply([1.0, 2.0, 3.0]), [-2.0, 1.0, 3.0]);
    /// assert_eq!(r.compose(&r).to_angle(AngleUnit::Degrees), 180.0);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn from_angle(angle: Angle) -> Result<Rotation, RotationError> {
        if !angle.value.is_finite() {
            return Err(RotationError::NotFinite { what: "angle" });
        }
        Ok(Rotation::turn(Turn::of(angle)))
    }

    /// The turn about z of the complex number c + i s, normalized.
    ///
    /// Zero or non-finite values are an error; a norm off 1 by more than `tolerance` is accepted with
    /// a [`Warning::NonUnitComplex`]. |‖z‖ − 1| is the [`Reading::error`].
    pub fn from_complex(cs: [f64; 2], tolerance: f64) -> Result<Reading, RotationError> {
        if cs.iter().any(|x| !x.is_finite()) {
            return Err(RotationError::NotFinite {
                what: "complex number",
            });
        }
        if cs == [0.0, 0.0] {
            return Err(RotationError::ZeroComplex);
        }
        // Scaled by a power of two first (exactly), so that the norm and the quotients neither
        // overflow nor lose digits below the normal numbers.
        let e = unit_exponent(&cs).expect("not zero");
        let scaled = cs.map(|x| scale(x, e));
        let (n, _) = norm_dd(&scaled);
        let rotation = turn_of(scaled.map(Dd::of), n);
        let n = scale(n, -e);
        Ok(Reading {
            rotation,
            error: (n - 1.0).abs().clamp(f64::EPSILON, PI),
            warning: ((n - 1.0).abs() > tolerance)
                .then_some(Warning::NonUnitComplex { norm: n, tolerance }),
        })
    }

    /// The turn about z nearest the 2×2 matrix `m` (its polar factor): the angle of (m₁₁ + m₂₂,
    /// m₂₁ − m₁₂), the part of `m` that is a rotation.
    ///
    /// A matrix with det ≤ 0 (a reflection, or singular) is an error; one whose ‖MᵀM − I‖_F exceeds
    /// `tolerance` is accepted with a [`Warning::NonOrthogonal`]. A rotation matrix to rounding
    /// gives back its own (c, s).
    pub fn from_matrix2(m: [[f64; 2]; 2], tolerance: f64) -> Result<Reading, RotationError> {
        if m.iter().flatten().any(|x| !x.is_finite()) {
            return Err(RotationError::NotFinite { what: "matrix" });
        }
        // Scaled by a power of two (exactly) where the entries are far from 1, so that the
        // determinant neither overflows nor underflows; the polar factor does not change.
        let Some(exponent) = unit_exponent(m.iter().flatten()) else {
            return Err(RotationError::NotARotation { det: 0.0 });
        };
        let [[a, b], [c, d]] = m.map(|row| row.map(|x| scale(x, exponent)));
        // (A matrix too large for ‖MᵀM − I‖ to be a number is as far from a rotation as any.)
        let (orthogonality, _) = matrix2_defects(m);
        let orthogonality = if orthogonality.is_nan() {
            f64::INFINITY
        } else {
            orthogonality
        };
        let det_scaled = dot([a, -b], [d, c]);
        if det_scaled <= 0.0 {
            return Err(RotationError::NotARotation {
                det: scale(det_scaled, -2 * exponent),
            });
        }
        let det = scale(det_scaled, -2 * exponent);
        // The sums exact as double-doubles, then brought near 1 by a power of two (exactly): a
        // rotation matrix's halves, (c, s) itself, are its own complex number.
        let sums = [Dd::sum(a, d).scaled(0.5), Dd::sum(c, -b).scaled(0.5)];
        let e = unit_exponent(&sums.map(|x| x.hi)).expect("det > 0");
        let sums = sums.map(|x| Dd::new(scale(x.hi, e), scale(x.lo, e)));
        let (n, _) = norm_dd(&sums.map(|x| x.hi));
        Ok(Reading {
            rotation: turn_of(sums, n),
            error: (orthogonality / 2.0).clamp(f64::EPSILON, PI),
            warning: (orthogonality > tolerance).then_some(Warning::NonOrthogonal {
                error: orthogonality,
                det,
                tolerance,
            }),
        })
    }

    /// The complex number (cos θ, sin θ) of the rotation's turn about z: its own where it is held in
    /// the plane; for a rotation in space, that of its yaw ψ (the first angle of ZYX, the heading a
    /// planar robot sees; for a turn about z, its angle), which is (r₁₁, r₂₁) of its matrix, cos ψ
    /// times the cosine of the pitch, divided by its norm: in double-double, rounded once. Within
    /// 2⁻³⁶ of the lock, where the pair has kept fewer than 70 bits, the sine and cosine of the
    /// yaw.
    pub fn to_complex(&self) -> [f64; 2] {
        if let Some(turn) = self.held_turn() {
            return turn.cs();
        }
        let [w, x, y, z] = self.wxyz_dd();
        let yaw = fused(
            #[inline(always)]
            || {
                let r11 = cancelled(w.square() + x.square(), -(y.square() + z.square()));
                let r21 = cancelled(x * y, w * z).scaled(2.0);
                let n2 = r11.square() + r21.square();
                (n2.hi > TWO_POW_M72).then(|| {
                    let k = Dd::of(1.0).div(n2.sqrt());
                    [(r11 * k).value(), (r21 * k).value()]
                })
            },
        );
        yaw.unwrap_or_else(|| {
            let (s, c) = self.yaw(AngleUnit::Radians).sin_cos();
            [c, s]
        })
    }

    /// The angle θ ∈ (−π, π] (in `unit`) of the rotation's turn about z, as [`Rotation::to_complex`]
    /// takes it: the angle a turn in the plane was made with (converted with one rounding to
    /// another unit), else atan2(s, c) of its complex number, rounded once; for a rotation in space
    /// the angle of its quaternion about z, or its yaw.
    pub fn to_angle(&self, unit: AngleUnit) -> f64 {
        let half_turn = from_radians(PI, unit);
        if let Some(turn) = self.held_turn() {
            if let Some(a) = turn.angle() {
                // Its own angle, or converted with one rounding.
                return match (a.unit, unit) {
                    (AngleUnit::Radians, AngleUnit::Radians)
                    | (AngleUnit::Degrees, AngleUnit::Degrees) => a.value,
                    (AngleUnit::Degrees, AngleUnit::Radians) => a.to_radians(),
                    (AngleUnit::Radians, AngleUnit::Degrees) => in_unit((a.value, 0.0), unit),
                };
            }
            let [c, s] = turn.cs;
            if s.hi == 0.0 && c.hi < 0.0 {
                // The half turn, whatever the sign of its zero sine.
                return half_turn;
            }
            let angle = fused(
                #[inline(always)]
                || atan2_of(s, c).pair(),
            );
            return in_unit(angle, unit);
        }
        let [w, x, y, z] = super::quat::positive_dd(self.wxyz_dd());
        if x.hi == 0.0 && y.hi == 0.0 {
            // 2·atan2(z, w), w ≥ 0, of the double-doubles.
            if z.hi == 0.0 {
                return 0.0;
            }
            if w.hi == 0.0 {
                return half_turn;
            }
            let angle = fused(
                #[inline(always)]
                || atan2_of(z, w).scaled(2.0).pair(),
            );
            return in_unit(angle, unit);
        }
        // (The yaw of a turn in space is in [−π, π]: at −π it is as near to π.)
        let yaw = self.yaw(unit);
        if yaw == -half_turn {
            half_turn
        } else {
            yaw
        }
    }

    /// The yaw of a rotation in space: the first angle of ZYX, in `unit`.
    fn yaw(&self, unit: AngleUnit) -> f64 {
        self.to_euler(EulerSequence::ZYX, unit).angles[0]
    }

    /// How far the rotation tilts z: the angle in [0, π] between z and R z (0 for a turn about z).
    pub fn tilt(&self) -> f64 {
        if self.held_plane().is_some() {
            return 0.0;
        }
        let [w, x, y, z] = self.wxyz();
        if x == 0.0 && y == 0.0 {
            return 0.0;
        }
        2.0 * norm(&[x, y]).atan2(norm(&[w, z]))
    }

    /// The composition of two turns held in the plane: the turn by θ₁ + θ₂ where both angles are
    /// known in one unit (rounded once), else the complex product (c₁c₂ − s₁s₂, c₁s₂ + s₁c₂) in
    /// double-double, normalized, so that each part is rounded once; none where either is not held
    /// in the plane.
    pub(super) fn planar_compose(&self, other: &Rotation) -> Option<Rotation> {
        let (a, b) = (self.held_turn()?, other.held_turn()?);
        if let Some(sum) = a.sum(&b) {
            return Some(Rotation::turn(Turn::of(sum)));
        }
        // The identity changes nothing, not even the last bits of a number held as it was given.
        if a.is_identity() || b.is_identity() {
            return Some(Rotation::turn(if a.is_identity() { b } else { a }));
        }
        let ([c1, s1], [c2, s2]) = (a.cs, b.cs);
        let product = fused(
            #[inline(always)]
            || {
                let product = [Dd::dot([c1, -s1], [c2, s2]), Dd::dot([c1, s1], [s2, c2])];
                unit_dd(product)
            },
        );
        Some(Rotation::turn(Turn::of_complex(product)))
    }

    /// The slerp of two turns held in the plane: the angle of the turn between them along the shorter
    /// arc, a fraction `t` of it; none where either is not held in the plane.
    pub(super) fn planar_slerp(&self, other: &Rotation, t: f64) -> Option<Rotation> {
        let step = self.inverse().planar_compose(other)?;
        // In the unit of the angles where they are known (so that 10° to 20° steps by 5°).
        let unit = step
            .held_turn()
            .and_then(|s| s.angle())
            .map_or(AngleUnit::Radians, |a| a.unit);
        let angle = step.to_angle(unit) * t;
        let part = Rotation::from_angle(Angle { value: angle, unit }).expect("a finite angle");
        self.planar_compose(&part)
    }
}

/// The angle of Euler angles that turn about z alone (every angle about another axis 0, and one
/// about z at most), as the turn in the plane they are; none for any others.
pub(super) fn about_z(sequence: EulerSequence, angles: [Angle; 3]) -> Option<Angle> {
    let mut turn = Angle::radians(0.0);
    let mut seen = false;
    for (axis, angle) in sequence.axes().into_iter().zip(angles) {
        if angle.value == 0.0 {
            continue;
        }
        if axis != Axis::Z || seen {
            return None;
        }
        (turn, seen) = (angle, true);
    }
    Some(turn)
}

impl Rotation {
    /// The Euler angles of a turn held in the plane in a Tait–Bryan sequence that starts or ends
    /// with z: θ there and 0 elsewhere, as the extraction from the quaternion would give them to an
    /// ulp; none for any other rotation or sequence.
    pub(super) fn planar_euler(
        &self,
        sequence: EulerSequence,
        unit: AngleUnit,
    ) -> Option<[f64; 3]> {
        self.held_plane()?;
        let axes = sequence.axes();
        if sequence.is_proper() || axes[1] == Axis::Z || !axes.contains(&Axis::Z) {
            return None;
        }
        let theta = self.to_angle(unit);
        Some(if axes[0] == Axis::Z {
            [theta, 0.0, 0.0]
        } else {
            [0.0, 0.0, theta]
        })
    }
}

/// ‖MᵀM − I‖_F and det M of a 2×2 matrix, as those of the 3×3 [M 0; 0 1] (which are the same).
pub fn matrix2_defects([[a, b], [c, d]]: [[f64; 2]; 2]) -> (f64, f64) {
    let m: Matrix = [[a, b, 0.0], [c, d, 0.0], [0.0, 0.0, 1.0]];
    matrix_defects(m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::QuatSign;
    use std::f64::consts::FRAC_1_SQRT_2;

    /// The quaternion of the complex number (c, s), its angle not known.
    fn lift(cs: [f64; 2]) -> [f64; 4] {
        Turn::of_complex(cs.map(Dd::of)).lift_dd().map(Dd::value)
    }

    #[test]
    fn lifts_are_exact_at_the_quarter_turns() {
        assert_eq!(lift([1.0, 0.0]), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(lift([-1.0, 0.0]), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(lift([0.0, 1.0]), [FRAC_1_SQRT_2, 0.0, 0.0, FRAC_1_SQRT_2]);
        assert_eq!(lift([0.0, -1.0]), [FRAC_1_SQRT_2, 0.0, 0.0, -FRAC_1_SQRT_2]);
        let [w, _, _, z] = lift([-FRAC_1_SQRT_2, -FRAC_1_SQRT_2]);
        assert!(w > 0.0 && z < 0.0);
    }

    #[test]
    fn angles_are_in_the_half_open_turn() {
        let r = |c, s| Rotation::turn(Turn::of_complex([Dd::of(c), Dd::of(s)]));
        assert_eq!(r(-1.0, -0.0).to_angle(AngleUnit::Radians), PI);
        assert_eq!(r(-1.0, 0.0).to_angle(AngleUnit::Degrees), 180.0);
        assert_eq!(r(1.0, -0.0).to_angle(AngleUnit::Radians), 0.0);
        // Just short of a half turn the other way: −fl(π), which is inside (−π, π].
        assert_eq!(r(-1.0, -1e-300).to_angle(AngleUnit::Radians), -PI);
        assert_eq!(r(-1.0, -1e-300).to_angle(AngleUnit::Degrees), 180.0);
        let half = Rotation::from_quat([0.0, 0.0, 0.0, -1.0], 1e-5).unwrap();
        assert_eq!(half.rotation.to_angle(AngleUnit::Degrees), 180.0);
        let angle = Rotation::from_angle(Angle::radians(3.5)).unwrap();
        let a = angle.to_angle(AngleUnit::Radians);
        assert!((a - (3.5 - 2.0 * PI)).abs() < 1e-15, "{a}");
    }

    #[test]
    fn matrices_give_their_polar_factor() {
        let h = FRAC_1_SQRT_2;
        let r = Rotation::from_matrix2([[h, -h], [h, h]], 1e-5).unwrap();
        assert_eq!(r.rotation.to_complex(), [h, h]);
        assert_eq!(r.warning, None);
        let skewed = Rotation::from_matrix2([[1.0, -0.1], [0.0, 1.0]], 1e-5).unwrap();
        assert!(matches!(
            skewed.warning,
            Some(Warning::NonOrthogonal { .. })
        ));
        let [c, s] = skewed.rotation.to_complex();
        assert!((s.atan2(c) - 0.05f64.atan()).abs() < 1e-16);
        assert_eq!(
            Rotation::from_matrix2([[1.0, 0.0], [0.0, -1.0]], 1e-5),
            Err(RotationError::NotARotation { det: -1.0 })
        );
    }

    #[test]
    fn complex_numbers_are_normalized() {
        let r = Rotation::from_complex([0.0, 2.0], 1e-5).unwrap();
        assert_eq!(r.rotation.to_complex(), [0.0, 1.0]);
        assert!(matches!(r.warning, Some(Warning::NonUnitComplex { norm, .. }) if norm == 2.0));
        assert_eq!(
            Rotation::from_complex([0.0, 0.0], 1e-5),
            Err(RotationError::ZeroComplex)
        );
    }

    #[test]
    fn planar_turns_meet_turns_in_space() {
        let z = Rotation::from_angle(Angle::degrees(90.0)).unwrap();
        let space = Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(90.0)).unwrap();
        assert_eq!(
            z.to_quat(QuatSign::Positive),
            space.to_quat(QuatSign::Positive)
        );
        assert_eq!(space.to_complex(), [0.0, 1.0]);
        assert_eq!(space.to_angle(AngleUnit::Degrees), 90.0);
        let x = Rotation::from_axis_angle([1.0, 0.0, 0.0], Angle::degrees(10.0)).unwrap();
        let tilted = z.compose(&x);
        assert!((tilted.tilt().to_degrees() - 10.0).abs() < 1e-12);
        assert!((tilted.to_angle(AngleUnit::Degrees) - 90.0).abs() < 1e-12);
        assert_eq!(z.compose(&z.inverse()), Rotation::identity());
        // One rotation, however it is held: in the plane, in space, with or without its angle.
        assert_eq!(z, space);
        assert_eq!(
            z,
            Rotation::from_complex([0.0, 1.0], 1e-5).unwrap().rotation
        );
        assert_eq!(
            Rotation::identity(),
            Rotation::from_quat([1.0, 0.0, 0.0, 0.0], 1e-5)
                .unwrap()
                .rotation
        );
    }
}
