//! The record loop that every command reading rotations shares: where records come from (the
//! command line or a stream), where results go, and what a bad record does (`--on-error`).

use crate::cli::{OnError, StreamArgs};
use crate::diag::{Diagnostics, Error, Location};
use crate::io::csv::{Columns, CsvReader};
use crate::io::json::JsonReader;
use crate::io::text::TextReader;
use crate::io::trajectory::TrajectoryReader;
use crate::io::{Fields, Format, Item, Layout, Reader, Writer};
use crate::value::{parse_value, tokens, Value};
use std::fs::File;
use std::io::{self, Read, Write};
use std::path::Path;

/// Where the records of a run come from.
enum Source {
    /// One record: values given on the command line, or none.
    Arguments(Vec<Value>),
    /// A stream.
    Stream(Box<Reader>),
}

/// What a command reads.
pub enum Input<'a> {
    /// Values on the command line: one record.
    Values(&'a [String]),
    /// One record without values (the command's operands say everything).
    Nothing,
    /// Records from `--file` or standard input.
    Stream,
}

impl<'a> Input<'a> {
    /// The values given as arguments, or the stream where there are none.
    pub fn values_or_stream(values: &'a [String]) -> Input<'a> {
        if values.is_empty() {
            Input::Stream
        } else {
            Input::Values(values)
        }
    }
}

/// The records of a run and the writer of its results.
pub struct Records {
    source: Source,
    writer: Writer,
    item: Item,
    width: usize,
    /// A warning about the whole run, given before the first record (timestamps dropped or made up).
    note: Option<String>,
}

/// The input format of a run: `-i`, else `--format`, else the extension of `--file`, else text.
pub fn input_format(stream: &StreamArgs, from_stream: bool) -> Format {
    if from_stream {
        stream
            .input
            .or(stream.format)
            .or_else(|| named(&stream.file).and_then(Format::of_path))
            .unwrap_or(Format::Text)
    } else {
        Format::Text
    }
}

/// The output format the command line names: `-o`, else `--format`, else the extension of `--out`.
pub fn output_format(stream: &StreamArgs) -> Option<Format> {
    stream
        .output
        .or(stream.format)
        .or_else(|| named(&stream.out).and_then(Format::of_path))
}

/// The output format of a run whose input is `input` and whose results are `outputs`: as named, else
/// the input's; a trajectory format only where the results are its poses (so that `rot diff` on a TUM
/// file writes text).
fn output_of(stream: &StreamArgs, input: Format, outputs: &[Item]) -> Format {
    output_format(stream).unwrap_or(match input.trajectory_form() {
        Some((form, scalar_last)) if outputs != [Item::of(form, scalar_last)] => Format::Text,
        _ => input,
    })
}

fn usage(message: impl Into<String>) -> Error {
    Error::Usage(message.into())
}

/// Whether `path` is a file name rather than `-` (standard input or output).
fn named(path: &Option<std::path::PathBuf>) -> Option<&Path> {
    path.as_deref().filter(|p| p.as_os_str() != "-")
}

impl Records {
    /// The records of `reader`, holding `item`, with results written by `writer`: how a library user
    /// (or a fuzz target) streams without the command line.
    pub fn new(reader: Reader, writer: Writer, item: Item, width: usize) -> Records {
        Records {
            source: Source::Stream(Box::new(reader)),
            writer,
            item,
            width,
            note: None,
        }
    }

    /// Labels the items of text output (`key=values`), as a report for people and scripts.
    pub fn labelled(mut self) -> Records {
        self.writer.label();
        self
    }

    /// Opens the input of records that hold `item`, and the writer of the results: the values of
    /// `outputs`, one after the other.
    pub fn open(
        stream: &StreamArgs,
        input: Input,
        item: Item,
        outputs: Vec<Item>,
        precision: Option<u8>,
    ) -> Result<Records, Error> {
        let file = named(&stream.file);
        let out = named(&stream.out);
        let format = input_format(stream, matches!(input, Input::Stream));
        let output = output_of(stream, format, &outputs);
        match input {
            Input::Stream => {}
            _ => {
                if stream.file.is_some() {
                    return Err(usage(match input {
                        Input::Values(_) => "give VALUES or --file, not both",
                        _ => "--file reads a stream, which needs - among the operands",
                    }));
                }
                if stream.input.is_some_and(|f| f != Format::Text) {
                    return Err(usage("-i/--input is for --file or standard input, not for values given as arguments"));
                }
            }
        };
        let tsv = [file, out]
            .iter()
            .flatten()
            .any(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("tsv")));
        let delimiter = stream.delimiter.unwrap_or(if tsv { b'\t' } else { b',' });
        check_options(stream, &item, &outputs, format, output)?;

