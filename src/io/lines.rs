//! The lines of a stream that hold records: blank lines and lines starting with `#` are skipped, a
//! byte order mark before the first is dropped, and one buffer is reused. Text and trajectory files
//! read through it.

use super::buffer::BOM;
use super::{BeforeRead, RawInput};
use crate::diag::{Error, Location};
use std::io::{BufRead, BufReader};

/// A stream read line by line.
pub struct Lines {
    input: BufReader<RawInput>,
    what: String,
    /// The current record's text, as read (line breaks included).
    pub line: Vec<u8>,
    number: u64,
    /// Whether the input has ended (a line without a line break was its last): it is not read
    /// again, as a terminal would wait for another Ctrl-D.
    ended: bool,
}

impl Lines {
    /// The lines of `input`, called `what` in messages ("standard input", a file name).
    pub fn new(input: RawInput, what: &str) -> Lines {
        Lines {
            input: BufReader::with_capacity(1 << 16, input),
            what: what.to_string(),
            line: Vec::with_capacity(256),
            number: 0,
            ended: false,
        }
    }

    /// The lines of `input` that follow `number` lines of a stream already begun (whose byte order
    /// mark, if any, is behind).
    pub fn resumed(input: RawInput, what: &str, number: u64) -> Lines {
        debug_assert!(number > 0, "a stream is resumed after its first line");
        Lines {
            number,
            ..Lines::new(input, what)
        }
    }

    /// The bytes read and not consumed, and the input they came from: what is left of the stream
    /// after the current line. The lines are at the end of an empty input afterwards.
    pub fn detach(&mut self) -> (Vec<u8>, RawInput) {
        let held = self.input.buffer().to_vec();
        let empty: RawInput = Box::new(std::io::empty());
        let input = std::mem::replace(&mut self.input, BufReader::new(empty)).into_inner();
        match self.ended {
            true => (held, Box::new(std::io::empty())),
            false => (held, input),
        }
    }

    /// How many bytes were read from the input and not consumed.
    pub fn held(&self) -> usize {
        self.input.buffer().len()
    }

    /// Whether no byte read from the input is left, nor any line begun (after a read that failed).
    pub fn drained(&self) -> bool {
        self.input.buffer().is_empty() && self.line.is_empty()
    }

    /// What the input is called in messages.
    pub fn what(&self) -> &str {
        &self.what
    }

    /// Appends the next line to [`Lines::line`], `before` called where it is not read whole yet;
    /// false at the end of the input.
    fn read_line(&mut self, before: &mut dyn BeforeRead) -> Result<bool, Error> {
        if self.ended {
            return Ok(false);
        }
        if memchr::memchr(b'\n', self.input.buffer()).is_none() {
            before.before_read()?;
        }
        let n = self
            .input
            .read_until(b'\n', &mut self.line)
            .map_err(|source| Error::Read {
                what: self.what.clone(),
                source,
            })?;
        if n == 0 || self.line.last() != Some(&b'\n') {
            self.ended = true;
        }
        if n > 0 {
            self.number += 1;
            if self.number == 1 && self.line.starts_with(BOM) {
                self.line.drain(..BOM.len());
            }
        }
        Ok(n > 0)
    }

    /// Advances to the next line that holds a record; `None` at the end of the input.
    pub fn next_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        while self.next_line(before)? {
            let text = self.line.trim_ascii();
            if !text.is_empty() && !text.starts_with(b"#") {
                return Ok(Some(Location::Line(self.number)));
            }
        }
        Ok(None)
    }

    /// Advances to the next line, whatever it holds (into [`Lines::line`]); false at the end of the
    /// input.
    pub fn next_line(&mut self, before: &mut dyn BeforeRead) -> Result<bool, Error> {
        self.line.clear();
        self.read_line(before)
    }

    /// The number of the current line, from 1.
    pub fn number(&self) -> u64 {
        self.number
    }

    /// Appends the next line to the current record (a record that goes on over a line break);
    /// false at the end of the input.
    pub fn continue_record(&mut self, before: &mut dyn BeforeRead) -> Result<bool, Error> {
        self.read_line(before)
    }
}
