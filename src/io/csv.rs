//! CSV streams (RFC 4180: quoted fields may hold delimiters, quotes and line breaks).
//!
//! The reader keeps each record's raw bytes and the span of every field, so the columns that are not
//! the rotation pass through byte for byte, quotes and all, and nothing is allocated per record.

use super::RecordError;
use crate::diag::{Error, Location};
use crate::value::{parse_field, Value};
use std::io::{self, Read};

/// Where a field stands in its record's bytes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Span {
    start: usize,
    end: usize,
    quoted: bool,
}

/// One record: its raw bytes and the spans of its fields.
#[derive(Clone, Copy, Debug)]
pub struct RawRecord<'a> {
    bytes: &'a [u8],
    spans: &'a [Span],
}

impl<'a> RawRecord<'a> {
    /// The number of fields.
    pub fn len(&self) -> usize {
        self.spans.len()
    }

    /// Whether the record has no fields.
    pub fn is_empty(&self) -> bool {
        self.spans.is_empty()
    }

    /// Field `i` exactly as written, quotes included.
    pub fn raw(&self, i: usize) -> &'a [u8] {
        let s = self.spans[i];
        &self.bytes[s.start..s.end]
    }

    /// Field `i` without its quotes; `scratch` holds it where doubled quotes had to be undone.
    pub fn content<'s>(&self, i: usize, scratch: &'s mut Vec<u8>) -> &'s [u8]
    where
        'a: 's,
    {
        let s = self.spans[i];
        if !s.quoted {
            return &self.bytes[s.start..s.end];
        }
        let inner = &self.bytes[s.start + 1..s.end.saturating_sub(1).max(s.start + 1)];
        if !inner.contains(&b'"') {
            return inner;
        }
        scratch.clear();
        let mut quote = false;
        for &b in inner {
            if b == b'"' && quote {
                quote = false;
                continue;
            }
            quote = b == b'"';
            scratch.push(b);
        }
        scratch
    }
}

/// The header, kept for the whole run.
struct Header {
    bytes: Vec<u8>,
    spans: Vec<Span>,
}

/// Reads a CSV stream one record at a time. Records are read into one buffer and split in place:
/// nothing is copied or allocated per record.
pub struct CsvReader<R> {
    input: R,
    what: String,
    delimiter: u8,
    /// Input read so far; `buf[start..end]` is not consumed yet.
    buf: Vec<u8>,
    start: usize,
    end: usize,
    eof: bool,
    /// The current record: `buf[record.0..record.1]`, and its fields.
    record: (usize, usize),
    spans: Vec<Span>,
    header: Option<Header>,
    names: Vec<String>,
    rotation: Vec<usize>,
    scratch: Vec<u8>,
    line: u64,
    next_line: u64,
    crlf: bool,
    problem: Option<&'static str>,
}

/// How the rotation's columns are found.
pub enum Columns<'a> {
    /// By these names in the header, in the form's value order.
    Named(&'a [String]),
    /// The first this many fields; the input has no header.
    Positional(usize),
}

const CHUNK: usize = 1 << 16;

/// The UTF-8 byte order mark.
pub(crate) const BOM: &[u8] = b"\xef\xbb\xbf";

impl<R: Read> CsvReader<R> {
    /// Opens a stream, reading its header where it has one and finding the rotation's columns.
    pub fn new(
        input: R,
        what: &str,
        delimiter: u8,
        columns: Columns,
    ) -> Result<CsvReader<R>, Error> {
        let mut reader = CsvReader {
            input,
            what: what.to_string(),
            delimiter,
            buf: vec![0; CHUNK],
            start: 0,
            end: 0,
            eof: false,
            record: (0, 0),
            spans: Vec::new(),
            header: None,
            names: Vec::new(),
            rotation: Vec::new(),
            scratch: Vec::new(),
            line: 0,
            next_line: 0,
            crlf: false,
            problem: None,
        };
        match columns {
            Columns::Positional(n) => reader.rotation = (0..n).collect(),
            Columns::Named(wanted) => {
                let at = Location::Line(1);
                let found = reader.read_raw().map_err(|e| reader.error(e))?;
                if !found {
                    return Err(Error::input(at, "the CSV input is empty: it has no header"));
                }
                let header = Header {
                    bytes: reader.buf[reader.record.0..reader.record.1].to_vec(),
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
                for name in wanted {
                    let Some(i) = reader.names.iter().position(|n| n == name) else {
                        return Err(Error::input(
                            at,
                            format!(
                                "the header has no column '{name}' (its columns: {}); name the rotation's columns with --columns, or use --no-header",
                                reader.names.join(", ")
                            ),
                        ));
                    };
                    reader.rotation.push(i);
                }
                reader.header = Some(header);
            }
        }
        Ok(reader)
    }

    fn error(&self, e: RawError) -> Error {
        match e {
            RawError::Io(source) => Error::Read {
                what: self.what.clone(),
                source,
            },
            RawError::Unterminated(line) => Error::input(
                Location::Line(line),
                "a quoted field is not closed before the end of the input",
            ),
        }
    }

    /// Whether the next read has to wait for the operating system.
    pub fn would_wait(&self) -> bool {
        self.start == self.end && !self.eof
    }

    /// The header, where the stream has one.
    pub fn header(&self) -> Option<RawRecord<'_>> {
        self.header.as_ref().map(|h| RawRecord {
            bytes: &h.bytes,
            spans: &h.spans,
        })
    }

