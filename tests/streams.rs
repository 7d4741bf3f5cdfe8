//! Streams through the real binary: text, CSV and JSON Lines in and out, pass-through, columns,
//! error policies with their exact record counts, quaternion sign policies, malformed input.

mod common;

use common::cli::{piped, rot, run, stderr, stdout, tempdir};
use predicates::prelude::*;
use predicates::str::contains;
use std::fs;

const H: &str = "0.7071067811865476";

fn convert(input: &str, args: &[&str]) -> String {
    let mut all = vec!["convert"];
    all.extend_from_slice(args);
    let a = piped(&all, input).success().stderr("");
    stdout(&a)
}

// ---------------------------------------------------------------- every format in and out

#[test]
fn every_format_to_every_format() {
    let text = format!("1 0 0 0\n{H} 0 0 {H}\n");
    let csv = format!("qw,qx,qy,qz\n1,0,0,0\n{H},0,0,{H}\n");
    let json = format!("{{\"quat\":[1,0,0,0]}}\n{{\"quat\":[{H},0,0,{H}]}}\n");
    let out_text = "0 0 0\n1.5707963267948966 0 0\n";
    let out_csv = "yaw,pitch,roll\n0,0,0\n1.5707963267948966,0,0\n";
    let out_json = "{\"ypr\":[0,0,0]}\n{\"ypr\":[1.5707963267948966,0,0]}\n";
    for (input, format) in [(&text, "text"), (&csv, "csv"), (&json, "json")] {
        for (expected, out) in [(out_text, "text"), (out_csv, "csv"), (out_json, "json")] {
            let got = convert(
                input,
                &["--from", "quat", "--to", "ypr", "-i", format, "-o", out],
            );
            assert_eq!(got, expected, "{format} -> {out}");
        }
    }
    // The output format defaults to the input's.
    assert_eq!(
        convert(&csv, &["--from", "quat", "--to", "ypr", "-i", "csv"]),
        out_csv
    );
    assert_eq!(
        convert(&json, &["--from", "quat", "--to", "ypr", "-i", "json"]),
        out_json
    );
}

#[test]
fn every_form_as_csv_columns_and_json_keys() {
    let input = "1 0 0 0\n";
    assert_eq!(
        convert(input, &["--from", "quat", "--to", "matrix,quat,axis-angle,rotvec,ypr,ZXZ", "-o", "csv", "-q"]),
        "r11,r12,r13,r21,r22,r23,r31,r32,r33,qw,qx,qy,qz,ax,ay,az,angle,rx,ry,rz,yaw,pitch,roll,euler_ZXZ_1,euler_ZXZ_2,euler_ZXZ_3\n\
         1,0,0,0,1,0,0,0,1,1,0,0,0,1,0,0,0,0,0,0,0,0,0,0,0,0\n"
    );
    assert_eq!(
        convert(input, &["--from", "quat", "--to", "matrix,axis-angle,rotvec", "-o", "json"]),
        "{\"matrix\":[[1,0,0],[0,1,0],[0,0,1]],\"axis_angle\":{\"axis\":[1,0,0],\"angle\":0},\"rotvec\":[0,0,0]}\n"
    );
    assert_eq!(
        convert(
            "0 0 0 1\n",
            &[
                "--from",
                "quat",
                "--to",
                "quat",
                "--scalar-last",
                "-o",
                "csv"
            ]
        ),
        "qx,qy,qz,qw\n0,0,0,1\n"
    );
    // Each form read back from its own CSV and JSON.
    for to in ["matrix", "quat", "axis-angle", "rotvec", "ypr", "ZXZ"] {
        for format in ["csv", "json"] {
            let written = convert(
                &format!("{H} 0 0 {H}\n"),
                &["--from", "quat", "--to", to, "-o", format, "-q"],
            );
            let back = convert(
                &written,
                &["--from", to, "--to", "quat", "-i", format, "-o", "text"],
            );
            let q: Vec<f64> = back
                .split_whitespace()
                .map(|v| v.parse().unwrap())
                .collect();
            assert!(
                (q[0] - q[3]).abs() < 1e-15 && q[1] == 0.0 && q[2] == 0.0,
                "{to} {format}: {back}"
            );
        }
    }
}

