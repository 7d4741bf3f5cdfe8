//! Reading records and writing results: a reader and a writer per stream format (text, CSV, JSON,
//! trajectories) behind one small record interface, so that every command streams the same way.
//!
//! A reader yields records: the values of what it reads (a rotation in one form, a vector), the other
//! fields of the record, and its timestamp where it has one; a writer passes the other fields through
//! around the results, whose columns take the place of the input's (or follow them, with
//! `keep_input`).

pub mod buffer;
pub mod csv;
pub mod json;
pub mod lines;
pub mod sink;
pub mod slots;
pub mod sniff;
pub mod stamp;
pub mod text;
pub mod trajectory;
pub mod values;

use crate::diag::{Error, ErrorKind, Location, Warning};
use crate::value::Value;
use stamp::StampUnit;
use std::io::{self, Read};
use std::path::Path;

/// The bytes of an input: a file, standard input, or the bytes looked at first and the rest. `Send`,
/// so that a parallel run can hand a reader of some of them to another thread.
pub type RawInput = Box<dyn Read + Send>;

/// A stream format.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// One rotation per line, values split by white space and/or commas
    Text,
    /// CSV with a header naming the columns
    Csv,
    /// JSON: objects one after another (JSON Lines, or pretty-printed), or one top-level array of them
    Json,
    /// TUM trajectories: timestamp tx ty tz qx qy qz qw, white-space separated, # comments
    Tum,
    /// KITTI odometry poses: the 3×4 pose, 12 values a line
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

    /// The unit of the format's timestamps, where it has them.
    pub fn stamp_unit(&self) -> Option<StampUnit> {
        match self {
            Format::Tum => Some(StampUnit::Seconds),
            Format::Euroc => Some(StampUnit::Nanoseconds),
            Format::Text | Format::Csv | Format::Json | Format::Kitti => None,
        }
    }

    /// The format a file name says: `.csv` and `.tsv` are CSV, `.json`, `.jsonl` and `.ndjson` JSON,
    /// `.txt` text.
    pub fn of_path(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "csv" | "tsv" => Some(Format::Csv),
            "json" | "jsonl" | "ndjson" => Some(Format::Json),
            "txt" => Some(Format::Text),
            "tum" => Some(Format::Tum),
            "kitti" => Some(Format::Kitti),
            _ => None,
        }
    }
}

/// Why one record could not be read; what follows is for `--on-error` to say.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RecordError {
    /// The kind, for summaries.
    pub kind: ErrorKind,
    /// What was wrong.
    pub message: String,
}

impl RecordError {
    /// An error of `kind`.
    pub fn new(kind: ErrorKind, message: impl Into<String>) -> RecordError {
        RecordError {
            kind,
            message: message.into(),
        }
    }

    /// The error of the record at `at`.
    pub fn at(self, at: Location) -> Error {
        Error::record(at, self.kind, self.message)
    }
}

/// How a group of values is written in JSON.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Shape {
    /// An array of the values (or, on input, an object with the value names as keys).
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
    /// The names of its values, in messages and JSON objects.
    pub names: &'static [&'static str],
    /// Its JSON shape.
    pub shape: Shape,
}

