//! The JSON reader: objects found and checked in one pass over a buffer that grows to hold the
//! longest, the first read when the stream is opened.

use super::syntax::{is_space, parse, skip_value, Parsed};
use super::values::read_item;
use super::{Member, Object};
use crate::diag::{Error, ErrorKind, Location};
use crate::io::buffer::Buffer;
use crate::io::stamp::StampUnit;
use crate::io::{BeforeRead, Fields, Item, RawInput, Record, RecordError};
use crate::value::Value;

#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// Nothing read yet: an array, or values one after another?
    Start,
    /// Values one after another.
    Values,
    /// The elements of a top-level array.
    Array,
    /// After the end of the array.
    Done,
}

/// Reads JSON objects one at a time, in one pass over their bytes.
pub struct JsonReader {
    input: Buffer,
    item: Item,
    /// The key of the member read.
    key: Vec<u8>,
    /// The line of `input.buf[input.start]`.
    line: u64,
    mode: Mode,
    /// The current object within `input.buf`, its members (spans within it) and the member read.
    object: (usize, usize),
    members: Vec<Member>,
    read: Option<usize>,
    problem: Option<String>,
    stack: Vec<u8>,
    /// The first record, read when the stream was opened, until `next_record` hands it out.
    pending: Option<Location>,
    /// The members read after the values (a weight, the second vector of a pair), by their keys.
    also: Vec<Item>,
    scratch: Vec<Value>,
}

impl JsonReader {
    /// Opens a stream (called `what` in messages) and reads its first object, so that its keys can
    /// say what the stream holds ([`JsonReader::first`]) before [`JsonReader::read_member`] says which
    /// member to read. An empty input has no objects.
    pub fn open(input: RawInput, what: &str) -> Result<JsonReader, Error> {
        let mut reader = JsonReader::blank(Buffer::new(input, what));
        reader.pending = reader.advance(&mut ())?;
        Ok(reader)
    }

    /// A reader of `input`, the rest of this reader's stream after `lines` lines, between two
    /// elements of its top-level array where `array` says so: the same member read.
    pub fn resume(&self, input: RawInput, lines: u64, array: bool) -> JsonReader {
        JsonReader {
            item: self.item,
            key: self.key.clone(),
            line: lines + 1,
            mode: if array { Mode::Array } else { Mode::Values },
            also: self.also.clone(),
            ..JsonReader::blank(Buffer::resumed(input, self.input.what()))
        }
    }

    /// A reader of `input` at its start: no object read, no member chosen.
    fn blank(input: Buffer) -> JsonReader {
        JsonReader {
            input,
            item: Item::VECTOR,
            key: Vec::new(),
            line: 1,
            mode: Mode::Start,
            object: (0, 0),
            members: Vec::new(),
            read: None,
            problem: None,
            stack: Vec::new(),
            pending: None,
            also: Vec::new(),
            scratch: Vec::new(),
        }
    }

    /// The input's bytes read and not consumed, and the rest of it; see [`Buffer::detach`].
    pub fn detach(&mut self) -> (Vec<u8>, RawInput) {
        self.input.detach()
    }

    /// How many lines have been read past, and whether the reader is within the top-level array.
    pub fn lines(&self) -> (u64, bool) {
        (self.line - 1, self.mode == Mode::Array)
    }

    /// How many bytes were read from the input and not consumed.
    pub fn held(&self) -> usize {
        self.input.unread().len()
    }

    /// Reads the values of `item` from the member `key` of every object.
    pub fn read_member(&mut self, key: &str, item: Item) {
        self.key = key.as_bytes().to_vec();
        self.item = item;
        if self.pending.is_some() && self.problem.is_none() {
            self.find_read();
        }
    }

    /// Reads the members of `also` too, by their keys, after the values.
    pub fn also_read(&mut self, also: &[Item]) {
        self.also = also.to_vec();
    }

