//! What users hit on real data (issue 11), item by item: the silent wrong results of round trips
//! through JSON, Euler keys that did not say their sequence, JSON numbers one ulp off, timestamps in
//! scientific notation, digits dropped, `check` passing what it should not; then the messages, and
//! what rot understands without being told. The trajectory fixtures are made by
//! tests/fixtures/make_trajectories.py in the shapes of evo's test data.

mod common;

use common::cli::{numbers, ok, piped, rot, run, stderr, stdout};
use predicates::prelude::*;
use predicates::str::contains;

const H: &str = "0.7071067811865476";
const FR2: &str = include_str!("fixtures/trajectories/fr2_like.txt");
const EVO: &str = include_str!("fixtures/trajectories/evo_like.txt");
const EUROC: &str = include_str!("fixtures/trajectories/euroc_like.csv");
const KITTI: &str = include_str!("fixtures/trajectories/kitti_like.txt");

/// `rot ARGS` on `input`, which must succeed; its standard output.
fn through(args: &[&str], input: &str) -> String {
    stdout(&piped(args, input).success())
}

/// The poses of TUM text (comments skipped): timestamp as written, then the values.
fn tum_lines(text: &str) -> Vec<(String, Vec<f64>)> {
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let mut words = l.split_whitespace();
            let stamp = words.next().unwrap().to_string();
            (stamp, words.map(|w| w.parse().unwrap()).collect())
        })
        .collect()
}

// ---------------------------------------------------------------- 1. one key, one order

#[test]
fn tum_through_json_and_back_is_the_identity() {
    let tum = "1 0 0 0 0 0 0.7071067811865476 0.7071067811865476\n";
    let json = through(&["convert", "-i", "tum", "-o", "json"], tum);
    // The key says the order: x y z w, as TUM holds it.
    assert_eq!(
        json,
        format!("{{\"timestamp\":1,\"tq_xyzw\":[0,0,0,0,0,{H},{H}]}}\n")
    );
    // Back with no flags but the output format: the input says it is JSON, its key the form.
    let back = through(&["convert", "-o", "tum"], &json);
    assert_eq!(
        back,
        format!("# timestamp tx ty tz qx qy qz qw\n1 0 0 0 0 0 {H} {H}\n")
    );
    // Read as w first, the same key is an error that says what the key is, not a turned rotation.
    piped(
        &["convert", "-i", "json", "-o", "tum", "--from", "tq"],
        &json,
    )
    .code(1)
    .stdout("")
    .stderr(contains(
        "the object has no \"tq\" key, but has \"tq_xyzw\", which --from tq --scalar-last reads",
    ));
    // EuRoC's poses are w first, and say so.
    let euroc = "#timestamp [ns],x\n5,1,2,3,1,0,0,0\n";
    assert_eq!(
        through(&["convert", "-o", "json"], euroc),
        "{\"timestamp_ns\":5,\"tq\":[1,2,3,1,0,0,0]}\n"
    );
    // --scalar-last and xyzw write the key of their order; quat and wxyz the other.
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "quat",
            "--to",
            "quat",
            "--scalar-last",
            "-o",
            "json",
            "0",
            "0",
            "0",
            "1"
        ]),
        "{\"quat_xyzw\":[0,0,0,1]}\n"
    );
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "xyzw",
            "--to",
            "wxyz,xyzw",
            "-o",
            "json",
            "0",
            "0",
            "0",
            "1"
        ]),
        "{\"quat\":[1,0,0,0],\"quat_xyzw\":[0,0,0,1]}\n"
    );
}

#[test]
fn real_trajectories_round_trip_through_csv_and_json() {
    for (format, file) in [("tum", FR2), ("tum", EVO)] {
        // rot's own TUM output is what is written, then read back through CSV and JSON.
        let tum = through(&["convert", "-i", format, "-q"], file);
        for via in ["csv", "json"] {
            let there = through(&["convert", "-i", "tum", "-o", via], &tum);
            let back = through(&["convert", "-o", "tum"], &there);
            assert_eq!(back, tum, "TUM -> {via} -> TUM");
        }
    }
    let euroc = through(&["convert", "-i", "euroc", "-q"], EUROC);
    for via in ["csv", "json"] {
        let there = through(&["convert", "-i", "euroc", "-o", via], &euroc);
        assert_eq!(
            through(&["convert", "-o", "euroc"], &there),
            euroc,
            "EuRoC -> {via}"
        );
    }
}

// ---------------------------------------------------------------- 2. Euler records name their sequence

