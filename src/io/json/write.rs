//! The JSON writer: JSON Lines, each record's members in their places.

use super::syntax::is_json_number;
use super::values::push_string;
use crate::io::sink::Sink;
use crate::io::slots::{Slot, SlotCache};
use crate::io::stamp::StampUnit;
use crate::io::{Fields, Item, Layout, Record, Shape, Source};
use std::io;

/// Writes JSON Lines: one object a record, the members of the input in their places and the
/// outputs where the member read was.
pub struct JsonWriter {
    pub(in crate::io) sink: Sink,
    layout: Layout,
    /// The keys of CSV input's columns, as JSON strings.
    csv_keys: Vec<Vec<u8>>,
    /// A trajectory's timestamps, which come first.
    stamps: Option<StampUnit>,
    cache: SlotCache,
    scratch: Vec<u8>,
}

impl JsonWriter {
    /// A writer into `sink` of records from input that looks like `source`.
    pub fn new(sink: Sink, layout: Layout, source: Source) -> JsonWriter {
        let mut csv_keys = Vec::new();
        if let Source::Csv { names, .. } = source {
            for name in names {
                let mut key = Vec::new();
                push_string(&mut key, name.as_bytes());
                csv_keys.push(key);
            }
        }
        JsonWriter {
            sink,
            layout,
            csv_keys,
            stamps: match source {
                Source::Trajectory(unit) => unit,
                _ => None,
            },
            cache: SlotCache::default(),
            scratch: Vec::new(),
        }
    }

    /// A writer like this one into a sink in memory.
    pub fn fork(&self) -> JsonWriter {
        JsonWriter {
            sink: self.sink.memory(),
            layout: self.layout.clone(),
            csv_keys: self.csv_keys.clone(),
            stamps: self.stamps,
            cache: SlotCache::default(),
            scratch: Vec::new(),
        }
    }

    /// Writes one record.
    #[inline]
    pub fn record(&mut self, record: &Record, results: Option<&[f64]>) -> io::Result<()> {
        self.sink.buf.push(b'{');
        if let (Some(unit), Some((stamp, _))) = (self.stamps, record.stamp) {
            push_string(&mut self.sink.buf, unit.column().as_bytes());
            self.sink.buf.push(b':');
            push_number_or_string(&mut self.sink.buf, stamp);
            self.sink.buf.push(b',');
        }
        let (n, read): (usize, &[usize]) = match &record.fields {
            Fields::None => (0, &[]),
            Fields::Csv { record, read } => (record.len(), read),
            Fields::Json(object) => (object.len(), object.read.as_slice()),
        };
        let slots = self.cache.get(n, read, self.layout.keep_input);
        for (k, &slot) in slots.iter().enumerate() {
            if k > 0 {
                self.sink.buf.push(b',');
            }
            match (slot, record.fields) {
                (Slot::Outputs, _) => push_outputs(&mut self.sink, &self.layout.items, results),
                (Slot::Field(i), Fields::Csv { record, .. }) => {
                    // A field past the header (a malformed record passed on) is keyed by its place.
                    match self.csv_keys.get(i) {
                        Some(key) => self.sink.buf.extend_from_slice(key),
                        None => {
                            push_string(&mut self.sink.buf, format!("field {}", i + 1).as_bytes())
                        }
                    }
                    self.sink.buf.push(b':');
                    let content = record.content(i, &mut self.scratch);
                    push_number_or_string(&mut self.sink.buf, content);
                }
                (Slot::Field(i), Fields::Json(object)) => {
                    self.sink.buf.extend_from_slice(object.key(i));
                    self.sink.buf.push(b':');
                    self.sink.buf.extend_from_slice(object.value(i));
                }
                (Slot::Field(_), Fields::None) => {}
            }
        }
        self.sink.buf.extend_from_slice(b"}\n");
        Ok(())
    }
}

/// A number stays a number; any other text becomes a string.
fn push_number_or_string(out: &mut Vec<u8>, text: &[u8]) {
    if is_json_number(text) {
        out.extend_from_slice(text);
    } else {
        push_string(out, text);
    }
}

