//! Rigid motions, SE(3) (§2.1, §2.3): a rotation R and a translation t, the transform
//! T = [R t; 0ᵀ 1] that maps a point p to R p + t. A rotation is the pose with t = 0.
//!
//! Every translation is one compensated sum of products (R t₂ + t₁ as the dot product of a row of R and
//! 1 with t₂ and t₁), so each component is rounded about once, as the rotation's own operations are.

use super::ops::dot;
use super::Rotation;

/// A rigid motion: first turn by `rotation`, then move by `translation`.
///
/// ```
/// use rot::rotation::{Angle, Pose, Rotation};
///
/// let quarter = Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(90.0))?;
/// let t = Pose::new(quarter, [1.0, 2.0, 3.0]);
/// assert_eq!(t.apply([1.0, 0.0, 0.0]), [1.0, 3.0, 3.0]); // turned to y, then moved
/// assert_eq!(t.apply_vector([1.0, 0.0, 0.0]), [0.0, 1.0, 0.0]); // a direction is only turned
/// assert_eq!(t.inverse().translation, [-2.0, 1.0, -3.0]); // −Rᵀt
/// assert_eq!(t.inverse().apply([1.0, 3.0, 3.0]), [1.0, 0.0, 0.0]);
///
/// // In a composition the right-hand pose acts first.
/// let shift = Pose::translation([1.0, 0.0, 0.0]);
/// assert_eq!(t.compose(&shift).translation, [1.0, 3.0, 3.0]); // shift, then t
/// assert_eq!(shift.compose(&t).translation, [2.0, 2.0, 3.0]); // t, then shift
/// assert_eq!(t.distance_to(&shift), 13f64.sqrt());
/// # Ok::<(), rot::rotation::RotationError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// The rotation R, which turns a point first.
    pub rotation: Rotation,
    /// The translation t, added after the turn: where the origin moves to.
    pub translation: [f64; 3],
}

impl From<Rotation> for Pose {
    fn from(rotation: Rotation) -> Pose {
        Pose {
            rotation,
            translation: [0.0; 3],
        }
    }
}

impl Pose {
    /// The pose of `rotation` then `translation`.
    pub fn new(rotation: Rotation, translation: [f64; 3]) -> Pose {
        Pose {
            rotation,
            translation,
        }
    }

    /// The identity: no turn and no move.
    pub fn identity() -> Pose {
        Pose::from(Rotation::identity())
    }

    /// A pure translation.
    pub fn translation(t: [f64; 3]) -> Pose {
        Pose::new(Rotation::identity(), t)
    }

    /// The composition self·other = [R₁R₂, R₁t₂ + t₁] (§2.3: `other` acts on a point first).
    pub fn compose(&self, other: &Pose) -> Pose {
        Pose::new(
            self.rotation.compose(&other.rotation),
            self.apply(other.translation),
        )
    }

    /// The inverse [Rᵀ, −Rᵀt].
    pub fn inverse(&self) -> Pose {
        let r = self.rotation.to_matrix();
        let t = self.translation;
        let column = |j: usize| -dot([r[0][j], r[1][j], r[2][j]], t);
        Pose::new(self.rotation.inverse(), [column(0), column(1), column(2)])
    }

    /// R p + t: the point p moved by the pose.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = self.rotation.to_matrix();
        let t = self.translation;
        let row = |i: usize| dot([r[i][0], r[i][1], r[i][2], 1.0], [p[0], p[1], p[2], t[i]]);
        [row(0), row(1), row(2)]
    }

    /// R v: a direction turned by the pose (a translation does not move it).
    pub fn apply_vector(&self, v: [f64; 3]) -> [f64; 3] {
        self.rotation.apply(v)
    }

    /// The pose a fraction `t` of the way from self to `other`: the rotation by slerp along the
    /// shorter arc, the translation linearly, t_self + t (t_other − t_self); exactly self at 0 and
    /// exactly `other` at 1.
    ///
    /// ```
    /// use rot::rotation::{Angle, Pose, Rotation};
    ///
    /// let a = Pose::identity();
    /// let b = Pose::new(Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(90.0))?, [2.0, 0.0, 0.0]);
    /// let half = a.interpolate(&b, 0.5);
    /// assert_eq!(half.translation, [1.0, 0.0, 0.0]);
    /// let (angle, _) = a.rotation.angle_to(&half.rotation);
    /// assert!((angle.to_degrees() - 45.0).abs() < 1e-13);
    /// assert_eq!(a.interpolate(&b, 1.0), b);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn interpolate(&self, other: &Pose, t: f64) -> Pose {
        if t == 0.0 {
            return *self;
        }
        if t == 1.0 {
            return *other;
        }
        let (a, b) = (self.translation, other.translation);
        Pose::new(
            self.rotation.slerp(&other.rotation, t),
            std::array::from_fn(|k| t.mul_add(b[k] - a[k], a[k])),
        )
    }

    /// ‖t_other − t_self‖: how far apart the two origins are, the translation of self⁻¹·other.
    pub fn distance_to(&self, other: &Pose) -> f64 {
        let [a, b, c] = [0, 1, 2].map(|i| other.translation[i] - self.translation[i]);
        super::norm(&[a, b, c])
    }
}
