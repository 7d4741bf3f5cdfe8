//! Comparing trajectories: `rot ape` and `rot rpe` against evo's own numbers
//! (tests/fixtures/evo/make.py runs evo 1.38 and keeps its statistics in expected.jsonl), and every
//! option, message and exit status.

mod common;

use common::cli::{numbers, piped, run, stderr, stdout, tempdir};
use common::Rng;
use std::f64::consts::FRAC_1_SQRT_2;
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/evo")
}

/// Runs `rot ARGS` in the fixtures' directory.
fn rot_in(dir: &Path, args: &[&str]) -> assert_cmd::assert::Assert {
    let mut cmd = assert_cmd::Command::new(env!("CARGO_BIN_EXE_rot"));
    cmd.current_dir(dir).args(args).write_stdin("");
    cmd.assert()
}

/// The statistics of a JSON line.
fn stats(json: &str) -> serde_json::Map<String, serde_json::Value> {
    match serde_json::from_str(json.trim()).unwrap() {
        serde_json::Value::Object(m) => m,
        other => panic!("{other}"),
    }
}

fn number(v: &serde_json::Value) -> f64 {
    v.to_string().parse().unwrap()
}

#[test]
fn ape_and_rpe_agree_with_evo() {
    let expected = std::fs::read_to_string(fixtures().join("expected.jsonl")).unwrap();
    let mut cases = 0;
    for line in expected.lines() {
        let case = stats(line);
        let args: Vec<String> = case["args"]
            .as_array()
            .unwrap()
            .iter()
            .map(|a| a.as_str().unwrap().to_string())
            .collect();
        let mut all: Vec<&str> = args.iter().map(String::as_str).collect();
        all.extend(["-o", "json", "-q"]);
        let out = stdout(&rot_in(&fixtures(), &all).success());
        let got = stats(&out);
        let want = case["stats"].as_object().unwrap();
        for (key, value) in want {
            let (g, w) = (number(&got[key]), number(value));
            if key == "pairs" {
                assert_eq!(g, w, "{args:?}: pairs");
            } else if w.abs() > 1e-6 {
                assert!(
                    (g - w).abs() <= 1e-9 * w.abs(),
                    "{args:?}: {key} {g} (evo {w})"
                );
            } else {
                // evo's own rounding at a pose made exact by the alignment (1e-10).
                assert!((g - w).abs() <= 1e-9, "{args:?}: {key} {g} (evo {w})");
            }
        }
        cases += 1;
    }
    assert!(cases >= 48, "{cases} cases");
}

#[test]
fn statistics_as_text_csv_and_json() {
    let dir = fixtures();
    let text = stdout(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "-a", "-q"]).success());
    let keys: Vec<&str> = text
        .split_whitespace()
        .map(|kv| kv.split_once('=').unwrap().0)
        .collect();
    assert_eq!(
        keys,
        ["pairs", "rmse", "mean", "median", "std", "min", "max", "sse"]
    );
    let csv =
        stdout(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "-a", "-q", "-o", "csv"]).success());
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("pairs,rmse,mean,median,std,min,max,sse"));
    assert_eq!(lines.next().unwrap().split(',').count(), 8);
    // -a is --align se3; -a -s is --align sim3.
    let se3 =
        stdout(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "--align", "se3", "-q"]).success());
    assert_eq!(se3, text);
    let sim3 = stdout(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "-as", "-q"]).success());
    let long =
        stdout(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "--align", "sim3", "-q"]).success());
    assert_eq!(sim3, long);
}

#[test]
fn limits_make_a_check() {
    let dir = fixtures();
    let a = rot_in(
        &dir,
        &["ape", "gt.tum", "est.txt", "-as", "-q", "--max-rmse", "1"],
    )
    .success();
    assert!(stdout(&a).starts_with("pairs=520 "));
    for (flag, what) in [
        ("--max-rmse", "the rmse"),
        ("--max-mean", "the mean"),
        ("--max", "the largest error"),
    ] {
        let a = rot_in(
            &dir,
            &["ape", "gt.tum", "est.txt", "-as", "-q", flag, "0.001"],
        )
        .code(1);
        let e = stderr(&a);
        assert!(
            e.contains(&format!("{what}, ")) && e.contains(&format!("exceeds {flag} 0.001")),
            "{e}"
        );
        // The statistics are written all the same.
        assert!(stdout(&a).starts_with("pairs=520 "));
    }
    // Limits of angles in the unit of the errors.
    rot_in(
        &dir,
        &[
            "ape", "gt.tum", "est.txt", "-as", "-q", "-r", "angle", "-d", "--max", "5",
        ],
    )
    .success();
    rot_in(
        &dir,
        &[
            "ape", "gt.tum", "est.txt", "-as", "-q", "-r", "angle", "--max", "0.01",
        ],
    )
    .code(1);
}

