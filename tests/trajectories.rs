//! Properties of the trajectory core (tests/compare.rs drives the commands): an alignment recovers
//! the similarity a copy was moved by, and leaves no error; the relative errors of a trajectory with
//! itself are 0; a trajectory resampled at its own timestamps is itself; and RPE's steps found pose
//! by pose are the steps of the whole trajectory.

use proptest::prelude::*;
use rot::cli::Relation;
use rot::rotation::{AngleUnit, Moments, Pose, Rotation};
use rot::traj::relative::{Delta, Steps};
use rot::traj::{error, pose_at_time};

const EPS: f64 = f64::EPSILON;

fn rotation() -> impl Strategy<Value = Rotation> {
    prop::array::uniform4(-1.0f64..1.0)
        .prop_filter("a quaternion", |q| {
            q.iter().map(|x| x * x).sum::<f64>() > 1e-3
        })
        .prop_map(|q| Rotation::from_quat(q, f64::INFINITY).unwrap().rotation)
}

fn point(size: f64) -> impl Strategy<Value = [f64; 3]> {
    prop::array::uniform3(-1.0f64..1.0).prop_map(move |p| p.map(|x| x * size))
}

fn trajectory(n: std::ops::Range<usize>) -> impl Strategy<Value = Vec<Pose>> {
    prop::collection::vec(
        (rotation(), point(20.0)).prop_map(|(r, t)| Pose::new(r, t)),
        n,
    )
}

/// Σ (y − ȳ)(x − x̄)ᵀ.
fn covariance(xs: &[[f64; 3]], ys: &[[f64; 3]]) -> nalgebra::Matrix3<f64> {
    let n = xs.len() as f64;
    let mean = |ps: &[[f64; 3]]| -> [f64; 3] {
        std::array::from_fn(|k| ps.iter().map(|p| p[k]).sum::<f64>() / n)
    };
    let (mx, my) = (mean(xs), mean(ys));
    nalgebra::Matrix3::from_fn(|r, c| {
        xs.iter()
            .zip(ys)
            .map(|(x, y)| (y[r] - my[r]) * (x[c] - mx[c]))
            .sum()
    })
}

fn norm(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    /// y = c R x + t: the alignment of x onto y is (c, R, t), and maps every x onto its y, within
    /// a few ulp of the sizes involved.
    #[test]
    fn alignment_recovers_a_known_similarity(
        size in prop::sample::select(vec![1e-3, 1.0, 30.0, 1e4]),
        xs in prop::collection::vec(point(1.0), 4..40),
        r in rotation(),
        log_c in -1.0f64..1.0,
        t in point(100.0),
        with_scale in any::<bool>(),
    ) {
        let c = if with_scale { 10f64.powf(log_c) } else { 1.0 };
        let xs: Vec<[f64; 3]> = xs.iter().map(|p| p.map(|v| v * size)).collect();
        let ys: Vec<[f64; 3]> = xs
            .iter()
            .map(|x| {
                let q = r.apply(*x);
                std::array::from_fn(|k| c * q[k] + t[k])
            })
            .collect();
        let mut m = Moments::default();
        for (x, y) in xs.iter().zip(&ys) {
            m.add(*x, *y);
        }
        let s = m.similarity(with_scale).unwrap();
        // The sizes the rounding of y is relative to: its spread, and its distance from the origin.
        let spread = c * size;
        let reach = spread + norm(t);
        prop_assert!((s.scale - c).abs() <= 64.0 * EPS * c * reach / spread, "{} {c}", s.scale);
        // The rotation's sensitivity: the largest singular value of the covariance over the sum
        // of the two others (Kabsch).
        let d = covariance(&xs, &ys).svd(false, false).singular_values;
        let mut d: Vec<f64> = d.iter().copied().collect();
        d.sort_by(|a, b| b.total_cmp(a));
        let kappa = d[0] / (d[1] + d[2]);
        let angle = s.rotation.angle_to(&r).0;
        prop_assert!(angle <= 16.0 * EPS * kappa * reach / spread, "{angle} {kappa}");
        for (x, y) in xs.iter().zip(&ys) {
            let moved = s.apply(&Pose::translation(*x)).translation;
            let d = norm(std::array::from_fn(|k| moved[k] - y[k]));
            prop_assert!(d <= 64.0 * EPS * reach, "{d} of {reach}");
        }
    }

    /// A trajectory against itself: every relative pose error of every step is exactly 0.
    #[test]
    fn the_relative_error_of_a_trajectory_with_itself_is_zero(
        poses in trajectory(2..50),
        d in 1usize..6,
        all in any::<bool>(),
    ) {
        let mut steps = Steps::new(Delta::Frames(d), all).unwrap();
        let mut count = 0;
        for p in &poses {
            if let Some(start) = steps.push(p, *p) {
                let q = start.inverse().compose(p);
                // The distance and the angle exactly; the matrix norms to the rounding of
                // q⁻¹·q's translation (the inverse's is rounded once).
                for relation in [Relation::Trans, Relation::Angle] {
                    prop_assert_eq!(error(relation, &q, &q, AngleUnit::Radians), 0.0);
                }
                let size = 1.0 + norm(q.translation);
                for relation in [Relation::Full, Relation::Rot] {
                    let e = error(relation, &q, &q, AngleUnit::Radians);
                    prop_assert!(e <= 4.0 * EPS * size, "{:?} {}", relation, e);
                }
                count += 1;
            }
        }
        let n = poses.len();
        let expected = if n <= d { 0 } else if all { n - d } else { (n - 1) / d };
        prop_assert_eq!(count, expected);
    }

    /// Resampled at its own timestamps, a trajectory is itself, to the bit.
    #[test]
    fn resampling_at_the_original_timestamps_gives_the_original_poses(
        poses in trajectory(2..40),
        gaps in prop::collection::vec(1e-3f64..2.0, 40),
        start in 0.0f64..2e9,
    ) {
        let mut stamps = vec![start];
        for g in &gaps[..poses.len() - 1] {
            let next = stamps.last().unwrap() + g;
            stamps.push(next);
        }
        for (p, t) in poses.iter().zip(&stamps) {
            prop_assert_eq!(pose_at_time(&poses, &stamps, *t), *p);
        }
    }

    /// The steps by path and by angle found pose by pose end where the path or the angle since the
    /// last reaches the step.
    #[test]
    fn steps_by_path_and_angle_reach_the_step(poses in trajectory(2..60), step in 0.1f64..40.0) {
        for delta in [Delta::Path(step), Delta::Angle(step / 20.0)] {
            let mut steps = Steps::new(delta, false).unwrap();
            let mut last = 0;
            for (j, p) in poses.iter().enumerate() {
                if let Some(i) = steps.push(p, j) {
                    prop_assert_eq!(i, last);
                    let travelled: f64 = (i..j)
                        .map(|k| match delta {
                            Delta::Path(_) => norm(std::array::from_fn(|c| {
                                poses[k + 1].translation[c] - poses[k].translation[c]
                            })),
                            _ => poses[k].rotation.angle_to(&poses[k + 1].rotation).0,
                        })
                        .sum();
                    let (before, want) = match delta {
                        Delta::Path(d) | Delta::Angle(d) => (travelled, d),
                        Delta::Frames(_) => unreachable!(),
                    };
                    prop_assert!(before >= want * (1.0 - 1e-12), "{before} {want}");
                    last = j;
                }
            }
        }
    }
}
