//! The CSV writer: each record laid out as the input's.

use super::push_field;
use crate::diag::{Error, ErrorKind, Location};
use crate::io::json::{self, Object};
use crate::io::sink::Sink;
use crate::io::slots::{slots, Slot, SlotCache};
use crate::io::stamp::StampUnit;
use crate::io::{Fields, Layout, Record, Source};
use std::io;

/// What a CSV writer passes through, as the input lays it out.
#[derive(Clone)]
enum Input {
    /// Nothing: the command line, text.
    Plain,
    /// A trajectory's timestamps, which come first, in a column of their own.
    Stamps(StampUnit),
    /// CSV: the header's fields as written (none with `--no-header`), and the fields read.
    Csv {
        header: Option<Vec<Vec<u8>>>,
        read: Vec<usize>,
    },
    /// JSON: the first object's keys as written and as names, and its member read.
    Json {
        keys: Vec<Vec<u8>>,
        names: Vec<Vec<u8>>,
        read: Vec<usize>,
    },
}

/// Writes CSV records.
pub struct CsvWriter {
    pub(in crate::io) sink: Sink,
    layout: Layout,
    input: Input,
    /// Lines end in CR LF (as the input's did), else in LF.
    crlf: bool,
    /// The header is still to be written (before the first record).
    header_due: bool,
    /// The input had a header, so the output has one even where no record follows.
    header_always: bool,
    cache: SlotCache,
    scratch: Vec<u8>,
}

impl CsvWriter {
    /// A writer into `sink` of records from input that looks like `source`.
    pub fn new(sink: Sink, layout: Layout, source: Source) -> CsvWriter {
        let mut crlf = false;
        let input = match source {
            Source::Plain | Source::Trajectory(None) => Input::Plain,
            Source::Trajectory(Some(unit)) => Input::Stamps(unit),
            Source::Csv {
                header,
                read,
                crlf: ends,
                ..
            } => {
                crlf = ends;
                Input::Csv {
                    header: header.map(|h| (0..h.len()).map(|i| h.raw(i).to_vec()).collect()),
                    read: read.to_vec(),
                }
            }
            Source::Json(first) => {
                let (mut keys, mut names, mut read) = (Vec::new(), Vec::new(), Vec::new());
                if let Some(object) = first {
                    for i in 0..object.len() {
                        keys.push(object.key(i).to_vec());
                        let mut name = Vec::new();
                        json::unescape(object.key(i), &mut name);
                        names.push(name);
                    }
                    read.extend(object.read);
                }
                Input::Json { keys, names, read }
            }
        };
        let header_always = matches!(
            &input,
            Input::Csv {
                header: Some(_),
                ..
            }
        );
        CsvWriter {
            sink,
            header_due: layout.header,
            header_always: header_always && layout.header,
            layout,
            input,
            crlf,
            cache: SlotCache::default(),
            scratch: Vec::new(),
        }
    }

    /// A writer like this one into a sink in memory, its header written.
    pub fn fork(&self) -> CsvWriter {
        CsvWriter {
            sink: self.sink.memory(),
            layout: self.layout.clone(),
            input: self.input.clone(),
            crlf: self.crlf,
            header_due: false,
            header_always: self.header_always,
            cache: SlotCache::default(),
            scratch: Vec::new(),
        }
    }

    /// Whether the header is written (or none is due).
    pub fn started(&self) -> bool {
        !self.header_due
    }

    /// Appends the output columns' names, separated by the delimiter.
    fn push_names(&mut self) {
        let d = self.layout.delimiter;
        for (i, name) in self
            .layout
            .items
            .iter()
            .flat_map(|item| item.columns)
            .enumerate()
        {
            if i > 0 {
                self.sink.buf.push(d);
            }
            self.sink.buf.extend_from_slice(name.as_bytes());
        }
    }

