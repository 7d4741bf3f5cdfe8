//! The average of rotations (Markley, Cheng, Crassidis and Oshman 2007, "Averaging quaternions"): the
//! chordal L2 mean, the rotation R̄ minimising Σ wᵢ ‖R̄ − Rᵢ‖²_F, whose quaternion is the principal
//! eigenvector of M = Σ wᵢ qᵢ qᵢᵀ (scipy's `Rotation.mean`). q and −q give one qqᵀ, so the signs of
//! the quaternions do not matter, as averaging their components would.

use super::{Pose, Rotation, Sum};
use nalgebra::{Matrix4, Vector4};

/// Why rotations have no mean.
#[derive(Clone, Copy, Debug, PartialEq, thiserror::Error)]
pub enum MeanError {
    /// No rotations, or only ones of weight zero.
    #[error("there is nothing to average: no rotations, or only ones of weight 0")]
    Empty,
    /// A weight that is negative or not finite.
    #[error("a weight is at least 0 and finite, not {0}")]
    BadWeight(f64),
    /// Weights or translations so large that their sums overflow.
    #[error("the weights or translations are too large to average: their sums overflow")]
    TooLarge,
    /// The two largest eigenvalues of M are equal to rounding: rotations spread so evenly have no
    /// one mean (two half a turn apart, four about the axes).
    #[error("the rotations have no single mean: they are spread so evenly that a whole set of rotations averages them as well (the two largest eigenvalues of Σ w q qᵀ are equal to rounding)")]
    NotUnique,
}

/// The mean of rotations (and of translations) taken in one at a time: nothing is held.
#[derive(Clone, Copy, Debug, Default)]
pub struct Mean {
    /// How many had weight above 0.
    count: u64,
    weight: Sum,
    /// M's upper triangle, row by row: each product qⱼqₖwᵢ added with its rounding errors.
    m: [Sum; 10],
    /// Σ wᵢ tᵢ.
    t: [Sum; 3],
    /// The first pose of weight above 0, and whether every later one was the same.
    first: Option<Pose>,
    same: bool,
    /// Σ wᵢ cᵢ and Σ wᵢ sᵢ of turns held in the plane (§3.3.1), while every one is.
    plane: Option<[Sum; 2]>,
}

/// The indices (j, k), j ≤ k, of M's upper triangle, in the order `Mean::m` keeps them.
const UPPER: [(usize, usize); 10] = [
    (0, 0),
    (0, 1),
    (0, 2),
    (0, 3),
    (1, 1),
    (1, 2),
    (1, 3),
    (2, 2),
    (2, 3),
    (3, 3),
];

/// The mean and how well it is determined.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Average {
    /// The mean rotation, with the weighted mean of the translations.
    pub pose: Pose,
    /// (λ₁ − λ₂)/λ₁ of M: 1 for rotations all alike, near 0 where they are spread so evenly that
    /// the mean is barely determined (its error is about ε over this).
    pub gap: f64,
    /// The rotations averaged (those of weight above 0).
    pub count: u64,
}

impl Mean {
    /// Takes in `pose` with weight `w` (≥ 0; 0 leaves it out).
    pub fn add(&mut self, pose: &Pose, w: f64) -> Result<(), MeanError> {
        if !(w >= 0.0 && w.is_finite()) {
            return Err(MeanError::BadWeight(w));
        }
        if w == 0.0 {
            return Ok(());
        }
        match self.first {
            None => {
                self.first = Some(*pose);
                self.same = true;
                self.plane = Some([Sum::default(); 2]);
            }
            Some(first) => self.same &= same(&first, pose),
        }
        match (&mut self.plane, pose.rotation.held_plane()) {
            (Some(sums), Some(cs)) => {
                for (sum, x) in sums.iter_mut().zip(cs) {
                    // w·x with its rounding error.
                    let p = w * x;
                    sum.add(p);
                    sum.add(w.mul_add(x, -p));
                }
            }
            (plane, _) => *plane = None,
        }
        self.count += 1;
        self.weight.add(w);
        let q = pose.rotation.to_quat(super::QuatSign::Keep);
        // ‖q‖² − 1, which a quaternion unit only to rounding leaves at a few ε: q qᵀ/‖q‖² is that of
        // the rotation exactly, q qᵀ of one a few ε from it (amplified by 1/gap in the mean).
        let mut norm = Sum::default();
        for c in q {
            let s = c * c;
            norm.add(s);
            norm.add(c.mul_add(c, -s));
        }
        let d = (norm.s - 1.0) + norm.c;
        for (sum, (j, k)) in self.m.iter_mut().zip(UPPER) {
            // w·qⱼ·qₖ·(1 − d) as the sum of four doubles, within about ε² of w·qⱼ·qₖ/‖q‖².
            let p = q[j] * q[k];
            let e = q[j].mul_add(q[k], -p);
            let wp = w * p;
            sum.add(wp);
            sum.add(w.mul_add(p, -wp));
            sum.add(w * e);
            sum.add(-wp * d);
        }
        for (sum, x) in self.t.iter_mut().zip(pose.translation) {
            sum.add(w * x);
        }
        Ok(())
    }

