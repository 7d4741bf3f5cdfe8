//! Reference rotations in double-double: the exact rotation that a form's values describe, and the
//! angle between two rotations. Written from the definitions in CONVENTIONS.md, independently of the
//! library's algorithms (the library only supplies the names of forms and sequences).

use super::dd::{dd, Dd};
use rot::form::{Form, QuatOrder};
use rot::rotation::Axis;

pub type Mat = [[Dd; 3]; 3];
pub type Quat = [Dd; 4];

/// π/180 as a double-double.
const PI_180: Dd = Dd {
    hi: 0.017453292519943295,
    lo: 2.9486522708701687e-19,
};

pub fn quat_mul(a: Quat, b: Quat) -> Quat {
    let [w1, x1, y1, z1] = a;
    let [w2, x2, y2, z2] = b;
    [
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2,
        w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2,
        w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2,
    ]
}

pub fn normalize(q: Quat) -> Quat {
    let n = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).sqrt();
    q.map(|c| c / n)
}

/// The matrix of a unit quaternion.
pub fn quat_matrix([w, x, y, z]: Quat) -> Mat {
    let one = dd(1.0);
    let two = dd(2.0);
    [
        [
            one - two * (y * y + z * z),
            two * (x * y - w * z),
            two * (x * z + w * y),
        ],
        [
            two * (x * y + w * z),
            one - two * (x * x + z * z),
            two * (y * z - w * x),
        ],
        [
            two * (x * z - w * y),
            two * (y * z + w * x),
            one - two * (x * x + y * y),
        ],
    ]
}

/// The quaternion of a half angle (in radians, or degrees) about `axis`.
fn axis_quat(axis: usize, half: Dd) -> Quat {
    let (s, c) = half.sin_cos();
    let mut q = [c, dd(0.0), dd(0.0), dd(0.0)];
    q[1 + axis] = s;
    q
}

fn half_angle(value: Dd, degrees: bool) -> Dd {
    let half = value * 0.5;
    if degrees {
        half * PI_180
    } else {
        half
    }
}

fn axis_index(a: Axis) -> usize {
    match a {
        Axis::X => 0,
        Axis::Y => 1,
        Axis::Z => 2,
    }
}

/// The exact rotation described by `v` in `form`, with angles in degrees when `degrees`.
pub fn exact(form: Form, v: &[f64], scalar_last: bool, degrees: bool) -> Mat {
    let d: Vec<Dd> = v.iter().map(|&x| dd(x)).collect();
    match form {
        Form::Matrix => polar([[d[0], d[1], d[2]], [d[3], d[4], d[5]], [d[6], d[7], d[8]]]),
        Form::Pose | Form::Pose34 => {
            polar([[d[0], d[1], d[2]], [d[4], d[5], d[6]], [d[8], d[9], d[10]]])
        }
        Form::Tq(order) => exact(Form::Quat(order), &v[3..], scalar_last, degrees),
        Form::TEuler(seq, order) => exact(Form::Euler(seq, order), &v[3..], scalar_last, degrees),
        // The rotation of a twist is that of its rotation vector.
        Form::Twist => exact(Form::Rotvec, &v[..3], scalar_last, degrees),
        Form::Quat(order) => {
            let q = if scalar_last || order == QuatOrder::ScalarLast {
                [d[3], d[0], d[1], d[2]]
            } else {
                [d[0], d[1], d[2], d[3]]
            };
            quat_matrix(normalize(q))
        }
        Form::AxisAngle => {
            if v[3] == 0.0 {
                return identity();
            }
            let n = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            let (s, c) = half_angle(d[3], degrees).sin_cos();
            quat_matrix([c, s * (d[0] / n), s * (d[1] / n), s * (d[2] / n)])
        }
        Form::Rotvec => {
            let theta = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
            if theta.hi == 0.0 {
                return identity();
            }
            let (s, c) = half_angle(theta, degrees).sin_cos();
            quat_matrix([
                c,
                s * (d[0] / theta),
                s * (d[1] / theta),
                s * (d[2] / theta),
            ])
        }
        // Turns in the plane, about z.
        Form::Angle => quat_matrix(axis_quat(2, half_angle(d[0], degrees))),
        Form::Pose2 => quat_matrix(axis_quat(2, half_angle(d[2], degrees))),
        Form::Complex => {
            let n = (d[0] * d[0] + d[1] * d[1]).sqrt();
            let (c, s) = (d[0] / n, d[1] / n);
            let (zero, one) = (dd(0.0), dd(1.0));
            [[c, -s, zero], [s, c, zero], [zero, zero, one]]
        }
        Form::Matrix2 | Form::Pose2Matrix => {
            let (a, b) = if form == Form::Matrix2 {
                (0, 2)
            } else {
                (0, 3)
            };
            let (zero, one) = (dd(0.0), dd(1.0));
            polar([
                [d[a], d[a + 1], zero],
                [d[b], d[b + 1], zero],
                [zero, zero, one],
            ])
        }
        Form::Euler(seq, order) => {
            assert!(
                order.is_none(),
                "the reference reads Euler angles in the sequence's order"
            );
            let q: Vec<Quat> = (0..3)
                .map(|i| axis_quat(axis_index(seq.axes()[i]), half_angle(d[i], degrees)))
                .collect();
            let q = if seq.is_intrinsic() {
                quat_mul(quat_mul(q[0], q[1]), q[2])
            } else {
                quat_mul(quat_mul(q[2], q[1]), q[0])
            };
            quat_matrix(normalize(q))
        }
    }
}