    fn write_header(&mut self) {
        self.header_due = false;
        let d = self.layout.delimiter;
        let (n, read): (usize, Vec<usize>) = match &self.input {
            Input::Plain => (0, Vec::new()),
            Input::Stamps(unit) => {
                self.sink.buf.extend_from_slice(unit.column().as_bytes());
                self.sink.buf.push(d);
                (0, Vec::new())
            }
            Input::Csv { header: None, .. } => return,
            Input::Csv {
                header: Some(h),
                read,
            } => (h.len(), read.clone()),
            Input::Json { keys, read, .. } => (keys.len(), read.clone()),
        };
        for (k, slot) in slots(n, &read, self.layout.keep_input).enumerate() {
            if k > 0 {
                self.sink.buf.push(d);
            }
            match slot {
                Slot::Outputs => self.push_names(),
                Slot::Field(i) => match &self.input {
                    Input::Csv {
                        header: Some(h), ..
                    } => self.sink.buf.extend_from_slice(&h[i]),
                    Input::Json { names, .. } => push_field(&mut self.sink.buf, &names[i], d),
                    Input::Plain | Input::Stamps(_) | Input::Csv { header: None, .. } => {}
                },
            }
        }
        self.end_line();
        self.sink.commit();
    }

    /// Checks that a JSON object has the keys of the first, which made the header.
    #[inline]
    pub fn accept(&self, record: &Record, at: Location) -> Result<(), Error> {
        let (Input::Json { keys, .. }, Fields::Json(object)) = (&self.input, record.fields) else {
            return Ok(());
        };
        if object.read.is_none() {
            return Ok(()); // a malformed object has no keys to lay out; its values say what is wrong
        }
        if object.len() != keys.len() || (0..object.len()).any(|i| object.key(i) != keys[i]) {
            return Err(Error::record(
                at,
                ErrorKind::MalformedJson,
                "the object's keys differ from the first object's, which make the CSV header",
            ));
        }
        Ok(())
    }

    /// Writes one record.
    #[inline]
    pub fn record(&mut self, record: &Record, results: Option<&[f64]>) -> io::Result<()> {
        if self.header_due {
            self.write_header();
        }
        let d = self.layout.delimiter;
        if let Input::Stamps(_) = self.input {
            // A trajectory's timestamp comes first, as in the file.
            let stamp = record.stamp.map_or(&b""[..], |(s, _)| s);
            push_field(&mut self.sink.buf, stamp, d);
            self.sink.buf.push(d);
        }
        // CSV input lays out its own fields; JSON input is laid out as its first object was.
        let (n, read): (usize, &[usize]) = match (&self.input, record.fields) {
            (Input::Csv { .. }, Fields::Csv { record, read }) => (record.len(), read),
            (Input::Json { keys, read, .. }, Fields::Json(_)) => (keys.len(), read),
            _ => (0, &[]),
        };
        let slots = self.cache.get(n, read, self.layout.keep_input);
        for (k, &slot) in slots.iter().enumerate() {
            if k > 0 {
                self.sink.buf.push(d);
            }
            match slot {
                Slot::Outputs => match results {
                    Some(values) => self.sink.results(&self.layout.items, values, d),
                    None => {
                        let width = self.layout.width();
                        self.sink.buf.extend(std::iter::repeat_n(d, width - 1));
                    }
                },
                Slot::Field(i) => match (&self.input, record.fields) {
                    (_, Fields::Csv { record, .. }) => {
                        self.sink.buf.extend_from_slice(record.raw(i))
                    }
                    (Input::Json { keys, .. }, Fields::Json(object)) => {
                        if let Some(m) = object.find(&keys[i]) {
                            pass_json(&mut self.sink.buf, &mut self.scratch, object, m, d);
                        }
                    }
                    _ => {}
                },
            }
        }
        self.end_line();
        Ok(())
    }

    /// Ends a line (a byte or two pushed, where a slice of them would be copied by a call).
    #[inline(always)]
    fn end_line(&mut self) {
        if self.crlf {
            self.sink.buf.push(b'\r');
        }
        self.sink.buf.push(b'\n');
    }

    /// Writes the header of input that had one but no records.
    pub fn finish(&mut self) {
        if self.header_due && self.header_always {
            self.write_header();
        }
    }
}

