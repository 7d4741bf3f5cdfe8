//! Double-double arithmetic: a number carried as hi + lo (about 106 bits), so that a conversion's
//! chain (degrees to radians, the trigonometry, the quaternion, the extraction, radians to degrees) is
//! rounded once, at its end, and what a person types comes back exactly.
//!
//! The operations are the classical error-free ones (Knuth's TwoSum, the exact product by fma) and the
//! double-double algorithms built on them (as in Hida, Li & Bailey's QD library); each is good to a few
//! units of 2⁻¹⁰⁶ of its operands, far below what a final rounding to f64 can see.

use std::ops::{Add, Mul, Neg, Sub};

/// a + b as (s, e) with s = fl(a + b) and s + e = a + b exactly (Knuth's TwoSum).
#[inline(always)]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bp = s - a;
    (s, (a - (s - bp)) + (b - bp))
}

/// a + b as (s, e) exactly, for |a| ≥ |b| (or a = 0).
#[inline(always)]
fn fast_two_sum(a: f64, b: f64) -> Dd {
    let s = a + b;
    Dd {
        hi: s,
        lo: b - (s - a),
    }
}

/// a·b as (p, e) with p = fl(a·b) and p + e = a·b exactly: e is fma(a, b, −p). So a·b and b·a, and
/// −a·b and a·−b, are the same to the bit, and equal products cancel exactly.
///
/// The fused multiply-add is one instruction where the code is compiled for it: on aarch64 always,
/// on x86-64 inside [`fused`] (which checks the processor at run time). Elsewhere it is a call of
/// libm's `fma`: correct, and slower.
#[inline(always)]
pub(crate) fn two_prod(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    (p, a.mul_add(b, -p))
}

/// `f()`, compiled with the fused multiply-add of the processor where it has one (x86-64 with FMA,
/// checked once at run time by std; elsewhere it is the baseline or absent), so that the
/// double-double arithmetic inlined into `f` costs two instructions a product rather than a call.
/// The hot paths of the core (the Euler extraction, a quaternion's matrix) run in it.
#[inline(always)]
pub(crate) fn fused<R>(f: impl FnOnce() -> R) -> R {
    #[cfg(target_arch = "x86_64")]
    {
        #[target_feature(enable = "fma")]
        fn with_fma<R>(f: impl FnOnce() -> R) -> R {
            f()
        }
        if std::arch::is_x86_feature_detected!("fma") {
            // SAFETY: the processor has FMA, as std has just checked; `with_fma` only calls `f`.
            return unsafe { with_fma(f) };
        }
    }
    f()
}

/// A double-double hi + lo, with |lo| at most half an ulp of hi (hi is the sum rounded).
#[derive(Clone, Copy, Debug, PartialEq, Default)]
pub(crate) struct Dd {
    pub hi: f64,
    pub lo: f64,
}

impl Dd {
    /// 0.
    pub const ZERO: Dd = Dd::of(0.0);

    /// hi + lo, which must already be normalised (hi = fl(hi + lo)).
    pub const fn new(hi: f64, lo: f64) -> Dd {
        Dd { hi, lo }
    }

    /// A double, exactly.
    pub const fn of(x: f64) -> Dd {
        Dd { hi: x, lo: 0.0 }
    }

    /// The pair (hi, lo).
    pub const fn pair(self) -> (f64, f64) {
        (self.hi, self.lo)
    }

    /// The exact product of two doubles.
    #[inline(always)]
    pub fn product(a: f64, b: f64) -> Dd {
        let (p, e) = two_prod(a, b);
        Dd { hi: p, lo: e }
    }

    /// The exact sum of two doubles.
    #[inline(always)]
    pub fn sum(a: f64, b: f64) -> Dd {
        let (s, e) = two_sum(a, b);
        Dd { hi: s, lo: e }
    }

    /// Σ a_i·b_i, to about N(N + 3)·2⁻¹⁰⁶ of Σ |a_i·b_i| (2⁻¹⁰¹ for four terms: the products of the
    /// high parts exact, their sum by TwoSum, what each leaves and the products with the low parts
    /// added in f64): cheaper than products and sums of double-doubles, and about as good.
    #[inline(always)]
    pub fn dot<const N: usize>(a: [Dd; N], b: [Dd; N]) -> Dd {
        let (mut s, mut c) = (0.0, 0.0);
        for i in 0..N {
            let (p, e) = two_prod(a[i].hi, b[i].hi);
            let (t, f) = two_sum(s, p);
            s = t;
            c += (e + f) + (a[i].hi * b[i].lo + a[i].lo * b[i].hi);
        }
        fast_two_sum(s, c)
    }

    /// 1/√(1 + ε) for |ε| below 2⁻⁴⁰ (the squared norm of a quaternion unit to rounding, less 1):
    /// the series 1 − ε/2 + 3ε²/8, its terms in f64, good to 2⁻⁹³ (to 2⁻¹²⁰ for |ε| near 1e-16),
    /// without a square root or a division.
    #[inline(always)]
    pub fn inverse_sqrt_near_one(epsilon: f64) -> Dd {
        Dd::sum(1.0, -epsilon * (0.5 - 0.375 * epsilon))
    }

