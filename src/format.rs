//! Numbers as `rot` prints them: the shortest decimal that reads back to the same f64, `1` rather than
//! `1.0`, never `-0`; or, for people, rounded to a number of decimals; and numbers in messages.

use std::io::Write;

/// Formats numbers into a byte buffer without allocating.
pub struct NumberFormat {
    precision: Option<usize>,
    shortest: zmij::Buffer,
}

impl NumberFormat {
    /// Shortest round-trip output, or `precision` decimals (trailing zeros dropped).
    pub fn new(precision: Option<usize>) -> NumberFormat {
        NumberFormat {
            precision,
            shortest: zmij::Buffer::new(),
        }
    }

    /// The precision numbers are written with (none: the shortest exact).
    pub fn precision(&self) -> Option<usize> {
        self.precision
    }

    /// Appends `x` (finite) to `out`.
    pub fn write(&mut self, out: &mut Vec<u8>, x: f64) {
        match self.precision {
            // -0 prints as 0.
            None if x == 0.0 => out.push(b'0'),
            None => {
                let s = self.shortest.format_finite(x).as_bytes();
                out.extend_from_slice(s.strip_suffix(b".0").unwrap_or(s));
            }
            Some(p) => write_rounded(out, x, p),
        }
    }
}

/// Appends `x` (finite) to `out` with `p` decimals, trailing zeros dropped.
fn write_rounded(out: &mut Vec<u8>, x: f64, p: usize) {
    let start = out.len();
    write!(out, "{x:.p$}").expect("writing to a Vec cannot fail");
    if p > 0 {
        while out.last() == Some(&b'0') {
            out.pop();
        }
        if out.last() == Some(&b'.') {
            out.pop();
        }
    }
    if out[start..] == *b"-0" {
        out.remove(start);
    }
}

/// A number for a message, to 4 significant digits: `0.0003162`, `1.0001`, `2.5e-9`, `inf`.
pub fn short(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || !a.is_finite() {
        return format!("{x}");
    }
    if !(1e-4..1e6).contains(&a) {
        return format!("{x:.3e}")
            .replace(".000e", "e")
            .replace("00e", "e")
            .replace("0e", "e");
    }
    let decimals = (3 - a.log10().floor() as i32).max(0) as usize;
    let s = format!("{x:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// A number for a message, exactly: the shortest decimal that reads back to the same f64, in
/// scientific notation where it is very large or small (`1.7976931348623157e308`, not 309 digits).
pub fn shortest(x: f64) -> String {
    let mut out = Vec::new();
    NumberFormat::new(None).write(&mut out, x);
    String::from_utf8(out).expect("numbers are ASCII")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_numbers() {
        assert_eq!(short(1.0), "1");
        assert_eq!(short(2.0), "2");
        assert_eq!(short(1234.56), "1235");
        assert_eq!(short(0.000316227), "0.0003162");
        assert_eq!(short(2.5e-9), "2.5e-9");
        assert_eq!(short(1e-5), "1e-5");
        assert_eq!(short(1.2e-7), "1.2e-7");
        assert_eq!(short(-1.0), "-1");
        assert_eq!(short(f64::INFINITY), "inf");
        assert_eq!(short(3e10), "3e10");
    }

    fn fmt(x: f64, p: Option<usize>) -> String {
        let mut out = Vec::new();
        NumberFormat::new(p).write(&mut out, x);
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn shortest() {
        assert_eq!(fmt(1.0, None), "1");
        assert_eq!(fmt(-0.0, None), "0");
        assert_eq!(fmt(0.5, None), "0.5");
        assert_eq!(fmt(-1e-7, None), "-1e-7");
        assert_eq!(fmt(6.123233995736766e-17, None), "6.123233995736766e-17");
        assert_eq!(fmt(180.0, None), "180");
        assert_eq!(
            fmt(std::f64::consts::FRAC_1_SQRT_2, None),
            "0.7071067811865476"
        );
        assert_eq!(fmt(5e-324, None), "5e-324");
    }

    #[test]
    fn rounded() {
        assert_eq!(fmt(std::f64::consts::FRAC_1_SQRT_2, Some(3)), "0.707");
        assert_eq!(fmt(1.0, Some(3)), "1");
        assert_eq!(fmt(-1e-9, Some(3)), "0");
        assert_eq!(fmt(-0.25, Some(1)), "-0.2");
        assert_eq!(fmt(89.99999, Some(2)), "90");
        assert_eq!(fmt(-0.4, Some(0)), "0");
        assert_eq!(fmt(12.0, Some(0)), "12");
    }

    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(20000))]

        #[test]
        fn shortest_output_reads_back_exactly(x in prop::num::f64::NORMAL | prop::num::f64::SUBNORMAL | prop::num::f64::ZERO) {
            let s = fmt(x, None);
            let back: f64 = s.parse().unwrap();
            prop_assert_eq!(back, if x == 0.0 { 0.0 } else { x });
            prop_assert!(!s.starts_with("-0") || s.starts_with("-0."), "{}", s);
            prop_assert!(!s.ends_with(".0"), "{}", s);
        }

        #[test]
        fn rounded_output_is_never_minus_zero(x in -1.0f64..1.0, p in 0usize..6) {
            let s = fmt(x * 1e-3, Some(p));
            let negative_zero = s.starts_with('-') && s[1..].chars().all(|c| c == '0' || c == '.');
            prop_assert!(!negative_zero, "{}", s);
        }
    }
}
