//! What a second round of users found on real data and on the usual mistakes: trajectory headers
//! that name another column order, rotations written as poses, `--scalar-last` against a key that
//! says its order, an output file that is the input, quarter turns that left rounding errors, and
//! the messages that sent users the wrong way.

mod common;

use common::cli::{numbers, ok, piped, run, stderr, stdout, tempdir};
use predicates::prelude::*;
use predicates::str::contains;

const H: &str = "0.7071067811865476";

/// `rot ARGS` on `input`, which must succeed; its standard output.
fn through(args: &[&str], input: &str) -> String {
    stdout(&piped(args, input).success())
}

#[test]
fn trajectory_headers_in_another_column_order_are_refused() {
    // A EuRoC-like header whose quaternion is x y z w: read by EuRoC's positions, every pose would
    // be a different rotation.
    piped(
        &["convert", "-o", "tum"],
        "#timestamp [ns],tx,ty,tz,qx,qy,qz,qw\n1403715524907143168,1,2,3,0,0,0,1\n",
    )
    .code(1)
    .stdout("")
    .stderr(contains(
        "line 1: the header names the pose columns tx ty tz qx qy qz qw, but its quaternion is x y z w, and a EuRoC line's is w x y z",
    ));
    // TUM with a w-first header, named with -i tum; and one whose header is a line below a comment.
    piped(
        &["convert", "-i", "tum", "-o", "euroc"],
        "# timestamp tx ty tz qw qx qy qz\n1 0 0 0 1 0 0 0\n",
    )
    .code(1)
    .stderr(contains(
        "its quaternion is w x y z, and a TUM line's is x y z w",
    ));
    piped(
        &["convert", "-i", "tum", "-o", "euroc"],
        "# from the robot\n# time x y z qw qx qy qz\n1 0 0 0 1 0 0 0\n",
    )
    .code(1)
    .stderr(contains(
        "line 2: the header names the pose columns x y z qw qx qy qz",
    ));
    // Other spellings of a w-first quaternion are told as well.
    for header in [
        "# stamp px py pz qw qx qy qz",
        "# timestamp pos_x pos_y pos_z rot_w rot_x rot_y rot_z",
        "# timestamp x y z w x y z",
    ] {
        piped(
            &["convert", "-i", "tum", "-o", "euroc"],
            &format!("{header}\n1 0 0 0 1 0 0 0\n"),
        )
        .code(1)
        .stderr(contains(
            "its quaternion is w x y z, and a TUM line's is x y z w",
        ))
        .stderr(contains("-i csv --delimiter ' '"));
    }
    // Headers in the format's order are read, under other spellings too; a comment is a comment.
    for header in [
        "# timestamp x y z q_x q_y q_z q_w",
        "# timestamp x y z x y z w",
        "#time tx ty tz qx qy qz qw",
        "# evo: 8 columns of poses",
    ] {
        assert_eq!(
            through(
                &["convert", "-i", "tum", "-o", "euroc"],
                &format!("{header}\n1.5 1 2 3 0 0 0 1\n")
            )
            .lines()
            .nth(1),
            Some("1500000000,1,2,3,1,0,0,0"),
            "{header}"
        );
    }
    // A CSV below a comment that starts "#timestamp" is CSV: its timestamps stay seconds.
    assert_eq!(
        through(
            &["convert", "-o", "tum"],
            "#timestamp in seconds, pose in world frame\ntimestamp,tx,ty,tz,qw,qx,qy,qz\n1403715529,1,2,3,1,0,0,0\n"
        ),
        "# timestamp tx ty tz qx qy qz qw\n1403715529 1 2 3 0 0 0 1\n"
    );
    // EuRoC's header without its '#' (as some tools write it) says the format as well.
    let bare = "timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z []\n1403715524907143168,1,2,3,1,0,0,0\n";
    assert_eq!(
        through(&["convert", "-o", "tum"], bare),
        "# timestamp tx ty tz qx qy qz qw\n1403715524.907143168 1 2 3 0 0 0 1\n"
    );
}