    /// The mean: the principal eigenvector of M, refined by Newton steps on M as summed (to about
    /// ε, and to about ε² over the gap where the eigenvalues are close); the one pose itself where
    /// all were alike.
    pub fn average(&self) -> Result<Average, MeanError> {
        let Some(first) = self.first else {
            return Err(MeanError::Empty);
        };
        let weight = self.weight.value();
        let t = self.t.map(|s| s.value() / weight);
        if !weight.is_finite() || t.iter().any(|x| !x.is_finite()) {
            return Err(MeanError::TooLarge);
        }
        if self.same {
            return Ok(Average {
                pose: Pose::new(first.rotation, t),
                gap: 1.0,
                count: self.count,
            });
        }
        if let Some([c, s]) = self.plane {
            return self.planar(c.value(), s.value(), weight, t);
        }
        // M in two parts, the rounded sum and what rounding left (not divided by Σw, which would
        // round it again: the eigenvector does not depend on M's scale).
        let (mut hi, mut lo) = (Matrix4::zeros(), Matrix4::zeros());
        for (sum, (j, k)) in self.m.iter().zip(UPPER) {
            let v = sum.value();
            let rest = (sum.s - v) + sum.c;
            for (a, b) in [(j, k), (k, j)] {
                hi[(a, b)] = v;
                lo[(a, b)] = rest;
            }
        }
        let p = principal(&hi, &lo).ok_or(MeanError::TooLarge)?;
        let gap = (p.first - p.second) / p.first;
        if gap.is_nan() || gap <= 16.0 * f64::EPSILON {
            return Err(MeanError::NotUnique);
        }
        let q = p.vector;
        let rotation = Rotation::from_quat(q, f64::INFINITY)
            .map_err(|_| MeanError::NotUnique)?
            .rotation;
        Ok(Average {
            pose: Pose::new(rotation, t),
            gap,
            count: self.count,
        })
    }
}

impl Mean {
    /// The mean of turns in the plane: the direction of Σ wᵢ (cᵢ, sᵢ), the circular mean
    /// atan2(Σ wᵢ sin θᵢ, Σ wᵢ cos θᵢ) (M's eigenvector, in the plane: M's 2×2 block is
    /// ½[W + C, S; S, W − C], whose eigenvalues are (W ± |(C, S)|)/2).
    fn planar(&self, c: f64, s: f64, weight: f64, t: [f64; 3]) -> Result<Average, MeanError> {
        let r = super::norm(&[c, s]);
        let gap = 2.0 * r / (weight + r);
        if gap.is_nan() || gap <= 16.0 * f64::EPSILON {
            return Err(MeanError::NotUnique);
        }
        let rotation = Rotation::from_complex([c, s], f64::INFINITY)
            .map_err(|_| MeanError::NotUnique)?
            .rotation;
        Ok(Average {
            pose: Pose::new(rotation, t),
            gap,
            count: self.count,
        })
    }
}

/// Whether two poses are the same rotation (either sign of its quaternion) and translation.
fn same(a: &Pose, b: &Pose) -> bool {
    let (p, q) = (
        a.rotation.to_quat(super::QuatSign::Keep),
        b.rotation.to_quat(super::QuatSign::Keep),
    );
    (p == q || p == q.map(|c| -c)) && a.translation == b.translation
}

/// The eigenvector of the largest eigenvalue of a symmetric 4×4 matrix, with that eigenvalue and the
/// next: what the mean of rotations and Horn's alignment of points are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) struct Principal {
    /// The unit eigenvector.
    pub vector: [f64; 4],
    /// The largest eigenvalue and the next.
    pub first: f64,
    pub second: f64,
}

