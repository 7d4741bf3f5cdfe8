//! Rotation matrices (row-major `m[row][column]`), and the nearest rotation of a matrix that is not one.

use super::dd::{self, Dd};
use super::{
    norm, normalized, quaternion_matrix, quaternion_matrix_dd, Reading, Rotation, RotationError,
    Warning,
};

pub(super) type Matrix = [[f64; 3]; 3];

/// Above this ‖MᵀM − I‖, a matrix is first brought near its polar factor by a Newton iteration: the
/// quaternion refinement below converges quadratically only from a good start.
const FAR_FROM_ORTHOGONAL: f64 = 1e-2;

/// Up to this ‖MᵀM − I‖ (a matrix orthogonal but for the rounding of its entries, and more), or
/// this far from a rotation scaled, Shepperd's quaternion is near enough for the steps in
/// double-double alone.
const NEAR_ORTHOGONAL: f64 = 1e-10;

impl Rotation {
    /// The rotation of a matrix: its nearest rotation, argmin ‖M − R‖_F (the polar factor).
    ///
    /// A matrix with det ≤ 0 (a reflection, or singular) is an error. One whose ‖MᵀM − I‖_F exceeds
    /// `tolerance` is accepted with a [`Warning::NonOrthogonal`]; half of ‖MᵀM − I‖_F is the
    /// [`Reading::error`], as the symmetric part of the noise it measures has an antisymmetric twin of
    /// about its size, which turns the rotation. Either way the result is the nearest
    /// rotation, found without an SVD: the quaternion is taken directly from the largest of trace and
    /// diagonal (Shepperd/Markley), which keeps the relative precision of tiny rotations (for a matrix
    /// off a rotation by more than 1e-10, then by Newton steps on SO(3) until RᵀM is symmetric, the
    /// condition that defines the polar factor), and polished in double-double to the polar factor's
    /// quaternion to about 2⁻¹⁰⁰, so that what is written of it is rounded once. Not so a matrix off
    /// by more than 1e-2 (‖NᵀN − I‖_F of N, M scaled to columns of unit mean square: a rotation
    /// scaled is polished as the rotation is), far past any tolerance: its nearest rotation is found
    /// to a few ulp, by the Newton steps in f64 alone; nor a turn about z (the third row and column
    /// exactly 0 0 1), which is held in the plane ([`Rotation::from_matrix2`]).
    ///
    /// ```
    /// use rot::rotation::{QuatSign, Rotation, Warning};
    ///
    /// // A quarter turn about z printed to 4 decimals: 0.7071 is not quite √½.
    /// let m = [[0.7071, -0.7071, 0.0], [0.7071, 0.7071, 0.0], [0.0, 0.0, 1.0]];
    /// let reading = Rotation::from_matrix(m, 1e-5)?;
    /// assert!(matches!(reading.warning, Some(Warning::NonOrthogonal { .. })));
    /// let [w, x, y, z] = reading.rotation.to_quat(QuatSign::Positive);
    /// assert_eq!((x, y), (0.0, 0.0));
    /// assert!((w - 0.9238795325112867).abs() < 1e-15 && (z - 0.3826834323650897).abs() < 1e-15);
    /// # Ok::<(), rot::rotation::RotationError>(())
    /// ```
    pub fn from_matrix(m: Matrix, tolerance: f64) -> Result<Reading, RotationError> {
        if m.iter().flatten().any(|x| !x.is_finite()) {
            return Err(RotationError::NotFinite { what: "matrix" });
        }
        if [m[0][2], m[1][2], m[2][0], m[2][1], m[2][2]] == [0.0, 0.0, 0.0, 0.0, 1.0] {
            // A turn about z (if any): held in the plane.
            return Rotation::from_matrix2([[m[0][0], m[0][1]], [m[1][0], m[1][1]]], tolerance);
        }
        // Scale by a power of two (exactly) where the entries are far from 1, so that the determinant
        // and the iterations can neither overflow nor underflow. The polar factor does not change.
        let Some(exponent) = unit_exponent(m.iter().flatten()) else {
            return Err(RotationError::NotARotation { det: 0.0 });
        };
        let scaled = m.map(|row| row.map(|x| scale(x, exponent)));
        let det_scaled = det(&scaled);
        let det = scale(det_scaled, -3 * exponent);
        if det_scaled <= 0.0 {
            return Err(RotationError::NotARotation { det });
        }
        // (A matrix too large for ‖MᵀM − I‖ to be a number is as far from a rotation as any.)
        let error = match orthogonality_error(&m) {
            e if e.is_nan() => f64::INFINITY,
            e => e,
        };
        let warning = (error > tolerance).then_some(Warning::NonOrthogonal {
            error,
            det,
            tolerance,
        });
        // How far the matrix's shape is from a rotation's, which is what the steps below see: a
        // rotation scaled (2R, 3R; and 8R, which is scaled to 2R) is as near to one as R itself.
        let defect = match error {
            e if e <= NEAR_ORTHOGONAL => e,
            _ => shape_error(&scaled),
        };
        let rotation = if defect <= NEAR_ORTHOGONAL {
            Rotation::from_unit_dd(polished(shepperd(&scaled), &scaled, defect))
        } else if defect <= FAR_FROM_ORTHOGONAL {
            Rotation::from_unit_dd(polished(
                refine(shepperd(&scaled), &scaled),
                &scaled,
                defect,
            ))
        } else {
            // So far from a rotation the steps of `polished` need not converge: the nearest
            // rotation to a few ulp, by Newton steps in f64 alone.
            Rotation::from_unit(refine(shepperd(&polar_newton(scaled)), &scaled))
        };
        Ok(Reading {
            rotation,
            error: (error / 2.0).clamp(f64::EPSILON, std::f64::consts::PI),
            warning,
        })
    }

