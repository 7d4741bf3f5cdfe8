//! The CSV reader: one buffer, records split in place, a header found once.

use super::{RawRecord, Span};
use crate::diag::{Error, ErrorKind, Location};
use crate::io::buffer::Buffer;
use crate::io::stamp::StampUnit;
use crate::io::{BeforeRead, Fields, Item, RawInput, Record, RecordError, Source};
use crate::value::{parse_field, Value};

/// The header, kept for the whole run.
#[derive(Clone)]
struct Header {
    bytes: Vec<u8>,
    spans: Vec<Span>,
}

/// Reads a CSV stream one record at a time. Records are read into one buffer and split in place:
/// nothing is copied or allocated per record.
pub struct CsvReader {
    input: Buffer,
    delimiter: u8,
    /// The current record: `input.buf[record.0..record.1]`, and its fields.
    record: (usize, usize),
    spans: Vec<Span>,
    header: Option<Header>,
    names: Vec<String>,
    /// The fields read, in the order of the values.
    read: Vec<usize>,
    /// The column of timestamps, and their unit.
    stamp: Option<(usize, StampUnit)>,
    scratch: Vec<u8>,
    line: u64,
    /// The line of the header.
    header_line: u64,
    next_line: u64,
    crlf: bool,
    problem: Option<&'static str>,
}

/// Bit i set where `block[i]` ends a field: it is the delimiter, a line break or a quote.
#[inline(always)]
fn stops(block: &[u8; 16], delimiter: u8) -> u32 {
    #[cfg(target_arch = "x86_64")]
    // SAFETY: every x86-64 processor has SSE2 (it is in the target's baseline), and `stops_sse2`
    // does nothing but arithmetic on the block's bytes, read as two plain integers.
    return unsafe { stops_sse2(block, delimiter) };
    #[cfg(not(target_arch = "x86_64"))]
    return stops_plain(block, delimiter);
}

/// [`stops`] by three vector comparisons and a mask (a tenth of the instructions of a search for
/// each field in turn).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "sse2")]
fn stops_sse2(block: &[u8; 16], delimiter: u8) -> u32 {
    use std::arch::x86_64::_mm_set_epi64x;
    use std::arch::x86_64::{_mm_cmpeq_epi8, _mm_movemask_epi8, _mm_or_si128, _mm_set1_epi8};
    let half = |i: usize| i64::from_le_bytes(block[i..i + 8].try_into().expect("8 bytes"));
    let v = _mm_set_epi64x(half(8), half(0));
    let delimiters = _mm_cmpeq_epi8(v, _mm_set1_epi8(delimiter as i8));
    let breaks = _mm_cmpeq_epi8(v, _mm_set1_epi8(b'\n' as i8));
    let quotes = _mm_cmpeq_epi8(v, _mm_set1_epi8(b'"' as i8));
    _mm_movemask_epi8(_mm_or_si128(_mm_or_si128(delimiters, breaks), quotes)) as u32
}

/// [`stops`] byte by byte.
#[cfg(any(not(target_arch = "x86_64"), test))]
fn stops_plain(block: &[u8; 16], delimiter: u8) -> u32 {
    let mut mask = 0;
    for (i, &b) in block.iter().enumerate() {
        mask |= ((b == delimiter) as u32 | (b == b'\n') as u32 | (b == b'"') as u32) << i;
    }
    mask
}

impl CsvReader {
    /// Opens a stream (called `what` in messages) and reads its header, where `header` says it has
    /// one: an empty input has none, and no records. Which fields are read is set next, by
    /// [`CsvReader::read_columns`] or [`CsvReader::read_first`].
    pub fn open(
        input: RawInput,
        what: &str,
        delimiter: u8,
        header: bool,
    ) -> Result<CsvReader, Error> {
        let mut reader = CsvReader::blank(Buffer::new(input, what), delimiter);
        // The header is the first line that is not blank or a comment (`#`).
        let mut found = false;
        while header && reader.read_raw(&mut ()).map_err(CsvReader::error)? {
            let line = reader.input.buf[reader.record.0..reader.record.1].trim_ascii();
            if !line.is_empty() && !line.starts_with(b"#") {
                found = true;
                break;
            }
        }
        if found {
            reader.header_line = reader.line;
            let header = Header {
                bytes: reader.input.buf[reader.record.0..reader.record.1].to_vec(),
                spans: reader.spans.clone(),
            };
            let view = RawRecord {
                bytes: &header.bytes,
                spans: &header.spans,
            };
            for i in 0..view.len() {
                let name = view.content(i, &mut reader.scratch);
                reader
                    .names
                    .push(String::from_utf8_lossy(name).trim().to_string());
            }
            reader.header = Some(header);
            reader.stamp = StampUnit::ALL.into_iter().find_map(|unit| {
                Some((reader.names.iter().position(|n| n == unit.column())?, unit))
            });
        }
        Ok(reader)
    }

