//! `-j N`: a stream converted on several threads gives the bytes, the messages and the exit status
//! of one thread, for every format, error policy and cut of the input into pieces (`--piece-bytes`
//! makes them small, so that records, quoted fields and JSON objects fall across the cuts).

mod common;

use common::cli::{rot, spawn};
use proptest::prelude::*;

/// What a run gave: its status, standard output and standard error.
type Ran = (Option<i32>, Vec<u8>, String);

fn ran(args: &[&str], input: &[u8]) -> Ran {
    let out = rot(args).write_stdin(input.to_vec()).output().unwrap();
    (
        out.status.code(),
        out.stdout,
        String::from_utf8(out.stderr).unwrap(),
    )
}

/// Runs `rot ARGS` on one thread, then on 2 to 4 with pieces of each of `pieces` bytes, and
/// asserts that every run gave what the first did; returns that.
fn same_on(pieces: &[usize], args: &[&str], input: &[u8]) -> Ran {
    let one = ran(&[args, &["-j1"]].concat(), input);
    for (k, piece) in pieces.iter().enumerate() {
        let threads = (2 + k % 3).to_string();
        let piece = piece.to_string();
        let many = ran(
            &[args, &["-j", &threads, "--piece-bytes", &piece]].concat(),
            input,
        );
        assert_eq!(
            one.0,
            many.0,
            "status, -j{threads} pieces of {piece}: {args:?} on {:?}\n{}",
            String::from_utf8_lossy(input),
            many.2
        );
        assert_eq!(
            String::from_utf8_lossy(&one.1),
            String::from_utf8_lossy(&many.1),
            "stdout, -j{threads} pieces of {piece}: {args:?}"
        );
        assert_eq!(
            one.2, many.2,
            "stderr, -j{threads} pieces of {piece}: {args:?}"
        );
    }
    one
}

/// As [`same_on`], with pieces of every size from 1 to 40 bytes and a few larger.
fn same(args: &[&str], input: &str) -> Ran {
    let pieces: Vec<usize> = (1..=40).chain([57, 100, 333, 4096]).collect();
    same_on(&pieces, args, input.as_bytes())
}

const H: &str = "0.7071067811865476";

/// CSV records: good ones, a bad number, a zero quaternion, a non-unit one (a warning).
fn csv_records(n: usize) -> String {
    let mut s = String::from("qw,qx,qy,qz\n");
    for i in 0..n {
        s += &match i % 7 {
            3 => "x,0,0,0\n".to_string(),
            5 => "0,0,0,0\n".to_string(),
            6 => "2,0,0,0\n".to_string(),
            _ => format!("{H},0,0,{H}\n"),
        };
    }
    s
}

#[test]
fn the_same_bytes_under_each_policy_with_bad_records_anywhere_in_a_piece() {
    let input = csv_records(40);
    for policy in ["fail", "skip", "pass"] {
        let (status, out, err) = same(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "ypr",
                "--on-error",
                policy,
            ],
            &input,
        );
        match policy {
            // Nothing after the failing record (the fourth) is written.
            "fail" => {
                assert_eq!(status, Some(1));
                assert_eq!(out.iter().filter(|&&b| b == b'\n').count(), 1 + 3);
                assert!(err.contains("line 5: column qw"), "{err}");
            }
            _ => {
                assert_eq!(status, Some(0));
                assert!(err.contains("line 7: the quaternion is zero"), "{err}");
                assert!(err.contains("line 40: column qw"), "{err}");
                let lines = out.iter().filter(|&&b| b == b'\n').count();
                assert_eq!(
                    lines,
                    if policy == "skip" {
                        1 + 40 - 11
                    } else {
                        1 + 40
                    }
                );
            }
        }
    }
    // Under --strict, the warnings are errors of their records, counted at the end.
    let (status, _, err) = same(
        &[
            "convert",
            "--strict",
            "--on-error",
            "skip",
            "--to",
            "rotvec",
        ],
        &input,
    );
    assert_eq!(status, Some(1));
    assert!(
        err.contains("records were bad (an error under --strict)"),
        "{err}"
    );
    // More than 20 bad records of a kind: the first 20 shown, the rest counted, as on one thread.
    let (_, _, err) = same(
        &["convert", "--on-error", "pass", "--to", "rotvec"],
        &csv_records(200),
    );
    assert!(
        err.contains("... and 9 more bad value errors (29 in all)"),
        "{err}"
    );
}