/// A TUM file of poses at the given times, all at the origin but for a step along x.
fn tum(dir: &Path, name: &str, stamps: &[&str]) -> String {
    let mut text = String::new();
    for (i, s) in stamps.iter().enumerate() {
        text.push_str(&format!("{s} {} 0 0 0 0 0 1\n", i as f64 * 0.1));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn pairing_by_time_and_by_index_and_its_messages() {
    let dir = tempdir();
    let gt = tum(&dir, "gt.txt", &["1.00", "1.10", "1.20", "1.30", "1.40"]);
    let est = tum(&dir, "est.txt", &["1.005", "1.203", "1.40"]);
    let out = stdout(&run(&["ape", &gt, &est, "-q"]).success());
    assert!(out.starts_with("pairs=3 "), "{out}");
    // --offset moves EST's timestamps; --max-dt narrows the pairing.
    let out = stdout(&run(&["ape", &gt, &est, "-q", "--max-dt", "0.004"]).success());
    assert!(out.starts_with("pairs=2 "), "{out}");
    let a = run(&["ape", &gt, &est, "--offset", "0.5"]).code(1);
    assert!(stderr(&a).contains("no poses of"), "{}", stderr(&a));
    assert!(stderr(&a).contains("--stamp-unit"), "{}", stderr(&a));
    // Fewer than half paired: a warning (an error under --strict).
    let few = tum(&dir, "few.txt", &["1.0", "5.0", "6.0", "7.0"]);
    let a = run(&["ape", &gt, &few]).success();
    assert!(
        stderr(&a).contains("only 1 of the 4 poses of the shorter trajectory (")
            && stderr(&a).contains("few.txt) paired within --max-dt 0.01 s"),
        "{}",
        stderr(&a)
    );
    run(&["ape", &gt, &few, "--strict"]).code(1);
    // More than half: said, not warned (not an error under --strict), and silenced by -q.
    let most = tum(&dir, "most.txt", &["1.0", "1.1", "1.2", "7.0"]);
    let a = run(&["ape", &gt, &most, "--strict"]).success();
    assert!(
        stderr(&a).contains("rot: 3 of the 4 poses of ") && stderr(&a).contains("1 found none"),
        "{}",
        stderr(&a)
    );
    assert_eq!(stderr(&run(&["ape", &gt, &most, "-q"]).success()), "");
    // By index: the first n of each, with a note of what is left out.
    let a = run(&["ape", &gt, &est, "--by-index"]).success();
    assert!(stdout(&a).starts_with("pairs=3 "));
    assert!(
        stderr(&a).contains("the last 2 of the longer are left out"),
        "{}",
        stderr(&a)
    );
    // Identical timestamps pair, and a file with duplicates or out of order still pairs as evo does.
    let same = tum(&dir, "same.txt", &["1.00", "1.10", "1.20", "1.30", "1.40"]);
    let out = stdout(&run(&["ape", &gt, &same, "-q"]).success());
    assert!(out.starts_with("pairs=5 rmse=0 "), "{out}");
    let shuffled = tum(
        &dir,
        "shuffled.txt",
        &["1.20", "1.00", "1.40", "1.10", "1.10"],
    );
    let a = run(&["ape", &gt, &shuffled]).success();
    assert!(stdout(&a).starts_with("pairs=5 "), "{}", stdout(&a));
    assert!(
        stderr(&a).contains("not after the one before it"),
        "{}",
        stderr(&a)
    );
}

#[test]
fn formats_files_and_bad_inputs() {
    let dir = tempdir();
    let gt = tum(&dir, "gt.txt", &["1.0", "1.1", "1.2"]);
    // One of them on standard input.
    let text = std::fs::read_to_string(&gt).unwrap();
    let a = piped(&["ape", &gt, "-", "-i", "tum"], &text).success();
    assert!(stdout(&a).starts_with("pairs=3 rmse=0 "), "{}", stdout(&a));
    let e = stderr(&run(&["ape", "-", "-"]).code(2));
    assert!(e.contains("cannot both be standard input"), "{e}");
    let e = stderr(&run(&["ape", &gt, &gt, "-i", "tum,tum,tum"]).code(2));
    assert!(
        e.contains("-i takes one format for both trajectories, or two"),
        "{e}"
    );
    // An empty file; a file of one pose (which cannot be aligned, but compared).
    let empty = dir.join("empty.txt");
    std::fs::write(&empty, "").unwrap();
    let e = stderr(&run(&["ape", &gt, empty.to_str().unwrap(), "-i", "tum"]).code(1));
    assert!(e.contains("has no poses to compare"), "{e}");
    let one = tum(&dir, "one.txt", &["1.1"]);
    let out = stdout(&run(&["ape", &gt, &one, "-q"]).success());
    assert!(out.starts_with("pairs=1 "), "{out}");
    let e = stderr(&run(&["ape", &gt, &one, "-a", "-q"]).code(1));
    assert!(e.contains("cannot align the trajectories"), "{e}");
    // Rotations are not poses.
    let rotations = dir.join("q.csv");
    std::fs::write(&rotations, "qw,qx,qy,qz\n1,0,0,0\n").unwrap();
    let e = stderr(&run(&["ape", &gt, rotations.to_str().unwrap()]).code(2));
    assert!(e.contains("holds rotations (quat), not poses"), "{e}");
    // CSV and JSON trajectories, with timestamps, as GT or EST.
    let csv = dir.join("est.csv");
    std::fs::write(&csv, "timestamp,tx,ty,tz,qx,qy,qz,qw\n1.0,0,0,0,0,0,0,1\n1.1,0.1,0,0,0,0,0,1\n1.2,0.2,0,0,0,0,0,1\n").unwrap();
    let out = stdout(&run(&["ape", &gt, csv.to_str().unwrap(), "-q"]).success());
    assert!(out.starts_with("pairs=3 rmse=0 "), "{out}");
    let json = dir.join("gt.json");
    std::fs::write(&json, "{\"timestamp\": 1.0, \"tq_xyzw\": [0, 0, 0, 0, 0, 0, 1]}\n{\"timestamp\": 1.1, \"tq_xyzw\": [0.1, 0, 0, 0, 0, 0, 1]}\n").unwrap();
    let out = stdout(&run(&["ape", json.to_str().unwrap(), csv.to_str().unwrap(), "-q"]).success());
    assert!(out.starts_with("pairs=2 rmse=0 "), "{out}");
}

/// Writes poses as a TUM file.
fn write_tum(path: &Path, poses: &[([f64; 3], [f64; 4])]) {
    let mut text = String::new();
    for (i, (t, [w, x, y, z])) in poses.iter().enumerate() {
        text.push_str(&format!(
            "{} {} {} {} {x} {y} {z} {w}\n",
            100.0 + i as f64 * 0.05,
            t[0],
            t[1],
            t[2]
        ));
    }
    std::fs::write(path, text).unwrap();
}

/// A trajectory aligned to a copy of itself moved by a known similarity: the alignment undoes it and
/// the APE is 0 to rounding (a few ulp of the sizes).
#[test]
fn aligning_a_moved_copy_gives_no_error() {
    let dir = tempdir();
    let mut rng = Rng::new(77);
    for case in 0..6 {
        let n = 20 + case * 7;
        let poses: Vec<([f64; 3], [f64; 4])> = (0..n)
            .map(|_| {
                (
                    [
                        rng.range(-5.0, 5.0),
                        rng.range(-5.0, 5.0),
                        rng.range(-2.0, 2.0),
                    ],
                    rng.quaternion(),
                )
            })
            .collect();
        let gt = dir.join(format!("gt{case}.txt"));
        write_tum(&gt, &poses);
        // The copy, moved by the similarity: scale c, rotation q, translation t.
        let c = rng.range(0.2, 5.0);
        let q = rng.quaternion();
        let shift = [
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
            rng.range(-9.0, 9.0),
        ];
        let lit = format!(
            "tq:{},{},{},{}",
            shift[0],
            shift[1],
            shift[2],
            q.map(|v| v.to_string()).join(",")
        );
        let moved: Vec<([f64; 3], [f64; 4])> = poses
            .iter()
            .map(|(t, r)| {
                let scaled = format!(
                    "tq:{},{},{},{}",
                    t[0] * c,
                    t[1] * c,
                    t[2] * c,
                    r.map(|v| v.to_string()).join(",")
                );
                let out = numbers(&stdout(
                    &run(&["compose", &lit, &scaled, "--to", "tq"]).success(),
                ));
                ([out[0], out[1], out[2]], [out[3], out[4], out[5], out[6]])
            })
            .collect();
        let est = dir.join(format!("est{case}.txt"));
        write_tum(&est, &moved);
        let (g, e) = (gt.to_str().unwrap(), est.to_str().unwrap());
        let out = stdout(&run(&["ape", g, e, "--align", "sim3", "-o", "json", "-q"]).success());
        let s = stats(&out);
        let size = 9.0 * c + 10.0;
        assert!(number(&s["max"]) <= 64.0 * f64::EPSILON * size, "{out}");
        let out = stdout(
            &run(&[
                "ape", g, e, "--align", "sim3", "-r", "angle", "-o", "json", "-q",
            ])
            .success(),
        );
        assert!(number(&stats(&out)["max"]) <= 1e-14, "{out}");
        // rot align finds the inverse of the move: the scale 1/c, the rotation q⁻¹.
        let s = numbers(&stdout(
            &run(&["align", g, e, "--align", "sim3", "-q"]).success(),
        ));
        assert!((s[0] * c - 1.0).abs() <= 1e-13, "{s:?} {c}");
        let back = format!(
            "tq:{},{},{},{}",
            s[1],
            s[2],
            s[3],
            [s[4], s[5], s[6], s[7]].map(|v| v.to_string()).join(",")
        );
        let angle = numbers(&stdout(
            &run(&["diff", &back, &format!("inv:{lit}")]).success(),
        ))[0];
        assert!(angle <= 1e-14, "{angle}");
    }
}

#[test]
fn rpe_steps_and_their_messages() {
    let dir = fixtures();
    // A trajectory against itself: no relative error, whatever the step.
    for step in [["--delta", "1"], ["--delta", "7"]] {
        let out = stdout(
            &rot_in(
                &dir,
                &[&["rpe", "gt.tum", "gt.tum", "-o", "json", "-q"][..], &step].concat(),
            )
            .success(),
        );
        assert_eq!(number(&stats(&out)["max"]), 0.0, "{out}");
    }
    let out = stdout(
        &rot_in(
            &dir,
            &[
                "rpe",
                "gt.tum",
                "gt.tum",
                "--delta",
                "0.5",
                "--delta-unit",
                "m",
                "--all-pairs",
                "-r",
                "angle",
                "-o",
                "json",
                "-q",
            ],
        )
        .success(),
    );
    assert_eq!(number(&stats(&out)["max"]), 0.0, "{out}");
    let e = stderr(&rot_in(&dir, &["rpe", "gt.tum", "est.txt", "--delta", "1.5"]).code(2));
    assert!(
        e.contains("--delta in frames is a whole number of poses"),
        "{e}"
    );
    let e = stderr(
        &rot_in(
            &dir,
            &[
                "rpe",
                "gt.tum",
                "est.txt",
                "--delta",
                "200",
                "--delta-unit",
                "deg",
            ],
        )
        .code(2),
    );
    assert!(
        e.contains("--delta in deg is an angle from 0 to 180"),
        "{e}"
    );
    let e = stderr(
        &rot_in(
            &dir,
            &[
                "rpe",
                "gt.tum",
                "est.txt",
                "--delta",
                "1000",
                "--delta-unit",
                "m",
                "-q",
            ],
        )
        .code(1),
    );
    assert!(
        e.contains("finds no pair of poses among the 520 paired"),
        "{e}"
    );
    // Limits work as for ape.
    rot_in(
        &dir,
        &["rpe", "gt.tum", "est.txt", "-q", "--max-rmse", "0.0001"],
    )
    .code(1);
}

#[test]
fn align_writes_the_transform_or_est_aligned() {
    let dir = fixtures();
    let se3 = numbers(&stdout(
        &rot_in(&dir, &["align", "gt.tum", "est.txt", "-q"]).success(),
    ));
    assert_eq!(se3.len(), 7, "tq by default, no scale");
    let sim3 = numbers(&stdout(
        &rot_in(&dir, &["align", "gt.tum", "est.txt", "-as", "-q"]).success(),
    ));
    assert_eq!(sim3.len(), 8);
    // The estimate was made 1.7 times larger.
    assert!((sim3[0] * 1.7 - 1.0).abs() < 0.01, "{sim3:?}");
    let json = stdout(
        &rot_in(
            &dir,
            &["align", "gt.tum", "est.txt", "-as", "-q", "-o", "json"],
        )
        .success(),
    );
    let object = stats(&json);
    assert!(
        object.contains_key("scale") && object.contains_key("tq"),
        "{json}"
    );
    let csv = stdout(
        &rot_in(
            &dir,
            &[
                "align", "gt.tum", "est.txt", "-as", "-q", "-o", "csv", "--to", "pose34",
            ],
        )
        .success(),
    );
    assert!(csv.starts_with("scale,r11,r12,r13,tx,"), "{csv}");
    // EST aligned, in its own format: its APE unaligned is the APE aligned.
    let tmp = tempdir();
    let aligned = tmp.join("aligned.txt");
    rot_in(
        &dir,
        &[
            "align",
            "gt.tum",
            "est.txt",
            "-as",
            "-q",
            "--apply",
            "--out",
            aligned.to_str().unwrap(),
        ],
    )
    .success();
    let text = std::fs::read_to_string(&aligned).unwrap();
    assert!(
        text.starts_with("# timestamp tx ty tz qx qy qz qw\n1317384499.997961 "),
        "TUM, EST's own timestamps"
    );
    let after = stats(&stdout(
        &rot_in(
            &dir,
            &[
                "ape",
                "gt.tum",
                aligned.to_str().unwrap(),
                "-o",
                "json",
                "-q",
            ],
        )
        .success(),
    ));
    let aligned_ape = stats(&stdout(
        &rot_in(
            &dir,
            &["ape", "gt.tum", "est.txt", "-as", "-o", "json", "-q"],
        )
        .success(),
    ));
    let (a, b) = (number(&after["rmse"]), number(&aligned_ape["rmse"]));
    assert!((a - b).abs() <= 1e-12 * b, "{a} {b}");
    // What cannot be done, said.
    let est = std::fs::read_to_string(dir.join("est.txt")).unwrap();
    let e = stderr(
        &piped(
            &[
                "align",
                dir.join("gt.tum").to_str().unwrap(),
                "-",
                "-i",
                "tum",
                "--apply",
            ],
            &est,
        )
        .code(2),
    );
    assert!(e.contains("give EST as a file"), "{e}");
    let e = stderr(
        &rot_in(
            &dir,
            &["align", "gt.tum", "est.txt", "--apply", "--to", "pose"],
        )
        .code(2),
    );
    assert!(e.contains("drop --to"), "{e}");
    let e = stderr(&rot_in(&dir, &["align", "gt.tum", "est.txt", "--to", "ypr", "-q"]).code(2));
    assert!(e.contains("write it in a pose form"), "{e}");
}

#[test]
fn per_pose_errors_with_their_timestamps() {
    let dir = fixtures();
    let tmp = tempdir();
    let csv = tmp.join("errors.csv");
    rot_in(
        &dir,
        &[
            "ape",
            "gt.tum",
            "est.txt",
            "-as",
            "-q",
            "--per-pose",
            csv.to_str().unwrap(),
        ],
    )
    .success();
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("timestamp,error"));
    // GT's timestamps as written, and as many errors as pairs.
    assert!(lines.next().unwrap().starts_with("1317384500.000000,"));
    assert_eq!(text.lines().count(), 521);
    // The largest of them is the statistics' max.
    let max = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(1).unwrap().parse::<f64>().unwrap())
        .fold(0.0, f64::max);
    let s = stats(&stdout(
        &rot_in(
            &dir,
            &["ape", "gt.tum", "est.txt", "-as", "-q", "-o", "json"],
        )
        .success(),
    ));
    assert_eq!(max, number(&s["max"]));
    // JSON, EuRoC's nanoseconds kept; RPE's errors at the end of each step.
    let json = tmp.join("errors.json");
    rot_in(
        &dir,
        &[
            "rpe",
            "gt_euroc.csv",
            "est_euroc.txt",
            "-i",
            "euroc,tum",
            "-q",
            "--per-pose",
            json.to_str().unwrap(),
        ],
    )
    .success();
    let first = std::fs::read_to_string(&json).unwrap();
    assert!(
        first.starts_with("{\"timestamp_ns\":1403636579796888917,\"error\":"),
        "{first}"
    );
    let e = stderr(
        &rot_in(
            &dir,
            &[
                "ape",
                "gt.tum",
                "est.txt",
                "-q",
                "--per-pose",
                tmp.join("e.txt").to_str().unwrap(),
            ],
        )
        .code(2),
    );
    assert!(e.contains("write CSV or JSON"), "{e}");
}