    /// A reader of `input`, the rest of this reader's stream after `lines` lines: the same header,
    /// columns read and delimiter.
    pub fn resume(&self, input: RawInput, lines: u64) -> CsvReader {
        CsvReader {
            header: self.header.clone(),
            names: self.names.clone(),
            read: self.read.clone(),
            stamp: self.stamp,
            line: lines,
            header_line: self.header_line,
            next_line: lines,
            crlf: self.crlf,
            ..CsvReader::blank(Buffer::resumed(input, self.input.what()), self.delimiter)
        }
    }

    /// A reader of `input` before its first line: no header, nothing read yet.
    fn blank(input: Buffer, delimiter: u8) -> CsvReader {
        CsvReader {
            input,
            delimiter,
            record: (0, 0),
            spans: Vec::new(),
            header: None,
            names: Vec::new(),
            read: Vec::new(),
            stamp: None,
            scratch: Vec::new(),
            line: 0,
            header_line: 0,
            next_line: 0,
            crlf: false,
            problem: None,
        }
    }

    /// The input's bytes read and not consumed, and the rest of it; see [`Buffer::detach`].
    pub fn detach(&mut self) -> (Vec<u8>, RawInput) {
        self.input.detach()
    }

    /// How many lines have been read (those of the current record included).
    pub fn lines(&self) -> u64 {
        self.next_line
    }

    /// How many bytes were read from the input and not consumed.
    pub fn held(&self) -> usize {
        self.input.unread().len()
    }

    /// Reads the columns of these names, in this order (the order of the form's values).
    pub fn read_columns(&mut self, wanted: &[&str]) -> Result<(), Error> {
        self.read.clear();
        if self.header.is_none() {
            return Ok(()); // an empty input: nothing to read
        }
        for name in wanted {
            let i = self.column(name)?;
            self.read.push(i);
        }
        Ok(())
    }

    /// The one column named `name`.
    fn column(&self, name: &str) -> Result<usize, Error> {
        let Some(i) = self.names.iter().position(|n| n == name) else {
            return Err(Error::input(
                self.header_at(),
                format!(
                    "the header has no column '{name}' (its columns: {}); name the columns to read with --columns, or use --no-header",
                    self.names.join(", ")
                ),
            ));
        };
        if self.names[i + 1..].iter().any(|n| n == name) {
            return Err(Error::input(
                self.header_at(),
                format!("the header has two columns '{name}', and which to read is not known; name the columns to read with --columns, or rename one"),
            ));
        }
        Ok(i)
    }

    /// Reads the columns of `also` too, after the values: by their names, or (with no header) the
    /// fields after the values'.
    pub fn also_read(&mut self, also: &[Item]) -> Result<(), Error> {
        for (item, column) in also
            .iter()
            .flat_map(|item| item.columns.iter().map(move |c| (item, c)))
        {
            if self.header.is_some() {
                let i = self.column(column).map_err(|e| {
                    match self.names.iter().any(|n| n == column) {
                        true => e,
                        false => Error::input(
                            self.header_at(),
                            format!(
                                "the header has no column '{column}' for the {} (its columns: {})",
                                item.label,
                                self.names.join(", ")
                            ),
                        ),
                    }
                })?;
                self.read.push(i);
            } else {
                self.read.push(self.read.len());
            }
        }
        Ok(())
    }

    /// Reads the first `n` fields of each record (input with no header).
    pub fn read_first(&mut self, n: usize) {
        self.read = (0..n).collect();
    }

    fn error(e: RawError) -> Error {
        match e {
            RawError::Read(e) => e,
            RawError::Unterminated(line) => Error::input(
                Location::Line(line),
                "a quoted field is not closed before the end of the input",
            ),
        }
    }

    pub fn delimiter(&self) -> u8 {
        self.delimiter
    }

    /// Where the header stands: the first line that is not blank or a comment.
    pub fn header_at(&self) -> Location {
        Location::Line(self.header_line.max(1))
    }