/// Appends `"key": value` for every item, in its shape; null for none, and for a value that the
/// record does not have (NaN).
fn push_outputs(sink: &mut Sink, items: &[Item], results: Option<&[f64]>) {
    let mut offset = 0;
    for (k, item) in items.iter().enumerate() {
        if k > 0 {
            sink.buf.push(b',');
        }
        sink.buf.push(b'"');
        sink.buf.extend_from_slice(item.key.as_bytes());
        sink.buf.extend_from_slice(b"\":");
        let n = item.len();
        let values = results.map(|r| &r[offset..offset + n]);
        offset += n;
        let Some(values) = values.filter(|v| !v.iter().any(|x| x.is_nan())) else {
            sink.buf.extend_from_slice(b"null");
            continue;
        };
        match item.shape {
            Shape::Rows(width) => {
                sink.buf.push(b'[');
                for (r, row) in values.chunks(width).enumerate() {
                    if r > 0 {
                        sink.buf.push(b',');
                    }
                    sink.buf.push(b'[');
                    sink.numbers(row, b',');
                    sink.buf.push(b']');
                }
                sink.buf.push(b']');
            }
            Shape::AxisAngle => {
                sink.buf.extend_from_slice(b"{\"axis\":[");
                sink.numbers(&values[..3], b',');
                sink.buf.extend_from_slice(b"],\"angle\":");
                sink.number(values[3]);
                sink.buf.push(b'}');
            }
            Shape::Number | Shape::Flag => sink.item(item, values, b','),
            Shape::Array => {
                sink.buf.push(b'[');
                sink.numbers(values, b',');
                sink.buf.push(b']');
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::sink::testing::sink;
    use crate::io::{Reader, Shape};

    const MATRIX: Item = Item {
        label: "m",
        key: "m",
        columns: &["a", "b", "c", "d"],
        names: &["a", "b", "c", "d"],
        shape: Shape::Rows(2),
    };

    fn layout(items: Vec<Item>) -> Layout {
        Layout {
            items,
            keep_input: false,
            delimiter: b',',
            header: true,
            labelled: false,
            precision: None,
        }
    }

    #[test]
    fn csv_fields_become_numbers_or_strings() {
        let input = "id,x,name\n7,1,\"a \"\"b\"\"\"\n-0.5e3,2,01\n";
        let mut r = crate::io::csv::test_reader(input, true);
        r.read_columns(&["x"]).unwrap();
        let mut reader = Reader::Csv(r);
        let (s, out) = sink();
        let mut w = JsonWriter::new(s, layout(vec![MATRIX, Item::ANGLE]), reader.source());
        let results = [1.0, 2.0, 3.0, 4.0, 0.5];
        while reader.next_record(&mut ()).unwrap().is_some() {
            w.record(&reader.record(), Some(&results)).unwrap();
        }
        w.record(&Record::NONE, Some(&[f64::NAN, 0.0, 0.0, 0.0, 1.0]))
            .unwrap();
        w.sink.flush().unwrap();
        assert_eq!(
            out.text(),
            "{\"id\":7,\"m\":[[1,2],[3,4]],\"angle\":0.5,\"name\":\"a \\\"b\\\"\"}\n\
             {\"id\":-0.5e3,\"m\":[[1,2],[3,4]],\"angle\":0.5,\"name\":\"01\"}\n\
             {\"m\":null,\"angle\":1}\n"
        );
    }

    #[test]
    fn trajectory_timestamps_come_first() {
        let (s, out) = sink();
        let mut w = JsonWriter::new(
            s,
            layout(vec![Item::ANGLE]),
            Source::Trajectory(Some(StampUnit::Seconds)),
        );
        for stamp in [&b"1.50"[..], b"soon"] {
            let record = Record {
                fields: Fields::None,
                stamp: Some((stamp, StampUnit::Seconds)),
            };
            w.record(&record, Some(&[2.0])).unwrap();
        }
        w.sink.flush().unwrap();
        assert_eq!(
            out.text(),
            "{\"timestamp\":1.50,\"angle\":2}\n{\"timestamp\":\"soon\",\"angle\":2}\n"
        );
    }
}