#[test]
fn rotations_written_as_poses_say_that_their_translation_is_zero() {
    // Positions under names that are not rot's are not read as a translation: said, and how to.
    let a = piped(
        &["convert", "-o", "tum"],
        "timestamp,x,y,z,qx,qy,qz,qw\n1.5,1,2,3,0,0,0,1\n",
    )
    .success()
    .stdout("# timestamp tx ty tz qx qy qz qw\n1.5 0 0 0 0 0 0 1\n");
    assert_eq!(
        stderr(&a),
        "rot: warning: the input holds rotations (quat), not poses: the poses written have a zero translation; the columns x,y,z are not read as it: a translation's columns are tx,ty,tz\n"
    );
    piped(
        &["convert", "-o", "tum"],
        "{\"timestamp\":1.5,\"position\":{\"x\":1,\"y\":2,\"z\":3},\"orientation\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}}\n",
    )
    .success()
    .stderr(contains("the member \"position\" is not read as it"));
    // JSON objects without timestamps, to TUM: numbered, and said so.
    piped(&["convert", "-o", "tum"], "{\"tq\":[1,2,3,1,0,0,0]}\n")
        .success()
        .stdout("# timestamp tx ty tz qx qy qz qw\n0 1 2 3 0 0 0 1\n")
        .stderr(contains(
            "the input has no timestamps: the TUM output numbers its poses",
        ));
    // A stream of rotations to a pose form; --strict makes it an error before anything is written.
    piped(&["convert", "--to", "tq"], "qw,qx,qy,qz\n1,0,0,0\n")
        .success()
        .stdout("tx,ty,tz,qw,qx,qy,qz\n0,0,0,1,0,0,0\n")
        .stderr(contains("the poses written have a zero translation"));
    piped(
        &["convert", "--to", "tq", "--strict"],
        "qw,qx,qy,qz\n1,0,0,0\n",
    )
    .code(1)
    .stdout("tx,ty,tz,qw,qx,qy,qz\n");
    // Values on the command line are what the user typed: no warning.
    assert_eq!(
        ok(&["convert", "--from", "quat", "--to", "tq", "1", "0", "0", "0"]),
        "0 0 0 1 0 0 0\n"
    );
}

#[test]
fn notes_about_the_whole_run_wait_for_a_record_written() {
    // A KITTI line of 16 fields fails the run at line 1: no word about timestamps before the error.
    let a = piped(
        &["convert", "-i", "kitti", "-o", "tum"],
        "1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1\n",
    )
    .code(1);
    let err = stderr(&a);
    assert!(!err.contains("timestamps"), "{err}");
    assert!(err.contains("line 1: a KITTI line has 12 fields"), "{err}");
}

#[test]
fn scalar_last_against_a_key_that_says_w_first_is_refused() {
    for args in [
        &["convert", "--scalar-last", "--to", "ypr", "-d"][..],
        &[
            "convert",
            "--from",
            "quat",
            "--scalar-last",
            "--to",
            "ypr",
            "-d",
        ],
    ] {
        piped(args, "{\"quat\":[0,0,0,1]}\n").code(1).stderr(contains(
            "the key \"quat\" holds w x y z quaternions (x y z w ones stand under \"quat_xyzw\"), and --scalar-last reads x y z w",
        ));
    }
    piped(
        &["convert", "--scalar-last", "--to", "ypr", "--rotation-only"],
        "{\"tq\":[0,0,0,0,0,0,1]}\n",
    )
    .code(1)
    .stderr(contains("read it with --from tq --scalar-last --key tq"));
    // The way out the message names reads x y z w from that key; the key's own order needs no flag.
    assert_eq!(
        through(
            &["convert", "--from", "xyzw", "--key", "quat", "--to", "ypr", "-d"],
            "{\"quat\":[0,0,0,1]}\n"
        ),
        "{\"ypr\":[0,0,0]}\n"
    );
    assert_eq!(
        through(&["convert", "--to", "ypr", "-d"], "{\"quat\":[0,0,0,1]}\n"),
        "{\"ypr\":[180,0,0]}\n"
    );
    // A quaternion object names its components: --scalar-last only orders the output (which takes
    // the member's place).
    assert_eq!(
        through(
            &["convert", "--scalar-last", "--to", "quat"],
            "{\"o\":{\"w\":1,\"x\":0,\"y\":0,\"z\":0}}\n"
        ),
        "{\"quat_xyzw\":[0,0,0,1]}\n"
    );
}