#[test]
fn values_on_the_command_line_can_be_written_as_csv_and_json() {
    run(&[
        "convert", "--from", "quat", "--to", "ypr", "-o", "csv", "1", "0", "0", "0",
    ])
    .success()
    .stdout("yaw,pitch,roll\n0,0,0\n");
    run(&[
        "convert", "--from", "quat", "--to", "ypr", "-o", "json", "1,0,0,0",
    ])
    .success()
    .stdout("{\"ypr\":[0,0,0]}\n");
}

// ---------------------------------------------------------------- CSV pass-through

#[test]
fn csv_other_columns_pass_through_byte_for_byte() {
    let input = "id,\"label, quoted\",qw,note,qx,qy,qz,t\n\
                 7,\"a, b\",1,\"say \"\"hi\"\"\",0,0,0,  12.50\n\
                 8,\"multi\nline\",0,,1,0,0,\"\"\n";
    let out = convert(input, &["--from", "quat", "--to", "ypr", "-i", "csv", "-d"]);
    assert_eq!(
        out,
        "id,\"label, quoted\",yaw,pitch,roll,note,t\n\
         7,\"a, b\",0,0,0,\"say \"\"hi\"\"\",  12.50\n\
         8,\"multi\nline\",0,0,180,,\"\"\n"
    );
}

#[test]
fn csv_keep_input_adds_the_new_columns_after_the_rotation() {
    let input = "t,qw,qx,qy,qz,x\n1,1,0,0,0,a\n";
    assert_eq!(
        convert(
            input,
            &[
                "--from",
                "quat",
                "--to",
                "ypr,rotvec",
                "-i",
                "csv",
                "--keep-input"
            ]
        ),
        "t,qw,qx,qy,qz,yaw,pitch,roll,rx,ry,rz,x\n1,1,0,0,0,0,0,0,0,0,0,a\n"
    );
    piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "-i",
            "csv",
            "--keep-input",
        ],
        "qw,qx,qy,qz\n",
    )
    .code(2)
    .stderr(contains("'qw' would stand twice"));
}

#[test]
fn csv_crlf_line_ends_survive() {
    let input = "qw,qx,qy,qz,name\r\n1,0,0,0,\"x\r\ny\"\r\n";
    assert_eq!(
        convert(input, &["--from", "quat", "--to", "rotvec", "-i", "csv"]),
        "rx,ry,rz,name\r\n0,0,0,\"x\r\ny\"\r\n"
    );
}

#[test]
fn csv_columns_picks_other_names_in_value_order() {
    // w is one ulp over z: the yaw is 90° − 9.0e-15°, which rounds to the double below 90.
    let input = "time,x,y,z,w\n5,0,0,0.7071067811865475,0.7071067811865476\n";
    assert_eq!(
        convert(
            input,
            &[
                "--from",
                "quat",
                "--to",
                "ypr",
                "-i",
                "csv",
                "-d",
                "--columns",
                "w,x,y,z"
            ]
        ),
        "time,yaw,pitch,roll\n5,89.99999999999999,0,0\n"
    );
    // --scalar-last reads the default names qx,qy,qz,qw; the order of columns never matters.
    let input = "qz,qw,qy,qx\n0,1,0,0\n";
    assert_eq!(
        convert(
            input,
            &[
                "--from",
                "quat",
                "--to",
                "ypr",
                "-i",
                "csv",
                "--scalar-last"
            ]
        ),
        "yaw,pitch,roll\n0,0,0\n"
    );
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "-i",
        "csv",
        "--columns",
        "a,b",
    ])
    .code(2)
    .stderr(contains("--columns names 2 columns, but quat has 4 values"));
}

#[test]
fn csv_no_header_takes_the_first_fields() {
    assert_eq!(
        convert(
            "1,0,0,0,extra\n0,0,0,1,more\n",
            &[
                "--from",
                "quat",
                "--to",
                "ypr",
                "-i",
                "csv",
                "--no-header",
                "-d"
            ]
        ),
        "0,0,0,extra\n180,0,0,more\n"
    );
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "-i",
        "csv",
        "--no-header",
        "-o",
        "json",
    ])
    .code(2)
    .stderr(contains("needs names"));
}

