//! JSON Lines streams: one object per line, or the elements of one top-level array. The rotation sits
//! under its form's key; every other member passes through as it was written.

use super::{Item, RecordError, Shape};
use crate::diag::{Error, Location};
use crate::value::Value;
use serde::de::IgnoredAny;
use std::io::{BufRead, BufReader, Read};

/// One member of an object: the spans of its key (quotes included) and of its value.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Member {
    /// The key as written, quotes included.
    pub key: (usize, usize),
    /// The value as written.
    pub value: (usize, usize),
}

/// Reads JSON objects one at a time.
pub struct JsonReader<R> {
    input: BufReader<R>,
    what: String,
    key: &'static str,
    /// The text of the current record (JSON Lines), or the unconsumed input (array).
    buf: Vec<u8>,
    /// The current object within `buf`.
    object: (usize, usize),
    members: Vec<Member>,
    rotation: Option<usize>,
    problem: Option<String>,
    mode: Mode,
    line: u64,
    next_line: u64,
    /// The line of `buf[0]` (array mode).
    buf_line: u64,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    Start,
    Lines,
    Array { consumed: usize, done: bool },
}

impl<R: Read> JsonReader<R> {
    /// Reads `input`, whose values are under the key of `item`.
    pub fn new(input: R, what: &str, item: &Item) -> JsonReader<R> {
        JsonReader {
            input: BufReader::with_capacity(1 << 16, input),
            what: what.to_string(),
            key: item.key,
            buf: Vec::with_capacity(1024),
            object: (0, 0),
            members: Vec::new(),
            rotation: None,
            problem: None,
            mode: Mode::Start,
            line: 0,
            next_line: 0,
            buf_line: 0,
        }
    }

    /// Whether the next read has to wait for the operating system.
    pub fn would_wait(&self) -> bool {
        self.input.buffer().is_empty()
    }

    fn read_line(&mut self) -> Result<usize, Error> {
        let n = self
            .input
            .read_until(b'\n', &mut self.buf)
            .map_err(|source| Error::Read {
                what: self.what.clone(),
                source,
            })?;
        if n > 0 {
            self.next_line += 1;
        }
        Ok(n)
    }

    /// Advances to the next object; `None` at the end of the input.
    pub fn next_record(&mut self) -> Result<Option<Location>, Error> {
        self.members.clear();
        self.rotation = None;
        self.problem = None;
        if let Mode::Array { .. } = self.mode {
            return self.next_element();
        }
        loop {
            self.buf.clear();
            if self.read_line()? == 0 {
                return Ok(None);
            }
            if self.next_line == 1 && self.buf.starts_with(super::csv::BOM) {
                self.buf.drain(..super::csv::BOM.len());
            }
            let Some(first) = self.buf.iter().position(|b| !b.is_ascii_whitespace()) else {
                continue;
            };
            self.line = self.next_line;
            if self.mode == Mode::Start && self.buf[first] == b'[' {
                self.buf_line = self.line;
                self.mode = Mode::Array {
                    consumed: first + 1,
                    done: false,
                };
                return self.next_element();
            }
            self.mode = Mode::Lines;
            let mut end = self.buf.len();
            while end > first && self.buf[end - 1].is_ascii_whitespace() {
                end -= 1;
            }
            self.object = (first, end);
            self.parse_object();
            return Ok(Some(Location::Line(self.line)));
        }
    }

