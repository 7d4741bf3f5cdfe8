//! Reading records and writing results: one reader and one writer per stream format (text, CSV,
//! JSON Lines) behind one small record interface, so that every command streams the same way.
//!
//! A reader yields records: the rotation's values, and the other fields of the record, which a writer
//! passes through around the results. The output's rotation columns take the place of the input's
//! (or follow them, with `keep_input`).

pub mod csv;
pub mod json;
pub mod text;
pub mod trajectory;

use crate::diag::{Error, Location};
use crate::form::Form;
use crate::format::NumberFormat;
use crate::value::Value;
use std::io::{self, Read, Write};
use std::path::Path;

/// A stream format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One rotation per line, values split by white space and/or commas.
    Text,
    /// CSV with a header naming the columns.
    Csv,
    /// JSON Lines: one object per line (or one top-level array of objects).
    Json,
    /// TUM trajectories: timestamp tx ty tz qx qy qz qw, white-space separated, # comments.
    Tum,
    /// KITTI odometry poses: the 3×4 pose, 12 values a line.
    Kitti,
    /// EuRoC (ASL) CSV: timestamp in ns, p x y z, q w x y z
    Euroc,
}

impl Format {
    /// The format's name in messages.
    pub fn name(&self) -> &'static str {
        match self {
            Format::Text => "text",
            Format::Csv => "CSV",
            Format::Json => "JSON",
            Format::Tum => "TUM",
            Format::Kitti => "KITTI",
            Format::Euroc => "EuRoC",
        }
    }

    /// The form of a trajectory format's poses, and whether its quaternion is scalar-last.
    pub fn trajectory_form(&self) -> Option<(Form, bool)> {
        match self {
            Format::Tum => Some((Form::Tq, true)),
            Format::Euroc => Some((Form::Tq, false)),
            Format::Kitti => Some((Form::Pose34, false)),
            _ => None,
        }
    }

    /// Whether the format holds timestamps.
    pub fn has_stamps(&self) -> bool {
        matches!(self, Format::Tum | Format::Euroc)
    }

    /// The format a file name says: `.csv` and `.tsv` are CSV, `.json`, `.jsonl` and `.ndjson` JSON.
    pub fn of_path(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "csv" | "tsv" => Some(Format::Csv),
            "json" | "jsonl" | "ndjson" => Some(Format::Json),
            "txt" => Some(Format::Text),
            _ => None,
        }
    }
}

/// Why one record could not be read; what follows is for `--on-error` to say.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RecordError {
    /// The kind, for summaries: "bad value", "malformed CSV", ...
    pub kind: &'static str,
    /// What was wrong.
    pub message: String,
}

impl RecordError {
    /// An error of `kind`.
    pub fn new(kind: &'static str, message: impl Into<String>) -> RecordError {
        RecordError {
            kind,
            message: message.into(),
        }
    }

    /// The error of the record at `at`.
    pub fn at(self, at: Location) -> Error {
        Error::Input {
            at,
            kind: self.kind,
            message: self.message,
        }
    }
}

/// How a group of values is written in JSON.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// An array of the values.
    Array,
    /// Rows of this many values (a matrix); a flat array is accepted on input.
    Rows(usize),
    /// `{"axis": [x, y, z], "angle": θ}`.
    AxisAngle,
    /// One number.
    Number,
    /// `true` or `false` (1 or 0 among the results).
    Flag,
}

/// A group of values of a record: a rotation in one form, a vector, or a field of a report. It says
/// how the group is named and laid out in each stream format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Item {
    /// What it is, in messages: "quat", "vector".
    pub label: &'static str,
    /// Its key in a JSON object.
    pub key: &'static str,
    /// Its CSV columns, one per value.
    pub columns: &'static [&'static str],
    /// The names of its values, in messages.
    pub names: &'static [&'static str],
    /// Its JSON shape.
    pub shape: Shape,
}

