//! The CSV reader with each column option: arbitrary bytes read without panic, every record converts
//! and reads back, and a whole run writes the header and one row per record.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;
use rot::io::csv::{Columns, CsvReader};
use rot::io::{Format, Item, Reader};

fuzz_target!(|data: &[u8]| {
    let [a, b, c, d, rest @ ..] = data else {
        return;
    };
    let (from, to, options) = (common::form(*a), common::form(*b), common::options(*c));
    let delimiter = [b',', b';', b'\t', b'|'][*d as usize % 4];
    let item = Item::of(from, options.scalar_last);
    let names: Vec<String> = item.columns.iter().map(|s| s.to_string()).collect();
    let renamed: Vec<String> = (0..item.len()).map(|i| format!("c{i}")).collect();
    let columns = || match d / 4 % 3 {
        0 => Columns::Named(&names),
        1 => Columns::Named(&renamed),
        _ => Columns::Positional(item.len()),
    };
    let make = || {
        CsvReader::new(
            Box::new(std::io::Cursor::new(rest.to_vec())) as Box<dyn std::io::Read>,
            "fuzz",
            delimiter,
            columns(),
        )
        .map(Reader::Csv)
    };
    let Ok(reader) = make() else { return }; // no header, or no such column: an error, not a panic
    let records = common::check_records(reader, from, &options);
    let out = common::convert(make().unwrap(), from, to, &options, Format::Json)
        .expect("CSV streams cannot fail");
    let lines = out.iter().filter(|&&b| b == b'\n').count();
    assert_eq!(lines, records, "one JSON object per record");
});
