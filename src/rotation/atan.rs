//! atan2 as a double-double, for the angles of the core.
//!
//! The Euler extraction sums and subtracts two atan2 per rotation (the half sum and half difference of
//! the outer angles). glibc's atan2 is a call that returns only the rounded angle; [`atan2_ddn`]
//! computes both at once in two SIMD lanes, without branches, and returns each as hi + lo with an error
//! below 2⁻⁵⁶ absolute (2⁻⁵⁷·³ measured against mpmath) and below 2⁻⁶⁰ relative for angles under 1/32,
//! so that their sum is rounded once and a small angle keeps its relative precision.
//!
//! Method: with t = min/max of |x|, |y| in [0, 1] (and its remainder t_lo, exact by Dekker's product),
//! take the nearest c = k/16, so atan(t) = atan(c) + atan(u) with u = (t − c)/(1 + t·c), |u| ≤ 1/32; atan(c) is a
//! table of double-doubles and atan(u) a Taylor polynomial to u¹¹ (truncation below 2⁻⁶⁸); the octant
//! then places the angle as B ± atan(t) with B ∈ {0, π/2, π} as double-doubles.

/// atan(k/16) for k = 0..=16 as double-doubles (hi, lo), from mpmath at 200 bits.
const ATAN_K16: [(f64, f64); 17] = [
    (0.0, 0.0),
    (0.06241880999595735, -1.5490756308295046e-18),
    (0.12435499454676144, -3.1253241424539383e-18),
    (0.18534794999569476, 4.180692268843079e-18),
    (0.24497866312686414, 1.0698755618734451e-17),
    (0.3028848683749714, -1.1010827903001369e-17),
    (0.35877067027057225, -2.4623815582638635e-17),
    (0.4124104415973873, -1.587652227770689e-17),
    (0.4636476090008061, 2.2698777452961687e-17),
    (0.5123894603107377, -2.5462781472855804e-17),
    (0.5585993153435624, -5.4556305485916264e-18),
    (0.6022873461349642, 2.950430737228402e-17),
    (0.6435011087932844, 1.5834785051444286e-17),
    (0.6823165548747481, 6.943223671560008e-18),
    (0.7188299996216245, -2.1478388444456983e-17),
    (0.7531512809621944, -2.4256934659182068e-17),
    (std::f64::consts::FRAC_PI_4, 3.061616997868383e-17),
];
/// π/2 as a double-double.
const FRAC_PI_2_DD: (f64, f64) = (std::f64::consts::FRAC_PI_2, 6.123233995736766e-17);
/// π as a double-double.
const PI_DD: (f64, f64) = (std::f64::consts::PI, 1.2246467991473532e-16);
/// The base angle B of each octant, indexed by 2·(|y| > |x|) + (x < 0).
const OCTANT_BASE: [(f64, f64); 4] = [(0.0, 0.0), PI_DD, FRAC_PI_2_DD, FRAC_PI_2_DD];

/// 1.5·2⁵², which rounds a number in [0, 2⁵¹) to an integer held in the low bits of the sum.
const ROUNDER: f64 = 6_755_399_441_055_744.0;
/// 2⁹⁰⁰ and 2⁻⁹⁰⁰.
const HUGE_SCALE: f64 = f64::from_bits((1023 + 900) << 52);
const TINY_SCALE: f64 = f64::from_bits((1023 - 900) << 52);

/// a + b as (s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth's TwoSum).
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bp = s - a;
    (s, (a - (s - bp)) + (b - bp))
}

/// a·b as (p, e) with p = fl(a·b) and p + e = a·b exactly (Dekker's product with Veltkamp's split;
/// |a|, |b| below 2⁹⁹⁵). In the hot path this beats `mul_add`, which is a call on baseline x86-64 and
/// makes every live register spill.
#[inline(always)]
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let split = |x: f64| {
        let c = 134_217_729.0 * x; // 2²⁷ + 1
        let hi = c - (c - x);
        (hi, x - hi)
    };
    let ((ah, al), (bh, bl)) = (split(a), split(b));
    let p = a * b;
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// atan2(y, x) ∈ [−π, π] as a double-double: hi = fl(hi + lo), within a hair of atan2 correctly rounded
/// (and exactly [`f64::atan2`] at signed zeros, infinities and NaN).
// (Always inlined: called out of line, in the rare lanes of `atan2_ddn` and for the plane, it
// costs the Euler extraction its packing into SIMD registers, 25% more instructions.)
#[inline(always)]
pub(crate) fn atan2_dd(y: f64, x: f64) -> (f64, f64) {
    let (ax, ay) = (x.abs(), y.abs());
    if !(ax < f64::INFINITY && ay < f64::INFINITY) || (ax == 0.0 && ay == 0.0) {
        // NaN, infinities and (±0, ±0): exactly as std has them.
        return (y.atan2(x), 0.0);
    }
    // 1/max(|x|, |y|) must be a normal number: scale (exactly) near the ends of the range.
    let m = ax.max(ay);
    let scale = if m < TINY_SCALE {
        HUGE_SCALE
    } else if m > HUGE_SCALE {
        TINY_SCALE
    } else {
        1.0
    };
    let [angle] = lanes([y * scale], [x * scale]);
    angle
}

