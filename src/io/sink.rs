//! The one buffered output of a run, and the writing of numbers into it: records are formatted
//! straight into the buffer, which is handed to the operating system in large chunks.

use super::{Item, Shape};
use crate::format::NumberFormat;
use std::io::{self, Write};

/// Past this many bytes of output, the buffer is handed to the operating system.
const CHUNK: usize = 1 << 16;

/// Where a writer's bytes go: to the operating system, or (a sink of a parallel run's worker) kept
/// in memory for the run to write in order.
pub struct Sink {
    out: Option<Box<dyn Write + Send>>,
    /// Output not yet handed to `out`.
    pub buf: Vec<u8>,
    /// The end of the last whole record in `buf`.
    mark: usize,
    numbers: NumberFormat,
}

impl Sink {
    /// A sink into `out`, writing numbers with `precision` decimals (none: the shortest exact).
    pub fn new(out: Box<dyn Write + Send>, precision: Option<usize>) -> Sink {
        Sink {
            out: Some(out),
            buf: Vec::with_capacity(CHUNK + 4096),
            mark: 0,
            numbers: NumberFormat::new(precision),
        }
    }

    /// A sink that keeps everything written in memory, writing numbers as this one does.
    pub fn memory(&self) -> Sink {
        Sink {
            out: None,
            buf: Vec::new(),
            mark: 0,
            numbers: NumberFormat::new(self.numbers.precision()),
        }
    }

    /// Ends a record: hands a full buffer to the operating system.
    #[inline]
    pub fn end_record(&mut self) -> io::Result<()> {
        if self.buf.len() >= CHUNK {
            if let Some(out) = &mut self.out {
                out.write_all(&self.buf)?;
                self.buf.clear();
            }
        }
        self.mark = self.buf.len();
        Ok(())
    }

    /// Swaps the bytes kept (of a sink in memory) with `bytes`, which is emptied first.
    pub fn swap(&mut self, bytes: &mut Vec<u8>) {
        bytes.clear();
        std::mem::swap(&mut self.buf, bytes);
        self.mark = 0;
    }

    /// Writes `bytes` after everything written so far, and hands it all to the operating system.
    pub fn put(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.flush()?;
        match &mut self.out {
            Some(out) => {
                out.write_all(bytes)?;
                out.flush()
            }
            None => {
                self.buf.extend_from_slice(bytes);
                self.mark = self.buf.len();
                Ok(())
            }
        }
    }

    /// Keeps what was written since the last record (a header) even where the next is discarded.
    pub fn commit(&mut self) {
        self.mark = self.buf.len();
    }

    /// Drops what was written since the last record.
    pub fn discard(&mut self) {
        self.buf.truncate(self.mark);
    }

    /// Hands everything written so far to the operating system.
    pub fn flush(&mut self) -> io::Result<()> {
        let Some(out) = &mut self.out else {
            return Ok(()); // in memory, until the run writes it
        };
        out.write_all(&self.buf)?;
        self.buf.clear();
        self.mark = 0;
        out.flush()
    }

    /// Appends one number (finite).
    #[inline]
    pub fn number(&mut self, x: f64) {
        self.numbers.write(&mut self.buf, x);
    }

    /// Appends numbers separated by `separator`.
    #[inline]
    pub fn numbers(&mut self, values: &[f64], separator: u8) {
        for (i, &x) in values.iter().enumerate() {
            if i > 0 {
                self.buf.push(separator);
            }
            self.number(x);
        }
    }

    /// Appends the values of an item: numbers, or `true`/`false` for a flag; nothing for a value that
    /// the record does not have (NaN).
    #[inline]
    pub fn item(&mut self, item: &Item, values: &[f64], separator: u8) {
        if item.shape == Shape::Flag {
            self.buf
                .extend_from_slice(if values[0] == 1.0 { b"true" } else { b"false" });
            return;
        }
        for (i, &x) in values.iter().enumerate() {
            if i > 0 {
                self.buf.push(separator);
            }
            if !x.is_nan() {
                self.number(x);
            }
        }
    }

    /// Appends the results of several items, one after the other, separated by `separator`.
    #[inline]
    pub fn results(&mut self, items: &[Item], results: &[f64], separator: u8) {
        let mut offset = 0;
        for (k, item) in items.iter().enumerate() {
            if k > 0 {
                self.buf.push(separator);
            }
            self.item(item, &results[offset..offset + item.len()], separator);
            offset += item.len();
        }
    }
}

/// A sink whose bytes the tests read back.
#[cfg(test)]
pub(crate) mod testing {
    use super::Sink;
    use std::io::Write;
    use std::sync::{Arc, Mutex};

    /// What a sink wrote, kept to be read.
    #[derive(Clone, Default)]
    pub struct Written(Arc<Mutex<Vec<u8>>>);

    impl Write for Written {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.lock().expect("not poisoned").extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    impl Written {
        /// The text written so far.
        pub fn text(&self) -> String {
            String::from_utf8(self.0.lock().expect("not poisoned").clone()).expect("UTF-8")
        }
    }

    /// A sink of shortest numbers, and what it writes.
    pub fn sink() -> (Sink, Written) {
        let out = Written::default();
        (Sink::new(Box::new(out.clone()), None), out)
    }
}