/// The principal eigenvector of the symmetric M = hi + lo (lo the rounding errors of hi's entries,
/// or zero): Jacobi's rotations on hi, which leave an entry that is exactly zero alone (rotations
/// about one axis average to one about it, with no 1e-30 about the others), then Newton steps on
/// hi + lo until one changes v by no more than rounding: v + δ with (M − λI + λ v vᵀ) δ = −(M v −
/// λ v), the residual summed with its rounding errors and solved by elimination (which keeps those
/// zeros too); the eigenvalue is v's Rayleigh quotient, summed likewise. None where M is not
/// finite.
pub(super) fn principal(hi: &Matrix4<f64>, lo: &Matrix4<f64>) -> Option<Principal> {
    if hi.iter().chain(lo.iter()).any(|x| !x.is_finite()) {
        return None;
    }
    let (values, vectors) = jacobi(hi);
    let mut order = [0, 1, 2, 3];
    order.sort_by(|&i, &j| values[j].total_cmp(&values[i]));
    let lambda = values[order[0]];
    let mut v: Vector4<f64> = vectors.column(order[0]).into();
    // Each step gains about −log₁₀ of ε/gap digits: one where the eigenvalues are well apart, a few
    // where they are close (vectors all within 1e-6 of a line); it stops where a step changes v by
    // no more than rounding, or grows.
    let mut last = f64::INFINITY;
    for _ in 0..12 {
        // r = (hi + lo) v − λ v, each component summed with its rounding errors.
        let r = Vector4::from_fn(|a, _| {
            let mut s = Sum::default();
            for b in 0..4 {
                let p = hi[(a, b)] * v[b];
                s.add(p);
                s.add(hi[(a, b)].mul_add(v[b], -p));
                s.add(lo[(a, b)] * v[b]);
            }
            let p = lambda * v[a];
            s.add(-p);
            s.add(-lambda.mul_add(v[a], -p));
            s.value()
        });
        // (Where λ is 0, M is: the deflation then adds nothing, and v stays.)
        let deflated = hi - Matrix4::identity() * lambda + v * v.transpose() * lambda;
        let Some(delta) = deflated.lu().solve(&(-r)) else {
            break;
        };
        // The step across v (along it, it only rescales).
        let across = delta - v * v.dot(&delta);
        let size = across.norm();
        if size.is_nan() || size >= last {
            break;
        }
        v = (v + delta).normalize();
        last = size;
        if size <= f64::EPSILON * 1e-3 {
            break;
        }
    }
    // The eigenvalue as v's Rayleigh quotient vᵀ M v, summed with its rounding errors: its error is
    // the square of v's.
    let mut quotient = Sum::default();
    for a in 0..4 {
        for b in 0..4 {
            let va = v[a] * v[b];
            let ve = v[a].mul_add(v[b], -va);
            let p = hi[(a, b)] * va;
            quotient.add(p);
            quotient.add(hi[(a, b)].mul_add(va, -p));
            quotient.add(hi[(a, b)] * ve + lo[(a, b)] * va);
        }
    }
    Some(Principal {
        vector: [v[0], v[1], v[2], v[3]],
        first: quotient.value(),
        second: values[order[1]],
    })
}