    /// The rotation matrix, row-major.
    pub fn to_matrix(&self) -> Matrix {
        match self.held_plane() {
            Some([c, s]) => [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]],
            None => quaternion_matrix_dd(self.wxyz_dd()),
        }
    }
}

/// The power of two e that brings the largest of `values` into [1, 2) (0 where it is within
/// [0.5, 2) already); none where all are 0.
pub(super) fn unit_exponent<'a>(values: impl IntoIterator<Item = &'a f64>) -> Option<i32> {
    let big = values.into_iter().fold(0.0f64, |b, x| b.max(x.abs()));
    match big {
        0.0 => None,
        b if (0.5..2.0).contains(&b) => Some(0),
        b => Some(-(b.log2().floor() as i32)),
    }
}

/// x·2^e, exact where the result is normal, in steps that neither overflow nor underflow on the way.
pub(super) fn scale(mut x: f64, mut e: i32) -> f64 {
    while e != 0 {
        let step = e.clamp(-1000, 1000);
        x *= 2f64.powi(step);
        e -= step;
    }
    x
}

/// How far a matrix is from a rotation: ‖MᵀM − I‖_F and det M.
///
/// ```
/// // A scale of 2 along x: MᵀM − I = diag(3, 0, 0).
/// let m = [[2.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
/// assert_eq!(rot::rotation::matrix_defects(m), (3.0, 2.0));
/// ```
pub fn matrix_defects(m: Matrix) -> (f64, f64) {
    (orthogonality_error(&m), det(&m))
}

/// ‖NᵀN − I‖_F for N = M/s, with s² the mean square of M's columns: how far M is from a rotation
/// scaled, which its polar factor does not see.
fn shape_error(m: &Matrix) -> f64 {
    let s = (m.iter().flatten().map(|x| x * x).sum::<f64>() / 3.0).sqrt();
    orthogonality_error(&m.map(|row| row.map(|x| x / s)))
}

/// det M.
fn det(m: &Matrix) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

/// ‖MᵀM − I‖_F.
pub(crate) fn orthogonality_error(m: &Matrix) -> f64 {
    let mut sum = 0.0;
    for i in 0..3 {
        for j in 0..3 {
            let g: f64 = (0..3).map(|k| m[k][i] * m[k][j]).sum();
            let e = g - if i == j { 1.0 } else { 0.0 };
            sum += e * e;
        }
    }
    sum.sqrt()
}

/// The unit quaternion of a rotation matrix, from the largest of 1 + trace and 1 + 2·m_ii − trace
/// (Shepperd's choice, in Markley's unnormalized form), normalized at the end.
///
/// Every component but the largest comes from a difference or sum of off-diagonal entries, so a tiny
/// rotation keeps its relative precision, and one near a half turn does too.
fn shepperd(m: &Matrix) -> [f64; 4] {
    let tr = m[0][0] + m[1][1] + m[2][2];
    let q = if tr >= m[0][0] && tr >= m[1][1] && tr >= m[2][2] {
        [
            (1.0 + m[0][0]) + (m[1][1] + m[2][2]),
            m[2][1] - m[1][2],
            m[0][2] - m[2][0],
            m[1][0] - m[0][1],
        ]
    } else if m[0][0] >= m[1][1] && m[0][0] >= m[2][2] {
        [
            m[2][1] - m[1][2],
            (1.0 + m[0][0]) - (m[1][1] + m[2][2]),
            m[0][1] + m[1][0],
            m[0][2] + m[2][0],
        ]
    } else if m[1][1] >= m[2][2] {
        [
            m[0][2] - m[2][0],
            m[0][1] + m[1][0],
            (1.0 + m[1][1]) - (m[0][0] + m[2][2]),
            m[1][2] + m[2][1],
        ]
    } else {
        [
            m[1][0] - m[0][1],
            m[0][2] + m[2][0],
            m[1][2] + m[2][1],
            (1.0 + m[2][2]) - (m[0][0] + m[1][1]),
        ]
    };
    normalized(q)
}

