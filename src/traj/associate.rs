//! Pairing the poses of two trajectories, as evo's `associate_trajectories`: each pose of the shorter
//! trajectory with the pose of the longer nearest in time (the first of equals), after adding the
//! offset to the second's timestamps, where they are within `max_dt`; or by index.

/// The indices of the poses paired, in the first and the second trajectory.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Pairs {
    /// Into the first trajectory (the reference).
    pub first: Vec<usize>,
    /// Into the second (the estimate).
    pub second: Vec<usize>,
}

impl Pairs {
    /// How many pairs.
    pub fn len(&self) -> usize {
        self.first.len()
    }

    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.first.is_empty()
    }
}

/// The pairs of two trajectories by index: the first n poses of each, n the shorter length.
pub fn by_index(first: usize, second: usize) -> Pairs {
    let n = first.min(second);
    Pairs {
        first: (0..n).collect(),
        second: (0..n).collect(),
    }
}

/// The pairs by time: evo 1.38's matching, from the shorter trajectory into the longer (the first
/// when they are as long), with `offset` seconds added to the second's timestamps and pairs further
/// apart than `max_dt` left out. A pose of the longer may pair with several of the shorter, as in evo.
pub fn by_time(first: &[f64], second: &[f64], max_dt: f64, offset: f64) -> Pairs {
    let second_longer = second.len() > first.len();
    let (short, long, long_offset) = if second_longer {
        (first, second, offset)
    } else {
        (second, first, -offset)
    };
    let long: Vec<f64> = long.iter().map(|t| t + long_offset).collect();
    let sorted = long.windows(2).all(|w| w[0] <= w[1]);
    let (mut from_short, mut from_long) = (Vec::new(), Vec::new());
    for (i, &t) in short.iter().enumerate() {
        let found = if sorted {
            nearest_sorted(&long, t, max_dt)
        } else {
            nearest_scan(&long, t, max_dt)
        };
        if let Some(j) = found {
            from_short.push(i);
            from_long.push(j);
        }
    }
    if second_longer {
        Pairs {
            first: from_short,
            second: from_long,
        }
    } else {
        Pairs {
            first: from_long,
            second: from_short,
        }
    }
}

/// The stamp nearest `t` within `max_dt` among sorted stamps, as evo 1.38 finds it: by bisection to
/// the first stamp after `t`, then that one or the one before (the one before where they are as near:
/// the last of equal stamps).
fn nearest_sorted(stamps: &[f64], t: f64, max_dt: f64) -> Option<usize> {
    let (first, last) = (*stamps.first()?, *stamps.last()?);
    if t < first - max_dt || t > last + max_dt {
        return None;
    }
    let after = stamps.partition_point(|&s| s <= t).min(stamps.len() - 1);
    let above = stamps[after] - t;
    let below = if after > 0 {
        t - stamps[after - 1]
    } else {
        f64::INFINITY
    };
    if above <= max_dt && above < below {
        Some(after)
    } else if below <= max_dt && below <= above {
        Some(after - 1)
    } else {
        None
    }
}

/// The stamp nearest `t` within `max_dt` among stamps out of order: numpy's argmin of the distances
/// (the first of equals), as evo falls back to.
fn nearest_scan(stamps: &[f64], t: f64, max_dt: f64) -> Option<usize> {
    let mut best = 0;
    for (j, s) in stamps.iter().enumerate() {
        if (s - t).abs() < (stamps[best] - t).abs() {
            best = j;
        }
    }
    stamps
        .get(best)
        .filter(|s| (*s - t).abs() <= max_dt)
        .map(|_| best)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_as_evo_finds_it() {
        let stamps = [0.0, 1.0, 1.0, 2.0, 4.0];
        let near = |t| nearest_sorted(&stamps, t, 0.6);
        assert_eq!(near(-0.7), None);
        assert_eq!(near(-0.5), Some(0));
        assert_eq!(near(0.5), Some(0)); // as near as 1.0: the one before
        assert_eq!(near(0.6), Some(1));
        assert_eq!(near(1.3), Some(2)); // the last of the equal stamps
        assert_eq!(near(3.0), None);
        assert_eq!(near(4.5), Some(4));
        assert_eq!(nearest_scan(&[2.0, 1.0, 1.0], 1.1, 0.5), Some(1));
        assert_eq!(nearest_scan(&[2.0, 1.0], 5.0, 0.5), None);
    }

    #[test]
    fn pairs_from_the_shorter_into_the_longer() {
        let gt = [0.0, 0.1, 0.2, 0.3, 0.4];
        let est = [0.005, 0.21, 0.5];
        let p = by_time(&gt, &est, 0.01, 0.0);
        assert_eq!(p.first, [0, 2]);
        assert_eq!(p.second, [0, 1]);
        // With an offset on the estimate.
        let p = by_time(&gt, &[0.095, 0.195], 0.01, 0.005);
        assert_eq!((p.first, p.second), (vec![1, 2], vec![0, 1]));
        assert_eq!(by_index(3, 5).first, [0, 1, 2]);
    }
}
