//! Text streams: one record per line, values split by white space and/or commas (brackets and
//! parentheses, as numpy prints arrays, are separators too, and a record whose brackets are not yet
//! closed goes on over the line break); blank lines and lines starting with `#` are skipped. Output:
//! the values of each record on a line, separated by spaces, or labelled `key=v1,v2` for reports.

use super::lines::Lines;
use super::sink::Sink;
use super::BeforeRead;
use super::{Item, Layout, RawInput, RecordError};
use crate::diag::{Error, ErrorKind, Location};
use crate::value::{parse_value, tokens, Value};
use std::io;

/// Reads the records of a text stream, reusing its buffers.
pub struct TextReader {
    lines: Lines,
    item: Item,
    /// The items read after it.
    also: Vec<Item>,
}

impl TextReader {
    /// Reads `input`, called `what` in messages ("standard input", a file name), whose records
    /// hold `item`.
    pub fn new(input: RawInput, what: &str, item: Item) -> TextReader {
        TextReader {
            lines: Lines::new(input, what),
            item,
            also: Vec::new(),
        }
    }

    /// A reader of `input`, the rest of this reader's stream after `lines` lines.
    pub fn resume(&self, input: RawInput, lines: u64) -> TextReader {
        TextReader {
            lines: Lines::resumed(input, self.lines.what(), lines),
            item: self.item,
            also: self.also.clone(),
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

    /// Reads `also` too, the values after the item's on each line.
    pub fn also_read(&mut self, also: &[Item]) {
        self.also = also.to_vec();
    }

    /// Advances to the next record; `None` at the end of the input.
    pub fn next_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        let at = self.lines.next_record(before)?;
        // [[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]: a record is whole when its brackets are closed.
        while at.is_some()
            && open_brackets(&self.lines.line)
            && self.lines.continue_record(before)?
        {}
        Ok(at)
    }

    /// The values of the current record, which must be those of the item.
    pub fn values(&self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        let text = std::str::from_utf8(self.lines.line.trim_ascii()).map_err(|e| {
            RecordError::new(
                ErrorKind::BadValue,
                format!("not valid UTF-8 (at byte {})", e.valid_up_to() + 1),
            )
        })?;
        let wanted = self.item.len() + self.also.iter().map(Item::len).sum::<usize>();
        let mut count = 0;
        for (i, token) in tokens(text).enumerate() {
            count += 1;
            if i < wanted {
                let v = parse_value(token).map_err(|e| {
                    RecordError::new(ErrorKind::BadValue, format!("value {}: {e}", i + 1))
                })?;
                values.push(v);
            }
        }
        super::count_values(&self.item, &self.also, count)
    }
}

/// Whether `line` opens more brackets or parentheses than it closes.
fn open_brackets(line: &[u8]) -> bool {
    let mut depth = 0i64;
    for &b in line {
        match b {
            b'[' | b'(' => depth += 1,
            b']' | b')' => depth -= 1,
            _ => {}
        }
    }
    depth > 0
}

/// Writes each record's results on a line.
pub struct TextWriter {
    pub(super) sink: Sink,
    layout: Layout,
}

impl TextWriter {
    /// A writer like this one into a sink in memory.
    pub fn fork(&self) -> TextWriter {
        TextWriter {
            sink: self.sink.memory(),
            layout: self.layout.clone(),
        }
    }
}

impl TextWriter {
    /// A writer into `sink`.
    pub fn new(sink: Sink, layout: Layout) -> TextWriter {
        TextWriter { sink, layout }
    }

    /// Writes one record's results (an empty line for none).
    #[inline]
    pub fn record(&mut self, results: Option<&[f64]>) -> io::Result<()> {
        match results {
            Some(values) if self.layout.labelled => {
                let mut offset = 0;
                let mut first = true;
                for item in &self.layout.items {
                    let values = &values[offset..offset + item.len()];
                    offset += item.len();
                    if values.iter().all(|x| x.is_nan()) {
                        continue; // a value the record does not have
                    }
                    if !first {
                        self.sink.buf.push(b' ');
                    }
                    first = false;
                    self.sink.buf.extend_from_slice(item.key.as_bytes());
                    self.sink.buf.push(b'=');
                    self.sink.item(item, values, b',');
                }
            }
            Some(values) => self.sink.results(&self.layout.items, values, b' '),
            None => {}
        }
        self.sink.buf.push(b'\n');
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn records(text: &str, item: Item) -> Vec<Result<Vec<f64>, String>> {
        let mut r = TextReader::new(Box::new(std::io::Cursor::new(text.to_string())), "t", item);
        let mut out = Vec::new();
        let mut values = Vec::new();
        while r.next_record(&mut ()).unwrap().is_some() {
            out.push(
                r.values(&mut values)
                    .map(|()| values.iter().map(|v| v.number).collect())
                    .map_err(|e| e.message),
            );
        }
        out
    }

    fn layout(items: Vec<Item>, labelled: bool) -> Layout {
        Layout {
            items,
            keep_input: false,
            delimiter: b',',
            header: true,
            labelled,
            precision: None,
        }
    }

    #[test]
    fn records_as_lines_plain_or_labelled() {
        use crate::io::sink::testing::sink;
        let (s, out) = sink();
        let mut w = TextWriter::new(s, layout(vec![Item::VECTOR, Item::ANGLE], false));
        w.record(Some(&[1.0, -0.5, 0.0, 2.0])).unwrap();
        w.record(None).unwrap();
        w.sink.flush().unwrap();
        assert_eq!(out.text(), "1 -0.5 0 2\n\n");
        // Labelled, a value the record does not have (NaN) is left out.
        let (s, out) = sink();
        let mut w = TextWriter::new(s, layout(vec![Item::AXIS, Item::ANGLE], true));
        w.record(Some(&[0.0, 0.0, 1.0, 0.5])).unwrap();
        w.record(Some(&[f64::NAN, f64::NAN, f64::NAN, 0.5]))
            .unwrap();
        w.sink.flush().unwrap();
        assert_eq!(out.text(), "axis=0,0,1 angle=0.5\nangle=0.5\n");
    }

    #[test]
    fn numpy_arrays_over_several_lines() {
        let matrix = crate::form::Form::Matrix.item();
        let got = records(
            "[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]\n# c\n[[0, -1, 0], [1, 0, 0], [0, 0, 1]]\n",
            *matrix,
        );
        assert_eq!(got.len(), 2);
        assert_eq!(
            got[0],
            Ok(vec![1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0])
        );
        assert_eq!(
            got[1],
            Ok(vec![0.0, -1.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0])
        );
        let got = records("(1, 0, 0)\n[1 2\n", Item::VECTOR);
        assert_eq!(got[0], Ok(vec![1.0, 0.0, 0.0]));
        assert_eq!(
            got[1],
            Err("a vector takes 3 values (x y z), got 2".to_string())
        );
    }
}