pub fn identity() -> Mat {
    let (o, z) = (dd(1.0), dd(0.0));
    [[o, z, z], [z, o, z], [z, z, o]]
}

fn transpose_mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[dd(0.0); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, o) in row.iter_mut().enumerate() {
            *o = a[0][i] * b[0][j] + a[1][i] * b[1][j] + a[2][i] * b[2][j];
        }
    }
    out
}

fn vee_skew(f: &Mat) -> [Dd; 3] {
    [
        (f[2][1] - f[1][2]) * 0.5,
        (f[0][2] - f[2][0]) * 0.5,
        (f[1][0] - f[0][1]) * 0.5,
    ]
}

/// An f64 start for the polar factor: the quaternion from the largest of trace and diagonal.
fn start_quat(m: &Mat) -> Quat {
    let m = m.map(|r| r.map(|x| x.hi));
    let tr = m[0][0] + m[1][1] + m[2][2];
    let cand = [tr, m[0][0], m[1][1], m[2][2]];
    let best = (0..4)
        .max_by(|&a, &b| cand[a].partial_cmp(&cand[b]).unwrap())
        .unwrap();
    let q = match best {
        0 => [
            1.0 + tr,
            m[2][1] - m[1][2],
            m[0][2] - m[2][0],
            m[1][0] - m[0][1],
        ],
        1 => [
            m[2][1] - m[1][2],
            1.0 + 2.0 * m[0][0] - tr,
            m[0][1] + m[1][0],
            m[0][2] + m[2][0],
        ],
        2 => [
            m[0][2] - m[2][0],
            m[0][1] + m[1][0],
            1.0 + 2.0 * m[1][1] - tr,
            m[1][2] + m[2][1],
        ],
        _ => [
            m[1][0] - m[0][1],
            m[0][2] + m[2][0],
            m[1][2] + m[2][1],
            1.0 + 2.0 * m[2][2] - tr,
        ],
    };
    normalize(q.map(dd))
}

/// The polar factor of m (det > 0, near a rotation): Newton on SO(3) in double-double until RᵀM is
/// symmetric to 1e-30.
pub fn polar(m: Mat) -> Mat {
    let mut q = start_quat(&m);
    for _ in 0..20 {
        let f = transpose_mul(&quat_matrix(q), &m);
        let s = vee_skew(&f);
        let p = |i: usize, j: usize| (f[i][j] + f[j][i]) * 0.5;
        let tr = f[0][0] + f[1][1] + f[2][2];
        let a = [
            [tr - p(0, 0), -p(0, 1), -p(0, 2)],
            [-p(1, 0), tr - p(1, 1), -p(1, 2)],
            [-p(2, 0), -p(2, 1), tr - p(2, 2)],
        ];
        let e = solve(a, s).map(|x| x * 2.0);
        q = normalize(quat_mul(q, [dd(1.0), e[0] * 0.5, e[1] * 0.5, e[2] * 0.5]));
        if e.iter().all(|x| x.hi.abs() < 1e-31) {
            break;
        }
    }
    quat_matrix(q)
}

/// a⁻¹ b by Cramer's rule.
fn solve(a: Mat, b: [Dd; 3]) -> [Dd; 3] {
    let det3 = |m: &Mat| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det3(&a);
    [0, 1, 2].map(|c| {
        let mut m = a;
        for r in 0..3 {
            m[r][c] = b[r];
        }
        det3(&m) / d
    })
}

/// The angle (radians) between two rotations, exact to a tiny fraction of an ulp for small angles.
pub fn angle_between(a: &Mat, b: &Mat) -> f64 {
    angle(&transpose_mul(a, b))
}

/// The angle of a rotation matrix, from the skew part (sin θ) and the trace (1 + 2 cos θ).
pub fn angle(m: &Mat) -> f64 {
    let s = vee_skew(m).map(|x| x.to_f64());
    let sin = (s[0] * s[0] + s[1] * s[1] + s[2] * s[2]).sqrt();
    let cos = ((m[0][0] + m[1][1] + m[2][2]).to_f64() - 1.0) * 0.5;
    sin.atan2(cos)
}

/// a·b.
pub fn mul(a: &Mat, b: &Mat) -> Mat {
    let mut out = [[dd(0.0); 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, o) in row.iter_mut().enumerate() {
            *o = a[i][0] * b[0][j] + a[i][1] * b[1][j] + a[i][2] * b[2][j];
        }
    }
    out
}

/// m·v.
pub fn apply(m: &Mat, v: [f64; 3]) -> [Dd; 3] {
    [0, 1, 2].map(|i| m[i][0] * v[0] + m[i][1] * v[1] + m[i][2] * v[2])
}
