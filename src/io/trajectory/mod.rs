//! Trajectory files, one pose per line: TUM (`timestamp tx ty tz qx qy qz qw`, white space, seconds),
//! KITTI (the 12 values of the 3×4 pose, row-major, no timestamp) and EuRoC (CSV,
//! `#timestamp [ns],p_x,p_y,p_z,q_w,q_x,q_y,q_z`, further columns ignored). Lines starting with `#` and
//! blank lines are skipped (a EuRoC header starts with `#`, and so does the comment line a TUM file
//! written by `rot` starts with); a header before the first pose that names the columns in another
//! order than the format's is an error, and EuRoC's header is read without its `#` too.
//!
//! Timestamps pass through as written; between seconds (TUM) and nanoseconds (EuRoC) they are converted
//! exactly, as decimals (`stamp.rs`). The reader warns where they are not in time order, or look like
//! another unit than the format's; the writer where it rounds digits past the nanosecond.

mod header;

pub use header::is_euroc_header;

use super::lines::Lines;
use super::sink::Sink;
use super::stamp::{push_stamp, Converted, Decimal, StampUnit};
use super::{BeforeRead, Fields, Format, Layout, RawInput, Record, RecordError};
use crate::diag::{Error, ErrorKind, Location, Warning};
use crate::value::{parse_field, Value};
use std::io::{self, Write};

/// The header a EuRoC file starts with.
pub const EUROC_HEADER: &str = "#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],\
q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []";

/// The comment line a TUM file written by `rot` starts with.
pub const TUM_HEADER: &str = "# timestamp tx ty tz qx qy qz qw";

/// Reads a trajectory file one line at a time, reusing its buffers.
pub struct TrajectoryReader {
    lines: Lines,
    format: Format,
    fields: Vec<(usize, usize)>,
    /// The unit of the timestamps (none for KITTI).
    unit: Option<StampUnit>,
    /// The last valid timestamp, to tell the order, and its text as written.
    previous: Option<Decimal>,
    previous_text: Vec<u8>,
    /// The first valid timestamp read where none was before it.
    first: Option<Decimal>,
    warnings: Vec<Warning>,
    /// Whether a pose has been read: the lines before the first are checked as a header.
    begun: bool,
}

impl TrajectoryReader {
    /// Reads `input` (called `what` in messages) in `format`: tum, kitti or euroc.
    pub fn new(input: RawInput, what: &str, format: Format) -> TrajectoryReader {
        TrajectoryReader {
            lines: Lines::new(input, what),
            format,
            fields: Vec::with_capacity(16),
            unit: format.stamp_unit(),
            previous: None,
            previous_text: Vec::new(),
            first: None,
            warnings: Vec::new(),
            begun: false,
        }
    }

    /// A reader of `input`, the rest of this reader's stream after `lines` lines, whose last valid
    /// timestamp before was `previous` (its decimal and text), where one is known.
    pub fn resume(
        &self,
        input: RawInput,
        lines: u64,
        previous: Option<(Decimal, Vec<u8>)>,
    ) -> TrajectoryReader {
        let (previous, previous_text) = previous.unzip();
        TrajectoryReader {
            lines: Lines::resumed(input, self.lines.what(), lines),
            format: self.format,
            fields: Vec::with_capacity(16),
            unit: self.unit,
            previous,
            previous_text: previous_text.unwrap_or_default(),
            first: None,
            warnings: Vec::new(),
            begun: true,
        }
    }

    /// The lines read.
    pub fn lines(&self) -> &Lines {
        &self.lines
    }

    /// The lines read, to detach.
    pub fn lines_mut(&mut self) -> &mut Lines {
        &mut self.lines
    }

    /// The first valid timestamp read where none was before it (of a reader resumed with none
    /// known: its first).
    pub fn first_stamp(&self) -> Option<Decimal> {
        self.first
    }

    /// The last valid timestamp read, its decimal and text, which the next must follow.
    pub fn previous(&self) -> Option<(Decimal, Vec<u8>)> {
        self.previous.map(|p| (p, self.previous_text.clone()))
    }