    /// The value rounded to a double.
    #[inline(always)]
    pub fn value(self) -> f64 {
        self.hi + self.lo
    }

    /// The square.
    #[inline(always)]
    pub fn square(self) -> Dd {
        let (p, e) = two_prod(self.hi, self.hi);
        fast_two_sum(p, e + 2.0 * self.hi * self.lo)
    }

    /// The product by a power of two (exact).
    #[inline(always)]
    pub fn scaled(self, k: f64) -> Dd {
        Dd {
            hi: self.hi * k,
            lo: self.lo * k,
        }
    }

    /// √self (0 for self ≤ 0): one Newton step from the double square root.
    #[inline(always)]
    pub fn sqrt(self) -> Dd {
        if self.hi <= 0.0 {
            return Dd::of(self.hi.max(0.0).sqrt());
        }
        let s = self.hi.sqrt();
        let (p, e) = two_prod(s, s);
        fast_two_sum(s, (((self.hi - p) - e) + self.lo) / (2.0 * s))
    }

    /// self / other.
    #[inline(always)]
    pub fn div(self, other: Dd) -> Dd {
        let q1 = self.hi / other.hi;
        let r = self - other * q1;
        let q2 = r.hi / other.hi;
        let r = r - other * q2;
        let q3 = r.hi / other.hi;
        let q = fast_two_sum(q1, q2);
        q + Dd::of(q3)
    }
}

impl Add for Dd {
    type Output = Dd;
    /// The sum to within 2⁻¹⁰⁵ of |self| + |o| (the "sloppy" addition: the low parts are added in
    /// f64). Where the sum cancels, its error is that small beside the operands, not beside the sum,
    /// which is all the core needs: its small results are differences of products, whose relative
    /// precision is what a 106-bit operand gives.
    #[inline(always)]
    fn add(self, o: Dd) -> Dd {
        let (s, e) = two_sum(self.hi, o.hi);
        fast_two_sum(s, e + (self.lo + o.lo))
    }
}

impl Sub for Dd {
    type Output = Dd;
    #[inline(always)]
    fn sub(self, o: Dd) -> Dd {
        self + -o
    }
}

impl Neg for Dd {
    type Output = Dd;
    #[inline(always)]
    fn neg(self) -> Dd {
        Dd {
            hi: -self.hi,
            lo: -self.lo,
        }
    }
}

impl Mul for Dd {
    type Output = Dd;
    #[inline(always)]
    fn mul(self, o: Dd) -> Dd {
        let (p, e) = two_prod(self.hi, o.hi);
        fast_two_sum(p, e + (self.hi * o.lo + self.lo * o.hi))
    }
}

impl Mul<f64> for Dd {
    type Output = Dd;
    #[inline(always)]
    fn mul(self, o: f64) -> Dd {
        let (p, e) = two_prod(self.hi, o);
        fast_two_sum(p, e + self.lo * o)
    }
}

/// p + q for two products (or sums of them), or exactly 0 where they cancel to below 2⁻⁹⁶ of
/// themselves, which is below what double-double products can tell apart: so that a value whose
/// exact value is 0 (a quaternion component of a turn and its inverse, a matrix entry of a
/// half turn, a roll of 0 turned into a quaternion and back) comes out 0, not the 1e-33 that the
/// roundings of the products leave. A value that small beside them is not in their 106 bits.
#[inline(always)]
pub(crate) fn cancelled(p: Dd, q: Dd) -> Dd {
    let sum = p + q;
    if sum.hi.abs() <= (p.hi.abs() + q.hi.abs()) * TWO_POW_M96 {
        Dd::ZERO
    } else {
        sum
    }
}

/// 2⁻⁹⁶.
const TWO_POW_M96: f64 = 1.262_177_448_353_619e-29;