#[test]
fn quoted_line_breaks_cr_lf_and_a_missing_last_line_break() {
    let mut input = String::from("note,qw,qx,qy,qz\r\n");
    for i in 0..12 {
        input += &format!("\"line {i}\r\nand \"\"more\"\", here\",1,0,0,0\r\n");
        input += &format!("plain {i},{H},0,{H},0\r\n");
    }
    input += "\"last\nline\",1,0,0,0";
    same(&["convert", "--to", "ypr"], &input);
    same(
        &["convert", "--to", "ypr", "--keep-input", "-o", "json"],
        &input,
    );
    // A quoted field left open to the end of the input: the rest is that record, and bad.
    let (status, out, err) = same(
        &["convert", "--to", "ypr", "--on-error", "skip"],
        "qw,qx,qy,qz\n1,0,0,0\n\"1,0,0,0\n1,0,0,0\n",
    );
    assert_eq!(
        (status, &out[..]),
        (Some(0), &b"yaw,pitch,roll\n0,0,0\n"[..])
    );
    assert!(
        err.contains("line 3: a quoted field is not closed"),
        "{err}"
    );
}

#[test]
fn json_lines_pretty_objects_arrays_and_bad_values() {
    let mut lines = String::new();
    for i in 0..20 {
        lines += &format!("{{\"t\":{i},\"quat\":[{H},0,0,{H}]}}\n");
        if i % 5 == 2 {
            lines += "{\"quat\":[1,0,0,\n";
            lines += "{\"quat\": [1, 0,\n   0, 0], \"s\": \"a } b\"}\n";
        }
    }
    for policy in ["fail", "skip", "pass"] {
        same(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "ypr",
                "--on-error",
                policy,
            ],
            &lines,
        );
        same(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "ypr",
                "-o",
                "csv",
                "--on-error",
                policy,
            ],
            &lines,
        );
    }
    // One top-level array, pretty, then after it what is not read; and one left open.
    let array = format!(
        "[\n  {{\"quat\": [1, 0, 0, 0]}},\n  {{\"quat\": [{H}, 0, 0, {H}]}}\n,{{\"quat\":[0,1,0,0]}}\n]\nnot read\n"
    );
    same(&["convert", "--to", "rotvec"], &array);
    let (status, _, _) = same(
        &["convert", "--to", "rotvec"],
        "[{\"quat\":[1,0,0,0]},\n{\"quat\":[1,0,0,0]},\n{\"quat\":[1,0,0,0]}\n",
    );
    assert_eq!(status, Some(1));
}

#[test]
fn text_with_comments_blank_lines_and_records_over_lines() {
    let mut input = String::from("# numpy prints\n");
    for i in 0..10 {
        input += "[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]\n\n";
        input += &format!("# record {i}\n");
        input += "[[0. -1. 0.]\n [1. 0. 0.]\n [0. 0. 1.]]\n";
    }
    same(&["convert", "--from", "matrix", "--to", "quat"], &input);
    same(
        &["convert", "--from", "matrix", "--to", "quat", "-o", "json"],
        &input,
    );
}

#[test]
fn trajectories_with_timestamps_out_of_order_across_the_cuts() {
    let mut tum = String::from("# timestamp tx ty tz qx qy qz qw\n");
    for i in 0..30 {
        // Every fifth timestamp goes back in time.
        let t = if i % 5 == 4 { i - 3 } else { i };
        tum += &format!("{t}.5 {i} 0 0 0 0 0 1\n");
        if i % 9 == 0 {
            tum += "# a comment\n\n";
        }
    }
    let (_, _, err) = same(&["convert", "-i", "tum", "-o", "kitti"], &tum);
    assert!(err.contains("not after the one before it"), "{err}");
    same(&["convert", "-i", "tum", "-o", "euroc"], &tum);
    same(&["convert", "-i", "tum", "-o", "csv", "--to", "pose"], &tum);
    // KITTI has no timestamps: TUM written from it numbers the poses, as comments shift them.
    let mut kitti = String::new();
    for i in 0..25 {
        kitti += &format!("1 0 0 {i} 0 1 0 0 0 0 1 0\n");
        if i % 7 == 3 {
            kitti += "\n";
        }
        if i % 11 == 5 {
            kitti += "1 0 0\n";
        }
    }
    for policy in ["skip", "pass"] {
        same(
            &[
                "convert",
                "-i",
                "kitti",
                "-o",
                "tum",
                "-q",
                "--on-error",
                policy,
            ],
            &kitti,
        );
    }
    // JSON objects with and without timestamps, into TUM.
    let mut json = String::new();
    for i in 0..20 {
        match i % 3 {
            0 => json += &format!("{{\"tq\":[{i},0,0,1,0,0,0]}}\n"),
            _ => json += &format!("{{\"timestamp\":{i}.25,\"tq\":[{i},0,0,1,0,0,0]}}\n"),
        }
    }
    same(&["convert", "-o", "tum", "-q"], &json);
}

