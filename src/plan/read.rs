//! Opening the input: the format named or sniffed, the reader of that format, and the form it holds,
//! given or found in its columns or keys.

use super::{is_tsv, named, Holds, Source};
use crate::cli::StreamArgs;
use crate::diag::{Error, Location};
use crate::form::{infer, Form, Kind, QuatOrder};
use crate::io::csv::CsvReader;
use crate::io::json::JsonReader;
use crate::io::sniff::sniff;
use crate::io::stamp::StampUnit;
use crate::io::text::TextReader;
use crate::io::trajectory::TrajectoryReader;
use crate::io::values::ValuesReader;
use crate::io::{Format, Item, Reader};
use std::fs::File;
use std::io::{self, IsTerminal};
use std::path::PathBuf;

/// Why text needs `--from`, and what a trajectory file with no header needs instead.
pub const NO_FORM: &str = "--from FORM is needed: values as text do not say their form (CSV columns, JSON \
                       keys and trajectory headers do); a trajectory file with no header (as KITTI's \
                       and evo's TUM files) is read with -i tum, -i kitti or -i euroc";

/// Why values given as arguments need `--from`; where the first of them are forms' names, how to
/// give those.
fn no_form_of(values: &[String]) -> String {
    let names: Vec<&str> = values
        .iter()
        .take(2)
        .map(String::as_str)
        .take_while(|v| v.parse::<crate::form::OutputName>().is_ok())
        .collect();
    // A literal given as values: rot compose reads literals.
    if let Some(literal) = values.iter().find(|v| v.contains(':')) {
        return format!(
            "--from FORM is needed: values do not say their form ('{literal}' is a rotation literal, \
             which rot compose, apply, diff, mean and slerp take: rot compose {literal} --to FORM \
             converts it)"
        );
    }
    match names[..] {
        [] => "--from FORM is needed: values do not say their form".to_string(),
        [from] => format!("--from FORM is needed: '{from}' is a form, not a value; say --from {from}"),
        [from, to, ..] => format!(
            "--from FORM is needed: '{from}' and '{to}' are forms, not values; say --from {from} --to {to}"
        ),
    }
}

/// How the input is opened: `-i`, `--format`, `--file` and the CSV and JSON options.
#[derive(Clone, Debug)]
pub struct ReadSpec {
    file: Option<PathBuf>,
    format: Option<Format>,
    columns: Vec<String>,
    key: Option<String>,
    header: bool,
    delimiter: Option<u8>,
    stamp_unit: Option<StampUnit>,
    /// `--scalar-last`, which a JSON key that says its quaternion order contradicts.
    scalar_last: bool,
}

/// An opened input.
pub struct Input {
    /// Its records.
    pub reader: Reader,
    /// Its format (text for values given as arguments).
    pub format: Format,
    /// The form its records hold (none for vectors, and for an empty input that names no form).
    pub form: Option<Form>,
    /// Whether it is a regular file, whose reads never wait.
    pub regular: bool,
}

impl ReadSpec {
    /// How `stream` says to open the input, with quaternions x y z w where `scalar_last`; what does
    /// not fit the format named is refused at once.
    pub fn new(stream: &StreamArgs, scalar_last: bool) -> Result<ReadSpec, Error> {
        let input = match stream.input[..] {
            [] => None,
            [format] => Some(format),
            _ => return Err(Error::usage(
                "-i takes one format for one stream; two (-i euroc,tum) are for two trajectory \
                     files (rot diff GT EST, rot compose A B)",
            )),
        };
        let stamp_unit =
            match stream.stamp_unit[..] {
                [] => None,
                [unit] => Some(unit),
                _ => return Err(Error::usage(
                    "--stamp-unit takes one unit for one stream; two (--stamp-unit s,ns) are for \
                     two trajectory files (rot diff GT EST, rot compose A B)",
                )),
            };
        let spec = ReadSpec {
            file: stream.file.clone(),
            format: input.or(stream.format),
            columns: stream.columns.clone(),
            key: stream.key.clone(),
            header: !stream.no_header,
            delimiter: stream.delimiter,
            stamp_unit,
            scalar_last,
        };
        match spec.format {
            Some(format) => spec.options_of(format)?,
            None if !spec.columns.is_empty() && !spec.header => spec.options_of(Format::Csv)?,
            None => {}
        }
        Ok(spec)
    }

