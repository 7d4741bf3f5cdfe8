//! Timestamps, read and converted exactly as decimals: seconds (TUM, a `timestamp` column) and
//! nanoseconds (EuRoC, a `timestamp_ns` column) in any decimal notation (`1403715529.112143517`,
//! evo's `%.18e`: `1.403715529112143517e+09`), never through a binary float.

use std::cmp::Ordering;

/// The unit of a timestamp as written.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum StampUnit {
    /// Seconds, a decimal (TUM)
    #[value(name = "s", alias = "seconds")]
    Seconds,
    /// Nanoseconds, an integer (EuRoC)
    #[value(name = "ns", alias = "nanoseconds")]
    Nanoseconds,
}

impl StampUnit {
    /// The name of a CSV column or JSON key of timestamps in this unit.
    pub fn column(&self) -> &'static str {
        match self {
            StampUnit::Seconds => "timestamp",
            StampUnit::Nanoseconds => "timestamp_ns",
        }
    }

    /// The decimal exponent of the unit in seconds.
    fn exponent(&self) -> i32 {
        match self {
            StampUnit::Seconds => 0,
            StampUnit::Nanoseconds => -9,
        }
    }

    /// Both units, in the order a column of either is looked for.
    pub const ALL: [StampUnit; 2] = [StampUnit::Seconds, StampUnit::Nanoseconds];
}

/// A decimal number read exactly: `mantissa` × 10^`exponent`, with at most 38 significant digits
/// (evo's `%.18e` has 19), so that the mantissa fits a u128.
#[derive(Clone, Copy, Debug)]
pub struct Decimal {
    negative: bool,
    mantissa: u128,
    exponent: i32,
}

/// The time from the timestamp `a` to `b` (both as written, in `unit`) in seconds, from their
/// decimals exactly and rounded once: differences of 1.3·10⁹ s timestamps keep their last digits, as
/// doubles of them would not. None where either is no decimal, or their digits are too far apart.
pub fn seconds_between(a: &[u8], b: &[u8], unit: StampUnit) -> Option<f64> {
    let (a, b) = (Decimal::parse(a)?, Decimal::parse(b)?);
    let exponent = a.exponent.min(b.exponent);
    let scaled = |d: Decimal| -> Option<i128> {
        let m = d
            .mantissa
            .checked_mul(pow10(u32::try_from(d.exponent - exponent).ok()?))?;
        let m = i128::try_from(m).ok()?;
        Some(if d.negative { -m } else { m })
    };
    let difference = scaled(b)?.checked_sub(scaled(a)?)?;
    format!("{difference}e{}", exponent + unit.exponent())
        .parse()
        .ok()
}

/// The timestamp `stamp` (as written, in `unit`) plus `seconds`, as a plain decimal, exact
/// to the nanosecond (rounded half to even; seconds with the stamp's decimals, and at least
/// `at_least` of them up to 9: [`decimals`] of the step of a grid of times, or of the offset): the
/// times of a trajectory resampled from its first pose's, or moved by an offset. None where `stamp`
/// is no decimal, or the digits are too far apart. Written in the unit `to` (EST's times of pairs
/// where GT's are another's).
pub fn plus_seconds_in(
    stamp: &[u8],
    unit: StampUnit,
    seconds: f64,
    at_least: u32,
    to: StampUnit,
) -> Option<String> {
    let mut out = Vec::new();
    push_plus_seconds(&mut out, stamp, unit, seconds, at_least, to)?;
    String::from_utf8(out).ok()
}

