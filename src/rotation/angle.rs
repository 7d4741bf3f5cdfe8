//! Angles with their unit, and the trigonometry of the core.
//!
//! An angle keeps the unit it was given in until its sine and cosine are taken, so that an angle given in
//! degrees is reduced exactly (modulo 360°, then to a quarter turn) before it is turned into radians:
//! `90deg` gives a cosine of exactly 0 and `60deg` a sine of exactly √3/2 rounded once, where
//! `cos(fl(π/2))` would give 6.1e-17.

use std::f64::consts::PI;

use super::dd::{fused, sin_cos_reduced, Dd};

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
/// π/2 as a double-double.
const FRAC_PI_2_DD: Dd = Dd::new(std::f64::consts::FRAC_PI_2, 6.123233995736766e-17);
/// √3/2 and √½ as double-doubles.
const SQRT_3_2: Dd = Dd::new(0.8660254037844386, 5.0175421109034514e-17);
const FRAC_1_SQRT_2: Dd = Dd::new(std::f64::consts::FRAC_1_SQRT_2, -4.833646656726457e-17);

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

    /// The sine and cosine of this angle (degrees reduced exactly first), each rounded once.
    pub fn sin_cos(self) -> (f64, f64) {
        let (s, c) = self.sin_cos_dd();
        (s.value(), c.value())
    }

    /// The sine and cosine of half this angle, as the quaternion of a turn by it needs (§3.3.2),
    /// each rounded once.
    pub fn half_sin_cos(self) -> (f64, f64) {
        let (s, c) = self.half_sin_cos_dd();
        (s.value(), c.value())
    }

    /// The sine and cosine of this angle as double-doubles.
    pub(crate) fn sin_cos_dd(self) -> (Dd, Dd) {
        fused(
            #[inline(always)]
            || match self.unit {
                AngleUnit::Radians => sin_cos_radians(Dd::of(self.value)),
                AngleUnit::Degrees => sin_cos_degrees(self.value),
            },
        )
    }

    /// The sine and cosine of half this angle as double-doubles (halving is exact).
    pub(crate) fn half_sin_cos_dd(self) -> (Dd, Dd) {
        Angle {
            value: self.value * 0.5,
            unit: self.unit,
        }
        .sin_cos_dd()
    }

    /// The sine and cosine of half of (this angle + `tail`), where `tail` is a low-order part far
    /// below an ulp of the value, such as the rounding error of a norm, as double-doubles.
    pub(crate) fn half_sin_cos_with(self, tail: f64) -> (Dd, Dd) {
        match self.unit {
            AngleUnit::Radians => fused(
                #[inline(always)]
                || sin_cos_radians(Dd::sum(self.value * 0.5, tail * 0.5)),
            ),
            AngleUnit::Degrees => {
                let (s, c) = self.half_sin_cos_dd();
                if self.value.abs() > 1e6 {
                    // Past a million degrees the tail is no low-order part of a turn.
                    return (s, c);
                }
                // The tail turns (c, s) by t = tail/2 in radians: to first order, far below 2⁻¹⁰⁰.
                let t = mul_dd(tail * 0.5, PI_180);
                (s + c * t, c - s * t)
            }
        }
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
    fused(
        #[inline(always)]
        || from_radians_dd(Dd::of(radians), unit),
    )
}

/// An angle of `radians` (a double-double) expressed in `unit`, rounded once.
#[inline(always)]
pub(crate) fn from_radians_dd(radians: Dd, unit: AngleUnit) -> f64 {
    in_unit(radians, unit).value()
}

/// An angle of `radians` expressed in `unit`, as a double-double.
#[inline(always)]
pub(crate) fn in_unit(radians: Dd, unit: AngleUnit) -> Dd {
    match unit {
        AngleUnit::Radians => radians,
        AngleUnit::Degrees => radians * Dd::new(D180_PI.0, D180_PI.1),
    }
}

/// x · (hi + lo), rounded once (to within a hair of correct rounding).
fn mul_dd(x: f64, (hi, lo): (f64, f64)) -> f64 {
    x.mul_add(hi, x * lo)
}