/// N atan2 at once, as [`atan2_dd`] gives them, computed lane by lane so that the compiler packs the
/// lanes into SIMD registers: a pair costs little more than one call of glibc's atan2 (measured: 22 ns
/// for the pair against 42 ns for two glibc calls). Where a lane is special (NaN, infinities, zeros,
/// magnitudes near the ends of the range) every lane takes [`atan2_dd`].
#[inline(always)]
pub(crate) fn atan2_ddn<const N: usize>(y: [f64; N], x: [f64; N]) -> [(f64, f64); N] {
    let plain = |i: usize| {
        let m = x[i].abs().max(y[i].abs());
        (TINY_SCALE..=HUGE_SCALE).contains(&m)
    };
    if (0..N).all(plain) {
        lanes(y, x)
    } else {
        std::array::from_fn(|i| atan2_dd(y[i], x[i]))
    }
}

/// The method of the module notes, lane by lane, for finite (y, x) with max(|x|, |y|) in
/// [2⁻⁹⁰⁰, 2⁹⁰⁰]. The octant is chosen without branches: random signs would defeat the branch
/// predictor.
#[inline(always)]
fn lanes<const N: usize>(y: [f64; N], x: [f64; N]) -> [(f64, f64); N] {
    let lane = |f: &dyn Fn(usize) -> f64| -> [f64; N] { std::array::from_fn(f) };
    let ax = lane(&|i| x[i].abs());
    let ay = lane(&|i| y[i].abs());
    let n = lane(&|i| ax[i].min(ay[i]));
    let d = lane(&|i| ax[i].max(ay[i]));
    let inv = lane(&|i| 1.0 / d[i]);
    let t = lane(&|i| n[i] * inv[i]);
    // t + t_lo = n/d to about 2⁻¹⁰⁵ relative: the remainder n − t·d is exact (n − p by Sterbenz).
    let pe: [(f64, f64); N] = std::array::from_fn(|i| two_prod(t[i], d[i]));
    let t_lo = lane(&|i| ((n[i] - pe[i].0) - pe[i].1) * inv[i]);
    // k = round(16·t) ∈ 0..=16 without a float-to-integer conversion: adding 1.5·2⁵² leaves the rounded
    // value in the low bits.
    let k = t.map(|t| ((t * 16.0 + ROUNDER).to_bits() & 31).min(16) as usize);
    let c = lane(&|i| k[i] as f64 * 0.0625);
    // t − c is exact (Sterbenz: c/2 ≤ t ≤ 2c, or c = 0), and 1 + t·c = 1 exactly for k = 0.
    let r = lane(&|i| 1.0 / (1.0 + t[i] * c[i]));
    let u = lane(&|i| (t[i] - c[i]) * r[i]);
    // d atan(u)/dt = 1/(1 + t²) ≈ r, so t_lo moves atan(u) by t_lo·r (to 1/32 of itself).
    let u_lo = lane(&|i| t_lo[i] * r[i]);
    let z = lane(&|i| u[i] * u[i]);
    let z2 = lane(&|i| z[i] * z[i]);
    // −z/3 + z²/5 − z³/7 + z⁴/9 − z⁵/11, in Estrin's scheme (a short dependency chain).
    let poly = lane(&|i| {
        z[i] * ((-1.0 / 3.0 + z[i] * (1.0 / 5.0))
            + z2[i] * ((-1.0 / 7.0 + z[i] * (1.0 / 9.0)) + z2[i] * (-1.0 / 11.0)))
    });
    // atan(t) = a_hi + u + (a_lo + u·poly + u_lo), placed by the octant as B + s·atan(t): B = 0 and
    // s = +1 for |y| ≤ x; B = π/2, s = −1 for |y| > |x|, x ≥ 0; B = π, s = −1 for |y| ≤ −x; and
    // B = π/2, s = +1 for |y| > |x|, x < 0. Then the sign of y is the sign of the angle.
    std::array::from_fn(|i| {
        let (a_hi, a_lo) = ATAN_K16[k[i]];
        let (swap, x_negative) = (ay[i] > ax[i], x[i].is_sign_negative());
        let (b_hi, b_lo) = OCTANT_BASE[2 * swap as usize + x_negative as usize];
        let s = f64::from_bits(1.0f64.to_bits() | (((swap ^ x_negative) as u64) << 63));
        let (h1, e1) = two_sum(b_hi, s * a_hi);
        let (hi, e2) = two_sum(h1, s * u[i]);
        let (hi, lo) = two_sum(
            hi,
            b_lo + (e1 + e2) + s * (a_lo + (u[i] * poly[i] + u_lo[i])),
        );
        let sign = 1.0f64.copysign(y[i]);
        (sign * hi, sign * lo)
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The error of hi + lo against std's atan2 (glibc's is within about half an ulp), in ulps of the
    /// angle; `lo` is folded in first.
    fn ulps(y: f64, x: f64) -> f64 {
        let (hi, lo) = atan2_dd(y, x);
        let ours = hi + lo;
        let std = y.atan2(x);
        if ours == std {
            return 0.0;
        }
        let ulp = f64::from_bits(std.abs().to_bits() + 1) - std.abs();
        (ours - std).abs() / ulp
    }

    #[test]
    fn special_values_are_std_s() {
        let specials = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            -f64::INFINITY,
            5e-324,
            -5e-324,
        ];
        for y in specials {
            for x in specials {
                let (hi, _) = atan2_dd(y, x);
                let want = y.atan2(x);
                assert_eq!(hi.to_bits(), want.to_bits(), "atan2({y}, {x})");
            }
        }
        assert!(atan2_dd(f64::NAN, 1.0).0.is_nan());
        assert!(atan2_dd(1.0, f64::NAN).0.is_nan());
    }

    #[test]
    fn two_lanes_are_two_scalar_calls() {
        for line in include_str!("../../tests/fixtures/atan2.txt")
            .lines()
            .step_by(7)
        {
            let v: Vec<f64> = line.split(' ').map(|f| f.parse().unwrap()).collect();
            for (y, x) in [(v[0], v[1]), (v[1], v[0])] {
                let pair = atan2_ddn([y, -y], [x, 0.5]);
                assert_eq!(pair, [atan2_dd(y, x), atan2_dd(-y, 0.5)], "{y} {x}");
            }
        }
        let specials = [
            (0.0, 0.0),
            (1.0, f64::INFINITY),
            (1e-310, 1e-320),
            (1e300, -1e305),
        ];
        for (y, x) in specials {
            let pair = atan2_ddn([y, 1.0], [x, 1.0]);
            assert_eq!(pair[0].0.to_bits(), atan2_dd(y, x).0.to_bits());
        }
    }

    #[test]
    fn exact_octants() {
        assert_eq!(atan2_dd(1.0, 1.0).0, std::f64::consts::FRAC_PI_4);
        assert_eq!(atan2_dd(1.0, 0.0).0, std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2_dd(0.0, -1.0), PI_DD);
        assert_eq!(atan2_dd(-0.0, -1.0), (-PI_DD.0, -PI_DD.1));
    }

    /// The mpmath references of tests/fixtures/atan2.txt (make_atan2.py): hi + lo within 2⁻⁵⁶ of
    /// atan2 absolutely, and within 2⁻⁶⁰ relatively for angles below 0.03 (where atan(t) is atan(u)).
    #[test]
    fn matches_mpmath_references() {
        let (mut worst_abs, mut worst_rel) = (0.0f64, 0.0f64);
        for line in include_str!("../../tests/fixtures/atan2.txt").lines() {
            let v: Vec<f64> = line.split(' ').map(|f| f.parse().unwrap()).collect();
            let (hi, lo) = atan2_dd(v[0], v[1]);
            assert_eq!(hi, hi + lo, "{line}: not normalised");
            let err = ((hi - v[2]) + (lo - v[3])).abs();
            worst_abs = worst_abs.max(err);
            if v[2].abs() < 0.03 && v[2] != 0.0 {
                worst_rel = worst_rel.max(err / v[2].abs());
            }
        }
        let (abs_bits, rel_bits) = (-worst_abs.log2(), -worst_rel.log2());
        assert!(abs_bits >= 56.0, "worst absolute error 2^-{abs_bits}");
        assert!(rel_bits >= 60.0, "worst relative error 2^-{rel_bits}");
        eprintln!("worst absolute 2^-{abs_bits:.1}, relative 2^-{rel_bits:.1}");
    }

    #[test]
    fn small_angles_keep_relative_precision() {
        for e in 1..300 {
            let y = 1.2345 * 10f64.powi(-e);
            let (hi, lo) = atan2_dd(y, 1.0);
            // atan(y) = y to below half an ulp of y for y < 1e-8.
            if e > 8 {
                assert_eq!(hi + lo, y, "atan2({y}, 1)");
            }
            assert!(ulps(y, 1.0) <= 1.0);
        }
    }
}
