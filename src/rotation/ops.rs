//! The operations of the seed on rotations: composition (§2.3), inversion (§2.2), turning vectors
//! (§3.3.3), the angle between two rotations, the quaternion multiplication matrices (§3.3.4) and the
//! skew matrix (§1.3).
//!
//! Sums of products are compensated (each product's rounding error is kept with fma and added back),
//! so each result is rounded about once, as if computed exactly.

use super::dd::{cancelled, Dd};
use super::quat::positive;
use super::{normalized, Rotation, RotationError};

/// Σ aᵢ·bᵢ, rounded about once (Ogita–Rump–Oishi Dot2).
pub(crate) fn dot<const N: usize>(a: [f64; N], b: [f64; N]) -> f64 {
    let (mut sum, mut err) = (0.0f64, 0.0f64);
    for i in 0..N {
        let p = a[i] * b[i];
        let e = a[i].mul_add(b[i], -p);
        let s = sum + p;
        let z = s - sum;
        err += ((sum - (s - z)) + (p - z)) + e;
        sum = s;
    }
    sum + err
}

/// a × b, each component rounded about once (Dot2 of its two products).
pub(super) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        dot([a[1], -a[2]], [b[2], b[1]]),
        dot([a[2], -a[0]], [b[0], b[2]]),
        dot([a[0], -a[1]], [b[1], b[0]]),
    ]
}

/// `v` scaled by a power of two (exactly) so that its largest component is in [1, 2): products of
/// such vectors neither overflow nor underflow.
fn scaled(v: [f64; 3]) -> [f64; 3] {
    let largest = v.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    if largest == 0.0 || !largest.is_finite() {
        return v;
    }
    let e = largest.log2().floor() as i32;
    // In two steps: 2^−e alone may not be a double at the ends of the range.
    let (h, l) = (e / 2, e - e / 2);
    v.map(|x| x * 2f64.powi(-h) * 2f64.powi(-l))
}

impl Rotation {
    /// The smallest rotation taking the direction `from` to the direction `to` (their lengths do not
    /// matter): the turn about from × to by the angle between them, whose cosine and sine are
    /// from · to and ‖from × to‖ (over the lengths), each summed with its rounding errors, so that
    /// directions 1e-12 apart or π − 1e-9 apart keep their precision.
    /// Where they are opposite, every half turn about an axis perpendicular to them is as small: the
    /// one about from × e (e the axis of from's smallest component) is taken, and `true` says so.
    ///
    /// ```
    /// use rot::rotation::Rotation;
    ///
    /// let (r, opposite) = Rotation::between([1.0, 0.0, 0.0], [0.0, 2.0, 0.0])?;
    /// assert!(!opposite);
    /// let v = r.apply([1.0, 0.0, 0.0]);
    /// assert!((v[1] - 1.0).abs() < 1e-15 && v[0].abs() < 1e-15);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn between(from: [f64; 3], to: [f64; 3]) -> Result<(Rotation, bool), RotationError> {
        for (v, what) in [(from, "first direction"), (to, "second direction")] {
            if v.iter().any(|x| !x.is_finite()) {
                return Err(RotationError::NotFinite { what });
            }
            if v == [0.0; 3] {
                return Err(RotationError::ZeroDirection { what });
            }
        }
        let (a, b) = (scaled(from), scaled(to));
        let axis = cross(a, b);
        let (sin, cos) = (super::norm(&axis), dot(a, b));
        if sin == 0.0 && cos > 0.0 {
            return Ok((Rotation::identity(), false));
        }
        if sin == 0.0 {
            let smallest = (0..3)
                .min_by(|&i, &j| a[i].abs().total_cmp(&a[j].abs()))
                .expect("three components");
            let mut e = [0.0; 3];
            e[smallest] = 1.0;
            let perpendicular = cross(a, e);
            let r = Rotation::from_axis_angle(perpendicular, super::Angle::degrees(180.0))?;
            return Ok((r, true));
        }
        // The half angle's cosine and sine from cos θ and sin θ, each by the formula that does not
        // cancel: √((1 ± cos θ)/2) where 1 ± cos θ is not small, else sin θ over twice the other
        // (exact quarter turns: both are √½ there).
        let length = super::norm(&a) * super::norm(&b);
        let (c, s) = (cos / length, sin / length);
        let (half_cos, half_sin) = if c.abs() <= 0.5 {
            (((1.0 + c) / 2.0).sqrt(), ((1.0 - c) / 2.0).sqrt())
        } else if c > 0.0 {
            let w = ((1.0 + c) / 2.0).sqrt();
            (w, s / (2.0 * w))
        } else {
            let v = ((1.0 - c) / 2.0).sqrt();
            (s / (2.0 * v), v)
        };
        let [x, y, z] = axis.map(|k| half_sin * (k / sin));
        Ok((Rotation::from_product([half_cos, x, y, z]), false))
    }
}

