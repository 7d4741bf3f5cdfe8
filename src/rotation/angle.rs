//! Angles with their unit, and the trigonometry of the core.
//!
//! An angle keeps the unit it was given in until its sine and cosine are taken, so that an angle given in
//! degrees is reduced exactly (modulo 360°, then to a quarter turn) before it is turned into radians:
//! `90deg` gives a cosine of exactly 0 and `60deg` a sine of exactly √3/2 rounded once, where
//! `cos(fl(π/2))` would give 6.1e-17.

use std::f64::consts::{FRAC_1_SQRT_2, PI};

use super::atan::two_sum;

/// The unit an angle is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub enum AngleUnit {
    /// Radians, the default.
    #[default]
    Radians,
    /// Degrees: the half angle a quaternion needs is reduced exactly, modulo 360°, before any
    /// trigonometry.
    Degrees,
}

/// An angle as it was written: a value and its unit.
///
/// ```
/// use rot::rotation::{from_radians, Angle, AngleUnit};
/// use std::f64::consts::PI;
///
/// // Degrees are reduced exactly before they become radians: a half turn has a cosine of exactly 0
/// // at its half angle, where cos(π/2) in radians is 6.1e-17.
/// assert_eq!(Angle::degrees(180.0).half_sin_cos(), (1.0, 0.0));
/// assert_eq!(Angle::degrees(180.0).to_radians(), PI);
/// assert_eq!(from_radians(PI, AngleUnit::Degrees), 180.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Angle {
    /// The value in `unit`.
    pub value: f64,
    /// The unit of `value`.
    pub unit: AngleUnit,
}

/// π/180 as a double-double (hi + lo), so that degrees become radians with one rounding.
const PI_180: (f64, f64) = (0.017453292519943295, 2.9486522708701687e-19);
/// 180/π as a double-double.
const D180_PI: (f64, f64) = (57.29577951308232, -1.9878495670576283e-15);
/// 2π as a double-double.
pub(crate) const TAU: (f64, f64) = (std::f64::consts::TAU, 2.4492935982947064e-16);
/// The low part of π as a double-double.
const PI_LO: f64 = 1.2246467991473532e-16;
/// √3/2, correctly rounded.
const SQRT_3_2: f64 = 0.8660254037844386;

impl Angle {
    /// An angle in radians.
    pub const fn radians(value: f64) -> Angle {
        Angle {
            value,
            unit: AngleUnit::Radians,
        }
    }

    /// An angle in degrees.
    pub const fn degrees(value: f64) -> Angle {
        Angle {
            value,
            unit: AngleUnit::Degrees,
        }
    }

    /// The sine and cosine of this angle (degrees reduced exactly first).
    pub fn sin_cos(self) -> (f64, f64) {
        match self.unit {
            AngleUnit::Radians => self.value.sin_cos(),
            AngleUnit::Degrees => sin_cos_degrees(self.value),
        }
    }

    /// The sine and cosine of half this angle, as the quaternion of a turn by it needs (§3.3.2).
    pub fn half_sin_cos(self) -> (f64, f64) {
        let half = self.value * 0.5;
        match self.unit {
            AngleUnit::Radians => half.sin_cos(),
            AngleUnit::Degrees => sin_cos_degrees(half),
        }
    }

    /// The sine and cosine of half of (this angle + `tail`), where `tail` is a low-order part far
    /// below an ulp of the value, such as the rounding error of a norm.
    pub(crate) fn half_sin_cos_dd(self, tail: f64) -> (f64, f64) {
        let (s, c) = self.half_sin_cos();
        let t = Angle {
            value: tail * 0.5,
            unit: self.unit,
        }
        .to_radians();
        (t.mul_add(c, s), (-t).mul_add(s, c))
    }

    /// The value in radians (rounded once).
    pub fn to_radians(self) -> f64 {
        match self.unit {
            AngleUnit::Radians => self.value,
            AngleUnit::Degrees => mul_dd(self.value, PI_180),
        }
    }
}

/// The angle `now` (in `unit`) moved by whole turns to the nearest to `last`: the unwrapping of a
/// stream of angles (`--euler-continuity`).
pub fn unwrapped(now: f64, last: f64, unit: AngleUnit) -> f64 {
    let turn = from_radians(std::f64::consts::TAU, unit);
    let turns = ((last - now) / turn).round();
    if turns == 0.0 {
        now
    } else {
        turns.mul_add(turn, now)
    }
}

/// An angle of `radians` expressed in `unit` (rounded once).
pub fn from_radians(radians: f64, unit: AngleUnit) -> f64 {
    match unit {
        AngleUnit::Radians => radians,
        AngleUnit::Degrees => mul_dd(radians, D180_PI),
    }
}

/// The angle 2·atan2(n, w) of a turn whose quaternion has scalar part w ≥ 0 and vector part of norm
/// n > 0, in `unit`, as a double-double (hi, lo).
///
/// Past a quarter turn it is taken as π − 2·atan2(w, n), so the result is good to a quarter of an ulp
/// of π where 2·atan2(n, w) would only be good to half an ulp.
pub(crate) fn turn_angle(n: f64, w: f64, unit: AngleUnit) -> (f64, f64) {
    let (hi, lo) = if w >= n {
        (2.0 * n.atan2(w), 0.0)
    } else {
        let a = 2.0 * w.atan2(n);
        let hi = PI - a;
        let err = (PI - hi) - a;
        (hi, err + PI_LO)
    };
    match unit {
        AngleUnit::Radians => (hi, lo),
        AngleUnit::Degrees => {
            let p = hi * D180_PI.0;
            let e = hi.mul_add(D180_PI.0, -p) + (hi * D180_PI.1 + lo * D180_PI.0);
            let s = p + e;
            (s, e - (s - p))
        }
    }
}