impl Item {
    /// The item of a rotation in `form`.
    pub fn of(form: Form, scalar_last: bool) -> Item {
        Item {
            label: match form {
                Form::Matrix => "matrix",
                Form::Quat => "quat",
                Form::AxisAngle => "axis-angle",
                Form::Rotvec => "rotvec",
                Form::Euler(_) => "euler",
                Form::Pose => "pose",
                Form::Pose34 => "pose34",
                Form::Tq => "tq",
                Form::TEuler(_) => "t-euler",
            },
            key: form.json_key(),
            columns: form.columns(scalar_last),
            names: form.value_names(scalar_last),
            shape: match form {
                Form::Matrix => Shape::Rows(3),
                Form::Pose | Form::Pose34 => Shape::Rows(4),
                Form::AxisAngle => Shape::AxisAngle,
                _ => Shape::Array,
            },
        }
    }

    /// A vector x y z.
    pub const VECTOR: Item = Item {
        label: "vector",
        key: "vector",
        columns: &["x", "y", "z"],
        names: &["x", "y", "z"],
        shape: Shape::Array,
    };

    /// A unit axis x y z (CSV ax,ay,az), as `rot check` and `rot diff` report it.
    pub const AXIS: Item = Item {
        label: "axis",
        key: "axis",
        columns: &["ax", "ay", "az"],
        names: &["x", "y", "z"],
        shape: Shape::Array,
    };

    /// An angle, as `rot check` and `rot diff` report it.
    pub const ANGLE: Item = Item {
        label: "angle",
        key: "angle",
        columns: &["angle"],
        names: &["angle"],
        shape: Shape::Number,
    };

    /// How many values the item has.
    pub fn len(&self) -> usize {
        self.columns.len()
    }

    /// Whether the item has no values.
    pub fn is_empty(&self) -> bool {
        self.columns.is_empty()
    }

    /// What its JSON value looks like, for messages.
    pub fn json_shape(&self) -> String {
        match self.shape {
            Shape::Rows(n) => {
                let rows: Vec<String> = self
                    .names
                    .chunks(n)
                    .map(|r| format!("[{}]", r.join(", ")))
                    .collect();
                format!("[{}] or {} numbers", rows.join(", "), self.len())
            }
            Shape::AxisAngle => "{\"axis\": [x, y, z], \"angle\": θ}".to_string(),
            Shape::Number | Shape::Flag => "a number".to_string(),
            Shape::Array => format!("[{}]", self.names.join(", ")),
        }
    }
}

/// Where records come from.
pub enum Reader {
    /// Text lines.
    Text(text::TextReader<Box<dyn Read>>),
    /// CSV records.
    Csv(csv::CsvReader<Box<dyn Read>>),
    /// JSON objects.
    Json(json::JsonReader<Box<dyn Read>>),
    /// Trajectory lines.
    Trajectory(trajectory::TrajectoryReader<Box<dyn Read>>),
}

/// The fields of the current record that are not the rotation's values, for a writer to pass on.
#[derive(Clone, Copy)]
pub enum Fields<'a> {
    /// None: the record was only a rotation.
    None,
    /// A CSV record, and which of its fields are the rotation.
    Csv {
        /// The record.
        record: csv::RawRecord<'a>,
        /// The rotation's fields.
        rotation: &'a [usize],
    },
    /// A JSON object, and which member is the rotation.
    Json {
        /// The text the spans point into.
        text: &'a [u8],
        /// The members.
        members: &'a [json::Member],
        /// The rotation's member (none where the object could not be read).
        rotation: &'a [usize],
    },
    /// The timestamp of a trajectory line, as written, and its unit.
    Stamp(&'a [u8], trajectory::StampUnit),
}

impl Reader {
    /// Advances to the next record; `None` at the end of the input.
    pub fn next_record(&mut self) -> Result<Option<Location>, Error> {
        match self {
            Reader::Text(r) => r.next_record(),
            Reader::Csv(r) => r.next_record(),
            Reader::Json(r) => r.next_record(),
            Reader::Trajectory(r) => r.next_record(),
        }
    }

