//! The similarity that best maps one set of points onto another (Umeyama 1991, "Least-squares
//! estimation of transformation parameters between two point patterns"): the R, t and c minimising
//! Σ ‖yᵢ − (c R xᵢ + t)‖², as evo's `umeyama_alignment`, with its sums compensated.

use super::dd::two_sum;
use super::{Angle, Pose, Rotation, Sum};
use nalgebra::{Matrix3, Matrix4};

/// A similarity transform: p ↦ c R p + t.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Similarity {
    /// The rotation R.
    pub rotation: Rotation,
    /// The translation t.
    pub translation: [f64; 3],
    /// The scale c (1 for a rigid motion).
    pub scale: f64,
}

/// Why points do not determine an alignment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
pub enum AlignError {
    /// Fewer than two points, or different numbers of them.
    #[error("an alignment needs as many points of each set, and at least two ({0} here)")]
    TooFew(usize),
    /// Positions so far out that their squares overflow.
    #[error("the positions are too far out to align: their squares overflow")]
    TooLarge,
    /// The points lie on one line, or are one point: the rotation about that line is unknown.
    #[error("the points lie on a line or at one point ({0} of them), which leaves the rotation about it unknown")]
    Degenerate(usize),
}

/// The sums over pairs of points (x, y), each of weight w, that an alignment needs, taken one pair
/// at a time so that a trajectory need not be held: about the first pair (which takes the
/// trajectories' distance from the origin out of the products), each sum carried with its rounding
/// errors; and Σ w y xᵀ about the origin, for vectors rather than points.
#[derive(Clone, Copy, Debug, Default)]
pub struct Moments {
    /// The pairs of weight above 0.
    n: usize,
    /// Σ w.
    weight: Sum,
    /// The first pair, the origin of the sums.
    origin: ([f64; 3], [f64; 3]),
    /// Σ w (x − x₀) and Σ w (y − y₀).
    x: [Sum; 3],
    y: [Sum; 3],
    /// Σ w (y − y₀)(x − x₀)ᵀ, row by row.
    yx: [[Sum; 3]; 3],
    /// Σ w ‖x − x₀‖².
    xx: Sum,
    /// Σ w y xᵀ, row by row, each product kept whole.
    raw: [[Sum; 3]; 3],
}

/// The means of x and y, the variance of x and the covariance of y and x (with the rounding errors
/// of its entries).
struct Central {
    mean_x: [f64; 3],
    mean_y: [f64; 3],
    sigma_x: f64,
    cov: Matrix3<f64>,
    cov_lo: Matrix3<f64>,
}

/// An entry of Horn's matrix: the signed entries s(a, b) of Σ that it sums.
type Terms = &'static [(f64, usize, usize)];

/// Adds w·(a_hi + a_lo)·(b_hi + b_lo) to `sum`, within about ε² of it.
fn add_product(sum: &mut Sum, w: f64, (ah, al): (f64, f64), (bh, bl): (f64, f64)) {
    let p = ah * bh;
    let pe = ah.mul_add(bh, -p);
    let wp = w * p;
    sum.add(wp);
    sum.add(w.mul_add(p, -wp));
    sum.add(w * (pe + ah * bl + al * bh));
}

/// A sum's value and what rounding it left.
fn parts(s: &Sum) -> (f64, f64) {
    let v = s.value();
    (v, (s.s - v) + s.c)
}

/// (a_hi + a_lo) / d, in two parts.
fn divided((ah, al): (f64, f64), d: f64) -> (f64, f64) {
    let q = ah / d;
    let rest = (-q).mul_add(d, ah);
    (q, (rest + al) / d)
}

impl Moments {
    /// Takes in the pair (x, y).
    pub fn add(&mut self, x: [f64; 3], y: [f64; 3]) {
        self.add_weighted(x, y, 1.0);
    }