#[test]
fn csv_delimiters() {
    assert_eq!(
        convert(
            "qw;qx;qy;qz;n\n1;0;0;0;\"a;b\"\n",
            &[
                "--from",
                "quat",
                "--to",
                "rotvec",
                "-i",
                "csv",
                "--delimiter",
                ";"
            ]
        ),
        "rx;ry;rz;n\n0;0;0;\"a;b\"\n"
    );
    assert_eq!(
        convert(
            "qw\tqx\tqy\tqz\n1\t0\t0\t0\n",
            &[
                "--from",
                "quat",
                "--to",
                "rotvec",
                "-i",
                "csv",
                "--delimiter",
                "tab"
            ]
        ),
        "rx\try\trz\n0\t0\t0\n"
    );
    let dir = tempdir();
    let tsv = dir.join("in.tsv");
    fs::write(&tsv, "qw\tqx\tqy\tqz\n1\t0\t0\t0\n").unwrap();
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "rotvec",
        "--file",
        tsv.to_str().unwrap(),
    ])
    .success()
    .stdout("rx\try\trz\n0\t0\t0\n");
}

#[test]
fn csv_to_json_and_back() {
    let csv = "t,qw,qx,qy,qz,name\n1,1,0,0,0,\"a,b\"\n2,0,1,0,0,\"say \"\"hi\"\"\"\n";
    let json = convert(
        csv,
        &["--from", "quat", "--to", "quat", "-i", "csv", "-o", "json"],
    );
    assert_eq!(
        json,
        "{\"t\":1,\"quat\":[1,0,0,0],\"name\":\"a,b\"}\n{\"t\":2,\"quat\":[0,1,0,0],\"name\":\"say \\\"hi\\\"\"}\n"
    );
    assert_eq!(
        convert(
            &json,
            &["--from", "quat", "--to", "quat", "-i", "json", "-o", "csv"]
        ),
        csv
    );
}

// ---------------------------------------------------------------- JSON

#[test]
fn json_other_keys_pass_through_unchanged_and_in_order() {
    let input = "{\"t\": 1.50, \"quat\": [1, 0, 0, 0], \"meta\": {\"a\": [1, \"}\"], \"b\": null}, \"s\": \"x\\\"y\"}\n";
    assert_eq!(
        convert(input, &["--from", "quat", "--to", "rotvec", "-i", "json"]),
        "{\"t\":1.50,\"rotvec\":[0,0,0],\"meta\":{\"a\": [1, \"}\"], \"b\": null},\"s\":\"x\\\"y\"}\n"
    );
    assert_eq!(
        convert(input, &["--from", "quat", "--to", "rotvec", "-i", "json", "--keep-input"]),
        "{\"t\":1.50,\"quat\":[1, 0, 0, 0],\"rotvec\":[0,0,0],\"meta\":{\"a\": [1, \"}\"], \"b\": null},\"s\":\"x\\\"y\"}\n"
    );
}

#[test]
fn json_forms_in_their_shapes() {
    let input = "{\"matrix\":[[0,-1,0],[1,0,0],[0,0,1]]}\n{\"matrix\":[0,-1,0,1,0,0,0,0,1]}\n";
    assert_eq!(
        convert(
            input,
            &["--from", "matrix", "--to", "ypr", "-i", "json", "-d"]
        ),
        "{\"ypr\":[90,0,0]}\n{\"ypr\":[90,0,0]}\n"
    );
    let input = "{\"axis_angle\":{\"axis\":[0,0,2],\"angle\":90}}\n";
    assert_eq!(
        convert(
            input,
            &["--from", "axis-angle", "--to", "rotvec", "-i", "json", "-d"]
        ),
        "{\"rotvec\":[0,0,90]}\n"
    );
}

