//! Euler angles in all twelve sequences, intrinsic and extrinsic (§3.2).

use super::angle::{from_radians_dd, Angle, AngleUnit};
use super::atan::atan2_n;
use super::dd::{cancelled, fused, Dd};
use super::quat::positive_dd;
use super::{Rotation, RotationError, Warning};
use std::fmt;
use std::str::FromStr;

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The first axis, e₁.
    X,
    /// The second axis, e₂.
    Y,
    /// The third axis, e₃.
    Z,
}

impl Axis {
    fn index(self) -> usize {
        self as usize
    }

    fn from_index(i: usize) -> Axis {
        [Axis::X, Axis::Y, Axis::Z][i]
    }
}

/// An Euler sequence: three axes, no two neighbours equal, turned about intrinsically (each about the
/// axes already turned, spelt uppercase: `ZYX`) or extrinsically (about the fixed axes, lowercase:
/// `xyz`), exactly as scipy spells them.
///
/// Intrinsic `ABC` with angles (a, b, c) is R = R_A(a)·R_B(b)·R_C(c); extrinsic `abc` is
/// R = R_C(c)·R_B(b)·R_A(a).
///
/// ```
/// use rot::rotation::{Axis, EulerSequence};
///
/// let ypr: EulerSequence = "ZYX".parse()?;
/// assert_eq!(ypr, EulerSequence::ZYX);
/// assert_eq!(ypr.axes(), [Axis::Z, Axis::Y, Axis::X]);
/// assert!(ypr.is_intrinsic() && !ypr.is_proper());
/// assert_eq!(EulerSequence::RPY.to_string(), "xyz");
/// assert!("ZXZ".parse::<EulerSequence>()?.is_proper());
/// assert!("ZZX".parse::<EulerSequence>().is_err()); // two neighbours equal
/// assert!("ZyX".parse::<EulerSequence>().is_err()); // intrinsic and extrinsic mixed
/// assert_eq!(EulerSequence::all().count(), 24);
/// # Ok::<(), rot::rotation::ParseSequenceError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct EulerSequence {
    axes: [Axis; 3],
    intrinsic: bool,
}

/// Why a string is not an Euler sequence.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("'{given}' is not an Euler sequence: {reason}; expected three of X, Y, Z (intrinsic) or of x, y, z (extrinsic) with no two neighbours equal, such as ZYX, XYZ, ZXZ or xyz")]
pub struct ParseSequenceError {
    given: String,
    reason: &'static str,
}

impl EulerSequence {
    /// Yaw, pitch, roll: intrinsic Z, Y, X (R = Rz(yaw)·Ry(pitch)·Rx(roll)), the default.
    pub const ZYX: EulerSequence = EulerSequence {
        axes: [Axis::Z, Axis::Y, Axis::X],
        intrinsic: true,
    };

    /// Roll, pitch, yaw about the fixed axes: extrinsic x, y, z, the rotation of [`EulerSequence::ZYX`]
    /// with the angles in the reverse order (ROS's `rpy`).
    pub const RPY: EulerSequence = EulerSequence {
        axes: [Axis::X, Axis::Y, Axis::Z],
        intrinsic: false,
    };

    /// The sequence of three axes; `None` when two neighbours are equal.
    pub fn new(axes: [Axis; 3], intrinsic: bool) -> Option<EulerSequence> {
        (axes[0] != axes[1] && axes[1] != axes[2]).then_some(EulerSequence { axes, intrinsic })
    }

    /// All 24 sequences: the twelve intrinsic, then the twelve extrinsic ones.
    pub fn all() -> impl Iterator<Item = EulerSequence> {
        [true, false].into_iter().flat_map(|intrinsic| {
            (0..27).filter_map(move |n| {
                let axes = [n / 9, n / 3 % 3, n % 3].map(Axis::from_index);
                EulerSequence::new(axes, intrinsic)
            })
        })
    }

    /// The axes, in the order of the angles.
    pub fn axes(&self) -> [Axis; 3] {
        self.axes
    }