        let source = match input {
            Input::Stream => {
                let (reader, what) = open_input(file)?;
                Source::Stream(Box::new(match format {
                    Format::Text => Reader::Text(TextReader::new(reader, &what)),
                    Format::Json => Reader::Json(JsonReader::new(reader, &what, &item)),
                    Format::Csv => {
                        let names: Vec<String>;
                        let columns = if stream.no_header {
                            Columns::Positional(item.len())
                        } else if stream.columns.is_empty() {
                            names = item.columns.iter().map(|s| s.to_string()).collect();
                            Columns::Named(&names)
                        } else {
                            Columns::Named(&stream.columns)
                        };
                        Reader::Csv(CsvReader::new(reader, &what, delimiter, columns)?)
                    }
                    Format::Tum | Format::Kitti | Format::Euroc => {
                        Reader::Trajectory(TrajectoryReader::new(reader, &what, format))
                    }
                }))
            }
            Input::Nothing => Source::Arguments(Vec::new()),
            Input::Values(values) => Source::Arguments(parse_arguments(values)?),
        };
        if let Source::Stream(reader) = &source {
            if let Reader::Csv(r) = reader.as_ref() {
                check_kept_columns(stream, r.names(), r.rotation(), &outputs)?;
            }
        }
        let sink: Box<dyn Write> = match out {
            Some(path) => Box::new(File::create(path).map_err(|source| Error::Read {
                what: format!("{} (to write the output)", path.display()),
                source,
            })?),
            None => Box::new(io::stdout().lock()),
        };
        let width = outputs.iter().map(Item::len).sum();
        let layout = Layout {
            items: outputs,
            keep_input: stream.keep_input,
            delimiter,
            header: !stream.no_header,
            labelled: false,
        };
        // CSV and JSON output keep a trajectory's timestamps as a column (key) of their own.
        let keeps_stamps = output.has_stamps() || matches!(output, Format::Csv | Format::Json);
        let csv_stamps = match &source {
            Source::Stream(reader) => match reader.as_ref() {
                Reader::Csv(r) => crate::io::trajectory::stamp_column(r.names()).is_some(),
                _ => false,
            },
            Source::Arguments(_) => false,
        };
        let note = if format.has_stamps() && !keeps_stamps {
            Some(format!(
                "the timestamps of the {} input are dropped: {} output has none",
                format.name(),
                output.name()
            ))
        } else if output.has_stamps()
            && !format.has_stamps()
            && !csv_stamps
            && format != Format::Json
        {
            // (JSON objects may each have a "timestamp"; those that have none are numbered.)
            Some(format!(
                "the input has no timestamps: the {} output numbers its poses 0, 1, 2, ... instead",
                output.name()
            ))
        } else {
            None
        };
        Ok(Records {
            source,
            writer: Writer::new(sink, output, layout, precision.map(usize::from)),
            item,
            width,
            note,
        })
    }
}

/// The values given as arguments, separate or comma-separated.
pub fn parse_arguments(args: &[String]) -> Result<Vec<Value>, Error> {
    args.iter()
        .flat_map(|arg| tokens(arg))
        .enumerate()
        .map(|(i, t)| {
            parse_value(t)
                .map_err(|e| Error::input(Location::Arguments, format!("value {}: {e}", i + 1)))
        })
        .collect()
}

fn open_input(file: Option<&Path>) -> Result<(Box<dyn Read>, String), Error> {
    match file {
        None => Ok((Box::new(io::stdin()), "standard input".to_string())),
        Some(path) => {
            let what = path.display().to_string();
            let f = File::open(path).map_err(|source| Error::Read {
                what: what.clone(),
                source,
            })?;
            Ok((Box::new(f), what))
        }
    }
}

