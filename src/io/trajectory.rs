//! Trajectory files, one pose per line: TUM (`timestamp tx ty tz qx qy qz qw`, white space, seconds),
//! KITTI (the 12 values of the 3×4 pose, row-major, no timestamp) and EuRoC (CSV,
//! `#timestamp [ns],p_x,p_y,p_z,q_w,q_x,q_y,q_z`, further columns ignored). Lines starting with `#` and
//! blank lines are skipped (a EuRoC header starts with `#`).
//!
//! Timestamps pass through as written; between seconds (TUM) and nanoseconds (EuRoC) they are converted
//! digit by digit, exactly.

use super::text::Lines;
use super::{Format, RecordError};
use crate::diag::{Error, Location};
use crate::value::{parse_field, Value};
use std::io::Read;

/// The header a EuRoC file starts with.
pub const EUROC_HEADER: &str = "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],\
q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []";

/// Reads a trajectory file one line at a time, reusing its buffers.
pub struct TrajectoryReader<R> {
    lines: Lines<R>,
    format: Format,
    fields: Vec<(usize, usize)>,
}

/// The unit of a timestamp as written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StampUnit {
    /// Seconds, a decimal (TUM).
    Seconds,
    /// Nanoseconds, an integer (EuRoC).
    Nanoseconds,
}

impl<R: Read> TrajectoryReader<R> {
    /// Reads `input` (called `what` in messages) in `format`: tum, kitti or euroc.
    pub fn new(input: R, what: &str, format: Format) -> TrajectoryReader<R> {
        TrajectoryReader {
            lines: Lines::new(input, what),
            format,
            fields: Vec::with_capacity(16),
        }
    }

    /// Whether the next read has to wait for the operating system.
    pub fn would_wait(&self) -> bool {
        self.lines.would_wait()
    }

    /// Advances to the next line that holds a pose; `None` at the end of the input.
    pub fn next_record(&mut self) -> Result<Option<Location>, Error> {
        let at = self.lines.next_record()?;
        if at.is_some() {
            self.split();
        }
        Ok(at)
    }

    /// Splits the current line into fields: at white space, or at commas for EuRoC.
    fn split(&mut self) {
        self.fields.clear();
        let line = &self.lines.line;
        if self.format == Format::Euroc {
            let end = line.trim_ascii_end().len();
            let mut start = 0;
            for (i, _) in line[..end].iter().enumerate().filter(|(_, b)| **b == b',') {
                self.fields.push((start, i));
                start = i + 1;
            }
            self.fields.push((start, end));
        } else {
            let mut start = None;
            for (i, b) in line.iter().enumerate() {
                match (b.is_ascii_whitespace(), start) {
                    (true, Some(s)) => {
                        self.fields.push((s, i));
                        start = None;
                    }
                    (false, None) => start = Some(i),
                    _ => {}
                }
            }
            if let Some(s) = start {
                self.fields.push((s, line.len()));
            }
        }
    }

    fn field(&self, i: usize) -> &[u8] {
        let (s, e) = self.fields[i];
        self.lines.line[s..e].trim_ascii()
    }

    /// The pose's values of the current line: tx ty tz qx qy qz qw (TUM), tx ty tz qw qx qy qz (EuRoC),
    /// or the 12 values of the 3×4 pose (KITTI).
    pub fn values(&self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        let n = self.fields.len();
        let (first, count, layout) = match self.format {
            Format::Tum => (1, 8, "timestamp tx ty tz qx qy qz qw"),
            Format::Euroc => (1, 8, "timestamp [ns], p x y z, q w x y z"),
            _ => (0, 12, "r11 r12 r13 tx r21 r22 r23 ty r31 r32 r33 tz"),
        };
        let short = n < count || (n > count && self.format != Format::Euroc);
        if short {
            return Err(RecordError::new(
                "wrong number of values",
                format!(
                    "a {} line has {count} fields ({layout}), got {n}",
                    self.format.name()
                ),
            ));
        }
        if let Some(stamp) = self.stamp() {
            let ok = match self.format {
                Format::Euroc => !stamp.is_empty() && stamp.iter().all(u8::is_ascii_digit),
                _ => parse_field(stamp).is_ok_and(|v| v.unit.is_none()),
            };
            if !ok {
                return Err(RecordError::new(
                    "bad value",
                    format!(
                        "timestamp: '{}' is not {}",
                        String::from_utf8_lossy(stamp),
                        if self.format == Format::Euroc {
                            "a whole number of nanoseconds"
                        } else {
                            "a number of seconds"
                        }
                    ),
                ));
            }
        }
        for i in first..count {
            let v = parse_field(self.field(i))
                .map_err(|e| RecordError::new("bad value", format!("field {}: {e}", i + 1)))?;
            if v.unit.is_some() {
                return Err(RecordError::new(
                    "bad value",
                    format!("field {}: a pose's values take no unit", i + 1),
                ));
            }
            values.push(v);
        }
        Ok(())
    }