    /// The names of the header's columns (none without a header).
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// What the input looks like around the values read.
    pub fn source(&self) -> Source<'_> {
        Source::Csv {
            header: self.header.as_ref().map(|h| RawRecord {
                bytes: &h.bytes,
                spans: &h.spans,
            }),
            names: &self.names,
            read: &self.read,
            crlf: self.crlf,
        }
    }

    /// The current record, its fields and its timestamp.
    #[inline(always)]
    pub fn record(&self) -> Record<'_> {
        let record = RawRecord {
            bytes: &self.input.buf[self.record.0..self.record.1],
            spans: &self.spans,
        };
        let stamp = self
            .stamp
            .filter(|(i, _)| *i < record.len())
            .map(|(i, unit)| (record.raw(i).trim_ascii(), unit));
        Record {
            fields: Fields::Csv {
                record,
                read: &self.read,
            },
            stamp,
        }
    }

    /// Advances to the next record; `None` at the end of the input. A quoted field left open at the
    /// end of the input is an error of that record.
    pub fn next_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        self.problem = None;
        loop {
            match self.read_raw(before) {
                Ok(false) => return Ok(None),
                Ok(true) if self.spans.len() == 1 && self.spans[0].start == self.spans[0].end => {
                    continue
                }
                Ok(true) => return Ok(Some(Location::Line(self.line))),
                Err(RawError::Unterminated(line)) => {
                    self.problem = Some("a quoted field is not closed before the end of the input");
                    return Ok(Some(Location::Line(line)));
                }
                Err(e) => return Err(CsvReader::error(e)),
            }
        }
    }

    /// The values of the current record, parsed into `values`.
    #[inline]
    pub fn values(&mut self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        if let Some(problem) = self.problem {
            return Err(RecordError::new(ErrorKind::MalformedCsv, problem));
        }
        let fields = self.spans.len();
        if let Some(header) = &self.header {
            if fields != header.spans.len() {
                return Err(RecordError::new(
                    ErrorKind::MalformedCsv,
                    format!(
                        "the record has {fields} fields, the header {}",
                        header.spans.len()
                    ),
                ));
            }
        } else if fields < self.read.len() {
            return Err(RecordError::new(
                ErrorKind::MalformedCsv,
                format!(
                    "the record has {fields} fields, the values need {}",
                    self.read.len()
                ),
            ));
        }
        let record = RawRecord {
            bytes: &self.input.buf[self.record.0..self.record.1],
            spans: &self.spans,
        };
        for &i in &self.read {
            match parse_field(record.content(i, &mut self.scratch)) {
                Ok(v) => values.push(v),
                Err(e) => {
                    let column = match self.names.get(i) {
                        Some(name) => format!("column {name}"),
                        None => format!("field {}", i + 1),
                    };
                    return Err(RecordError::new(
                        ErrorKind::BadValue,
                        format!("{column}: {e}"),
                    ));
                }
            }
        }
        Ok(())
    }

    /// Reads one record and splits its fields; false at the end of the input.
    fn read_raw(&mut self, before: &mut dyn BeforeRead) -> Result<bool, RawError> {
        self.spans.clear();
        self.line = self.next_line + 1;
        // The common case in one pass: a line read whole, with no quotes, its fields split at each
        // delimiter up to the line break.
        if let Some((line_end, field_start)) = self.split_plain_line() {
            self.next_line += 1;
            self.finish_record(line_end, field_start, false);
            return Ok(true);
        }
        self.spans.clear();
        // Find the end of the line, reading more until there is one (or the input ends).
        let mut scanned = 0;
        let line_end = loop {
            if let Some(i) = memchr::memchr(
                b'\n',
                &self.input.buf[self.input.start + scanned..self.input.end],
            ) {
                break self.input.start + scanned + i + 1;
            }
            scanned = self.input.end - self.input.start;
            if !self.input.fill(before)? {
                if self.input.start == self.input.end {
                    return Ok(false);
                }
                break self.input.end;
            }
        };
        self.next_line += 1;
        let delimiter = self.delimiter;
        let line = &self.input.buf[self.input.start..line_end];
        if memchr::memchr(b'"', line).is_none() {
            // The common case: no quotes, so every delimiter ends a field.
            let mut field_start = 0;
            for pos in memchr::memchr_iter(delimiter, line) {
                self.spans.push(Span {
                    start: field_start,
                    end: pos,
                    quoted: false,
                });
                field_start = pos + 1;
            }
            self.finish_record(line_end, field_start, false);
            return Ok(true);
        }
        // Quoted fields, which may hold delimiters, quotes and line breaks.
        let (mut pos, mut field_start, mut in_quotes, mut quoted) = (0, 0, false, false);
        let mut end = line_end;
        loop {
            let bytes = &self.input.buf[self.input.start..end];
            while pos < bytes.len() {
                let b = bytes[pos];
                if in_quotes {
                    if b == b'"' {
                        if bytes.get(pos + 1) == Some(&b'"') {
                            pos += 1;
                        } else {
                            in_quotes = false;
                        }
                    }
                } else if b == delimiter {
                    self.spans.push(Span {
                        start: field_start,
                        end: pos,
                        quoted,
                    });
                    field_start = pos + 1;
                    quoted = false;
                } else if b == b'"' && pos == field_start {
                    in_quotes = true;
                    quoted = true;
                }
                pos += 1;
            }
            if !in_quotes {
                break;
            }
            // The quoted field goes on over the line break: take the next line too.
            let next = loop {
                if let Some(i) = memchr::memchr(b'\n', &self.input.buf[end..self.input.end]) {
                    break Some(end + i + 1);
                }
                let consumed = end - self.input.start;
                let more = self.input.fill(before)?;
                end = self.input.start + consumed;
                if !more {
                    // The last line has no line break: it is the rest of the input, if any.
                    break (end < self.input.end).then_some(self.input.end);
                }
            };
            match next {
                Some(e) => {
                    end = e;
                    self.next_line += 1;
                }
                None => {
                    self.record = (self.input.start, self.input.end);
                    self.input.start = self.input.end;
                    return Err(RawError::Unterminated(self.line));
                }
            }
        }
        self.finish_record(end, field_start, quoted);
        Ok(true)
    }

    /// The common case in one pass: where the bytes read hold a whole line with no quote, its
    /// fields but the last are split at each delimiter (into `spans`), and the end of the line and
    /// the start of its last field are returned. The bytes are looked at 16 at a time, for the
    /// three that end a field together ([`stops`]).
    #[inline(always)]
    fn split_plain_line(&mut self) -> Option<(usize, usize)> {
        let (start, delimiter) = (self.input.start, self.delimiter);
        let bytes = self.input.unread();
        let mut field_start = 0;
        let mut stop = |pos: usize| match bytes[pos] {
            b'"' => Some(None),
            b'\n' => Some(Some((start + pos + 1, field_start))),
            _ => {
                self.spans.push(Span {
                    start: field_start,
                    end: pos,
                    quoted: false,
                });
                field_start = pos + 1;
                None
            }
        };
        let blocks = bytes.chunks_exact(16);
        let tail = blocks.remainder();
        for (k, block) in blocks.enumerate() {
            let mut mask = stops(block.try_into().expect("16 bytes"), delimiter);
            while mask != 0 {
                if let Some(end) = stop(16 * k + mask.trailing_zeros() as usize) {
                    return end;
                }
                mask &= mask - 1;
            }
        }
        let at = bytes.len() - tail.len();
        for (i, &b) in tail.iter().enumerate() {
            if b == delimiter || b == b'\n' || b == b'"' {
                if let Some(end) = stop(at + i) {
                    return end;
                }
            }
        }
        None
    }

    /// Ends the last field before the line break (LF or CR LF) and consumes the record.
    fn finish_record(&mut self, line_end: usize, field_start: usize, quoted: bool) {
        let bytes = &self.input.buf[self.input.start..line_end];
        let mut end = bytes.len();
        if bytes.last() == Some(&b'\n') {
            end -= 1;
            if end > field_start && bytes[end - 1] == b'\r' {
                end -= 1;
                if self.line == 1 {
                    self.crlf = true;
                }
            }
        }
        self.spans.push(Span {
            start: field_start,
            end,
            quoted,
        });
        self.record = (self.input.start, line_end);
        self.input.start = line_end;
    }
}