/// As [`plus_seconds_in`], appended to `out` (for loops that write one a record): none, and
/// nothing appended, where it cannot be.
pub fn push_plus_seconds(
    out: &mut Vec<u8>,
    stamp: &[u8],
    unit: StampUnit,
    seconds: f64,
    at_least: u32,
    to: StampUnit,
) -> Option<()> {
    let a = Decimal::parse(stamp)?;
    if !seconds.is_finite() {
        return None;
    }
    let mut shortest = zmij::Buffer::new();
    let b = Decimal::parse(shortest.format_finite(seconds).as_bytes())?;
    let b_exponent = b.exponent - unit.exponent();
    let exponent = a.exponent.min(b_exponent);
    let signed = |negative: bool, m: u128, from: i32| -> Option<i128> {
        let m = i128::try_from(m.checked_mul(pow10(u32::try_from(from - exponent).ok()?))?).ok()?;
        Some(if negative { -m } else { m })
    };
    let sum = signed(a.negative, a.mantissa, a.exponent)?
        .checked_add(signed(b.negative, b.mantissa, b_exponent)?)?;
    let d = Decimal {
        negative: sum < 0,
        mantissa: sum.unsigned_abs(),
        exponent,
    };
    // To the nanosecond, rounded half to even: seconds with as many decimals as the stamp has, and
    // at least `at_least` (at most 9 of them), every time with as many (a grid of times lines up).
    let shift = unit.exponent() - to.exponent();
    let begin = out.len();
    let decimals = match to {
        StampUnit::Seconds => u32::try_from(-(a.exponent + shift))
            .unwrap_or(0)
            .max(at_least.min(9)),
        StampUnit::Nanoseconds => 0,
    };
    d.write(out, shift, decimals);
    if decimals > 0 {
        let point = out[begin..].iter().position(|&c| c == b'.');
        let written = point.map_or(0, |p| out.len() - begin - p - 1);
        if point.is_none() {
            out.push(b'.');
        }
        out.resize(out.len() + decimals as usize - written, b'0');
    }
    Some(())
}

/// How many decimals `seconds` needs, to the nanosecond (9 for a step such as 1/30 s, 2 for 0.25).
pub fn decimals(seconds: f64) -> u32 {
    let text = crate::format::shortest(seconds);
    let Some(d) = Decimal::parse(text.as_bytes()) else {
        return 9;
    };
    if d.mantissa == 0 {
        return 0;
    }
    let mut m = d.mantissa;
    let mut e = d.exponent;
    while m % 10 == 0 {
        m /= 10;
        e += 1;
    }
    u32::try_from(-e).unwrap_or(0).min(9)
}

/// 10^n for n ≤ 38.
fn pow10(n: u32) -> u128 {
    10u128.pow(n)
}

/// How many digits `m` has (0 for 0).
fn digits(m: u128) -> u32 {
    if m == 0 {
        0
    } else {
        m.ilog10() + 1
    }
}

impl Decimal {
    /// Reads a decimal number: an optional sign, digits with an optional point, an optional exponent
    /// (`e` or `E`, with an optional sign). `None` for anything else, for more than 38 significant
    /// digits, and for an exponent far outside what timestamps have.
    pub fn parse(text: &[u8]) -> Option<Decimal> {
        let (negative, mut p) = match text.first() {
            Some(b'-') => (true, 1),
            Some(b'+') => (false, 1),
            _ => (false, 0),
        };
        // The digits before and after the point.
        let run = |from: usize, digit: fn(&u8) -> bool| {
            let mut to = from;
            while to < text.len() && digit(&text[to]) {
                to += 1;
            }
            to
        };
        let end = run(p, u8::is_ascii_digit);
        let whole = &text[p..end];
        p = end;
        let mut fraction: &[u8] = &[];
        if text.get(p) == Some(&b'.') {
            let end = run(p + 1, u8::is_ascii_digit);
            fraction = &text[p + 1..end];
            p = end;
        }
        if whole.is_empty() && fraction.is_empty() {
            return None;
        }
        let mut exponent = -(fraction.len() as i64);
        // The significant digits: leading zeros only move the point.
        let zeros = |d: &[u8]| d.iter().position(|&b| b != b'0').unwrap_or(d.len());
        let (whole, fraction) = match zeros(whole) {
            n if n == whole.len() => (&whole[n..], &fraction[zeros(fraction)..]),
            n => (&whole[n..], fraction),
        };
        if whole.len() + fraction.len() > 38 {
            return None;
        }
        // In a u64 where they fit (19 digits: evo's %.18e has exactly that), else a u128.
        let mantissa = if whole.len() + fraction.len() <= 19 {
            let mut m = 0u64;
            for &b in whole {
                m = m * 10 + u64::from(b - b'0');
            }
            for &b in fraction {
                m = m * 10 + u64::from(b - b'0');
            }
            u128::from(m)
        } else {
            let mut m = 0u128;
            for &b in whole.iter().chain(fraction) {
                m = m * 10 + u128::from(b - b'0');
            }
            m
        };
        if matches!(text.get(p), Some(b'e' | b'E')) {
            p += 1;
            let sign = match text.get(p) {
                Some(b'-') => {
                    p += 1;
                    -1
                }
                Some(b'+') => {
                    p += 1;
                    1
                }
                _ => 1,
            };
            let start = p;
            let mut e = 0i64;
            while let Some(&b) = text.get(p).filter(|b| b.is_ascii_digit()) {
                e = (e * 10 + i64::from(b - b'0')).min(1 << 20);
                p += 1;
            }
            if p == start {
                return None;
            }
            exponent += sign * e;
        }
        // Timestamps have a few dozen digits at most: a larger power is not one (and would print a
        // billion digits).
        if p != text.len() || !(-80..=80).contains(&exponent) {
            return None;
        }
        Some(Decimal {
            negative: negative && mantissa != 0,
            mantissa,
            exponent: exponent as i32,
        })
    }