/// sin and cos of an angle in radians, as double-doubles: reduced by the nearest multiple n of π/2
/// (taken off in double-double, good to n·2⁻¹⁰⁶), then [`sin_cos_reduced`]. Past 2²⁰ quarter turns,
/// where the reduction would lose digits, the double `sin_cos` of the rounded value.
#[inline(always)]
fn sin_cos_radians(x: Dd) -> (Dd, Dd) {
    let n = (x.hi / std::f64::consts::FRAC_PI_2).round();
    if n.abs() > 1_048_576.0 || !x.hi.is_finite() {
        let (s, c) = x.value().sin_cos();
        return (Dd::of(s), Dd::of(c));
    }
    let r = x - FRAC_PI_2_DD * n;
    quadrant(sin_cos_reduced(r), n)
}

/// (sin, cos) of y turned by `n` quarter turns (n an integer).
fn quadrant((s, c): (Dd, Dd), n: f64) -> (Dd, Dd) {
    match n.rem_euclid(4.0) as i32 {
        0 => (s, c),
        1 => (c, -s),
        2 => (-s, -c),
        _ => (-c, s),
    }
}

/// sin and cos of an angle in degrees, reduced exactly to [−45°, 45°] first, as double-doubles.
#[inline(always)]
fn sin_cos_degrees(x: f64) -> (Dd, Dd) {
    // fmod is exact, and so is each subtraction below (Sterbenz: the operands are within a factor 2).
    let mut r = x % 360.0;
    if r > 180.0 {
        r -= 360.0;
    } else if r < -180.0 {
        r += 360.0;
    }
    let n = (r / 90.0).round();
    let y = r - 90.0 * n;
    let sign = |v: Dd| if y < 0.0 { -v } else { v };
    let (s, c) = match y.abs() {
        0.0 => (Dd::of(y), Dd::of(1.0)),
        30.0 => (sign(Dd::of(0.5)), SQRT_3_2),
        45.0 => (sign(FRAC_1_SQRT_2), FRAC_1_SQRT_2),
        _ => sin_cos_reduced(Dd::product(y, PI_180.0) + Dd::of(y * PI_180.1)),
    };
    quadrant((s, c), n)
}

