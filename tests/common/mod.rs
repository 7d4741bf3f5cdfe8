//! Shared helpers of the integration tests.
#![allow(dead_code)] // each test binary uses a different part

pub mod cli;
pub mod dd;
pub mod reference;

/// A small deterministic generator (splitmix64), so the accuracy sets are the same on every run.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed)
    }

    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn uniform(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in [a, b).
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.uniform()
    }

    /// 10^u with u uniform in [lo, hi): log-uniform magnitudes.
    pub fn log_uniform(&mut self, lo: f64, hi: f64) -> f64 {
        10f64.powf(self.range(lo, hi))
    }

    pub fn sign(&mut self) -> f64 {
        if self.next_u64() & 1 == 0 {
            1.0
        } else {
            -1.0
        }
    }

    pub fn gaussian(&mut self) -> f64 {
        let u = 1.0 - self.uniform();
        let v = self.uniform();
        (-2.0 * u.ln()).sqrt() * (std::f64::consts::TAU * v).cos()
    }

    /// A unit vector, uniform on the sphere.
    pub fn unit_vector(&mut self) -> [f64; 3] {
        loop {
            let v = [self.gaussian(), self.gaussian(), self.gaussian()];
            let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
            if n > 1e-3 {
                return v.map(|x| x / n);
            }
        }
    }

    /// A unit quaternion, uniform on SO(3).
    pub fn quaternion(&mut self) -> [f64; 4] {
        loop {
            let q = [
                self.gaussian(),
                self.gaussian(),
                self.gaussian(),
                self.gaussian(),
            ];
            let n = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            if n > 1e-3 {
                return q.map(|x| x / n);
            }
        }
    }
}
