//! Faults: whatever bytes come in and whatever happens to the output, rot ends with a message and a
//! status, never a panic, a hang, a NaN or a silently dropped record. The proptest versions of the
//! fuzz targets (fuzz/) run here on arbitrary bytes and argument lists.

mod common;

use common::cli::{piped, rot, run, stderr, stdout};
use predicates::prelude::*;
use predicates::str::contains;
use proptest::prelude::*;
use std::process::{Command, Stdio};

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_rot"))
}

#[test]
fn nul_bytes_are_bad_values() {
    let mut cmd = rot(&["convert", "--from", "quat", "--to", "quat"]);
    cmd.write_stdin(b"1 0 0 0\n1\x000 0 0\n\x00\n".to_vec());
    cmd.assert()
        .code(1)
        .stdout("1 0 0 0\n")
        .stderr(contains("line 2: value 1: '1\u{0}0' is not a number"));
    let mut cmd = rot(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "quat",
        "-i",
        "csv",
        "--on-error",
        "pass",
    ]);
    cmd.write_stdin(b"qw,qx,qy,qz\n\x00,0,0,0\n".to_vec());
    cmd.assert().success().stdout("qw,qx,qy,qz\n,,,\n");
}

#[test]
fn a_100_mb_line_is_one_bad_record() {
    let mut input = vec![b'1'; 100 << 20];
    input.extend_from_slice(b"\n1 0 0 0\n");
    let out = {
        let mut cmd = rot(&[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--on-error",
            "skip",
        ]);
        cmd.write_stdin(input);
        cmd.assert().success()
    };
    assert_eq!(stdout(&out), "1 0 0 0\n");
    // The message quotes the first 40 digits, not the 100 MB.
    let err = stderr(&out);
    assert!(
        err.contains(&format!(
            "line 1: value 1: '{}…' is out of range",
            "1".repeat(40)
        )),
        "{}",
        &err[..200.min(err.len())]
    );
    assert!(err.len() < 1000);
}

#[test]
fn a_million_columns() {
    let mut header: String = (0..1_000_000).map(|i| format!("c{i},")).collect();
    header.push_str("qw,qx,qy,qz\n");
    let row: String = "7,".repeat(1_000_000) + "1,0,0,0\n";
    let a = piped(
        &["convert", "-i", "csv", "--from", "quat", "--to", "rotvec"],
        &(header + &row),
    )
    .success();
    let out = stdout(&a);
    assert!(out.ends_with(",7,0,0,0\n"), "{}", &out[out.len() - 40..]);
    assert_eq!(out.lines().count(), 2);
    // A million values on a text line: the wrong count, said once.
    let line = "1 ".repeat(1_000_000) + "\n";
    piped(&["convert", "--from", "quat", "--to", "quat"], &line)
        .code(1)
        .stderr(contains("quat takes 4 values (w x y z), got 1000000"));
}

#[test]
fn odd_numbers() {
    let q = |v: &str| {
        run(&[
            "convert", "--from", "quat", "--to", "quat", "1", v, "0", "0",
        ])
    };
    q("1e309")
        .code(1)
        .stderr(contains("'1e309' is out of range"));
    q("0x10").code(1).stderr(contains("'0x10' is not a number"));
    q("1_000")
        .code(1)
        .stderr(contains("'1_000' is not a number"));
    q("١٢٣").code(1).stderr(contains("'١٢٣' is not a number"));
    // Subnormal and negative zero are numbers like any other.
    q("1e-320").success().stdout("1 1e-320 0 0\n");
    q("-0").success().stdout("1 0 0 0\n");
    run(&[
        "convert", "--from", "quat", "--to", "quat", "0", "0", "0", "1e-320",
    ])
    .success()
    .stdout("0 0 0 1\n");
    run(&[
        "convert",
        "--from",
        "matrix",
        "--to",
        "quat",
        "1e-320,0,0",
        "0,1e-320,0",
        "0,0,1e-320",
    ])
    .success()
    .stdout("1 0 0 0\n")
    .stderr(contains("not orthogonal"));
    run(&[
        "convert", "--from", "rotvec", "--to", "rotvec", "1e308", "1e308", "0",
    ])
    .success();
}

