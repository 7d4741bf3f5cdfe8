//! Numbers as users write them: `1.5`, `-0.25`, `1e-7`, an angle with its unit (`90deg`, `90°`,
//! `1.5708rad`), and lists of them separated by white space and/or commas.

use crate::rotation::AngleUnit;

/// One parsed value: a finite number and the unit written after it, if any.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Value {
    pub number: f64,
    /// The unit suffix, where one was written.
    pub unit: Option<AngleUnit>,
}

impl Value {
    /// A plain number with no unit.
    pub const fn plain(number: f64) -> Value {
        Value { number, unit: None }
    }
}

/// Why a token is not a value.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ValueError {
    /// Empty text.
    #[error("an empty value")]
    Empty,
    /// Not a decimal number.
    #[error("'{0}' is not a number")]
    NotANumber(String),
    /// Too large for a 64-bit float.
    #[error("'{0}' is out of range for a 64-bit float")]
    OutOfRange(String),
    /// NaN or infinity, written as such.
    #[error("'{0}' is not a finite number")]
    NotFinite(String),
}

/// A token as messages quote it: at most 40 characters, a longer one cut with "…".
fn quote(token: &str) -> String {
    let shown = match token.char_indices().nth(40) {
        Some((i, _)) => format!("{}…", &token[..i]),
        None => token.to_string(),
    };
    // A character that shows as nothing (a control, a zero-width space, a byte order mark) is
    // shown by its code, so that '\u{200b}1' does not read as '1'.
    let invisible = |c: char| {
        c.is_control()
            || matches!(c, '\u{a0}' | '\u{ad}' | '\u{2000}'..='\u{200f}' | '\u{2028}'..='\u{202f}' | '\u{205f}'..='\u{206f}' | '\u{feff}')
    };
    shown
        .chars()
        .map(|c| match invisible(c) {
            true => c.escape_unicode().to_string(),
            false => c.to_string(),
        })
        .collect()
}

/// Parses one value: a decimal number (the sign may also be U+2212 −), optionally followed by `deg`,
/// `°` or `rad`.
pub fn parse_value(token: &str) -> Result<Value, ValueError> {
    let (number, unit) = split_unit(token);
    if number.is_empty() {
        return Err(if token.is_empty() {
            ValueError::Empty
        } else {
            ValueError::NotANumber(quote(token))
        });
    }
    let x = parse_number(number).ok_or_else(|| ValueError::NotANumber(quote(token)))?;
    if !x.is_finite() {
        // Rust accepts "inf", "nan" and "infinity"; a number that overflows has digits instead.
        return Err(if number.bytes().any(|b| b.is_ascii_digit()) {
            ValueError::OutOfRange(quote(token))
        } else {
            ValueError::NotFinite(quote(token))
        });
    }
    Ok(Value { number: x, unit })
}

/// Parses one value from bytes (a CSV field): [`parse_value`], with a quick path for a plain decimal
/// number, which most fields are.
#[inline(always)]
pub fn parse_field(field: &[u8]) -> Result<Value, ValueError> {
    // Fields are seldom padded: an end above b' ' is no ASCII white space, and needs no trimming.
    let field = match (field.first(), field.last()) {
        (Some(&a), Some(&b)) if a > b' ' && b > b' ' => field,
        _ => field.trim_ascii(),
    };
    // A value ending in a digit has no unit; fast-float2 reads what std reads, to the same f64.
    if field.last().is_some_and(u8::is_ascii_digit) {
        if let Ok(x) = fast_float2::parse::<f64, _>(field) {
            if x.is_finite() {
                return Ok(Value::plain(x));
            }
        }
    }
    parse_field_slowly(field)
}

/// [`parse_field`] of what the quick path does not read: units, U+2212, errors.
#[cold]
#[inline(never)]
fn parse_field_slowly(field: &[u8]) -> Result<Value, ValueError> {
    match std::str::from_utf8(field) {
        Ok(text) => parse_value(text),
        Err(_) => Err(ValueError::NotANumber(quote(&String::from_utf8_lossy(
            field,
        )))),
    }
}

/// Parses a plain number (no unit), as option values such as `--tolerance` are written.
pub fn parse_plain(token: &str) -> Result<f64, ValueError> {
    match parse_value(token)? {
        Value { number, unit: None } => Ok(number),
        _ => Err(ValueError::NotANumber(quote(token))),
    }
}

fn split_unit(token: &str) -> (&str, Option<AngleUnit>) {
    if let Some(rest) = token.strip_suffix('°') {
        return (rest, Some(AngleUnit::Degrees));
    }
    let n = token.len();
    if n > 3 && token.is_char_boundary(n - 3) {
        let (rest, suffix) = token.split_at(n - 3);
        if suffix.eq_ignore_ascii_case("deg") {
            return (rest, Some(AngleUnit::Degrees));
        }
        if suffix.eq_ignore_ascii_case("rad") {
            return (rest, Some(AngleUnit::Radians));
        }
    }
    (token, None)
}

fn parse_number(s: &str) -> Option<f64> {
    match s.strip_prefix('−') {
        Some(rest) if !rest.starts_with(['+', '-']) => rest.parse::<f64>().ok().map(|x| -x),
        Some(_) => None,
        None => s.parse::<f64>().ok(),
    }
}