    /// The first object, before it is handed out as a record (none in an empty input, or one whose
    /// first record is not an object).
    pub fn first(&self) -> Option<Object<'_>> {
        (self.pending.is_some() && self.problem.is_none()).then(|| self.object())
    }

    /// Where the first object starts (line 1 of an input that has none).
    pub fn first_at(&self) -> Location {
        self.pending.unwrap_or(Location::Line(1))
    }

    /// What is wrong with the first record, where it is not a JSON object, and where it stands.
    pub fn first_problem(&self) -> Option<(Location, &str)> {
        self.pending.zip(self.problem.as_deref())
    }

    fn object(&self) -> Object<'_> {
        Object {
            text: &self.input.buf,
            members: &self.members,
            read: self.read,
        }
    }

    /// The current record: its object, and its timestamp (a `timestamp` member in seconds, or
    /// `timestamp_ns`).
    #[inline]
    pub fn record(&self) -> Record<'_> {
        let object = self.object();
        let stamp = StampUnit::ALL.into_iter().find_map(|unit| {
            let value = object.value(object.named(unit.column().as_bytes())?);
            let value = value
                .strip_prefix(b"\"")
                .and_then(|v| v.strip_suffix(b"\""))
                .unwrap_or(value);
            Some((value, unit))
        });
        Record {
            fields: Fields::Json(object),
            stamp,
        }
    }

    /// Advances to the next object; `None` at the end of the input.
    pub fn next_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        if let Some(at) = self.pending.take() {
            return Ok(Some(at));
        }
        self.advance(before)
    }

    /// Moves `start` on by `n` bytes, counting lines.
    fn consume(&mut self, n: usize) {
        let consumed = &self.input.buf[self.input.start..self.input.start + n];
        self.line += memchr::memchr_iter(b'\n', consumed).count() as u64;
        self.input.start += n;
    }

    /// Reads the next record into `object`, `members` and `problem`.
    fn advance(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        self.members.clear();
        self.read = None;
        self.problem = None;
        loop {
            // White space, and in an array the commas between elements.
            let skip = self
                .input
                .unread()
                .iter()
                .take_while(|&&b| is_space(b) || (b == b',' && self.mode == Mode::Array))
                .count();
            self.consume(skip);
            if self.input.start == self.input.end {
                if self.input.fill(before)? {
                    continue;
                }
                if self.mode == Mode::Array {
                    return Err(Error::input(
                        Location::Line(self.line),
                        "the top-level JSON array is not closed with ]",
                    ));
                }
                return Ok(None);
            }
            let b = self.input.buf[self.input.start];
            match self.mode {
                Mode::Done => return Ok(None),
                Mode::Start if b == b'[' => {
                    self.mode = Mode::Array;
                    self.consume(1);
                    continue;
                }
                Mode::Start => self.mode = Mode::Values,
                Mode::Array if b == b']' => {
                    self.mode = Mode::Done;
                    self.consume(1);
                    return Ok(None);
                }
                Mode::Array if matches!(b, b'}' | b':') => {
                    // Not the start of any value: the array is malformed past repair.
                    return Err(Error::input(
                        Location::Line(self.line),
                        format!("unexpected '{}' in the top-level JSON array", b as char),
                    ));
                }
                Mode::Array | Mode::Values => {}
            }
            let at = Location::Line(self.line);
            let text = self.input.unread();
            match parse(text, self.input.eof, &mut self.members, &mut self.stack) {
                Parsed::Incomplete if !self.input.eof => {
                    self.input.fill(before)?;
                }
                Parsed::Complete(n) => {
                    self.object = (self.input.start, self.input.start + n);
                    let base = self.input.start;
                    for m in &mut self.members {
                        m.key = (m.key.0 + base, m.key.1 + base);
                        m.value = (m.value.0 + base, m.value.1 + base);
                    }
                    if self.input.buf[self.input.start] != b'{' {
                        self.members.clear();
                        self.problem = Some("expected a JSON object".to_string());
                    } else if !self.key.is_empty() {
                        // (The first object is read before the key is known.)
                        self.find_read();
                    }
                    self.consume(n);
                    return Ok(Some(at));
                }
                Parsed::Incomplete => {
                    self.members.clear();
                    self.problem =
                        Some("not valid JSON: the input ends inside the value".to_string());
                    self.object = (self.input.start, self.input.end);
                    self.consume(self.input.end - self.input.start);
                    return Ok(Some(at));
                }
                Parsed::Invalid(pos, what) => {
                    self.members.clear();
                    let end = self.bad_end(pos, before)?;
                    let line_start = self.input.buf[self.input.start..self.input.start + pos]
                        .iter()
                        .rposition(|&b| b == b'\n')
                        .map_or(0, |i| i + 1);
                    let lines = memchr::memchr_iter(
                        b'\n',
                        &self.input.buf[self.input.start..self.input.start + pos],
                    )
                    .count();
                    let column = pos - line_start + 1;
                    self.problem = Some(if lines == 0 {
                        format!("not valid JSON: {what} (column {column})")
                    } else {
                        format!(
                            "not valid JSON: {what} (line {}, column {column})",
                            self.line + lines as u64
                        )
                    });
                    self.object = (self.input.start, self.input.start + end);
                    self.consume(end);
                    return Ok(Some(at));
                }
            }
        }
    }

    /// Where a value that is not valid JSON ends, its error at `pos`: in an array, past its brackets
    /// and strings; elsewhere at the end of the line of the error, or before it where the error is
    /// the first thing on its line (a line cut short: the next line is a record of its own).
    fn bad_end(&mut self, pos: usize, before: &mut dyn BeforeRead) -> Result<usize, Error> {
        loop {
            let text = self.input.unread();
            if self.mode == Mode::Array {
                if let Some(n) = skip_value(text) {
                    return Ok(n.max(1));
                }
            } else {
                let line_start = text[..pos].iter().rposition(|&b| b == b'\n');
                if let Some(ls) = line_start {
                    if text[ls + 1..pos].iter().all(|&b| is_space(b)) {
                        return Ok(ls + 1);
                    }
                }
                if let Some(i) = memchr::memchr(b'\n', &text[pos..]) {
                    return Ok(pos + i + 1);
                }
            }
            if !self.input.fill(before)? {
                return Ok(self.input.end - self.input.start);
            }
        }
    }

    /// Finds the member read in the current object.
    fn find_read(&mut self) {
        self.problem = None;
        let object = Object {
            text: &self.input.buf,
            members: &self.members,
            read: None,
        };
        let mut found = None;
        for i in 0..object.len() {
            let k = object.key(i);
            if &k[1..k.len() - 1] == self.key.as_slice() {
                if found.is_some() {
                    self.problem = Some(format!(
                        "the key \"{}\" appears twice",
                        String::from_utf8_lossy(&self.key)
                    ));
                }
                found = Some(i);
            }
        }
        self.read = found;
        if found.is_none() {
            self.problem = Some(format!(
                "the object has no \"{}\" key",
                String::from_utf8_lossy(&self.key)
            ));
        }
    }

    /// The values of the current object's member read.
    #[inline]
    pub fn values(&mut self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        if let Some(problem) = &self.problem {
            return Err(RecordError::new(ErrorKind::MalformedJson, problem.clone()));
        }
        // (Its fields, not self.object(): the scratch is borrowed beside it.)
        let object = Object {
            text: &self.input.buf,
            members: &self.members,
            read: self.read,
        };
        let member = self.read.expect("no problem means a member read");
        read_item(object.value(member), &self.item, values).map_err(|e| {
            RecordError::new(
                ErrorKind::BadValue,
                format!(
                    "\"{}\": {e}; expected {}",
                    String::from_utf8_lossy(&self.key),
                    self.item.json_shape()
                ),
            )
        })?;
        for item in &self.also {
            let Some(member) = object.named(item.key.as_bytes()) else {
                return Err(RecordError::new(
                    ErrorKind::BadValue,
                    format!("the object has no \"{}\" key ({})", item.key, item.label),
                ));
            };
            read_item(object.value(member), item, &mut self.scratch).map_err(|e| {
                RecordError::new(
                    ErrorKind::BadValue,
                    format!("\"{}\": {e}; expected {}", item.key, item.json_shape()),
                )
            })?;
            values.extend_from_slice(&self.scratch);
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form::{Form, QuatOrder};

    fn reader(input: &str) -> JsonReader {
        let mut r =
            JsonReader::open(Box::new(std::io::Cursor::new(input.to_string())), "t").unwrap();
        r.read_member("quat", *Form::Quat(QuatOrder::ScalarFirst).item());
        r
    }

    /// A record: its line, its members as key=value, and the member read, or its problem.
    type Got = (String, Vec<String>, Result<Option<usize>, String>);

    fn records(input: &str) -> Vec<Got> {
        let mut r = reader(input);
        let mut out = Vec::new();
        while let Some(at) = r.next_record(&mut ()).unwrap() {
            let Fields::Json(object) = r.record().fields else {
                panic!()
            };
            let members = (0..object.len())
                .map(|i| {
                    format!(
                        "{}={}",
                        String::from_utf8_lossy(object.key(i)),
                        String::from_utf8_lossy(object.value(i))
                    )
                })
                .collect();
            let read = match &r.problem {
                Some(p) => Err(p.clone()),
                None => Ok(object.read),
            };
            out.push((at.to_string(), members, read));
        }
        out
    }

    #[test]
    fn lines_and_members() {
        let got = records("{\"t\": 1, \"quat\": [1, 0, 0, 0], \"n\": {\"a\": [1, \"}\"]}}\n\n{\"quat\":[0,1,0,0]}\n");
        assert_eq!(
            got[0].1,
            [
                "\"t\"=1",
                "\"quat\"=[1, 0, 0, 0]",
                "\"n\"={\"a\": [1, \"}\"]}"
            ]
        );
        assert_eq!(got[0].2, Ok(Some(1)));
        assert_eq!(got[1].0, "line 3: ");
    }

    #[test]
    fn escaped_keys() {
        let got = records("{\"a\\\"b\": \"x\\\\\", \"quat\": [1,0,0,0]}");
        assert_eq!(got[0].1, ["\"a\\\"b\"=\"x\\\\\"", "\"quat\"=[1,0,0,0]"]);
    }

    #[test]
    fn top_level_array() {
        let got = records("[\n  {\"quat\": [1, 0, 0, 0]},\n  {\"quat\":\n    [0, 1, 0, 0]}\n]\n");
        assert_eq!(got.len(), 2);
        assert_eq!(got[0].0, "line 2: ");
        assert_eq!(got[1].0, "line 3: ");
        assert_eq!(got[1].1, ["\"quat\"=[0, 1, 0, 0]"]);
    }

    #[test]
    fn pretty_printed_objects_one_after_another() {
        let got = records("{\n  \"quat\": [\n    1,\n    0,\n    0,\n    0\n  ]\n}\n{\n  \"quat\": [0, 1, 0, 0]\n}\n");
        assert_eq!(got.len(), 2);
        assert_eq!(got[0].0, "line 1: ");
        assert_eq!(got[1].0, "line 9: ");
        assert_eq!(got[1].2, Ok(Some(0)));
    }

    #[test]
    fn a_line_cut_short_is_one_bad_record() {
        let got = records(
            "{\"quat\":[1,0,0,0]\n{\"quat\":[0,1,0,0]}\n[1,0]\n{\"quat\":}\n{\"quat\":[1,0,0,0]}",
        );
        let lines: Vec<&str> = got.iter().map(|g| g.0.as_str()).collect();
        assert_eq!(
            lines,
            ["line 1: ", "line 2: ", "line 3: ", "line 4: ", "line 5: "]
        );
        assert!(
            got[0].2.as_ref().unwrap_err().contains("not valid JSON"),
            "{:?}",
            got[0]
        );
        assert_eq!(got[1].2, Ok(Some(0)));
        assert_eq!(got[2].2, Err("expected a JSON object".to_string()));
        assert!(got[3].2.is_err());
        assert_eq!(got[4].2, Ok(Some(0)));
    }

    #[test]
    fn values_of_the_member_read() {
        let mut v = Vec::new();
        let mut r = reader("{\"quat\": [1, 0, 0]}\n{\"q\": 1}\n{\"quat\": [1,0,0,0]\n");
        for expected in [
            ErrorKind::BadValue,
            ErrorKind::MalformedJson,
            ErrorKind::MalformedJson,
        ] {
            r.next_record(&mut ()).unwrap();
            assert_eq!(r.values(&mut v).unwrap_err().kind, expected);
        }
        assert_eq!(r.next_record(&mut ()).unwrap(), None);
    }

    #[test]
    fn timestamps_of_objects() {
        let r = reader("{\"timestamp_ns\": \"1403636579758555392\", \"quat\": [1,0,0,0]}");
        assert_eq!(
            r.record().stamp,
            Some((&b"1403636579758555392"[..], StampUnit::Nanoseconds))
        );
    }
}
