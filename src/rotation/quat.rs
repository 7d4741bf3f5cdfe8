//! Quaternions `[w, x, y, z]` (scalar first, the seed's `[s, v]`, §3.3.2; Hamilton product).

use super::dd::Dd;
use super::{divided, norm, plain_norm, Reading, Rotation, RotationError, Warning};

/// Which of q and −q (one rotation) an output quaternion takes.
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub enum QuatSign {
    /// w ≥ 0; where w = 0, the first non-zero of x, y, z is positive.
    #[default]
    Positive,
    /// The sign the rotation was made with (for a quaternion input: the input's).
    Keep,
    /// The sign that puts the quaternion nearer to this one (a non-negative dot product; where the dot
    /// product is 0, `Positive`), so that a stream of quaternions has no sign jumps.
    Near([f64; 4]),
}

impl Rotation {
    /// The rotation of the quaternion `[w, x, y, z]`, normalized.
    ///
    /// A zero or non-finite quaternion is an error; one whose norm is off 1 by more than `tolerance`
    /// is accepted with a [`Warning::NonUnitQuaternion`]. The sign is kept. Twice |‖q‖ − 1| is the
    /// [`Reading::error`]: noise of that size in the components turns the rotation by about twice it.
    ///
    /// ```
    /// use rot::rotation::{QuatSign, Rotation};
    ///
    /// let reading = Rotation::from_quat([2.0, 0.0, 0.0, 0.0], 1e-5)?;
    /// assert!(reading.warning.is_some()); // a norm of 2, normalized
    /// assert_eq!(reading.rotation.to_quat(QuatSign::Positive), [1.0, 0.0, 0.0, 0.0]);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn from_quat(q: [f64; 4], tolerance: f64) -> Result<Reading, RotationError> {
        if q.iter().any(|x| !x.is_finite()) {
            return Err(RotationError::NotFinite { what: "quaternion" });
        }
        let n = plain_norm(&q);
        if n == 0.0 {
            return Err(RotationError::ZeroQuaternion);
        }
        let warning = ((n - 1.0).abs() > tolerance).then(|| Warning::NonUnitQuaternion {
            norm: quat_norm(q), // as `rot check` reports it, correctly rounded
            tolerance,
        });
        // A quaternion unit to the last bits (as every one rot writes) stays as it is, so that it
        // reads back to itself; dividing by a norm of 1 ± 1 ulp would move its last digits (the
        // outputs that need a unit quaternion divide its norm out). Another is normalized in
        // double-double: the quaternion written is q/‖q‖ rounded once.
        let unit = (n - 1.0).abs() <= 2.0 * f64::EPSILON;
        let rotation = if unit {
            Rotation::from_unit(q)
        } else if (1e-150..1e150).contains(&n) {
            Rotation::from_dd(q.map(Dd::of))
        } else {
            Rotation::from_dd(divided(q, n).map(Dd::of))
        };
        Ok(Reading {
            rotation,
            error: (2.0 * (n - 1.0).abs()).clamp(f64::EPSILON, std::f64::consts::PI),
            warning,
        })
    }

    /// The unit quaternion `[w, x, y, z]`, with its sign chosen by `sign`.
    ///
    /// ```
    /// use rot::rotation::{QuatSign, Rotation};
    ///
    /// let r = Rotation::from_quat([-0.6, 0.0, 0.0, -0.8], 1e-5)?.rotation;
    /// assert_eq!(r.to_quat(QuatSign::Keep), [-0.6, 0.0, 0.0, -0.8]);
    /// assert_eq!(r.to_quat(QuatSign::Positive), [0.6, 0.0, 0.0, 0.8]);
    /// // Next to a previous quaternion of a stream, the sign that makes no jump:
    /// let previous = [-0.5, 0.0, 0.1, -0.86];
    /// assert_eq!(r.to_quat(QuatSign::Near(previous)), [-0.6, 0.0, 0.0, -0.8]);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn to_quat(&self, sign: QuatSign) -> [f64; 4] {
        let q = self.wxyz();
        match sign {
            QuatSign::Keep => q,
            QuatSign::Positive => positive(q),
            QuatSign::Near(p) => {
                let dot = q.iter().zip(p).map(|(a, b)| a * b).sum::<f64>();
                if dot > 0.0 {
                    q
                } else if dot < 0.0 {
                    q.map(|c| -c)
                } else {
                    positive(q)
                }
            }
        }
    }
}