    /// The next element of a top-level array, read line by line until it is complete.
    fn next_element(&mut self) -> Result<Option<Location>, Error> {
        let Mode::Array { consumed, done } = self.mode else {
            unreachable!("only called in array mode")
        };
        if done {
            return Ok(None);
        }
        // Drop what earlier elements used, keeping count of its lines.
        self.buf_line += self.buf[..consumed].iter().filter(|&&b| b == b'\n').count() as u64;
        self.buf.drain(..consumed);
        let mut start = 0;
        loop {
            // White space, and the comma between elements.
            while start < self.buf.len()
                && (self.buf[start].is_ascii_whitespace() || self.buf[start] == b',')
            {
                start += 1;
            }
            if start == self.buf.len() {
                if self.read_line()? == 0 {
                    return Err(Error::input(
                        Location::Line(self.next_line),
                        "the top-level JSON array is not closed with ]",
                    ));
                }
                continue;
            }
            if self.buf[start] == b']' {
                self.mode = Mode::Array {
                    consumed: start + 1,
                    done: true,
                };
                return Ok(None);
            }
            if matches!(self.buf[start], b'}' | b':') {
                // Not the start of any value: the array is malformed past repair.
                let line = self.buf_line
                    + self.buf[..start].iter().filter(|&&b| b == b'\n').count() as u64;
                return Err(Error::input(
                    Location::Line(line),
                    format!(
                        "unexpected '{}' in the top-level JSON array",
                        self.buf[start] as char
                    ),
                ));
            }
            if let Some(len) = value_end(&self.buf[start..]) {
                let end = start + len;
                self.line = self.buf_line
                    + self.buf[..start].iter().filter(|&&b| b == b'\n').count() as u64;
                self.object = (start, end);
                self.mode = Mode::Array {
                    consumed: end,
                    done: false,
                };
                self.parse_object();
                return Ok(Some(Location::Line(self.line)));
            }
            if self.read_line()? == 0 {
                return Err(Error::input(
                    Location::Line(self.next_line),
                    "the input ends inside a JSON value",
                ));
            }
        }
    }

    /// Checks the object's syntax and finds its members and the rotation's key.
    fn parse_object(&mut self) {
        let text = &self.buf[self.object.0..self.object.1];
        if let Err(e) = serde_json::from_slice::<IgnoredAny>(text) {
            self.problem = Some(format!(
                "not valid JSON: {} (column {})",
                describe(&e),
                e.column()
            ));
            return;
        }
        if text.first() != Some(&b'{') {
            self.problem = Some("expected a JSON object".to_string());
            return;
        }
        let base = self.object.0;
        let mut pos = 1;
        loop {
            pos = skip_ws(text, pos);
            if text[pos] == b'}' {
                break;
            }
            let key = (
                pos,
                pos + value_end(&text[pos..]).expect("checked by serde_json"),
            );
            pos = skip_ws(text, skip_ws(text, key.1) + 1); // past the colon
            let value = (
                pos,
                pos + value_end(&text[pos..]).expect("checked by serde_json"),
            );
            if &text[key.0 + 1..key.1 - 1] == self.key.as_bytes() {
                if self.rotation.is_some() {
                    self.problem = Some(format!("the key \"{}\" appears twice", self.key));
                }
                self.rotation = Some(self.members.len());
            }
            self.members.push(Member {
                key: (base + key.0, base + key.1),
                value: (base + value.0, base + value.1),
            });
            pos = skip_ws(text, value.1);
            if text[pos] == b',' {
                pos += 1;
            }
        }
        if self.rotation.is_none() && self.problem.is_none() {
            self.problem = Some(format!("the object has no \"{}\" key", self.key));
        }
    }

    /// The text the spans of [`JsonReader::members`] point into.
    pub fn text(&self) -> &[u8] {
        &self.buf
    }

    /// The members of the current object (none where it could not be read).
    pub fn members(&self) -> &[Member] {
        &self.members
    }

    /// Which member is the rotation.
    pub fn rotation(&self) -> &Option<usize> {
        &self.rotation
    }

