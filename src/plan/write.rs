//! Opening the output: the format named or the input's, checked against what it is to hold, and the
//! writer of that format.

use super::read::Input;
use super::{is_tsv, named};
use crate::cli::{OnError, StreamArgs};
use crate::diag::Error;
use crate::form::Form;
use crate::io::sink::Sink;
use crate::io::{Format, Item, Layout, Reader, Writer};
use std::fs::File;
use std::io::{self, Write};
use std::path::PathBuf;

/// How the output is opened: `-o`, `--format`, `--out` and the CSV options.
pub struct WriteSpec {
    out: Option<PathBuf>,
    format: Option<Format>,
    keep_input: bool,
    header: bool,
    delimiter: Option<u8>,
    precision: Option<usize>,
    on_error: OnError,
}

impl WriteSpec {
    /// How `stream` says to open the output, writing numbers with `precision` decimals.
    pub fn new(stream: &StreamArgs, precision: Option<usize>) -> WriteSpec {
        WriteSpec {
            out: stream.out.clone(),
            format: stream.output.or(stream.format),
            keep_input: stream.keep_input,
            header: !stream.no_header,
            delimiter: stream.delimiter,
            precision,
            on_error: stream.on_error,
        }
    }

    /// The output format the command line names: `-o`, else `--format`, else the extension of `--out`.
    pub fn named_format(&self) -> Option<Format> {
        self.format
            .or_else(|| named(&self.out).and_then(Format::of_path))
    }

    /// Writes in `format` where the command line names none: a command that reads records and
    /// writes one of its own (a mean, an alignment) writes in its input's CSV or JSON.
    pub fn or_format(&mut self, format: Format) {
        if self.named_format().is_none() && matches!(format, Format::Csv | Format::Json) {
            self.format = Some(format);
        }
    }

    /// Opens the writer of `items` for `input`; also says what the run should warn about as a
    /// whole.
    pub fn open(
        &self,
        input: Option<&Input>,
        items: Vec<Item>,
        labelled: bool,
    ) -> Result<(Writer, Option<String>), Error> {
        let input_format = input.map_or(Format::Text, |i| i.format);
        // As named, else the input's; a trajectory format only where the results are its poses (so
        // that `rot diff` on a TUM file writes text).
        let format = self
            .named_format()
            .unwrap_or(match Form::of_trajectory(input_format) {
                Some(form) if items != [*form.item()] => Format::Text,
                _ => input_format,
            });
        if let Some(form) = Form::of_trajectory(format) {
            if items != [*form.item()] {
                let what: Vec<&str> = items.iter().map(|i| i.label).collect();
                return Err(Error::usage(format!(
                    "{} files hold poses ({form}); this writes {}",
                    format.name(),
                    what.join(", ")
                )));
            }
            if self.on_error == OnError::Pass {
                return Err(Error::usage(format!(
                    "--on-error pass writes empty fields, which {} files cannot hold; use skip",
                    format.name()
                )));
            }
        }
        if !self.header && format == Format::Json {
            return Err(Error::usage(
                "JSON output needs names for the other columns; a CSV with --no-header has none",
            ));
        }
        let names: Vec<&str> = match format {
            Format::Json => items.iter().map(|i| i.key).collect(),
            Format::Csv => items
                .iter()
                .flat_map(|i| i.columns.iter().copied())
                .collect(),
            // Text and trajectories have no names to clash.
            Format::Text | Format::Tum | Format::Kitti | Format::Euroc => Vec::new(),
        };
        if let Some(dup) = duplicate(&names) {
            return Err(Error::usage(format!(
                "two outputs would both be written as '{dup}'; write them in separate runs"
            )));
        }
        let source = input.map_or(crate::io::Source::Plain, |i| i.reader.source());
        if self.keep_input {
            let kept: Vec<String> = match source {
                crate::io::Source::Csv {
                    names: header,
                    read,
                    ..
                } if format == Format::Csv => read
                    .iter()
                    .filter_map(|&i| header.get(i).cloned())
                    .collect(),
                crate::io::Source::Json(Some(object)) if format == Format::Json => object
                    .read
                    .map(|i| {
                        String::from_utf8_lossy(object.keys().nth(i).unwrap_or_default())
                            .into_owned()
                    })
                    .into_iter()
                    .collect(),
                _ => Vec::new(),
            };
            if let Some(name) = kept.iter().find(|k| names.contains(&k.as_str())) {
                return Err(Error::usage(format!(
                    "--keep-input: the input's '{name}' would stand twice; write another form, or drop --keep-input"
                )));
            }
        }
        let tsv = is_tsv(named(&self.out));
        let delimiter = self.delimiter.unwrap_or(match source {
            crate::io::Source::Csv { .. } if format == Format::Csv => match input {
                Some(Input {
                    reader: Reader::Csv(r),
                    ..
                }) => r.delimiter(),
                _ => b',',
            },
            _ if tsv => b'\t',
            _ => b',',
        });
        let layout = Layout {
            items,
            keep_input: self.keep_input,
            delimiter,
            header: self.header,
            labelled,
            precision: self.precision,
        };
        let note = stamps_note(input_format, format, &source);
        let writer = Writer::new(
            format,
            Sink::new(self.sink()?, self.precision),
            layout,
            source,
        );
        Ok((writer, note))
    }