#[test]
fn euler_keys_and_columns_name_their_sequence() {
    let q = ["0.9", "0.1", "0.2", "0.3", "-q"];
    let json = |to: &str| {
        let mut args = vec!["convert", "--from", "quat", "--to", to, "-o", "json"];
        args.extend(q);
        ok(&args)
    };
    for (to, start) in [
        ("ypr", "{\"ypr\":[0.69899961403900"),
        ("rpy", "{\"rpy\":[0.339292614454044"),
        ("ZXZ", "{\"euler_ZXZ\":["),
        ("zxz", "{\"euler_zxz\":["),
    ] {
        let out = json(to);
        assert!(out.starts_with(start), "--to {to}: {out}");
    }
    // Two Euler outputs at once get two names.
    let two = json("XYZ,ZXZ,ypr");
    assert!(
        two.contains("\"euler_XYZ\":[")
            && two.contains("\"euler_ZXZ\":[")
            && two.contains("\"ypr\":["),
        "{two}"
    );
    let mut args = vec![
        "convert",
        "--from",
        "quat",
        "--to",
        "rpy,XYZ,ZXZ",
        "-o",
        "csv",
    ];
    args.extend(q);
    assert!(ok(&args).starts_with(
        "roll,pitch,yaw,euler_XYZ_1,euler_XYZ_2,euler_XYZ_3,euler_ZXZ_1,euler_ZXZ_2,euler_ZXZ_3\n"
    ));
    let mut args = vec![
        "convert", "--from", "quat", "--to", "t-euler", "--seq", "ZXZ", "-o", "json",
    ];
    args.extend(q);
    assert!(ok(&args).starts_with("{\"t_euler_ZXZ\":[0,0,0,"));
}

#[test]
fn euler_records_read_under_another_sequence_read_right_or_fail_loudly() {
    let expected = ok(&[
        "convert", "--from", "quat", "--to", "quat", "0.9", "0.1", "0.2", "0.3", "-q",
    ]);
    let rpy_csv = ok(&[
        "convert", "--from", "quat", "--to", "rpy", "-o", "csv", "0.9", "0.1", "0.2", "0.3", "-q",
    ]);
    // Columns are found by name: roll, pitch and yaw are the same angles whichever order they stand in.
    let back = through(
        &["convert", "--from", "ypr", "--to", "quat", "-o", "text"],
        &rpy_csv,
    );
    let (a, b) = (numbers(&back), numbers(&expected));
    assert!(
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-15),
        "{back} {expected}"
    );
    // Another sequence's names are not there: an error that names what is.
    piped(&["convert", "--from", "ZXZ", "--to", "quat"], &rpy_csv)
        .code(1)
        .stderr(contains(
            "the header has no column 'euler_ZXZ_1', but has those of --from rpy",
        ));
    let rpy_json = ok(&[
        "convert", "--from", "quat", "--to", "rpy", "-o", "json", "0.9", "0.1", "0.2", "0.3", "-q",
    ]);
    piped(&["convert", "--from", "ypr", "--to", "quat"], &rpy_json)
        .code(1)
        .stderr(contains(
            "the object has no \"ypr\" key, but has \"rpy\", which --from rpy reads",
        ));
    // With no --from, the key says it all.
    let back = through(&["convert", "--to", "quat", "-o", "text"], &rpy_json);
    let a = numbers(&back);
    assert!(
        a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-15),
        "{back} {expected}"
    );
    // The key "euler" of earlier files says no sequence: read only where --from names one.
    piped(&["convert", "--to", "quat"], "{\"euler\":[0,0,1]}\n")
        .code(1)
        .stderr(contains(
            "\"euler\" does not say its sequence: name it with --from",
        ));
    assert_eq!(
        through(
            &["convert", "--from", "ypr", "--to", "quat", "-d"],
            "{\"euler\":[0,0,180]}\n"
        ),
        "{\"quat\":[0,1,0,0]}\n"
    );
}

// ---------------------------------------------------------------- 3. numbers, correctly rounded