    /// Whether the turns are about the axes already turned (uppercase).
    pub fn is_intrinsic(&self) -> bool {
        self.intrinsic
    }

    /// A proper Euler sequence (first axis = last, such as ZXZ) rather than Tait–Bryan (such as ZYX).
    pub fn is_proper(&self) -> bool {
        self.axes[0] == self.axes[2]
    }
}

impl EulerSequence {
    /// The Euler angles `now` of this sequence as near as they can be to `last`: of the two sets of
    /// angles of one rotation (a, b, c and a + π, π − b, c + π; for a proper sequence a + π, −b,
    /// c + π, with b the value at `middle`), each angle moved by whole turns to the nearest to the
    /// last, the nearer set (`--euler-continuity`). Values by axis count some angles the other way:
    /// π − b and a + π are the same for them, a turn apart.
    pub fn nearest(
        &self,
        now: [f64; 3],
        last: [f64; 3],
        middle: usize,
        unit: AngleUnit,
    ) -> [f64; 3] {
        let half = match unit {
            AngleUnit::Degrees => 180.0,
            AngleUnit::Radians => std::f64::consts::PI,
        };
        let unwrapped = |set: [f64; 3]| -> [f64; 3] {
            std::array::from_fn(|k| super::angle::unwrapped(set[k], last[k], unit))
        };
        let other: [f64; 3] = std::array::from_fn(|k| match (k == middle, self.is_proper()) {
            (true, true) => -now[k],
            (true, false) => half - now[k],
            (false, _) => now[k] + half,
        });
        let distance =
            |set: &[f64; 3]| -> f64 { set.iter().zip(last).map(|(a, b)| (a - b).powi(2)).sum() };
        let (a, b) = (unwrapped(now), unwrapped(other));
        if distance(&b) < distance(&a) {
            b
        } else {
            a
        }
    }
}

impl fmt::Display for EulerSequence {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for axis in self.axes {
            let c = match (axis, self.intrinsic) {
                (Axis::X, true) => 'X',
                (Axis::Y, true) => 'Y',
                (Axis::Z, true) => 'Z',
                (Axis::X, false) => 'x',
                (Axis::Y, false) => 'y',
                (Axis::Z, false) => 'z',
            };
            write!(f, "{c}")?;
        }
        Ok(())
    }
}

impl FromStr for EulerSequence {
    type Err = ParseSequenceError;

    fn from_str(s: &str) -> Result<EulerSequence, ParseSequenceError> {
        let fail = |reason| ParseSequenceError {
            given: s.to_string(),
            reason,
        };
        let chars: Vec<char> = s.chars().collect();
        if chars.len() != 3 {
            return Err(fail("it does not have three letters"));
        }
        let mut axes = [Axis::X; 3];
        for (axis, c) in axes.iter_mut().zip(&chars) {
            *axis = match c.to_ascii_lowercase() {
                'x' => Axis::X,
                'y' => Axis::Y,
                'z' => Axis::Z,
                _ => return Err(fail("its letters must be x, y or z")),
            };
        }
        let upper = chars.iter().filter(|c| c.is_ascii_uppercase()).count();
        let intrinsic = match upper {
            3 => true,
            0 => false,
            _ => {
                return Err(fail(
                    "it mixes uppercase (intrinsic) and lowercase (extrinsic)",
                ))
            }
        };
        EulerSequence::new(axes, intrinsic).ok_or_else(|| fail("two neighbouring axes are equal"))
    }
}

/// Euler angles extracted from a rotation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EulerAngles {
    /// The sequence the angles are in.
    pub sequence: EulerSequence,
    /// The angles in the order of the sequence, in the unit asked for: a1, a3 ∈ [−π, π];
    /// a2 ∈ [−π/2, π/2] (Tait–Bryan) or [0, π] (proper Euler).
    pub angles: [f64; 3],
    /// The middle angle in radians.
    pub middle: f64,
    /// (2‖a, b‖‖c, d‖, |‖a, b‖² − ‖c, d‖²|) of the two half-angle pairs: the sine and cosine, up to one
    /// common factor, of the distance to the singularity.
    lock: (f64, f64),
}