    /// The power of ten of the leading digit; none for zero.
    fn magnitude(&self) -> Option<i64> {
        (self.mantissa != 0)
            .then(|| i64::from(self.exponent) + i64::from(digits(self.mantissa)) - 1)
    }

    /// Appends the number times 10^`shift` as a plain decimal (no exponent), rounded half to even to
    /// at most `decimals` places; returns whether digits were rounded away.
    pub fn write(&self, out: &mut Vec<u8>, shift: i32, decimals: u32) -> bool {
        let (mut m, mut e) = (self.mantissa, i64::from(self.exponent) + i64::from(shift));
        let lowest = -i64::from(decimals.min(1000));
        let mut rounded = false;
        if m != 0 && e < lowest {
            // Drop the digits below 10^lowest, rounding half to even.
            let drop = (lowest - e) as u32;
            let (q, r, half) = if drop > 38 {
                (0, m, 0) // every digit is dropped, and the first dropped place holds a 0
            } else {
                let d = pow10(drop);
                (m / d, m % d, d / 2)
            };
            let up = drop <= 38 && (r > half || (r == half && q % 2 == 1));
            rounded = r != 0;
            m = q + u128::from(up);
            e = lowest;
        }
        if m == 0 {
            out.push(b'0');
            return rounded;
        }
        // Trailing zeros of the mantissa are places of the exponent.
        while m % 10 == 0 && e < 0 {
            m /= 10;
            e += 1;
        }
        if self.negative {
            out.push(b'-');
        }
        let mut text = [0u8; 39];
        let n = digits(m).max(1) as usize;
        let mut rest = m;
        for i in (0..n).rev() {
            text[i] = b'0' + (rest % 10) as u8;
            rest /= 10;
        }
        let text = &text[..n];
        if e >= 0 {
            out.extend_from_slice(text);
            out.resize(out.len() + e as usize, b'0');
        } else {
            let fraction = (-e) as usize;
            if fraction >= n {
                out.extend_from_slice(b"0.");
                out.resize(out.len() + fraction - n, b'0');
                out.extend_from_slice(text);
            } else {
                out.extend_from_slice(&text[..n - fraction]);
                out.push(b'.');
                out.extend_from_slice(&text[n - fraction..]);
            }
        }
        rounded
    }

    /// Whether a number of seconds is so large that it is surely in a smaller unit: the SI prefix
    /// it looks like (above 10^11 s, past the year 5000: milli, micro or nano).
    pub fn unit_it_looks_like(&self) -> Option<&'static str> {
        match self.magnitude()? {
            m if m >= 17 => Some("nanoseconds"),
            m if m >= 14 => Some("microseconds"),
            m if m >= 11 => Some("milliseconds"),
            _ => None,
        }
    }
}