/// Newton steps on SO(3) towards the polar factor of `m`, from the unit quaternion `q`.
///
/// With R = R(q) and F = RᵀM, the polar factor is the R for which F is symmetric. Writing the remaining
/// error as R·exp(e^), the skew part of F is ½((tr P) I − P) e with P = sym(F), which gives the step e.
/// It converges quadratically; the loop stops once a step is at the level of rounding.
fn refine(mut q: [f64; 4], m: &Matrix) -> [f64; 4] {
    for _ in 0..8 {
        let r = quaternion_matrix(q);
        let mut f = [[0.0; 3]; 3];
        for (i, row) in f.iter_mut().enumerate() {
            for (j, fij) in row.iter_mut().enumerate() {
                *fij = r[0][i] * m[0][j] + r[1][i] * m[1][j] + r[2][i] * m[2][j];
            }
        }
        let skew = [
            0.5 * (f[2][1] - f[1][2]),
            0.5 * (f[0][2] - f[2][0]),
            0.5 * (f[1][0] - f[0][1]),
        ];
        let e = newton_step(&f, skew);
        let [w, x, y, z] = q;
        let [a, b, c] = e.map(|c| 0.5 * c);
        // q ⊗ (1, e/2): the step is taken in the body frame, R ← R·exp(e^).
        let stepped = [
            w - (x * a + y * b + z * c),
            x + (w * a + (y * c - z * b)),
            y + (w * b + (z * a - x * c)),
            z + (w * c + (x * b - y * a)),
        ];
        q = normalized(stepped);
        if norm(&e) <= 1e-15 {
            break;
        }
    }
    q
}

/// The quaternion of the polar factor of `m` (of [`shape_error`] `defect`, at most 1e-2) in
/// double-double, from a unit `q` near it (Shepperd's, within about `defect` of it, or that of the
/// Newton steps, within 1e-15): steps of the power iteration on K + (λ/3)·I, shifted so that it
/// converges fast, towards the eigenvector of the largest eigenvalue of Davenport's
/// symmetric K(M), for which qᵀKq = tr(R(q)ᵀM) (Horn 1987; Bar-Itzhack 2000), so that the polar
/// factor, the rotation R maximising tr(RᵀM), is its eigenvector. With λ = qᵀKq the residual
/// Kq − λq is taken in double-double (K's entries are sums of M's, the products exact), and the
/// step divides it by λ − μ, where μ = −λ/3 is the mean of the other three eigenvalues (tr K = 0):
/// they differ from it by about ‖MᵀM − I‖, so each step leaves the error times about a fifth of
/// that: one step for a matrix orthogonal but for rounding (1e-16 to 1e-32), six at 1e-2. The
/// result is unit to 2⁻¹⁰⁰, and rounded once where it is written.
fn polished(q: [f64; 4], m: &Matrix, defect: f64) -> [Dd; 4] {
    // (Written out rather than by `map` over arrays, whose closures the compiler leaves out of line,
    // where the fused multiply-add of `fused` is not.)
    dd::fused(
        #[inline(always)]
        || {
            let sum = Dd::sum;
            let [[m00, m01, m02], [m10, m11, m12], [m20, m21, m22]] = *m;
            let (wx, wy, wz) = (sum(m21, -m12), sum(m02, -m20), sum(m10, -m01));
            let (xy, xz, yz) = (sum(m01, m10), sum(m02, m20), sum(m12, m21));
            let (ww, xx) = (sum(m00, m11) + Dd::of(m22), sum(m00, -m11) - Dd::of(m22));
            let (yy, zz) = (sum(m11, -m00) - Dd::of(m22), Dd::of(m22) - sum(m00, m11));
            let k = [
                [ww, wx, wy, wz],
                [wx, xx, xy, xz],
                [wy, xy, yy, yz],
                [wz, xz, yz, zz],
            ];
            let dot = |a: &[Dd; 4], b: &[Dd; 4]| Dd::dot(*a, *b);
            let mut q = [Dd::of(q[0]), Dd::of(q[1]), Dd::of(q[2]), Dd::of(q[3])];
            for _ in 0..8 {
                let v = [
                    dot(&k[0], &q),
                    dot(&k[1], &q),
                    dot(&k[2], &q),
                    dot(&k[3], &q),
                ];
                // The Rayleigh quotient qᵀKq/qᵀq, so that the residual has no part along q, and
                // 1/‖q‖, which keeps q unit: q is unit to 1e-15, so with ε = qᵀq − 1 the series
                // 1 − ε + ε² and 1 − ε/2 + 3ε²/8, in f64, are good to 2⁻¹⁰⁰.
                let epsilon = (dot(&q, &q) - Dd::of(1.0)).value();
                let lambda = dot(&v, &q) * Dd::sum(1.0, -epsilon * (1.0 - epsilon));
                let unit = Dd::inverse_sqrt_near_one(epsilon);
                let gap = lambda.hi * (4.0 / 3.0);
                let mut step = 0.0f64;
                for i in 0..4 {
                    let d = (v[i] - lambda * q[i]).value() / gap;
                    step = step.max(d.abs());
                    // (The step is across q, so it leaves ‖q‖ as it was but for its square.)
                    q[i] = (q[i] + Dd::of(d)) * unit;
                }
                // What is left is about the step times a fifth of `defect`, and the step squared.
                if step * defect.max(step) <= TWO_POW_M100 {
                    break;
                }
            }
            q
        },
    )
}