#[test]
fn json_numbers_are_read_as_the_nearest_double() {
    assert_eq!(
        through(
            &["convert", "-i", "json", "--from", "rotvec", "--to", "rotvec", "-o", "text"],
            "{\"rotvec\":[0,0,0.41809884672577885]}\n"
        ),
        "0 0 0.41809884672577885\n"
    );
    // Numbers that serde_json (without float_roundtrip) misreads, in every shape of member.
    let hard = [
        "0.41809884672577885",
        "0.30000000000000004",
        "1.0000000000000002",
        "3.141592653589793",
    ];
    for x in hard {
        for input in [
            format!("{{\"rotvec\":[0,0,{x}]}}"),
            format!("{{\"rotvec\":{{\"x\":0,\"y\":0,\"z\":{x}}}}}"),
        ] {
            let out = through(
                &[
                    "convert", "--from", "rotvec", "--to", "rotvec", "-o", "text", "-q",
                ],
                &input,
            );
            let z: f64 = out.split_whitespace().nth(2).unwrap().parse().unwrap();
            let expected: f64 = x.parse().unwrap();
            // (A rotation vector past π comes back as its equivalent within π.)
            if expected.abs() <= std::f64::consts::PI {
                assert_eq!(z, expected, "{input}");
            }
        }
    }
}

// ---------------------------------------------------------------- 4, 5. timestamps, exactly

#[test]
fn timestamps_in_every_notation_convert_exactly() {
    assert!(through(
        &["convert", "-i", "tum", "-o", "euroc"],
        "1.403715529112143517e+09 0 0 0 0 0 0 1\n"
    )
    .ends_with("\n1403715529112143517,0,0,0,1,0,0,0\n"));
    // Every line of an evo-written file, against the digits moved by hand.
    let euroc = through(&["convert", "-i", "tum", "-o", "euroc"], EVO);
    let tum = tum_lines(EVO);
    let ns: Vec<&str> = euroc
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(ns.len(), tum.len());
    for ((stamp, _), ns) in tum.iter().zip(&ns) {
        let (mantissa, exponent) = stamp.split_once("e+").unwrap();
        assert_eq!(exponent, "09");
        let digits = mantissa.replace('.', "");
        assert_eq!(*ns, digits.trim_start_matches('0'), "{stamp}");
    }
    // And back to seconds, as plain decimals.
    let back = tum_lines(&through(&["convert", "-i", "euroc", "-o", "tum"], &euroc));
    assert_eq!(back[0].0, "1403715529.112143517");
    // Signs, points with nothing after, exponents of either case.
    for (s, n) in [
        ("+12.", "12000000000"),
        ("-1.5E-1", "-150000000"),
        (".5", "500000000"),
        ("7e0", "7000000000"),
    ] {
        let out = through(
            &["convert", "-i", "tum", "-o", "euroc"],
            &format!("{s} 0 0 0 0 0 0 1\n"),
        );
        assert!(
            out.ends_with(&format!("\n{n},0,0,0,1,0,0,0\n")),
            "{s}: {out}"
        );
    }
}

#[test]
fn digits_the_output_cannot_hold_are_rounded_with_a_warning() {
    let a = piped(
        &["convert", "-i", "tum", "-o", "euroc"],
        "1305031102.17530412345 0 0 0 0 0 0 1\n1305031102.27530412355 0 0 0 0 0 0 1\n1305031102.3 0 0 0 0 0 0 1\n",
    )
    .success();
    let out = stdout(&a);
    assert!(
        out.contains("\n1305031102175304123,") && out.contains("\n1305031102275304124,"),
        "{out}"
    );
    assert!(
        out.ends_with("\n1305031102300000000,0,0,0,1,0,0,0\n"),
        "{out}"
    );
    assert_eq!(
        stderr(&a),
        "rot: warning: line 1: the timestamp 1305031102.17530412345 has digits past the nanosecond, which the output cannot hold: rounded to the nearest nanosecond\n\
         rot: warning: timestamp rounded: 2 times in all, the first at line 1\n"
    );
    // What TUM and CSV can hold passes as written.
    assert_eq!(
        through(
            &["convert", "-i", "tum", "-o", "csv"],
            "1305031102.17530412345 0 0 0 0 0 0 1\n"
        ),
        "timestamp,tx,ty,tz,qx,qy,qz,qw\n1305031102.17530412345,0,0,0,0,0,0,1\n"
    );
}

#[test]
fn timestamps_that_look_like_another_unit_say_so_and_can_be_read_as_it() {
    let orb = "1403636579763555584 0 0 0 0 0 0 1\n1403636579813555456 0 0 0 0 0 0 1\n";
    let a = piped(&["convert", "-i", "tum", "-o", "euroc"], orb).success();
    assert!(
        stderr(&a).starts_with("rot: warning: line 1: the timestamp 1403636579763555584 looks like nanoseconds, but is read as seconds (as seconds it is past the year 5000); --stamp-unit ns reads nanoseconds\n"),
        "{}",
        stderr(&a)
    );
    assert_eq!(stderr(&a).lines().count(), 2, "one warning and its summary");
    let out = through(
        &["convert", "-i", "tum", "-o", "euroc", "--stamp-unit", "ns"],
        orb,
    );
    assert!(
        out.ends_with("\n1403636579763555584,0,0,0,1,0,0,0\n1403636579813555456,0,0,0,1,0,0,0\n"),
        "{out}"
    );
    assert!(
        through(&["convert", "-i", "tum", "--stamp-unit", "ns"], orb)
            .contains("\n1403636579.763555584 0 0 0 0 0 0 1\n")
    );
    run(&["convert", "-i", "csv", "--stamp-unit", "ns", "--to", "quat"])
        .code(2)
        .stderr(contains("--stamp-unit is for TUM and EuRoC input"));
}