#[test]
fn closed_stdin_is_an_empty_input() {
    let out = bin()
        .args(["convert", "--from", "quat", "--to", "quat"])
        .stdin(Stdio::null())
        .output()
        .unwrap();
    assert!(out.status.success() && out.stdout.is_empty());
    // A closed descriptor (not /dev/null) too.
    let out = Command::new("bash")
        .arg("-c")
        .arg(format!(
            "'{}' convert --from quat --to quat <&-",
            env!("CARGO_BIN_EXE_rot")
        ))
        .output()
        .unwrap();
    assert!(out.status.code().is_some_and(|c| c <= 1), "{out:?}");
    assert!(!String::from_utf8_lossy(&out.stderr).contains("panicked"));
}

#[test]
fn output_errors_end_with_a_message() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        return;
    };
    // A stream to a full device: the first write that reaches it fails.
    let mut child = bin()
        .args(["convert", "--from", "quat", "--to", "matrix"])
        .stdin(Stdio::piped())
        .stdout(full)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    {
        use std::io::Write;
        let mut stdin = child.stdin.take().unwrap();
        let _ = stdin.write_all("1 0 0 0\n".repeat(100_000).as_bytes());
    }
    let out = child.wait_with_output().unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr)
        .starts_with("rot: error: writing the output: No space left"));
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "quat",
        "--out",
        "/nonexistent/dir/x.csv",
        "1",
        "0",
        "0",
        "0",
    ])
    .code(1)
    .stderr(contains("/nonexistent/dir/x.csv (to write the output)"));
}

// ---------------------------------------------------------------- the fuzz properties, in cargo test

mod fuzz_like {
    use super::*;
    use rot::cli::OnError;
    use rot::cmd::stream::{run, Records};
    use rot::diag::Diagnostics;
    use rot::form::{Form, FormOptions};
    use rot::io::csv::{Columns, CsvReader};
    use rot::io::json::JsonReader;
    use rot::io::text::TextReader;
    use rot::io::{Format, Item, Layout, Reader, Writer};
    use std::cell::RefCell;
    use std::io::Write;
    use std::rc::Rc;

    #[derive(Clone, Default)]
    struct Shared(Rc<RefCell<Vec<u8>>>);