/// x · (hi + lo), rounded once (to within a hair of correct rounding).
fn mul_dd(x: f64, (hi, lo): (f64, f64)) -> f64 {
    x.mul_add(hi, x * lo)
}

/// sin and cos of an angle in degrees, reduced exactly to [−45°, 45°] first.
fn sin_cos_degrees(x: f64) -> (f64, f64) {
    // fmod is exact, and so is each subtraction below (Sterbenz: the operands are within a factor 2).
    let mut r = x % 360.0;
    if r > 180.0 {
        r -= 360.0;
    } else if r < -180.0 {
        r += 360.0;
    }
    let quadrant = (r / 90.0).round();
    let y = r - 90.0 * quadrant;
    let (s, c) = match y.abs() {
        0.0 => (y, 1.0),
        30.0 => (0.5f64.copysign(y), SQRT_3_2),
        45.0 => (FRAC_1_SQRT_2.copysign(y), FRAC_1_SQRT_2),
        _ => mul_dd(y, PI_180).sin_cos(),
    };
    match quadrant as i32 {
        0 => (s, c),
        1 => (c, -s),
        -1 => (-c, s),
        _ => (-s, -c),
    }
}

/// x + y for two angles given as double-doubles (hi, lo), brought into [−π, π] by a whole turn where
/// needed, with one rounding for the whole.
///
/// The high parts must each lie in [−π, π]. Their sum is formed exactly (TwoSum), the whole turn is
/// taken off as a double-double, and only the result is rounded.
pub(crate) fn wrapped_sum((x, x_lo): (f64, f64), (y, y_lo): (f64, f64)) -> f64 {
    let (s, e) = two_sum(x, y);
    let err = e + (x_lo + y_lo);
    let sum = if s > PI {
        // s ∈ (π, 2π]: s − TAU.hi is exact (Sterbenz).
        (s - TAU.0) + (err - TAU.1)
    } else if s < -PI {
        (s + TAU.0) + (err + TAU.1)
    } else {
        s + err
    };
    // Next to ±π the low parts can round the sum one ulp past fl(π); ±fl(π) is the same turn to
    // within that ulp.
    sum.clamp(-PI, PI)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn degrees_at_multiples_of_thirty_are_exact() {
        assert_eq!(sin_cos_degrees(0.0), (0.0, 1.0));
        assert_eq!(sin_cos_degrees(90.0), (1.0, 0.0));
        assert_eq!(sin_cos_degrees(-90.0), (-1.0, 0.0));
        assert_eq!(sin_cos_degrees(180.0), (0.0, -1.0));
        assert_eq!(sin_cos_degrees(-180.0), (0.0, -1.0));
        assert_eq!(sin_cos_degrees(270.0), (-1.0, 0.0));
        assert_eq!(sin_cos_degrees(360.0), (0.0, 1.0));
        assert_eq!(sin_cos_degrees(720.0 + 30.0), (0.5, SQRT_3_2));
        assert_eq!(sin_cos_degrees(60.0), (SQRT_3_2, 0.5));
        assert_eq!(sin_cos_degrees(-150.0), (-0.5, -SQRT_3_2));
        assert_eq!(sin_cos_degrees(45.0), (FRAC_1_SQRT_2, FRAC_1_SQRT_2));
        assert_eq!(sin_cos_degrees(135.0), (FRAC_1_SQRT_2, -FRAC_1_SQRT_2));
    }

    #[test]
    fn degrees_agree_with_radians_elsewhere() {
        for i in -2000..2000 {
            let d = i as f64 * 0.37 + 0.001;
            let (s, c) = sin_cos_degrees(d);
            // The naive reference rounds d·π/180 at up to 720°, so it is itself off by ~1e-14.
            let (s2, c2) = d.to_radians().sin_cos();
            assert!((s - s2).abs() < 2e-14 && (c - c2).abs() < 2e-14, "{d}");
        }
    }

    #[test]
    fn conversions_round_once() {
        assert_eq!(from_radians(PI, AngleUnit::Degrees), 180.0);
        assert_eq!(from_radians(PI / 2.0, AngleUnit::Degrees), 90.0);
        assert_eq!(Angle::degrees(180.0).to_radians(), PI);
        assert_eq!(Angle::degrees(1.0).to_radians(), PI / 180.0);
    }

    #[test]
    fn wrapped_sum_stays_in_range() {
        let plain = |x: f64| (x, 0.0);
        assert_eq!(wrapped_sum(plain(1.0), plain(2.0)), 3.0);
        // fl(π) + fl(π) = 2π − TAU.lo, one whole turn too far.
        assert_eq!(wrapped_sum(plain(PI), plain(PI)), -TAU.1);
        // π as a double-double, twice, is a whole turn: 0.
        assert_eq!(wrapped_sum((PI, PI_LO), (PI, PI_LO)), 0.0);
        // The low parts count: (1 + 2⁻⁵²) + (1 + 2⁻⁵²) is the double after 2.
        let e = f64::EPSILON;
        assert_eq!(wrapped_sum((1.0, e), (1.0, e)), 2.0 + 2.0 * e);
        // Low parts that would round the sum one ulp past fl(π) stop at fl(π).
        assert_eq!(wrapped_sum((PI, 2e-16), (0.0, 2e-16)), PI);
        assert_eq!(wrapped_sum((-PI, -2e-16), (0.0, -2e-16)), -PI);
        let w = wrapped_sum(plain(3.0), plain(3.0));
        assert!((w - (6.0 - 2.0 * PI)).abs() < 1e-15 && w.abs() <= PI);
        let w = wrapped_sum(plain(-3.0), plain(-3.0));
        assert!((w - (2.0 * PI - 6.0)).abs() < 1e-15 && w.abs() <= PI);
    }
}