impl Item {
    /// A group of one number, named `name` everywhere.
    pub const fn number(name: &'static [&'static str; 1]) -> Item {
        Item {
            label: name[0],
            key: name[0],
            columns: name,
            names: name,
            shape: Shape::Number,
        }
    }

    /// A vector x y z.
    pub const VECTOR: Item = Item {
        label: "a vector",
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
    pub const ANGLE: Item = Item::number(&["angle"]);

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

/// How many values a line of text or the command line holds for `item` and the items read after it,
/// and the error where it holds `got`.
pub(crate) fn count_values(item: &Item, also: &[Item], got: usize) -> Result<(), RecordError> {
    let wanted = item.len() + also.iter().map(Item::len).sum::<usize>();
    if got == wanted {
        return Ok(());
    }
    let message = if also.is_empty() {
        format!(
            "{} takes {wanted} values ({}), got {got}",
            item.label,
            item.names.join(" ")
        )
    } else {
        let labels: Vec<&str> = [item].into_iter().chain(also).map(|i| i.label).collect();
        let columns: Vec<&str> = [item]
            .into_iter()
            .chain(also)
            .flat_map(|i| i.columns.iter().copied())
            .collect();
        format!(
            "{} take {wanted} values ({}), got {got}",
            labels.join(" and "),
            columns.join(" ")
        )
    };
    Err(RecordError::new(ErrorKind::WrongCount, message))
}

/// The fields of the current record that are not the values read, for a writer to pass on.
#[derive(Clone, Copy)]
pub enum Fields<'a> {
    /// None: the record was only its values.
    None,
    /// A CSV record, and which of its fields are the values read.
    Csv {
        record: csv::RawRecord<'a>,
        /// The fields read.
        read: &'a [usize],
    },
    /// A JSON object, and which member holds the values read.
    Json(json::Object<'a>),
}

/// The current record as a writer sees it: its other fields and its timestamp.
#[derive(Clone, Copy)]
pub struct Record<'a> {
    /// The fields that pass through.
    pub fields: Fields<'a>,
    /// The timestamp as written and its unit, where the record has one.
    pub stamp: Option<(&'a [u8], StampUnit)>,
}

impl Record<'_> {
    /// A record with nothing but its values.
    pub const NONE: Record<'static> = Record {
        fields: Fields::None,
        stamp: None,
    };
}

/// What the input looks like around its values, as a writer needs to know before the first record:
/// what it passes through, and in what layout.
#[derive(Clone, Copy)]
pub enum Source<'a> {
    /// Only values: the command line, text.
    Plain,
    /// A trajectory file, with timestamps in this unit (none for KITTI).
    Trajectory(Option<StampUnit>),
    /// CSV: its header (none with `--no-header`) and column names, the fields read, and whether
    /// its lines end with CR LF.
    Csv {
        /// The header as written.
        header: Option<csv::RawRecord<'a>>,
        /// The names of the header's columns.
        names: &'a [String],
        /// The fields read.
        read: &'a [usize],
        /// CR LF line ends.
        crlf: bool,
    },
    /// JSON: its first object, where it has one.
    Json(Option<json::Object<'a>>),
}

/// Where a reader stands between two records, as far as a reader resumed there must be told: how
/// many lines are behind, and (JSON) whether it is within the top-level array. (A trajectory's last
/// timestamp is told apart: see [`Reader::previous`].)
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Boundary {
    /// The lines read past.
    pub lines: u64,
    /// Within a top-level JSON array.
    pub array: bool,
}

/// A trajectory's last valid timestamp: its decimal and its text as written.
pub type Previous = Option<(stamp::Decimal, Vec<u8>)>;

/// Where records come from.
pub enum Reader {
    /// Values given on the command line: one record.
    Values(values::ValuesReader),
    /// Text lines.
    Text(text::TextReader),
    /// CSV records.
    Csv(csv::CsvReader),
    /// JSON objects.
    Json(json::JsonReader),
    /// Trajectory lines.
    Trajectory(trajectory::TrajectoryReader),
}

/// What is done before a read of the input that may have to wait for the operating system: the
/// output is flushed there, so that an interactive or slow producer sees each result at once.
pub trait BeforeRead {
    /// Called before each read of the input.
    fn before_read(&mut self) -> Result<(), Error>;
}

/// Nothing: where there is no output yet (a header, the first object), or none at all.
impl BeforeRead for () {
    fn before_read(&mut self) -> Result<(), Error> {
        Ok(())
    }
}

impl BeforeRead for Writer {
    fn before_read(&mut self) -> Result<(), Error> {
        self.flush().map_err(Error::Write)
    }
}