impl Rotation {
    /// The frame looking along `forward` with `up` up: its x axis the direction of forward, its z
    /// axis the part of up across forward (Gram–Schmidt), y = z × x — a body frame FLU, as the
    /// rotation whose matrix has those axes as columns.
    ///
    /// ```
    /// use rot::rotation::{QuatSign, Rotation};
    ///
    /// // Looking along y (north in ENU) with z up: a quarter turn about z.
    /// let r = Rotation::look_at([0.0, 5.0, 0.0], [0.0, 0.2, 1.0])?;
    /// let h = std::f64::consts::FRAC_1_SQRT_2;
    /// assert_eq!(r.to_quat(QuatSign::Positive), [h, 0.0, 0.0, h]);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn look_at(forward: [f64; 3], up: [f64; 3]) -> Result<Rotation, RotationError> {
        for (v, what) in [(forward, "forward direction"), (up, "up direction")] {
            if v.iter().any(|x| !x.is_finite()) {
                return Err(RotationError::NotFinite { what });
            }
            if v == [0.0; 3] {
                return Err(RotationError::ZeroDirection { what });
            }
        }
        let x = normalized(scaled(forward));
        let u = scaled(up);
        let along = dot(u, x);
        let z: [f64; 3] = std::array::from_fn(|k| (-along).mul_add(x[k], u[k]));
        let n = super::norm(&z);
        if n <= 1e-12 * super::norm(&u) {
            return Err(RotationError::UpAlongForward);
        }
        let z = z.map(|c| c / n);
        let y = cross(z, x);
        let m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]];
        Ok(Rotation::from_matrix(m, f64::INFINITY)?.rotation)
    }
}

/// The Hamilton product a ⊗ b of quaternions [w, x, y, z] in double-double. The terms are summed in
/// pairs (w·v with v·w, and the two of each cross product), so that the vector part of q* ⊗ q is
/// exactly zero, as is a component whose exact value is ([`cancelled`]).
#[inline(always)]
fn product_dd([w1, x1, y1, z1]: [Dd; 4], [w2, x2, y2, z2]: [Dd; 4]) -> [Dd; 4] {
    let c = cancelled;
    [
        c(c(w1 * w2, -(x1 * x2)), -(y1 * y2 + z1 * z2)),
        c(c(w1 * x2, x1 * w2), c(y1 * z2, -(z1 * y2))),
        c(c(w1 * y2, y1 * w2), c(z1 * x2, -(x1 * z2))),
        c(c(w1 * z2, z1 * w2), c(x1 * y2, -(y1 * x2))),
    ]
}

impl Rotation {
    /// The composition self·other: `other` acts on a vector first, as the seed's T₂T₁ (§2.3).
    ///
    /// ```
    /// use rot::rotation::{Angle, QuatSign, Rotation};
    ///
    /// let rx = Rotation::from_axis_angle([1.0, 0.0, 0.0], Angle::degrees(90.0))?;
    /// let rz = Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(90.0))?;
    /// let both = rz.compose(&rx); // rx first, then rz
    /// assert_eq!(both.apply([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
    /// assert_eq!(both.apply([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
    /// let none = both.compose(&both.inverse());
    /// assert_eq!(none.to_quat(QuatSign::Positive), [1.0, 0.0, 0.0, 0.0]);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn compose(&self, other: &Rotation) -> Rotation {
        self.planar_compose(other).unwrap_or_else(|| {
            let (a, b) = (self.wxyz_dd(), other.wxyz_dd());
            Rotation::from_dd(super::dd::fused(
                #[inline(always)]
                || product_dd(a, b),
            ))
        })
    }

    /// The inverse, Rᵀ (§2.2): the conjugate quaternion (in the plane, the conjugate complex
    /// number).
    pub fn inverse(&self) -> Rotation {
        if let Some(turn) = self.held_turn() {
            return Rotation::turn(turn.inverse());
        }
        let [w, x, y, z] = self.wxyz_dd();
        Rotation {
            held: super::Held::Space([w, -x, -y, -z]),
        }
    }

    /// R v: the vector turned by the rotation (the same as p v p*, §3.3.3).
    pub fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        let r = self.to_matrix();
        [dot(r[0], v), dot(r[1], v), dot(r[2], v)]
    }

    /// The angle θ ∈ [0, π] of the rotation self⁻¹·other (the geodesic distance, 2·atan2(‖v‖, |w|)),
    /// and its unit axis ((1, 0, 0) where the angle is 0). The angle of a rotation to itself is exactly 0.
    ///
    /// ```
    /// use rot::rotation::{Angle, Rotation};
    ///
    /// let rz = |deg| Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(deg));
    /// let (angle, axis) = rz(170.0)?.angle_to(&rz(-170.0)?); // the short way round
    /// assert!((angle.to_degrees() - 20.0).abs() < 1e-12);
    /// assert_eq!(axis, [0.0, 0.0, 1.0]);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn angle_to(&self, other: &Rotation) -> (f64, [f64; 3]) {
        let (axis, angle) = self
            .inverse()
            .compose(other)
            .to_axis_angle(super::AngleUnit::Radians);
        (angle, axis)
    }

    /// The rotation a fraction `t` of the way from self to `other` along the shorter arc (slerp):
    /// self·exp(t·log(self⁻¹·other)), through the rotation vector of the relative rotation, so that
    /// small steps keep their relative precision; exactly self at 0 and `other` at 1.
    pub fn slerp(&self, other: &Rotation, t: f64) -> Rotation {
        if t == 0.0 {
            return *self;
        }
        if t == 1.0 {
            return *other;
        }
        if let Some(r) = self.planar_slerp(other, t) {
            return r;
        }
        let step = self
            .inverse()
            .compose(other)
            .to_rotvec(super::AngleUnit::Radians);
        let part = Rotation::from_rotvec(step.map(|x| x * t), super::AngleUnit::Radians)
            .expect("a finite rotation vector");
        self.compose(&part)
    }

    /// The left multiplication matrix q⁺ of the quaternion (§3.3.4: q_a q_b = q_a⁺ q_b), row-major, of
    /// the quaternion with w ≥ 0.
    ///
    /// ```
    /// use rot::rotation::{Angle, QuatSign, Rotation};
    ///
    /// let a = Rotation::from_axis_angle([1.0, 2.0, 3.0], Angle::radians(0.3))?;
    /// let b = Rotation::from_axis_angle([-1.0, 0.5, 2.0], Angle::radians(1.1))?;
    /// let qb = b.to_quat(QuatSign::Positive);
    /// let ab = a.compose(&b).to_quat(QuatSign::Positive);
    /// for (row, expected) in a.quat_left().iter().zip(ab) {
    ///     let product: f64 = row.iter().zip(qb).map(|(m, q)| m * q).sum();
    ///     assert!((product - expected).abs() < 1e-15);
    /// }
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn quat_left(&self) -> [[f64; 4]; 4] {
        let [w, x, y, z] = positive(self.wxyz());
        [[w, -x, -y, -z], [x, w, -z, y], [y, z, w, -x], [z, -y, x, w]]
    }

    /// The right multiplication matrix q⊕ (§3.3.4: q_a q_b = q_b⊕ q_a), row-major, of the quaternion with
    /// w ≥ 0.
    pub fn quat_right(&self) -> [[f64; 4]; 4] {
        let [w, x, y, z] = positive(self.wxyz());
        [[w, -x, -y, -z], [x, w, z, -y], [y, -z, w, x], [z, y, -x, w]]
    }
}