// ---------------------------------------------------------------- 6, 7. check reports every form

#[test]
fn check_validates_the_rotation_of_every_pose_form() {
    let a = run(&["check", "--from", "tq", "0", "0", "0", "2", "0", "0", "0"]).code(1);
    assert!(
        stdout(&a).starts_with("valid=false norm=2 "),
        "{}",
        stdout(&a)
    );
    assert!(stderr(&a).contains("not a rotation within the tolerance 1e-5: its norm is 2"));
    let a = run(&[
        "check", "--from", "pose34", "1", "0", "0", "5", "0", "2", "0", "6", "0", "0", "1", "7",
    ])
    .code(1);
    assert!(
        stdout(&a).starts_with("valid=false orthogonality=3 det=2 "),
        "{}",
        stdout(&a)
    );
    // A trajectory file resolves its form as convert does.
    let a = piped(
        &["check", "-i", "tum"],
        "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 2\n",
    )
    .code(1);
    assert_eq!(
        stdout(&a),
        "valid=true norm=1 axis=1,0,0 angle=0 ypr=0,0,0 lock_distance=1.5707963267948966\n\
         valid=false norm=2 axis=1,0,0 angle=0 ypr=0,0,0 lock_distance=1.5707963267948966\n"
    );
    assert_eq!(
        stderr(&a),
        "rot: error: 1 of 2 records are not rotations within the tolerance 1e-5; the first, line 2: its norm is 2 (off 1 by 1)\n"
    );
    // Real ground truth of 4 decimals: off unit norm by up to 1e-4, so not within 1e-5, but within 1e-3.
    piped(&["check", "-i", "tum"], FR2).code(1);
    piped(&["check", "-i", "tum", "--tolerance", "1e-3"], FR2).success();
}

#[test]
fn check_reports_what_is_no_rotation_at_all() {
    run(&[
        "check", "--from", "matrix", "1", "0", "0", "0", "1", "0", "0", "0", "-1",
    ])
    .code(1)
    .stdout("valid=false orthogonality=0 det=-1\n")
    .stderr("rot: error: the matrix is not a rotation: its determinant is -1 (a reflection)\n");
    run(&[
        "check", "--from", "matrix", "0", "0", "0", "0", "0", "0", "0", "0", "0",
    ])
    .code(1)
    .stdout("valid=false orthogonality=1.7320508075688772 det=0\n")
    .stderr(contains("singular"));
    run(&["check", "--from", "quat", "0", "0", "0", "0"])
        .code(1)
        .stdout("valid=false norm=0\n")
        .stderr(contains("the quaternion is zero"));
    // In a stream too, CSV and JSON with empty and null values where the record has none.
    let a = piped(
        &["check", "--from", "matrix", "-o", "csv"],
        "1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 0 -1\n",
    )
    .code(1);
    assert_eq!(
        stdout(&a),
        "valid,orthogonality,det,ax,ay,az,angle,yaw,pitch,roll,lock_distance\n\
         true,0,1,1,0,0,0,0,0,0,1.5707963267948966\nfalse,0,-1,,,,,,,,\n"
    );
    assert!(stderr(&a).contains("1 of 2 records are not rotations within the tolerance 1e-5; the first, line 2: the matrix is not a rotation"));
    assert_eq!(
        through_code(&["check", "--from", "quat", "-o", "json"], "0 0 0 0\n", 1),
        "{\"valid\":false,\"norm\":0,\"axis\":null,\"angle\":null,\"ypr\":null,\"lock_distance\":null}\n"
    );
}

/// The standard output of `rot ARGS` on `input`, which ends with `code`.
fn through_code(args: &[&str], input: &str, code: i32) -> String {
    stdout(&piped(args, input).code(code))
}

// ---------------------------------------------------------------- 9. a forgotten unit