impl Reader {
    /// Advances to the next record, `before` called before each read that may wait; `None` at the
    /// end of the input.
    pub fn next_record(&mut self, before: &mut dyn BeforeRead) -> Result<Option<Location>, Error> {
        match self {
            Reader::Values(r) => Ok(r.next_record()),
            Reader::Text(r) => r.next_record(before),
            Reader::Csv(r) => r.next_record(before),
            Reader::Json(r) => r.next_record(before),
            Reader::Trajectory(r) => r.next_record(before),
        }
    }

    /// The values of the current record, in `values`.
    #[inline]
    pub fn values(&mut self, values: &mut Vec<Value>) -> Result<(), RecordError> {
        match self {
            Reader::Values(r) => r.values(values),
            Reader::Text(r) => r.values(values),
            Reader::Csv(r) => r.values(values),
            Reader::Json(r) => r.values(values),
            Reader::Trajectory(r) => r.values(values),
        }
    }

    /// Reads `also` too, after the values of each record: more CSV columns, more JSON members, more
    /// values a line of text (a weight, the second vector of a pair). Trajectory files have no
    /// others.
    pub fn also_read(&mut self, also: &[Item]) -> Result<(), Error> {
        match self {
            Reader::Values(r) => r.also_read(also),
            Reader::Text(r) => r.also_read(also),
            Reader::Csv(r) => r.also_read(also)?,
            Reader::Json(r) => r.also_read(also),
            Reader::Trajectory(_) => {
                return Err(Error::usage(format!(
                    "a trajectory file holds poses and timestamps, and no {}; write CSV or JSON",
                    also.iter()
                        .map(|i| i.label)
                        .collect::<Vec<_>>()
                        .join(" or ")
                )))
            }
        }
        Ok(())
    }

    /// The current record's other fields and timestamp.
    #[inline(always)]
    pub fn record(&self) -> Record<'_> {
        match self {
            Reader::Values(_) | Reader::Text(_) => Record::NONE,
            Reader::Csv(r) => r.record(),
            Reader::Json(r) => r.record(),
            Reader::Trajectory(r) => r.record(),
        }
    }

    /// What the input looks like around its values.
    pub fn source(&self) -> Source<'_> {
        match self {
            Reader::Values(_) | Reader::Text(_) => Source::Plain,
            Reader::Csv(r) => r.source(),
            Reader::Json(r) => Source::Json(r.first()),
            Reader::Trajectory(r) => Source::Trajectory(r.stamp_unit()),
        }
    }

    /// A warning about the current record that the reader found, such as a timestamp out of order.
    #[inline]
    pub fn warning(&mut self) -> Option<Warning> {
        match self {
            Reader::Trajectory(r) => r.warning(),
            Reader::Values(_) | Reader::Text(_) | Reader::Csv(_) | Reader::Json(_) => None,
        }
    }

    /// Where the reader stands (between two records); none for values on the command line.
    #[inline]
    pub fn boundary(&self) -> Option<Boundary> {
        let (lines, array) = match self {
            Reader::Values(_) => return None,
            Reader::Text(r) => (r.lines().number(), false),
            Reader::Csv(r) => (r.lines(), false),
            Reader::Json(r) => r.lines(),
            Reader::Trajectory(r) => (r.lines().number(), false),
        };
        Some(Boundary { lines, array })
    }

    /// How many bytes were read from the input and not consumed (between two records: the bytes
    /// of the next ones).
    #[inline]
    pub fn held(&self) -> usize {
        match self {
            Reader::Values(_) => 0,
            Reader::Text(r) => r.lines().held(),
            Reader::Csv(r) => r.held(),
            Reader::Json(r) => r.held(),
            Reader::Trajectory(r) => r.lines().held(),
        }
    }

    /// Whether the reader holds no byte of its input unconsumed, nor a record begun: where a read
    /// failed, that it failed between two records.
    pub fn drained(&self) -> bool {
        match self {
            Reader::Values(_) => true,
            Reader::Text(r) => r.lines().drained(),
            Reader::Csv(r) => r.held() == 0,
            Reader::Json(r) => r.held() == 0,
            Reader::Trajectory(r) => r.lines().drained(),
        }
    }

    /// A reader of `input`, the rest of this reader's stream from the boundary `at` on (after the
    /// timestamp `previous`, of a trajectory): its header, the columns or member it reads and its
    /// options are this one's. None for values on the command line, which have no rest.
    pub fn resume(&self, input: RawInput, at: Boundary, previous: Previous) -> Option<Reader> {
        Some(match self {
            Reader::Values(_) => return None,
            Reader::Text(r) => Reader::Text(r.resume(input, at.lines)),
            Reader::Csv(r) => Reader::Csv(r.resume(input, at.lines)),
            Reader::Json(r) => Reader::Json(r.resume(input, at.lines, at.array)),
            Reader::Trajectory(r) => Reader::Trajectory(r.resume(input, at.lines, previous)),
        })
    }

    /// The bytes read and not consumed, and the input they came from: the rest of the stream,
    /// after the current record. The reader is at the end of an empty input afterwards.
    pub fn detach(&mut self) -> Option<(Vec<u8>, RawInput)> {
        Some(match self {
            Reader::Values(_) => return None,
            Reader::Text(r) => r.lines_mut().detach(),
            Reader::Csv(r) => r.detach(),
            Reader::Json(r) => r.detach(),
            Reader::Trajectory(r) => r.lines_mut().detach(),
        })
    }

    /// A trajectory's last valid timestamp, which the next must follow.
    pub fn previous(&self) -> Previous {
        match self {
            Reader::Trajectory(r) => r.previous(),
            _ => None,
        }
    }

    /// A trajectory's first valid timestamp read where none was before it (of a reader resumed
    /// with none: the first, which the last before it must precede).
    pub fn first_stamp(&self) -> Option<stamp::Decimal> {
        match self {
            Reader::Trajectory(r) => r.first_stamp(),
            _ => None,
        }
    }
}