    /// Reads the timestamps in `unit` rather than the format's (a TUM file of nanoseconds).
    pub fn with_stamp_unit(mut self, unit: StampUnit) -> TrajectoryReader {
        self.unit = Some(unit);
        self
    }

    /// The unit of the timestamps; none in KITTI files.
    pub fn stamp_unit(&self) -> Option<StampUnit> {
        self.unit
    }

    /// Advances to the next line that holds a pose; `None` at the end of the input.
    pub fn next_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        self.warnings.clear();
        let at = if self.begun {
            self.lines.next_record(before)?
        } else {
            self.first_record(before)?
        };
        match at {
            Some(_) => self.split(),
            // No fields at the end: the last line is gone from the buffer.
            None => self.fields.clear(),
        }
        Ok(at)
    }

    /// Advances to the first line that holds a pose. A header before it (TUM's comment, EuRoC's
    /// `#timestamp` line, or that line without its `#`) that names the pose's columns in another
    /// order than the format's is an error: the poses would be read wrong.
    fn first_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        self.begun = true;
        while self.lines.next_line(before)? {
            let at = Location::Line(self.lines.number());
            let text = self.lines.line.trim_ascii();
            if text.is_empty() {
                continue;
            }
            let names = match text.strip_prefix(b"#") {
                Some(comment) => comment,
                None if self.format != Format::Kitti && text[0].is_ascii_alphabetic() => text,
                None => return Ok(Some(at)),
            };
            let is_header = header::check(self.format, names, at)?;
            if !is_header && !text.starts_with(b"#") {
                return Ok(Some(at)); // a line of words that is no header: a bad pose
            }
        }
        Ok(None)
    }

    /// Splits the current line into fields: at white space, or at commas for EuRoC.
    fn split(&mut self) {
        self.fields.clear();
        let line = &self.lines.line;
        if self.format == Format::Euroc {
            let end = line.trim_ascii_end().len();
            let mut start = 0;
            for i in memchr::memchr_iter(b',', &line[..end]) {
                self.fields.push((start, i));
                start = i + 1;
            }
            self.fields.push((start, end));
        } else {
            // White space within a line is spaces and tabs (and, rarely, a form feed or a CR, which
            // the slow path below splits at).
            let text = line.trim_ascii();
            let offset = line.len() - line.trim_ascii_start().len();
            if memchr::memchr2(b'\x0c', b'\r', text).is_none() {
                let mut start = 0;
                for i in memchr::memchr2_iter(b' ', b'\t', text) {
                    if i > start {
                        self.fields.push((offset + start, offset + i));
                    }
                    start = i + 1;
                }
                if start < text.len() {
                    self.fields.push((offset + start, offset + text.len()));
                }
                return;
            }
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

    /// The timestamp of the current line as written; none in KITTI files.
    fn stamp(&self) -> Option<&[u8]> {
        (self.format != Format::Kitti && !self.fields.is_empty()).then(|| self.field(0))
    }

    /// The current record: a timestamp, and no other fields.
    #[inline]
    pub fn record(&self) -> Record<'_> {
        Record {
            fields: Fields::None,
            stamp: self.stamp().zip(self.stamp_unit()),
        }
    }

    /// A warning about the current line's timestamp.
    pub fn warning(&mut self) -> Option<Warning> {
        self.warnings.pop()
    }

    /// The pose's values of the current line: tx ty tz qx qy qz qw (TUM), tx ty tz qw qx qy qz (EuRoC),
    /// or the 12 values of the 3×4 pose (KITTI).
    pub fn values(&mut self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        let n = self.fields.len();
        let (first, count) = match self.format {
            Format::Tum | Format::Euroc => (1, 8),
            Format::Kitti | Format::Text | Format::Csv | Format::Json => (0, 12),
        };
        let short = n < count || (n > count && self.format != Format::Euroc);
        if short {
            let layout = match self.format {
                Format::Tum => &TUM_HEADER[2..],
                Format::Euroc => header::EUROC_LINE,
                Format::Kitti | Format::Text | Format::Csv | Format::Json => {
                    "r11 r12 r13 tx r21 r22 r23 ty r31 r32 r33 tz"
                }
            };
            return Err(RecordError::new(
                ErrorKind::WrongCount,
                format!(
                    "a {} line has {count} fields ({layout}), got {n}",
                    self.format.name()
                ),
            ));
        }
        if self.format != Format::Kitti {
            let (s, e) = self.fields[0];
            let stamp = self.lines.line[s..e].trim_ascii();
            let nanoseconds = self.unit == Some(StampUnit::Nanoseconds);
            let decimal = match nanoseconds {
                true if !stamp.iter().all(u8::is_ascii_digit) => None,
                _ => Decimal::parse(stamp),
            };
            let Some(decimal) = decimal else {
                return Err(RecordError::new(
                    ErrorKind::BadValue,
                    format!(
                        "timestamp: '{}' is not {}",
                        String::from_utf8_lossy(stamp),
                        if nanoseconds {
                            "a whole number of nanoseconds"
                        } else {
                            "a number of seconds"
                        }
                    ),
                ));
            };
            let text = || String::from_utf8_lossy(stamp).into();
            if !nanoseconds {
                if let Some(looks_like) = decimal.unit_it_looks_like() {
                    self.warnings.push(Warning::StampUnit {
                        stamp: text(),
                        looks_like,
                    });
                }
            }
            match self.previous {
                Some(p) if out_of_order(decimal, p) => self.warnings.push(Warning::StampOrder {
                    stamp: text(),
                    previous: String::from_utf8_lossy(&self.previous_text).into(),
                }),
                Some(_) => {}
                None => self.first = Some(decimal),
            }
            self.previous = Some(decimal);
            self.previous_text.clear();
            self.previous_text.extend_from_slice(stamp);
        }
        for i in first..count {
            let v = parse_field(self.field(i)).map_err(|e| {
                RecordError::new(ErrorKind::BadValue, format!("field {}: {e}", i + 1))
            })?;
            if v.unit.is_some() {
                return Err(RecordError::new(
                    ErrorKind::BadValue,
                    format!("field {}: a pose's values take no unit", i + 1),
                ));
            }
            values.push(v);
        }
        Ok(())
    }
}