    /// The values of `item` in the current record.
    pub fn values(&mut self, item: &Item, values: &mut Vec<Value>) -> Result<(), RecordError> {
        match self {
            Reader::Text(r) => r.values(item, values),
            Reader::Csv(r) => r.values(values),
            Reader::Json(r) => r.values(item, values),
            Reader::Trajectory(r) => r.values(values),
        }
    }

    /// The current record's other fields.
    pub fn fields(&self) -> Fields<'_> {
        match self {
            Reader::Text(_) => Fields::None,
            Reader::Csv(r) => Fields::Csv {
                record: r.record(),
                rotation: r.rotation(),
            },
            Reader::Json(r) => Fields::Json {
                text: r.text(),
                members: r.members(),
                rotation: r.rotation().as_slice(),
            },
            Reader::Trajectory(r) => match r.stamp() {
                Some(stamp) => Fields::Stamp(stamp, r.stamp_unit()),
                None => Fields::None,
            },
        }
    }

    /// Whether the next read has to wait for the operating system, so that what was written so far
    /// should be flushed first: an interactive or slow producer then sees each result at once.
    pub fn would_wait(&self) -> bool {
        match self {
            Reader::Text(r) => r.would_wait(),
            Reader::Csv(r) => r.would_wait(),
            Reader::Json(r) => r.would_wait(),
            Reader::Trajectory(r) => r.would_wait(),
        }
    }
}

/// What a writer writes around the results, and how.
pub struct Layout {
    /// The output items, whose values follow each other in the results.
    pub items: Vec<Item>,
    /// Keep the input's rotation fields, and add the outputs after them.
    pub keep_input: bool,
    /// The CSV delimiter.
    pub delimiter: u8,
    /// Write a CSV header.
    pub header: bool,
    /// Text output labels each item: `key=v1,v2 key2=v3` (for reports such as `rot check`).
    pub labelled: bool,
}

/// Where a writer puts what, for one record: an input field, or all the outputs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Slot {
    Field(usize),
    Outputs,
}

/// The slots of a record of `n` fields whose rotation is `rotation`: the outputs take the place of the
/// first rotation field, or with `keep` follow the last; where there are no rotation fields, they come
/// first.
fn slots(n: usize, rotation: &[usize], keep: bool) -> impl Iterator<Item = Slot> + '_ {
    let first = rotation.iter().min().copied();
    let last = rotation.iter().max().copied();
    let lead = first.is_none().then_some(Slot::Outputs);
    lead.into_iter().chain((0..n).flat_map(move |i| {
        let field = (keep || !rotation.contains(&i)).then_some(Slot::Field(i));
        let here = if keep { last } else { first };
        let outputs = (Some(i) == here).then_some(Slot::Outputs);
        field.into_iter().chain(outputs)
    }))
}

/// The slots of the last record, which the next one most often shares.
#[derive(Default)]
struct SlotCache {
    n: usize,
    rotation: Vec<usize>,
    slots: Vec<Slot>,
}

impl SlotCache {
    fn get(&mut self, n: usize, rotation: &[usize], keep: bool) -> &[Slot] {
        if self.slots.is_empty() || self.n != n || self.rotation != rotation {
            self.n = n;
            self.rotation.clear();
            self.rotation.extend_from_slice(rotation);
            self.slots.clear();
            self.slots.extend(slots(n, rotation, keep));
        }
        &self.slots
    }
}

/// Past this many bytes of output, the buffer is handed to the operating system.
const OUTPUT_CHUNK: usize = 1 << 16;

/// The one buffered writer of a run's results, in one format. Records are formatted straight into
/// the output buffer.
pub struct Writer {
    out: Box<dyn Write>,
    format: Format,
    layout: Layout,
    numbers: NumberFormat,
    /// Output not yet handed to `out`.
    line: Vec<u8>,
    cache: SlotCache,
    newline: &'static [u8],
    /// JSON keys for the columns of CSV input.
    csv_keys: Vec<Vec<u8>>,
    /// The keys of the first JSON object, and its rotation: the layout of CSV output from JSON.
    first_object: Option<(Vec<Vec<u8>>, Option<usize>)>,
    /// Records written so far: the timestamp of a trajectory whose input has none.
    index: u64,
    /// The timestamp column of CSV input, for trajectory output.
    stamp_column: Option<(usize, trajectory::StampUnit)>,
}

