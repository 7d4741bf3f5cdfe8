//! The CSV reader with each column option: arbitrary bytes read without panic, every record converts
//! and reads back, and a whole run writes the header and one row per record.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;
use rot::io::csv::CsvReader;
use rot::io::{Format, Reader};

fuzz_target!(|data: &[u8]| {
    let [a, b, c, d, rest @ ..] = data else {
        return;
    };
    let (from, to, options) = (common::form(*a), common::form(*b), common::options(*c));
    let delimiter = [b',', b';', b'\t', b'|'][*d as usize % 4];
    let item = from.item();
    let renamed: Vec<String> = (0..item.len()).map(|i| format!("c{i}")).collect();
    let renamed: Vec<&str> = renamed.iter().map(String::as_str).collect();
    let columns = d / 4 % 3;
    let make = || {
        let input = Box::new(std::io::Cursor::new(rest.to_vec())) as rot::io::RawInput;
        let mut r = CsvReader::open(input, "fuzz", delimiter, columns != 2).ok()?;
        match columns {
            0 => r.read_columns(item.columns).ok()?,
            1 => r.read_columns(&renamed).ok()?,
            _ => r.read_first(item.len()),
        }
        Some(Reader::Csv(r))
    };
    let Some(reader) = make() else { return }; // no such column: an error, not a panic
    let records = common::check_records(reader, from, &options);
    let out = common::convert(make().unwrap(), from, to, &options, Format::Json)
        .expect("CSV streams cannot fail");
    let lines = out.iter().filter(|&&b| b == b'\n').count();
    assert_eq!(lines, records, "one JSON object per record");
});
