//! The statistics of a list of errors, as evo gives them (numpy's definitions: the population
//! standard deviation, the median of an even count the mean of the two middle values), with sums
//! carried with their rounding errors.

use crate::rotation::compensated_sum as sum;

/// The statistics evo reports, in its order.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Statistics {
    /// How many errors.
    pub pairs: usize,
    pub rmse: f64,
    pub mean: f64,
    pub median: f64,
    /// The population standard deviation (numpy's `std`, ddof 0).
    pub std: f64,
    pub min: f64,
    pub max: f64,
    /// The sum of the squared errors.
    pub sse: f64,
}

/// The names of the statistics, in the order they are written.
pub const NAMES: [&str; 8] = [
    "pairs", "rmse", "mean", "median", "std", "min", "max", "sse",
];

impl Statistics {
    /// The statistics of `errors` (none for an empty list), which are sorted on the way.
    pub fn of(errors: &mut [f64]) -> Option<Statistics> {
        let n = errors.len();
        if n == 0 {
            return None;
        }
        let count = n as f64;
        let mean = sum(errors.iter().copied()) / count;
        let sse = sum(errors.iter().map(|e| e * e));
        let variance = sum(errors.iter().map(|e| (e - mean) * (e - mean))) / count;
        errors.sort_unstable_by(f64::total_cmp);
        let sorted = errors;
        let median = if n % 2 == 1 {
            sorted[n / 2]
        } else {
            (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0
        };
        Some(Statistics {
            pairs: n,
            rmse: (sse / count).sqrt(),
            mean,
            median,
            std: variance.sqrt(),
            min: sorted[0],
            max: sorted[n - 1],
            sse,
        })
    }

    /// The values, in the order of [`NAMES`] (the count as a number).
    pub fn values(&self) -> [f64; 8] {
        [
            self.pairs as f64,
            self.rmse,
            self.mean,
            self.median,
            self.std,
            self.min,
            self.max,
            self.sse,
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numpys_statistics() {
        let s = Statistics::of(&mut [1.0, 2.0, 3.0, 4.0]).unwrap();
        assert_eq!(s.mean, 2.5);
        assert_eq!(s.median, 2.5);
        assert_eq!(s.sse, 30.0);
        assert_eq!(s.rmse, 7.5f64.sqrt());
        assert_eq!(s.std, 1.25f64.sqrt());
        assert_eq!((s.min, s.max, s.pairs), (1.0, 4.0, 4));
        assert_eq!(Statistics::of(&mut [3.0, 1.0, 2.0]).unwrap().median, 2.0);
        assert!(Statistics::of(&mut []).is_none());
    }
}