/// 2⁻¹⁰⁰.
const TWO_POW_M100: f64 = 7.888_609_052_210_118e-31;

/// e = 2 ((tr P) I − P)⁻¹ s, with P = sym(F); where that system is not positive definite (a start far
/// from the polar factor), the plain step e = s, which is the same for P = I.
fn newton_step(f: &Matrix, s: [f64; 3]) -> [f64; 3] {
    let p = |i: usize, j: usize| 0.5 * (f[i][j] + f[j][i]);
    let tr = f[0][0] + f[1][1] + f[2][2];
    let a = [
        [tr - p(0, 0), -p(0, 1), -p(0, 2)],
        [-p(1, 0), tr - p(1, 1), -p(1, 2)],
        [-p(2, 0), -p(2, 1), tr - p(2, 2)],
    ];
    let adj = [
        [
            a[1][1] * a[2][2] - a[1][2] * a[2][1],
            a[0][2] * a[2][1] - a[0][1] * a[2][2],
            a[0][1] * a[1][2] - a[0][2] * a[1][1],
        ],
        [
            a[1][2] * a[2][0] - a[1][0] * a[2][2],
            a[0][0] * a[2][2] - a[0][2] * a[2][0],
            a[0][2] * a[1][0] - a[0][0] * a[1][2],
        ],
        [
            a[1][0] * a[2][1] - a[1][1] * a[2][0],
            a[0][1] * a[2][0] - a[0][0] * a[2][1],
            a[0][0] * a[1][1] - a[0][1] * a[1][0],
        ],
    ];
    let d = det(&a);
    let positive_definite = d > 0.0 && a[0][0] > 0.0 && adj[2][2] > 0.0;
    if !positive_definite || !d.is_finite() {
        return s;
    }
    let scale = 2.0 / d;
    [0, 1, 2].map(|i| scale * (adj[i][0] * s[0] + adj[i][1] * s[1] + adj[i][2] * s[2]))
}