/// The tokens of a list of values: split at white space, commas, brackets and parentheses (numpy's
/// `[[1. 0. 0.] [0. 1. 0.] ...]`, a tuple `(1, 2, 3)`), empty pieces dropped.
pub fn tokens(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| matches!(c, ',' | '[' | ']' | '(' | ')') || c.is_whitespace())
        .filter(|t| !t.is_empty())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numbers_and_units() {
        let v = |s| parse_value(s).unwrap();
        assert_eq!(v("1.5"), Value::plain(1.5));
        assert_eq!(v("-0.25"), Value::plain(-0.25));
        assert_eq!(v("−2"), Value::plain(-2.0));
        assert_eq!(v("+3e-3"), Value::plain(3e-3));
        assert_eq!(v("90deg").unit, Some(AngleUnit::Degrees));
        assert_eq!(v("90DEG").number, 90.0);
        assert_eq!(
            v("−90°"),
            Value {
                number: -90.0,
                unit: Some(AngleUnit::Degrees)
            }
        );
        assert_eq!(
            v("1.2rad"),
            Value {
                number: 1.2,
                unit: Some(AngleUnit::Radians)
            }
        );
        assert_eq!(v("1e-320").number, 1e-320);
    }

    #[test]
    fn rejects() {
        for bad in [
            "abc", "0x10", "1_000", "١٢٣", "deg", "°", "1,5", "--1", "−-1", "1 deg",
        ] {
            assert!(
                matches!(parse_value(bad), Err(ValueError::NotANumber(_))),
                "{bad}: {:?}",
                parse_value(bad)
            );
        }
        assert_eq!(parse_value(""), Err(ValueError::Empty));
        assert!(matches!(
            parse_value("1e309"),
            Err(ValueError::OutOfRange(_))
        ));
        assert!(matches!(parse_value("-inf"), Err(ValueError::NotFinite(_))));
        assert!(matches!(parse_value("NaN"), Err(ValueError::NotFinite(_))));
        assert!(matches!(
            parse_plain("1deg"),
            Err(ValueError::NotANumber(_))
        ));
    }

    #[test]
    fn fields_parse_as_values() {
        assert_eq!(parse_field(b" 1.5 "), Ok(Value::plain(1.5)));
        // Padded at one end only, with any ASCII white space.
        for padded in [&b"\t1.5"[..], b"1.5\r", b"1.5 ", b"\x0c1.5", b"\n1.5\n"] {
            assert_eq!(parse_field(padded), Ok(Value::plain(1.5)), "{padded:?}");
        }
        assert_eq!(parse_field(b""), Err(ValueError::Empty));
        assert_eq!(parse_field(b"  "), Err(ValueError::Empty));
        assert_eq!(
            parse_field(b"90deg").unwrap().unit,
            Some(AngleUnit::Degrees)
        );
        assert!(matches!(
            parse_field(b"0x10"),
            Err(ValueError::NotANumber(_))
        ));
        assert!(matches!(
            parse_field(b"1_000"),
            Err(ValueError::NotANumber(_))
        ));
        assert!(matches!(
            parse_field(b"1e999"),
            Err(ValueError::OutOfRange(_))
        ));
        assert!(matches!(
            parse_field(b"\xff1"),
            Err(ValueError::NotANumber(_))
        ));
        assert_eq!(parse_field(b""), Err(ValueError::Empty));
    }

    #[test]
    fn long_tokens_are_cut_in_messages() {
        let long = "x".repeat(1000);
        let e = parse_value(&long).unwrap_err().to_string();
        assert_eq!(e, format!("'{}…' is not a number", "x".repeat(40)));
        let e = parse_value("\u{200b}1\0").unwrap_err().to_string();
        assert_eq!(e, "'\\u{200b}1\\u{0}' is not a number");
    }

    #[test]
    fn token_lists() {
        let t: Vec<_> = tokens(" 1, 0 ,0\t0,").collect();
        assert_eq!(t, ["1", "0", "0", "0"]);
        let t: Vec<_> = tokens("[[1., -2.5e-3], (3, 4)]").collect();
        assert_eq!(t, ["1.", "-2.5e-3", "3", "4"]);
    }

    use proptest::prelude::*;

    proptest! {
        #[test]
        fn any_text_parses_or_fails_without_panic(s in "\\PC*") {
            if let Ok(v) = parse_value(&s) {
                prop_assert!(v.number.is_finite());
            }
        }

        /// The quick path of CSV fields agrees with the general one, on number-like text of every shape.
        #[test]
        fn fields_agree_with_values(s in "[-+]?[0-9]{0,20}(\\.[0-9]{0,20})?([eE][-+]?[0-9]{1,3})?") {
            let general = parse_value(&s).map(|v| v.number.to_bits()).ok();
            let quick = parse_field(s.as_bytes()).map(|v| v.number.to_bits()).ok();
            prop_assert_eq!(quick, general, "{}", s);
        }

        #[test]
        fn numbers_read_back(x in prop::num::f64::NORMAL, unit in prop::sample::select(vec!["", "deg", "°", "rad"])) {
            let v = parse_value(&format!("{x:e}{unit}")).unwrap();
            prop_assert_eq!(v.number, x);
        }
    }
}
