//! The bytes of a stream in one buffer, read in chunks, for the readers that split records in place
//! (CSV, JSON). The buffer grows to hold the longest record; a byte order mark before the first byte
//! is dropped.

use super::{BeforeRead, RawInput};
use crate::diag::Error;
use std::io::{self, Read};

/// The UTF-8 byte order mark, as spreadsheets and some editors write it.
pub const BOM: &[u8] = b"\xef\xbb\xbf";

const CHUNK: usize = 1 << 16;

/// A stream's bytes: `buf[start..end]` is read and not consumed yet.
pub struct Buffer {
    input: RawInput,
    what: String,
    /// The bytes read.
    pub buf: Vec<u8>,
    /// The first byte not consumed.
    pub start: usize,
    /// The end of the bytes read.
    pub end: usize,
    /// Whether the input has ended.
    pub eof: bool,
    /// Whether the first bytes have been read (and a byte order mark dropped).
    begun: bool,
}

impl Buffer {
    /// The bytes of `input`, called `what` in messages ("standard input", a file name).
    pub fn new(input: RawInput, what: &str) -> Buffer {
        Buffer {
            input,
            what: what.to_string(),
            buf: vec![0; CHUNK],
            start: 0,
            end: 0,
            eof: false,
            begun: false,
        }
    }

    /// The bytes of `input` that follow a stream already begun (by another buffer, whose byte order
    /// mark, if any, is behind): none is looked for.
    pub fn resumed(input: RawInput, what: &str) -> Buffer {
        Buffer {
            begun: true,
            ..Buffer::new(input, what)
        }
    }

    /// The bytes read and not consumed, and the input they came from: what is left of the stream.
    /// The buffer is at the end of an empty input afterwards.
    pub fn detach(&mut self) -> (Vec<u8>, RawInput) {
        let held = self.unread().to_vec();
        self.start = self.end;
        let input = std::mem::replace(&mut self.input, Box::new(io::empty()));
        // Where the input has ended it is not read again (a terminal would wait for another Ctrl-D).
        match self.eof {
            true => (held, Box::new(io::empty())),
            false => (held, input),
        }
    }

    /// What the input is called in messages.
    pub fn what(&self) -> &str {
        &self.what
    }

    /// The bytes read and not consumed.
    pub fn unread(&self) -> &[u8] {
        &self.buf[self.start..self.end]
    }

    /// Reads more input after `buf[start..end]`, moving that to the front (and doubling the buffer
    /// when it is more than half full, so that a long record is moved a number of times that grows
    /// with the logarithm of its length); false at the end of the input. One read brings what the
    /// input has ready: a pipe gives at most 64 KiB at a time. `before` is called first.
    pub fn fill(&mut self, before: &mut dyn BeforeRead) -> Result<bool, Error> {
        if self.eof {
            return Ok(false);
        }
        before.before_read()?;
        self.fill_raw().map_err(|source| Error::Read {
            what: self.what.clone(),
            source,
        })
    }

    fn fill_raw(&mut self) -> io::Result<bool> {
        if self.eof {
            return Ok(false);
        }
        if self.start > 0 {
            self.buf.copy_within(self.start..self.end, 0);
            self.end -= self.start;
            self.start = 0;
        }
        if self.end > self.buf.len() / 2 {
            self.buf.resize(self.buf.len() * 2, 0);
        }
        if !self.begun {
            // The first bytes: enough of them to tell a byte order mark, however the input comes.
            self.begun = true;
            while self.end < BOM.len() && self.read()? {}
            if self.buf[..self.end].starts_with(BOM) {
                self.start = BOM.len();
            }
            return Ok(self.start < self.end || (!self.eof && self.read()?));
        }
        self.read()
    }

    /// One read into the free end of the buffer; false at the end of the input.
    fn read(&mut self) -> io::Result<bool> {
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
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A reader that hands out one byte at a time, as a slow pipe may.
    struct Trickle(Vec<u8>, usize);

    impl Read for Trickle {
        fn read(&mut self, out: &mut [u8]) -> io::Result<usize> {
            if self.1 == self.0.len() || out.is_empty() {
                return Ok(0);
            }
            out[0] = self.0[self.1];
            self.1 += 1;
            Ok(1)
        }
    }

    fn all(input: RawInput) -> Vec<u8> {
        let mut b = Buffer::new(input, "t");
        let mut out = Vec::new();
        while b.fill(&mut ()).unwrap() {
            out.extend_from_slice(b.unread());
            b.start = b.end;
        }
        out
    }

    #[test]
    fn a_byte_order_mark_is_dropped_however_the_bytes_come() {
        let text = b"\xef\xbb\xbfa,b\n".to_vec();
        assert_eq!(all(Box::new(io::Cursor::new(text.clone()))), b"a,b\n");
        assert_eq!(all(Box::new(Trickle(text, 0))), b"a,b\n");
        assert_eq!(all(Box::new(Trickle(BOM.to_vec(), 0))), b"");
        assert_eq!(all(Box::new(Trickle(b"\xefx".to_vec(), 0))), b"\xefx");
        assert_eq!(all(Box::new(io::Cursor::new(Vec::new()))), b"");
    }

    #[test]
    fn a_long_record_grows_the_buffer() {
        let long = vec![b'x'; 5 * CHUNK];
        let mut b = Buffer::new(Box::new(io::Cursor::new(long.clone())), "t");
        while b.fill(&mut ()).unwrap() {}
        assert_eq!(b.unread(), &long[..]);
        assert!(b.eof);
    }
}