impl EulerAngles {
    /// The distance of the middle angle to the singularity of the sequence (gimbal lock), in radians
    /// (in [0, π/2]); 0 exactly where only a1 ± a3 is determined, and a3 was set to 0.
    pub fn lock_distance(&self) -> f64 {
        let (sin, cos) = self.lock;
        sin.atan2(cos)
    }

    /// A [`Warning::GimbalLock`] where the first and third angles are uncertain by more than
    /// `tolerance` (radians) because the middle angle is near the singularity: the input's own error
    /// `input_error` ([`super::Reading::error`], one ulp for exact input), divided by the sine of the
    /// distance, exceeds both `tolerance` and ten times the input's error (far from the lock the
    /// angles are as good as the input, whose own warning says how good that is). At the singularity
    /// itself it always warns.
    pub fn warning(&self, tolerance: f64, input_error: f64) -> Option<Warning> {
        // With (s, c) = self.lock, sin φ = s / √(s² + c²); u = ε / sin φ. Far from the lock this is told
        // without a square root or a division: sin φ ≥ 0.1 is s² ≥ 0.01·(s² + c²), and u ≤ tol is
        // ε²·(s² + c²) ≤ tol²·s².
        let (sin, cos) = self.lock;
        let (s2, n2) = (sin * sin, sin * sin + cos * cos);
        if sin != 0.0
            && (s2 >= 0.01 * n2 || input_error * input_error * n2 <= tolerance * tolerance * s2)
        {
            return None;
        }
        let distance = self.lock_distance();
        Some(Warning::GimbalLock {
            sequence: self.sequence,
            middle: self.middle,
            distance,
            uncertainty: input_error / distance.sin(),
            input_error,
        })
    }
}

/// (c, s) of a half angle as the quaternion (c, s·e_axis), in double-double.
type AxisTurn = (Dd, Dd, Axis);

/// p ⊗ (c, s e_k) when `right`, (c, s e_k) ⊗ p otherwise, in double-double. Each component is the
/// sum of two products, so that equal products cancel exactly, as those of quarter turns do
/// (c = s = √½), and a component whose exact value is 0 is 0 ([`cancelled`]).
#[inline(always)]
fn turn(p: [Dd; 4], (c, s, axis): AxisTurn, right: bool) -> [Dd; 4] {
    let [w, v @ ..] = p;
    let k = axis.index();
    let (k1, k2) = ((k + 1) % 3, (k + 2) % 3);
    // v × e_k has v[k2] at k1 and −v[k1] at k2; e_k × v is its negative.
    let t = if right { s } else { -s };
    let mut out = [Dd::ZERO; 4];
    out[0] = cancelled(c * w, -(s * v[k]));
    out[1 + k] = cancelled(c * v[k], s * w);
    out[1 + k1] = cancelled(c * v[k1], t * v[k2]);
    out[1 + k2] = cancelled(c * v[k2], -(t * v[k1]));
    out
}

/// +1 when (i, j, k) is an even permutation of (0, 1, 2), −1 when odd.
fn parity(i: usize, j: usize) -> f64 {
    if (i + 1) % 3 == j {
        1.0
    } else {
        -1.0
    }
}

impl Rotation {
    /// The rotation of Euler angles in `sequence` (each angle in its own unit).
    pub fn from_euler(
        sequence: EulerSequence,
        angles: [Angle; 3],
    ) -> Result<Rotation, RotationError> {
        if angles.iter().any(|a| !a.value.is_finite()) {
            return Err(RotationError::NotFinite {
                what: "Euler angles",
            });
        }
        if let Some(turn) = super::planar::about_z(sequence, angles) {
            return Rotation::from_angle(turn);
        }
        let turns = [0, 1, 2].map(|n| {
            let (s, c) = angles[n].half_sin_cos_dd();
            (c, s, sequence.axes[n])
        });
        let (c, s, axis) = turns[0];
        let mut q = [c, Dd::ZERO, Dd::ZERO, Dd::ZERO];
        q[1 + axis.index()] = s;
        // Intrinsic: q_A ⊗ q_B ⊗ q_C; extrinsic: q_C ⊗ q_B ⊗ q_A.
        fused(
            #[inline(always)]
            || {
                for t in &turns[1..] {
                    q = turn(q, *t, sequence.intrinsic);
                }
            },
        );
        Ok(Rotation::from_dd(q))
    }