#[test]
fn resample_interpolates_and_never_extrapolates() {
    let dir = fixtures();
    // At its own timestamps, a trajectory comes back as it was.
    let same = stdout(&rot_in(&dir, &["resample", "gt.tum", "--at", "gt.tum"]).success());
    let plain = stdout(&rot_in(&dir, &["convert", "--file", "gt.tum"]).success());
    assert_eq!(same, plain);
    // Halfway between two poses: the translation halfway, the rotation by half the angle.
    let tmp = tempdir();
    let traj = tmp.join("two.txt");
    std::fs::write(&traj, "# timestamp tx ty tz qx qy qz qw\n10 0 0 0 0 0 0 1\n12 2 4 0 0 0 0.7071067811865476 0.7071067811865476\n").unwrap();
    let times = tmp.join("times.txt");
    std::fs::write(&times, "# times\n9\n10.5\n11\n13\n").unwrap();
    let a = run(&[
        "resample",
        traj.to_str().unwrap(),
        "--at",
        times.to_str().unwrap(),
    ])
    .success();
    let out = stdout(&a);
    let lines: Vec<&str> = out.lines().skip(1).collect();
    assert_eq!(lines.len(), 2, "{out}");
    let half = numbers(lines[1]);
    assert_eq!(half[..4], [11.0, 1.0, 2.0, 0.0]);
    let angle = 2.0 * half[6].atan2(half[7]);
    assert!((angle.to_degrees() - 45.0).abs() < 1e-12, "{half:?}");
    assert!(lines[0].starts_with("10.5 0.5 1 0 "), "{out}");
    assert!(
        stderr(&a).contains("2 of the 4 times are outside"),
        "{}",
        stderr(&a)
    );
    // Evenly spaced times.
    let out = stdout(&run(&["resample", traj.to_str().unwrap(), "--rate", "2", "-q"]).success());
    let stamps: Vec<&str> = out
        .lines()
        .skip(1)
        .map(|l| l.split(' ').next().unwrap())
        .collect();
    // Every time with as many decimals as the step needs (and the stamps have): a grid that lines up.
    assert_eq!(stamps, ["10.0", "10.5", "11.0", "11.5", "12.0"]);
    // What it cannot do, said.
    let bad = tmp.join("bad.txt");
    std::fs::write(
        &bad,
        "# timestamp tx ty tz qx qy qz qw\n10 0 0 0 0 0 0 1\n9 0 0 0 0 0 0 1\n",
    )
    .unwrap();
    let e = stderr(&run(&["resample", bad.to_str().unwrap(), "--rate", "1", "-q"]).code(1));
    assert!(e.contains("resampling needs increasing timestamps"), "{e}");
    let one = tmp.join("one.txt");
    std::fs::write(&one, "# timestamp tx ty tz qx qy qz qw\n10 0 0 0 0 0 0 1\n").unwrap();
    let e = stderr(&run(&["resample", one.to_str().unwrap(), "--rate", "1"]).code(1));
    assert!(e.contains("resampling needs two"), "{e}");
    let e = stderr(&run(&["resample", traj.to_str().unwrap()]).code(2));
    assert!(e.contains("--rate") || e.contains("--at"), "{e}");
    // The times are taken in order; the trajectory may come on standard input.
    std::fs::write(&times, "11\n10.5\n").unwrap();
    let a = run(&[
        "resample",
        traj.to_str().unwrap(),
        "--at",
        times.to_str().unwrap(),
    ])
    .code(1);
    assert!(
        stderr(&a).contains("the time 10.5 is before the one before it"),
        "{}",
        stderr(&a)
    );
    assert_eq!(
        stdout(&a).lines().count(),
        2,
        "the poses before it are written"
    );
    let text = std::fs::read_to_string(&traj).unwrap();
    let out = stdout(&piped(&["resample", "-", "--rate", "2", "-q"], &text).success());
    assert_eq!(out.lines().count(), 6, "{out}");
}

