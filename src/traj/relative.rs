//! The pairs of poses whose relative motions RPE compares, as evo's `id_pairs_from_delta`: a step of
//! so many poses, or of so much path or rotation along the trajectory, consecutive or (all pairs)
//! from every pose; sums in evo's order, so that the same pairs are chosen (but where a path or an
//! angle reaches the step exactly, to the last bit: rot's angles, from quaternions, and evo's, from
//! matrices, can differ there by an ulp).

use crate::rotation::Pose;

/// How far apart the poses of a pair are.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Delta {
    /// A number of poses.
    Frames(usize),
    /// Metres of path.
    Path(f64),
    /// Radians of rotation along the path.
    Angle(f64),
}

/// evo's tolerance of a step in metres or radians, in all-pairs mode: a tenth of it.
const REL_TOL: f64 = 0.1;

/// The index pairs (i, j) of `poses` a step `delta` apart; consecutive steps, or with `all_pairs`
/// one from every pose.
pub fn pairs(poses: &[Pose], delta: Delta, all_pairs: bool) -> Vec<(usize, usize)> {
    let n = poses.len();
    match delta {
        Delta::Frames(d) if all_pairs => (0..n).filter(|i| d < n - i).map(|i| (i, i + d)).collect(),
        Delta::Frames(d) => {
            let ids: Vec<usize> = (0..n).step_by(d.max(1)).collect();
            ids.windows(2).map(|w| (w[0], w[1])).collect()
        }
        Delta::Path(d) => {
            let step = |a: &Pose, b: &Pose| {
                norm3(std::array::from_fn(|k| b.translation[k] - a.translation[k]))
            };
            if all_pairs {
                // Accumulated distances, as numpy's cumsum of the steps.
                let mut acc = vec![0.0];
                for w in poses.windows(2) {
                    let last = *acc.last().expect("one");
                    acc.push(last + step(&w[0], &w[1]));
                }
                let mut out = Vec::new();
                for i in 0..n.saturating_sub(1) {
                    let (best, gap) = (i + 1..n)
                        .map(|j| (j, ((acc[j] - acc[i]) - d).abs()))
                        .fold((i + 1, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
                    if gap <= d * REL_TOL {
                        out.push((i, best));
                    }
                }
                out
            } else {
                let mut ids = vec![0];
                let mut path = 0.0;
                for i in 1..n {
                    path += step(&poses[i - 1], &poses[i]);
                    if path >= d {
                        ids.push(i);
                        path = 0.0;
                    }
                }
                ids.windows(2).map(|w| (w[0], w[1])).collect()
            }
        }
        Delta::Angle(d) => {
            let angle = |a: &Pose, b: &Pose| a.rotation.angle_to(&b.rotation).0;
            if all_pairs {
                let (low, high) = (d - d * REL_TOL, d + d * REL_TOL);
                let mut out = Vec::new();
                for i in 0..n.saturating_sub(1) {
                    for j in i + 1..n {
                        let a = angle(&poses[i], &poses[j]);
                        if low <= a && a <= high {
                            out.push((i, j));
                        }
                    }
                }
                out
            } else {
                let mut out = Vec::new();
                let (mut acc, mut start) = (0.0, 0);
                for i in 0..n.saturating_sub(1) {
                    acc += angle(&poses[i], &poses[i + 1]);
                    if acc >= d {
                        out.push((start, i + 1));
                        acc = 0.0;
                        start = i + 1;
                    }
                }
                out
            }
        }
    }
}

/// ‖v‖ as numpy's norm of three numbers: the square root of their sum of squares, in order.
fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(n: usize) -> Vec<Pose> {
        (0..n)
            .map(|i| Pose::translation([i as f64 * 0.5, 0.0, 0.0]))
            .collect()
    }

    #[test]
    fn steps_as_evo_takes_them() {
        let p = line(6);
        assert_eq!(
            pairs(&p, Delta::Frames(1), false),
            [(0, 1), (1, 2), (2, 3), (3, 4), (4, 5)]
        );
        assert_eq!(pairs(&p, Delta::Frames(2), false), [(0, 2), (2, 4)]);
        assert_eq!(
            pairs(&p, Delta::Frames(2), true),
            [(0, 2), (1, 3), (2, 4), (3, 5)]
        );
        assert_eq!(pairs(&p, Delta::Path(1.0), false), [(0, 2), (2, 4)]);
        assert_eq!(
            pairs(&p, Delta::Path(1.0), true),
            [(0, 2), (1, 3), (2, 4), (3, 5)]
        );
        assert!(pairs(&p, Delta::Angle(0.1), false).is_empty());
    }
}