/// The eigenvalues and eigenvectors (columns) of a symmetric 4×4 matrix, by cyclic Jacobi
/// rotations until no off-diagonal entry is left that changes a diagonal one.
fn jacobi(m: &Matrix4<f64>) -> ([f64; 4], Matrix4<f64>) {
    let mut a = *m;
    let mut v = Matrix4::identity();
    for _ in 0..64 {
        let mut rotated = false;
        for p in 0..3 {
            for q in p + 1..4 {
                let apq = a[(p, q)];
                if apq == 0.0 {
                    continue;
                }
                let (app, aqq) = (a[(p, p)], a[(q, q)]);
                // Negligible next to both diagonal entries: zero (Rutishauser's test).
                if app.abs() + 100.0 * apq.abs() == app.abs()
                    && aqq.abs() + 100.0 * apq.abs() == aqq.abs()
                {
                    a[(p, q)] = 0.0;
                    a[(q, p)] = 0.0;
                    continue;
                }
                rotated = true;
                let theta = (aqq - app) / (2.0 * apq);
                let t = if theta.abs() > 1e150 {
                    0.5 / theta
                } else {
                    theta.signum() / (theta.abs() + theta.mul_add(theta, 1.0).sqrt())
                };
                let c = 1.0 / t.mul_add(t, 1.0).sqrt();
                let s = t * c;
                for k in 0..4 {
                    let (akp, akq) = (a[(k, p)], a[(k, q)]);
                    a[(k, p)] = c * akp - s * akq;
                    a[(k, q)] = s * akp + c * akq;
                }
                for k in 0..4 {
                    let (apk, aqk) = (a[(p, k)], a[(q, k)]);
                    a[(p, k)] = c * apk - s * aqk;
                    a[(q, k)] = s * apk + c * aqk;
                }
                for k in 0..4 {
                    let (vkp, vkq) = (v[(k, p)], v[(k, q)]);
                    v[(k, p)] = c * vkp - s * vkq;
                    v[(k, q)] = s * vkp + c * vkq;
                }
            }
        }
        if !rotated {
            break;
        }
    }
    ([a[(0, 0)], a[(1, 1)], a[(2, 2)], a[(3, 3)]], v)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::Angle;

    fn rz(degrees: f64) -> Pose {
        Pose::from(Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(degrees)).unwrap())
    }

    #[test]
    fn turns_about_one_axis_average_to_the_middle_and_signs_do_not_matter() {
        let mut m = Mean::default();
        for d in [10.0, 20.0, 30.0] {
            m.add(&rz(d), 1.0).unwrap();
        }
        let a = m.average().unwrap();
        assert!(a.pose.rotation.angle_to(&rz(20.0).rotation).0 < 1e-16);
        // The same rotations as −q: the same mean.
        let mut flipped = Mean::default();
        for d in [10.0, 20.0 + 360.0, 30.0] {
            flipped.add(&rz(d), 1.0).unwrap();
        }
        let b = flipped.average().unwrap();
        assert!(a.pose.rotation.angle_to(&b.pose.rotation).0 < 1e-16);
    }

    #[test]
    fn one_pose_is_its_own_mean_and_bad_weights_are_refused() {
        let mut m = Mean::default();
        let p = Pose::new(rz(33.0).rotation, [1.0, 2.0, 3.0]);
        m.add(&p, 2.0).unwrap();
        m.add(&rz(90.0), 0.0).unwrap();
        assert_eq!(m.average().unwrap().pose, p);
        assert_eq!(m.add(&p, -1.0), Err(MeanError::BadWeight(-1.0)));
        assert!(m.add(&p, f64::NAN).is_err());
        assert_eq!(Mean::default().average(), Err(MeanError::Empty));
        let mut zero = Mean::default();
        zero.add(&p, 0.0).unwrap();
        assert_eq!(zero.average(), Err(MeanError::Empty));
    }

    #[test]
    fn rotations_half_a_turn_apart_have_no_single_mean() {
        let mut m = Mean::default();
        m.add(&rz(0.0), 1.0).unwrap();
        m.add(&rz(180.0), 1.0).unwrap();
        assert_eq!(m.average(), Err(MeanError::NotUnique));
    }
}

#[cfg(test)]
mod properties {
    use super::*;
    use crate::rotation::{Angle, QuatSign};
    use proptest::prelude::*;

    fn rotation() -> impl Strategy<Value = Rotation> {
        (
            0.0f64..std::f64::consts::PI,
            -1.0f64..1.0,
            0.0f64..std::f64::consts::TAU,
        )
            .prop_map(|(a, z, phi)| {
                let r = (1.0 - z * z).sqrt();
                Rotation::from_axis_angle([r * phi.cos(), r * phi.sin(), z], Angle::radians(a))
                    .unwrap()
            })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        /// The mean of rotations clustered about any one is near it, does not change when
        /// quaternions change sign (to the bit: q qᵀ is the same), and turns with the set:
        /// mean(R Rᵢ) = R mean(Rᵢ) within 4 ε.
        #[test]
        fn means_ignore_signs_and_turn_with_the_set(
            base in rotation(), turn in rotation(),
            offsets in prop::collection::vec((rotation(), 0.0f64..1.0, 0.01f64..2.0), 1..12),
            flips in prop::collection::vec(any::<bool>(), 12),
        ) {
            let (mut plain, mut flipped, mut turned) = (Mean::default(), Mean::default(), Mean::default());
            for (k, (r, scale, w)) in offsets.iter().enumerate() {
                // Offsets up to `scale` of a turn by r: clustered about base.
                let small = Rotation::identity().slerp(r, *scale * 0.3);
                let q = base.compose(&small);
                plain.add(&Pose::from(q), *w).unwrap();
                let signed = if flips[k] {
                    let [a, b, c, d] = q.to_quat(QuatSign::Keep);
                    Rotation::from_quat([-a, -b, -c, -d], f64::INFINITY).unwrap().rotation
                } else {
                    q
                };
                flipped.add(&Pose::from(signed), *w).unwrap();
                turned.add(&Pose::from(turn.compose(&q)), *w).unwrap();
            }
            let m = plain.average().unwrap().pose.rotation;
            let f = flipped.average().unwrap().pose.rotation;
            prop_assert_eq!(m.to_quat(QuatSign::Positive), f.to_quat(QuatSign::Positive));
            let t = turned.average().unwrap().pose.rotation;
            prop_assert!(t.angle_to(&turn.compose(&m)).0 <= 4.0 * f64::EPSILON);
            prop_assert!(m.angle_to(&base).0 <= 0.3 * std::f64::consts::PI + 1e-12);
        }
    }
}