#[test]
fn check_a_trajectory() {
    let dir = fixtures();
    let out = stdout(&rot_in(&dir, &["check", "--trajectory", "--file", "gt.tum"]).success());
    // Durations and gaps from the timestamps as written, exactly.
    assert!(
        out.starts_with("poses=600 duration=19.966667 path_length="),
        "{out}"
    );
    assert!(
        out.contains(" largest_gap=0.033334 gaps=0 repeated=0 backwards=0"),
        "{out}"
    );
    let json = stdout(
        &rot_in(
            &dir,
            &[
                "check",
                "--trajectory",
                "--file",
                "gt_euroc.csv",
                "-o",
                "json",
            ],
        )
        .success(),
    );
    assert!(
        json.starts_with("{\"poses\":600,\"duration\":19.966666667,"),
        "{json}"
    );
    let a = rot_in(
        &dir,
        &[
            "check",
            "--trajectory",
            "--file",
            "est.txt",
            "-i",
            "tum",
            "--max-gap",
            "0.05",
        ],
    )
    .code(1);
    assert!(
        stderr(&a)
            .contains("65 gaps exceed --max-gap 0.05 s; the largest, 0.135646 s, before pose 399"),
        "{}",
        stderr(&a)
    );
    let tmp = tempdir();
    let path = tum(&tmp, "bad.txt", &["1.0", "1.1", "1.1", "1.05", "1.2"]);
    let a = run(&["check", "--trajectory", "--file", &path, "-i", "tum", "-q"]).code(1);
    assert!(
        stdout(&a).contains("repeated=1 backwards=1"),
        "{}",
        stdout(&a)
    );
    assert!(
        stderr(&a).contains(
            "1 timestamps repeat the one before and 1 go back; the first at pose 3 (1.1)"
        ),
        "{}",
        stderr(&a)
    );
    let e = stderr(
        &rot_in(
            &dir,
            &["check", "--trajectory", "--file", "gt.kitti", "-i", "kitti"],
        )
        .code(1),
    );
    assert!(
        e.contains("has no timestamps to check as a trajectory"),
        "{e}"
    );
    let e = stderr(&run(&["check", "--trajectory", "1", "0", "0", "0"]).code(2));
    assert!(e.contains("--trajectory checks a stream"), "{e}");
}

#[test]
fn interpolate_needs_timestamps_in_order() {
    let dir = fixtures();
    let e = stderr(
        &rot_in(
            &dir,
            &[
                "ape",
                "gt.kitti",
                "est.kitti",
                "-i",
                "kitti",
                "--interpolate",
            ],
        )
        .code(2),
    );
    assert!(
        e.contains("--interpolate pairs by time, which needs timestamps in both files"),
        "{e}"
    );
    let e = stderr(
        &rot_in(
            &dir,
            &["ape", "gt.tum", "est.txt", "--interpolate", "--by-index"],
        )
        .code(2),
    );
    assert!(e.contains("cannot be used with"), "{e}");
    let tmp = tempdir();
    let gt = tum(&tmp, "gt.txt", &["1.0", "1.2", "1.1", "1.3", "1.4"]);
    let est = tum(&tmp, "est.txt", &["1.05", "1.25"]);
    let e = stderr(&run(&["ape", &gt, &est, "--interpolate", "--max-dt", "0.1", "-q"]).code(1));
    assert!(e.contains("--interpolate needs"), "{e}");
    // Interpolated, a pose halfway in time is halfway in place.
    let gt = tum(&tmp, "gt2.txt", &["1.0", "1.1", "1.2", "1.3"]);
    let est = tmp.join("est2.txt");
    std::fs::write(&est, "1.05 0.05 0 0 0 0 0 1\n1.25 0.25 0 0 0 0 0 1\n").unwrap();
    let out = stdout(
        &run(&[
            "ape",
            &gt,
            est.to_str().unwrap(),
            "--interpolate",
            "--max-dt",
            "0.06",
            "-o",
            "json",
            "-q",
        ])
        .success(),
    );
    let s = stats(&out);
    assert_eq!(number(&s["pairs"]), 2.0);
    assert!(number(&s["max"]) < 1e-15, "{out}");
}

#[test]
fn review_findings_stay_fixed() {
    let dir = fixtures();
    // A rate that would make more times than can be written is refused, not run out of memory.
    let e = stderr(&rot_in(&dir, &["resample", "gt.tum", "--rate", "1e300"]).code(2));
    assert!(
        e.contains("times over the 19.966667 s of the trajectory; at most 100000000"),
        "{e}"
    );
    // On standard input, which is read once, as soon as the poses read say so: nothing written.
    let text = std::fs::read_to_string(dir.join("gt.tum")).unwrap();
    let a = piped(&["resample", "-", "--rate", "1e300"], &text).code(2);
    assert!(
        stderr(&a).contains("times over the first 0.033333 s of the trajectory"),
        "{}",
        stderr(&a)
    );
    assert_eq!(stdout(&a), "");
    // Evenly spaced times start at the first pose's timestamp as written, and stay exact in ns.
    let out = stdout(&rot_in(&dir, &["resample", "gt_euroc.csv", "--rate", "7", "-q"]).success());
    let stamps: Vec<&str> = out
        .lines()
        .skip(1)
        .take(2)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(stamps, ["1403636579763555584", "1403636579906412727"]);
    // Another trajectory format writes its own form.
    let out = stdout(
        &rot_in(
            &dir,
            &["resample", "gt.tum", "--rate", "1", "-o", "euroc", "-q"],
        )
        .success(),
    );
    assert!(
        out.lines()
            .nth(1)
            .unwrap()
            .starts_with("1317384500000000000,3,0,1.2,0.706541171182299,"),
        "{out}"
    );
    // A step of poses past the end finds nothing, and says so.
    let e = stderr(
        &rot_in(
            &dir,
            &[
                "rpe",
                "gt.tum",
                "est.txt",
                "--delta",
                "1e30",
                "--all-pairs",
                "-q",
            ],
        )
        .code(1),
    );
    assert!(e.contains("finds no pair of poses"), "{e}");
    let e = stderr(&rot_in(&dir, &["rpe", "gt.tum", "est.txt", "--delta", "-1"]).code(2));
    assert!(e.contains("a step cannot be negative"), "{e}");
    // Interpolated pairs are written at the time GT was compared at: EST's plus the offset.
    let tmp = tempdir();
    let per = tmp.join("e.csv");
    rot_in(
        &dir,
        &[
            "ape",
            "gt.tum",
            "est.txt",
            "--interpolate",
            "--offset",
            "0.001",
            "-q",
            "--per-pose",
            per.to_str().unwrap(),
        ],
    )
    .success();
    let text = std::fs::read_to_string(&per).unwrap();
    assert!(
        text.lines()
            .nth(1)
            .unwrap()
            .starts_with("1317384499.998961,"),
        "{text}"
    );
    let e = stderr(&rot_in(&dir, &["align", "gt.tum", "est.txt", "-o", "tum"]).code(2));
    assert!(
        e.contains("rot align writes one transform, not a trajectory"),
        "{e}"
    );
}