impl PartialEq for Decimal {
    fn eq(&self, other: &Decimal) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Decimal {}

impl PartialOrd for Decimal {
    fn partial_cmp(&self, other: &Decimal) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Decimal {
    fn cmp(&self, other: &Decimal) -> Ordering {
        let sign = |d: &Decimal| match (d.mantissa == 0, d.negative) {
            (true, _) => 0,
            (false, true) => -1,
            (false, false) => 1,
        };
        let (a, b) = (sign(self), sign(other));
        if a != b || a == 0 {
            return a.cmp(&b);
        }
        if self.exponent == other.exponent {
            // The common case in a file: as many decimals each time.
            let abs = self.mantissa.cmp(&other.mantissa);
            return if a < 0 { abs.reverse() } else { abs };
        }
        let abs = match self.magnitude().cmp(&other.magnitude()) {
            Ordering::Equal => {
                // The same leading power: brought to the smaller exponent, both mantissas have as
                // many digits as the longer one, at most 38.
                let (x, y) = (self, other);
                match x.exponent.cmp(&y.exponent) {
                    Ordering::Greater => {
                        (x.mantissa * pow10((x.exponent - y.exponent) as u32)).cmp(&y.mantissa)
                    }
                    Ordering::Less => x
                        .mantissa
                        .cmp(&(y.mantissa * pow10((y.exponent - x.exponent) as u32))),
                    Ordering::Equal => x.mantissa.cmp(&y.mantissa),
                }
            }
            unequal => unequal,
        };
        if a < 0 {
            abs.reverse()
        } else {
            abs
        }
    }
}

/// What became of a timestamp written in another unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Converted {
    /// Every digit kept.
    Exactly,
    /// Digits past the nanosecond rounded away (to the nearest, half to even).
    Rounded,
    /// Not a decimal number: written as it was.
    AsWritten,
}

/// Appends a timestamp written in `from` as one in `to`, moving the decimal point: exact, except that
/// nanoseconds hold no fraction (more digits are rounded to the nearest nanosecond).
pub fn push_stamp(out: &mut Vec<u8>, stamp: &[u8], from: StampUnit, to: StampUnit) -> Converted {
    if from == to {
        out.extend_from_slice(stamp);
        return Converted::Exactly;
    }
    let Some(d) = Decimal::parse(stamp) else {
        out.extend_from_slice(stamp);
        return Converted::AsWritten;
    };
    let decimals = match to {
        StampUnit::Seconds => u32::MAX,
        StampUnit::Nanoseconds => 0,
    };
    match d.write(out, from.exponent() - to.exponent(), decimals) {
        true => Converted::Rounded,
        false => Converted::Exactly,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use StampUnit::*;

    fn convert(stamp: &str, from: StampUnit, to: StampUnit) -> (String, Converted) {
        let mut out = Vec::new();
        let how = push_stamp(&mut out, stamp.as_bytes(), from, to);
        (String::from_utf8(out).unwrap(), how)
    }

    fn exact(stamp: &str, from: StampUnit, to: StampUnit) -> String {
        let (s, how) = convert(stamp, from, to);
        assert_eq!(how, Converted::Exactly, "{stamp}");
        s
    }

    #[test]
    fn seconds_to_nanoseconds_in_every_notation() {
        assert_eq!(
            exact("1305031102.175304", Seconds, Nanoseconds),
            "1305031102175304000"
        );
        assert_eq!(
            exact("1.403715529112143517e+09", Seconds, Nanoseconds),
            "1403715529112143517"
        );
        assert_eq!(
            exact("1.403715529112143517E9", Seconds, Nanoseconds),
            "1403715529112143517"
        );
        assert_eq!(exact("0.5", Seconds, Nanoseconds), "500000000");
        assert_eq!(exact(".5", Seconds, Nanoseconds), "500000000");
        assert_eq!(exact("5.", Seconds, Nanoseconds), "5000000000");
        assert_eq!(exact("+12", Seconds, Nanoseconds), "12000000000");
        assert_eq!(exact("-1.5", Seconds, Nanoseconds), "-1500000000");
        assert_eq!(exact("0", Seconds, Nanoseconds), "0");
        assert_eq!(exact("-0.0", Seconds, Nanoseconds), "0");
        assert_eq!(exact("1.5e0", Seconds, Nanoseconds), "1500000000");
        assert_eq!(exact("15e-9", Seconds, Nanoseconds), "15");
        assert_eq!(exact("1e-9", Seconds, Nanoseconds), "1");
        assert_eq!(exact("000123.000", Seconds, Nanoseconds), "123000000000");
    }

    #[test]
    fn digits_past_the_nanosecond_are_rounded_to_the_nearest() {
        let r = |s| convert(s, Seconds, Nanoseconds);
        assert_eq!(
            r("1305031102.17530412345"),
            ("1305031102175304123".into(), Converted::Rounded)
        );
        assert_eq!(
            r("1305031102.1753041236"),
            ("1305031102175304124".into(), Converted::Rounded)
        );
        assert_eq!(r("0.9999999999"), ("1000000000".into(), Converted::Rounded));
        assert_eq!(r("0.0000000005"), ("0".into(), Converted::Rounded));
        assert_eq!(r("0.0000000015"), ("2".into(), Converted::Rounded));
        assert_eq!(r("0.00000000051"), ("1".into(), Converted::Rounded));
        assert_eq!(r("1e-12"), ("0".into(), Converted::Rounded));
        assert_eq!(r("-0.0000000025"), ("-2".into(), Converted::Rounded));
    }

    #[test]
    fn nanoseconds_to_seconds_exactly() {
        assert_eq!(
            exact("1403636579758555392", Nanoseconds, Seconds),
            "1403636579.758555392"
        );
        assert_eq!(exact("1500000000", Nanoseconds, Seconds), "1.5");
        assert_eq!(exact("2000000000", Nanoseconds, Seconds), "2");
        assert_eq!(exact("42", Nanoseconds, Seconds), "0.000000042");
        assert_eq!(exact("0", Nanoseconds, Seconds), "0");
        assert_eq!(exact("-5", Nanoseconds, Seconds), "-0.000000005");
        for ns in ["1403636579758555392", "1", "999999999", "1000000000"] {
            let s = exact(ns, Nanoseconds, Seconds);
            assert_eq!(exact(&s, Seconds, Nanoseconds), ns);
        }
    }

    #[test]
    fn the_same_unit_and_non_numbers_pass_as_written() {
        assert_eq!(exact("1.250", Seconds, Seconds), "1.250");
        assert_eq!(exact("1.5e9", Seconds, Seconds), "1.5e9");
        for bad in [
            "soon", "", "1.2.3", "1e", "e5", "0x10", "1 ", "--1", "1e+", ".", "1e999",
        ] {
            assert_eq!(
                convert(bad, Seconds, Nanoseconds),
                (bad.to_string(), Converted::AsWritten),
                "{bad}"
            );
        }
    }

    #[test]
    fn order_of_decimals() {
        let d = |s: &str| Decimal::parse(s.as_bytes()).unwrap();
        assert!(d("1.403715529112143517e+09") > d("1403715529.112143516"));
        assert!(d("1.403715529112143517e+09") == d("1403715529.1121435170"));
        assert!(d("-1") < d("0"));
        assert!(d("-2") < d("-1"));
        assert!(d("0.0") == d("-0"));
        assert!(d("10") > d("9.99999"));
        assert!(d("1e-3") < d("0.0011"));
    }

    #[test]
    fn units_a_number_of_seconds_looks_like() {
        let d = |s: &str| Decimal::parse(s.as_bytes()).unwrap().unit_it_looks_like();
        assert_eq!(d("1403636579.758"), None);
        assert_eq!(d("1403636579758"), Some("milliseconds"));
        assert_eq!(d("1403636579758555"), Some("microseconds"));
        assert_eq!(d("1403636579763555584"), Some("nanoseconds"));
        assert_eq!(d("0"), None);
    }

    use proptest::prelude::*;

    proptest! {
        /// Numbers of up to 38 digits read exactly, whatever their notation, and write as plain
        /// decimals that read back the same.
        #[test]
        fn long_numbers_read_exactly(m in any::<u128>(), digits in 1u32..38, e in -20i32..20) {
            let m = m % 10u128.pow(digits);
            let d = Decimal::parse(format!("{m}e{e}").as_bytes()).unwrap();
            prop_assert_eq!((d.mantissa, d.exponent), (m, e));
            if digits as i32 + e <= 38 {
                let mut plain = Vec::new();
                d.write(&mut plain, 0, u32::MAX);
                prop_assert_eq!(Decimal::parse(&plain).unwrap(), d);
            }
        }

        /// Nanoseconds to seconds and back give the same digits; seconds of up to 9 decimals to
        /// nanoseconds and back give the same value.
        #[test]
        fn round_trips(ns in any::<i64>(), whole in 0u64..10_000_000_000, frac in 0u32..1_000_000_000, digits in 0usize..10) {
            let text = ns.to_string();
            let s = exact(&text, Nanoseconds, Seconds);
            prop_assert_eq!(exact(&s, Seconds, Nanoseconds), text);
            let f = format!("{frac:09}");
            let seconds = format!("{whole}.{}", &f[..digits]);
            let ns = exact(&seconds, Seconds, Nanoseconds);
            let back = exact(&ns, Nanoseconds, Seconds);
            prop_assert_eq!(Decimal::parse(back.as_bytes()), Decimal::parse(seconds.as_bytes()));
        }

        /// The order of decimals is the order of the numbers, in every notation.
        #[test]
        fn order_agrees_with_integers(a in any::<i32>(), b in any::<i32>(), e in -5i32..5) {
            let sci = |x: i32| format!("{}e{}", x, e);
            let (da, db) = (Decimal::parse(sci(a).as_bytes()).unwrap(), Decimal::parse(sci(b).as_bytes()).unwrap());
            prop_assert_eq!(da.cmp(&db), a.cmp(&b));
        }
    }
}