    /// The values of `item` in the current object.
    pub fn values(&self, item: &Item, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        if let Some(problem) = &self.problem {
            return Err(RecordError::new("malformed JSON", problem.clone()));
        }
        let member = self.members[self.rotation.expect("no problem means a rotation")];
        let text = &self.buf[member.value.0..member.value.1];
        let bad = |e: serde_json::Error| {
            RecordError::new(
                "bad value",
                format!(
                    "\"{}\": {}; expected {}",
                    item.key,
                    describe(&e),
                    item.json_shape()
                ),
            )
        };
        let mut push = |xs: &[f64]| values.extend(xs.iter().map(|&x| Value::plain(x)));
        match (item.shape, item.len()) {
            (Shape::Rows(3), 9) => match serde_json::from_slice::<[[f64; 3]; 3]>(text) {
                Ok(m) => push(m.as_flattened()),
                Err(e) => push(&serde_json::from_slice::<[f64; 9]>(text).map_err(|_| bad(e))?),
            },
            (Shape::Rows(4), 16) => match serde_json::from_slice::<[[f64; 4]; 4]>(text) {
                Ok(m) => push(m.as_flattened()),
                Err(e) => push(&serde_json::from_slice::<[f64; 16]>(text).map_err(|_| bad(e))?),
            },
            (Shape::Rows(4), 12) => match serde_json::from_slice::<[[f64; 4]; 3]>(text) {
                Ok(m) => push(m.as_flattened()),
                Err(e) => push(&serde_json::from_slice::<[f64; 12]>(text).map_err(|_| bad(e))?),
            },
            (_, 7) => push(&serde_json::from_slice::<[f64; 7]>(text).map_err(bad)?),
            (_, 6) => push(&serde_json::from_slice::<[f64; 6]>(text).map_err(bad)?),
            (Shape::AxisAngle, _) => {
                let a: AxisAngle = serde_json::from_slice(text).map_err(bad)?;
                push(&[a.axis[0], a.axis[1], a.axis[2], a.angle]);
            }
            (_, 4) => push(&serde_json::from_slice::<[f64; 4]>(text).map_err(bad)?),
            (_, 3) => push(&serde_json::from_slice::<[f64; 3]>(text).map_err(bad)?),
            _ => unreachable!("only rotations and vectors are read"),
        }
        Ok(())
    }
}

#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct AxisAngle {
    axis: [f64; 3],
    angle: f64,
}

/// A serde_json error without its position, which is within one record's text, not the input's.
fn describe(e: &serde_json::Error) -> String {
    let text = e.to_string();
    match text.rfind(" at line ") {
        Some(i) => text[..i].to_string(),
        None => text,
    }
}

fn skip_ws(text: &[u8], mut pos: usize) -> usize {
    while pos < text.len() && text[pos].is_ascii_whitespace() {
        pos += 1;
    }
    pos
}

/// The length of the JSON value at the start of `text` (no leading white space), or `None` where the
/// text ends first. Strings, nesting and escapes are followed without recursion.
pub fn value_end(text: &[u8]) -> Option<usize> {
    let mut depth = 0usize;
    let mut pos = 0;
    let mut in_string = false;
    while pos < text.len() {
        let b = text[pos];
        if in_string {
            match b {
                b'\\' => pos += 1,
                b'"' => {
                    in_string = false;
                    if depth == 0 {
                        return Some(pos + 1);
                    }
                }
                _ => {}
            }
        } else {
            match b {
                b'"' => in_string = true,
                b'{' | b'[' => depth += 1,
                b'}' | b']' => {
                    if depth == 0 {
                        return Some(pos);
                    }
                    depth -= 1;
                    if depth == 0 {
                        return Some(pos + 1);
                    }
                }
                b',' | b':' if depth == 0 => return Some(pos),
                b if depth == 0 && b.is_ascii_whitespace() => return Some(pos),
                _ => {}
            }
        }
        pos += 1;
    }
    // A number or literal may end with the text; anything open may not.
    (depth == 0 && !in_string && pos > 0 && !matches!(text[0], b'"' | b'{' | b'[')).then_some(pos)
}

/// Whether `text` is a JSON number, so that a CSV field can become one rather than a string.
pub fn is_json_number(text: &[u8]) -> bool {
    let mut p = 0;
    let digits = |p: &mut usize| {
        let s = *p;
        while *p < text.len() && text[*p].is_ascii_digit() {
            *p += 1;
        }
        *p > s
    };
    if text.get(p) == Some(&b'-') {
        p += 1;
    }
    match text.get(p) {
        Some(b'0') => p += 1,
        Some(b'1'..=b'9') => {
            digits(&mut p);
        }
        _ => return false,
    }
    if text.get(p) == Some(&b'.') {
        p += 1;
        if !digits(&mut p) {
            return false;
        }
    }
    if matches!(text.get(p), Some(b'e' | b'E')) {
        p += 1;
        if matches!(text.get(p), Some(b'+' | b'-')) {
            p += 1;
        }
        if !digits(&mut p) {
            return false;
        }
    }
    p == text.len()
}