/// `rot compose A B` of two trajectory files: the product of each pair of poses, paired by time as
/// ape pairs them, in A's format with A's timestamps.
#[test]
fn compose_two_trajectories_record_by_record() {
    let tmp = tempdir();
    let a = tmp.join("a.txt");
    let b = tmp.join("b.txt");
    std::fs::write(&a, "# timestamp tx ty tz qx qy qz qw\n1.0 1 0 0 0 0 0.7071067811865476 0.7071067811865476\n2.0 0 0 0 0 0 0 1\n3.0 0 0 5 0 0 0 1\n").unwrap();
    std::fs::write(&b, "1.001 1 0 0 0 0 0 1\n2.002 0 2 0 0 0 0 1\n").unwrap();
    let out = stdout(&run(&["compose", a.to_str().unwrap(), b.to_str().unwrap(), "-q"]).success());
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines[0], "# timestamp tx ty tz qx qy qz qw");
    assert_eq!(lines.len(), 3, "{out}");
    // A's timestamps; A·B: turned by A's quarter turn, then moved by A's translation.
    assert_eq!(
        numbers(lines[1]),
        [1.0, 1.0, 1.0, 0.0, 0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2]
    );
    assert_eq!(numbers(lines[2]), [2.0, 0.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0]);
    // In another form, and as KITTI by index.
    let out = stdout(
        &run(&[
            "compose",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "-o",
            "csv",
            "--to",
            "pose34",
            "-q",
        ])
        .success(),
    );
    assert!(out.starts_with("timestamp,r11,r12,r13,tx,"), "{out}");
    let dir = fixtures();
    let out = stdout(
        &rot_in(
            &dir,
            &["compose", "gt.kitti", "est.kitti", "-i", "kitti", "-q"],
        )
        .success(),
    );
    assert_eq!(out.lines().count(), 300);
    // Files and literals do not mix; a pose written as a rotation needs --rotation-only.
    let e = stderr(
        &run(&[
            "compose",
            a.to_str().unwrap(),
            "rz:90deg",
            b.to_str().unwrap(),
        ])
        .code(2),
    );
    assert!(
        e.contains("trajectory files are composed two at a time"),
        "{e}"
    );
    let e = stderr(
        &run(&[
            "compose",
            a.to_str().unwrap(),
            b.to_str().unwrap(),
            "--to",
            "ypr",
            "-o",
            "csv",
        ])
        .code(2),
    );
    assert!(e.contains("--rotation-only"), "{e}");
}

/// Trajectories longer than rot holds (65 536 poses) are read again from their files for each pass
/// rather than held: the same numbers, to the bit, as the same trajectories held (one read from
/// standard input, which cannot be read again), for every command that pairs them.
#[test]
fn long_files_read_again_give_what_held_ones_give() {
    let dir = tempdir();
    let mut rng = Rng::new(2026);
    let n = 70_000;
    let (mut gt, mut est) = (String::new(), String::new());
    for i in 0..n {
        let t = i as f64 * 0.02;
        let (yaw, x, y) = (0.01 * t, 30.0 * (0.01 * t).cos(), 20.0 * (0.013 * t).sin());
        let (s, c) = (yaw / 2.0).sin_cos();
        gt.push_str(&format!("{:.6} {x} {y} 1.5 0 0 {s} {c}\n", 1000.0 + t));
        if rng.uniform() < 0.04 {
            continue; // a pose the estimate missed
        }
        let (e, f) = (rng.uniform() - 0.5, rng.uniform() - 0.5);
        let (s, c) = ((yaw + 0.3 + 0.01 * e) / 2.0).sin_cos();
        est.push_str(&format!(
            "{:.6} {} {} {} 0 0 {s} {c}\n",
            1000.0 + t + 0.004 * f,
            1.2 * x + 0.05 * e + 3.0,
            1.2 * y - 0.05 * f - 1.0,
            1.8 + 0.01 * e
        ));
    }
    std::fs::write(dir.join("gt.tum"), &gt).unwrap();
    std::fs::write(dir.join("est.tum"), &est).unwrap();
    let read_again = |args: &[&str]| {
        let mut all = vec![args[0], "gt.tum", "est.tum", "-i", "tum"];
        all.extend(&args[1..]);
        stdout(&rot_in(&dir, &all).success())
    };
    let held = |args: &[&str]| {
        let mut all = vec![args[0], "-", "est.tum", "-i", "tum"];
        all.extend(&args[1..]);
        let mut cmd = assert_cmd::Command::new(env!("CARGO_BIN_EXE_rot"));
        cmd.current_dir(&dir).args(&all).write_stdin(gt.as_str());
        stdout(&cmd.assert().success())
    };
    for args in [
        &["ape", "-a"][..],
        &["ape", "-as", "-r", "angle", "-d"],
        &["ape", "--align", "posyaw", "-r", "full"],
        &["ape", "--align", "origin", "--align-first", "1000"],
        &["ape", "--align", "sim3", "--align-first", "1000"],
        &["rpe", "--delta", "10"],
        &["rpe", "--delta", "7", "--all-pairs", "-a"],
        &["rpe", "--delta", "2", "--delta-unit", "m", "-r", "angle"],
        &["rpe", "--delta", "5", "--delta-unit", "deg"],
        &["align", "-as"],
        &["ape", "--interpolate", "-a"],
        &["ape", "--interpolate", "--offset", "0.003", "-r", "full"],
        &["rpe", "--interpolate", "--delta", "3", "-r", "angle"],
        &["diff", "--interpolate", "--offset", "-0.002"],
        &["diff", "--max-dt", "0.003"],
    ] {
        let (a, b) = (read_again(args), held(args));
        assert_eq!(a, b, "{args:?}");
        assert!(a.len() > 100, "{args:?}: {a}");
    }
    // EST the longer, interpolated at GT's times.
    let files = stdout(
        &rot_in(
            &dir,
            &[
                "ape",
                "est.tum",
                "gt.tum",
                "-i",
                "tum",
                "--interpolate",
                "-a",
                "--offset",
                "0.001",
            ],
        )
        .success(),
    );
    let mut cmd = assert_cmd::Command::new(env!("CARGO_BIN_EXE_rot"));
    cmd.current_dir(&dir)
        .args([
            "ape",
            "est.tum",
            "-",
            "-i",
            "tum",
            "--interpolate",
            "-a",
            "--offset",
            "0.001",
        ])
        .write_stdin(gt.as_str());
    assert_eq!(files, stdout(&cmd.assert().success()));
    // The errors pose by pose too, at their times.
    let per_pose = |name: &str| dir.join(name).to_str().unwrap().to_string();
    let (a, b) = (per_pose("a.csv"), per_pose("b.csv"));
    read_again(&["ape", "-a", "--per-pose", &a]);
    held(&["ape", "-a", "--per-pose", &b]);
    let text = std::fs::read_to_string(&a).unwrap();
    assert_eq!(text, std::fs::read_to_string(&b).unwrap());
    assert!(text.lines().count() > 60_000, "{}", text.lines().count());
    // compose reads no standard input: its products read again are those of the files' first
    // thousand poses, held.
    let head = |text: &str| text.lines().take(1000).collect::<Vec<_>>().join("\n") + "\n";
    std::fs::write(dir.join("gt_head.tum"), head(&gt)).unwrap();
    std::fs::write(dir.join("est_head.tum"), head(&est)).unwrap();
    let long = read_again(&["compose"]);
    let short = stdout(
        &rot_in(
            &dir,
            &["compose", "gt_head.tum", "est_head.tum", "-i", "tum"],
        )
        .success(),
    );
    assert_eq!(
        long.lines().take(900).collect::<Vec<_>>(),
        short.lines().take(900).collect::<Vec<_>>()
    );
    assert!(long.lines().count() > 60_000);
}