#[test]
fn json_top_level_array() {
    let input =
        "[\n  {\"quat\": [1, 0, 0, 0], \"n\": 1},\n  {\"n\": 2,\n   \"quat\": [0, 0, 0, 1]}\n]\n";
    assert_eq!(
        convert(
            input,
            &["--from", "quat", "--to", "ypr", "-i", "json", "-d"]
        ),
        "{\"ypr\":[0,0,0],\"n\":1}\n{\"n\":2,\"ypr\":[180,0,0]}\n"
    );
    piped(
        &["convert", "--from", "quat", "--to", "ypr", "-i", "json"],
        "[\n{\"quat\": [1, 0, 0]}\n]\n",
    )
    .code(1)
    .stderr(contains("line 2: \"quat\": invalid length 3"));
    piped(
        &["convert", "--from", "quat", "--to", "ypr", "-i", "json"],
        "[{\"quat\": [1, 0, 0, 0]}\n",
    )
    .code(1)
    .stdout("{\"ypr\":[0,0,0]}\n")
    .stderr(contains("not closed with ]"));
}

#[test]
fn json_array_with_a_stray_character_ends_instead_of_looping() {
    // Found by fuzzing: `[}` yielded empty records forever.
    for input in ["[}", "[{\"quat\":[1,0,0,0]} : ]", "[\n:"] {
        piped(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "quat",
                "-i",
                "json",
                "--on-error",
                "skip",
            ],
            input,
        )
        .code(1)
        .stderr(contains("in the top-level JSON array"));
    }
}

#[test]
fn json_from_files_by_extension() {
    let dir = tempdir();
    let path = dir.join("poses.jsonl");
    fs::write(&path, "{\"quat\":[1,0,0,0]}\n").unwrap();
    let out = dir.join("out.csv");
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "rotvec",
        "--file",
        path.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .success()
    .stdout("");
    assert_eq!(fs::read_to_string(&out).unwrap(), "rx,ry,rz\n0,0,0\n");
}

// ---------------------------------------------------------------- malformed input, with line numbers

#[test]
fn malformed_csv_names_line_and_column() {
    let args = ["convert", "--from", "quat", "--to", "ypr", "-i", "csv"];
    piped(&args, "qw,qx,qy,qz\n1,0,0,0\n1,x,0,0\n")
        .code(1)
        .stdout("yaw,pitch,roll\n0,0,0\n")
        .stderr("rot: error: line 3: column qx: 'x' is not a number\n");
    piped(&args, "qw,qx,qy,qz\n1,0,0\n")
        .code(1)
        .stderr(contains("line 2: the record has 3 fields, the header 4"));
    piped(&args, "qw,qx,qz\n1,0,0\n").code(1).stderr(contains(
        "line 1: the header has no column 'qy' (its columns: qw, qx, qz)",
    ));
    piped(&args, "qw,qx,qy,qz\n1,0,0,\"0\n")
        .code(1)
        .stderr(contains("line 2: a quoted field is not closed"));
    piped(&args, "qw,qx,qy,qz\n1,0,0,1e999\n")
        .code(1)
        .stderr(contains("line 2: column qz: '1e999' is out of range"));
}