    /// How a file of poses is opened (`rot ape GT EST`, `rot resample`): `file` (`-` for standard
    /// input), in `format` or the one it says (a file of plain lines of 8 or 12 numbers TUM's or
    /// KITTI's), TUM and EuRoC timestamps in `stamp_unit` where given.
    pub fn of_file(
        file: PathBuf,
        format: Option<Format>,
        stamp_unit: Option<StampUnit>,
        scalar_last: bool,
    ) -> Result<ReadSpec, Error> {
        let format = format.or_else(|| poses_by_count(&file));
        let spec = ReadSpec {
            file: Some(file),
            format,
            columns: Vec::new(),
            key: None,
            header: true,
            delimiter: None,
            stamp_unit,
            scalar_last,
        };
        if let Some(format) = format {
            spec.options_of(format)?;
        }
        Ok(spec)
    }

    /// Refuses the options of other formats than `format`: known before anything is read where `-i`
    /// names the format, else once the stream says what it is.
    fn options_of(&self, format: Format) -> Result<(), Error> {
        if format != Format::Csv && (!self.columns.is_empty() || !self.header) {
            return Err(Error::usage(format!(
                "--columns and --no-header are for CSV input; this input is {}",
                format.name()
            )));
        }
        if !matches!(format, Format::Tum | Format::Euroc) && self.stamp_unit.is_some() {
            return Err(Error::usage(format!(
                "--stamp-unit is for TUM and EuRoC input; this input is {}{}",
                format.name(),
                if matches!(format, Format::Csv | Format::Json) {
                    " (whose timestamps are timestamp, in seconds, or timestamp_ns)"
                } else {
                    ""
                }
            )));
        }
        if format != Format::Json && self.key.is_some() {
            return Err(Error::usage(format!(
                "--key is for JSON input; this input is {}",
                format.name()
            )));
        }
        if !self.columns.is_empty() && !self.header {
            return Err(Error::usage(
                "--columns names header columns, which --no-header says there are none of",
            ));
        }
        Ok(())
    }

    /// Whether the order of the values read is the user's own (`--columns`, `--key`) rather than the
    /// names of the form's values.
    pub fn orders_values(&self) -> bool {
        !self.columns.is_empty() || self.key.is_some() || !self.header
    }

    /// Checks that no input was asked for, for a command of literals only.
    pub fn none(&self) -> Result<(), Error> {
        if self.file.is_some() {
            return Err(Error::usage(
                "--file reads a stream, which needs - among the operands",
            ));
        }
        if self.format.is_some_and(|f| f != Format::Text) {
            return Err(Error::usage(
                "-i/--input reads a stream, which needs - among the operands",
            ));
        }
        Ok(())
    }

    /// The same, a file of plain lines of 8 or 12 numbers read as TUM or KITTI where no format is
    /// named (`rot check --trajectory`).
    pub fn as_trajectory(mut self) -> ReadSpec {
        if let (None, Some(file)) = (self.format, &self.file) {
            self.format = poses_by_count(file);
        }
        self
    }

    /// Whether the input can be read again from its start: a regular file (not standard input, nor
    /// a pipe given by name).
    pub fn rereadable(&self) -> bool {
        named(&self.file).is_some_and(|p| std::fs::metadata(p).is_ok_and(|m| m.is_file()))
    }

    /// What the input is called in messages: its file's name, or standard input.
    pub fn what(&self) -> String {
        match named(&self.file) {
            Some(path) => path.display().to_string(),
            None => "standard input".to_string(),
        }
    }