fn csv_numbers(line: &str) -> Vec<f64> {
    line.split(',').map(|x| x.parse().unwrap()).collect()
}

/// `rot diff GT EST`: every pair's timestamp, angle, axis and distance, the same angles and distances
/// as `rot ape`'s per-pose errors (which match evo's), its limits naming the pose that went furthest,
/// and what it refuses.
#[test]
fn diff_two_trajectories_pose_by_pose() {
    let dir = fixtures();
    let tmp = tempdir();
    let out = stdout(&rot_in(&dir, &["diff", "gt.tum", "est.txt"]).success());
    let mut lines = out.lines();
    assert_eq!(lines.next(), Some("timestamp,angle,ax,ay,az,distance"));
    let rows: Vec<Vec<f64>> = lines.map(csv_numbers).collect();
    assert_eq!(rows.len(), 520);
    for (relation, column) in [("angle", 1), ("trans", 5)] {
        let per = tmp.join(format!("{relation}.csv"));
        rot_in(
            &dir,
            &[
                "ape",
                "gt.tum",
                "est.txt",
                "-r",
                relation,
                "-q",
                "--per-pose",
                per.to_str().unwrap(),
            ],
        )
        .success();
        let text = std::fs::read_to_string(&per).unwrap();
        let errors: Vec<Vec<f64>> = text.lines().skip(1).map(csv_numbers).collect();
        assert_eq!(errors.len(), rows.len());
        for (e, row) in errors.iter().zip(&rows) {
            assert_eq!(e[0], row[0], "the timestamps");
            assert_eq!(e[1], row[column], "{relation}");
        }
    }
    for row in &rows {
        let axis = (row[2] * row[2] + row[3] * row[3] + row[4] * row[4]).sqrt();
        assert!((axis - 1.0).abs() < 1e-15, "{row:?}");
    }
    // JSON, degrees, the timestamps as written.
    let out = stdout(&rot_in(&dir, &["diff", "gt.tum", "est.txt", "-d", "-o", "json"]).success());
    let first = stats(out.lines().next().unwrap());
    assert_eq!(first["timestamp"].to_string(), "1317384500.000000");
    assert!((number(&first["angle"]) - rows[0][1].to_degrees()).abs() < 1e-12);
    // Limits: exit 1, how many went over, and the worst with GT's time (or its pair's number).
    let e = stderr(&rot_in(&dir, &["diff", "gt.tum", "est.txt", "--max", "39", "-d"]).code(1));
    assert!(
        e.contains(" of 520 angles exceed --max 39; the largest, "),
        "{e}"
    );
    assert!(e.contains("°), at gt.tum's pose at 13173845"), "{e}");
    rot_in(&dir, &["diff", "gt.tum", "est.txt", "--max", "41", "-d"]).success();
    let e = stderr(
        &rot_in(
            &dir,
            &[
                "diff",
                "gt.kitti",
                "est.kitti",
                "-i",
                "kitti",
                "--max-distance",
                "0.3",
            ],
        )
        .code(1),
    );
    assert!(
        e.contains("distances exceed --max-distance 0.3; the largest, "),
        "{e}"
    );
    assert!(e.contains(", at pair "), "{e}");
    // Each file its own format, and GT interpolated at EST's times: as many pairs as ape finds.
    let out = stdout(
        &rot_in(
            &dir,
            &[
                "diff",
                "gt_euroc.csv",
                "est_euroc.txt",
                "-i",
                "euroc,tum",
                "--interpolate",
            ],
        )
        .success(),
    );
    let ape = stdout(
        &rot_in(
            &dir,
            &[
                "ape",
                "gt_euroc.csv",
                "est_euroc.txt",
                "-i",
                "euroc,tum",
                "--interpolate",
                "-q",
            ],
        )
        .success(),
    );
    assert!(
        ape.starts_with(&format!("pairs={} ", out.lines().count() - 1)),
        "{ape}"
    );
    // Text has no place for the timestamps: said.
    let a = rot_in(&dir, &["diff", "gt.tum", "est.txt", "-o", "text"]).success();
    assert!(stderr(&a).contains("the pairs' timestamps are dropped"));
    assert_eq!(stdout(&a).lines().next().map(|l| numbers(l).len()), Some(5));
    // Refused: a file with a literal or a stream, options of one stream, pairing without files, two
    // formats for one stream.
    for (args, says) in [
        (
            &["diff", "gt.tum", "quat:1,0,0,0"][..],
            "trajectory files are compared two at a time",
        ),
        (&["diff", "gt.tum", "rz:1"], "literals do not mix with them"),
        (
            &["diff", "gt.tum", "nofile.txt"],
            "('nofile.txt' is no file)",
        ),
        (
            &["diff", "gt.tum", "est.txt", "--file", "x"],
            "--file is for one stream",
        ),
        (
            &["diff", "gt.tum", "est.txt", "--columns", "a"],
            "--columns is for one stream",
        ),
        (
            &["diff", "quat:1,0,0,0", "rz:1", "--offset", "1"],
            "--offset pairs the poses of two",
        ),
        (
            &["diff", "-", "rz:1", "-i", "csv,tum"],
            "-i takes one format for one stream",
        ),
        (
            &["compose", "rz:1", "rz:2", "--by-index"],
            "--by-index pairs the poses of two",
        ),
    ] {
        let e = stderr(&rot_in(&dir, args).code(2));
        assert!(e.contains(says), "{args:?}: {e}");
    }
    // compose pairs as diff and ape do: -i for each, --max-dt.
    let out = stdout(
        &rot_in(
            &dir,
            &[
                "compose",
                "gt_euroc.csv",
                "est_euroc.txt",
                "-i",
                "euroc,tum",
            ],
        )
        .success(),
    );
    assert!(out.starts_with("#timestamp [ns],"), "{out}");
    let a = rot_in(&dir, &["compose", "gt.tum", "est.txt", "--max-dt", "0.002"]).success();
    assert_eq!(stdout(&a).lines().count(), 1 + 253);
    assert!(
        stderr(&a).contains("only 253 of the 520 poses"),
        "{}",
        stderr(&a)
    );
}

