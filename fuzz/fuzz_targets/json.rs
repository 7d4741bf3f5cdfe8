//! The JSON Lines reader: arbitrary bytes read without panic, every object converts and reads back,
//! and a whole run writes one record per object.
#![no_main]

#[path = "common.rs"]
mod common;

use libfuzzer_sys::fuzz_target;
use rot::io::json::JsonReader;
use rot::io::{Format, Item, Reader};

fuzz_target!(|data: &[u8]| {
    let [a, b, c, rest @ ..] = data else { return };
    let (from, to, options) = (common::form(*a), common::form(*b), common::options(*c));
    let item = Item::of(from, options.scalar_last);
    let make = || {
        Reader::Json(JsonReader::new(
            Box::new(std::io::Cursor::new(rest.to_vec())),
            "fuzz",
            &item,
        ))
    };
    let records = common::check_records(make(), from, &options);
    // An unclosed top-level array ends the stream with an error; every record before it was written.
    if let Some(out) = common::convert(make(), from, to, &options, Format::Csv) {
        let lines = out.iter().filter(|&&b| b == b'\n').count();
        let header = usize::from(lines > records);
        assert_eq!(lines - header, records, "one row per object");
    }
});