    /// The file of `--out`, or standard output.
    fn sink(&self) -> Result<Box<dyn Write + Send>, Error> {
        Ok(match named(&self.out) {
            Some(path) => Box::new(File::create(path).map_err(|source| Error::Create {
                what: path.display().to_string(),
                source,
            })?),
            // Not locked: a parallel run writes from the thread that has the next results.
            None => Box::new(io::stdout()),
        })
    }

    /// Opens the writer of records that are no input's but carry timestamps in `unit` (the errors of
    /// a trajectory's poses, poses resampled): in the format named, else `default`; a trajectory
    /// format only for its own poses.
    pub fn open_stamped(
        &self,
        unit: Option<crate::io::stamp::StampUnit>,
        default: Format,
        items: Vec<Item>,
    ) -> Result<Writer, Error> {
        let format = self.named_format().unwrap_or(default);
        if let Some(form) = Form::of_trajectory(format) {
            if items != [*form.item()] {
                return Err(Error::usage(format!(
                    "{} files hold poses ({form}): write these as CSV or JSON",
                    format.name()
                )));
            }
        }
        let layout = Layout {
            items,
            keep_input: false,
            delimiter: self.delimiter.unwrap_or(if is_tsv(named(&self.out)) {
                b'\t'
            } else {
                b','
            }),
            header: self.header,
            labelled: false,
            precision: self.precision,
        };
        let source = crate::io::Source::Trajectory(unit);
        Ok(Writer::new(
            format,
            Sink::new(self.sink()?, self.precision),
            layout,
            source,
        ))
    }
}

/// The warning a run deserves where the input's timestamps are dropped, or where the output needs
/// timestamps that the input has not.
fn stamps_note(input: Format, output: Format, source: &crate::io::Source) -> Option<String> {
    let has_stamps = |f: Format| f.stamp_unit().is_some();
    // CSV and JSON keep a trajectory's timestamps in a column (a key) of their own.
    let keeps = has_stamps(output) || matches!(output, Format::Csv | Format::Json);
    // A CSV column, or a key of the first JSON object, of timestamps.
    let units = crate::io::stamp::StampUnit::ALL;
    let named_stamps = match source {
        crate::io::Source::Csv { names, .. } => {
            units.iter().any(|u| names.iter().any(|n| n == u.column()))
        }
        crate::io::Source::Json(Some(object)) => units
            .iter()
            .any(|u| object.named(u.column().as_bytes()).is_some()),
        _ => false,
    };
    if has_stamps(input) && !keeps {
        Some(format!(
            "the timestamps of the {} input are dropped: {} output has none",
            input.name(),
            output.name()
        ))
    } else if has_stamps(output) && !has_stamps(input) && !named_stamps {
        let time = match source {
            crate::io::Source::Csv { names, .. } => names.iter().find(|n| {
                let n = n.to_ascii_lowercase();
                [
                    "t",
                    "ts",
                    "time",
                    "stamp",
                    "timestamp_s",
                    "time_s",
                    "sec",
                    "secs",
                ]
                .contains(&n.as_str())
                    || n.starts_with("timestamp")
                    || n.starts_with("time ")
            }),
            _ => None,
        };
        let hint = time.map_or(String::new(), |n| {
            format!(
                " (the column '{n}' is not read as them: a CSV's timestamps are the column timestamp, in seconds, or timestamp_ns)"
            )
        });
        Some(format!(
            "the input has no timestamps: the {} output numbers its poses 0, 1, 2, ... instead{hint}",
            output.name()
        ))
    } else {
        None
    }
}

fn duplicate<'a>(names: &[&'a str]) -> Option<&'a str> {
    names
        .iter()
        .enumerate()
        .find(|(i, n)| names[..*i].contains(n))
        .map(|(_, n)| *n)
}