impl Writer {
    /// A writer of `format` to `out`.
    pub fn new(
        out: Box<dyn Write>,
        format: Format,
        layout: Layout,
        precision: Option<usize>,
    ) -> Writer {
        Writer {
            out,
            format,
            layout,
            numbers: NumberFormat::new(precision),
            line: Vec::with_capacity(OUTPUT_CHUNK + 4096),
            cache: SlotCache::default(),
            newline: b"\n",
            csv_keys: Vec::new(),
            first_object: None,
            index: 0,
            stamp_column: None,
        }
    }

    /// Writes what comes before the records: the CSV header, where it is known before the first record
    /// (from CSV input with a header, or input with no other fields: text, or values given as
    /// arguments, which is `None`).
    pub fn begin(&mut self, reader: Option<&Reader>) -> io::Result<()> {
        if let Some(Reader::Csv(r)) = reader {
            if r.crlf() {
                self.newline = b"\r\n";
            }
            self.stamp_column = trajectory::stamp_column(r.names());
            for name in r.names() {
                let mut key = Vec::new();
                json::push_string(&mut key, name);
                self.csv_keys.push(key);
            }
        }
        if self.format == Format::Euroc {
            self.line
                .extend_from_slice(trajectory::EUROC_HEADER.as_bytes());
            self.line.extend_from_slice(self.newline);
        }
        if self.format != Format::Csv || !self.layout.header {
            return Ok(());
        }
        match reader {
            Some(Reader::Json(_)) => return Ok(()), // from the first record, in `accept`
            None | Some(Reader::Text(_)) => push_names(&mut self.line, &self.layout),
            Some(Reader::Trajectory(r)) => {
                if let Some(name) = r.stamp_name() {
                    self.line.extend_from_slice(name.as_bytes());
                    self.line.push(self.layout.delimiter);
                }
                push_names(&mut self.line, &self.layout)
            }
            Some(Reader::Csv(r)) => {
                let Some(header) = r.header() else {
                    return Ok(());
                };
                for (k, slot) in
                    slots(header.len(), r.rotation(), self.layout.keep_input).enumerate()
                {
                    if k > 0 {
                        self.line.push(self.layout.delimiter);
                    }
                    match slot {
                        Slot::Field(i) => self.line.extend_from_slice(header.raw(i)),
                        Slot::Outputs => push_names(&mut self.line, &self.layout),
                    }
                }
            }
        }
        self.line.extend_from_slice(self.newline);
        Ok(())
    }

    /// Checks that a record fits the output, before it is converted: CSV output from JSON takes its
    /// header from the first object (and writes it), and every later object must have the same keys.
    pub fn accept(&mut self, fields: Fields, at: Location) -> Result<(), Error> {
        let (
            Format::Csv,
            Fields::Json {
                text,
                members,
                rotation: &[r],
            },
        ) = (self.format, fields)
        else {
            // A malformed object has no keys to lay out; its values tell what is wrong.
            return Ok(());
        };
        let rotation = Some(r);
        let keys = || members.iter().map(|m| text[m.key.0..m.key.1].to_vec());
        let Some((first, _)) = &self.first_object else {
            self.first_object = Some((keys().collect(), rotation));
            if self.layout.header {
                let (first, rotation) = self.first_object.as_ref().expect("just set");
                for (k, slot) in
                    slots(first.len(), rotation.as_slice(), self.layout.keep_input).enumerate()
                {
                    if k > 0 {
                        self.line.push(self.layout.delimiter);
                    }
                    match slot {
                        Slot::Field(i) => {
                            let name: String =
                                serde_json::from_slice(&first[i]).unwrap_or_default();
                            csv::push_field(&mut self.line, name.as_bytes(), self.layout.delimiter);
                        }
                        Slot::Outputs => push_names(&mut self.line, &self.layout),
                    }
                }
                self.line.extend_from_slice(self.newline);
            }
            return Ok(());
        };
        if members.len() != first.len() || keys().zip(first).any(|(k, f)| k != *f) {
            return Err(Error::Input {
                at,
                kind: "malformed JSON",
                message:
                    "the object's keys differ from the first object's, which make the CSV header"
                        .to_string(),
            });
        }
        Ok(())
    }