/// Whether the timestamp `stamp` is out of order after `previous` (not after it).
pub fn out_of_order(stamp: Decimal, previous: Decimal) -> bool {
    stamp <= previous
}

/// Writes trajectory lines: a timestamp (the record's, converted to the format's unit, or its index
/// where it has none) and the pose's values.
pub struct TrajectoryWriter {
    pub(super) sink: Sink,
    format: Format,
    layout: Layout,
    /// Records written so far: the timestamp of a record that has none.
    index: u64,
    /// Whether a record was written with its index for a timestamp.
    index_used: bool,
    warning: Option<Warning>,
}

impl TrajectoryWriter {
    /// A writer of `format` (tum, kitti or euroc) into `sink`.
    pub fn new(format: Format, sink: Sink, layout: Layout) -> TrajectoryWriter {
        TrajectoryWriter {
            sink,
            format,
            layout,
            index: 0,
            index_used: false,
            warning: None,
        }
    }

    /// A writer like this one into a sink in memory, after `index` records.
    pub fn fork(&self, index: u64) -> TrajectoryWriter {
        TrajectoryWriter {
            sink: self.sink.memory(),
            format: self.format,
            layout: self.layout.clone(),
            index,
            index_used: false,
            warning: None,
        }
    }

    /// How many records were written, and whether one was written with that number for its
    /// timestamp since [`TrajectoryWriter::fork`] (or the writer's start).
    pub fn index(&self) -> (u64, bool) {
        (self.index, self.index_used)
    }

    /// Says `index` records were written (by the writers of a parallel run).
    pub fn set_index(&mut self, index: u64) {
        self.index = index;
        self.index_used = false;
    }