#[test]
fn the_output_file_is_never_the_input() {
    let dir = tempdir();
    let path = dir.join("poses.tum");
    let text = "1 0 0 0 0 0 0 1\n2 0 0 0 0 0 0 1\n";
    std::fs::write(&path, text).unwrap();
    let same = dir.join(".").join("poses.tum");
    run(&[
        "convert",
        "--file",
        path.to_str().unwrap(),
        "--out",
        same.to_str().unwrap(),
    ])
    .code(2)
    .stderr(contains(
        "is the file read: writing it would destroy what is read",
    ));
    // Through a hard link, and as standard input.
    let link = dir.join("link.tum");
    std::fs::hard_link(&path, &link).unwrap();
    run(&[
        "convert",
        "--file",
        path.to_str().unwrap(),
        "--out",
        link.to_str().unwrap(),
    ])
    .code(2);
    let mut cmd = std::process::Command::new(env!("CARGO_BIN_EXE_rot"));
    cmd.args(["convert", "-i", "tum", "--out", path.to_str().unwrap()])
        .stdin(std::fs::File::open(&path).unwrap())
        .stderr(std::process::Stdio::null());
    assert_eq!(cmd.status().unwrap().code(), Some(2));
    assert_eq!(std::fs::read_to_string(&path).unwrap(), text);
    // Another file is written.
    let other = dir.join("other.kitti");
    run(&[
        "convert",
        "-q",
        "--file",
        path.to_str().unwrap(),
        "--out",
        other.to_str().unwrap(),
    ])
    .success();
    assert_eq!(std::fs::read_to_string(&other).unwrap().lines().count(), 2);
}

#[test]
fn file_extensions_of_trajectories_say_their_format() {
    let dir = tempdir();
    let tum = dir.join("poses.tum");
    std::fs::write(&tum, "1.5 1 2 3 0 0 0 1\n").unwrap();
    let kitti = dir.join("poses.kitti");
    let a = run(&[
        "convert",
        "--file",
        tum.to_str().unwrap(),
        "--out",
        kitti.to_str().unwrap(),
    ])
    .success();
    assert!(stderr(&a).contains("the timestamps of the TUM input are dropped"));
    assert_eq!(
        std::fs::read_to_string(&kitti).unwrap(),
        "1 0 0 1 0 1 0 2 0 0 1 3\n"
    );
}

#[test]
fn quarter_turns_in_degrees_are_exact_whatever_form_they_come_in() {
    // Euler input: equal products cancel exactly.
    for (seq, angles, quat) in [
        ("ZYX", ["90", "90", "90"], [H, "0", H, "0"]),
        ("ZYX", ["90", "-90", "90"], ["0", H, "0", H]),
        ("ZXZ", ["90", "90", "90"], ["0", H, "0", H]),
        ("ZXZ", ["90", "180", "90"], ["0", "1", "0", "0"]),
        ("xyz", ["90", "90", "90"], [H, "0", H, "0"]),
    ] {
        let mut args = vec!["convert", "-q", "-d", "--from", seq, "--to", "quat"];
        args.extend(angles);
        assert_eq!(
            ok(&args),
            format!("{}\n", quat.join(" ")),
            "{seq} {angles:?}"
        );
    }
    // A degree suffix on a rotation vector, as -d: zeros take any unit.
    assert_eq!(
        ok(&["convert", "--from", "rotvec", "--to", "matrix", "0", "0", "90deg"]),
        "0 -1 0 1 0 0 0 0 1\n"
    );
    assert_eq!(
        ok(&["convert", "--from", "rotvec", "--to", "quat", "0", "0", "180deg"]),
        "0 0 0 1\n"
    );
    // --to all gives the angle in degrees as --to axis-angle -d does (2π/3, correctly rounded).
    let all = ok(&[
        "convert", "--from", "quat", "--to", "all", "0.5", "0.5", "0.5", "0.5",
    ]);
    assert!(
        all.contains("angle (rad, deg)      2.0943951023931957 120\n"),
        "{all}"
    );
}

