//! CSV streams (RFC 4180: quoted fields may hold delimiters, quotes and line breaks).
//!
//! The reader keeps each record's raw bytes and the span of every field, so the columns that are not
//! read pass through byte for byte, quotes and all, and nothing is allocated per record. The writer
//! lays each record out as the input's: its fields in their places, the outputs where the values read
//! were, under a header made the same way (from a CSV header, a JSON object's keys, or the outputs'
//! own columns).

mod read;
mod write;

#[cfg(test)]
pub(crate) use read::tests::reader as test_reader;
pub use read::CsvReader;
pub use write::CsvWriter;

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
    #[inline(always)]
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

    #[test]
    fn quoting_on_output() {
        let mut out = Vec::new();
        push_field(&mut out, b"a,b", b',');
        push_field(&mut out, b"q\"", b';');
        push_field(&mut out, b"plain", b',');
        assert_eq!(out, b"\"a,b\"\"q\"\"\"plain");
    }
}
