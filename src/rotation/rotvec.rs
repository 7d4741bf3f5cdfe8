//! Rotation vectors `θ n` (§3.1).

use super::angle::{in_unit, Angle, AngleUnit};
use super::dd::{fused, Dd};
use super::{norm_dd, Rotation, RotationError};

impl Rotation {
    /// The turn by ‖r‖ (in `unit`) about r/‖r‖; the zero vector is the identity.
    ///
    /// ```
    /// use rot::rotation::{AngleUnit, QuatSign, Rotation};
    ///
    /// let half_turn = Rotation::from_rotvec([0.0, 180.0, 0.0], AngleUnit::Degrees)?;
    /// assert_eq!(half_turn.to_quat(QuatSign::Positive), [0.0, 0.0, 1.0, 0.0]);
    /// assert_eq!(half_turn.to_rotvec(AngleUnit::Degrees), [0.0, 180.0, 0.0]);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn from_rotvec(r: [f64; 3], unit: AngleUnit) -> Result<Rotation, RotationError> {
        if r.iter().any(|x| !x.is_finite()) {
            return Err(RotationError::NotFinite {
                what: "rotation vector",
            });
        }
        if r[0] == 0.0 && r[1] == 0.0 {
            // A turn about z: held in the plane.
            return Rotation::from_angle(Angle { value: r[2], unit });
        }
        let (angle, tail) = norm_dd(&r);
        if angle == 0.0 {
            return Ok(Rotation::identity());
        }
        // θ is carried with its rounding error, which is worth an eps of rotation near a half turn.
        let (s, c) = Angle { value: angle, unit }.half_sin_cos_with(tail);
        // sin(θ/2)/θ in double-double, but for angles of millions of radians, whose digits are
        // noise (and whose products could overflow).
        let [x, y, z] = if angle < 1e6 {
            fused(
                #[inline(always)]
                || {
                    let k = s.div(Dd::new(angle, tail));
                    [k * r[0], k * r[1], k * r[2]]
                },
            )
        } else {
            r.map(|a| Dd::of(s.value() * (a / angle)))
        };
        Ok(Rotation::from_dd([c, x, y, z]))
    }

    /// The rotation vector θ n with θ ∈ [0, π] (in `unit`).
    pub fn to_rotvec(&self, unit: AngleUnit) -> [f64; 3] {
        if self.held_plane().is_some() {
            let angle = self.to_angle(unit);
            return [0.0, 0.0, if angle == 0.0 { 0.0 } else { angle }];
        }
        // Each component θ·v/‖v‖ in double-double, rounded once.
        fused(
            #[inline(always)]
            || match self.turn_dd() {
                None => [0.0; 3],
                Some((angle, v, n)) => {
                    let k = in_unit(angle, unit).div(n);
                    [(v[0] * k).value(), (v[1] * k).value(), (v[2] * k).value()]
                }
            },
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::QuatSign;

    #[test]
    fn tiny_and_zero_vectors() {
        assert_eq!(
            Rotation::from_rotvec([0.0; 3], AngleUnit::Radians),
            Ok(Rotation::identity())
        );
        let r = Rotation::from_rotvec([1e-300, 0.0, 0.0], AngleUnit::Radians).unwrap();
        assert_eq!(r.to_quat(QuatSign::Positive), [1.0, 5e-301, 0.0, 0.0]);
        assert_eq!(r.to_rotvec(AngleUnit::Radians), [1e-300, 0.0, 0.0]);
    }

    #[test]
    fn degrees() {
        let r = Rotation::from_rotvec([0.0, 90.0, 0.0], AngleUnit::Degrees).unwrap();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(r.to_quat(QuatSign::Positive), [h, 0.0, h, 0.0]);
        assert_eq!(r.to_rotvec(AngleUnit::Degrees), [0.0, 90.0, 0.0]);
    }
}