#[test]
fn tiny_middle_angles_of_proper_sequences_keep_their_digits() {
    // 1e-170 rad from the lock: the squares of the half-angle pairs would underflow.
    let e = numbers(&ok(&[
        "convert", "-q", "--from", "rotvec", "--to", "zxz", "1e-170", "1e-170", "0",
    ]));
    let middle = 2f64.sqrt() * 1e-170;
    assert!(
        (e[1] - middle).abs() <= 2.0 * f64::EPSILON * middle,
        "{e:?}"
    );
    // So close to the lock, the warning says the other two are not determined apart.
    run(&["convert", "--from", "quat", "--to", "ZYZ", "1", "1e-200", "1e-200", "1e-200"])
        .success()
        .stderr(contains("is 2.828e-200 rad from the singularity at 0°, so close that the first and third angles are not determined apart"));
}

#[test]
fn messages_that_sent_users_the_wrong_way() {
    // The columns a header could have, with the Euler forms' own.
    piped(&["convert", "--to", "ypr"], "w,x,y,z\n1,0,0,0\n")
        .code(1)
        .stderr(contains("ypr yaw,pitch,roll; rpy roll,pitch,yaw; another Euler sequence SEQ euler_SEQ_1,euler_SEQ_2,euler_SEQ_3"))
        .stderr(contains("euler_XYX").not());
    // A format named as a form.
    run(&["convert", "--from", "tum", "--to", "ypr", "1", "2", "3"])
        .code(2)
        .stderr(contains(
            "'tum' is a file format, not a form: read TUM files with -i tum",
        ));
    // A negative value quoted as typed, with what a precision is.
    run(&["convert", "--precision", "-1", "--from", "quat", "--to", "quat", "1", "0", "0", "0"])
        .code(2)
        .stderr(contains("invalid value '-1' for '--precision <N>': a number of decimals is a whole number from 0 to 40"));
    // An invisible character is shown by its code.
    piped(
        &["convert", "--from", "quat", "--to", "ypr"],
        "1 0 0 0\n\u{200b}1 0 0 0\n",
    )
    .code(1)
    .stderr(contains("line 2: value 1: '\\u{200b}1' is not a number"));
    // Two quaternion objects: which one?
    piped(
        &["convert", "--to", "ypr"],
        "{\"a\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1},\"b\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}}\n",
    )
    .code(1)
    .stderr(contains("the members \"a\", \"b\" each hold a quaternion (an object of w, x, y, z); say which to read with --from quat --key NAME"));
    // Forms' names given as values.
    run(&["convert", "quat", "euler", "1", "0", "0", "0"])
        .code(2)
        .stderr(contains(
            "'quat' and 'euler' are forms, not values; say --from quat --to euler",
        ));
    // A duplicate timestamp is quoted as written, both times.
    piped(
        &["convert", "-i", "tum", "-o", "euroc"],
        "1311868229.5760 0 0 0 0 0 0 1\n1311868229.5760 0 0 0 0 0 0 1\n",
    )
    .success()
    .stderr(contains(
        "1311868229.5760 is not after the one before it (1311868229.5760)",
    ));
    // A time column under another name than rot's is named where the poses are numbered instead.
    piped(
        &["convert", "-o", "tum"],
        "t,tx,ty,tz,qw,qx,qy,qz\n1.5,0,0,0,1,0,0,0\n",
    )
    .success()
    .stdout("# timestamp tx ty tz qx qy qz qw\n0 0 0 0 0 0 0 1\n")
    .stderr(contains("numbers its poses 0, 1, 2, ... instead (the column 't' is not read as them: a CSV's timestamps are the column timestamp, in seconds, or timestamp_ns)"));
    // Two columns of one name.
    piped(&["convert", "--to", "ypr"], "qw,qx,qy,qz,qw\n1,0,0,0,2\n")
        .code(1)
        .stderr(contains("the header has two columns 'qw'"));
}