    /// Opens the input of `source`, whose records hold `holds`: the format named, or the one the
    /// stream says it is, or the file's extension's, or text; the form given, or the one the
    /// stream's columns or keys name.
    pub fn open(&self, source: Source, holds: Holds) -> Result<Input, Error> {
        let (given, fallback) = match holds {
            Holds::Form { given, fallback } => (given, fallback),
            Holds::Values(_) => (None, None),
        };
        // The item read where it is no form.
        let plain = match holds {
            Holds::Values(item) => Some(item),
            Holds::Form { .. } => None,
        };
        let vectors = plain.is_some();
        let item_of = |form: Option<Form>| match (form, plain) {
            (Some(f), _) => Ok(*f.item()),
            (None, Some(item)) => Ok(item),
            (None, None) => Err(Error::usage(match source {
                Source::Stream => NO_FORM.to_string(),
                Source::Values(values) => no_form_of(values),
            })),
        };
        if let Source::Values(values) = source {
            if self.file.is_some() {
                return Err(Error::usage("give VALUES or --file, not both"));
            }
            if self.format.is_some_and(|f| f != Format::Text) {
                return Err(Error::usage(
                    "-i/--input is for --file or standard input, not for values given as arguments",
                ));
            }
            let form = given.or(fallback);
            return Ok(Input {
                reader: Reader::Values(ValuesReader::new(values, item_of(form)?)?),
                format: Format::Text,
                form,
                regular: false,
            });
        }
        let what = self.what();
        let stdin_terminal = named(&self.file).is_none() && io::stdin().is_terminal();
        let (raw, regular): (crate::io::RawInput, bool) = match named(&self.file) {
            None => (Box::new(io::stdin()), is_regular(&io::stdin())),
            Some(path) => {
                let file = File::open(path).map_err(|source| Error::Read {
                    what: what.clone(),
                    source,
                })?;
                let regular = is_regular(&file);
                (Box::new(file), regular)
            }
        };
        if stdin_terminal {
            crate::diag::message(&waiting(self.format, given, plain));
        }
        let (sniffed, input) = sniff(raw, &what)?;
        if sniffed.empty && self.format.is_none() && given.or(fallback).is_none() && !vectors {
            // Nothing to read, and nothing that says what it would be: no records.
            let reader = TextReader::new(input, &what, Item::VECTOR);
            return Ok(Input {
                reader: Reader::Text(reader),
                format: Format::Text,
                form: None,
                regular,
            });
        }
        let format = self
            .format
            .or(sniffed.format)
            .or_else(|| named(&self.file).and_then(Format::of_path))
            .unwrap_or(Format::Text);
        self.options_of(format)?;
        let (reader, form) = match format {
            Format::Text => {
                let form = given.or(fallback);
                (
                    Reader::Text(TextReader::new(input, &what, item_of(form)?)),
                    form,
                )
            }
            Format::Tum | Format::Kitti | Format::Euroc => {
                let implied = Form::of_trajectory(format).expect("a trajectory format");
                if vectors {
                    return Err(Error::usage(format!(
                        "{} files hold poses ({implied}), and this reads {}",
                        format.name(),
                        plain.map_or("vectors", |i| i.label)
                    )));
                }
                if let Some(form) = given.filter(|f| *f != implied) {
                    return Err(Error::usage(format!(
                        "{} input holds the poses of --from {}, not --from {}; drop --from: the format says its form",
                        format.name(),
                        implied.option(),
                        form.option()
                    )));
                }
                let mut reader = TrajectoryReader::new(input, &what, format);
                if let Some(unit) = self.stamp_unit {
                    reader = reader.with_stamp_unit(unit);
                }
                (Reader::Trajectory(reader), Some(implied))
            }
            Format::Csv => {
                let delimiter =
                    self.delimiter
                        .or(sniffed.delimiter)
                        .unwrap_or(if is_tsv(named(&self.file)) {
                            b'\t'
                        } else {
                            b','
                        });
                let mut r = CsvReader::open(input, &what, delimiter, self.header)?;
                let form = self.csv_columns(&mut r, given, fallback, plain)?;
                (Reader::Csv(r), form)
            }
            Format::Json => {
                let mut r = JsonReader::open(input, &what)?;
                let form = self.json_key(&mut r, given, plain)?;
                (Reader::Json(r), form)
            }
        };
        Ok(Input {
            reader,
            format,
            form,
            regular,
        })
    }

