//! atan2 as a double-double, for the angles of the core.
//!
//! The Euler extraction takes three atan2 per rotation (the half sum and half difference of the outer
//! angles, and the middle angle), of double-double arguments, and carries the angles on as
//! double-doubles, so that each angle written is rounded once. glibc's atan2 is a call that returns only
//! the rounded angle; [`atan2_n`] computes all at once in SIMD lanes, without branches, and returns each
//! as hi + lo with an error below 2⁻⁷³ absolute, and 2⁻⁶⁶·⁵ relative for angles under 1/128 (measured
//! against mpmath), so that a small angle keeps its relative precision.
//!
//! Method: with t = min/max of |x|, |y| in [0, 1] (and its remainder t_lo, exact by the fma product),
//! take the nearest c = k/64, so atan(t) = atan(c) + atan(u) with u = (t − c)/(1 + t·c), |u| ≤ 1/128,
//! u's own rounding error recovered from the exact remainder; atan(c) is a table of double-doubles and
//! atan(u) a Taylor polynomial to u¹¹ (truncation below 2⁻⁹⁴); the octant then places the angle as
//! B ± atan(t) with B ∈ {0, π/2, π} as double-doubles, and the low parts of the arguments turn it by
//! their first-order term.

/// atan(k/64) for k = 0..=64 as double-doubles (hi, lo), from mpmath at 60 digits
/// (tests/fixtures/make_atan2.py --table).
const ATAN_K64: [(f64, f64); 65] = [
    (0.0, 0.0),
    (0.015623728620476831, -4.913600136566304e-19),
    (0.031239833430268277, -1.188442711587748e-18),
    (0.046840712915969654, -1.655677442254952e-19),
    (0.06241880999595735, -1.5490756308295046e-18),
    (0.0779666338315423, 5.804551873143357e-18),
    (0.09347678115858947, -6.2844725995420954e-18),
    (0.10894195698986579, 6.8267122072409585e-18),
    (0.12435499454676144, -3.1253241424539383e-18),
    (0.13970887428916365, -2.9579864247315813e-18),
    (0.15499674192394097, 9.585415594114324e-18),
    (0.1702119252854744, -3.541164079802125e-18),
    (0.18534794999569476, 4.180692268843079e-18),
    (0.2003985538258785, 3.1399542871844493e-18),
    (0.21535769969773805, 4.738160130078733e-19),
    (0.23021958727684372, 1.2313404529142703e-17),
    (0.24497866312686414, 1.0698755618734451e-17),
    (0.2596296294082575, 1.9238754924615304e-17),
    (0.2741674511196588, 8.261353575163773e-18),
    (0.2885873618940774, -1.428369957377257e-17),
    (0.3028848683749714, -1.1010827903001369e-17),
    (0.31705575320914703, -1.893928924292642e-17),
    (0.3310960767041321, -7.952610375793799e-18),
    (0.34500217720710513, -2.2938804755578304e-17),
    (0.35877067027057225, -2.4623815582638635e-17),
    (0.3723984466767542, 1.9612311504845653e-17),
    (0.38588266939807375, 2.378822732491941e-17),
    (0.39922076957525254, 2.246598105617042e-17),
    (0.4124104415973873, -1.587652227770689e-17),
    (0.42544963737004227, 2.3315530741892885e-17),
    (0.43833655985795783, -2.494277030626541e-17),
    (0.4510696559885235, -2.2703795229420475e-17),
    (0.4636476090008061, 2.2698777452961687e-17),
    (0.4760693303227612, 1.4654487332256713e-17),
    (0.48833395105640554, -1.1373236189329585e-17),
    (0.5004408131472942, -4.7181675085518756e-17),
    (0.5123894603107377, -2.5462781472855804e-17),
    (0.5241796287829132, 5.520094119641666e-18),
    (0.5358112379604637, -4.0637956834825575e-18),
    (0.5472843809874369, 4.923709671396255e-17),
    (0.5585993153435624, -5.4556305485916264e-18),
    (0.5697564534829784, 1.2255062085054184e-17),
    (0.5807563535676704, -1.441464378193067e-17),
    (0.5915997103351114, 4.920495453686772e-17),
    (0.6022873461349642, 2.950430737228402e-17),
    (0.6128202021652414, -3.1552061848586226e-17),
    (0.6231993299340659, 2.672403885140095e-17),
    (0.6334258829691446, -2.7290767436015276e-17),
    (0.6435011087932844, 1.5834785051444286e-17),
    (0.6534263411807619, 3.5800634857340095e-17),
    (0.6632029927060933, -3.076054864429649e-17),
    (0.6728325475937632, -1.899315009714705e-17),
    (0.6823165548747481, 6.943223671560008e-18),
    (0.6916566218531999, -8.117151192285796e-18),
    (0.7008544078844502, -1.987626234335816e-17),
    (0.7099116184635249, -4.597166450584887e-17),
    (0.7188299996216245, -2.1478388444456983e-17),
    (0.7276113326265107, 2.569325697391839e-18),
    (0.7362574289814281, 3.473937648299457e-17),
    (0.7447701257160751, 3.708315849135547e-17),
    (0.7531512809621944, -2.4256934659182068e-17),
    (0.7614027698055784, 9.850030332752822e-18),
    (0.7695264804056583, -3.704991905602721e-17),
    (0.7775243103733478, -2.6676490951944502e-17),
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

use super::dd::{two_prod, two_sum, Dd};

/// atan2(y, x) ∈ [−π, π] as a double-double: hi = fl(hi + lo), within a hair of atan2 correctly rounded
/// (and exactly [`f64::atan2`] at signed zeros, infinities and NaN).
#[cfg(test)]
#[inline(always)]
pub(crate) fn atan2_dd(y: f64, x: f64) -> (f64, f64) {
    super::dd::fused(
        #[inline(always)]
        || atan2_of(Dd::of(y), Dd::of(x)).pair(),
    )
}

/// atan2(y, x) of two double-doubles, as [`atan2_dd`] (the low parts move the angle by their
/// first-order term, which is all that is left above 2⁻¹⁰⁶).
// (Always inlined: called out of line, in the rare lanes of `atan2_n` and for the plane, it
// costs the Euler extraction its packing into SIMD registers, 25% more instructions.)
#[inline(always)]
pub(crate) fn atan2_of(y: Dd, x: Dd) -> Dd {
    let (ax, ay) = (x.hi.abs(), y.hi.abs());
    if !(ax < f64::INFINITY && ay < f64::INFINITY) || (ax == 0.0 && ay == 0.0) {
        // NaN, infinities and (±0, ±0): exactly as std has them.
        return Dd::of(y.hi.atan2(x.hi));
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
    let [angle] = lanes([y.scaled(scale)], [x.scaled(scale)]);
    angle
}

/// N atan2 at once, as [`atan2_of`] gives them, computed lane by lane so that the compiler packs the
/// lanes into SIMD registers: a pair costs little more than one call of glibc's atan2 (measured: 22 ns
/// for the pair against 42 ns for two glibc calls). Where a lane is special (NaN, infinities, zeros,
/// magnitudes near the ends of the range) every lane takes [`atan2_of`].
#[inline(always)]
pub(crate) fn atan2_n<const N: usize>(y: [Dd; N], x: [Dd; N]) -> [Dd; N] {
    let plain = |i: usize| {
        let m = x[i].hi.abs().max(y[i].hi.abs());
        (TINY_SCALE..=HUGE_SCALE).contains(&m)
    };
    if (0..N).all(plain) {
        lanes(y, x)
    } else {
        each(|i| atan2_of(y[i], x[i]))
    }
}

/// The method of the module notes, lane by lane, for finite (y, x) with max(|x|, |y|) in
/// [2⁻⁹⁰⁰, 2⁹⁰⁰]. The octant is chosen without branches: random signs would defeat the branch
/// predictor.
#[inline(always)]
fn lanes<const N: usize>(yy: [Dd; N], xx: [Dd; N]) -> [Dd; N] {
    let (x, y): ([f64; N], [f64; N]) = (each(|i| xx[i].hi), each(|i| yy[i].hi));
    let ax: [f64; N] = each(|i| x[i].abs());
    let ay: [f64; N] = each(|i| y[i].abs());
    let n: [f64; N] = each(|i| ax[i].min(ay[i]));
    let d: [f64; N] = each(|i| ax[i].max(ay[i]));
    let inv: [f64; N] = each(|i| 1.0 / d[i]);
    let t: [f64; N] = each(|i| n[i] * inv[i]);
    // t + t_lo = n/d to about 2⁻¹⁰⁵ relative: the remainder n − t·d is exact (n − p by Sterbenz).
    let pe: [(f64, f64); N] = each(|i| two_prod(t[i], d[i]));
    let t_lo: [f64; N] = each(|i| ((n[i] - pe[i].0) - pe[i].1) * inv[i]);
    // k = round(64·t) ∈ 0..=64 without a float-to-integer conversion: adding 1.5·2⁵² leaves the rounded
    // value in the low bits.
    let k: [usize; N] = each(|i| ((t[i] * 64.0 + ROUNDER).to_bits() & 127).min(64) as usize);
    let c: [f64; N] = each(|i| k[i] as f64 * (1.0 / 64.0));
    // u = (t − c)/(1 + t·c): t − c is exact (Sterbenz: c/2 ≤ t ≤ 2c, or c = 0), 1 + t·c is taken as
    // D + D_lo, and the remainder (t − c) − u·D, exact but for u·D_lo, gives u's own rounding error.
    let tc: [(f64, f64); N] = each(|i| two_prod(t[i], c[i]));
    let den: [(f64, f64); N] = each(|i| two_sum(1.0, tc[i].0));
    let r: [f64; N] = each(|i| 1.0 / den[i].0);
    let num: [f64; N] = each(|i| t[i] - c[i]);
    let u: [f64; N] = each(|i| num[i] * r[i]);
    let ud: [(f64, f64); N] = each(|i| two_prod(u[i], den[i].0));
    let rest: [f64; N] = each(|i| ((num[i] - ud[i].0) - ud[i].1) - u[i] * (den[i].1 + tc[i].1));
    let z: [f64; N] = each(|i| u[i] * u[i]);
    // 1/(1 + t²) without a division: (1 + t·c)/(1 + t²) = 1/(1 + δ) with δ = t·(t − c)/(1 + t·c),
    // |δ| ≤ 2⁻⁷, so r·(1 − δ + δ²), to 2⁻²¹ relative, which is all the small terms it scales need.
    let q: [f64; N] = each(|i| {
        let delta = t[i] * num[i] * r[i];
        r[i] * (1.0 - delta * (1.0 - delta))
    });
    // atan(u + δ) = atan(u) + δ/(1 + u²) for δ = rest/D; and t_lo moves atan(t) by t_lo/(1 + t²).
    let u_lo: [f64; N] = each(|i| rest[i] * r[i] * (1.0 - z[i]) + t_lo[i] * q[i]);
    let z2: [f64; N] = each(|i| z[i] * z[i]);
    // −z/3 + z²/5 − z³/7 + z⁴/9 − z⁵/11, in Estrin's scheme (a short dependency chain).
    let poly: [f64; N] = each(|i| {
        z[i] * ((-1.0 / 3.0 + z[i] * (1.0 / 5.0))
            + z2[i] * ((-1.0 / 7.0 + z[i] * (1.0 / 9.0)) + z2[i] * (-1.0 / 11.0)))
    });
    // The low parts of y and x turn the angle by (x·y_lo − y·x_lo)/(x² + y²), here with x and y
    // divided by max(|x|, |y|) so that nothing overflows (and x² + y² is 1 + t²).
    let turn: [f64; N] = each(|i| {
        let (xs, ys) = (x[i] * inv[i], y[i] * inv[i]);
        (xs * (yy[i].lo * inv[i]) - ys * (xx[i].lo * inv[i])) * q[i]
    });
    // atan(t) = a_hi + u + (a_lo + u·poly + u_lo), placed by the octant as B + s·atan(t): B = 0 and
    // s = +1 for |y| ≤ x; B = π/2, s = −1 for |y| > |x|, x ≥ 0; B = π, s = −1 for |y| ≤ −x; and
    // B = π/2, s = +1 for |y| > |x|, x < 0. Then the sign of y is the sign of the angle.
    each(|i| {
        let (a_hi, a_lo) = ATAN_K64[k[i]];
        let (swap, x_negative) = (ay[i] > ax[i], x[i].is_sign_negative());
        let (b_hi, b_lo) = OCTANT_BASE[2 * swap as usize + x_negative as usize];
        let s = f64::from_bits(1.0f64.to_bits() | (((swap ^ x_negative) as u64) << 63));
        let sign = 1.0f64.copysign(y[i]);
        let (h1, e1) = two_sum(b_hi, s * a_hi);
        let (hi, e2) = two_sum(h1, s * u[i]);
        let (hi, lo) = two_sum(
            hi,
            b_lo + (e1 + e2) + (s * (a_lo + (u[i] * poly[i] + u_lo[i])) + sign * turn[i]),
        );
        Dd::new(sign * hi, sign * lo)
    })
}

/// `[f(0), …, f(N − 1)]`, inlined (the lanes must stay in the caller, which may be compiled for
/// FMA: see [`super::dd::fused`]).
#[inline(always)]
fn each<T: Copy + Default, const N: usize>(f: impl Fn(usize) -> T) -> [T; N] {
    let mut out = [T::default(); N];
    for (i, o) in out.iter_mut().enumerate() {
        *o = f(i);
    }
    out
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
                let pair = atan2_n([Dd::of(y), Dd::of(-y)], [Dd::of(x), Dd::of(0.5)]);
                let pair = pair.map(Dd::pair);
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
            let pair = atan2_n([Dd::of(y), Dd::of(1.0)], [Dd::of(x), Dd::of(1.0)]);
            assert_eq!(pair[0].hi.to_bits(), atan2_dd(y, x).0.to_bits());
        }
    }

    #[test]
    fn exact_octants() {
        assert_eq!(atan2_dd(1.0, 1.0).0, std::f64::consts::FRAC_PI_4);
        assert_eq!(atan2_dd(1.0, 0.0).0, std::f64::consts::FRAC_PI_2);
        assert_eq!(atan2_dd(0.0, -1.0), PI_DD);
        assert_eq!(atan2_dd(-0.0, -1.0), (-PI_DD.0, -PI_DD.1));
    }

    /// The mpmath references of tests/fixtures/atan2.txt (make_atan2.py): hi + lo within 2⁻⁷³ of
    /// atan2 absolutely, and within 2⁻⁶⁶·⁵ relatively for angles below 1/128 (where atan(t) is
    /// atan(u)); and the low parts of double-double arguments taken into account.
    #[test]
    fn matches_mpmath_references() {
        let (mut worst_abs, mut worst_rel) = (0.0f64, 0.0f64);
        for line in include_str!("../../tests/fixtures/atan2.txt").lines() {
            let v: Vec<f64> = line.split(' ').map(|f| f.parse().unwrap()).collect();
            let (hi, lo) = atan2_dd(v[0], v[1]);
            assert_eq!(hi, hi + lo, "{line}: not normalised");
            let err = ((hi - v[2]) + (lo - v[3])).abs();
            worst_abs = worst_abs.max(err);
            if v[2].abs() < 1.0 / 128.0 && v[2] != 0.0 {
                worst_rel = worst_rel.max(err / v[2].abs());
            }
        }
        let (abs_bits, rel_bits) = (-worst_abs.log2(), -worst_rel.log2());
        assert!(abs_bits >= 73.0, "worst absolute error 2^-{abs_bits}");
        assert!(rel_bits >= 66.5, "worst relative error 2^-{rel_bits}");
        eprintln!("worst absolute 2^-{abs_bits:.1}, relative 2^-{rel_bits:.1}");
        // The same angles of double-double arguments: y·k and x·k, exactly, for k = 1 + 2⁻³⁰ + 2⁻⁵².
        let mut worst = 0.0f64;
        let k = 1.0 + 2f64.powi(-30) + f64::EPSILON;
        for line in include_str!("../../tests/fixtures/atan2.txt")
            .lines()
            .step_by(3)
        {
            let v: Vec<f64> = line.split(' ').map(|f| f.parse().unwrap()).collect();
            if !(v[0].abs().max(v[1].abs()) > 1e-290 && v[0].abs().max(v[1].abs()) < 1e290) {
                continue;
            }
            let got = atan2_of(Dd::product(v[0], k), Dd::product(v[1], k));
            worst = worst.max(((got.hi - v[2]) + (got.lo - v[3])).abs());
        }
        assert!(
            -worst.log2() >= 73.0,
            "double-double arguments: 2^-{}",
            -worst.log2()
        );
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