    /// Takes in the pair (x, y) with the weight `w` (≥ 0; 0 leaves it out).
    pub fn add_weighted(&mut self, x: [f64; 3], y: [f64; 3], w: f64) {
        if w == 0.0 {
            return;
        }
        if self.n == 0 {
            self.origin = (x, y);
        }
        self.n += 1;
        self.weight.add(w);
        // The differences from the origin exactly, in two parts.
        let dx: [(f64, f64); 3] = std::array::from_fn(|k| two_sum(x[k], -self.origin.0[k]));
        let dy: [(f64, f64); 3] = std::array::from_fn(|k| two_sum(y[k], -self.origin.1[k]));
        let wx = x.map(|v| v * w);
        for k in 0..3 {
            add_product(&mut self.x[k], w, dx[k], (1.0, 0.0));
            add_product(&mut self.y[k], w, dy[k], (1.0, 0.0));
            add_product(&mut self.xx, w, dx[k], dx[k]);
            for (sum, d) in self.yx[k].iter_mut().zip(dx) {
                add_product(sum, w, dy[k], d);
            }
            for (sum, v) in self.raw[k].iter_mut().zip(wx) {
                let p = y[k] * v;
                sum.add(p);
                sum.add(y[k].mul_add(v, -p));
            }
        }
    }

    /// How many pairs.
    pub fn len(&self) -> usize {
        self.n
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.n == 0
    }

    /// The means of x and y (eq. 34 and 35), the variance of x (eq. 36) and the covariance of y and
    /// x (eq. 38).
    ///
    /// The covariance is (Σ w dy dxᵀ − Σ w dy Σ w dxᵀ / W) / W (d the differences from the first
    /// pair, W = Σ w), each part in two doubles: the points' rounding errors cancel in it no more
    /// than they do exactly.
    fn central(&self) -> Result<Central, AlignError> {
        let count = self.weight.value();
        let sx = self.x.map(|s| parts(&s));
        let sy = self.y.map(|s| parts(&s));
        let mean_x = std::array::from_fn(|k| self.origin.0[k] + divided(sx[k], count).0);
        let mean_y = std::array::from_fn(|k| self.origin.1[k] + divided(sy[k], count).0);
        // Takes a·b / W (a, b in two parts) from a sum: Σ w a bᵀ − Σ w a Σ w bᵀ / W.
        let less = |s: &mut Sum, a: (f64, f64), b: (f64, f64)| {
            let p = a.0 * b.0;
            let (hi, lo) = divided((p, a.0.mul_add(b.0, -p) + a.0 * b.1 + a.1 * b.0), count);
            s.add(-hi);
            s.add(-lo);
        };
        let mut xx = self.xx;
        for s in sx {
            less(&mut xx, s, s);
        }
        let sigma_x = divided(parts(&xx), count).0;
        let (mut cov, mut cov_lo) = (Matrix3::zeros(), Matrix3::zeros());
        for r in 0..3 {
            for c in 0..3 {
                let mut s = self.yx[r][c];
                less(&mut s, sy[r], sx[c]);
                (cov[(r, c)], cov_lo[(r, c)]) = divided(parts(&s), count);
            }
        }
        let finite = mean_x.iter().chain(&mean_y).all(|v| v.is_finite())
            && sigma_x.is_finite()
            && cov.iter().chain(cov_lo.iter()).all(|v| v.is_finite());
        if finite {
            Ok(Central {
                mean_x,
                mean_y,
                sigma_x,
                cov,
                cov_lo,
            })
        } else {
            Err(AlignError::TooLarge)
        }
    }
}