/// A JSON member's value as a CSV field: a string as its text, null as an empty field (as rot
/// writes a missing result in both), anything else as its JSON.
fn pass_json(out: &mut Vec<u8>, scratch: &mut Vec<u8>, object: Object, m: usize, d: u8) {
    let raw = object.value(m);
    if raw.first() == Some(&b'"') {
        scratch.clear();
        json::unescape(raw, scratch);
        push_field(out, scratch, d);
    } else if raw != b"null" {
        push_field(out, raw, d);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::sink::testing::sink;
    use crate::io::{Item, Reader};

    fn layout(keep_input: bool) -> Layout {
        Layout {
            items: vec![Item::ANGLE, Item::AXIS],
            keep_input,
            delimiter: b',',
            header: true,
            labelled: false,
            precision: None,
        }
    }

    /// Writes every record of the CSV `input` (whose columns a, b are read) with the results
    /// 1 0 0 1, or none for a record whose id is "none".
    fn through_csv(input: &str, keep: bool) -> String {
        let mut r = crate::io::csv::test_reader(input, true);
        r.read_columns(&["a", "b"]).unwrap();
        let reader = Reader::Csv(r);
        let (s, out) = sink();
        let mut w = CsvWriter::new(s, layout(keep), reader.source());
        let mut reader = reader;
        while reader.next_record(&mut ()).unwrap().is_some() {
            let record = reader.record();
            let none =
                matches!(record.fields, Fields::Csv { record, .. } if record.raw(0) == b"none");
            w.record(&record, (!none).then_some(&[1.0, 0.0, 0.0, 1.0][..]))
                .unwrap();
        }
        w.finish();
        w.sink.flush().unwrap();
        out.text()
    }

    #[test]
    fn csv_records_keep_their_fields_in_place() {
        assert_eq!(
            through_csv(
                "id,a,\"q,x\",b\r\nx,1,\"y\"\"z\",2\r\nnone,1,w,2\r\n",
                false
            ),
            "id,angle,ax,ay,az,\"q,x\"\r\nx,1,0,0,1,\"y\"\"z\"\r\nnone,,,,,w\r\n"
        );
        assert_eq!(
            through_csv("id,a,b\nx,1,2\n", true),
            "id,a,b,angle,ax,ay,az\nx,1,2,1,0,0,1\n"
        );
        // A header and no records: the header.
        assert_eq!(through_csv("id,a,b\n", false), "id,angle,ax,ay,az\n");
        assert_eq!(through_csv("", false), "");
    }

    #[test]
    fn json_objects_laid_out_as_the_first() {
        use crate::io::json::JsonReader;
        let input = "{\"s\": \"a,\\\"b\", \"q\": [1], \"n\": {\"x\": 1}}\n{\"s\": 2, \"q\": [1], \"n\": null}\n{\"q\": [1]}\n";
        let mut r =
            JsonReader::open(Box::new(std::io::Cursor::new(input.to_string())), "t").unwrap();
        r.read_member("q", Item::ANGLE);
        let mut reader = Reader::Json(r);
        let (s, out) = sink();
        let mut w = CsvWriter::new(s, layout(false), reader.source());
        let mut accepted = Vec::new();
        while let Some(at) = reader.next_record(&mut ()).unwrap() {
            let record = reader.record();
            accepted.push(w.accept(&record, at).is_ok());
            if accepted.last() == Some(&true) {
                w.record(&record, Some(&[1.0, 0.0, 0.0, 1.0])).unwrap();
            }
        }
        w.sink.flush().unwrap();
        assert_eq!(accepted, [true, true, false]);
        assert_eq!(
            out.text(),
            "s,angle,ax,ay,az,n\n\"a,\"\"b\",1,0,0,1,\"{\"\"x\"\": 1}\"\n2,1,0,0,1,\n"
        );
    }

    #[test]
    fn trajectory_timestamps_come_first() {
        let (s, out) = sink();
        let mut w = CsvWriter::new(
            s,
            layout(false),
            Source::Trajectory(Some(StampUnit::Nanoseconds)),
        );
        let record = Record {
            fields: Fields::None,
            stamp: Some((b"17", StampUnit::Nanoseconds)),
        };
        w.record(&record, Some(&[1.0, 0.0, 0.0, 1.0])).unwrap();
        w.sink.flush().unwrap();
        assert_eq!(out.text(), "timestamp_ns,angle,ax,ay,az\n17,1,0,0,1\n");
    }
}