    /// The Euler angles in `sequence`, in `unit`, computed directly from the quaternion
    /// (Bernardes & Viollet 2022) with every angle an atan2 of well-conditioned pairs.
    ///
    /// Only where the free angle is truly undefined (one of the two half-angle pairs exactly zero) is
    /// a3 set to 0 and a1 given the whole remaining angle; close to it the angles are computed as
    /// anywhere else, so that the rotation rebuilt from them stays exact.
    ///
    /// ```
    /// use rot::rotation::{Angle, AngleUnit, EulerSequence, Rotation};
    ///
    /// let d = Angle::degrees;
    /// let r = Rotation::from_euler(EulerSequence::ZYX, [d(30.0), d(20.0), d(10.0)])?;
    /// let ypr = r.to_euler(EulerSequence::ZYX, AngleUnit::Degrees);
    /// let [yaw, pitch, roll] = ypr.angles;
    /// assert!((yaw - 30.0).abs() < 1e-13 && (pitch - 20.0).abs() < 1e-13 && (roll - 10.0).abs() < 1e-13);
    /// assert!(ypr.warning(1e-6, f64::EPSILON).is_none());
    ///
    /// // The same rotation as roll, pitch, yaw about the fixed axes: the angles reversed.
    /// let rpy = r.to_euler(EulerSequence::RPY, AngleUnit::Degrees);
    /// assert!((rpy.angles[0] - roll).abs() < 1e-13 && (rpy.angles[2] - yaw).abs() < 1e-13);
    ///
    /// // Pitch 90°: gimbal lock. Only yaw − roll is determined; roll is set to 0.
    /// let locked = Rotation::from_euler(EulerSequence::ZYX, [d(30.0), d(90.0), d(10.0)])?
    ///     .to_euler(EulerSequence::ZYX, AngleUnit::Degrees);
    /// assert_eq!(locked.lock_distance(), 0.0);
    /// assert_eq!(locked.angles[2], 0.0);
    /// assert!((locked.angles[0] - 20.0).abs() < 1e-13);
    /// assert!(locked.warning(1e-6, f64::EPSILON).is_some());
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn to_euler(&self, sequence: EulerSequence, unit: AngleUnit) -> EulerAngles {
        fused(
            #[inline(always)]
            || self.euler_angles(sequence, unit),
        )
    }

