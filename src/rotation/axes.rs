//! Changes of axes: a rotation or pose re-expressed in other axes, R′ = S_w R S_bᵀ and T′ = S_w T S_bᵀ,
//! where S_w and S_b are signed permutations (each new axis is an old one, or its opposite) of the
//! reference frame and of the moving frame.
//!
//! Signed permutations move numbers without arithmetic, so a translation or a vector is mapped
//! exactly. A rotation's quaternion is mapped by one integer 4×4 matrix (the product of the left and
//! right multiplications by the two maps' quaternions, scaled to small integers), each component a
//! compensated sum of exact products, scaled by a power of two or by √½ in double-double and rounded
//! once.
//! A change of handedness (det S = −1) is allowed where both frames change it, so that the result is
//! still a rotation.

use super::{Pose, Rotation};
use std::f64::consts::FRAC_1_SQRT_2;

/// √½ − FRAC_1_SQRT_2: what the double left out.
const FRAC_1_SQRT_2_LO: f64 = -4.833646656726457e-17;

/// A signed permutation of three axes: new coordinates from old ones, v′ = S v, where each row of S
/// has one entry ±1.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AxisMap {
    /// For each new axis, the old axis it is (0, 1, 2) and whether it points the other way.
    rows: [(u8, bool); 3],
}

impl AxisMap {
    /// The identity: the same axes.
    pub const IDENTITY: AxisMap = AxisMap {
        rows: [(0, false), (1, false), (2, false)],
    };

    /// The map whose new axis i is the old axis `rows[i].0`, reversed where `rows[i].1`; none where
    /// two new axes would be one old axis.
    ///
    /// ```
    /// use rot::rotation::AxisMap;
    ///
    /// // ENU to NED: north is the old y, east the old x, down the old −z.
    /// let enu_ned = AxisMap::new([(1, false), (0, false), (2, true)]).unwrap();
    /// assert_eq!(enu_ned.apply([1.0, 2.0, 3.0]), [2.0, 1.0, -3.0]);
    /// assert_eq!(enu_ned.det(), 1);
    /// assert!(AxisMap::new([(0, false), (0, true), (2, false)]).is_none());
    /// ```
    pub fn new(rows: [(usize, bool); 3]) -> Option<AxisMap> {
        let mut seen = [false; 3];
        for (axis, _) in rows {
            if axis > 2 || std::mem::replace(&mut seen[axis], true) {
                return None;
            }
        }
        Some(AxisMap {
            rows: rows.map(|(axis, reversed)| (axis as u8, reversed)),
        })
    }

    /// The matrix S, row-major.
    pub fn matrix(&self) -> [[i8; 3]; 3] {
        let mut m = [[0; 3]; 3];
        for (i, (axis, reversed)) in self.rows.iter().enumerate() {
            m[i][usize::from(*axis)] = if *reversed { -1 } else { 1 };
        }
        m
    }

    /// det S: 1 where the map keeps handedness, −1 where it changes it.
    pub fn det(&self) -> i8 {
        let [a, b, c] = self.matrix();
        a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
            + a[2] * (b[0] * c[1] - b[1] * c[0])
    }

    /// The inverse map, Sᵀ.
    pub fn inverse(&self) -> AxisMap {
        let mut rows = [(0, false); 3];
        for (i, (axis, reversed)) in self.rows.iter().enumerate() {
            rows[usize::from(*axis)] = (i as u8, *reversed);
        }
        AxisMap { rows }
    }

    /// The map `self` after `first`: v ↦ S_self S_first v.
    pub fn after(&self, first: &AxisMap) -> AxisMap {
        AxisMap {
            rows: self.rows.map(|(axis, reversed)| {
                let (old, r) = first.rows[usize::from(axis)];
                (old, reversed != r)
            }),
        }
    }

    /// S v, exactly.
    pub fn apply(&self, v: [f64; 3]) -> [f64; 3] {
        self.rows.map(|(axis, reversed)| {
            let x = v[usize::from(axis)];
            if reversed {
                -x
            } else {
                x
            }
        })
    }