#[test]
fn angles_past_a_turn_in_radians_are_warned_about() {
    let hint = "the angle 90 is read as radians, more than a turn (5157°); for degrees give -d, or write it with its unit: 90deg";
    run(&["compose", "rz:90"]).success().stderr(contains(hint));
    run(&["convert", "--from", "ypr", "--to", "quat", "90", "0", "0"])
        .success()
        .stderr(contains(hint));
    run(&["diff", "rz:0", "rz:1", "--max", "90"])
        .success()
        .stderr(contains(hint));
    // Within a turn, in degrees, or with a unit: quiet.
    for args in [
        &["convert", "--from", "ypr", "--to", "quat", "6", "-6.2", "0"][..],
        &[
            "convert", "--from", "ypr", "--to", "quat", "-d", "90", "0", "0",
        ],
        &[
            "convert", "--from", "ypr", "--to", "quat", "90deg", "0", "0",
        ],
        &[
            "convert", "--from", "quat", "--to", "quat", "90", "0", "0", "0", "-q",
        ],
    ] {
        run(args).success().stderr("");
    }
    // In a stream, once, and summed up.
    let a = piped(
        &["convert", "--from", "ypr", "--to", "quat"],
        "90 0 0\n45 0 0\n720 0 0\n",
    )
    .success();
    assert_eq!(stderr(&a).lines().count(), 2, "{}", stderr(&a));
    assert!(stderr(&a).ends_with("angle past a turn: 3 times in all; the worst at line 3: the angle 720 is read as radians, more than a turn (41253°); for degrees give -d, or write it with its unit: 720deg\n"), "{}", stderr(&a));
}

// ---------------------------------------------------------------- 10. typos

#[test]
fn typos_get_the_closest_name_and_common_spellings_are_names() {
    for (flag, typo, closest) in [
        ("--from", "quaterion", "quaternion"),
        ("--to", "eular", "euler"),
        ("--from", "matrx", "matrix"),
        ("--to", "quat_lefft", "quat-left"),
    ] {
        run(&["convert", flag, typo, "--to", "quat"])
            .code(2)
            .stderr(contains(format!(
                "unknown form '{typo}' (did you mean '{closest}'?)"
            )))
            .stderr(predicate::str::starts_with("rot: error: "));
    }
    for (flag, typo, closest) in [
        ("-i", "jsno", "json"),
        ("--on-error", "skp", "skip"),
        ("--quat-sign", "continous", "continuous"),
    ] {
        run(&["convert", "--from", "quat", "--to", "quat", flag, typo])
            .code(2)
            .stderr(contains(format!("a similar value exists: '{closest}'")))
            .stderr(predicate::str::starts_with("rot: error: "));
    }
    // Spellings people type are names of their own.
    for (name, values) in [
        ("rotvector", "0,0,1"),
        ("rotation_vector", "0,0,1"),
        ("angle-axis", "0,0,1,1"),
        ("rotation-matrix", "1,0,0,0,1,0,0,0,1"),
        ("euler-angles", "1,0,0"),
        ("Quaternions", "1,0,0,0"),
    ] {
        run(&["convert", "--from", name, "--to", "quat", values])
            .success()
            .stderr("");
    }
    // A literal's form is told before its values: an unknown form is bad usage, not a bad number.
    run(&["diff", "foo:abc", "quat:1,0,0,0"])
        .code(2)
        .stderr(contains("in 'foo:abc': unknown form 'foo'"));
    run(&["compose", "quaterion:1,0,0,0"])
        .code(2)
        .stderr(contains("(did you mean 'quaternion'?)"));
}

// ---------------------------------------------------------------- 11. stream messages

#[test]
fn each_kind_of_warning_once_then_a_summary_with_the_worst() {
    // 4-decimal ground truth: every quaternion off unit norm, one timestamp twice.
    let a = piped(&["convert", "-i", "tum", "-o", "euroc"], FR2).success();
    let err = stderr(&a);
    let lines: Vec<&str> = err.lines().collect();
    // The first of each kind, then the summary of the one that came more than once.
    assert_eq!(lines.len(), 3, "{err}");
    assert!(
        lines[0].starts_with("rot: warning: line 4: quaternion norm is"),
        "{err}"
    );
    assert_eq!(
        lines[1],
        "rot: warning: line 29: the timestamp 1311868163.9943 is not after the one before it (1311868163.9943): the poses are not in time order, or one is there twice"
    );
    assert!(lines[2].starts_with("rot: warning: non-unit quaternion: 34 times in all; the worst at line 29: quaternion norm is 1.0000676527115553 (off 1 by 6.765e-5"), "{err}");
    // Under --strict the duplicate is a bad record.
    piped(
        &[
            "convert",
            "-i",
            "tum",
            "-o",
            "euroc",
            "--strict",
            "--tolerance",
            "1e-3",
        ],
        FR2,
    )
    .code(1)
    .stderr(contains(
        "line 29: the timestamp 1311868163.9943 is not after the one before it",
    ));
}