/// x + y for two angles given as double-doubles, brought into [−π, π] by a whole turn where needed,
/// as a double-double (the caller rounds it once, in its unit).
///
/// The high parts must each lie in [−π, π]. The sum is compared with π as a double-double, so that
/// a sum past π by its low parts alone is wrapped too.
pub(crate) fn wrapped_sum(x: Dd, y: Dd) -> Dd {
    let sum = x + y;
    let tau = Dd::new(TAU.0, TAU.1);
    let past = |s: Dd| s.hi > PI || (s.hi == PI && s.lo > PI_LO);
    if past(sum) {
        sum - tau
    } else if past(-sum) {
        sum + tau
    } else {
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// sin_cos_degrees rounded to doubles.
    fn degrees(x: f64) -> (f64, f64) {
        let (s, c) = sin_cos_degrees(x);
        (s.value(), c.value())
    }

    #[test]
    fn degrees_at_multiples_of_thirty_are_exact() {
        let (h, r3) = (FRAC_1_SQRT_2.hi, SQRT_3_2.hi);
        assert_eq!(degrees(0.0), (0.0, 1.0));
        assert_eq!(degrees(90.0), (1.0, 0.0));
        assert_eq!(degrees(-90.0), (-1.0, 0.0));
        assert_eq!(degrees(180.0), (0.0, -1.0));
        assert_eq!(degrees(-180.0), (0.0, -1.0));
        assert_eq!(degrees(270.0), (-1.0, 0.0));
        assert_eq!(degrees(360.0), (0.0, 1.0));
        assert_eq!(degrees(720.0 + 30.0), (0.5, r3));
        assert_eq!(degrees(60.0), (r3, 0.5));
        assert_eq!(degrees(-150.0), (-0.5, -r3));
        assert_eq!(degrees(45.0), (h, h));
        assert_eq!(degrees(135.0), (h, -h));
        // The low parts of the exact values are kept.
        assert_eq!(sin_cos_degrees(-30.0).1, SQRT_3_2);
        assert_eq!(sin_cos_degrees(-135.0).0, -FRAC_1_SQRT_2);
    }

    #[test]
    fn degrees_agree_with_radians_elsewhere() {
        for i in -2000..2000 {
            let d = i as f64 * 0.37 + 0.001;
            let (s, c) = degrees(d);
            // The naive reference rounds d·π/180 at up to 720°, so it is itself off by ~1e-14.
            let (s2, c2) = d.to_radians().sin_cos();
            assert!((s - s2).abs() < 2e-14 && (c - c2).abs() < 2e-14, "{d}");
        }
    }

    /// The mpmath references of tests/fixtures/sin_cos.txt (make_sin_cos.py): radians and degrees,
    /// within 2⁻⁷² of sin and cos absolutely.
    #[test]
    fn sin_cos_match_mpmath_references() {
        let mut worst = 0.0f64;
        for line in include_str!("../../tests/fixtures/sin_cos.txt").lines() {
            let v: Vec<&str> = line.split(' ').collect();
            let x: f64 = v[1].parse().unwrap();
            let r: Vec<f64> = v[2..].iter().map(|f| f.parse().unwrap()).collect();
            let angle = match v[0] {
                "rad" => Angle::radians(x),
                _ => Angle::degrees(x),
            };
            let (s, c) = angle.sin_cos_dd();
            for (got, (hi, lo)) in [(s, (r[0], r[1])), (c, (r[2], r[3]))] {
                assert_eq!(got.hi, got.hi + got.lo, "{line}: not normalised");
                worst = worst.max(((got.hi - hi) + (got.lo - lo)).abs());
            }
        }
        let bits = -worst.log2();
        assert!(bits >= 72.0, "worst absolute error 2^-{bits}");
        eprintln!("worst absolute error 2^-{bits:.1}");
    }

    #[test]
    fn conversions_round_once() {
        assert_eq!(from_radians(PI, AngleUnit::Degrees), 180.0);
        assert_eq!(from_radians(PI / 2.0, AngleUnit::Degrees), 90.0);
        assert_eq!(Angle::degrees(180.0).to_radians(), PI);
        assert_eq!(Angle::degrees(1.0).to_radians(), PI / 180.0);
        // A double-double angle is rounded once, in degrees.
        let pi = Dd::new(PI, PI_LO);
        assert_eq!(from_radians_dd(pi, AngleUnit::Degrees), 180.0);
        assert_eq!(
            from_radians_dd(pi.div(Dd::of(6.0)), AngleUnit::Degrees),
            30.0
        );
    }

    #[test]
    fn wrapped_sum_stays_in_range() {
        let sum = |x: (f64, f64), y: (f64, f64)| {
            let s = wrapped_sum(Dd::new(x.0, x.1), Dd::new(y.0, y.1));
            s.value()
        };
        let plain = |x: f64| (x, 0.0);
        assert_eq!(sum(plain(1.0), plain(2.0)), 3.0);
        // fl(π) + fl(π) = 2π − TAU.lo, one whole turn too far.
        assert_eq!(sum(plain(PI), plain(PI)), -TAU.1);
        // π as a double-double, twice, is a whole turn: 0.
        assert_eq!(sum((PI, PI_LO), (PI, PI_LO)), 0.0);
        // The low parts count: (1 + 2⁻⁵²) + (1 + 2⁻⁵²) is the double after 2.
        let e = f64::EPSILON;
        assert_eq!(sum((1.0, e), (1.0, e)), 2.0 + 2.0 * e);
        // A sum past π by its low parts alone is wrapped, to just past −π, which rounds to −fl(π).
        assert_eq!(sum((PI, 2e-16), (0.0, 2e-16)), -PI);
        assert_eq!(sum((-PI, -2e-16), (0.0, -2e-16)), PI);
        let w = sum(plain(3.0), plain(3.0));
        assert!((w - (6.0 - 2.0 * PI)).abs() < 1e-15 && w.abs() <= PI);
        let w = sum(plain(-3.0), plain(-3.0));
        assert!((w - (2.0 * PI - 6.0)).abs() < 1e-15 && w.abs() <= PI);
    }
}