/// ‖q‖ of a quaternion's values, without overflow or underflow (what `rot check` reports).
///
/// ```
/// assert_eq!(rot::rotation::quat_norm([0.0, 3e300, 4e300, 0.0]), 5e300);
/// ```
pub fn quat_norm(q: [f64; 4]) -> f64 {
    norm(&q)
}

/// [`positive`] of a quaternion held in double-double (the sign by the high parts).
#[inline(always)]
pub(crate) fn positive_dd(q: [Dd; 4]) -> [Dd; 4] {
    let lead = q.iter().map(|c| c.hi).find(|&c| c != 0.0).unwrap_or(1.0);
    if lead < 0.0 {
        [-q[0], -q[1], -q[2], -q[3]]
    } else {
        q
    }
}

/// q or −q, whichever has w > 0, or where w = 0 the first non-zero vector component positive.
pub(crate) fn positive(q: [f64; 4]) -> [f64; 4] {
    let lead = q.iter().copied().find(|&c| c != 0.0).unwrap_or(1.0);
    if lead < 0.0 {
        q.map(|c| -c)
    } else {
        q
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sign_policy() {
        assert_eq!(positive([-0.5, 0.5, -0.5, 0.5]), [0.5, -0.5, 0.5, -0.5]);
        assert_eq!(positive([0.0, 0.0, -1.0, 0.0]), [-0.0, -0.0, 1.0, -0.0]);
        assert_eq!(positive([-0.0, -0.6, 0.8, 0.0]), [0.0, 0.6, -0.8, -0.0]);
        assert_eq!(positive([0.6, -0.8, 0.0, 0.0]), [0.6, -0.8, 0.0, 0.0]);
    }

    #[test]
    fn near_sign() {
        let r = Rotation::from_quat([0.6, 0.8, 0.0, 0.0], 1e-5)
            .unwrap()
            .rotation;
        assert_eq!(
            r.to_quat(QuatSign::Near([-1.0, 0.0, 0.0, 0.0])),
            [-0.6, -0.8, -0.0, -0.0]
        );
        assert_eq!(
            r.to_quat(QuatSign::Near([0.0, 1.0, 0.0, 0.0])),
            [0.6, 0.8, 0.0, 0.0]
        );
        assert_eq!(
            r.to_quat(QuatSign::Near([0.0, 0.0, 1.0, 0.0])),
            [0.6, 0.8, 0.0, 0.0]
        );
    }

    #[test]
    fn validation() {
        assert_eq!(
            Rotation::from_quat([0.0; 4], 1e-5),
            Err(RotationError::ZeroQuaternion)
        );
        assert!(Rotation::from_quat([f64::NAN, 0.0, 0.0, 1.0], 1e-5).is_err());
        let Reading {
            rotation: r,
            warning: w,
            ..
        } = Rotation::from_quat([2.0, 0.0, 0.0, 0.0], 1e-5).unwrap();
        assert_eq!(r.to_quat(QuatSign::Keep), [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(
            w,
            Some(Warning::NonUnitQuaternion {
                norm: 2.0,
                tolerance: 1e-5
            })
        );
        let r = Rotation::from_quat([0.0, 0.0, 5e-324, 0.0], 1e-5)
            .unwrap()
            .rotation;
        assert_eq!(r.to_quat(QuatSign::Keep), [0.0, 0.0, 1.0, 0.0]);
        let Reading {
            rotation: r,
            warning: w,
            ..
        } = Rotation::from_quat([-1.0, 0.0, 0.0, 1e-300], 1e-5).unwrap();
        assert_eq!(w, None);
        assert_eq!(r.to_quat(QuatSign::Keep), [-1.0, 0.0, 0.0, 1e-300]);
        assert_eq!(r.to_quat(QuatSign::Positive), [1.0, -0.0, -0.0, -1e-300]);
    }
}