/// The similarity (with `with_scale`, else the rigid motion) that best maps the points `x` onto `y`:
/// y ≈ c R x + t.
///
/// ```
/// use rot::rotation::{umeyama, Angle, QuatSign, Rotation};
///
/// let r = Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::degrees(90.0))?;
/// let x = [[1.0, 0.0, 0.0], [0.0, 2.0, 0.0], [0.0, 0.0, 3.0], [1.0, 1.0, 1.0]];
/// // y = 2 R x + (1, 2, 3)
/// let y = x.map(|p| {
///     let q = r.apply(p);
///     [2.0 * q[0] + 1.0, 2.0 * q[1] + 2.0, 2.0 * q[2] + 3.0]
/// });
/// let s = umeyama(&x, &y, true).unwrap();
/// assert!((s.scale - 2.0).abs() < 1e-14);
/// assert!(s.rotation.angle_to(&r).0 < 1e-15);
/// assert!(s.translation.iter().zip([1.0, 2.0, 3.0]).all(|(a, b)| (a - b).abs() < 1e-14));
/// # Ok::<(), rot::rotation::RotationError>(())
/// ```
pub fn umeyama(x: &[[f64; 3]], y: &[[f64; 3]], with_scale: bool) -> Result<Similarity, AlignError> {
    if x.len() != y.len() {
        return Err(AlignError::TooFew(x.len().min(y.len())));
    }
    let mut m = Moments::default();
    for (a, b) in x.iter().zip(y) {
        m.add(*a, *b);
    }
    m.similarity(with_scale)
}

impl Moments {
    /// The rotation R maximising tr(Rᵀ Σ), Σ the covariance of y and x, as the unit quaternion of
    /// the largest eigenvalue of Horn's (1987) symmetric 4×4 matrix of Σ, with that eigenvalue (tr(D
    /// S) of Umeyama's eq. 42) and the next. Umeyama's R = U S Vᵀ is that rotation; found through an
    /// eigenvector of a matrix linear in Σ, it keeps the precision an SVD through ΣᵀΣ loses (the
    /// rotation of points spread 1e-4 across a line, to 1e-8 rather than 1e-1). Σ = hi + lo, lo the
    /// rounding errors of hi's entries: N is summed from both, and in two parts as well.
    fn horn(hi: &Matrix3<f64>, lo: &Matrix3<f64>) -> ([f64; 4], f64, f64) {
        // N (Horn 1987) from s(a, b) = Σ x_a y_b = Σ[(b, a)]: each entry a signed sum of three or
        // two of them.
        const P: f64 = 1.0;
        const M: f64 = -1.0;
        let terms: [[Terms; 4]; 4] = {
            let d0: Terms = &[(P, 0, 0), (P, 1, 1), (P, 2, 2)];
            let d1: Terms = &[(P, 0, 0), (M, 1, 1), (M, 2, 2)];
            let d2: Terms = &[(M, 0, 0), (P, 1, 1), (M, 2, 2)];
            let d3: Terms = &[(M, 0, 0), (M, 1, 1), (P, 2, 2)];
            let e01: Terms = &[(P, 1, 2), (M, 2, 1)];
            let e02: Terms = &[(P, 2, 0), (M, 0, 2)];
            let e03: Terms = &[(P, 0, 1), (M, 1, 0)];
            let e12: Terms = &[(P, 0, 1), (P, 1, 0)];
            let e13: Terms = &[(P, 2, 0), (P, 0, 2)];
            let e23: Terms = &[(P, 1, 2), (P, 2, 1)];
            [
                [d0, e01, e02, e03],
                [e01, d1, e12, e13],
                [e02, e12, d2, e23],
                [e03, e13, e23, d3],
            ]
        };
        let (mut n_hi, mut n_lo) = (Matrix4::zeros(), Matrix4::zeros());
        for r in 0..4 {
            for c in 0..4 {
                let mut sum = Sum::default();
                for &(sign, a, b) in terms[r][c] {
                    sum.add(sign * hi[(b, a)]);
                    sum.add(sign * lo[(b, a)]);
                }
                let v = sum.value();
                n_hi[(r, c)] = v;
                n_lo[(r, c)] = (sum.s - v) + sum.c;
            }
        }
        // (Σ is finite: Moments::central says so.)
        let p = super::mean::principal(&n_hi, &n_lo).expect("a finite matrix");
        (p.vector, p.first, p.second)
    }