#[test]
fn diff_over_a_stream_names_its_largest_angle_and_record() {
    let csv = "t,qw,qx,qy,qz\n1,1,0,0,0\n2,0,0,0,1\n3,0.9,0.1,0,0\n";
    piped(&["diff", "-", "quat:1,0,0,0", "-d", "--max", "5", "-q"], csv)
        .code(1)
        .stderr("rot: error: 2 of 3 angles exceed --max 5; the largest, line 3: 3.141592653589793 rad (180°)\n");
    let traj = "1 0 0 0 0 0 0 1\n2 3 4 0 0 0 0 1\n3 6 8 0 0 0 0 1\n";
    piped(
        &[
            "diff",
            "-",
            "t:0,0,0",
            "-i",
            "tum",
            "--max-distance",
            "1",
            "-q",
        ],
        traj,
    )
    .code(1)
    .stderr("rot: error: 2 of 3 distances exceed --max-distance 1; the largest, line 3: 10\n");
}

// ---------------------------------------------------------------- 12, 13. what the input says

#[test]
fn the_input_format_is_what_the_input_says() {
    let ypr = |input: &str| through(&["convert", "--to", "ypr", "-d"], input);
    assert_eq!(ypr("{\"quat\": [0, 0, 0, 1]}\n"), "{\"ypr\":[180,0,0]}\n");
    assert_eq!(ypr("[{\"quat\": [0, 0, 0, 1]}]"), "{\"ypr\":[180,0,0]}\n");
    assert_eq!(ypr("qw,qx,qy,qz\n0,0,0,1\n"), "yaw,pitch,roll\n180,0,0\n");
    assert_eq!(ypr("qw;qx;qy;qz\n0;0;0;1\n"), "yaw;pitch;roll\n180;0;0\n");
    assert_eq!(
        ypr("qw\tqx\tqy\tqz\n0\t0\t0\t1\n"),
        "yaw\tpitch\troll\n180\t0\t0\n"
    );
    // jq without -c: objects over several lines, one after another.
    assert_eq!(
        ypr("{\n  \"id\": 1,\n  \"quat\": [\n    0,\n    0,\n    0,\n    1\n  ]\n}\n{\n  \"quat\": [1, 0, 0, 0]\n}\n"),
        "{\"id\":1,\"ypr\":[180,0,0]}\n{\"ypr\":[0,0,0]}\n"
    );
    // A ROS message's quaternion, an object of x, y, z, w, under any key.
    assert_eq!(
        ypr("{\"header\": {\"stamp\": 1}, \"orientation\": {\"x\": 0, \"y\": 0, \"z\": 0.7071067811865476, \"w\": 0.7071067811865476}}\n"),
        "{\"header\":{\"stamp\": 1},\"ypr\":[90,0,0]}\n"
    );
    // Trajectory files that have their header.
    assert!(through(&["convert", "-o", "euroc", "-q"], FR2).starts_with("#timestamp [ns]"));
    assert!(through(&["convert", "-o", "tum"], EUROC)
        .starts_with("# timestamp tx ty tz qx qy qz qw\n1403715524.907143168 "));
    // numpy prints a matrix over lines, in brackets: text.
    assert_eq!(
        through(
            &["convert", "--from", "matrix", "--to", "quat"],
            "[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]\n[[0, -1, 0], [1, 0, 0], [0, 0, 1]]\n"
        ),
        format!("1 0 0 0\n{H} 0 0 {H}\n")
    );
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "matrix",
            "--to",
            "quat",
            "[[0, -1, 0], [1, 0, 0], [0, 0, 1]]"
        ]),
        format!("{H} 0 0 {H}\n")
    );
    // -i still forces a format.
    piped(
        &["convert", "-i", "text", "--from", "quat", "--to", "ypr"],
        "qw,qx,qy,qz\n",
    )
    .code(1)
    .stderr(contains("line 1: value 1: 'qw' is not a number"));
}