    /// The names of the header's columns.
    pub fn names(&self) -> &[String] {
        &self.names
    }

    /// The fields of the rotation, in the form's value order.
    pub fn rotation(&self) -> &[usize] {
        &self.rotation
    }

    /// Whether the input ends its lines with CR LF.
    pub fn crlf(&self) -> bool {
        self.crlf
    }

    /// The current record.
    pub fn record(&self) -> RawRecord<'_> {
        RawRecord {
            bytes: &self.buf[self.record.0..self.record.1],
            spans: &self.spans,
        }
    }

    /// Advances to the next record; `None` at the end of the input. A quoted field left open at the
    /// end of the input is an error of that record.
    pub fn next_record(&mut self) -> Result<Option<Location>, Error> {
        self.problem = None;
        loop {
            match self.read_raw() {
                Ok(false) => return Ok(None),
                Ok(true) if self.spans.len() == 1 && self.spans[0].start == self.spans[0].end => {
                    continue
                }
                Ok(true) => return Ok(Some(Location::Line(self.line))),
                Err(RawError::Unterminated(line)) => {
                    self.problem = Some("a quoted field is not closed before the end of the input");
                    return Ok(Some(Location::Line(line)));
                }
                Err(e) => return Err(self.error(e)),
            }
        }
    }

    /// The rotation's values of the current record, parsed into `values`.
    pub fn values(&mut self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        if let Some(problem) = self.problem {
            return Err(RecordError::new("malformed CSV", problem));
        }
        let fields = self.spans.len();
        if let Some(header) = &self.header {
            if fields != header.spans.len() {
                return Err(RecordError::new(
                    "malformed CSV",
                    format!(
                        "the record has {fields} fields, the header {}",
                        header.spans.len()
                    ),
                ));
            }
        } else if fields < self.rotation.len() {
            return Err(RecordError::new(
                "malformed CSV",
                format!(
                    "the record has {fields} fields, the rotation needs {}",
                    self.rotation.len()
                ),
            ));
        }
        let record = RawRecord {
            bytes: &self.buf[self.record.0..self.record.1],
            spans: &self.spans,
        };
        for &i in &self.rotation {
            match parse_field(record.content(i, &mut self.scratch)) {
                Ok(v) => values.push(v),
                Err(e) => {
                    let column = match self.names.get(i) {
                        Some(name) => format!("column {name}"),
                        None => format!("field {}", i + 1),
                    };
                    return Err(RecordError::new("bad value", format!("{column}: {e}")));
                }
            }
        }
        Ok(())
    }

    /// Reads more input after `buf[start..end]`, moving it to the front of the buffer (and growing the
    /// buffer for a record longer than it); false at the end of the input.
    fn fill(&mut self) -> io::Result<bool> {
        if self.eof {
            return Ok(false);
        }
        if self.start > 0 {
            self.buf.copy_within(self.start..self.end, 0);
            self.end -= self.start;
            self.start = 0;
        }
        if self.buf.len() - self.end < CHUNK / 2 {
            self.buf.resize(self.buf.len() * 2, 0);
        }
        loop {
            match self.input.read(&mut self.buf[self.end..]) {
                Ok(0) => {
                    self.eof = true;
                    return Ok(false);
                }
                Ok(n) => {
                    self.end += n;
                    return Ok(true);
                }
                Err(e) if e.kind() == io::ErrorKind::Interrupted => continue,
                Err(e) => return Err(e),
            }
        }
    }

    /// Reads one record and splits its fields; false at the end of the input.
    fn read_raw(&mut self) -> Result<bool, RawError> {
        self.spans.clear();
        self.line = self.next_line + 1;
        if self.line == 1 {
            // A byte order mark, as spreadsheets write, is not part of the first field.
            while self.end - self.start < BOM.len() && self.fill()? {}
            if self.buf[self.start..self.end].starts_with(BOM) {
                self.start += BOM.len();
            }
        }
        // Find the end of the line, reading more until there is one (or the input ends).
        let mut scanned = 0;
        let line_end = loop {
            if let Some(i) = memchr::memchr(b'\n', &self.buf[self.start + scanned..self.end]) {
                break self.start + scanned + i + 1;
            }
            scanned = self.end - self.start;
            if !self.fill()? {
                if self.start == self.end {
                    return Ok(false);
                }
                break self.end;
            }
        };
        self.next_line += 1;
        let delimiter = self.delimiter;
        let line = &self.buf[self.start..line_end];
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
            let bytes = &self.buf[self.start..end];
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
                if let Some(i) = memchr::memchr(b'\n', &self.buf[end..self.end]) {
                    break Some(end + i + 1);
                }
                let consumed = end - self.start;
                if !self.fill()? {
                    break None;
                }
                end = self.start + consumed;
            };
            match next {
                Some(e) => {
                    end = e;
                    self.next_line += 1;
                }
                None => {
                    self.record = (self.start, self.end);
                    self.start = self.end;
                    return Err(RawError::Unterminated(self.line));
                }
            }
        }
        self.finish_record(end, field_start, quoted);
        Ok(true)
    }

    /// Ends the last field before the line break (LF or CR LF) and consumes the record.
    fn finish_record(&mut self, line_end: usize, field_start: usize, quoted: bool) {
        let bytes = &self.buf[self.start..line_end];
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
        self.record = (self.start, line_end);
        self.start = line_end;
    }
}

