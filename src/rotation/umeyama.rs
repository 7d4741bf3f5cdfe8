//! The similarity that best maps one set of points onto another (Umeyama 1991, "Least-squares
//! estimation of transformation parameters between two point patterns"): the R, t and c minimising
//! Σ ‖yᵢ − (c R xᵢ + t)‖², as evo's `umeyama_alignment`, with its sums compensated.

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

/// The sums over pairs of points (x, y) that an alignment needs, taken one pair at a time so that a
/// trajectory need not be held: about the first pair (which takes the trajectories' distance from
/// the origin out of the products), each sum carried with its rounding errors.
#[derive(Clone, Copy, Debug, Default)]
pub struct Moments {
    n: usize,
    /// The first pair, the origin of the sums.
    origin: ([f64; 3], [f64; 3]),
    /// Σ (x − x₀) and Σ (y − y₀).
    x: [Sum; 3],
    y: [Sum; 3],
    /// Σ (y − y₀)(x − x₀)ᵀ, row by row.
    yx: [[Sum; 3]; 3],
    /// Σ ‖x − x₀‖².
    xx: Sum,
}

/// The means of x and y, the variance of x and the covariance of y and x.
type Central = ([f64; 3], [f64; 3], f64, Matrix3<f64>);

impl Moments {
    /// Takes in the pair (x, y).
    pub fn add(&mut self, x: [f64; 3], y: [f64; 3]) {
        if self.n == 0 {
            self.origin = (x, y);
        }
        self.n += 1;
        let dx: [f64; 3] = std::array::from_fn(|k| x[k] - self.origin.0[k]);
        let dy: [f64; 3] = std::array::from_fn(|k| y[k] - self.origin.1[k]);
        for k in 0..3 {
            self.x[k].add(dx[k]);
            self.y[k].add(dy[k]);
            self.xx.add(dx[k] * dx[k]);
            for (sum, d) in self.yx[k].iter_mut().zip(dx) {
                sum.add(dy[k] * d);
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
    fn central(&self) -> Result<Central, AlignError> {
        let count = self.n as f64;
        let sx = self.x.map(|s| s.value());
        let sy = self.y.map(|s| s.value());
        let mean_x = std::array::from_fn(|k| self.origin.0[k] + sx[k] / count);
        let mean_y = std::array::from_fn(|k| self.origin.1[k] + sy[k] / count);
        let sigma_x =
            (self.xx.value() - (sx[0] * sx[0] + sx[1] * sx[1] + sx[2] * sx[2]) / count) / count;
        let cov = Matrix3::from_fn(|r, c| (self.yx[r][c].value() - sy[r] * sx[c] / count) / count);
        let finite = mean_x.iter().chain(&mean_y).all(|v| v.is_finite())
            && sigma_x.is_finite()
            && cov.iter().all(|v| v.is_finite());
        if finite {
            Ok((mean_x, mean_y, sigma_x, cov))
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
    /// rotation of points spread 1e-4 across a line, to 1e-8 rather than 1e-1).
    fn horn(cov: &Matrix3<f64>) -> ([f64; 4], f64, f64) {
        // s(a, b) = Σ x_a y_b.
        let s = |a: usize, b: usize| cov[(b, a)];
        let (xx, xy, xz) = (s(0, 0), s(0, 1), s(0, 2));
        let (yx, yy, yz) = (s(1, 0), s(1, 1), s(1, 2));
        let (zx, zy, zz) = (s(2, 0), s(2, 1), s(2, 2));
        let n = Matrix4::new(
            xx + yy + zz,
            yz - zy,
            zx - xz,
            xy - yx,
            yz - zy,
            xx - yy - zz,
            xy + yx,
            zx + xz,
            zx - xz,
            xy + yx,
            -xx + yy - zz,
            yz + zy,
            xy - yx,
            zx + xz,
            yz + zy,
            -xx - yy + zz,
        );
        // (Σ is finite: Moments::central says so.)
        let p = super::mean::principal(&n, &Matrix4::zeros()).expect("a finite matrix");
        (p.vector, p.first, p.second)
    }

    /// The similarity (with `with_scale`, else the rigid motion) that best maps the points x onto
    /// the y: y ≈ c R x + t (Umeyama).
    pub fn similarity(&self, with_scale: bool) -> Result<Similarity, AlignError> {
        let n = self.n;
        if n < 2 {
            return Err(AlignError::TooFew(n));
        }
        let (mean_x, mean_y, sigma_x, cov) = self.central()?;
        let (q, largest, second) = Moments::horn(&cov);
        if across(largest, second) < 1e-6 {
            return Err(AlignError::Degenerate(n));
        }
        // Scale and translation, eq. 42 and 41.
        let scale = if with_scale { largest / sigma_x } else { 1.0 };
        let rotation = Rotation::from_quat(q, f64::INFINITY)
            .map_err(|_| AlignError::Degenerate(n))?
            .rotation;
        Ok(Similarity::moving(rotation, scale, mean_x, mean_y))
    }

    /// How far the points spread across the line they lie nearest, relative to their spread along
    /// it (the square root of Umeyama's (d₂ + s d₃)/d₁): below about 1e-6 the rotation about the line
    /// is rounding, and refused; below 1e-3, it is fixed by little (millimetres in metres).
    pub fn spread(&self) -> f64 {
        let Ok((_, _, _, cov)) = self.central() else {
            return 0.0;
        };
        let (_, first, second) = Moments::horn(&cov);
        across(first, second)
    }

    /// The turn about z and the translation that best map the points x onto the y (the "posyaw"
    /// alignment of visual-inertial odometry, whose gravity fixes roll and pitch: Zhang and
    /// Scaramuzza 2018): the angle θ maximising trace(R_z(θ) Σ (x − x̄)(y − ȳ)ᵀ).
    pub fn yaw(&self) -> Result<Similarity, AlignError> {
        let n = self.n;
        if n < 2 {
            return Err(AlignError::TooFew(n));
        }
        let (mean_x, mean_y, _, cov) = self.central()?;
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
}