    /// Writes one record: its other fields passed through, and `results` (the values of every output
    /// form, one after the other) in the rotation's place; `None` leaves them empty (CSV, text) or null
    /// (JSON), so that no record is lost.
    pub fn record(&mut self, fields: Fields, results: Option<&[f64]>) -> io::Result<()> {
        let Writer {
            out,
            format,
            layout,
            numbers,
            line,
            cache,
            newline,
            csv_keys,
            first_object,
            index,
            stamp_column,
        } = self;
        match format {
            Format::Text => match results {
                Some(values) if layout.labelled => {
                    push_labelled(line, numbers, &layout.items, values)
                }
                Some(values) => push_results(line, numbers, &layout.items, values, b' '),
                None => {}
            },
            Format::Csv => csv_record(
                line,
                numbers,
                layout,
                cache,
                first_object.as_ref(),
                fields,
                results,
            ),
            Format::Json => json_record(line, numbers, layout, cache, csv_keys, fields, results),
            Format::Tum | Format::Euroc => {
                let (unit, separator) = if *format == Format::Tum {
                    (trajectory::StampUnit::Seconds, b' ')
                } else {
                    (trajectory::StampUnit::Nanoseconds, b',')
                };
                match (fields, *stamp_column) {
                    (Fields::Stamp(stamp, from), _) => {
                        trajectory::push_stamp(line, stamp, from, unit)
                    }
                    (Fields::Csv { record, .. }, Some((i, from))) if i < record.len() => {
                        trajectory::push_stamp(line, record.raw(i).trim_ascii(), from, unit)
                    }
                    (Fields::Json { text, members, .. }, _) => {
                        match trajectory::json_stamp(text, members) {
                            Some((stamp, from)) => trajectory::push_stamp(line, stamp, from, unit),
                            None => write!(line, "{index}").expect("writing to a Vec cannot fail"),
                        }
                    }
                    _ => write!(line, "{index}").expect("writing to a Vec cannot fail"),
                }
                if let Some(values) = results {
                    line.push(separator);
                    push_values(line, numbers, values, separator);
                }
            }
            Format::Kitti => {
                if let Some(values) = results {
                    push_values(line, numbers, values, b' ');
                }
            }
        }
        *index += 1;
        line.extend_from_slice(newline);
        if line.len() >= OUTPUT_CHUNK {
            out.write_all(line)?;
            line.clear();
        }
        Ok(())
    }

    /// Labels the items of text output.
    pub fn label(&mut self) {
        self.layout.labelled = true;
    }

    /// Hands everything written so far to the operating system.
    pub fn flush(&mut self) -> io::Result<()> {
        self.out.write_all(&self.line)?;
        self.line.clear();
        self.out.flush()
    }
}

fn push_values(line: &mut Vec<u8>, numbers: &mut NumberFormat, values: &[f64], separator: u8) {
    for (i, &x) in values.iter().enumerate() {
        if i > 0 {
            line.push(separator);
        }
        numbers.write(line, x);
    }
}

/// The keys of the first JSON object (quotes included) and which was the rotation.
type FirstObject = (Vec<Vec<u8>>, Option<usize>);