/// The usage errors that can be told before anything is read.
fn check_options(
    stream: &StreamArgs,
    item: &Item,
    outputs: &[Item],
    input: Format,
    output: Format,
) -> Result<(), Error> {
    if input != Format::Csv && (!stream.columns.is_empty() || stream.no_header) {
        return Err(usage(
            "--columns and --no-header are for CSV input (-i csv)",
        ));
    }
    if !stream.columns.is_empty() {
        if stream.no_header {
            return Err(usage(
                "--columns names header columns, which --no-header says there are none of",
            ));
        }
        if stream.columns.len() != item.len() {
            return Err(usage(format!(
                "--columns names {} columns, but {} has {} values ({})",
                stream.columns.len(),
                item.label,
                item.len(),
                item.names.join(" ")
            )));
        }
    }
    if let Some((form, scalar_last)) = input.trajectory_form() {
        if *item != Item::of(form, scalar_last) {
            return Err(usage(format!(
                "{} files hold poses ({form}), not the {} this reads",
                input.name(),
                item.label
            )));
        }
    }
    if let Some((form, scalar_last)) = output.trajectory_form() {
        if outputs != [Item::of(form, scalar_last)] {
            let what: Vec<&str> = outputs.iter().map(|i| i.label).collect();
            return Err(usage(format!(
                "{} files hold poses ({form}); this writes {}",
                output.name(),
                what.join(", ")
            )));
        }
        if stream.on_error == OnError::Pass {
            return Err(usage(format!(
                "--on-error pass writes empty fields, which {} files cannot hold; use skip",
                output.name()
            )));
        }
    }
    if stream.no_header && output == Format::Json {
        return Err(usage(
            "JSON output needs names for the other columns; a CSV with --no-header has none",
        ));
    }
    let names: Vec<&str> = match output {
        Format::Json => outputs.iter().map(|i| i.key).collect(),
        Format::Csv => outputs
            .iter()
            .flat_map(|i| i.columns.iter().copied())
            .collect(),
        // Text and trajectories have no names to clash.
        Format::Text | Format::Tum | Format::Kitti | Format::Euroc => Vec::new(),
    };
    if let Some(dup) = duplicate(&names) {
        return Err(usage(format!(
            "two outputs would both be written as '{dup}'; write them in separate runs"
        )));
    }
    if stream.keep_input
        && input == Format::Json
        && output == Format::Json
        && names.contains(&item.key)
    {
        return Err(usage(format!(
            "--keep-input: the input's \"{}\" would stand twice; write another form, or drop --keep-input",
            item.key
        )));
    }
    Ok(())
}

/// Under `--keep-input`, the kept rotation columns must not share names with the new ones.
fn check_kept_columns(
    stream: &StreamArgs,
    header: &[String],
    rotation: &[usize],
    outputs: &[Item],
) -> Result<(), Error> {
    if !stream.keep_input {
        return Ok(());
    }
    let names: Vec<&str> = outputs
        .iter()
        .flat_map(|i| i.columns.iter().copied())
        .collect();
    match rotation.iter().filter_map(|&i| header.get(i)).find(|n| names.contains(&n.as_str())) {
        Some(name) => Err(usage(format!(
            "--keep-input: the column '{name}' would stand twice; write another form, or drop --keep-input"
        ))),
        None => Ok(()),
    }
}

fn duplicate<'a>(names: &[&'a str]) -> Option<&'a str> {
    names
        .iter()
        .enumerate()
        .find(|(i, n)| names[..*i].contains(n))
        .map(|(_, n)| *n)
}

/// Runs `compute` on every record and writes its results, `width` values that it puts in the slice it
/// is given. A bad record stops the run, or is skipped or passed, as `--on-error` says.
pub fn run(
    mut records: Records,
    on_error: OnError,
    diag: &mut Diagnostics,
    mut compute: impl FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    if let Some(note) = records.note.take() {
        diag.note(&note)?;
    }
    let mut results = vec![0.0; records.width];
    let result = each(&mut records, on_error, diag, &mut results, &mut compute);
    // Every result before a failure is written out before the failure is reported.
    let flushed = records.writer.flush().map_err(Error::Write);
    result.and(flushed)?;
    let bad = diag.record_errors();
    if bad > 0 && diag.strict() {
        return Err(Error::Input {
            at: Location::Arguments,
            kind: "bad input",
            message: format!("{bad} records were bad (an error under --strict)"),
        });
    }
    Ok(())
}

fn each(
    records: &mut Records,
    on_error: OnError,
    diag: &mut Diagnostics,
    results: &mut [f64],
    compute: &mut impl FnMut(&[Value], Location, &mut Diagnostics, &mut [f64]) -> Result<(), Error>,
) -> Result<(), Error> {
    let Records {
        source,
        writer,
        item,
        ..
    } = records;
    let reader = match source {
        Source::Arguments(values) => {
            writer.begin(None)?;
            compute(values, Location::Arguments, diag, results)?;
            writer.record(Fields::None, Some(results))?;
            return Ok(());
        }
        Source::Stream(reader) => reader.as_mut(),
    };
    writer.begin(Some(reader))?;
    let mut values = Vec::with_capacity(16);
    loop {
        if reader.would_wait() {
            writer.flush()?;
        }
        let Some(at) = reader.next_record()? else {
            return Ok(());
        };
        let outcome = writer
            .accept(reader.fields(), at)
            .and_then(|()| reader.values(item, &mut values).map_err(|e| e.at(at)))
            .and_then(|()| compute(&values, at, diag, results));
        match outcome {
            Ok(()) => writer.record(reader.fields(), Some(results))?,
            Err(e) if e.is_record_error() && on_error != OnError::Fail => {
                diag.record_error(&e);
                if on_error == OnError::Pass {
                    writer.record(reader.fields(), None)?;
                }
            }
            Err(e) => return Err(e),
        }
    }
}
