//! Faults: whatever bytes come in and whatever happens to the output, rot ends with a message and a
//! status, never a panic, a hang, a NaN or a silently dropped record. The proptest versions of the
//! fuzz targets (fuzz/) run here on arbitrary bytes and argument lists.

mod common;

use common::cli::{piped, rot, run, stderr, stdout};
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
        // The NUL is shown by its code: printed as it is, it would show as nothing ('10').
        .stderr(contains("line 2: value 1: '1\\u{0}0' is not a number"));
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
    .stderr(contains(
        "rot: error: writing /nonexistent/dir/x.csv: No such file or directory",
    ));
}

// ---------------------------------------------------------------- the fuzz properties, in cargo test

#[path = "../fuzz/fuzz_targets/common.rs"]
mod fuzz_common;

mod fuzz_like {
    use super::*;
    use fuzz_common::{check_records, convert, form, options};
    use rot::io::csv::CsvReader;
    use rot::io::json::JsonReader;
    use rot::io::text::TextReader;
    use rot::io::trajectory::TrajectoryReader;
    use rot::io::{Format, Reader};

    fn cursor(data: &[u8]) -> rot::io::RawInput {
        Box::new(std::io::Cursor::new(data.to_vec()))
    }

    fn lines(out: &[u8]) -> usize {
        out.iter().filter(|&&b| b == b'\n').count()
    }

    /// Bytes that look like rotation records more often than random ones.
    fn records() -> impl Strategy<Value = Vec<u8>> {
        prop::collection::vec(
            prop_oneof![
                Just(b"1 0 0 0\n".to_vec()),
                Just(b"0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5,0.5\n".to_vec()),
                Just(b"1 0 0\n".to_vec()),
                Just(b"90deg 0 0\n".to_vec()),
                Just(b"# c\n\n".to_vec()),
                Just(b"qw,qx,qy,qz\n".to_vec()),
                Just(b"{\"quat\":[1,0,0,0]}\n".to_vec()),
                Just(b"\"a,b\",\"\n".to_vec()),
                Just(b"1305031102.1 1 2 3 0 0 0 1\n".to_vec()),
                Just(b"1403636579758555392,1,2,3,1,0,0,0\n".to_vec()),
                Just(b"1 0 0 4 0 1 0 5 0 0 1 6\n".to_vec()),
                prop::collection::vec(any::<u8>(), 0..12),
            ],
            0..12,
        )
        .prop_map(|parts| parts.concat())
    }

    // The properties of the fuzz targets text, csv and json (fuzz/fuzz_targets/), on fewer inputs.
    proptest! {
        #![proptest_config(ProptestConfig::with_cases(1000))]

        #[test]
        fn text_records(a: u8, b: u8, c: u8, data in records()) {
            let (from, to, options) = (form(a), form(b), options(c));
            let make = || Reader::Text(TextReader::new(cursor(&data), "t", *from.item()));
            let records = check_records(make(), from, &options);
            let out = convert(make(), from, to, &options, Format::Text).unwrap();
            prop_assert_eq!(lines(&out), records);
        }

        #[test]
        fn csv_records(a: u8, b: u8, c: u8, positional: bool, data in records()) {
            let (from, to, options) = (form(a), form(b), options(c));
            let item = from.item();
            let make = || {
                let mut r = CsvReader::open(cursor(&data), "c", b',', !positional).ok()?;
                if positional {
                    r.read_first(item.len());
                } else {
                    r.read_columns(item.columns).ok()?;
                }
                Some(Reader::Csv(r))
            };
            if let Some(reader) = make() {
                let records = check_records(reader, from, &options);
                let out = convert(make().unwrap(), from, to, &options, Format::Text).unwrap();
                prop_assert_eq!(lines(&out), records);
            }
        }

        #[test]
        fn trajectory_records(a: u8, b: u8, data in records()) {
            let (format, from) = fuzz_common::trajectory(a);
            let options = options(0);
            let make = || Reader::Trajectory(TrajectoryReader::new(cursor(&data), "t", format));
            let records = check_records(make(), from, &options);
            let out = convert(make(), from, from, &options, Format::Text).unwrap();
            prop_assert_eq!(lines(&out), records);
            let (to_format, to) = fuzz_common::trajectory(b);
            prop_assert!(convert(make(), from, to, &options, to_format).is_some());
        }

        #[test]
        fn json_records(a: u8, b: u8, c: u8, data in records()) {
            let (from, to, options) = (form(a), form(b), options(c));
            let make = || {
                let mut r = JsonReader::open(cursor(&data), "j").ok()?;
                r.read_member(from.item().key, *from.item());
                Some(Reader::Json(r))
            };
            if let Some(reader) = make() {
                let records = check_records(reader, from, &options);
                if let Some(out) = convert(make().unwrap(), from, to, &options, Format::Json) {
                    prop_assert_eq!(lines(&out), records);
                }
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