    impl Write for Shared {
        fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
            self.0.borrow_mut().extend_from_slice(buf);
            Ok(buf.len())
        }
        fn flush(&mut self) -> std::io::Result<()> {
            Ok(())
        }
    }

    /// A whole conversion with --on-error pass; the output and the number of records read.
    fn convert(
        reader: Reader,
        records_of: Reader,
        from: Form,
        to: Form,
        format: Format,
    ) -> Option<(Vec<u8>, usize)> {
        let out = Shared::default();
        let layout = Layout {
            items: vec![Item::of(to, false)],
            keep_input: false,
            delimiter: b',',
            header: true,
            labelled: false,
        };
        let writer = Writer::new(Box::new(out.clone()), format, layout, None);
        let records = Records::new(reader, writer, Item::of(from, false), to.value_count());
        let options = FormOptions::default();
        let mut diag = Diagnostics::new(true, false);
        let result = run(
            records,
            OnError::Pass,
            &mut diag,
            |values, at, _, results| {
                let (rotation, _) = from
                    .read(values, &options)
                    .map_err(|e| rot::diag::Error::input(at, e))?;
                to.write(&rotation, &options, results);
                Ok(())
            },
        );
        let mut count = 0;
        let mut reader = records_of;
        while let Ok(Some(_)) = reader.next_record() {
            count += 1;
        }
        let text = out.0.borrow().clone();
        result.ok().map(|()| (text, count))
    }

    fn text(data: &[u8]) -> Reader {
        Reader::Text(TextReader::new(
            Box::new(std::io::Cursor::new(data.to_vec())),
            "t",
        ))
    }

    fn lines(out: &[u8]) -> usize {
        out.iter().filter(|&&b| b == b'\n').count()
    }

    /// Bytes that look like rotation records more often than random ones.
    fn records() -> impl Strategy<Value = Vec<u8>> {
        prop::collection::vec(
            prop_oneof![
                Just(b"1 0 0 0\n".to_vec()),
                Just(b"0.5,0.5,0.5,0.5\n".to_vec()),
                Just(b"1 0 0\n".to_vec()),
                Just(b"# c\n\n".to_vec()),
                Just(b"qw,qx,qy,qz\n".to_vec()),
                Just(b"{\"quat\":[1,0,0,0]}\n".to_vec()),
                Just(b"\"a,b\",\"\n".to_vec()),
                prop::collection::vec(any::<u8>(), 0..12),
            ],
            0..12,
        )
        .prop_map(|parts| parts.concat())
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(2000))]

        #[test]
        fn any_bytes_as_text_keep_every_record(data in records()) {
            let (out, count) = convert(text(&data), text(&data), Form::Quat, Form::Matrix, Format::Text).unwrap();
            prop_assert_eq!(lines(&out), count);
            prop_assert!(!String::from_utf8_lossy(&out).contains("NaN"));
        }

        #[test]
        fn any_bytes_as_csv_keep_every_record(data in records(), positional: bool) {
            let item = Item::of(Form::Quat, false);
            let names: Vec<String> = item.columns.iter().map(|s| s.to_string()).collect();
            let make = || {
                let columns = if positional { Columns::Positional(4) } else { Columns::Named(&names) };
                CsvReader::new(Box::new(std::io::Cursor::new(data.clone())) as Box<dyn std::io::Read>, "c", b',', columns).map(Reader::Csv)
            };
            if let (Ok(a), Ok(b)) = (make(), make()) {
                let (out, count) = convert(a, b, Form::Quat, Form::Rotvec, Format::Text).unwrap();
                prop_assert_eq!(lines(&out), count);
            }
        }

        #[test]
        fn any_bytes_as_json_keep_every_record(data in records()) {
            let item = Item::of(Form::Quat, false);
            let make = || Reader::Json(JsonReader::new(Box::new(std::io::Cursor::new(data.clone())), "j", &item));
            if let Some((out, count)) = convert(make(), make(), Form::Quat, Form::Quat, Format::Json) {
                prop_assert_eq!(lines(&out), count);
            }
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(300))]

        /// Arbitrary argument lists: a status of 0, 1 or 2 and a message, never a panic.
        #[test]
        fn any_arguments(args in prop::collection::vec(
            prop_oneof![
                prop::sample::select(vec![
                    "convert", "compose", "invert", "apply", "check", "diff", "hat", "--from", "--to", "quat",
                    "matrix", "ZYX", "xyz", "all", "quat-left", "-d", "--seq", "--precision", "40", "-", "rz:90deg",
                    "inv:quat:1,0,0,0", "--tolerance", "1e-9", "--strict", "-o", "json", "csv", "--max", "1",
                ]).prop_map(String::from),
                "[-0-9.,a-z:]{0,12}",
            ],
            0..8,
        )) {
            let out = bin().args(&args).stdin(Stdio::null()).output().unwrap();
            let code = out.status.code();
            let stderr = String::from_utf8_lossy(&out.stderr);
            prop_assert!(matches!(code, Some(0..=2)), "{args:?}: {code:?} {stderr}");
            prop_assert!(!stderr.contains("panicked"), "{args:?}: {stderr}");
            prop_assert!(!String::from_utf8_lossy(&out.stdout).contains("NaN"), "{args:?}");
        }
    }
}
