//! The similarity that best maps one set of points onto another (Umeyama 1991, "Least-squares
//! estimation of transformation parameters between two point patterns"): the R, t and c minimising
//! Σ ‖yᵢ − (c R xᵢ + t)‖², as evo's `umeyama_alignment`, with its sums compensated.

use super::{Pose, Rotation};
use nalgebra::{Matrix3, Vector3};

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
    /// The points lie on one line, or are one point: the rotation about that line is unknown.
    #[error("the points lie on a line or at one point ({0} of them), which leaves the rotation about it unknown")]
    Degenerate(usize),
}

/// Σ over points of f(point), per component, with the rounding errors carried.
fn sum3(n: usize, f: impl Fn(usize) -> [f64; 3]) -> [f64; 3] {
    std::array::from_fn(|k| super::compensated_sum((0..n).map(|i| f(i)[k])))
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
    let n = x.len();
    if n != y.len() || n < 2 {
        return Err(AlignError::TooFew(n.min(y.len())));
    }
    let count = n as f64;
    // Means, eq. 34 and 35.
    let mean_x = sum3(n, |i| x[i]).map(|s| s / count);
    let mean_y = sum3(n, |i| y[i]).map(|s| s / count);
    let dx = |i: usize| -> [f64; 3] { std::array::from_fn(|k| x[i][k] - mean_x[k]) };
    let dy = |i: usize| -> [f64; 3] { std::array::from_fn(|k| y[i][k] - mean_y[k]) };
    // Variance, eq. 36, and covariance, eq. 38.
    let sigma_x = sum3(n, |i| {
        let d = dx(i);
        [d[0] * d[0], d[1] * d[1], d[2] * d[2]]
    })
    .iter()
    .sum::<f64>()
        / count;
    let rows: [[f64; 3]; 3] = std::array::from_fn(|r| {
        sum3(n, |i| {
            let (a, b) = (dy(i)[r], dx(i));
            [a * b[0], a * b[1], a * b[2]]
        })
        .map(|s| s / count)
    });
    let cov = Matrix3::from_fn(|r, c| rows[r][c]);
    let svd = cov.svd(true, true);
    let (u, v_t, d) = (
        svd.u.expect("computed"),
        svd.v_t.expect("computed"),
        svd.singular_values,
    );
    if d.iter().filter(|&&s| s > f64::EPSILON).count() < 2 {
        return Err(AlignError::Degenerate(n));
    }
    // S, eq. 43: a right-handed result (Kabsch).
    let mut s = Vector3::new(1.0, 1.0, 1.0);
    if u.determinant() * v_t.determinant() < 0.0 {
        s[2] = -1.0;
    }
    // Rotation, eq. 40; scale and translation, eq. 42 and 41.
    let r = u * Matrix3::from_diagonal(&s) * v_t;
    let scale = if with_scale {
        d.component_mul(&s).sum() / sigma_x
    } else {
        1.0
    };
    let rotation = Rotation::from_matrix(
        std::array::from_fn(|i| std::array::from_fn(|j| r[(i, j)])),
        f64::INFINITY,
    )
    .map_err(|_| AlignError::Degenerate(n))?
    .rotation;
    let rx = rotation.apply(mean_x);
    let translation = std::array::from_fn(|k| mean_y[k] - scale * rx[k]);
    Ok(Similarity {
        rotation,
        translation,
        scale,
    })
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