/// The skew matrix v^ of §1.3, for which v^ u = v × u.
///
/// ```
/// let m = rot::rotation::hat([1.0, 2.0, 3.0]);
/// assert_eq!(m, [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]);
/// ```
pub fn hat([x, y, z]: [f64; 3]) -> [[f64; 3]; 3] {
    [[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::{Angle, AngleUnit, EulerSequence, QuatSign};

    fn rz(deg: f64) -> Rotation {
        Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(deg)).unwrap()
    }

    #[test]
    fn composition_and_inverse() {
        assert_eq!(
            rz(30.0).compose(&rz(60.0)).to_matrix(),
            rz(90.0).to_matrix()
        );
        let r =
            Rotation::from_euler(EulerSequence::ZYX, [0.3, -1.1, 2.0].map(Angle::radians)).unwrap();
        let id = r.compose(&r.inverse()).to_quat(QuatSign::Positive);
        assert_eq!(id, [1.0, 0.0, 0.0, 0.0]);
        assert_eq!(r.angle_to(&r), (0.0, [1.0, 0.0, 0.0]));
        // The order: B acts first. Rx(90°) then Rz(90°) takes x to y, and y to z.
        let rx = Rotation::from_axis_angle([1.0, 0.0, 0.0], Angle::degrees(90.0)).unwrap();
        let m = rz(90.0).compose(&rx);
        assert_eq!(m.apply([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]);
        assert_eq!(m.apply([0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
    }

    #[test]
    fn angle_between() {
        let (angle, axis) = rz(10.0).angle_to(&rz(-30.0));
        assert!((angle - 40f64.to_radians()).abs() < 1e-15, "{angle}");
        assert_eq!(axis, [0.0, 0.0, -1.0]);
        let (angle, _) = rz(170.0).angle_to(&rz(-170.0));
        assert!((angle - 20f64.to_radians()).abs() < 1e-15, "{angle}");
        let _ = AngleUnit::Radians;
    }

    #[test]
    fn multiplication_matrices() {
        let a =
            Rotation::from_euler(EulerSequence::ZYX, [0.3, -1.1, 2.0].map(Angle::radians)).unwrap();
        let b =
            Rotation::from_euler(EulerSequence::ZYX, [-0.7, 0.4, 1.0].map(Angle::radians)).unwrap();
        let (qa, qb) = (a.to_quat(QuatSign::Positive), b.to_quat(QuatSign::Positive));
        let ab = product_dd(qa.map(Dd::of), qb.map(Dd::of)).map(Dd::value);
        let left = a.quat_left();
        let right = b.quat_right();
        for i in 0..4 {
            assert!((dot(left[i], qb) - ab[i]).abs() < 1e-15);
            assert!((dot(right[i], qa) - ab[i]).abs() < 1e-15);
        }
        assert_eq!(
            hat([1.0, 2.0, 3.0]),
            [[0.0, -3.0, 2.0], [3.0, 0.0, -1.0], [-2.0, 1.0, 0.0]]
        );
    }
}