/// How a writer lays its records out, beyond what its format says.
#[derive(Clone, Debug)]
pub struct Layout {
    /// The output items, whose values follow each other in the results.
    pub items: Vec<Item>,
    /// Keep the input's fields of the values read, and add the outputs after them.
    pub keep_input: bool,
    /// The CSV delimiter.
    pub delimiter: u8,
    /// Write a CSV header.
    pub header: bool,
    /// Text output labels each item: `key=v1,v2 key2=v3` (for reports such as `rot check`).
    pub labelled: bool,
    /// Round numbers to this many decimals.
    pub precision: Option<usize>,
}

impl Layout {
    /// How many values the items have, together.
    pub fn width(&self) -> usize {
        self.items.iter().map(Item::len).sum()
    }
}

/// Where results go: one writer per format, each owning what it needs to know about the input.
pub enum Writer {
    /// Text lines.
    Text(text::TextWriter),
    /// CSV records.
    Csv(csv::CsvWriter),
    /// JSON objects, one a line.
    Json(json::JsonWriter),
    /// Trajectory lines.
    Trajectory(trajectory::TrajectoryWriter),
}

impl Writer {
    /// A writer of `format` into `sink`, laid out by `layout`, for input that looks like `source`.
    pub fn new(format: Format, sink: sink::Sink, layout: Layout, source: Source) -> Writer {
        match format {
            Format::Text => Writer::Text(text::TextWriter::new(sink, layout)),
            Format::Csv => Writer::Csv(csv::CsvWriter::new(sink, layout, source)),
            Format::Json => Writer::Json(json::JsonWriter::new(sink, layout, source)),
            Format::Tum | Format::Kitti | Format::Euroc => {
                Writer::Trajectory(trajectory::TrajectoryWriter::new(format, sink, layout))
            }
        }
    }

    /// Checks that a record fits the output before it is converted (CSV output of JSON input: the
    /// keys of every object must be those of the first, which made the header).
    #[inline]
    pub fn accept(&self, record: &Record, at: Location) -> Result<(), Error> {
        match self {
            Writer::Csv(w) => w.accept(record, at),
            Writer::Text(_) | Writer::Json(_) | Writer::Trajectory(_) => Ok(()),
        }
    }