/// Appends `text` to `out` as a JSON string.
pub fn push_string(out: &mut Vec<u8>, text: &str) {
    serde_json::to_writer(&mut *out, text).expect("writing to a Vec cannot fail");
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form::Form;

    fn quat() -> Item {
        Item::of(Form::Quat, false)
    }

    fn keys(input: &str) -> Vec<(String, Vec<String>, Option<usize>)> {
        let mut r = JsonReader::new(input.as_bytes(), "t", &quat());
        let mut out = Vec::new();
        while let Some(at) = r.next_record().unwrap() {
            let text = r.text();
            let members = r
                .members()
                .iter()
                .map(|m| {
                    format!(
                        "{}={}",
                        String::from_utf8_lossy(&text[m.key.0..m.key.1]),
                        String::from_utf8_lossy(&text[m.value.0..m.value.1])
                    )
                })
                .collect();
            out.push((at.to_string(), members, *r.rotation()));
        }
        out
    }

    #[test]
    fn lines_and_members() {
        let got = keys("{\"t\": 1, \"quat\": [1, 0, 0, 0], \"n\": {\"a\": [1, \"}\"]}}\n\n{\"quat\":[0,1,0,0]}\n");
        assert_eq!(
            got[0].1,
            [
                "\"t\"=1",
                "\"quat\"=[1, 0, 0, 0]",
                "\"n\"={\"a\": [1, \"}\"]}"
            ]
        );
        assert_eq!(got[0].2, Some(1));
        assert_eq!(got[1].0, "line 3: ");
    }

    #[test]
    fn escaped_keys() {
        let got = keys("{\"a\\\"b\": \"x\\\\\", \"quat\": [1,0,0,0]}");
        assert_eq!(got[0].1, ["\"a\\\"b\"=\"x\\\\\"", "\"quat\"=[1,0,0,0]"]);
    }

    #[test]
    fn top_level_array() {
        let got = keys("[\n  {\"quat\": [1, 0, 0, 0]},\n  {\"quat\":\n    [0, 1, 0, 0]}\n]\n");
        assert_eq!(got.len(), 2);
        assert_eq!(got[0].0, "line 2: ");
        assert_eq!(got[1].0, "line 3: ");
        assert_eq!(got[1].1, ["\"quat\"=[0, 1, 0, 0]"]);
    }

    #[test]
    fn values_of_each_form() {
        let mut v = Vec::new();
        let mut r = JsonReader::new(
            "{\"matrix\": [1,0,0,0,1,0,0,0,1]}".as_bytes(),
            "t",
            &Item::of(Form::Matrix, false),
        );
        r.next_record().unwrap();
        r.values(&Item::of(Form::Matrix, false), &mut v).unwrap();
        assert_eq!(v.len(), 9);
        let mut r = JsonReader::new(
            "{\"axis_angle\": {\"axis\": [0,0,1], \"angle\": 1}}".as_bytes(),
            "t",
            &Item::of(Form::AxisAngle, false),
        );
        r.next_record().unwrap();
        r.values(&Item::of(Form::AxisAngle, false), &mut v).unwrap();
        assert_eq!(
            v.iter().map(|x| x.number).collect::<Vec<_>>(),
            [0.0, 0.0, 1.0, 1.0]
        );
        let mut r = JsonReader::new(
            "{\"quat\": [1, 0, 0]}\n{\"q\": 1}\n{\"quat\": [1,0,0,0]\n".as_bytes(),
            "t",
            &Item::of(Form::Quat, false),
        );
        for expected in ["bad value", "malformed JSON", "malformed JSON"] {
            r.next_record().unwrap();
            assert_eq!(
                r.values(&Item::of(Form::Quat, false), &mut v)
                    .unwrap_err()
                    .kind,
                expected
            );
        }
    }

    #[test]
    fn json_numbers() {
        for ok in ["0", "-1", "1.5", "1e-7", "2E+3", "-0.0"] {
            assert!(is_json_number(ok.as_bytes()), "{ok}");
        }
        for bad in ["", "01", "1.", ".5", "+1", "1e", "abc", "0x10", "NaN", "1 "] {
            assert!(!is_json_number(bad.as_bytes()), "{bad}");
        }
    }
}