    /// Which columns a CSV reader reads: `--columns`, the first fields (no header), or the form's
    /// columns, found in the header or naming the form there.
    fn csv_columns(
        &self,
        r: &mut CsvReader,
        given: Option<Form>,
        fallback: Option<Form>,
        plain: Option<Item>,
    ) -> Result<Option<Form>, Error> {
        let item = given.map(|f| *f.item()).or(plain);
        if !self.columns.is_empty() || !self.header {
            let (given, item) = match (given, item, fallback) {
                (_, Some(item), _) => (given, Some(item)),
                (None, None, Some(f)) => (Some(f), Some(*f.item())),
                _ => (given, None),
            };
            let Some(item) = item else {
                return Err(Error::usage(
                    "--from FORM is needed with --columns or --no-header: the columns then do not name the form",
                ));
            };
            if !self.columns.is_empty() && self.columns.len() != item.len() {
                return Err(Error::usage(format!(
                    "--columns names {} columns, but {} has {} values ({})",
                    self.columns.len(),
                    item.label,
                    item.len(),
                    item.names.join(" ")
                )));
            }
            if self.header {
                let names: Vec<&str> = self.columns.iter().map(String::as_str).collect();
                r.read_columns(&names)?;
            } else {
                r.read_first(item.len());
            }
            return Ok(given);
        }
        match (item, given) {
            (Some(_), Some(form)) => {
                if let Err(e) = r.read_columns(form.item().columns) {
                    // Say what the header does name, where it names another form.
                    return Err(match infer::from_columns(r.names(), r.header_at()) {
                        Ok(other) if other != form => Error::input(
                            r.header_at(),
                            format!(
                                "the header has no column '{}', but has those of --from {}, which reads them (as does no --from); --columns names others",
                                form.item().columns.iter().find(|c| !r.names().iter().any(|n| n == *c)).unwrap_or(&""),
                                other.option()
                            ),
                        ),
                        _ => e,
                    });
                }
                Ok(Some(form))
            }
            (Some(item), None) => r.read_columns(item.columns).map(|()| None),
            (None, _) if r.names().is_empty() => Ok(None), // an empty input
            (None, _) => {
                let form = infer::from_columns(r.names(), r.header_at())?;
                r.read_columns(form.item().columns)?;
                Ok(Some(form))
            }
        }
    }

    /// Which member a JSON reader reads: `--key`, the form's key, or the key that names a form in
    /// the first object.
    fn json_key(
        &self,
        r: &mut JsonReader,
        given: Option<Form>,
        plain: Option<Item>,
    ) -> Result<Option<Form>, Error> {
        let (form, key) = match (given, plain.is_some(), &self.key) {
            (None, false, Some(_)) => {
                return Err(Error::usage(
                    "--from FORM is needed with --key: the key then does not name the form",
                ))
            }
            (form, _, Some(key)) => (form, key.clone()),
            (None, true, None) => (None, plain.map_or("", |i| i.key).to_string()),
            (Some(form), _, None) => (Some(form), self.named_key(r, form)?),
            (None, false, None) => match (r.first(), r.first_problem()) {
                (Some(object), _) => {
                    let (form, key) = infer::from_keys(object, r.first_at())?;
                    self.scalar_first_key(form, &key, r.first_at())?;
                    (Some(form), key)
                }
                (None, Some((at, problem))) => {
                    return Err(Error::input(
                        at,
                        format!("{problem}; the first object says what the stream holds, so it must be whole (or name the form with --from)"),
                    ))
                }
                (None, None) => return Ok(None), // an empty input
            },
        };
        r.read_member(
            &key,
            form.map_or(plain.unwrap_or(Item::VECTOR), |f| *f.item()),
        );
        Ok(form)
    }

