//! Double-double arithmetic (about 32 significant digits), enough to measure errors of a fraction of
//! an f64 ulp. Only what the reference rotations need: + − × ÷, sqrt, sin/cos.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// hi + lo with |lo| ≤ ulp(hi)/2.
#[derive(Clone, Copy, Debug, PartialEq, PartialOrd)]
pub struct Dd {
    pub hi: f64,
    pub lo: f64,
}

pub const fn dd(hi: f64) -> Dd {
    Dd { hi, lo: 0.0 }
}

pub const PI: Dd = Dd {
    hi: std::f64::consts::PI,
    lo: 1.2246467991473532e-16,
};
pub const FRAC_PI_2: Dd = Dd {
    hi: std::f64::consts::FRAC_PI_2,
    lo: 6.123233995736766e-17,
};

fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bb = s - a;
    (s, (a - (s - bb)) + (b - bb))
}

fn quick_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

impl Add for Dd {
    type Output = Dd;
    fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        let (t, f) = two_sum(self.lo, o.lo);
        let r = quick_two_sum(s, e + t);
        quick_two_sum(r.hi, r.lo + f)
    }
}

impl Neg for Dd {
    type Output = Dd;
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Sub for Dd {
    type Output = Dd;
    fn sub(self, o: Dd) -> Dd {
        self + (-o)
    }
}

impl Mul for Dd {
    type Output = Dd;
    fn mul(self, o: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, o.hi);
        quick_two_sum(p, e + (self.hi * o.lo + self.lo * o.hi))
    }
}

impl Mul<f64> for Dd {
    type Output = Dd;
    fn mul(self, o: f64) -> Dd {
        self * dd(o)
    }
}

impl Div for Dd {
    type Output = Dd;
    fn div(self, o: Dd) -> Dd {
        let q1 = self.hi / o.hi;
        let r = self - o * q1;
        let q2 = r.hi / o.hi;
        let r = r - o * q2;
        let q3 = r.hi / o.hi;
        quick_two_sum(q1, q2) + dd(q3)
    }
}

impl Dd {
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return dd(0.0);
        }
        let s = self.hi.sqrt();
        let r = self - dd(s) * dd(s);
        dd(s) + dd(r.hi / (2.0 * s))
    }

    pub fn abs(self) -> Dd {
        if self.hi < 0.0 {
            -self
        } else {
            self
        }
    }

    pub fn to_f64(self) -> f64 {
        self.hi + self.lo
    }

    /// (sin x, cos x) for |x| up to a few turns.
    pub fn sin_cos(self) -> (Dd, Dd) {
        let k = (self.hi / FRAC_PI_2.hi).round();
        let r = self - FRAC_PI_2 * k;
        let r2 = r * r;
        // Taylor series; |r| ≤ π/4 + ε, so 15 terms of each reach 1e-34.
        let (mut s, mut c) = (dd(0.0), dd(0.0));
        let mut term_s = r;
        let mut term_c = dd(1.0);
        for n in 0..16 {
            s = s + term_s;
            c = c + term_c;
            let (a, b) = ((2 * n + 2) as f64, (2 * n + 3) as f64);
            term_s = -(term_s * r2) / dd(a * b);
            term_c = -(term_c * r2) / dd((2 * n + 1) as f64 * a);
        }
        match (k as i64).rem_euclid(4) {
            0 => (s, c),
            1 => (c, -s),
            2 => (-s, -c),
            _ => (-c, s),
        }
    }
}

pub fn sum(values: &[Dd]) -> Dd {
    values.iter().fold(dd(0.0), |a, &b| a + b)
}
