//! Text streams: one rotation per line, values split by white space and/or commas; blank lines and
//! lines starting with `#` are skipped.

use crate::diag::{Error, Location};
use crate::value::{parse_value, tokens, Value};
use std::io::{BufRead, BufReader, Read};

/// Reads the records of a text stream one line at a time, reusing its buffers.
pub struct TextReader<R> {
    input: BufReader<R>,
    what: String,
    line: Vec<u8>,
    number: u64,
}

impl<R: Read> TextReader<R> {
    /// Reads `input`, called `what` in messages ("standard input", a file name).
    pub fn new(input: R, what: impl Into<String>) -> TextReader<R> {
        TextReader {
            input: BufReader::with_capacity(1 << 16, input),
            what: what.into(),
            line: Vec::with_capacity(256),
            number: 0,
        }
    }

    /// Whether the next read has to wait for the operating system, so that results written so far
    /// should be flushed first (an interactive or slow producer then sees each result at once).
    pub fn would_wait(&self) -> bool {
        self.input.buffer().is_empty()
    }

    /// Reads the next record into `values` (at most `max` of them are kept; the rest are counted in
    /// the returned total) and returns its location and the number of values on the line, or `None`
    /// at the end of the input.
    pub fn next_record(
        &mut self,
        values: &mut Vec<Value>,
        max: usize,
    ) -> Result<Option<(Location, usize)>, Error> {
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
            let at = Location::Line(self.number);
            let text = std::str::from_utf8(&self.line)
                .map_err(|e| {
                    Error::input(
                        at,
                        format!("not valid UTF-8 (at byte {})", e.valid_up_to() + 1),
                    )
                })?
                .trim();
            if text.is_empty() || text.starts_with('#') {
                continue;
            }
            values.clear();
            let mut count = 0;
            for (i, token) in tokens(text).enumerate() {
                count += 1;
                if i < max {
                    let v = parse_value(token)
                        .map_err(|e| Error::input(at, format!("value {}: {e}", i + 1)))?;
                    values.push(v);
                }
            }
            return Ok(Some((at, count)));
        }
    }
}
