//! The exponential coordinates of a pose (log T in se(3), §2.4 of the note; scipy's
//! `RigidTransform.as_exp_coords`): [φ, v] with φ the rotation vector of R and v = J(φ)⁻¹ t, J the
//! left Jacobian of SO(3), J = I + (1 − cos θ)/θ² φ^ + (θ − sin θ)/θ³ φ^², θ = |φ|. Their
//! coefficients are taken by series where the closed forms cancel (θ near 0) and from the
//! quaternion's half angle where they would divide by sin θ (θ near π), so that both stay exact.

use super::ops::{cross, dot};
use super::{AngleUnit, Pose, QuatSign, Rotation, RotationError};

/// Σ cₖ x^k by Horner's rule.
fn polynomial(x: f64, c: &[f64]) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc.mul_add(x, k))
}

/// a + b·x + c·y per component, rounded about once each.
fn combine(a: [f64; 3], b: f64, x: [f64; 3], c: f64, y: [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| dot([1.0, b, c], [a[k], x[k], y[k]]))
}

impl Pose {
    /// The exponential coordinates [φ, v] of the pose: φ the rotation vector (|φ| ≤ π, in `unit`;
    /// a half turn about the axis rot writes its quaternion with), v = J(φ)⁻¹ t, in the units of t.
    ///
    /// J⁻¹ = I − ½ φ^ + β φ^², β = (1 − h cot h)/(4h²), h = θ/2: with the unit axis n,
    /// v = t − h n × t + (1 − h cot h) n × (n × t), cot h = w/‖(x, y, z)‖ of the quaternion (exact
    /// near π) and 1 − h cot h by its series for small h. |v| ≤ π/2 |t|: a translation past
    /// 1.1e308 has a v past the largest double, written as inf.
    ///
    /// ```
    /// use rot::rotation::{Angle, AngleUnit, Pose, Rotation};
    ///
    /// let quarter = Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(90.0))?;
    /// let pose = Pose::new(quarter, [1.0, 0.0, 0.0]);
    /// let twist = pose.to_twist(AngleUnit::Radians);
    /// let back = Pose::from_twist(twist, AngleUnit::Radians)?;
    /// assert!(back.translation.iter().zip(pose.translation).all(|(a, b)| (a - b).abs() < 1e-15));
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn to_twist(&self, unit: AngleUnit) -> [f64; 6] {
        let [w, x, y, z] = self.rotation.to_quat(QuatSign::Positive);
        let n = super::norm(&[x, y, z]);
        let t = self.translation;
        let v = if n == 0.0 {
            t
        } else {
            let h = n.atan2(w);
            let axis = [x / n, y / n, z / n];
            let c = if h < 0.05 {
                // 1 − h cot h = 4h² (1/12 + h²/180 + h⁴/1890 + h⁶/18900 + h⁸/187110 + …)
                4.0 * h
                    * h
                    * polynomial(
                        h * h,
                        &[
                            1.0 / 12.0,
                            1.0 / 180.0,
                            1.0 / 1890.0,
                            1.0 / 18900.0,
                            1.0 / 187110.0,
                        ],
                    )
            } else {
                1.0 - h * w / n
            };
            // A quarter of t, exactly, so that no partial sum overflows before v does.
            let t = t.map(|x| x * 0.25);
            let a = cross(axis, t);
            let b = cross(axis, a);
            combine(t, -h, a, c, b).map(|x| x * 4.0)
        };
        let phi = self.rotation.to_rotvec(unit);
        [phi[0], phi[1], phi[2], v[0], v[1], v[2]]
    }

    /// The pose of exponential coordinates [φ, v] (φ in `unit`, any length): R = exp(φ),
    /// t = J(φ) v = v + (1 − cos θ)/θ n × v + (1 − sin θ/θ) n × (n × v) with the unit axis n, the
    /// first coefficient as θ/2 (sin h / h)², the second by its series below θ = 0.1 (|t| ≤ |v|).
    pub fn from_twist(twist: [f64; 6], unit: AngleUnit) -> Result<Pose, RotationError> {
        if twist.iter().any(|x| !x.is_finite()) {
            return Err(RotationError::NotFinite { what: "twist" });
        }
        let phi = [twist[0], twist[1], twist[2]];
        let v = [twist[3], twist[4], twist[5]];
        let rotation = Rotation::from_rotvec(phi, unit)?;
        let phi = phi.map(|value| super::Angle { value, unit }.to_radians());
        let theta = super::norm(&phi);
        let t = if theta == 0.0 {
            v
        } else {
            let axis = phi.map(|c| c / theta);
            let h = theta / 2.0;
            let s = h.sin() / h;
            let a = h * s * s;
            let b = if theta < 0.1 {
                // 1 − sin θ/θ = θ² (1/6 − θ²/120 + θ⁴/5040 − θ⁶/362880 + θ⁸/39916800 − …)
                theta
                    * theta
                    * polynomial(
                        theta * theta,
                        &[
                            1.0 / 6.0,
                            -1.0 / 120.0,
                            1.0 / 5040.0,
                            -1.0 / 362880.0,
                            1.0 / 39916800.0,
                        ],
                    )
            } else {
                1.0 - theta.sin() / theta
            };
            let v4 = v.map(|x| x * 0.25);
            let first = cross(axis, v4);
            let second = cross(axis, first);
            combine(v4, a, first, b, second).map(|x| x * 4.0)
        };
        Ok(Pose::new(rotation, t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::Angle;
    use proptest::prelude::*;

    /// A rotation by an angle near 0, anywhere, or near π, about any axis.
    fn rotation() -> impl Strategy<Value = Rotation> {
        let angle = prop_oneof![
            (-16.0f64..0.0).prop_map(|e| 10f64.powf(e)),
            0.0f64..std::f64::consts::PI,
            (-12.0f64..0.0).prop_map(|e| std::f64::consts::PI - 10f64.powf(e)),
        ];
        (angle, -1.0f64..1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(a, z, phi)| {
            let r = (1.0 - z * z).sqrt();
            let axis = [r * phi.cos(), r * phi.sin(), z];
            Rotation::from_axis_angle(axis, Angle::radians(a)).unwrap()
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(5000))]

        /// exp(log T) = T: the rotation within 8 ε, the translation within 8 ε of its size; and a
        /// pure translation's twist is (0, t) exactly.
        #[test]
        fn twists_read_back_to_their_pose(
            r in rotation(), t in prop::array::uniform3(-100.0f64..100.0)
        ) {
            let pose = Pose::new(r, t);
            let twist = pose.to_twist(AngleUnit::Radians);
            let back = Pose::from_twist(twist, AngleUnit::Radians).unwrap();
            prop_assert!(back.rotation.angle_to(&r).0 <= 8.0 * f64::EPSILON);
            let size = super::super::norm(&t);
            let d: Vec<f64> = back.translation.iter().zip(t).map(|(a, b)| a - b).collect();
            prop_assert!(super::super::norm(&d) <= 8.0 * f64::EPSILON * size, "{t:?} {:?}", back.translation);
            let plain = Pose::translation(t).to_twist(AngleUnit::Radians);
            prop_assert_eq!(plain, [0.0, 0.0, 0.0, t[0], t[1], t[2]]);
        }
    }
}