    /// The similarity (with `with_scale`, else the rigid motion) that best maps the points x onto
    /// the y: y ≈ c R x + t (Umeyama).
    pub fn similarity(&self, with_scale: bool) -> Result<Similarity, AlignError> {
        let n = self.n;
        if n < 2 {
            return Err(AlignError::TooFew(n));
        }
        let c = self.central()?;
        let (q, largest, second) = Moments::horn(&c.cov, &c.cov_lo);
        if across(largest, second) < 1e-6 {
            return Err(AlignError::Degenerate(n));
        }
        // Scale and translation, eq. 42 and 41.
        let scale = if with_scale { largest / c.sigma_x } else { 1.0 };
        let rotation = Rotation::from_quat(q, f64::INFINITY)
            .map_err(|_| AlignError::Degenerate(n))?
            .rotation;
        Ok(Similarity::moving(rotation, scale, c.mean_x, c.mean_y))
    }

    /// How far the points spread across the line they lie nearest, relative to their spread along
    /// it (the square root of Umeyama's (d₂ + s d₃)/d₁): below about 1e-6 the rotation about the line
    /// is rounding, and refused; below 1e-3, it is fixed by little (millimetres in metres).
    pub fn spread(&self) -> f64 {
        let Ok(c) = self.central() else {
            return 0.0;
        };
        let (_, first, second) = Moments::horn(&c.cov, &c.cov_lo);
        across(first, second)
    }

    /// The rotation R minimising Σ w ‖y − R x‖² of vectors (no translation: Wahba's problem, solved
    /// as Kabsch and scipy's `align_vectors(y, x)`): Horn's quaternion of Σ w y xᵀ, with the spread
    /// of the pairs across the line they lie nearest. One pair, or pairs all parallel (which leave
    /// the turn about their line unknown; spread 0): the smallest rotation taking the x's direction
    /// to the y's (`true` where they are opposite: then any half turn about an axis perpendicular to
    /// them is as good, and one is taken). Pairs that fix no one rotation otherwise (a reflection of
    /// a symmetric set) are `Degenerate`.
    pub fn rotation(&self) -> Result<(Rotation, f64, bool), AlignError> {
        let n = self.n;
        let raw = Matrix3::from_fn(|r, c| self.raw[r][c].value());
        let rest = Matrix3::from_fn(|r, c| {
            let s = self.raw[r][c];
            (s.s - s.value()) + s.c
        });
        if raw.iter().chain(rest.iter()).any(|v| !v.is_finite()) {
            return Err(AlignError::TooLarge);
        }
        if n == 0 {
            return Err(AlignError::TooFew(0));
        }
        if n == 1 {
            let (x, y) = self.origin;
            let (r, opposite) = Rotation::between(x, y).map_err(|_| AlignError::Degenerate(1))?;
            return Ok((r, 0.0, opposite));
        }
        let (q, largest, second) = Moments::horn(&raw, &rest);
        let spread = across(largest, second);
        if largest - second <= 16.0 * f64::EPSILON * largest.abs() {
            let (r, opposite) = self.parallel(&raw).ok_or(AlignError::Degenerate(n))?;
            return Ok((r, 0.0, opposite));
        }
        let rotation = Rotation::from_quat(q, f64::INFINITY)
            .map_err(|_| AlignError::Degenerate(n))?
            .rotation;
        Ok((rotation, spread, false))
    }

    /// Where Σ w y xᵀ = v uᵀ has rank one (the x all along u): the smallest rotation taking u to v.
    fn parallel(&self, raw: &Matrix3<f64>) -> Option<(Rotation, bool)> {
        let row = (0..3).max_by(|&i, &j| raw.row(i).norm().total_cmp(&raw.row(j).norm()))?;
        let u = raw.row(row).transpose().normalize();
        let v = raw * u;
        let rest = raw - v * u.transpose();
        if rest.norm().is_nan() || rest.norm() > 1e-12 * raw.norm() {
            return None;
        }
        Rotation::between([u[0], u[1], u[2]], [v[0], v[1], v[2]]).ok()
    }