fn csv_record(
    line: &mut Vec<u8>,
    numbers: &mut NumberFormat,
    layout: &Layout,
    cache: &mut SlotCache,
    first_object: Option<&FirstObject>,
    fields: Fields,
    results: Option<&[f64]>,
) {
    let delimiter = layout.delimiter;
    if let Fields::Stamp(stamp, _) = fields {
        // A trajectory's timestamp comes first, as in the file.
        csv::push_field(line, stamp, delimiter);
        line.push(delimiter);
    }
    // CSV input lays out its own fields; JSON input is laid out as its first object was.
    let (n, rotation): (usize, &[usize]) = match (fields, first_object) {
        (Fields::Csv { record, rotation }, _) => (record.len(), rotation),
        (Fields::Json { .. }, Some((first, rotation))) => (first.len(), rotation.as_slice()),
        _ => (0, &[]),
    };
    for (k, &slot) in cache.get(n, rotation, layout.keep_input).iter().enumerate() {
        if k > 0 {
            line.push(delimiter);
        }
        match slot {
            Slot::Outputs => match results {
                Some(values) => push_results(line, numbers, &layout.items, values, delimiter),
                None => {
                    let width: usize = layout.items.iter().map(Item::len).sum();
                    line.extend(std::iter::repeat_n(delimiter, width - 1));
                }
            },
            Slot::Field(i) => match (fields, first_object) {
                (Fields::Csv { record, .. }, _) => line.extend_from_slice(record.raw(i)),
                (Fields::Json { text, members, .. }, Some((first, _))) => {
                    let key = first[i].as_slice();
                    let Some(m) = members.iter().find(|m| &text[m.key.0..m.key.1] == key) else {
                        continue;
                    };
                    let raw = &text[m.value.0..m.value.1];
                    // A string passes as its text; anything else as its JSON.
                    match serde_json::from_slice::<std::borrow::Cow<str>>(raw) {
                        Ok(s) => csv::push_field(line, s.as_bytes(), delimiter),
                        Err(_) => csv::push_field(line, raw, delimiter),
                    }
                }
                _ => {}
            },
        }
    }
}

fn json_record(
    line: &mut Vec<u8>,
    numbers: &mut NumberFormat,
    layout: &Layout,
    cache: &mut SlotCache,
    csv_keys: &[Vec<u8>],
    fields: Fields,
    results: Option<&[f64]>,
) {
    let (n, rotation): (usize, &[usize]) = match fields {
        Fields::None | Fields::Stamp(..) => (0, &[]),
        Fields::Csv { record, rotation } => (record.len(), rotation),
        Fields::Json {
            members, rotation, ..
        } => (members.len(), rotation),
    };
    line.push(b'{');
    if let Fields::Stamp(stamp, unit) = fields {
        json::push_string(line, unit.column());
        line.push(b':');
        if json::is_json_number(stamp) {
            line.extend_from_slice(stamp);
        } else {
            json::push_string(line, &String::from_utf8_lossy(stamp));
        }
        line.push(b',');
    }
    for (k, &slot) in cache.get(n, rotation, layout.keep_input).iter().enumerate() {
        if k > 0 {
            line.push(b',');
        }
        match (slot, fields) {
            (Slot::Outputs, _) => push_json_outputs(line, numbers, layout, results),
            (Slot::Field(i), Fields::Csv { record, .. }) => {
                // A number stays a number; any other field becomes a string. A field past the
                // header (a malformed record passed on) is keyed by its place.
                match csv_keys.get(i) {
                    Some(key) => line.extend_from_slice(key),
                    None => json::push_string(line, &format!("field {}", i + 1)),
                }
                line.push(b':');
                let mut scratch = Vec::new();
                let content = record.content(i, &mut scratch);
                if json::is_json_number(content) {
                    line.extend_from_slice(content);
                } else {
                    json::push_string(line, &String::from_utf8_lossy(content));
                }
            }
            (Slot::Field(i), Fields::Json { text, members, .. }) => {
                let m = members[i];
                line.extend_from_slice(&text[m.key.0..m.key.1]);
                line.push(b':');
                line.extend_from_slice(&text[m.value.0..m.value.1]);
            }
            (Slot::Field(_), Fields::None | Fields::Stamp(..)) => {}
        }
    }
    line.push(b'}');
}