    /// The quaternion of the rotation det(S)·S, scaled so that its components are 0 or ±1 (the 24
    /// rotations of a cube have unit quaternions whose non-zero components are all equal in size).
    fn quaternion(&self) -> [i32; 4] {
        let m = self.matrix().map(|r| r.map(|x| i32::from(x * self.det())));
        let trace = m[0][0] + m[1][1] + m[2][2];
        // 4·q·q_k for the largest component q_k (Shepperd), all integers.
        let q = if trace >= m[0][0].max(m[1][1]).max(m[2][2]) {
            [
                1 + trace,
                m[2][1] - m[1][2],
                m[0][2] - m[2][0],
                m[1][0] - m[0][1],
            ]
        } else if m[0][0] >= m[1][1] && m[0][0] >= m[2][2] {
            [
                m[2][1] - m[1][2],
                1 + m[0][0] - m[1][1] - m[2][2],
                m[0][1] + m[1][0],
                m[0][2] + m[2][0],
            ]
        } else if m[1][1] >= m[2][2] {
            [
                m[0][2] - m[2][0],
                m[0][1] + m[1][0],
                1 + m[1][1] - m[0][0] - m[2][2],
                m[1][2] + m[2][1],
            ]
        } else {
            [
                m[1][0] - m[0][1],
                m[0][2] + m[2][0],
                m[1][2] + m[2][1],
                1 + m[2][2] - m[0][0] - m[1][1],
            ]
        };
        q.map(i32::signum)
    }
}

/// Σ cᵢ·qᵢ for small integers cᵢ, whose products are exact, as the sum and what rounding it left out
/// (TwoSum at each step).
#[inline]
fn integer_dot(c: [f64; 4], q: [f64; 4]) -> (f64, f64) {
    let (mut sum, mut err) = (0.0f64, 0.0f64);
    for k in 0..4 {
        let p = c[k] * q[k];
        let s = sum + p;
        let z = s - sum;
        err += (sum - (s - z)) + (p - z);
        sum = s;
    }
    (sum, err)
}

/// The Hamilton product of integer quaternions.
fn product([w1, x1, y1, z1]: [i32; 4], [w2, x2, y2, z2]: [i32; 4]) -> [i32; 4] {
    [
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ]
}

/// A change of the axes of both frames, settled once: R ↦ S_w R S_bᵀ and T ↦ S_w T S_bᵀ, the
/// quaternion map an integer 4×4 matrix and its scale.
///
/// ```
/// use rot::rotation::{Angle, AxisMap, Reexpression, Rotation};
///
/// // A yaw of 30° about up (ENU, FLU) is a heading of 60° about down (NED, FRD).
/// let enu_ned = AxisMap::new([(1, false), (0, false), (2, true)]).unwrap();
/// let flu_frd = AxisMap::new([(0, false), (1, true), (2, true)]).unwrap();
/// let change = Reexpression::new(enu_ned, flu_frd).unwrap();
/// let yaw = Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(30.0))?;
/// let m = change.rotation(&yaw).to_matrix();
/// // The body's forward axis, at 60° from north: (cos 60°, sin 60°, 0) in NED.
/// assert!((m[0][0] - 0.5).abs() <= 2.0 * f64::EPSILON);
/// assert!((m[1][0] - 0.75f64.sqrt()).abs() <= 2.0 * f64::EPSILON);
/// // Maps of different handedness would make a reflection.
/// let mirror = AxisMap::new([(0, false), (1, true), (2, false)]).unwrap();
/// assert!(Reexpression::new(mirror, AxisMap::IDENTITY).is_none());
/// # Ok::<(), rot::rotation::RotationError>(())
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Reexpression {
    world: AxisMap,
    /// Row i: the coefficients of component i of a ⊗ q ⊗ b*, for the integer quaternions a, b of
    /// the two maps' rotations.
    rows: [[f64; 4]; 4],
    /// The scale of the result: a power of two, times √½ where `root`.
    power: f64,
    root: bool,
}

