//! Reading records and writing results: one reader/writer pair per stream format.

pub mod text;

use crate::format::NumberFormat;
use std::io::{self, BufWriter, StdoutLock, Write};

/// The one buffered writer of a run's results.
pub struct Output {
    out: BufWriter<StdoutLock<'static>>,
    line: Vec<u8>,
    numbers: NumberFormat,
}

impl Output {
    /// Results to stdout, numbers formatted with `precision` decimals or shortest round-trip.
    pub fn stdout(precision: Option<usize>) -> Output {
        Output {
            out: BufWriter::with_capacity(1 << 16, io::stdout().lock()),
            line: Vec::with_capacity(256),
            numbers: NumberFormat::new(precision),
        }
    }

    /// Writes one line of values separated by single spaces.
    pub fn values_line(&mut self, values: &[f64]) -> io::Result<()> {
        self.line.clear();
        for (i, &x) in values.iter().enumerate() {
            if i > 0 {
                self.line.push(b' ');
            }
            self.numbers.write(&mut self.line, x);
        }
        self.line.push(b'\n');
        self.out.write_all(&self.line)
    }

    /// Hands everything written so far to the operating system.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.flush()
    }
}