/// `--plot FILE.svg`: a self-contained SVG of the trajectories from above and the error over time,
/// labelled with the metric, the files, the units and the statistics; every pose's error drawn.
#[test]
fn plots_of_ape_and_rpe() {
    let dir = fixtures();
    let tmp = tempdir();
    let svg = tmp.join("ape.svg");
    let out = stdout(
        &rot_in(
            &dir,
            &[
                "ape",
                "gt.tum",
                "est.txt",
                "-as",
                "-q",
                "--plot",
                svg.to_str().unwrap(),
            ],
        )
        .success(),
    );
    assert!(out.starts_with("pairs=520 rmse=0.0209189"), "{out}");
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg"), "{}", &text[..80]);
    assert!(text.trim_end().ends_with("</svg>"));
    for label in [
        "APE (trans, aligned sim3): est.txt against gt.tum, 520 pairs",
        "from above (x-y)",
        "x [m]",
        "y [m]",
        "error [m]",
        "time since the first pair [s]",
        "rmse 0.02092",
        "mean 0.01906",
        "median 0.01810",
        "GT",
    ] {
        assert!(text.contains(label), "{label}");
    }
    // Each pair's error a dot where EST was; nothing from outside the file.
    assert_eq!(text.matches("<circle").count(), 520);
    assert!(!text.contains("href"));
    // RPE in degrees; KITTI by pair rather than by time.
    let svg = tmp.join("rpe.svg");
    rot_in(
        &dir,
        &[
            "rpe",
            "gt.tum",
            "est.txt",
            "-r",
            "angle",
            "-d",
            "--delta",
            "10",
            "-q",
            "--plot",
            svg.to_str().unwrap(),
        ],
    )
    .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains("RPE, steps of 10 poses (angle): est.txt against gt.tum, 51 pairs"),
        "{text:.300}"
    );
    assert!(text.contains("error [°]"));
    let svg = tmp.join("k.svg");
    rot_in(
        &dir,
        &[
            "ape",
            "gt.kitti",
            "est.kitti",
            "-i",
            "kitti",
            "-r",
            "full",
            "-q",
            "--plot",
            svg.to_str().unwrap(),
        ],
    )
    .success();
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(
        text.contains(">\npair\n<") || text.contains(">pair<"),
        "the x axis: pairs"
    );
    assert!(!text.contains("error ["), "full is a number without a unit");
    // Written even where a limit fails, so that CI keeps the picture of what went wrong.
    let svg = tmp.join("over.svg");
    rot_in(
        &dir,
        &[
            "ape",
            "gt.tum",
            "est.txt",
            "-q",
            "--max",
            "0.1",
            "--plot",
            svg.to_str().unwrap(),
        ],
    )
    .code(1);
    assert!(std::fs::read_to_string(&svg)
        .unwrap()
        .contains("APE (trans)"));
    for (plot, says) in [
        (
            "a.png",
            "--plot draws SVG into a file named .svg, not a.png",
        ),
        ("-", "--plot draws SVG"),
        ("/no/such/dir/a.svg", "there is no directory /no/such/dir"),
    ] {
        let e = stderr(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "--plot", plot]).code(2));
        assert!(e.contains(says), "{plot}: {e}");
    }
}

/// Every stream format that carries poses, as GT and as EST: the same pairs and, to rounding, the
/// same statistics as the TUM files they were converted from (KITTI, which has no timestamps, pairs
/// by index, with itself).
#[test]
fn every_stream_format_as_gt_and_as_est() {
    let dir = fixtures();
    let tmp = tempdir();
    let mut files: Vec<(String, [String; 2])> = Vec::new();
    for (name, args) in [
        ("tum", &["-o", "tum"][..]),
        ("euroc", &["-o", "euroc"]),
        ("csv", &["-o", "csv", "--to", "tq"]),
        ("json", &["-o", "json", "--to", "tq"]),
        ("csv34", &["-o", "csv", "--to", "pose34"]),
        ("jsonypr", &["-o", "json", "--to", "t-euler"]),
    ] {
        let mut paths = [String::new(), String::new()];
        for (k, source) in ["gt.tum", "est.txt"].iter().enumerate() {
            let ext = match name {
                "tum" => "tum",
                "euroc" => "csv",
                n if n.starts_with("csv") => "csv",
                _ => "json",
            };
            let path = tmp.join(format!("{k}_{name}.{ext}"));
            let mut all = vec![
                "convert",
                "-i",
                "tum",
                "--file",
                source,
                "--out",
                path.to_str().unwrap(),
            ];
            all.extend(args);
            rot_in(&dir, &all).success();
            paths[k] = path.to_str().unwrap().to_string();
        }
        files.push((name.to_string(), paths));
    }
    let ape = |gt: &str, est: &str| {
        let out =
            stdout(&run(&["ape", gt, est, "-as", "-r", "full", "-o", "json", "-q"]).success());
        stats(&out)
    };
    let reference = ape(&files[0].1[0], &files[0].1[1]);
    for (a, gt) in &files {
        for (b, est) in &files {
            let got = ape(&gt[0], &est[1]);
            assert_eq!(got["pairs"], reference["pairs"], "{a} against {b}");
            for key in ["rmse", "mean", "median", "std", "min", "max"] {
                let (g, w) = (number(&got[key]), number(&reference[key]));
                assert!((g - w).abs() <= 1e-12 * w, "{a} against {b}: {key} {g} {w}");
            }
        }
    }
    let kitti = stdout(&rot_in(&dir, &["ape", "gt.kitti", "est.kitti", "-q"]).success());
    assert!(kitti.starts_with("pairs=300 "), "{kitti}");
}