    /// The timestamp of the current line as written, and its unit; none in KITTI files.
    pub fn stamp(&self) -> Option<&[u8]> {
        (self.format != Format::Kitti && !self.fields.is_empty()).then(|| self.field(0))
    }

    /// The name of the timestamp column that CSV and JSON output give the timestamps: `timestamp`
    /// (seconds, TUM) or `timestamp_ns` (EuRoC); none for KITTI.
    pub fn stamp_name(&self) -> Option<&'static str> {
        match self.format {
            Format::Kitti => None,
            _ => Some(self.stamp_unit().column()),
        }
    }

    /// The unit of the timestamps.
    pub fn stamp_unit(&self) -> StampUnit {
        if self.format == Format::Euroc {
            StampUnit::Nanoseconds
        } else {
            StampUnit::Seconds
        }
    }
}

impl StampUnit {
    /// The name of a CSV column or JSON key of timestamps in this unit.
    pub fn column(&self) -> &'static str {
        match self {
            StampUnit::Seconds => "timestamp",
            StampUnit::Nanoseconds => "timestamp_ns",
        }
    }
}

/// The column of a CSV header that holds timestamps (`timestamp` in seconds, `timestamp_ns`), as CSV
/// output of a trajectory writes them, so that TUM or EuRoC output can take them back.
pub fn stamp_column(names: &[String]) -> Option<(usize, StampUnit)> {
    [StampUnit::Seconds, StampUnit::Nanoseconds]
        .into_iter()
        .find_map(|unit| Some((names.iter().position(|n| n == unit.column())?, unit)))
}

/// The timestamp member of a JSON object (`"timestamp"` in seconds, `"timestamp_ns"`), as JSON output
/// of a trajectory writes it: its text, without quotes where it is a string.
pub fn json_stamp<'a>(
    text: &'a [u8],
    members: &[super::json::Member],
) -> Option<(&'a [u8], StampUnit)> {
    [StampUnit::Seconds, StampUnit::Nanoseconds]
        .into_iter()
        .find_map(|unit| {
            let m = members.iter().find(|m| {
                let key = &text[m.key.0..m.key.1];
                key.len() == unit.column().len() + 2
                    && &key[1..key.len() - 1] == unit.column().as_bytes()
            })?;
            let value = &text[m.value.0..m.value.1];
            let value = value
                .strip_prefix(b"\"")
                .and_then(|v| v.strip_suffix(b"\""))
                .unwrap_or(value);
            Some((value, unit))
        })
}