#[test]
fn malformed_json_names_the_line() {
    let args = ["convert", "--from", "quat", "--to", "ypr", "-i", "json"];
    piped(&args, "{\"quat\":[1,0,0,0]}\n{\"quat\":[1,0,0,0]\n")
        .code(1)
        .stdout("{\"ypr\":[0,0,0]}\n")
        .stderr(contains("line 2: not valid JSON"));
    piped(&args, "\n{\"q\":[1,0,0,0]}\n")
        .code(1)
        .stderr(contains("line 2: the object has no \"quat\" key"));
    piped(&args, "{\"quat\":[1,\"a\",0,0]}\n")
        .code(1)
        .stderr(contains(
            "line 1: \"quat\": invalid type: string \"a\", expected f64; expected [w, x, y, z]",
        ));
    piped(&args, "[1,0,0,0]\n")
        .code(1)
        .stderr(contains("line 1: not valid JSON").or(contains("expected a JSON object")));
    piped(&args, "{\"quat\":[1,0,0,0],\"quat\":[0,1,0,0]}\n")
        .code(1)
        .stderr(contains("appears twice"));
    // Deep nesting is read without recursion: it passes through, or is an error of its record.
    let nest = |n| format!("{}{}", "[".repeat(n), "]".repeat(n));
    let deep = format!("{{\"quat\":[1,0,0,0],\"x\":{}}}\n", nest(100_000));
    let a = piped(&args, &deep).success();
    assert_eq!(
        stdout(&a),
        format!("{{\"ypr\":[0,0,0],\"x\":{}}}\n", nest(100_000))
    );
    let a = piped(
        &[
            "convert", "--from", "quat", "--to", "ypr", "-i", "json", "-o", "csv",
        ],
        &deep,
    )
    .success();
    assert!(
        stdout(&a).starts_with("yaw,pitch,roll,x\n0,0,0,[[[["),
        "{}",
        &stdout(&a)[..40]
    );
    piped(&args, &format!("{{\"quat\":{}}}\n", nest(100_000)))
        .code(1)
        .stderr(contains(
            "line 1: \"quat\": invalid type: sequence, expected f64",
        ));
}

#[test]
fn a_byte_order_mark_is_not_part_of_the_first_field() {
    let args = |f| ["convert", "--from", "quat", "--to", "ypr", "-i", f];
    piped(&args("csv"), "\u{feff}qw,qx,qy,qz\n1,0,0,0\n")
        .success()
        .stdout("yaw,pitch,roll\n0,0,0\n");
    piped(&args("text"), "\u{feff}1 0 0 0\n")
        .success()
        .stdout("0 0 0\n");
    piped(&args("json"), "\u{feff}{\"quat\":[1,0,0,0]}\n")
        .success()
        .stdout("{\"ypr\":[0,0,0]}\n");
}

#[test]
fn empty_input_gives_empty_output() {
    for format in ["text", "json"] {
        piped(
            &["convert", "--from", "quat", "--to", "ypr", "-i", format],
            "",
        )
        .success()
        .stdout("");
    }
    // An empty CSV (no header either) is an empty input, as in every format (issue 11, item 15).
    piped(
        &["convert", "--from", "quat", "--to", "ypr", "-i", "csv"],
        "",
    )
    .success()
    .stdout("")
    .stderr("");
    piped(
        &["convert", "--from", "quat", "--to", "ypr", "-i", "csv"],
        "qw,qx,qy,qz\n",
    )
    .success()
    .stdout("yaw,pitch,roll\n");
    piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "ypr",
            "-i",
            "csv",
            "--no-header",
        ],
        "",
    )
    .success()
    .stdout("");
}

// ---------------------------------------------------------------- --on-error

/// Seven records: good, bad number, good with a warning, short, zero quaternion, good, bad number.
const MIXED: &str =
    "id,qw,qx,qy,qz\na,1,0,0,0\nb,1,x,0,0\nc,2,0,0,0\nd,1,0\ne,0,0,0,0\nf,0,1,0,0\ng,?,0,0,0\n";

#[test]
fn on_error_fail_stops_after_writing_every_earlier_record() {
    piped(
        &["convert", "--from", "quat", "--to", "quat", "-i", "csv"],
        MIXED,
    )
    .code(1)
    .stdout("id,qw,qx,qy,qz\na,1,0,0,0\n")
    .stderr("rot: error: line 3: column qx: 'x' is not a number\n");
}

#[test]
fn on_error_skip_drops_the_bad_records() {
    let a = piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "-i",
            "csv",
            "--on-error",
            "skip",
        ],
        MIXED,
    )
    .success();
    assert_eq!(
        stdout(&a),
        "id,qw,qx,qy,qz\na,1,0,0,0\nc,1,0,0,0\nf,0,1,0,0\n"
    );
    let err = stderr(&a);
    for line in [
        "line 3: column qx",
        "line 5: the record has 3 fields",
        "line 6: the quaternion is zero",
        "line 8: column qw: '?'",
    ] {
        assert!(err.contains(line), "{line}: {err}");
    }
    assert!(
        err.contains("warning: line 4: quaternion norm is 2"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 5, "{err}");
}

