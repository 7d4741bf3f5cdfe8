//! A run on several threads gives what one gives: the same bytes, the same messages (warnings,
//! bad records, summaries) and the same end, for arbitrary bytes in each stream format, each error
//! policy, `--strict`, 2 to 4 threads and pieces of 1 to 512 bytes.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;
use rot::cli::OnError;
use rot::diag::{Diagnostics, Error, Location};
use rot::form::Form;
use rot::io::csv::CsvReader;
use rot::io::json::JsonReader;
use rot::io::text::TextReader;
use rot::io::trajectory::TrajectoryReader;
use rot::io::{Format, RawInput, Reader};
use rot::parallel::{self, Threads};
use rot::stream::{self, Run};
use rot::value::Value;

/// A reader of `bytes` in the format `kind` picks, of `from` (a trajectory's own form).
fn reader(kind: u8, from: Form, bytes: &[u8]) -> Option<(Reader, Form)> {
    let input: RawInput = Box::new(std::io::Cursor::new(bytes.to_vec()));
    Some(match kind % 4 {
        0 => {
            let mut r = CsvReader::open(input, "fuzz", b',', true).ok()?;
            r.read_columns(from.item().columns).ok()?;
            (Reader::Csv(r), from)
        }
        1 => {
            let mut r = JsonReader::open(input, "fuzz").ok()?;
            r.read_member(from.item().key, *from.item());
            (Reader::Json(r), from)
        }
        2 => (
            Reader::Text(TextReader::new(input, "fuzz", *from.item())),
            from,
        ),
        _ => {
            let (format, form) = common::trajectory(kind / 4);
            (
                Reader::Trajectory(TrajectoryReader::new(input, "fuzz", format)),
                form,
            )
        }
    })
}

/// What a run gave: its bytes, its messages and its end.
fn run(
    (mut input, from): (Reader, Form),
    to: Form,
    format: Format,
    policy: OnError,
    strict: bool,
    threads: Option<Threads>,
) -> (Vec<u8>, Vec<String>, String) {
    let out = common::Shared::default();
    let mut writer = common::writer(to, format, &input, &out);
    let mut diag = Diagnostics::capturing(false, strict);
    let options = common::options(0);
    let make = || {
        move |values: &[Value], at: Location, diag: &mut Diagnostics, results: &mut [f64]| {
            let read = from
                .read(values, &options)
                .map_err(|e| Error::record(at, e.kind(), e))?;
            diag.warn_if(at, read.warning)?;
            let warning = to
                .write(&read.pose, read.error, &options, results)
                .map_err(|e| Error::record(at, e.kind(), e))?;
            diag.warn_if(at, warning)
        }
    };
    let width = to.value_count();
    let result = {
        let mut run = Run::new(&mut diag, policy);
        match threads {
            None => stream::map(&mut run, &mut input, &mut writer, width, make()),
            Some(t) => parallel::map(&mut run, &mut input, &mut writer, width, t, make),
        }
    };
    diag.finish();
    let end = match result {
        Ok(()) => "ok".to_string(),
        Err(e) => e.to_string(),
    };
    let bytes = out.0.lock().expect("not poisoned").clone();
    (bytes, diag.captured().to_vec(), end)
}

fuzz_target!(|data: &[u8]| {
    let [kind, a, b, c, d, rest @ ..] = data else {
        return;
    };
    let Some(first) = reader(*kind, common::form(*a), rest) else {
        return; // no such column: an error, not a panic
    };
    let from = first.1;
    // A trajectory's poses are written as TUM (timestamps passed on, or numbered), or any form in
    // text, CSV or JSON.
    let (format, to) = match (kind % 4, c % 4) {
        (3, 3) => (Format::Tum, from),
        _ => (
            [Format::Text, Format::Csv, Format::Json][*c as usize % 3],
            common::form(*b),
        ),
    };
    let policy = [OnError::Fail, OnError::Skip, OnError::Pass][*d as usize % 3];
    let strict = d & 4 == 4;
    let threads = Threads::new(2 + (*d as usize >> 3) % 3, Some(1 + (*c as usize >> 2) * 2));
    let one = run(first, to, format, policy, strict, None);
    let second = reader(*kind, common::form(*a), rest).expect("read once");
    let many = run(second, to, format, policy, strict, Some(threads));
    assert_eq!(one.2, many.2, "the end, {threads:?}");
    assert_eq!(one.1, many.1, "the messages, {threads:?}");
    assert_eq!(
        String::from_utf8_lossy(&one.0),
        String::from_utf8_lossy(&many.0),
        "the bytes, {threads:?}"
    );
});