enum RawError {
    Io(io::Error),
    Unterminated(u64),
}

impl From<io::Error> for RawError {
    fn from(e: io::Error) -> RawError {
        RawError::Io(e)
    }
}

/// Appends `field` to `out` as one CSV field, quoted where it holds the delimiter, a quote or a line
/// break.
pub fn push_field(out: &mut Vec<u8>, field: &[u8], delimiter: u8) {
    if field
        .iter()
        .any(|&b| b == delimiter || b == b'"' || b == b'\n' || b == b'\r')
    {
        out.push(b'"');
        for &b in field {
            if b == b'"' {
                out.push(b'"');
            }
            out.push(b);
        }
        out.push(b'"');
    } else {
        out.extend_from_slice(field);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn read(text: &str) -> Vec<Vec<String>> {
        let mut r = CsvReader::new(text.as_bytes(), "test", b',', Columns::Positional(0)).unwrap();
        let mut out = Vec::new();
        let mut scratch = Vec::new();
        while r.next_record().unwrap().is_some() {
            let rec = r.record();
            out.push(
                (0..rec.len())
                    .map(|i| String::from_utf8(rec.content(i, &mut scratch).to_vec()).unwrap())
                    .collect(),
            );
        }
        out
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
        let mut r =
            CsvReader::new("\"a\",b\r\n".as_bytes(), "t", b',', Columns::Positional(0)).unwrap();
        r.next_record().unwrap();
        assert_eq!(r.record().raw(0), b"\"a\"");
        assert_eq!(r.record().raw(1), b"b");
        assert!(r.crlf());
    }

    #[test]
    fn unterminated_quote_is_an_error_of_its_record() {
        let mut r =
            CsvReader::new("a,\"b\n".as_bytes(), "t", b',', Columns::Positional(0)).unwrap();
        assert_eq!(r.next_record().unwrap(), Some(Location::Line(1)));
        assert_eq!(r.values(&mut Vec::new()).unwrap_err().kind, "malformed CSV");
        assert_eq!(r.next_record().unwrap(), None);
    }

    #[test]
    fn quoting_on_output() {
        let mut out = Vec::new();
        push_field(&mut out, b"a,b", b',');
        push_field(&mut out, b"q\"", b';');
        push_field(&mut out, b"plain", b',');
        assert_eq!(out, b"\"a,b\"\"q\"\"\"plain");
    }
}