#[test]
fn a_byte_order_mark_and_a_header_below_comments() {
    let mut input = String::from("\u{feff}# exported\n\nqw,qx,qy,qz\n");
    for _ in 0..20 {
        input += "1,0,0,0\n\n";
    }
    same(&["convert", "--to", "rotvec"], &input);
}

#[test]
fn state_from_record_to_record_runs_on_one_thread_and_gives_the_same() {
    let mut input = String::from("qw,qx,qy,qz\n");
    for i in 0..60 {
        let s = if i % 2 == 0 { "" } else { "-" };
        input += &format!("{s}{H},0,0,{s}{H}\n");
    }
    let (_, out, _) = same(
        &["convert", "--to", "quat", "--quat-sign", "continuous"],
        &input,
    );
    let out = String::from_utf8(out).unwrap();
    assert!(
        out.lines().skip(1).all(|l| l == format!("{H},0,0,{H}")),
        "{out}"
    );
    same(&["convert", "--to", "ypr", "--euler-continuity"], &input);
}

#[test]
fn invert_and_compose_of_a_stream() {
    let input = csv_records(30);
    same(&["invert", "--on-error", "skip"], &input);
    same(
        &["compose", "rz:90deg", "-", "rx:10deg", "--on-error", "pass"],
        &input,
    );
}

#[test]
fn the_output_is_the_same_into_a_file() {
    let dir = common::cli::tempdir();
    let input = csv_records(50);
    let mut outs = Vec::new();
    for threads in ["1", "2"] {
        let path = dir.join(format!("out{threads}.csv"));
        let a = rot(&[
            "convert",
            "--to",
            "ypr",
            "-j",
            threads,
            "--piece-bytes",
            "64",
            "--on-error",
            "skip",
            "--out",
            path.to_str().unwrap(),
        ])
        .write_stdin(input.clone())
        .output()
        .unwrap();
        assert!(a.status.success());
        outs.push(std::fs::read(&path).unwrap());
    }
    assert_eq!(outs[0], outs[1]);
}

#[test]
fn a_full_device_ends_the_run_as_on_one_thread() {
    let input = format!("qw,qx,qy,qz\n{}", format!("{H},0,0,{H}\n").repeat(20_000));
    for threads in ["1", "2", "4"] {
        let out = std::process::Command::new(env!("CARGO_BIN_EXE_rot"))
            .args([
                "convert",
                "--to",
                "ypr",
                "-q",
                "--on-error",
                "skip",
                "-j",
                threads,
            ])
            .stdin(std::process::Stdio::piped())
            .stdout(std::fs::File::create("/dev/full").unwrap())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .and_then(|mut child| {
                use std::io::Write;
                // (The run may end before it has read everything.)
                let _ = child.stdin.take().unwrap().write_all(input.as_bytes());
                child.wait_with_output()
            })
            .unwrap();
        assert_eq!(out.status.code(), Some(1), "-j{threads}");
        assert_eq!(
            String::from_utf8_lossy(&out.stderr),
            "rot: error: writing the output: No space left on device (os error 28)\n",
            "-j{threads}"
        );
    }
}

#[test]
fn a_closed_pipe_ends_the_run_quietly() {
    use std::io::{BufRead, BufReader, Write};
    let input = format!("qw,qx,qy,qz\n{}", format!("{H},0,0,{H}\n").repeat(100_000));
    let mut child = spawn(&["convert", "--to", "ypr", "-q", "--on-error", "skip", "-j2"]);
    let mut stdin = child.stdin.take().unwrap();
    let feeder = std::thread::spawn(move || {
        let _ = stdin.write_all(input.as_bytes());
    });
    let mut first = String::new();
    BufReader::new(child.stdout.take().unwrap())
        .read_line(&mut first)
        .unwrap();
    assert_eq!(first, "yaw,pitch,roll\n");
    // (The output is dropped here: the pipe is closed.)
    let out = child.wait_with_output().unwrap();
    feeder.join().unwrap();
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(String::from_utf8_lossy(&out.stderr), "");
}

#[test]
fn results_stream_as_input_arrives_on_several_threads() {
    // The producer writes a record and a part of the next, and waits for the first result.
    use std::io::{BufRead, BufReader, Write};
    let mut child = spawn(&["convert", "--to", "rotvec", "-j2"]);
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    let mut line = String::new();
    stdin.write_all(b"qw,qx,qy,qz\n1,0,0,0\n1,0").unwrap();
    stdin.flush().unwrap();
    for expected in ["rx,ry,rz\n", "0,0,0\n"] {
        line.clear();
        stdout.read_line(&mut line).unwrap();
        assert_eq!(line, expected);
    }
    // A record after the threads have started, then a bad one: the error ends the run at once.
    stdin.write_all(b",0,0\n1,0,0,0\n").unwrap();
    stdin.flush().unwrap();
    for _ in 0..2 {
        line.clear();
        stdout.read_line(&mut line).unwrap();
        assert_eq!(line, "0,0,0\n");
    }
    stdin.write_all(b"x,0,0,0\n").unwrap();
    stdin.flush().unwrap();
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(1));
    drop(stdin);
}