impl Reexpression {
    /// The change S_w · S_bᵀ of `world` and `body`; none where the two differ in handedness.
    pub fn new(world: AxisMap, body: AxisMap) -> Option<Reexpression> {
        if world.det() != body.det() {
            return None;
        }
        let (a, b) = (world.quaternion(), body.quaternion());
        let b_conj = [b[0], -b[1], -b[2], -b[3]];
        // The images of the unit quaternions are the columns of the map.
        let columns = [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
            .map(|e| product(product(a, e), b_conj));
        let rows = std::array::from_fn(|i| columns.map(|c| f64::from(c[i])));
        // ‖a‖²‖b‖² is 1, 2, 4, 8 or 16: the result is M q over 1, √2, 2, 2√2 or 4.
        let squares = |q: [i32; 4]| q.iter().map(|x| x * x).sum::<i32>();
        let (power, root) = match squares(a) * squares(b) {
            1 => (1.0, false),
            2 => (1.0, true),
            4 => (0.5, false),
            8 => (0.5, true),
            _ => (0.25, false),
        };
        Some(Reexpression {
            world,
            rows,
            power,
            root,
        })
    }

    /// S_w R S_bᵀ: each quaternion component a compensated dot product, scaled in double-double
    /// and rounded once.
    #[inline]
    pub fn rotation(&self, r: &Rotation) -> Rotation {
        let q = r.wxyz();
        let mapped: [f64; 4] = std::array::from_fn(|i| {
            let (hi, lo) = integer_dot(self.rows[i], q);
            if self.root {
                // (hi + lo)·√½ rounded once: hi times the double of √½ exactly as p + e, then the
                // small terms.
                let p = hi * FRAC_1_SQRT_2;
                let e = hi.mul_add(FRAC_1_SQRT_2, -p);
                (p + (e + hi.mul_add(FRAC_1_SQRT_2_LO, lo * FRAC_1_SQRT_2))) * self.power
            } else {
                (hi + lo) * self.power
            }
        });
        Rotation::from_unit(mapped)
    }

    /// S_w T S_bᵀ = [S_w R S_bᵀ, S_w t].
    #[inline]
    pub fn pose(&self, p: &Pose) -> Pose {
        Pose::new(self.rotation(&p.rotation), self.world.apply(p.translation))
    }

    /// S_w v: a vector in the new axes of the reference frame.
    pub fn world(&self, v: [f64; 3]) -> [f64; 3] {
        self.world.apply(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::{Angle, EulerSequence, QuatSign};

    /// Every signed permutation of three axes.
    fn all_maps() -> Vec<AxisMap> {
        let perms = [
            [0, 1, 2],
            [0, 2, 1],
            [1, 0, 2],
            [1, 2, 0],
            [2, 0, 1],
            [2, 1, 0],
        ];
        let mut maps = Vec::new();
        for p in perms {
            for signs in 0..8 {
                let rows = std::array::from_fn(|i| (p[i], signs & (1 << i) != 0));
                maps.push(AxisMap::new(rows).unwrap());
            }
        }
        maps
    }

    fn matrix_product(a: [[f64; 3]; 3], b: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| (0..3).map(|k| a[i][k] * b[k][j]).sum()))
    }

    fn as_f64(m: [[i8; 3]; 3]) -> [[f64; 3]; 3] {
        m.map(|r| r.map(f64::from))
    }

    fn transpose(m: [[f64; 3]; 3]) -> [[f64; 3]; 3] {
        std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]))
    }

    #[test]
    fn maps_compose_and_invert() {
        let maps = all_maps();
        assert_eq!(maps.len(), 48);
        assert_eq!(maps.iter().filter(|m| m.det() == 1).count(), 24);
        for a in &maps {
            assert_eq!(a.after(&a.inverse()), AxisMap::IDENTITY);
            let v = [1.5, -2.25, 3.125];
            assert_eq!(a.inverse().apply(a.apply(v)), v);
            for b in &maps {
                assert_eq!(a.after(b).apply(v), a.apply(b.apply(v)));
            }
        }
    }

    /// S_w R S_bᵀ as a quaternion agrees with the product of the matrices, for every pair of maps of
    /// one handedness, and is exact where the maps are the same (a permutation of the components).
    #[test]
    fn re_expression_is_the_matrix_product() {
        let r =
            Rotation::from_euler(EulerSequence::ZYX, [0.3, -1.1, 2.0].map(Angle::radians)).unwrap();
        let maps = all_maps();
        for w in &maps {
            for b in &maps {
                let Some(change) = Reexpression::new(*w, *b) else {
                    assert_ne!(w.det(), b.det());
                    continue;
                };
                let mapped = change.rotation(&r);
                let m = mapped.to_matrix();
                let expected = matrix_product(
                    matrix_product(as_f64(w.matrix()), r.to_matrix()),
                    transpose(as_f64(b.matrix())),
                );
                for i in 0..3 {
                    for j in 0..3 {
                        assert!((m[i][j] - expected[i][j]).abs() < 1e-15, "{w:?} {b:?}");
                    }
                }
                if w == b {
                    let q = r.to_quat(QuatSign::Keep);
                    let p = mapped.to_quat(QuatSign::Keep);
                    let sorted = |x: [f64; 4]| {
                        let mut v = x[1..].iter().map(|c| c.abs()).collect::<Vec<_>>();
                        v.sort_by(f64::total_cmp);
                        (x[0].abs(), v)
                    };
                    assert_eq!(sorted(p), sorted(q), "{w:?}");
                }
            }
        }
    }
}