#[test]
fn on_error_pass_keeps_every_record() {
    let a = piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "-i",
            "csv",
            "--on-error",
            "pass",
        ],
        MIXED,
    )
    .success();
    assert_eq!(
        stdout(&a),
        "id,qw,qx,qy,qz\na,1,0,0,0\nb,,,,\nc,1,0,0,0\nd,,,,\ne,,,,\nf,0,1,0,0\ng,,,,\n"
    );
    let json = MIXED
        .lines()
        .skip(1)
        .map(|l| {
            let (id, q) = l.split_once(',').unwrap();
            format!("{{\"id\":\"{id}\",\"quat\":[{q}]}}\n")
        })
        .collect::<String>();
    let a = piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "ypr",
            "-i",
            "json",
            "--on-error",
            "pass",
        ],
        &json,
    )
    .success();
    let out = stdout(&a);
    assert_eq!(out.lines().count(), 7, "{out}");
    assert_eq!(
        out.lines().filter(|l| l.contains("\"ypr\":null")).count(),
        4,
        "{out}"
    );
    let a = piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "ypr",
            "--on-error",
            "pass",
        ],
        "1 0 0 0\nx\n0 1 0 0\n",
    )
    .success();
    assert_eq!(stdout(&a), "0 0 0\n\n0 0 3.141592653589793\n");
}

#[test]
fn malformed_rows_passed_to_json_keep_their_fields() {
    // Found by fuzzing: a row longer than the header, passed on to JSON, panicked.
    let a = piped(
        &[
            "convert",
            "-i",
            "csv",
            "-o",
            "json",
            "--on-error",
            "pass",
            "--from",
            "quat",
            "--to",
            "quat",
        ],
        "qw,qx,qy,qz\n1,0,0,0,5\n1,0,0,0\n",
    )
    .success();
    assert_eq!(
        stdout(&a),
        "{\"quat\":null,\"field 5\":5}\n{\"quat\":[1,0,0,0]}\n"
    );
}

#[test]
fn on_error_summarises_after_twenty_of_a_kind() {
    let input = format!("qw,qx,qy,qz\n{}1,0,0,0\n", "1,x,0,0\n".repeat(1254));
    let a = piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "-i",
            "csv",
            "--on-error",
            "skip",
        ],
        &input,
    )
    .success();
    assert_eq!(stdout(&a), "qw,qx,qy,qz\n1,0,0,0\n");
    let err = stderr(&a);
    assert_eq!(err.lines().count(), 21, "{err}");
    assert!(
        err.ends_with("rot: error: ... and 1234 more bad value errors (1254 in all)\n"),
        "{err}"
    );
}

#[test]
fn strict_makes_skipped_records_fail_the_run() {
    let a = piped(
        &[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "-i",
            "csv",
            "--on-error",
            "pass",
            "--strict",
        ],
        MIXED,
    )
    .code(1);
    assert_eq!(stdout(&a).lines().count(), 8);
    let err = stderr(&a);
    assert!(err.contains("line 4: quaternion norm is 2 (off 1 by 1, tolerance 1e-5); normalized (an error under --strict)"), "{err}");
    assert!(
        err.ends_with("rot: error: 5 records were bad (an error under --strict)\n"),
        "{err}"
    );
}

// ---------------------------------------------------------------- --quat-sign