enum RawError {
    Read(Error),
    Unterminated(u64),
}

impl From<Error> for RawError {
    fn from(e: Error) -> RawError {
        RawError::Read(e)
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A reader of `text`, comma-separated (for the tests of the writers too).
    pub(crate) fn reader(text: &str, header: bool) -> CsvReader {
        CsvReader::open(
            Box::new(std::io::Cursor::new(text.to_string())),
            "t",
            b',',
            header,
        )
        .unwrap()
    }

    fn read(text: &str) -> Vec<Vec<String>> {
        let mut r = reader(text, false);
        let mut out = Vec::new();
        let mut scratch = Vec::new();
        while r.next_record(&mut ()).unwrap().is_some() {
            let Fields::Csv { record, .. } = r.record().fields else {
                panic!()
            };
            out.push(
                (0..record.len())
                    .map(|i| String::from_utf8(record.content(i, &mut scratch).to_vec()).unwrap())
                    .collect(),
            );
        }
        out
    }

    proptest::proptest! {
        /// The bytes that end a field, 16 at a time, are those a byte-by-byte look finds.
        #[test]
        fn stops_of_a_block_are_its_delimiters_breaks_and_quotes(
            block in proptest::array::uniform16(proptest::sample::select(b",;\t \n\"\r0a.-".to_vec())),
            delimiter in proptest::sample::select(b",;\t ".to_vec()),
        ) {
            proptest::prop_assert_eq!(stops(&block, delimiter), stops_plain(&block, delimiter));
        }

        /// Lines of fields of every length, across the 16-byte blocks of the quick path and its
        /// tail, with a quote now and then (the careful path), split as a plain split would.
        #[test]
        fn fields_split_wherever_they_fall_in_the_blocks(
            lines in proptest::collection::vec(
                proptest::collection::vec("[0-9a-z.]{0,21}|\"[0-9]{0,3}\"", 1..6), 1..8),
            crlf: bool,
        ) {
            let end = if crlf { "\r\n" } else { "\n" };
            let text: String = lines.iter().map(|fields| fields.join(",") + end).collect();
            // (A blank line is no record.)
            let want: Vec<Vec<String>> = lines
                .iter()
                .filter(|fields| fields.len() > 1 || !fields[0].is_empty())
                .map(|fields| fields.iter().map(|f| f.trim_matches('"').to_string()).collect())
                .collect();
            proptest::prop_assert_eq!(read(&text), want);
        }
    }

    #[test]
    fn fields_quotes_and_line_ends() {
        assert_eq!(read("a,b\n1,2\n"), [["a", "b"], ["1", "2"]]);
        assert_eq!(read("a,b\r\n1,2\r\n"), [["a", "b"], ["1", "2"]]);
        assert_eq!(
            read("\"x,y\",\"he said \"\"hi\"\"\"\n"),
            [["x,y", "he said \"hi\""]]
        );
        assert_eq!(
            read("\"two\nlines\",3\nlast,4"),
            [["two\nlines", "3"], ["last", "4"]]
        );
        assert_eq!(read("a,,\n\n,b\n"), [vec!["a", "", ""], vec!["", "b"]]);
        assert_eq!(read("\"\"\n"), [[""]]);
    }

    #[test]
    fn raw_fields_keep_their_quotes() {
        let mut r = reader("\"a\",b\r\n", false);
        r.next_record(&mut ()).unwrap();
        let Fields::Csv { record, .. } = r.record().fields else {
            panic!()
        };
        assert_eq!(record.raw(0), b"\"a\"");
        assert_eq!(record.raw(1), b"b");
        assert!(matches!(r.source(), Source::Csv { crlf: true, .. }));
    }

    #[test]
    fn unterminated_quote_is_an_error_of_its_record() {
        let mut r = reader("a,\"b\n", false);
        assert_eq!(r.next_record(&mut ()).unwrap(), Some(Location::Line(1)));
        assert_eq!(
            r.values(&mut Vec::new()).unwrap_err().kind,
            ErrorKind::MalformedCsv
        );
        assert_eq!(r.next_record(&mut ()).unwrap(), None);
    }

    #[test]
    fn headers_columns_and_timestamps() {
        let mut r = reader("timestamp,qw,qx,qy,qz\n1.5,1,0,0,0\n", true);
        assert_eq!(r.names(), ["timestamp", "qw", "qx", "qy", "qz"]);
        r.read_columns(&["qw", "qx", "qy", "qz"]).unwrap();
        r.next_record(&mut ()).unwrap();
        assert_eq!(r.record().stamp, Some((&b"1.5"[..], StampUnit::Seconds)));
        let mut values = Vec::new();
        r.values(&mut values).unwrap();
        assert_eq!(values.len(), 4);
        let e = r.read_columns(&["w"]).unwrap_err().to_string();
        assert!(
            e.starts_with("line 1: the header has no column 'w' (its columns: timestamp, qw"),
            "{e}"
        );
        let mut empty = reader("", true);
        assert!(empty.names().is_empty());
        assert!(empty.read_columns(&["qw"]).is_ok());
        assert_eq!(empty.next_record(&mut ()).unwrap(), None);
    }
}