    /// The turn about z and the translation that best map the points x onto the y (the "posyaw"
    /// alignment of visual-inertial odometry, whose gravity fixes roll and pitch: Zhang and
    /// Scaramuzza 2018): the angle θ maximising trace(R_z(θ) Σ (x − x̄)(y − ȳ)ᵀ).
    pub fn yaw(&self) -> Result<Similarity, AlignError> {
        let n = self.n;
        if n < 2 {
            return Err(AlignError::TooFew(n));
        }
        let Central {
            mean_x,
            mean_y,
            cov,
            ..
        } = self.central()?;
        // cov is Σ (y − ȳ)(x − x̄)ᵀ / n, the transpose of the matrix C maximised: trace(R_z C) is
        // cos θ (C₀₀ + C₁₁) + sin θ (C₀₁ − C₁₀).
        let (a, b) = (cov[(1, 0)] - cov[(0, 1)], cov[(0, 0)] + cov[(1, 1)]);
        if a == 0.0 && b == 0.0 {
            return Err(AlignError::Degenerate(n));
        }
        let rotation = yaw_rotation(a.atan2(b));
        Ok(Similarity::moving(rotation, 1.0, mean_x, mean_y))
    }
}

/// The spread across the line from Horn's two largest eigenvalues, d₁ + d₂ + s d₃ and d₁ − d₂ − s d₃.
fn across(first: f64, second: f64) -> f64 {
    let gap = (first - second).max(0.0) / 2.0;
    let d1 = first - gap;
    if d1 > 0.0 {
        (gap / d1).sqrt()
    } else {
        0.0
    }
}

/// The turn by `theta` radians about z.
fn yaw_rotation(theta: f64) -> Rotation {
    Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::radians(theta)).expect("a unit axis")
}

/// The turn about z that best maps the rotation `from` onto `to` (the yaw of to·fromᵀ, as the
/// posyaw alignment by one pose takes it): θ maximising trace(R_z(θ) R_from R_toᵀ).
pub fn yaw_between(from: &Rotation, to: &Rotation) -> Rotation {
    let (f, t) = (from.to_matrix(), to.to_matrix());
    let c = |r: usize, k: usize| (0..3).map(|i| f[r][i] * t[k][i]).sum::<f64>();
    yaw_rotation((c(0, 1) - c(1, 0)).atan2(c(0, 0) + c(1, 1)))
}

impl Similarity {
    /// The identity: no turn, no move, scale 1.
    pub fn identity() -> Similarity {
        Similarity {
            rotation: Rotation::identity(),
            translation: [0.0; 3],
            scale: 1.0,
        }
    }

    /// The similarity of rotation R and scale c that takes the point `from` to `to`: t = to − c R from.
    pub fn moving(rotation: Rotation, scale: f64, from: [f64; 3], to: [f64; 3]) -> Similarity {
        let r = rotation.apply(from);
        Similarity {
            rotation,
            translation: std::array::from_fn(|k| to[k] - scale * r[k]),
            scale,
        }
    }

    /// The rigid part [R, t], as a pose.
    pub fn pose(&self) -> Pose {
        Pose::new(self.rotation, self.translation)
    }

    /// The point p moved: c R p + t.
    pub fn point(&self, p: [f64; 3]) -> [f64; 3] {
        self.apply(&Pose::translation(p)).translation
    }