/// What a user trial on evo's own data found, fixed.
#[test]
fn second_trial_findings_stay_fixed() {
    let dir = fixtures();
    let tmp = tempdir();
    // A TUM file of seconds against one of nanoseconds: a unit for each.
    let est = std::fs::read_to_string(dir.join("est.txt")).unwrap();
    let ns: String = est
        .lines()
        .map(|l| {
            let (t, rest) = l.split_once(' ').unwrap();
            let (s, frac) = t.split_once('.').unwrap();
            format!("{s}{frac}000 {rest}\n")
        })
        .collect();
    let est_ns = tmp.join("est_ns.txt");
    std::fs::write(&est_ns, ns).unwrap();
    let seconds = stdout(&rot_in(&dir, &["ape", "gt.tum", "est.txt", "-a", "-q"]).success());
    let both = stdout(
        &rot_in(
            &dir,
            &[
                "ape",
                "gt.tum",
                est_ns.to_str().unwrap(),
                "-a",
                "-q",
                "--stamp-unit",
                "s,ns",
            ],
        )
        .success(),
    );
    assert_eq!(seconds, both);
    let e = stderr(
        &rot_in(
            &dir,
            &["ape", "gt.tum", "est.txt", "--stamp-unit", "s,s,ns"],
        )
        .code(2),
    );
    assert!(
        e.contains("--stamp-unit takes one unit for both trajectories, or two"),
        "{e}"
    );
    // One of two trajectory files on standard input, for diff and compose too.
    let mut cmd = assert_cmd::Command::new(env!("CARGO_BIN_EXE_rot"));
    cmd.current_dir(&dir)
        .args(["diff", "gt.tum", "-", "-i", "tum"])
        .write_stdin(est.as_str());
    let piped_diff = stdout(&cmd.assert().success());
    assert_eq!(
        piped_diff,
        stdout(&rot_in(&dir, &["diff", "gt.tum", "est.txt"]).success())
    );
    // GT interpolated at EST's times: the times in GT's unit (EuRoC's nanoseconds), moved by the offset.
    let out = stdout(
        &rot_in(
            &dir,
            &[
                "diff",
                "gt_euroc.csv",
                "est_euroc.txt",
                "-i",
                "euroc,tum",
                "--interpolate",
                "--offset",
                "0.001",
            ],
        )
        .success(),
    );
    let mut lines = out.lines();
    assert!(lines.next().unwrap().starts_with("timestamp_ns,angle,"));
    // est_euroc.txt's first time, 1403636579.761517, plus 0.001 s.
    assert!(
        lines.next().unwrap().starts_with("1403636579762517000,"),
        "{out:.200}"
    );
    // Files to write in a directory that is not there: refused before anything is read.
    for args in [
        &["ape", "gt.tum", "est.txt", "--out", "/no/such/dir/s.txt"][..],
        &[
            "ape",
            "gt.tum",
            "est.txt",
            "--per-pose",
            "/no/such/dir/e.csv",
        ],
        &["align", "gt.tum", "est.txt", "--out", "/no/such/dir/s.txt"],
        &["diff", "gt.tum", "est.txt", "--out", "/no/such/dir/d.csv"],
    ] {
        let e = stderr(&rot_in(&dir, args).code(2));
        assert!(
            e.contains("there is no directory /no/such/dir"),
            "{args:?}: {e}"
        );
    }
    let e = stderr(&rot_in(&dir, &["resample", "gt.tum", "--rate", "-5"]).code(2));
    assert!(
        e.contains("a rate is a number of poses a second, above 0"),
        "{e}"
    );
    // Headerless TUM files (evo's) are told by their 8 numbers a line, for check and resample too.
    let out = stdout(&rot_in(&dir, &["check", "--trajectory", "--file", "est.txt"]).success());
    assert!(out.starts_with("poses=520 "), "{out}");
    let out = stdout(&rot_in(&dir, &["resample", "est.txt", "--rate", "1", "-q"]).success());
    assert_eq!(out.lines().count(), 1 + 20, "{out}");
    let garbage = tmp.join("words.txt");
    std::fs::write(&garbage, "some words here\n").unwrap();
    let e = stderr(&run(&["ape", garbage.to_str().unwrap(), "est.txt"]).code(2));
    assert!(
        e.contains("neither its lines nor its name say its format: give it with -i"),
        "{e}"
    );
    // The transform's Euler angles in degrees.
    let rad = numbers(&stdout(
        &rot_in(
            &dir,
            &["align", "gt.tum", "est.txt", "-a", "--to", "t-euler", "-q"],
        )
        .success(),
    ));
    let deg = numbers(&stdout(
        &rot_in(
            &dir,
            &[
                "align", "gt.tum", "est.txt", "-a", "--to", "t-euler", "-d", "-q",
            ],
        )
        .success(),
    ));
    assert_eq!(rad[..3], deg[..3]);
    assert!(
        (rad[3].to_degrees() - deg[3]).abs() < 1e-12,
        "{rad:?} {deg:?}"
    );
    // KITTI's matrices of 7 digits are rotations only to them: said, as evo reads them otherwise.
    let kitti = std::fs::read_to_string(dir.join("gt.kitti")).unwrap();
    let seven: String = kitti
        .lines()
        .map(|l| {
            let v: Vec<String> = l
                .split_whitespace()
                .map(|x| format!("{:.6e}", x.parse::<f64>().unwrap()))
                .collect();
            v.join(" ") + "\n"
        })
        .collect();
    let k7 = tmp.join("gt7.kitti");
    std::fs::write(&k7, seven).unwrap();
    let a = rot_in(
        &dir,
        &["rpe", k7.to_str().unwrap(), "est.kitti", "-i", "kitti"],
    )
    .success();
    assert!(
        stderr(&a).contains("its rotation matrices are rotations only to about"),
        "{}",
        stderr(&a)
    );
    assert!(
        !stderr(&rot_in(&dir, &["rpe", "gt.kitti", "est.kitti"]).success())
            .contains("rotation matrices")
    );
    // Positions nearly on a line (KITTI's first ten): aligned, with a warning; posyaw of an estimate
    // whose z is not up: a warning.
    let line: Vec<([f64; 3], [f64; 4])> = (0..20)
        .map(|i| {
            let wiggle = if i % 2 == 0 { 1e-4 } else { -1e-4 };
            ([i as f64, wiggle, 0.5 * wiggle], [1.0, 0.0, 0.0, 0.0])
        })
        .collect();
    let straight = tmp.join("straight.txt");
    write_tum(&straight, &line);
    let s = straight.to_str().unwrap();
    let a = run(&["ape", s, s, "-a", "-q"]).success();
    assert!(stdout(&a).starts_with("pairs=20 rmse=0"), "{}", stdout(&a));
    let a = run(&["ape", s, s, "-a"]).success();
    assert!(
        stderr(&a).contains("lie nearly on a line"),
        "{}",
        stderr(&a)
    );
    let a = rot_in(&dir, &["ape", "gt.tum", "est.txt", "--align", "posyaw"]).success();
    assert!(stderr(&a).contains("tilts z by"), "{}", stderr(&a));
    for (args, says) in [
        (
            &["ape", "gt.tum", "est.txt", "--align-first", "5"][..],
            "and --align is none",
        ),
        (
            &["ape", "gt.tum", "est.txt", "-a", "--align-first", "1"],
            "needs 3 pairs or more, not on one line",
        ),
    ] {
        let e = stderr(&rot_in(&dir, args).code(2));
        assert!(e.contains(says), "{args:?}: {e}");
    }
    let e = stderr(
        &rot_in(
            &dir,
            &["ape", "gt.tum", "est.txt", "-a", "--align-first", "9999"],
        )
        .success(),
    );
    assert!(
        e.contains("--align-first 9999, and only 520 poses paired"),
        "{e}"
    );
    // A pipe given by name is read from its start (its format is not guessed from lines it would
    // lose).
    let bin = std::path::Path::new(env!("CARGO_BIN_EXE_rot"));
    let out = std::process::Command::new("bash")
        .current_dir(&dir)
        .arg("-c")
        .arg(format!(
            "'{}' ape <(cat gt.tum) est.txt -a -q",
            bin.display()
        ))
        .output()
        .unwrap();
    assert_eq!(String::from_utf8_lossy(&out.stdout), seconds);
    // Positions too far out: refused, not a crash; errors too large to draw: refused, not a hang.
    let far = tmp.join("far.txt");
    std::fs::write(
        &far,
        "0 0 0 0 0 0 0 1\n1 1e160 0 0 0 0 0 1\n2 1 1 0 0 0 0 1\n",
    )
    .unwrap();
    let f = far.to_str().unwrap();
    for align in ["posyaw", "se3"] {
        let e = stderr(&run(&["ape", f, f, "--align", align]).code(1));
        assert!(e.contains("too far out to align"), "{e}");
    }
    let (p, q) = (tmp.join("p.txt"), tmp.join("q.txt"));
    std::fs::write(&p, "0 1e308 0 0 0 0 0 1\n1 1e308 0 0 0 0 0 1\n").unwrap();
    std::fs::write(&q, "0 -1e308 0 0 0 0 0 1\n1 -1e308 0 0 0 0 0 1\n").unwrap();
    let svg = tmp.join("huge.svg");
    let mut cmd = assert_cmd::Command::new(env!("CARGO_BIN_EXE_rot"));
    cmd.args([
        "ape",
        p.to_str().unwrap(),
        q.to_str().unwrap(),
        "-q",
        "--plot",
        svg.to_str().unwrap(),
    ])
    .timeout(std::time::Duration::from_secs(60));
    let e = stderr(&cmd.assert().code(1));
    assert!(e.contains("too large to draw"), "{e}");
    // Times that are no numbers are refused.
    let nan = tmp.join("nan.txt");
    std::fs::write(&nan, "1317384500.5\nnan\n").unwrap();
    let e = stderr(&rot_in(&dir, &["resample", "gt.tum", "--at", nan.to_str().unwrap()]).code(1));
    assert!(e.contains("'nan' is not a timestamp"), "{e}");
    let nan = tmp.join("nan.csv");
    std::fs::write(&nan, "timestamp,tx,ty,tz,qx,qy,qz,qw\nnan,0,0,0,0,0,0,1\n").unwrap();
    let e = stderr(&rot_in(&dir, &["resample", "gt.tum", "--at", nan.to_str().unwrap()]).code(1));
    assert!(e.contains("the time 'nan' is not a number"), "{e}");
    let e = stderr(&rot_in(&dir, &["ape", "gt.tum", nan.to_str().unwrap()]).code(1));
    assert!(e.contains("the timestamp 'nan' is not a number"), "{e}");
    // A bad record of either file is named by its file.
    let bad = tmp.join("bad.txt");
    std::fs::write(&bad, "1317384500.0 0 0 x 0 0 0 1\n").unwrap();
    let e = stderr(&rot_in(&dir, &["ape", "gt.tum", bad.to_str().unwrap(), "-i", "tum"]).code(1));
    assert!(e.contains("line 1 of ") && e.contains("bad.txt: "), "{e}");
}
