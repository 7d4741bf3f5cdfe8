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

/// The steps along a trajectory, found pose by pose (all of them but the all-pairs steps of path
/// and angle, which look ahead: [`all_pairs`]): each pose is pushed with an item (the poses it
/// stands for), and a push that ends a step gives back the item of the pose it started at.
pub struct Steps<T> {
    delta: Delta,
    all_pairs: bool,
    /// The items a step may still start at: the last start, or with all pairs the last `d` poses.
    window: std::collections::VecDeque<T>,
    /// Poses since the last start.
    since: usize,
    /// The path or angle since the last start.
    travelled: f64,
    last: Option<Pose>,
}

impl<T: Copy> Steps<T> {
    /// The steps `delta` apart, consecutive or (`all_pairs`) one from every pose; none where they
    /// cannot be found pose by pose (all pairs by path or angle).
    pub fn new(delta: Delta, all_pairs: bool) -> Option<Steps<T>> {
        if all_pairs && !matches!(delta, Delta::Frames(_)) {
            return None;
        }
        Some(Steps {
            delta,
            all_pairs,
            // (Grown to its size by the first steps: no allocation after them.)
            window: std::collections::VecDeque::new(),
            since: 0,
            travelled: 0.0,
            last: None,
        })
    }

    /// Takes the next pose, standing for `item`: the item of the pose its step started at, where
    /// it ends one.
    pub fn push(&mut self, pose: &Pose, item: T) -> Option<T> {
        let Some(last) = self.last.replace(*pose) else {
            self.window.push_back(item);
            return None;
        };
        self.since += 1;
        let ended = match self.delta {
            Delta::Frames(d) if self.all_pairs => {
                self.window.push_back(item);
                return (self.window.len() > d)
                    .then(|| self.window.pop_front())
                    .flatten();
            }
            Delta::Frames(d) => self.since == d,
            Delta::Path(d) => {
                self.travelled += distance(&last, pose);
                self.travelled >= d
            }
            Delta::Angle(d) => {
                self.travelled += last.rotation.angle_to(&pose.rotation).0;
                self.travelled >= d
            }
        };
        if !ended {
            return None;
        }
        self.since = 0;
        self.travelled = 0.0;
        self.window
            .pop_front()
            .inspect(|_| self.window.push_back(item))
    }
}

/// The all-pairs steps by path or angle, as evo finds them: from every pose, the pose whose path
/// from it is nearest `delta` (within a tenth of it), or every later pose within a tenth of the
/// angle `delta` of it. Frames are stepped by [`Steps`].
pub fn all_pairs(poses: &[Pose], delta: Delta) -> Vec<(usize, usize)> {
    let n = poses.len();
    let mut out = Vec::new();
    match delta {
        Delta::Frames(_) => {}
        Delta::Path(d) => {
            // Accumulated distances, as numpy's cumsum of the steps.
            let mut acc = vec![0.0];
            for w in poses.windows(2) {
                let last = *acc.last().expect("one");
                acc.push(last + distance(&w[0], &w[1]));
            }
            for i in 0..n.saturating_sub(1) {
                let (best, gap) = (i + 1..n)
                    .map(|j| (j, ((acc[j] - acc[i]) - d).abs()))
                    .fold((i + 1, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
                if gap <= d * REL_TOL {
                    out.push((i, best));
                }
            }
        }
        Delta::Angle(d) => {
            let (low, high) = (d - d * REL_TOL, d + d * REL_TOL);
            for i in 0..n.saturating_sub(1) {
                for j in i + 1..n {
                    let a = poses[i].rotation.angle_to(&poses[j].rotation).0;
                    if low <= a && a <= high {
                        out.push((i, j));
                    }
                }
            }
        }
    }
    out
}

/// The distance between the positions of two poses, as numpy's norm of their difference.
fn distance(a: &Pose, b: &Pose) -> f64 {
    norm3(std::array::from_fn(|k| b.translation[k] - a.translation[k]))
}

/// ‖v‖ as numpy's norm of three numbers: the square root of their sum of squares, in order.
fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The index pairs of `poses` a step `delta` apart, as RPE takes them.
    fn pairs(poses: &[Pose], delta: Delta, all: bool) -> Vec<(usize, usize)> {
        let Some(mut steps) = Steps::new(delta, all) else {
            return all_pairs(poses, delta);
        };
        (0..poses.len())
            .filter_map(|j| steps.push(&poses[j], j).map(|i| (i, j)))
            .collect()
    }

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