#[test]
fn a_run_ended_by_a_bad_record_does_not_wait_for_more_input() {
    // A read that fills a whole piece from a pipe does not mean the next will not wait: the run
    // ends at the bad record while the producer still holds the pipe open.
    use std::io::{BufRead, BufReader, Write};
    let mut child = spawn(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "rotvec",
        "-j2",
        "--piece-bytes",
        "65536",
    ]);
    let mut stdin = child.stdin.take().unwrap();
    let mut stdout = BufReader::new(child.stdout.take().unwrap());
    stdin.write_all(b"1 0 0 0\n").unwrap();
    let mut line = String::new();
    stdout.read_line(&mut line).unwrap();
    assert_eq!(line, "0 0 0\n");
    let mut chunk = b"1 0 0 0\n".repeat(65536 / 8 - 1);
    chunk.extend_from_slice(b"1 2 x 4\n");
    stdin.write_all(&chunk).unwrap();
    stdin.flush().unwrap();
    // (Were the run to wait for more input, this would wait for ever: stdin is still open.)
    let status = child.wait().unwrap();
    assert_eq!(status.code(), Some(1));
    drop(stdin);
}

/// A line of a random CSV stream of quaternions, with a pass-through column.
fn csv_line() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => Just(format!("a,{H},0,0,{H}")),
        1 => Just("\"quoted, with \"\"quotes\"\"\nover a line\",1,0,0,0".to_string()),
        1 => Just("b,2,0,0,0".to_string()),
        1 => Just("c,0,0,0,0".to_string()),
        1 => Just("d,1,x,0,0".to_string()),
        1 => Just("e,1,0".to_string()),
        1 => Just("".to_string()),
        1 => Just("f,nan,0,0,0".to_string()),
        1 => Just(format!("g,{H},{H},0,0")),
    ]
}

/// A line of a random JSON Lines stream.
fn json_line() -> impl Strategy<Value = String> {
    prop_oneof![
        6 => Just(format!("{{\"quat\":[{H},0,0,{H}],\"t\":\"x\"}}")),
        1 => Just("{\"quat\": [1, 0,\n 0, 0]}".to_string()),
        1 => Just("{\"quat\":[1,0,".to_string()),
        1 => Just("{\"quat\":[2,0,0,0]}".to_string()),
        1 => Just("{\"other\":[1,0,0,0]}".to_string()),
        1 => Just("[1,2]".to_string()),
        1 => Just("   ".to_string()),
    ]
}

/// A line of a random TUM trajectory, `i` its place.
fn tum_line() -> impl Strategy<Value = (u8, u8)> {
    (0u8..10, 0u8..100)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// CSV, JSON and TUM streams of random records, written in each format, under each policy.
    #[test]
    fn random_streams_give_the_same_on_several_threads(
        format in 0usize..3,
        csv in prop::collection::vec(csv_line(), 1..40),
        json in prop::collection::vec(json_line(), 1..40),
        tum in prop::collection::vec(tum_line(), 1..40),
        out in 0usize..4,
        policy in 0usize..3,
        strict in any::<bool>(),
        crlf in any::<bool>(),
        last_break in any::<bool>(),
        pieces in prop::collection::vec(1usize..300, 3),
    ) {
        let newline = if crlf && format == 0 { "\r\n" } else { "\n" };
        let mut input = match format {
            0 => format!("note,qw,qx,qy,qz{newline}") + &csv.join(newline),
            1 => json.join(newline),
            _ => tum
                .iter()
                .map(|&(kind, t)| match kind {
                    0 => "# comment".to_string(),
                    1 => format!("{t} 0 0"),
                    _ => format!("{t}.5 1 2 3 0 0 0 1"),
                })
                .collect::<Vec<_>>()
                .join(newline),
        };
        if last_break {
            input += newline;
        }
        let to = match format {
            2 => "tq",
            _ => "ypr",
        };
        let output = ["text", "csv", "json", "tum"][out];
        let output = if output == "tum" && format != 2 { "csv" } else { output };
        let policy = ["fail", "skip", "pass"][policy];
        let mut args = vec!["convert", "--to", to, "-o", output, "--on-error", policy];
        if strict {
            args.push("--strict");
        }
        if format == 2 && output == "tum" {
            args.truncate(1);
            args.extend(["-i", "tum", "-o", "tum", "--on-error", policy]);
        }
        same_on(&pieces, &args, input.as_bytes());
    }
}