#[test]
fn the_form_is_what_the_input_names() {
    // CSV columns, in either order of a quaternion; the pose's columns win over its rotation's.
    assert_eq!(
        through(&["convert", "--to", "ypr", "-d"], "qx,qy,qz,qw\n0,0,1,0\n"),
        "yaw,pitch,roll\n180,0,0\n"
    );
    assert_eq!(
        through(
            &["convert", "-i", "csv", "-o", "tum"],
            "timestamp,tx,ty,tz,qx,qy,qz,qw\n7,1,2,3,0,0,0,1\n"
        ),
        "# timestamp tx ty tz qx qy qz qw\n7 1 2 3 0 0 0 1\n"
    );
    assert_eq!(
        through(
            &["invert"],
            "r11,r12,r13,r21,r22,r23,r31,r32,r33\n0,-1,0,1,0,0,0,0,1\n"
        ),
        "r11,r12,r13,r21,r22,r23,r31,r32,r33\n0,1,0,-1,0,0,0,0,1\n"
    );
    // JSON keys.
    assert_eq!(
        through(&["check"], "{\"rotvec\": [0, 0, 1]}\n")
            .lines()
            .count(),
        1
    );
    assert_eq!(
        through(
            &["compose", "rz:90deg", "-", "--to", "matrix", "-o", "text"],
            "{\"axis_angle\": {\"axis\": [0, 0, 1], \"angle\": 0}}\n"
        ),
        "0 -1 0 1 0 0 0 0 1\n"
    );
    // Names that fit several forms, or none: what was found, and what each form expects.
    piped(&["convert", "--to", "quat"], "qw,qx,qy,qz,rx,ry,rz\n1,0,0,0,0,0,0\n")
        .code(1)
        .stderr(contains("the header has the columns of several forms: quat (qw,qx,qy,qz) and rotvec (rx,ry,rz); say which to read with --from"));
    piped(&["convert", "--to", "quat"], "a,b,c\n1,2,3\n")
        .code(1)
        .stderr(contains(
            "the header names no form (its columns: a, b, c); a form's columns are: matrix r11,",
        ))
        .stderr(contains("quat qw,qx,qy,qz"));
    piped(
        &["convert", "--to", "quat"],
        "{\"quat\": [1, 0, 0, 0], \"matrix\": [1, 0, 0, 0, 1, 0, 0, 0, 1]}\n",
    )
    .code(1)
    .stderr(contains(
        "the object has the keys of several forms: \"matrix\" (matrix), \"quat\" (quat)",
    ));
    piped(&["convert", "--to", "quat"], "{\"q\": [1, 0, 0, 0]}\n")
        .code(1)
        .stderr(contains("the object names no form (its keys: \"q\")"));
    // Text says nothing of its form; a trajectory with no header (evo writes TUM files so) is told
    // how to say it is one.
    piped(&["convert", "--to", "quat"], "1 0 0 0\n")
        .code(2)
        .stderr(contains(
            "--from FORM is needed: values as text do not say their form",
        ))
        .stderr(contains("is read with -i tum, -i kitti or -i euroc"));
    // --key names another member; --columns other columns.
    assert_eq!(
        through(
            &["convert", "--from", "xyzw", "--key", "q", "--to", "quat"],
            "{\"q\": [0, 0, 0, 1]}\n"
        ),
        "{\"quat\":[1,0,0,0]}\n"
    );
}

// ---------------------------------------------------------------- 14. quaternion orders per side

#[test]
fn quaternion_orders_of_their_own() {
    assert_eq!(
        ok(&["convert", "--from", "wxyz", "--to", "xyzw", "0.5", "0.5", "0.5", "0.5"]),
        "0.5 0.5 0.5 0.5\n"
    );
    assert_eq!(
        ok(&["convert", "--from", "wxyz", "--to", "xyzw", "1", "0", "0", "0"]),
        "0 0 0 1\n"
    );
    assert_eq!(
        ok(&["convert", "--from", "xyzw", "--to", "wxyz", "0", "0", "1", "0"]),
        "0 0 0 1\n"
    );
    // Whatever --scalar-last says.
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "xyzw",
            "--to",
            "wxyz",
            "--scalar-last",
            "0",
            "0",
            "1",
            "0"
        ]),
        "0 0 0 1\n"
    );
    assert_eq!(
        ok(&["compose", "xyzw:0,0,0,1", "wxyz:0,0,0,1", "--to", "xyzw"]),
        "0 0 1 0\n"
    );
    // In CSV the columns are named, so either order reads the same.
    assert_eq!(
        through(
            &["convert", "--from", "wxyz", "--to", "xyzw"],
            "qx,qy,qz,qw\n0,0,1,0\n"
        ),
        "qx,qy,qz,qw\n0,0,1,0\n"
    );
}