#[test]
fn csv_as_users_write_it() {
    // Comments and blank lines before the header, as the docs say.
    for input in [
        "# exported by the robot\nqw,qx,qy,qz\n1,0,0,0\n",
        "\n\nqw,qx,qy,qz\n1,0,0,0\n",
    ] {
        assert_eq!(
            through(&["convert", "--to", "rotvec"], input),
            "rx,ry,rz\n0,0,0\n",
            "{input:?}"
        );
    }
    // A header below a comment is where line numbers say it is.
    piped(&["convert", "--to", "ypr"], "# c\nw,x,y,z\n1,0,0,0\n")
        .code(1)
        .stderr(contains("line 2: the header names no form"));
    // A last record whose quoted field holds a line break, with no line break at its end.
    assert_eq!(
        through(
            &["convert", "--to", "rotvec"],
            "note,qw,qx,qy,qz\n\"two\nlines\",1,0,0,0"
        ),
        "note,rx,ry,rz\n\"two\nlines\",0,0,0\n"
    );
    // JSON's null is an empty field, as a missing result is.
    assert_eq!(
        through(
            &["convert", "-o", "csv", "--to", "rotvec"],
            "{\"quat\":[1,0,0,0],\"n\":null}\n"
        ),
        "rx,ry,rz,n\n0,0,0,\n"
    );
}

#[test]
fn results_are_out_before_a_record_that_arrives_in_pieces() {
    // The producer writes a record and a part of the next: the first result is out before the rest
    // of the second arrives (were it not, this test would wait for ever).
    use std::io::{BufRead, BufReader, Write};
    for (args, first, part, rest, results) in [
        (
            &["convert", "--to", "rotvec"][..],
            "qw,qx,qy,qz\n1,0,0,0\n",
            "1,0",
            ",0,0\n",
            &["rx,ry,rz\n", "0,0,0\n"][..],
        ),
        (
            &["convert", "--to", "rotvec"],
            "{\"quat\":[1,0,0,0]}\n",
            "{\"quat\":[1,",
            "0,0,0]}\n",
            &["{\"rotvec\":[0,0,0]}\n"],
        ),
        (
            &["convert", "--from", "quat", "--to", "rotvec"],
            "1 0 0 0\n",
            "1 0",
            " 0 0\n",
            &["0 0 0\n"],
        ),
        // Records over several lines: a pretty-printed object, values in brackets.
        (
            &["convert", "--to", "rotvec"],
            "{\"quat\":[1,0,0,0]}\n",
            "{\"quat\":[1,0,\n",
            "0,0]}\n",
            &["{\"rotvec\":[0,0,0]}\n"],
        ),
        (
            &["convert", "--from", "quat", "--to", "rotvec"],
            "1 0 0 0\n",
            "[1 0\n",
            "0 0]\n",
            &["0 0 0\n"],
        ),
    ] {
        let mut child = common::cli::spawn(args);
        let mut stdin = child.stdin.take().unwrap();
        let mut out = BufReader::new(child.stdout.take().unwrap());
        stdin
            .write_all(format!("{first}{part}").as_bytes())
            .unwrap();
        stdin.flush().unwrap();
        for expected in results {
            let mut line = String::new();
            out.read_line(&mut line).unwrap();
            assert_eq!(line, *expected, "{args:?}");
        }
        stdin.write_all(rest.as_bytes()).unwrap();
        drop(stdin);
        let mut line = String::new();
        out.read_line(&mut line).unwrap();
        assert_eq!(&line, results.last().unwrap(), "{args:?}");
        assert!(child.wait().unwrap().success());
    }
}