    /// The pose p moved: [R R_p, c R t_p + t] (evo scales the positions, then transforms).
    pub fn apply(&self, p: &Pose) -> Pose {
        let t = p.translation.map(|x| x * self.scale);
        self.pose().compose(&Pose::new(p.rotation, t))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The first ten positions of KITTI 00 (ORB-SLAM's and the ground truth's, as evo reads them):
    /// nearly on a line, 1e-4 across it. The rotation is an exact one's (computed to 60 digits) to
    /// the 1e-8 the spread allows; an SVD through ΣᵀΣ had it 20° off.
    #[test]
    fn points_nearly_on_a_line_keep_their_rotation() {
        let x: [[f64; 3]; 10] = [
            [-4e-09, 0.0, 0.0],
            [-0.003019783, -0.00509712, 0.666445315],
            [-0.009823104, -0.008508341, 1.370257854],
            [-0.034709543, -0.009172605, 2.071725368],
            [-0.053701725, -0.011764063, 2.80221653],
            [-0.066600338, -0.029067604, 3.536548376],
            [-0.0924991, -0.032431092, 4.289869308],
            [-0.12860404, -0.042216811, 5.047664642],
            [-0.138035998, -0.052787662, 5.837653637],
            [-0.171839148, -0.057308197, 6.637689114],
        ];
        let y: [[f64; 3]; 10] = [
            [5.551115e-17, 3.330669e-16, -4.440892e-16],
            [-0.04690294, -0.02839928, 0.8586941],
            [-0.09374345, -0.05676064, 1.716275],
            [-0.1406429, -0.08515762, 2.574964],
            [-0.1874858, -0.1135202, 3.432648],
            [-0.2343818, -0.141915, 4.291335],
            [-0.2812195, -0.1702743, 5.148987],
            [-0.3281178, -0.1986703, 6.007777],
            [-0.3749547, -0.227029, 6.865477],
            [-0.4218367, -0.2554151, 7.724036],
        ];
        let exact = [
            [
                -0.9770713748893078,
                0.19771553188280663,
                -0.0789942834907468,
            ],
            [
                -0.19445237440832835,
                -0.9797786997426736,
                -0.04713781515427925,
            ],
            [
                -0.0867167945606898,
                -0.03069638387260935,
                0.9957599758768498,
            ],
        ];
        let s = umeyama(&x, &y, false).unwrap();
        let r = s.rotation.to_matrix();
        for i in 0..3 {
            for j in 0..3 {
                assert!((r[i][j] - exact[i][j]).abs() < 1e-8, "{r:?}");
            }
        }
        let mut m = Moments::default();
        x.iter().zip(&y).for_each(|(a, b)| m.add(*a, *b));
        assert!((m.spread() - 1.03e-4).abs() < 1e-6, "{}", m.spread());
        // On a line: refused.
        let line = [
            [0.0, 0.0, 0.0],
            [1.0, 2.0, 3.0],
            [2.0, 4.0, 6.0],
            [3.5, 7.0, 10.5],
        ];
        assert_eq!(umeyama(&line, &line, false), Err(AlignError::Degenerate(4)));
    }

    use proptest::prelude::*;

    fn direction() -> impl Strategy<Value = [f64; 3]> {
        (-1.0f64..1.0, 0.0f64..std::f64::consts::TAU).prop_map(|(z, phi)| {
            let r = (1.0 - z * z).sqrt();
            [r * phi.cos(), r * phi.sin(), z]
        })
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        /// Vectors turned by R (a = R b, rounded) give R back within 4 ε where they spread across
        /// their line (the rounding of a moves the best rotation by about ε over the square of the
        /// spread: 4 ε from 0.1 across), whatever their lengths and weights; one pair gives the
        /// smallest rotation, which takes b onto a.
        #[test]
        fn aligned_vectors_give_their_rotation(
            axis in direction(), angle in 0.0f64..3.1,
            pairs in prop::collection::vec((direction(), -3.0f64..3.0, 0.1f64..10.0), 2..20),
        ) {
            let r = Rotation::from_axis_angle(axis, Angle::radians(angle)).unwrap();
            let mut m = Moments::default();
            for (b, e, w) in &pairs {
                let b = b.map(|c| c * 10f64.powf(*e));
                m.add_weighted(b, r.apply(b), *w);
            }
            if let Ok((got, spread, _)) = m.rotation() {
                if spread > 0.0 {
                    let bound = 4.0 * f64::EPSILON * (0.01 / (spread * spread)).max(1.0);
                    prop_assert!(got.angle_to(&r).0 <= bound, "{spread}");
                }
            }
            let (b, a) = (pairs[0].0, pairs[1].0);
            if let Ok((one, false)) = Rotation::between(b, a) {
                let turned = one.apply(b);
                let d: f64 = turned.iter().zip(a).map(|(x, y)| (x - y).powi(2)).sum::<f64>().sqrt();
                prop_assert!(d <= 4.0 * f64::EPSILON, "{b:?} {a:?} {turned:?}");
            }
        }
    }
}