    /// [`Rotation::to_euler`], inlined into [`fused`].
    #[inline(always)]
    fn euler_angles(&self, sequence: EulerSequence, unit: AngleUnit) -> EulerAngles {
        if let Some(angles) = self.planar_euler(sequence, unit) {
            // Tait–Bryan with the middle angle 0: a quarter turn from the lock.
            return EulerAngles {
                sequence,
                angles,
                middle: 0.0,
                lock: (1.0, 0.0),
            };
        }
        let [w, x, y, z] = positive_dd(self.wxyz_dd());
        let v = [x, y, z];
        // Intrinsic ABC is extrinsic cba with the angles reversed.
        let [first, second, third] = sequence.axes.map(Axis::index);
        let (i, j, k) = if sequence.intrinsic {
            (third, second, first)
        } else {
            (first, second, third)
        };
        let proper = i == k;
        let k = if proper { 3 - i - j } else { k };
        let sign = parity(i, j);
        let vk = v[k].scaled(sign);
        let (a, b, c, d) = if proper {
            (w, v[i], v[j], vk)
        } else {
            // The Tait–Bryan case is the proper one for the quaternion turned by a quarter about j.
            (w - v[j], v[i] + vk, v[j] + w, vk - v[i])
        };
        // Everything from here is in double-double, and each angle is rounded once, at the end.
        // a, b, c, d are at most √2, so the squares cannot overflow. With ab, cd the norms of the two
        // pairs, the middle angle is 2·atan2(cd, ab) (proper) or 2·atan2(cd, ab) − π/2 (Tait–Bryan);
        // by the double angle these are atan2(2·ab·cd, ab² − cd²) and atan2(cd² − ab², 2·ab·cd): one
        // square root, no division, and no doubling of the error. A pair within 1e-145 of zero (the
        // middle angle that close to the lock) would lose digits in its square: its norm is then
        // taken without squaring.
        let (ab2, cd2) = (a.square() + b.square(), c.square() + d.square());
        let sin = if ab2.hi.min(cd2.hi) > 1e-290 {
            (ab2 * cd2).sqrt().scaled(2.0)
        } else {
            Dd::of(2.0 * a.hi.hypot(b.hi) * c.hi.hypot(d.hi))
        };
        let cos = if proper {
            ab2 - cd2
        } else {
            // cd² − ab² = 4(w·v_j − s·v_i·v_k), which keeps the relative precision of a small angle.
            cancelled(w * v[j], -(v[i] * vk)).scaled(4.0)
        };
        // The outer angles are the sum and difference of the half angles atan2(b, a) and atan2(−d, c),
        // taken at once as atan2(bc − ad, ac + bd) and atan2(bc + ad, ac − bd): products good to
        // 2⁻¹⁰⁶ relative, so a small angle keeps its relative precision (a difference of two
        // atan2 would keep only its absolute one). At the lock one pair is zero and the free angle,
        // twice the other half angle, is all in the first (extrinsic) or the third (intrinsic).
        let extrinsic = !sequence.intrinsic;
        let none = (Dd::ZERO, Dd::of(1.0));
        let ((y1, x1), (y3, x3)) = if c.hi == 0.0 && d.hi == 0.0 {
            let whole = ((a * b).scaled(2.0), a.square() - b.square());
            if extrinsic {
                (whole, none)
            } else {
                (none, whole)
            }
        } else if a.hi == 0.0 && b.hi == 0.0 {
            let whole = (c * d).scaled(2.0);
            let cos = c.square() - d.square();
            if extrinsic {
                ((-whole, cos), none)
            } else {
                (none, (whole, cos))
            }
        } else {
            let (bc, ad, ac, bd) = (b * c, a * d, a * c, b * d);
            ((cancelled(bc, -ad), ac + bd), (cancelled(bc, ad), ac - bd))
        };
        // All three angles together, in SIMD lanes.
        let (my, mx) = if proper { (sin, cos) } else { (cos, sin) };
        let [t1, t3, middle] = atan2_n([y1, y3, my], [x1, x3, mx]);
        let t3 = if proper { t3 } else { t3.scaled(sign) };
        let radians = if extrinsic {
            [t1, middle, t3]
        } else {
            [t3, middle, t1]
        };
        let (sin, cos) = (sin.hi, cos.hi.abs());
        EulerAngles {
            sequence,
            angles: [
                from_radians_dd(radians[0], unit),
                from_radians_dd(radians[1], unit),
                from_radians_dd(radians[2], unit),
            ],
            middle: middle.value(),
            lock: (sin, cos),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn seq(s: &str) -> EulerSequence {
        s.parse().unwrap()
    }

    #[test]
    fn parses_and_prints_all_24() {
        let all: Vec<String> = EulerSequence::all().map(|s| s.to_string()).collect();
        assert_eq!(all.len(), 24);
        for s in &all {
            assert_eq!(&seq(s).to_string(), s);
        }
        assert!(all.contains(&"ZYX".to_string()) && all.contains(&"xzx".to_string()));
        for bad in ["ZZX", "ZYx", "ABC", "ZY", "ZYXZ", "", "zyy"] {
            assert!(bad.parse::<EulerSequence>().is_err(), "{bad}");
        }
    }

    #[test]
    fn zyx_is_yaw_pitch_roll() {
        let d = Angle::degrees;
        let r = Rotation::from_euler(EulerSequence::ZYX, [d(90.0), d(0.0), d(0.0)]).unwrap();
        assert_eq!(
            r.to_matrix(),
            [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]]
        );
        // Rz(90°)·Ry(90°): x ↦ Rz(−z) = −z, z ↦ Rz(x) = y.
        let r = Rotation::from_euler(EulerSequence::ZYX, [d(90.0), d(90.0), d(0.0)]).unwrap();
        assert_eq!(
            r.to_matrix(),
            [[0.0, -1.0, 0.0], [0.0, 0.0, 1.0], [-1.0, 0.0, 0.0]]
        );
        let e = r.to_euler(EulerSequence::ZYX, AngleUnit::Degrees);
        assert_eq!(e.angles, [90.0, 90.0, 0.0]);
        assert_eq!(e.lock_distance(), 0.0);
        assert!(e.warning(1e-6, f64::EPSILON).is_some());
    }

    #[test]
    fn extrinsic_is_reversed_intrinsic() {
        let a = [0.3, -1.1, 2.5].map(Angle::radians);
        let r1 = Rotation::from_euler(seq("XYZ"), a).unwrap();
        let r2 = Rotation::from_euler(seq("zyx"), [a[2], a[1], a[0]]).unwrap();
        for (x, y) in r1
            .to_quat(crate::rotation::QuatSign::Positive)
            .iter()
            .zip(r2.to_quat(crate::rotation::QuatSign::Positive))
        {
            assert!((x - y).abs() < 1e-15);
        }
    }

    #[test]
    fn lock_sets_the_third_angle_to_zero() {
        for s in EulerSequence::all() {
            let middle = if s.is_proper() {
                0.0
            } else {
                std::f64::consts::FRAC_PI_2
            };
            for m in [middle, -middle, std::f64::consts::PI] {
                if s.is_proper() == (m == -middle && m != 0.0) {
                    continue;
                }
                let r = Rotation::from_euler(s, [0.7, m, 0.2].map(Angle::radians)).unwrap();
                let e = r.to_euler(s, AngleUnit::Radians);
                if e.lock_distance() == 0.0 {
                    assert_eq!(e.angles[2], 0.0, "{s} {m}");
                }
            }
        }
    }

    #[test]
    fn lock_distance_is_the_middle_angle_s_distance_to_the_singularity() {
        use std::f64::consts::{FRAC_PI_2, PI};
        for s in EulerSequence::all() {
            for (k, m) in [1e-9, 0.3, 1.0, 1.5, FRAC_PI_2 - 1e-6, 2.0, 3.0, PI - 1e-5]
                .iter()
                .enumerate()
            {
                let m = if s.is_proper() {
                    *m
                } else {
                    (*m - 1.5).clamp(1e-4 - FRAC_PI_2, FRAC_PI_2 - 1e-4)
                };
                let a = [0.4 * k as f64 - 1.0, m, 0.9 - 0.2 * k as f64].map(Angle::radians);
                let e = Rotation::from_euler(s, a)
                    .unwrap()
                    .to_euler(s, AngleUnit::Radians);
                let want = if s.is_proper() {
                    e.middle.min(PI - e.middle)
                } else {
                    FRAC_PI_2 - e.middle.abs()
                };
                assert!((e.lock_distance() - want).abs() < 1e-12, "{s} {m}");
                assert!((e.middle - m).abs() < 1e-12, "{s} {m}: {}", e.middle);
                // Within a tenth of a radian of the lock, the input's error over sin φ decides.
                let error = 1e-9;
                let u = error / want.sin();
                let warned = e.warning(u * 0.999, error).is_some();
                let near = want.sin() < 0.1;
                assert_eq!(warned, near, "{s} {m}");
                assert!(e.warning(u * 1.001, error).is_none(), "{s} {m}");
            }
        }
    }
}