    /// The key of a form named by `--from`, as the first object has it: the form's own, or the
    /// `euler` of objects that do not name their sequence (which `--from` then does). Where the
    /// objects hold another form, that is an error which names it.
    fn named_key(&self, r: &JsonReader, form: Form) -> Result<String, Error> {
        let key = form.item().key;
        let Some(object) = r.first().filter(|o| o.named(key.as_bytes()).is_none()) else {
            return Ok(key.to_string());
        };
        if form.kind() == Kind::Euler && object.named(b"euler").is_some() {
            return Ok("euler".to_string());
        }
        match infer::from_keys(object, r.first_at()) {
            Ok((other, found)) if other != form => self.scalar_first_key(other, &found, r.first_at()).and(Err(Error::input(
                r.first_at(),
                format!(
                    "the object has no \"{key}\" key, but has \"{found}\", which --from {} reads (or no --from); --key names the member to read",
                    other.option()
                ),
            ))),
            _ => Ok(key.to_string()),
        }
    }
}

impl ReadSpec {
    /// Refuses `--scalar-last` where the key of the first object says that its quaternions are
    /// w x y z (`quat`, `tq`: the x y z w ones stand under `quat_xyzw`, `tq_xyzw`).
    fn scalar_first_key(&self, form: Form, key: &str, at: Location) -> Result<(), Error> {
        let (other, output) = match form {
            Form::Quat(QuatOrder::ScalarFirst) => ("xyzw", " (for x y z w output, --to xyzw)"),
            Form::Tq(QuatOrder::ScalarFirst) => ("tq --scalar-last", ""),
            _ => return Ok(()),
        };
        if !self.scalar_last || key != form.item().key {
            return Ok(());
        }
        Err(Error::input(
            at,
            format!(
                "the key \"{key}\" holds w x y z quaternions (x y z w ones stand under \"{key}_xyzw\"), and --scalar-last reads x y z w: drop --scalar-last, as the key says the order{output}; or, where this member does hold x y z w, read it with --from {other} --key {key}"
            ),
        ))
    }
}

/// What `rot` says when it reads a terminal, which would otherwise wait without a word.
fn waiting(format: Option<Format>, form: Option<Form>, plain: Option<Item>) -> String {
    let what = match (format, form, plain) {
        (_, _, Some(item)) => format!("{} ({}), one a line,", item.label, item.columns.join(" ")),
        (None | Some(Format::Text), Some(form), _) => {
            let item = form.item();
            format!(
                "{} values ({}), one rotation a line,",
                item.label,
                item.names.join(" ")
            )
        }
        (Some(format), _, None) => format!("{} records", format.name()),
        (None, None, None) => {
            "CSV with a header, JSON objects, or values (for which say --from FORM)".to_string()
        }
    };
    format!("reading {what} from the terminal; end with Ctrl-D")
}

/// The trajectory format of a file of plain lines that says none (evo's TUM and KITTI files have no
/// header): 8 numbers a line are TUM's, 12 KITTI's. None for anything else, which is then read as it
/// says.
fn poses_by_count(path: &std::path::Path) -> Option<Format> {
    use std::io::BufRead;
    // (Only a regular file: what is read of a pipe is gone for the reader after.)
    if !std::fs::metadata(path).is_ok_and(|m| m.is_file()) {
        return None;
    }
    let file = std::io::BufReader::new(std::fs::File::open(path).ok()?);
    let line = file
        .lines()
        .map_while(Result::ok)
        .find(|l| !l.trim().is_empty() && !l.starts_with('#'))?;
    let words: Vec<&str> = line.split_whitespace().collect();
    if !words.iter().all(|w| w.parse::<f64>().is_ok()) {
        return None;
    }
    match words.len() {
        8 => Some(Format::Tum),
        12 => Some(Format::Kitti),
        _ => None,
    }
}

/// Whether `input` is a regular file (standard input redirected from one, say), whose reads never
/// wait for a writer.
#[cfg(unix)]
fn is_regular(input: &impl std::os::fd::AsFd) -> bool {
    input
        .as_fd()
        .try_clone_to_owned()
        .map(File::from)
        .and_then(|f| f.metadata())
        .is_ok_and(|m| m.is_file())
}

/// Whether `input` is a regular file: not known here, so taken as one that may wait.
#[cfg(not(unix))]
fn is_regular<T>(_: &T) -> bool {
    false
}
