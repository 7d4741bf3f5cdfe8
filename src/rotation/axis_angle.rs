//! Axis-angle pairs `(x, y, z, θ)` (§3.1).

use super::angle::{from_radians_dd, Angle, AngleUnit};
use super::dd::{fused, Dd};
use super::matrix::{scale, unit_exponent};
use super::{norm, Rotation, RotationError};

impl Rotation {
    /// The turn by `angle` about `axis` (normalized here; its length does not matter).
    ///
    /// A zero angle is the identity whatever the axis; a zero axis with a non-zero angle is an error.
    ///
    /// ```
    /// use rot::rotation::{Angle, AngleUnit, Rotation, RotationError};
    ///
    /// let r = Rotation::from_axis_angle([0.0, 0.0, 2.0], Angle::degrees(90.0))?;
    /// assert_eq!(r.to_axis_angle(AngleUnit::Degrees), ([0.0, 0.0, 1.0], 90.0));
    /// assert_eq!(r.apply([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
    /// assert_eq!(
    ///     Rotation::from_axis_angle([0.0; 3], Angle::radians(0.5)),
    ///     Err(RotationError::ZeroAxis)
    /// );
    /// # Ok::<(), RotationError>(())
    /// ```
    pub fn from_axis_angle(axis: [f64; 3], angle: Angle) -> Result<Rotation, RotationError> {
        if axis.iter().any(|x| !x.is_finite()) || !angle.value.is_finite() {
            return Err(RotationError::NotFinite { what: "axis-angle" });
        }
        if angle.value == 0.0 {
            return Ok(Rotation::identity());
        }
        let n = norm(&axis);
        if n == 0.0 {
            return Err(RotationError::ZeroAxis);
        }
        if axis[0] == 0.0 && axis[1] == 0.0 {
            // A turn about ±z: held in the plane.
            let value = if axis[2] < 0.0 {
                -angle.value
            } else {
                angle.value
            };
            return Rotation::from_angle(Angle { value, ..angle });
        }
        let (s, c) = angle.half_sin_cos_dd();
        // The axis scaled by a power of two (exactly) to a norm near 1, then normalized in
        // double-double: each component s·a/‖a‖.
        let e = unit_exponent(&axis).unwrap_or(0);
        let axis = axis.map(|a| scale(a, e));
        let [x, y, z] = fused(
            #[inline(always)]
            || {
                let n2 = Dd::product(axis[0], axis[0])
                    + Dd::product(axis[1], axis[1])
                    + Dd::product(axis[2], axis[2]);
                let k = s.div(n2.sqrt());
                [k * axis[0], k * axis[1], k * axis[2]]
            },
        );
        Ok(Rotation::from_dd([c, x, y, z]))
    }

    /// The unit axis and the angle θ ∈ [0, π] (in `unit`); the identity is axis (1, 0, 0), θ = 0.
    ///
    /// θ = 2·atan2(‖v‖, w) keeps full relative precision near 0 and near π, where acos does not.
    pub fn to_axis_angle(&self, unit: AngleUnit) -> ([f64; 3], f64) {
        if self.held_plane().is_some() {
            let angle = self.to_angle(unit);
            return match angle {
                0.0 => ([1.0, 0.0, 0.0], 0.0),
                a if a < 0.0 => ([0.0, 0.0, -1.0], -a),
                a => ([0.0, 0.0, 1.0], a),
            };
        }
        fused(
            #[inline(always)]
            || match self.turn_dd() {
                None => ([1.0, 0.0, 0.0], 0.0),
                Some((angle, v, n)) => {
                    let k = Dd::of(1.0).div(n);
                    let axis = [(v[0] * k).value(), (v[1] * k).value(), (v[2] * k).value()];
                    (axis, from_radians_dd(angle, unit))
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
    fn identity_and_errors() {
        let r = Rotation::from_axis_angle([0.0; 3], Angle::radians(0.0)).unwrap();
        assert_eq!(r.to_axis_angle(AngleUnit::Radians), ([1.0, 0.0, 0.0], 0.0));
        assert_eq!(
            Rotation::from_axis_angle([0.0; 3], Angle::radians(1.0)),
            Err(RotationError::ZeroAxis)
        );
        assert!(Rotation::from_axis_angle([1.0, 0.0, f64::INFINITY], Angle::radians(1.0)).is_err());
    }

    #[test]
    fn half_turn_in_degrees_is_exact() {
        let r = Rotation::from_axis_angle([0.0, 0.0, -2.0], Angle::degrees(180.0)).unwrap();
        assert_eq!(r.to_quat(QuatSign::Positive), [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(
            r.to_axis_angle(AngleUnit::Degrees),
            ([0.0, 0.0, 1.0], 180.0)
        );
        let r = Rotation::from_axis_angle([1.0, 1.0, 0.0], Angle::degrees(-90.0)).unwrap();
        let (axis, angle) = r.to_axis_angle(AngleUnit::Degrees);
        assert_eq!(angle, 90.0);
        assert_eq!(axis.map(|a| a < 0.0), [true, true, false]);
    }
}