/// The polar factor of `m` (det > 0) to a few digits, by the scaled Newton iteration
/// X ← (γX + (γX)⁻ᵀ)/2, γ = |det X|^(−1/3); it converges from any non-singular matrix.
fn polar_newton(mut x: Matrix) -> Matrix {
    for _ in 0..100 {
        let d = det(&x);
        if d.is_nan() || d <= 0.0 || d.is_infinite() {
            break;
        }
        let g = d.cbrt().recip();
        // (X⁻¹)ᵀ = cofactor(X) / det X.
        let cof = |i: usize, j: usize| {
            let (r1, r2) = ((i + 1) % 3, (i + 2) % 3);
            let (c1, c2) = ((j + 1) % 3, (j + 2) % 3);
            x[r1][c1] * x[r2][c2] - x[r1][c2] * x[r2][c1]
        };
        let mut next = [[0.0; 3]; 3];
        let mut change = 0.0;
        for (i, row) in next.iter_mut().enumerate() {
            for (j, n) in row.iter_mut().enumerate() {
                *n = 0.5 * (g * x[i][j] + cof(i, j) / (g * d));
                change += (*n - x[i][j]).powi(2);
            }
        }
        x = next;
        if change <= 1e-16 {
            break;
        }
    }
    x
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::QuatSign;

    const I: Matrix = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    #[test]
    fn a_matrix_too_large_for_its_defects_is_far_from_a_rotation() {
        // ‖MᵀM − I‖ of 2⁹⁹⁷·R overflows (inf − inf in its off-diagonal entries): it is infinite,
        // warned about, and the reading's error is the largest there is. Its nearest rotation is
        // R's, to the bit: the scale is exact, and the polish sees R's shape.
        let r = [
            [0.7291814484470931, 0.49710920991254126, -0.4702944276309556],
            [
                -0.40867983121920404,
                -0.23489142409215136,
                -0.8819335657761322,
            ],
            [-0.5488854259271619, 0.8352894422343009, 0.0318800391572539],
        ];
        let big = 2f64.powi(997);
        let reading = Rotation::from_matrix(r.map(|row| row.map(|x| x * big)), 1e-5).unwrap();
        assert!(matches!(
            reading.warning,
            Some(Warning::NonOrthogonal { error, .. }) if error == f64::INFINITY
        ));
        assert_eq!(reading.error, std::f64::consts::PI);
        let near = Rotation::from_matrix(r, 1e-5).unwrap().rotation;
        assert_eq!(
            reading.rotation.to_quat(QuatSign::Positive),
            near.to_quat(QuatSign::Positive)
        );
    }

    #[test]
    fn exact_quarter_and_half_turns_stay_exact() {
        let rz90 = [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]];
        let Reading {
            rotation: r,
            warning: w,
            ..
        } = Rotation::from_matrix(rz90, 1e-5).unwrap();
        assert_eq!(w, None);
        assert_eq!(r.to_matrix(), rz90);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert_eq!(r.to_quat(QuatSign::Positive), [h, 0.0, 0.0, h]);
        // nalgebra's Rotation3::from_matrix returns the identity for some of these (issue 1512).
        for m in [
            [[1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, -1.0]],
            [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]],
            [[-1.0, 0.0, 0.0], [0.0, -1.0, 0.0], [0.0, 0.0, 1.0]],
            [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
        ] {
            let r = Rotation::from_matrix(m, 1e-5).unwrap().rotation;
            assert_eq!(r.to_matrix(), m);
        }
    }

    #[test]
    fn reflections_and_singular_matrices_are_errors() {
        let reflect = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];
        assert_eq!(
            Rotation::from_matrix(reflect, 1e-5),
            Err(RotationError::NotARotation { det: -1.0 })
        );
        assert_eq!(
            Rotation::from_matrix([[0.0; 3]; 3], 1e-5),
            Err(RotationError::NotARotation { det: 0.0 })
        );
        let singular = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 0.0]];
        assert!(Rotation::from_matrix(singular, 1e-5).is_err());
        assert!(Rotation::from_matrix([[f64::NAN; 3]; 3], 1e-5).is_err());
    }

    #[test]
    fn subnormal_matrices_scale_without_overflow() {
        let tiny = I.map(|row| row.map(|x| 1e-320 * x));
        let Reading {
            rotation: r,
            warning: w,
            ..
        } = Rotation::from_matrix(tiny, 1e-5).unwrap();
        assert_eq!(r.to_matrix(), I);
        let Some(Warning::NonOrthogonal { det, .. }) = w else {
            panic!("{w:?}")
        };
        assert_eq!(det, 0.0);
    }

    #[test]
    fn far_and_scaled_matrices_find_their_polar_factor() {
        let Reading {
            rotation: r,
            warning: w,
            ..
        } = Rotation::from_matrix(I.map(|row| row.map(|x| 1e200 * x)), 1e-5).unwrap();
        assert!(matches!(w, Some(Warning::NonOrthogonal { .. })));
        assert_eq!(r.to_matrix(), I);
        // A shear: the polar factor of [[1, 1], [0, 1]] turns by −atan(1/2) about z.
        let shear = [[1.0, 1.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        let r = Rotation::from_matrix(shear, 1e-5).unwrap().rotation;
        let angle = (0.5f64).atan();
        let q = r.to_quat(QuatSign::Positive);
        assert!((q[0] - (angle / 2.0).cos()).abs() < 1e-15, "{q:?}");
        assert!((q[3] + (angle / 2.0).sin()).abs() < 1e-15, "{q:?}");
    }
}