/// (sin k/32, cos k/32) for k = 0..=25 as double-doubles, from mpmath (tests/fixtures/make_sin_cos.py --table).
const SIN_COS_K32: [((f64, f64), (f64, f64)); 26] = [
    ((0.0, 0.0), (1.0, 0.0)),
    (
        (0.03124491398532608, -1.562781562225433e-18),
        (0.9995117584851364, -3.418806487972947e-17),
    ),
    (
        (0.0624593178423802, -2.040259504585711e-18),
        (0.9980475107000991, 3.3232291674141346e-17),
    ),
    (
        (0.09361273123551289, 1.4628632005878733e-18),
        (0.9956086864580017, 3.312922430932991e-17),
    ),
    (
        (0.12467473338522769, -2.925947496057858e-18),
        (0.992197667229329, 4.754870575189364e-17),
    ),
    (
        (0.15561499277355603, 8.886053372342288e-18),
        (0.9878177838164719, 4.91917302237681e-17),
    ),
    (
        (0.18640329676226988, 2.3493796901281573e-18),
        (0.9824733131012553, -3.919920375420088e-17),
    ),
    (
        (0.21700958109501015, 1.1170071073364376e-17),
        (0.9761694738686353, -7.850690609285027e-18),
    ),
    (
        (0.24740395925452294, -7.53102495590706e-18),
        (0.9689124217106447, 5.071436662403936e-17),
    ),
    (
        (0.2775567516463363, 1.7674070262791822e-17),
        (0.9607092430155619, -2.807827063516729e-17),
    ),
    (
        (0.30743851458038085, 1.1004366442765296e-19),
        (0.9515679480481722, -3.8614834675674123e-17),
    ),
    (
        (0.33702006902225307, 1.0312279860787216e-17),
        (0.9414974631278811, -4.8523830236797095e-18),
    ),
    (
        (0.36627252908604757, -9.938814562106524e-18),
        (0.9305076219123143, 4.488760003328074e-18),
    ),
    (
        (0.39516733024093426, -1.9613487871414228e-17),
        (0.9186091557949183, -4.0564150104514996e-17),
    ),
    (
        (0.42367625720393803, -2.331800700068871e-17),
        (0.9058136834259364, 4.2864666490805214e-17),
    ),
    (
        (0.4517714714916838, -8.234073942098903e-18),
        (0.8921336993669944, 2.3160655211380166e-17),
    ),
    (
        (0.479425538604203, -5.103969860556013e-18),
        (0.8775825618903728, -4.2623149864279997e-17),
    ),
    (
        (0.5066114548142574, -3.269413423618168e-17),
        (0.8621744799348805, 4.4132427578105805e-18),
    ),
    (
        (0.5333026735360201, 5.129318115032044e-17),
        (0.8459244992310679, 1.549506647350329e-17),
    ),
    (
        (0.5594731312473669, 1.575565514488728e-17),
        (0.8288484876093257, 1.1163935406617444e-17),
    ),
    (
        (0.5850972729404622, -5.4883972461161805e-17),
        (0.8109631195052179, -3.091333486122179e-17),
    ),
    (
        (0.6101500770757914, -1.479826990758988e-17),
        (0.7922858596771786, -2.9049779312834576e-17),
    ),
    (
        (0.6346070800152693, -3.4568582392624965e-17),
        (0.7728349461524715, 4.231014921891023e-17),
    ),
    (
        (0.6584443999105676, -3.7736386700306717e-17),
        (0.7526293724180665, -1.2970993013150526e-17),
    ),
    (
        (0.6816387600233341, 4.410467313197903e-17),
        (0.7316888688738209, -1.0475824306512768e-17),
    ),
    (
        (0.7041675114545337, -3.94095700584825e-17),
        (0.7100338835660797, 1.505272211891291e-17),
    ),
];

/// sin x and cos x for |x| ≤ π/4 + 2⁻¹⁰, to about 2⁻⁷³ absolute: x = k/32 + u with |u| ≤ 1/64,
/// sin and cos of k/32 from the table, of u by their Taylor series (the leading terms in
/// double-double, the rest in f64), and the two put together by the addition theorems.
#[inline(always)]
pub(crate) fn sin_cos_reduced(x: Dd) -> (Dd, Dd) {
    let k = (x.hi.abs() * 32.0).round();
    let ((s_hi, s_lo), (c_hi, c_lo)) = SIN_COS_K32[(k as usize).min(25)];
    let k = k.copysign(x.hi) / 32.0;
    // sin(−k/32) = −sin(k/32).
    let sk = Dd::new(s_hi, s_lo).scaled(1.0f64.copysign(k));
    let ck = Dd::new(c_hi, c_lo);
    // x − k/32 is exact in its high part (Sterbenz) and keeps x's low part.
    let u = Dd::sum(x.hi, -k) + Dd::of(x.lo);
    let z = u.hi * u.hi;
    // sin u = u + u³·(−1/6 + z/120 − z²/5040 + z³/362880 − z⁴/39916800), cut below 2⁻⁹⁰.
    let p = -1.0 / 6.0
        + z * (1.0 / 120.0 + z * (-1.0 / 5040.0 + z * (1.0 / 362_880.0 - z / 39_916_800.0)));
    let sin_u = u + Dd::of(u.hi * z * p);
    // cos u = 1 − u²/2 + u⁴·(1/24 − z/720 + z²/40320 − z³/3628800), cut below 2⁻¹⁰⁰.
    let q = 1.0 / 24.0 + z * (-1.0 / 720.0 + z * (1.0 / 40_320.0 - z / 3_628_800.0));
    let cos_u = Dd::of(1.0) - u.square().scaled(0.5) + Dd::of(z * z * q);
    if k == 0.0 {
        return (sin_u, cos_u);
    }
    (sk * cos_u + ck * sin_u, ck * cos_u - sk * sin_u)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arithmetic_is_exact_where_it_can_be() {
        let third = Dd::of(1.0).div(Dd::of(3.0));
        let back = third * Dd::of(3.0);
        assert_eq!(back.value(), 1.0);
        assert!((back - Dd::of(1.0)).hi.abs() < 1e-31);
        let r2 = Dd::of(2.0).sqrt();
        assert!((r2.square() - Dd::of(2.0)).hi.abs() < 1e-31);
        assert_eq!(
            Dd::product(3.0, 1.0 / 3.0).pair(),
            (1.0, 3.0f64.mul_add(1.0 / 3.0, -1.0))
        );
    }
}