/// Appends a timestamp written in `from` as one in `to`: seconds and nanoseconds are converted by
/// moving the decimal point, so no digit is lost (beyond the ninth decimal of a second).
pub fn push_stamp(out: &mut Vec<u8>, stamp: &[u8], from: StampUnit, to: StampUnit) {
    match (from, to) {
        (StampUnit::Seconds, StampUnit::Nanoseconds) => {
            let (whole, fraction) = match stamp.iter().position(|&b| b == b'.') {
                Some(i) => (&stamp[..i], &stamp[i + 1..]),
                None => (stamp, &b""[..]),
            };
            let plain = |d: &[u8]| d.iter().all(u8::is_ascii_digit);
            if !plain(whole) || !plain(fraction) {
                // A sign or an exponent: through f64, which is exact to about a microsecond today;
                // what is not a number at all (a CSV column of anything) is written as it is.
                match std::str::from_utf8(stamp)
                    .ok()
                    .and_then(|s| s.parse::<f64>().ok())
                {
                    Some(seconds) if seconds.is_finite() => {
                        out.extend_from_slice(format!("{:.0}", seconds * 1e9).as_bytes())
                    }
                    _ => out.extend_from_slice(stamp),
                }
                return;
            }
            let start = out.len();
            out.extend_from_slice(whole);
            let digits = fraction.len().min(9);
            out.extend_from_slice(&fraction[..digits]);
            out.resize(out.len() + 9 - digits, b'0');
            let zeros = out[start..].iter().take_while(|&&b| b == b'0').count();
            let zeros = zeros.min(out.len() - start - 1);
            out.drain(start..start + zeros);
        }
        (StampUnit::Nanoseconds, StampUnit::Seconds) if stamp.iter().all(u8::is_ascii_digit) => {
            let n = stamp.len();
            if n > 9 {
                out.extend_from_slice(&stamp[..n - 9]);
            } else {
                out.push(b'0');
            }
            let fraction = if n > 9 { &stamp[n - 9..] } else { stamp };
            let mut digits = vec![b'0'; 9 - fraction.len()];
            digits.extend_from_slice(fraction);
            while digits.last() == Some(&b'0') {
                digits.pop();
            }
            if !digits.is_empty() {
                out.push(b'.');
                out.extend_from_slice(&digits);
            }
        }
        _ => out.extend_from_slice(stamp),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn convert(stamp: &str, from: StampUnit, to: StampUnit) -> String {
        let mut out = Vec::new();
        push_stamp(&mut out, stamp.as_bytes(), from, to);
        String::from_utf8(out).unwrap()
    }

    #[test]
    fn stamps_convert_exactly() {
        use StampUnit::*;
        assert_eq!(
            convert("1305031102.175304", Seconds, Nanoseconds),
            "1305031102175304000"
        );
        assert_eq!(convert("0.5", Seconds, Nanoseconds), "500000000");
        assert_eq!(convert("12", Seconds, Nanoseconds), "12000000000");
        assert_eq!(convert("0", Seconds, Nanoseconds), "0");
        assert_eq!(convert("1.5e0", Seconds, Nanoseconds), "1500000000");
        assert_eq!(convert("soon", Seconds, Nanoseconds), "soon");
        assert_eq!(convert("-5", Nanoseconds, Seconds), "-5");
        assert_eq!(
            convert("1403636579758555392", Nanoseconds, Seconds),
            "1403636579.758555392"
        );
        assert_eq!(convert("1500000000", Nanoseconds, Seconds), "1.5");
        assert_eq!(convert("2000000000", Nanoseconds, Seconds), "2");
        assert_eq!(convert("42", Nanoseconds, Seconds), "0.000000042");
        assert_eq!(convert("0", Nanoseconds, Seconds), "0");
        assert_eq!(convert("1.25", Seconds, Seconds), "1.25");
        for ns in ["1403636579758555392", "1", "999999999", "1000000000"] {
            let s = convert(ns, Nanoseconds, Seconds);
            assert_eq!(convert(&s, Seconds, Nanoseconds), ns);
        }
    }

    #[test]
    fn lines_split_and_check() {
        let text = "# comment\n\n1.5 1 2 3 0 0 0 1\n2.5  1\t2 3 0 0 0 1 9\nx 1 2 3 0 0 0 1\n";
        let mut r = TrajectoryReader::new(text.as_bytes(), "t", Format::Tum);
        let mut v = Vec::new();
        assert_eq!(r.next_record().unwrap(), Some(Location::Line(3)));
        r.values(&mut v).unwrap();
        assert_eq!(r.stamp(), Some(&b"1.5"[..]));
        let numbers: Vec<f64> = v.iter().map(|x| x.number).collect();
        assert_eq!(numbers, [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(r.next_record().unwrap(), Some(Location::Line(4)));
        let e = r.values(&mut v).unwrap_err();
        assert_eq!(
            e.message,
            "a TUM line has 8 fields (timestamp tx ty tz qx qy qz qw), got 9"
        );
        r.next_record().unwrap();
        let e = r.values(&mut v).unwrap_err();
        assert_eq!(e.message, "timestamp: 'x' is not a number of seconds");
        assert_eq!(r.next_record().unwrap(), None);

        let text = "#timestamp [ns],p_x\n1403636579758555392,1,2,3,1,0,0,0,0.1,0.2\n";
        let mut r = TrajectoryReader::new(text.as_bytes(), "t", Format::Euroc);
        assert_eq!(r.next_record().unwrap(), Some(Location::Line(2)));
        r.values(&mut v).unwrap();
        assert_eq!(r.stamp(), Some(&b"1403636579758555392"[..]));
        assert_eq!(v.len(), 7);
        assert_eq!(v[3].number, 1.0);

        let mut r = TrajectoryReader::new("1 0 0 0 0 1 0 0 0 0 1\n".as_bytes(), "t", Format::Kitti);
        r.next_record().unwrap();
        assert_eq!(r.stamp(), None);
        assert_eq!(r.values(&mut v).unwrap_err().kind, "wrong number of values");
    }
}