    /// A warning about the last record written.
    pub fn warning(&mut self) -> Option<Warning> {
        self.warning.take()
    }

    /// Writes one record.
    #[inline]
    pub fn record(&mut self, record: &Record, results: Option<&[f64]>) -> io::Result<()> {
        if self.index == 0 && self.format != Format::Kitti {
            let header = match self.format {
                Format::Euroc => EUROC_HEADER,
                _ => TUM_HEADER,
            };
            self.sink.buf.extend_from_slice(header.as_bytes());
            self.sink.buf.push(b'\n');
            self.sink.commit();
        }
        let buf = &mut self.sink.buf;
        let separator = if self.format == Format::Euroc {
            b','
        } else {
            b' '
        };
        if let Some(to) = self.format.stamp_unit() {
            match record.stamp {
                Some((stamp, from)) => {
                    if push_stamp(buf, stamp, from, to) == Converted::Rounded {
                        self.warning = Some(Warning::StampRounded {
                            stamp: String::from_utf8_lossy(stamp).into(),
                        });
                    }
                }
                None => {
                    self.index_used = true;
                    write!(buf, "{}", self.index).expect("writing to a Vec cannot fail")
                }
            }
            if results.is_some() {
                buf.push(separator);
            }
        }
        self.index += 1;
        if let Some(values) = results {
            self.sink.results(&self.layout.items, values, separator);
        }
        self.sink.buf.push(b'\n');
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn reader(text: &str, format: Format) -> TrajectoryReader {
        TrajectoryReader::new(
            Box::new(std::io::Cursor::new(text.to_string())),
            "t",
            format,
        )
    }

    #[test]
    fn lines_split_and_check() {
        let text = "# comment\n\n1.5 1 2 3 0 0 0 1\n2.5  1\t2 3 0 0 0 1 9\nx 1 2 3 0 0 0 1\n";
        let mut r = reader(text, Format::Tum);
        let mut v = Vec::new();
        assert_eq!(r.next_record(&mut ()).unwrap(), Some(Location::Line(3)));
        r.values(&mut v).unwrap();
        assert_eq!(r.record().stamp, Some((&b"1.5"[..], StampUnit::Seconds)));
        let numbers: Vec<f64> = v.iter().map(|x| x.number).collect();
        assert_eq!(numbers, [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0]);
        assert_eq!(r.next_record(&mut ()).unwrap(), Some(Location::Line(4)));
        let e = r.values(&mut v).unwrap_err();
        assert_eq!(
            e.message,
            "a TUM line has 8 fields (timestamp tx ty tz qx qy qz qw), got 9"
        );
        r.next_record(&mut ()).unwrap();
        let e = r.values(&mut v).unwrap_err();
        assert_eq!(e.message, "timestamp: 'x' is not a number of seconds");
        assert_eq!(r.next_record(&mut ()).unwrap(), None);

        let text = "#timestamp [ns],p_x\n1403636579758555392,1,2,3,1,0,0,0,0.1,0.2\n";
        let mut r = reader(text, Format::Euroc);
        assert_eq!(r.next_record(&mut ()).unwrap(), Some(Location::Line(2)));
        r.values(&mut v).unwrap();
        assert_eq!(
            r.record().stamp,
            Some((&b"1403636579758555392"[..], StampUnit::Nanoseconds))
        );
        assert_eq!(v.len(), 7);
        assert_eq!(v[3].number, 1.0);

        let mut r = reader("1 0 0 0 0 1 0 0 0 0 1\n", Format::Kitti);
        r.next_record(&mut ()).unwrap();
        assert_eq!(r.record().stamp, None);
        assert_eq!(r.values(&mut v).unwrap_err().kind, ErrorKind::WrongCount);
    }

    #[test]
    fn writers_give_their_header_and_timestamps() {
        use crate::io::sink::testing::sink;
        use crate::io::Item;
        let layout = |form: crate::form::Form| Layout {
            items: vec![*form.item()],
            keep_input: false,
            delimiter: b',',
            header: true,
            labelled: false,
            precision: None,
        };
        let pose = [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0];
        for (format, stamp, line) in [
            (
                Format::Tum,
                Some(&b"1.403715529112143517e+09"[..]),
                "1.403715529112143517e+09 1 2 3 0 0 0 1",
            ),
            (Format::Tum, None, "0 1 2 3 0 0 0 1"),
            (
                Format::Euroc,
                Some(b"1.403715529112143517e+09"),
                "1403715529112143517,1,2,3,0,0,0,1",
            ),
        ] {
            let (s, out) = sink();
            let mut w = TrajectoryWriter::new(
                format,
                s,
                layout(crate::form::Form::of_trajectory(format).unwrap()),
            );
            let record = Record {
                fields: Fields::None,
                stamp: stamp.map(|s| (s, StampUnit::Seconds)),
            };
            w.record(&record, Some(&pose)).unwrap();
            assert_eq!(w.warning(), None);
            w.sink.flush().unwrap();
            let header = if format == Format::Tum {
                TUM_HEADER
            } else {
                EUROC_HEADER
            };
            assert_eq!(out.text(), format!("{header}\n{line}\n"));
        }
        // Digits past the nanosecond: rounded, with a warning.
        let (s, out) = sink();
        let mut w = TrajectoryWriter::new(
            Format::Euroc,
            s,
            layout(crate::form::Form::Tq(crate::form::QuatOrder::ScalarFirst)),
        );
        let record = Record {
            fields: Fields::None,
            stamp: Some((b"0.0000000015", StampUnit::Seconds)),
        };
        w.record(&record, Some(&pose)).unwrap();
        assert!(matches!(w.warning(), Some(Warning::StampRounded { .. })));
        w.sink.flush().unwrap();
        assert!(out.text().ends_with("\n2,1,2,3,0,0,0,1\n"));
        // KITTI: no header, no timestamp.
        let (s, out) = sink();
        let mut w = TrajectoryWriter::new(Format::Kitti, s, layout(crate::form::Form::Pose34));
        w.record(
            &Record::NONE,
            Some(&[1.0, 0.0, 0.0, 5.0, 0.0, 1.0, 0.0, 6.0, 0.0, 0.0, 1.0, 7.0]),
        )
        .unwrap();
        w.sink.flush().unwrap();
        assert_eq!(out.text(), "1 0 0 5 0 1 0 6 0 0 1 7\n");
        let _ = Item::VECTOR;
    }

    #[test]
    fn lines_split_at_any_white_space() {
        for text in [
            "1.5 1 2 3 0 0 0 1\n",
            "  1.5\t1  2 3\t\t0 0 0 1 \r\n",
            "1.5 1 2\x0c3 0 0\r0 1",
        ] {
            let mut r = reader(text, Format::Tum);
            r.next_record(&mut ()).unwrap();
            let mut v = Vec::new();
            r.values(&mut v).unwrap();
            let numbers: Vec<f64> = v.iter().map(|x| x.number).collect();
            assert_eq!(numbers, [1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0], "{text:?}");
            assert_eq!(r.record().stamp.unwrap().0, b"1.5");
        }
    }

    #[test]
    fn timestamps_out_of_order_or_in_another_unit_are_warned_about() {
        let text = "1.5 0 0 0 0 0 0 1\n1.5e0 0 0 0 0 0 0 1\n1.4 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n\
                    1403636579763555584 0 0 0 0 0 0 1\n";
        let mut r = reader(text, Format::Tum);
        let mut v = Vec::new();
        let mut warnings = Vec::new();
        while r.next_record(&mut ()).unwrap().is_some() {
            r.values(&mut v).unwrap();
            warnings.push(
                std::iter::from_fn(|| r.warning())
                    .map(|w| w.kind())
                    .collect::<Vec<_>>(),
            );
        }
        use crate::diag::WarningKind::*;
        assert_eq!(
            warnings,
            [
                vec![],
                vec![StampOrder],
                vec![StampOrder],
                vec![],
                vec![StampUnit]
            ]
        );
    }
}