fn push_json_outputs(
    line: &mut Vec<u8>,
    numbers: &mut NumberFormat,
    layout: &Layout,
    results: Option<&[f64]>,
) {
    let mut offset = 0;
    for (k, item) in layout.items.iter().enumerate() {
        if k > 0 {
            line.push(b',');
        }
        line.push(b'"');
        line.extend_from_slice(item.key.as_bytes());
        line.extend_from_slice(b"\":");
        let n = item.len();
        let values = results.map(|r| &r[offset..offset + n]);
        offset += n;
        let Some(values) = values else {
            line.extend_from_slice(b"null");
            continue;
        };
        match item.shape {
            Shape::Rows(width) => {
                line.push(b'[');
                for (r, row) in values.chunks(width).enumerate() {
                    if r > 0 {
                        line.push(b',');
                    }
                    line.push(b'[');
                    push_values(line, numbers, row, b',');
                    line.push(b']');
                }
                line.push(b']');
            }
            Shape::AxisAngle => {
                line.extend_from_slice(b"{\"axis\":[");
                push_values(line, numbers, &values[..3], b',');
                line.extend_from_slice(b"],\"angle\":");
                push_values(line, numbers, &values[3..], b',');
                line.push(b'}');
            }
            Shape::Number => push_values(line, numbers, values, b','),
            Shape::Flag => line.extend_from_slice(flag(values[0])),
            Shape::Array => {
                line.push(b'[');
                push_values(line, numbers, values, b',');
                line.push(b']');
            }
        }
    }
}

/// A flag's text: a result of 1 is true.
fn flag(x: f64) -> &'static [u8] {
    if x == 1.0 {
        b"true"
    } else {
        b"false"
    }
}

/// Appends the output column names, separated by the delimiter.
fn push_names(line: &mut Vec<u8>, layout: &Layout) {
    let mut first = true;
    for name in layout.items.iter().flat_map(|item| item.columns) {
        if !first {
            line.push(layout.delimiter);
        }
        first = false;
        line.extend_from_slice(name.as_bytes());
    }
}

/// Appends the results as `key=v1,v2` per item, separated by spaces.
fn push_labelled(line: &mut Vec<u8>, numbers: &mut NumberFormat, items: &[Item], results: &[f64]) {
    let mut offset = 0;
    for (k, item) in items.iter().enumerate() {
        if k > 0 {
            line.push(b' ');
        }
        line.extend_from_slice(item.key.as_bytes());
        line.push(b'=');
        push_results(
            line,
            numbers,
            std::slice::from_ref(item),
            &results[offset..],
            b',',
        );
        offset += item.len();
    }
}

/// Appends the results: numbers, or true/false for flags, separated by `separator`.
fn push_results(
    line: &mut Vec<u8>,
    numbers: &mut NumberFormat,
    items: &[Item],
    results: &[f64],
    separator: u8,
) {
    let mut offset = 0;
    for (k, item) in items.iter().enumerate() {
        if k > 0 {
            line.push(separator);
        }
        let values = &results[offset..offset + item.len()];
        offset += item.len();
        if item.shape == Shape::Flag {
            line.extend_from_slice(flag(values[0]));
        } else {
            push_values(line, numbers, values, separator);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout(n: usize, rotation: &[usize], keep: bool) -> Vec<Slot> {
        slots(n, rotation, keep).collect()
    }

    #[test]
    fn outputs_take_the_rotation_place() {
        use Slot::*;
        assert_eq!(layout(4, &[1, 2], false), [Field(0), Outputs, Field(3)]);
        assert_eq!(
            layout(4, &[1, 2], true),
            [Field(0), Field(1), Field(2), Outputs, Field(3)]
        );
        assert_eq!(layout(4, &[3, 0], false), [Outputs, Field(1), Field(2)]);
        assert_eq!(layout(2, &[], false), [Outputs, Field(0), Field(1)]);
        assert_eq!(layout(0, &[], false), [Outputs]);
    }
}