#[test]
fn quat_sign_policies() {
    let input = "0.6 0.8 0 0\n-0.6 -0.79 -0.1 0\n0 -1 0 0\n-0.1 0.9 0 0.1\n";
    let args = |policy| {
        [
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--quat-sign",
            policy,
            "-q",
        ]
    };
    let a = piped(&args("positive"), input).success();
    assert_eq!(
        stdout(&a)
            .lines()
            .map(|l| l.split(' ').next().unwrap().starts_with('-'))
            .collect::<Vec<_>>(),
        [false, false, false, false]
    );
    assert!(stdout(&a).contains("\n0 1 0 0\n"));
    let a = piped(&args("keep"), input).success();
    let first: Vec<String> = stdout(&a)
        .lines()
        .map(|l| l.split(' ').nth(1).unwrap().to_string())
        .collect();
    assert_eq!(first[0], "0.8");
    assert!(first[1].starts_with("-0.79"));
    assert_eq!(first[2], "-1");
    // Continuous: each takes the sign nearer the previous one: no jumps between neighbours.
    let a = piped(&args("continuous"), input).success();
    let q: Vec<Vec<f64>> = stdout(&a)
        .lines()
        .map(|l| l.split(' ').map(|v| v.parse().unwrap()).collect())
        .collect();
    assert!(q[0][0] > 0.0, "the first is positive: {q:?}");
    for pair in q.windows(2) {
        let dot: f64 = pair[0].iter().zip(&pair[1]).map(|(a, b)| a * b).sum();
        assert!(dot >= 0.0, "{q:?}");
    }
    assert!(q[2][1] > 0.0 && q[3][1] > 0.0 && q[3][0] < 0.0, "{q:?}");
}

// ---------------------------------------------------------------- files

#[test]
fn files_in_and_out() {
    let dir = tempdir();
    let input = dir.join("in.csv");
    fs::write(&input, "qw,qx,qy,qz\n1,0,0,0\n").unwrap();
    let out = dir.join("out.csv");
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--file",
        input.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ])
    .success()
    .stdout("");
    assert_eq!(fs::read_to_string(&out).unwrap(), "yaw,pitch,roll\n0,0,0\n");
    // - is standard input and output.
    piped(
        &[
            "convert", "--from", "quat", "--to", "ypr", "--file", "-", "--out", "-",
        ],
        "1 0 0 0\n",
    )
    .success()
    .stdout("0 0 0\n");
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--file",
        dir.join("missing.csv").to_str().unwrap(),
    ])
    .code(1)
    .stderr(contains("missing.csv: No such file or directory"));
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--file",
        dir.to_str().unwrap(),
    ])
    .code(1)
    .stderr(contains("rot: error: reading").and(contains("directory")));
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--file",
        input.to_str().unwrap(),
        "1",
        "0",
        "0",
        "0",
    ])
    .code(2)
    .stderr(contains("give VALUES or --file, not both"));
}

#[test]
fn usage_errors_of_streams() {
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr,euler",
        "-o",
        "csv",
    ])
    .code(2)
    .stderr(contains("'yaw'"));
    // Two Euler outputs of one sequence share their key; of two sequences they do not (issue 11,
    // item 2: `--to ypr,ZXZ -o json` writes "ypr" and "euler_ZXZ").
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr,euler",
        "-o",
        "json",
    ])
    .code(2)
    .stderr(contains("'ypr'"));
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--columns",
        "a,b,c,d",
    ])
    .code(2)
    .stderr(contains("for CSV input"));
    run(&["convert", "--from", "quat", "--to", "ypr", "-i", "xml"]).code(2);
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--on-error",
        "ignore",
    ])
    .code(2);
    run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "--delimiter",
        "ab",
    ])
    .code(2);
    run(&[
        "convert", "--from", "quat", "--to", "ypr", "-i", "csv", "1", "0", "0", "0",
    ])
    .code(2);
}

#[test]
fn results_stream_as_input_arrives() {
    // A record's result is out before the next record is read: feed one line, read one line.
    use std::io::{BufRead, BufReader, Write};
    let mut child = common::cli::spawn(&["convert", "--from", "quat", "--to", "ypr", "-i", "csv"]);
    let mut stdin = child.stdin.take().unwrap();
    let mut out = BufReader::new(child.stdout.take().unwrap());
    stdin.write_all(b"qw,qx,qy,qz\n1,0,0,0\n").unwrap();
    stdin.flush().unwrap();
    let mut line = String::new();
    out.read_line(&mut line).unwrap();
    assert_eq!(line, "yaw,pitch,roll\n");
    line.clear();
    out.read_line(&mut line).unwrap();
    assert_eq!(line, "0,0,0\n");
    drop(stdin);
    assert!(child.wait().unwrap().success());
    let _ = rot(&[]);
}