// ---------------------------------------------------------------- 15. terminals and empty input

#[test]
fn a_terminal_is_told_what_rot_waits_for() {
    // `script` gives the command a terminal of its own (util-linux, in Debian's base system).
    let Ok(out) = std::process::Command::new("script")
        .args([
            "-qec",
            &format!("{} convert --from quat --to ypr", env!("CARGO_BIN_EXE_rot")),
            "/dev/null",
        ])
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .and_then(|mut child| {
            // The input is typed once the message is out (the terminal's echo of what is typed
            // would otherwise fall anywhere in it).
            use std::io::{Read, Write};
            let mut stdout = child.stdout.take().unwrap();
            let mut seen = Vec::new();
            let mut byte = [0u8];
            while !seen.ends_with(b"Ctrl-D") && stdout.read(&mut byte)? == 1 {
                seen.push(byte[0]);
            }
            child.stdin.take().unwrap().write_all(b"1 0 0 0\n")?;
            stdout.read_to_end(&mut seen)?;
            child.wait()?;
            Ok(seen)
        })
    else {
        eprintln!("script(1) is not installed: the terminal test is skipped");
        return;
    };
    let text = String::from_utf8_lossy(&out);
    assert!(
        text.contains("rot: reading quat values (w x y z), one rotation a line, from the terminal; end with Ctrl-D"),
        "{text}"
    );
    assert!(text.contains("0 0 0"), "{text}");
    // A pipe is not told anything.
    piped(&["convert", "--from", "quat", "--to", "ypr"], "1 0 0 0\n")
        .success()
        .stderr("");
}

#[test]
fn empty_input_is_a_success_with_no_output_in_every_format() {
    for format in ["text", "csv", "json", "tum", "kitti", "euroc"] {
        let from: &[&str] = if format == "text" {
            &["--from", "tq"]
        } else {
            &[]
        };
        for to in [
            &["--to", "quat", "--rotation-only"][..],
            &["-o", "kitti"],
            &["-o", "csv", "--to", "ypr", "--rotation-only"],
        ] {
            let mut args = vec!["convert", "-i", format];
            args.extend(from);
            args.extend(to);
            piped(&args, "").success().stdout("").stderr("");
        }
    }
    // Nothing at all, and nothing that says what it would be.
    piped(&["convert", "--to", "ypr"], "")
        .success()
        .stdout("")
        .stderr("");
    piped(&["convert", "--to", "ypr"], "\n  \n")
        .success()
        .stdout("")
        .stderr("");
}

// ---------------------------------------------------------------- also

#[test]
fn options_a_command_does_not_act_on_are_refused() {
    run(&["hat", "--seq", "XYZ", "1", "2", "3"])
        .code(2)
        .stderr(contains("unexpected argument '--seq'"));
    run(&["hat", "--quat-sign", "keep", "1", "2", "3"]).code(2);
    run(&["hat", "-d", "1", "2", "3"]).code(2);
    run(&[
        "check",
        "--quat-sign",
        "keep",
        "--from",
        "quat",
        "1",
        "0",
        "0",
        "0",
    ])
    .code(2);
    run(&["apply", "--gimbal-tolerance", "1", "rz:0", "1", "0", "0"]).code(2);
    // A vector's values are no angles.
    run(&["hat", "90deg", "0", "0"])
        .code(1)
        .stderr(contains("take no unit"));
}

#[test]
fn numbers_in_messages_are_short() {
    let a = run(&[
        "convert",
        "--from",
        "quat",
        "--to",
        "quat",
        "1.7976931348623157e308",
        "0",
        "0",
        "0",
    ])
    .success();
    assert!(
        stderr(&a).starts_with(
            "rot: warning: quaternion norm is 1.7976931348623157e+308 (off 1 by 1.798e308"
        ),
        "{}",
        stderr(&a)
    );
    assert!(stderr(&a).len() < 200, "{}", stderr(&a));
}

#[test]
fn tum_output_starts_with_its_column_comment() {
    assert_eq!(
        through(
            &["convert", "-i", "kitti", "-o", "tum", "-q"],
            "1 0 0 1 0 1 0 2 0 0 1 3\n"
        ),
        "# timestamp tx ty tz qx qy qz qw\n0 1 2 3 0 0 0 1\n"
    );
    // Which reads back as the TUM file it is.
    let tum = through(&["convert", "-i", "kitti", "-o", "tum", "-q"], KITTI);
    assert_eq!(
        through(&["convert", "-o", "kitti"], &tum).lines().count(),
        30
    );
    let _ = rot(&[]);
}