    /// Writes one record: its other fields passed through, and `results` (the values of every output
    /// item, one after the other) in the place of the values read; `None` leaves them empty (CSV,
    /// text) or null (JSON), so that no record is lost. A result that is NaN is a value the record
    /// does not have (as a report of a matrix that is no rotation has no axis): empty, or null.
    #[inline]
    pub fn record(&mut self, record: &Record, results: Option<&[f64]>) -> io::Result<()> {
        match self {
            Writer::Text(w) => w.record(results),
            Writer::Csv(w) => w.record(record, results),
            Writer::Json(w) => w.record(record, results),
            Writer::Trajectory(w) => w.record(record, results),
        }
    }

    /// A writer like this one into a sink in memory, past its header, after `index` records (the
    /// timestamp of the next, in a trajectory, where it has none): a worker's, in a parallel run.
    pub fn fork(&self, index: u64) -> Writer {
        match self {
            Writer::Text(w) => Writer::Text(w.fork()),
            Writer::Csv(w) => Writer::Csv(w.fork()),
            Writer::Json(w) => Writer::Json(w.fork()),
            Writer::Trajectory(w) => Writer::Trajectory(w.fork(index)),
        }
    }

    /// Whether what comes before the first record (a header) is written.
    pub fn started(&self) -> bool {
        match self {
            Writer::Csv(w) => w.started(),
            Writer::Trajectory(w) => w.index().0 > 0,
            Writer::Text(_) | Writer::Json(_) => true,
        }
    }

    /// How many records a trajectory writer wrote, and whether it wrote that number for a
    /// record's timestamp since it was forked ((0, false) for other writers).
    pub fn index(&self) -> (u64, bool) {
        match self {
            Writer::Trajectory(w) => w.index(),
            Writer::Text(_) | Writer::Csv(_) | Writer::Json(_) => (0, false),
        }
    }

    /// Says `index` records were written, where a trajectory writer numbers them.
    pub fn set_index(&mut self, index: u64) {
        if let Writer::Trajectory(w) = self {
            w.set_index(index);
        }
    }

    /// Swaps the bytes written (into a sink in memory) with `bytes`, emptied first.
    pub fn swap(&mut self, bytes: &mut Vec<u8>) {
        self.sink().swap(bytes);
    }

    /// Writes `bytes` (a worker's records) after everything written, and hands it all to the
    /// operating system.
    pub fn put(&mut self, bytes: &[u8]) -> io::Result<()> {
        self.sink().put(bytes)
    }

    /// Ends the record just written: a full buffer goes to the operating system.
    #[inline]
    pub fn end_record(&mut self) -> io::Result<()> {
        self.sink().end_record()
    }

    /// Drops the record just written (under `--strict`, where writing it was an error).
    pub fn discard(&mut self) {
        self.sink().discard();
    }

    /// A warning about the last record written, such as a timestamp rounded.
    #[inline]
    pub fn warning(&mut self) -> Option<Warning> {
        match self {
            Writer::Trajectory(w) => w.warning(),
            Writer::Text(_) | Writer::Csv(_) | Writer::Json(_) => None,
        }
    }

    /// Hands everything written so far to the operating system.
    pub fn flush(&mut self) -> io::Result<()> {
        self.sink().flush()
    }

    /// Ends the output: a CSV header where the input had one but no records, and a flush.
    pub fn finish(&mut self) -> io::Result<()> {
        if let Writer::Csv(w) = self {
            w.finish();
        }
        self.flush()
    }

    fn sink(&mut self) -> &mut sink::Sink {
        match self {
            Writer::Text(w) => &mut w.sink,
            Writer::Csv(w) => &mut w.sink,
            Writer::Json(w) => &mut w.sink,
            Writer::Trajectory(w) => &mut w.sink,
        }
    }
}
