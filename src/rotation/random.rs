//! Rotations drawn uniformly at random (the Haar measure of SO(3), as Shoemake 1992 draws them: a
//! unit quaternion uniform on the sphere S³), from a specified generator, ChaCha8 seeded by a u64
//! through rand_core's PCG32 expansion, so that a seed gives the same rotations on every platform.
//! The points of S³ are Marsaglia's (1972): pairs uniform in the unit disc, by rejection, which take
//! only + − × ÷ and √ (exact in IEEE arithmetic everywhere), where Shoemake's formula needs the
//! platform's sin and cos. Within an angle A of the identity, uniformly among those rotations: the
//! ball of vector parts drawn with density 1/w for small A, the sphere with w below cos(A/2) rejected
//! for large. Turns in the plane are uniform in angle: a point uniform on the circle (of the disc,
//! scaled to it) is the complex number of one; within A, the half-angle point (w, z) is drawn as the
//! quaternion's is, on the circle instead of the sphere.

use super::{Angle, Rotation};
use rand_chacha::ChaCha8Rng;
use rand_core::{RngCore, SeedableRng};

/// Draws rotations uniformly at random, within `max` of the identity where it is given.
pub struct Draw {
    rng: ChaCha8Rng,
    /// Where a bound is given: sin(A/2) and cos(A/2) of it.
    cap: Option<(f64, f64)>,
}

impl Draw {
    /// A generator seeded by `seed`, drawing among the rotations within `max` of the identity
    /// (a bound of π or more bounds nothing).
    pub fn new(seed: u64, max: Option<Angle>) -> Draw {
        let cap = max
            .map(|a| a.half_sin_cos())
            .filter(|&(s, c)| c > 0.0 && (0.0..1.0).contains(&s));
        Draw {
            rng: ChaCha8Rng::seed_from_u64(seed),
            cap,
        }
    }

    /// A number uniform in [−1, 1): 53 bits of the generator.
    fn signed(&mut self) -> f64 {
        ((self.rng.next_u64() >> 11) as f64).mul_add(2f64.powi(-52), -1.0)
    }

    /// A point uniform in the unit disc and its squared distance from the centre, by rejection from
    /// the square (with the centre itself, which would divide by zero in Marsaglia's step, left out).
    fn disc(&mut self) -> (f64, f64, f64) {
        loop {
            let (x, y) = (self.signed(), self.signed());
            let s = x * x + y * y;
            if s < 1.0 && s > 0.0 {
                return (x, y, s);
            }
        }
    }

    /// A unit quaternion uniform on S³ (Marsaglia): (x₁, x₂, x₃ k, x₄ k), k = √((1 − s₁)/s₂).
    fn sphere(&mut self) -> [f64; 4] {
        let (x1, x2, s1) = self.disc();
        let (x3, x4, s2) = self.disc();
        let k = ((1.0 - s1) / s2).sqrt();
        [x1, x2, x3 * k, x4 * k]
    }

    /// The next rotation.
    pub fn rotation(&mut self) -> Rotation {
        let q = match self.cap {
            None => self.sphere(),
            // Large bounds: most of the sphere is kept (at least 18% past A = π/2).
            Some((_, c)) if c <= std::f64::consts::FRAC_1_SQRT_2 => loop {
                let q = self.sphere();
                let q = if q[0] < 0.0 { q.map(|v| -v) } else { q };
                if q[0] >= c {
                    break q;
                }
            },
            // Small ones: the vector part v of a uniform point of the cap w ≥ cos(A/2) has the
            // density 1/w = 1/√(1 − |v|²) in the ball |v| ≤ sin(A/2): drawn uniformly in the ball
            // and kept with the probability cos(A/2)/w.
            Some((s, c)) => loop {
                let v = [self.signed(), self.signed(), self.signed()];
                let n = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
                if n >= 1.0 {
                    continue;
                }
                let v = v.map(|x| x * s);
                let w = (1.0 - n * s * s).sqrt();
                let u = (self.signed() + 1.0) / 2.0;
                if u * w < c {
                    break [w, v[0], v[1], v[2]];
                }
            },
        };
        Rotation::from_quat(q, f64::INFINITY)
            .expect("a point of the sphere")
            .rotation
    }

    /// The next turn in the plane, about z.
    pub fn planar(&mut self) -> Rotation {
        let circle = |draw: &mut Draw| {
            let (x, y, s) = draw.disc();
            let n = s.sqrt();
            (x / n, y / n)
        };
        let cs = match self.cap {
            None => {
                let (c, s) = circle(self);
                [c, s]
            }
            Some(cap) => {
                let (w, z) = match cap {
                    (_, c) if c <= std::f64::consts::FRAC_1_SQRT_2 => loop {
                        let (w, z) = circle(self);
                        if w.abs() >= c {
                            break (w.abs(), z);
                        }
                    },
                    // z = sin(θ/2) of a uniform θ within A has the density 1/w on |z| ≤ sin(A/2).
                    (s, c) => loop {
                        let z = self.signed() * s;
                        let w = (1.0 - z * z).sqrt();
                        let u = (self.signed() + 1.0) / 2.0;
                        if u * w < c {
                            break (w, z);
                        }
                    },
                };
                // The double angle: (w² − z², 2wz).
                [(w - z) * (w + z), 2.0 * w * z]
            }
        };
        Rotation::from_complex(cs, f64::INFINITY)
            .expect("a point of the circle")
            .rotation
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_seed_one_sequence_and_the_bound_holds() {
        let mut a = Draw::new(7, None);
        let mut b = Draw::new(7, None);
        for _ in 0..100 {
            assert_eq!(a.rotation(), b.rotation());
        }
        let mut c = Draw::new(8, None);
        assert_ne!(Draw::new(7, None).rotation(), c.rotation());
        for (bound, degrees) in [(0.01, false), (1.0, true), (100.0, true), (179.0, true)] {
            let max = if degrees {
                Angle::degrees(bound)
            } else {
                Angle::radians(bound)
            };
            let mut d = Draw::new(1, Some(max));
            for _ in 0..1000 {
                let angle = d.rotation().angle_to(&Rotation::identity()).0;
                assert!(
                    angle <= max.to_radians() * (1.0 + 1e-15),
                    "{bound}: {angle}"
                );
            }
        }
    }
}
