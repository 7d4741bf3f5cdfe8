//! Text streams: one rotation per line, values split by white space and/or commas; blank lines and
//! lines starting with `#` are skipped.

use super::{Item, RecordError};
use crate::diag::{Error, Location};
use crate::value::{parse_value, tokens, Value};
use std::io::{BufRead, BufReader, Read};

/// Reads the records of a text stream one line at a time, reusing its buffers.
pub struct TextReader<R> {
    lines: Lines<R>,
}

/// The lines of a stream that hold records: blank lines and lines starting with `#` are skipped, and
/// a byte order mark before the first; one reused buffer. Text and trajectory files read through it.
pub(super) struct Lines<R> {
    input: BufReader<R>,
    what: String,
    /// The current line, as read (line break included).
    pub(super) line: Vec<u8>,
    number: u64,
}

impl<R: Read> Lines<R> {
    /// The lines of `input`, called `what` in messages ("standard input", a file name).
    pub(super) fn new(input: R, what: &str) -> Lines<R> {
        Lines {
            input: BufReader::with_capacity(1 << 16, input),
            what: what.to_string(),
            line: Vec::with_capacity(256),
            number: 0,
        }
    }

    /// Whether the next read has to wait for the operating system.
    pub(super) fn would_wait(&self) -> bool {
        self.input.buffer().is_empty()
    }

    /// Advances to the next line that holds a record; `None` at the end of the input.
    pub(super) fn next_record(&mut self) -> Result<Option<Location>, Error> {
        loop {
            self.line.clear();
            let n = self
                .input
                .read_until(b'\n', &mut self.line)
                .map_err(|source| Error::Read {
                    what: self.what.clone(),
                    source,
                })?;
            if n == 0 {
                return Ok(None);
            }
            self.number += 1;
            if self.number == 1 && self.line.starts_with(super::csv::BOM) {
                self.line.drain(..super::csv::BOM.len());
            }
            let text = self.line.trim_ascii();
            if text.is_empty() || text.starts_with(b"#") {
                continue;
            }
            return Ok(Some(Location::Line(self.number)));
        }
    }
}

impl<R: Read> TextReader<R> {
    /// Reads `input`, called `what` in messages ("standard input", a file name).
    pub fn new(input: R, what: &str) -> TextReader<R> {
        TextReader {
            lines: Lines::new(input, what),
        }
    }

    /// Whether the next read has to wait for the operating system.
    pub fn would_wait(&self) -> bool {
        self.lines.would_wait()
    }

    /// Advances to the next line that holds a record; `None` at the end of the input.
    pub fn next_record(&mut self) -> Result<Option<Location>, Error> {
        self.lines.next_record()
    }

    /// The values of the current line, which must be those of `item`.
    pub fn values(&self, item: &Item, values: &mut Vec<Value>) -> Result<(), RecordError> {
        values.clear();
        let text = std::str::from_utf8(self.lines.line.trim_ascii()).map_err(|e| {
            RecordError::new(
                "bad value",
                format!("not valid UTF-8 (at byte {})", e.valid_up_to() + 1),
            )
        })?;
        let wanted = item.len();
        let mut count = 0;
        for (i, token) in tokens(text).enumerate() {
            count += 1;
            if i < wanted {
                let v = parse_value(token)
                    .map_err(|e| RecordError::new("bad value", format!("value {}: {e}", i + 1)))?;
                values.push(v);
            }
        }
        if count != wanted {
            return Err(RecordError::new(
                "wrong number of values",
                format!(
                    "{} takes {wanted} values ({}), got {count}",
                    item.label,
                    item.names.join(" ")
                ),
            ));
        }
        Ok(())
    }
}
