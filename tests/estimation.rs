//! The estimation verbs (issue 15): `rot slerp` against scipy's `Slerp`
//! (tests/fixtures/slerp/make.py keeps scipy's results), exact at its ends; `rot mean` against an
//! exact (50-digit) mean and scipy's (tests/fixtures/mean/make.py); and every option and refusal.

mod common;

use common::cli::{numbers, piped, run, stderr, stdout};
use std::path::PathBuf;

const EPS: f64 = f64::EPSILON;

/// The angle between the rotations of two quaternions (either sign), accurate near 0 and π.
fn angle(p: &[f64], q: &[f64]) -> f64 {
    let dot: f64 = p.iter().zip(q).map(|(a, b)| a * b).sum();
    let s = if dot < 0.0 { -1.0 } else { 1.0 };
    let norm = |f: &dyn Fn(f64, f64) -> f64| {
        p.iter()
            .zip(q)
            .map(|(a, b)| f(*a, *b).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    4.0 * norm(&|a, b| a - s * b).atan2(norm(&|a, b| a + s * b))
}

fn literal(q: &[f64]) -> String {
    format!(
        "quat:{}",
        q.iter()
            .map(|v| format!("{v:?}"))
            .collect::<Vec<_>>()
            .join(",")
    )
}

#[test]
fn slerp_agrees_with_scipy() {
    let path =
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures/slerp/expected.jsonl");
    let text = std::fs::read_to_string(path).unwrap();
    let mut cases = 0;
    for line in text.lines() {
        let case: serde_json::Value = serde_json::from_str(line).unwrap();
        let q = |v: &serde_json::Value| -> Vec<f64> {
            v.as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect()
        };
        let (a, b) = (q(&case["a"]), q(&case["b"]));
        let ts: Vec<String> = case["t"]
            .as_array()
            .unwrap()
            .iter()
            .map(|t| format!("{:?}", t.as_f64().unwrap()))
            .collect();
        let mut args = vec!["slerp".to_string(), literal(&a), literal(&b)];
        args.extend(ts.iter().cloned());
        args.extend(["--to".to_string(), "quat".to_string()]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = stdout(&run(&args).success());
        let got: Vec<Vec<f64>> = out.lines().map(numbers).collect();
        let want: Vec<Vec<f64>> = case["scipy"].as_array().unwrap().iter().map(q).collect();
        assert_eq!(got.len(), want.len());
        for (k, (g, w)) in got.iter().zip(&want).enumerate() {
            let e = angle(g, w);
            assert!(
                e <= 8.0 * EPS,
                "{line}: T = {}: {e:e} rad from scipy",
                ts[k]
            );
        }
        // Exactly A at 0 and B at 1: as each literal is written.
        let own = |q: &[f64]| {
            let values = q
                .iter()
                .map(|v| format!("{v:?}"))
                .collect::<Vec<_>>()
                .join(",");
            stdout(&run(&["convert", "--from", "quat", "--to", "quat", &values]).success())
        };
        assert_eq!(format!("{}\n", out.lines().next().unwrap()), own(&a));
        assert_eq!(format!("{}\n", out.lines().nth(4).unwrap()), own(&b));
        cases += 1;
    }
    assert!(cases >= 44);
}

/// The lines of a fixture, as JSON.
fn fixture(name: &str) -> Vec<serde_json::Value> {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(format!("tests/fixtures/{name}"));
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}

/// The numbers of a JSON array.
fn floats(v: &serde_json::Value) -> Vec<f64> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect()
}

/// Each fixture set as CSV (qw,qx,qy,qz and a weight column w where it has weights), its mean
/// within 4 ε of the exact one (2 ε at worst here) (computed with mpmath from exactly these floats) and of scipy's to
/// scipy's own accuracy; the spread's angles within a few ε.
#[test]
fn mean_is_exact_on_random_sets_and_the_hard_cases() {
    let cases = fixture("mean/expected.jsonl");
    assert!(cases.len() >= 40);
    for case in &cases {
        let name = case["name"].as_str().unwrap();
        let w = case["weights"].as_array().map(|_| floats(&case["weights"]));
        let mut csv = String::from(if w.is_some() {
            "qw,qx,qy,qz,w\n"
        } else {
            "qw,qx,qy,qz\n"
        });
        for (i, q) in case["q"].as_array().unwrap().iter().enumerate() {
            let q: Vec<String> = floats(q).iter().map(|v| format!("{v:?}")).collect();
            csv.push_str(&q.join(","));
            if let Some(w) = &w {
                csv.push_str(&format!(",{:?}", w[i]));
            }
            csv.push('\n');
        }
        let mut args = vec!["mean", "--to", "quat", "--spread", "-o", "json"];
        if w.is_some() {
            args.extend(["--weights", "w"]);
        }
        let out: serde_json::Value =
            serde_json::from_str(&stdout(&piped(&args, &csv).success())).unwrap();
        let got = floats(&out["quat"]);
        let exact = floats(&case["exact"]);
        let e = angle(&got, &exact);
        assert!(e <= 4.0 * EPS, "{name}: {} ε from the exact mean", e / EPS);
        // scipy's error is its own: at most 145 ε here (the smallest gap), 60 ε on 1000 copies.
        let scipy = floats(&case["scipy"]);
        assert!(
            angle(&got, &scipy) <= angle(&scipy, &exact) + 2.0 * EPS,
            "{name}"
        );
        for key in ["max_angle", "rms_angle"] {
            let (g, x) = (out[key].as_f64().unwrap(), case[key].as_f64().unwrap());
            assert!((g - x).abs() <= 4.0 * EPS, "{name}: {key} {g} vs {x}");
        }
    }
}

#[test]
fn mean_weights_poses_signs_and_formats() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    // Literals: the turns about one axis average to the middle one.
    let out = stdout(
        &run(&[
            "mean", "rz:10deg", "rz:20deg", "rz:60deg", "--to", "ypr", "-d",
        ])
        .success(),
    );
    let v = numbers(&out);
    // The exact mean is 29.678297459817509535…°: within an ulp (the circular mean of the turns'
    // complex numbers, which hold the angles to half an ulp each).
    assert!(
        (v[0] - 29.678_297_459_817_51).abs() <= 29.7 * EPS && v[1..] == [0.0, 0.0],
        "{out}"
    );
    // Signs do not matter: q and −q are one rotation.
    let flipped = "qw,qx,qy,qz\n1,0,0,0\n-0.7071067811865476,0,0,-0.7071067811865476\n";
    let plain = "qw,qx,qy,qz\n1,0,0,0\n0.7071067811865476,0,0,0.7071067811865476\n";
    assert_eq!(
        stdout(&piped(&["mean"], flipped).success()),
        stdout(&piped(&["mean"], plain).success())
    );
    // Weights from a CSV column and from a JSON member; 0 leaves a record out.
    let csv = "qw,qx,qy,qz,w\n1,0,0,0,1\n0.7071067811865476,0,0,0.7071067811865476,1\n0,1,0,0,0\n";
    let json = "{\"quat\":[1,0,0,0],\"w\":1}\n{\"quat\":[0.7071067811865476,0,0,0.7071067811865476],\"w\":1}\n{\"quat\":[0,1,0,0],\"w\":0}\n";
    for input in [csv, json] {
        let out = stdout(
            &piped(
                &[
                    "mean",
                    "--weights",
                    "w",
                    "--to",
                    "rotvec",
                    "-d",
                    "-o",
                    "text",
                ],
                input,
            )
            .success(),
        );
        let v = numbers(&out);
        assert!(v[..2] == [0.0, 0.0] && (v[2] - 45.0).abs() < 1e-13, "{out}");
    }
    // Unequal weights pull the mean toward the heavier: 3:1 about one axis.
    let out = stdout(
        &piped(
            &["mean", "--weights", "w", "--to", "rotvec", "-o", "text"],
            &format!("qw,qx,qy,qz,w\n1,0,0,0,3\n{h},0,0,{h},1\n"),
        )
        .success(),
    );
    // The chordal mean of 0 and 90° with weights 3 and 1: tan 2θ = sin 90°/(3 + cos 90°).
    let want = (1.0f64 / 3.0).atan() / 2.0 * 2.0;
    assert!((numbers(&out)[2] - want).abs() < 1e-15, "{out}");
    // One record is its own mean, exactly; poses average their translations too.
    let one = stdout(&run(&["mean", "quat:0.5,0.5,0.5,0.5", "--to", "quat"]).success());
    assert_eq!(one, "0.5 0.5 0.5 0.5\n");
    let tum = "0 1 2 3 0 0 0 1\n1 3 2 3 0 0 0.7071067811865476 0.7071067811865476\n";
    let out = stdout(&piped(&["mean", "-i", "tum", "--to", "tq"], tum).success());
    let v = numbers(&out);
    assert_eq!(v[..3], [2.0, 2.0, 3.0]);
    assert!(
        (v[6] - (std::f64::consts::PI / 8.0).sin()).abs() < 1e-16,
        "{out}"
    );
    // The default output is the form read; a pose's needs --rotation-only for a rotation form.
    assert_eq!(
        numbers(&stdout(&piped(&["mean", "-i", "tum"], tum).success())).len(),
        7
    );
    let e = stderr(&piped(&["mean", "-i", "tum", "--to", "quat"], tum).code(2));
    assert!(e.contains("--rotation-only"), "{e}");
    let out = stdout(
        &piped(
            &["mean", "-i", "tum", "--to", "quat", "--rotation-only"],
            tum,
        )
        .success(),
    );
    assert_eq!(numbers(&out).len(), 4);
    // --spread: labelled in text, members in JSON, columns in CSV, in degrees with -d.
    let text = stdout(&run(&["mean", "--spread", "-d", "rz:10deg", "rz:30deg"]).success());
    assert!(
        text.starts_with("quat=") && text.contains(" max_angle=10"),
        "{text}"
    );
    let spread: Vec<f64> = text
        .split(' ')
        .skip(1)
        .map(|kv| kv.split_once('=').unwrap().1.trim().parse().unwrap())
        .collect();
    assert!(
        (spread[0] - 10.0).abs() < 1e-13 && (spread[1] - 10.0).abs() < 1e-13,
        "{text}"
    );
    assert_eq!(spread[2], 2.0);
    let csv = stdout(
        &run(&[
            "mean", "--spread", "-o", "csv", "--to", "rotvec", "rz:1", "rz:2", "rz:3",
        ])
        .success(),
    );
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("rx,ry,rz,max_angle,rms_angle,count"));
    let v: Vec<f64> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|x| x.parse().unwrap())
        .collect();
    assert!(
        (v[2] - 2.0).abs() < 1e-15 && (v[3] - 1.0).abs() < 1e-15,
        "{csv}"
    );
    assert!(
        (v[4] - (2.0f64 / 3.0).sqrt()).abs() < 1e-15 && v[5] == 3.0,
        "{csv}"
    );
}

#[test]
fn mean_refuses_what_has_no_mean() {
    // Nothing to average: an empty stream, weights all 0.
    let e = stderr(&piped(&["mean", "--from", "quat"], "").code(1));
    assert!(e.contains("no rotations to average"), "{e}");
    let e = stderr(&piped(&["mean", "--weights", "w"], "qw,qx,qy,qz,w\n1,0,0,0,0\n").code(1));
    assert!(e.contains("weights all 0"), "{e}");
    // A negative weight, or one that is no number, is an error of its record.
    let e = stderr(
        &piped(
            &["mean", "--weights", "w"],
            "qw,qx,qy,qz,w\n1,0,0,0,1\n1,0,0,0,-2\n",
        )
        .code(1),
    );
    assert!(
        e.contains("line 3: a weight is at least 0 and finite, not -2"),
        "{e}"
    );
    let e = stderr(
        &piped(
            &["mean", "--weights", "w"],
            "qw,qx,qy,qz,w\n1,0,0,0,heavy\n",
        )
        .code(1),
    );
    assert!(e.contains("line 2: column w:"), "{e}");
    let e = stderr(&piped(&["mean", "--weights", "w"], "qw,qx,qy,qz,w\n1,0,0,0,2deg\n").code(1));
    assert!(e.contains("no unit"), "{e}");
    // --on-error skip leaves the bad record out and says so.
    let a = piped(
        &[
            "mean",
            "--weights",
            "w",
            "--on-error",
            "skip",
            "--to",
            "quat",
        ],
        "qw,qx,qy,qz,w\n1,0,0,0,1\n0,1,0,0,-1\n",
    )
    .success();
    // (In the input's format: CSV in, CSV out.)
    assert_eq!(stdout(&a), "qw,qx,qy,qz\n1,0,0,0\n");
    // A weight column that is not there; a JSON object without the member.
    let e = stderr(
        &piped(
            &["mean", "--weights", "weight"],
            "qw,qx,qy,qz,w\n1,0,0,0,1\n",
        )
        .code(1),
    );
    assert!(e.contains("no column 'weight'"), "{e}");
    let e = stderr(&piped(&["mean", "--weights", "w"], "{\"quat\":[1,0,0,0]}\n").code(1));
    assert!(e.contains("no \"w\" key"), "{e}");
    // Rotations half a turn apart have no single mean; barely separated ones are warned about.
    let e = stderr(&run(&["mean", "rz:0", "rz:180deg"]).code(1));
    assert!(e.contains("no single mean"), "{e}");
    let a = run(&["mean", "rz:0", "rz:179.99999deg"]).success();
    assert!(stderr(&a).contains("barely determined"), "{}", stderr(&a));
    // What the command line cannot mean.
    for (args, input, says) in [
        (
            &["mean", "--weights", "w", "rz:1"][..],
            "",
            "literals are weighed alike",
        ),
        (
            &["mean", "--from", "quat", "rz:1"],
            "",
            "--from is for the stream",
        ),
        (&["mean", "rz:1", "-"], "", "- is not one"),
        (
            &["mean", "--weights", "w", "--from", "quat"],
            "1 0 0 0\n",
            "text has no names",
        ),
        (
            &["mean", "--weights", "w", "-i", "tum"],
            "0 0 0 0 0 0 0 1\n",
            "no weight",
        ),
        (
            &["mean", "rz:1", "--to", "all"],
            "",
            "--to all is for rot convert",
        ),
    ] {
        let e = stderr(&piped(args, input).code(2));
        assert!(e.contains(says), "{args:?}: {e}");
    }
}

#[test]
fn slerp_steps_poses_formats_and_refusals() {
    // --steps N: the fractions k/(N−1), the same numbers as the T given.
    let steps = stdout(
        &run(&[
            "slerp",
            "rz:10deg",
            "rx:170deg",
            "--steps",
            "5",
            "--to",
            "rotvec",
        ])
        .success(),
    );
    let given = stdout(
        &run(&[
            "slerp",
            "rz:10deg",
            "rx:170deg",
            "0",
            "0.25",
            "0.5",
            "0.75",
            "1",
            "--to",
            "rotvec",
        ])
        .success(),
    );
    assert_eq!(steps, given);
    assert_eq!(steps.lines().count(), 5);
    // The shorter arc: from 10° to 350° about z through 0.
    let out =
        stdout(&run(&["slerp", "rz:10deg", "rz:350deg", "0.5", "--to", "ypr", "-d"]).success());
    assert!(numbers(&out)[0].abs() < 1e-13, "{out}");
    // Halfway between rotations 1e-12 apart, to their relative precision.
    let out = stdout(&run(&["slerp", "rz:0", "rz:1e-12", "0.5", "--to", "rotvec"]).success());
    let z = numbers(&out)[2];
    assert!((z - 5e-13).abs() <= 4.0 * EPS * 5e-13, "{out}");
    // Half a turn apart, the arc taken is said.
    let a = run(&["slerp", "rz:0", "rx:180deg", "0.5", "--to", "rotvec"]).success();
    assert!(stderr(&a).contains("half a turn apart"), "{}", stderr(&a));
    assert_eq!(numbers(&stdout(&a))[1..], [0.0, 0.0]);
    // Poses: the rotation by slerp, the translation linearly.
    let out = stdout(
        &run(&[
            "slerp",
            "tq:0,0,0,1,0,0,0",
            "tq:2,4,-6,0,0,0,1",
            "0.25",
            "--to",
            "tq",
        ])
        .success(),
    );
    let v = numbers(&out);
    assert_eq!(v[..3], [0.5, 1.0, -1.5]);
    assert!(
        (2.0 * v[6].atan2(v[3]) - std::f64::consts::FRAC_PI_4).abs() < 1e-15,
        "{out}"
    );
    // Between poses the default output is tq; a rotation form drops the translation only when
    // told to.
    let out = stdout(&run(&["slerp", "tq:0,0,0,1,0,0,0", "rz:1", "0.5"]).success());
    assert_eq!(numbers(&out).len(), 7, "{out}");
    let e = stderr(&run(&["slerp", "tq:0,0,0,1,0,0,0", "rz:1", "0.5", "--to", "quat"]).code(2));
    assert!(e.contains("--rotation-only"), "{e}");
    // A trajectory output numbers the poses, and says so.
    for args in [
        &["slerp", "rz:0", "rz:1", "--steps", "3", "-o", "tum"][..],
        &["random", "-n", "3", "--seed", "1", "-o", "tum"],
        &["mean", "rz:0", "rz:1", "-o", "euroc"],
    ] {
        let a = run(args).success();
        assert!(
            stderr(&a).contains("has no timestamps"),
            "{args:?}: {}",
            stderr(&a)
        );
    }
    // CSV and JSON say each record's fraction.
    let csv = stdout(
        &run(&[
            "slerp", "rz:0", "rz:90deg", "--steps", "3", "-o", "csv", "--to", "ypr", "-d",
        ])
        .success(),
    );
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some("t,yaw,pitch,roll"));
    assert!(lines.nth(2).unwrap().starts_with("1,90,"), "{csv}");
    let json = stdout(
        &run(&[
            "slerp", "rz:0", "rz:90deg", "0.5", "-o", "json", "--to", "quat",
        ])
        .success(),
    );
    assert!(json.starts_with("{\"t\":0.5,\"quat\":["), "{json}");
    // What it refuses, and why.
    for (args, says) in [
        (
            &["slerp", "rz:0", "rz:1", "1.5"][..],
            "from 0 to 1, not 1.5",
        ),
        (&["slerp", "rz:0", "rz:1", "-0.5"], "from 0 to 1, not -0.5"),
        (&["slerp", "rz:0", "rz:1", "half"], "T: "),
        (&["slerp", "rz:0", "rz:1"], "or --steps N"),
        (
            &["slerp", "rz:0", "rz:1", "--steps", "1"],
            "--steps is at least 2",
        ),
        (
            &["slerp", "rz:0", "rz:1", "0.5", "--steps", "3"],
            "drop the T values, or --steps",
        ),
        (&["slerp", "rz:0", "-", "0.5"], "- is not one"),
        (
            &["slerp", "rz:0", "rz:1", "0.5", "--to", "all"],
            "--to all is for rot convert",
        ),
    ] {
        let e = stderr(&run(args).code(2));
        assert!(e.contains(says), "{args:?}: {e}");
    }
}

/// The Kolmogorov–Smirnov distance between the samples and the distribution function `cdf`.
fn ks(mut samples: Vec<f64>, cdf: impl Fn(f64) -> f64) -> f64 {
    samples.sort_by(f64::total_cmp);
    let n = samples.len() as f64;
    samples
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            let f = cdf(x);
            (f - i as f64 / n).abs().max(((i + 1) as f64 / n - f).abs())
        })
        .fold(0.0, f64::max)
}

/// The angles and axes of `rot random` drawn with `extra` options.
fn draws(extra: &[&str]) -> (Vec<f64>, Vec<[f64; 3]>) {
    let mut args = vec!["random", "-n", "20000", "--to", "axis-angle"];
    args.extend(extra);
    let out = stdout(&run(&args).success());
    out.lines()
        .map(|l| {
            let v = numbers(l);
            (v[3], [v[0], v[1], v[2]])
        })
        .unzip()
}

/// The angle of a uniform rotation has the distribution (θ − sin θ)/π; its axis is uniform on the
/// sphere (z uniform in [−1, 1], the azimuth in (−π, π]). With fixed seeds the test cannot be flaky:
/// the bound is the 1% critical value 1.63/√n, which a wrong distribution (the angle uniform, say:
/// D ≈ 0.2) passes nowhere near.
#[test]
fn random_rotations_are_uniform_and_reproducible() {
    let pi = std::f64::consts::PI;
    let bound = 1.63 / 20000f64.sqrt();
    for seed in ["1", "2026"] {
        let (angles, axes) = draws(&["--seed", seed]);
        let d = ks(angles.clone(), |t| (t - t.sin()) / pi);
        assert!(d < bound, "seed {seed}: angle D = {d}");
        assert!(ks(angles, |t| t / pi) > 0.1);
        let d = ks(axes.iter().map(|a| a[2]).collect(), |z| (z + 1.0) / 2.0);
        assert!(d < bound, "seed {seed}: axis z D = {d}");
        let d = ks(axes.iter().map(|a| a[1].atan2(a[0])).collect(), |p| {
            (p + pi) / (2.0 * pi)
        });
        assert!(d < bound, "seed {seed}: azimuth D = {d}");
    }
    // Within A of the identity, uniformly: (θ − sin θ)/(A − sin A), by both ways of drawing (a small
    // bound and a large one).
    for (max, a) in [("10deg", 10f64.to_radians()), ("2.5", 2.5), ("1e-6", 1e-6)] {
        let (angles, _) = draws(&["--seed", "3", "--max-angle", max]);
        assert!(angles.iter().all(|&t| t <= a * (1.0 + 1e-15)), "{max}");
        // (θ − sin θ) for small θ by its series, θ³/6 (1 − θ²/20).
        let f = |t: f64| {
            if t < 1e-3 {
                t.powi(3) / 6.0 * (1.0 - t * t / 20.0)
            } else {
                t - t.sin()
            }
        };
        let d = ks(angles, |t| f(t) / f(a));
        assert!(d < bound, "--max-angle {max}: D = {d}");
    }
    // The same seed gives the same bytes, these on every platform; another seed others.
    let once = stdout(&run(&["random", "-n", "5", "--seed", "1"]).success());
    assert_eq!(
        once,
        stdout(&run(&["random", "-n", "5", "--seed", "1"]).success())
    );
    assert!(once.starts_with(
        "0.19502867267030388 0.8392325821404361 -0.16512809839964274 0.4799845841579432\n"
    ));
    assert_ne!(
        once,
        stdout(&run(&["random", "-n", "5", "--seed", "2"]).success())
    );
    // Unseeded runs differ; every quaternion is unit with w ≥ 0.
    assert_ne!(
        stdout(&run(&["random", "-n", "3"]).success()),
        stdout(&run(&["random", "-n", "3"]).success())
    );
    for l in stdout(&run(&["random", "-n", "1000", "--seed", "9"]).success()).lines() {
        let q = numbers(l);
        let n: f64 = q.iter().map(|x| x * x).sum();
        assert!(q[0] >= 0.0 && (n - 1.0).abs() < 4.0 * EPS, "{l}");
    }
    assert_eq!(stdout(&run(&["random", "-n", "0"]).success()), "");
    // A bound of half a turn or more bounds nothing: said, and the draws are those of no bound.
    let a = run(&["random", "-n", "3", "--seed", "4", "--max-angle", "180deg"]).success();
    assert!(
        stderr(&a).contains("every rotation is within"),
        "{}",
        stderr(&a)
    );
    assert_eq!(
        stdout(&a),
        stdout(&run(&["random", "-n", "3", "--seed", "4"]).success())
    );
    // Forms and formats as any command writes them.
    let csv = stdout(
        &run(&[
            "random", "-n", "2", "--seed", "1", "--to", "ypr", "-d", "-o", "csv",
        ])
        .success(),
    );
    assert!(
        csv.starts_with("yaw,pitch,roll\n") && csv.lines().count() == 3,
        "{csv}"
    );
    for (args, says) in [
        (&["random", "--max-angle", "0"][..], "an angle above 0"),
        (&["random", "--max-angle", "-1deg"], "an angle above 0"),
        (&["random", "--max-angle", "wide"], "--max-angle: "),
        (&["random", "--to", "all"], "--to all is for rot convert"),
        (&["random", "--file", "x.csv"], "--file"),
    ] {
        let e = stderr(&run(args).code(2));
        assert!(e.contains(says), "{args:?}: {e}");
    }
}

/// Each fixture set of pairs as CSV (ax,ay,az,bx,by,bz and w where it has weights): the rotation
/// within 4 ε of the exact one (mpmath, from exactly these floats; Horn's quaternion of the exact
/// sums, or the smallest rotation for one pair), the ill-conditioned sets too (vectors within 1e-6 of
/// a line, where scipy is 1e-4 rad off; one pair π − 1e-9 apart, 1e-7 rad off in scipy); the
/// translation within 8 ε of the points' size, the scale within 8 ε, the rms residual to rounding.
#[test]
fn align_vectors_is_exact_on_random_sets_and_the_hard_cases() {
    let cases = fixture("align/expected.jsonl");
    assert!(cases.len() >= 40);
    for case in &cases {
        let name = case["name"].as_str().unwrap();
        let mode = case["mode"].as_str().unwrap();
        let w = case["weights"].as_array().map(|_| floats(&case["weights"]));
        let (a, b) = (case["a"].as_array().unwrap(), case["b"].as_array().unwrap());
        let mut csv = String::from("ax,ay,az,bx,by,bz");
        csv.push_str(if w.is_some() { ",w\n" } else { "\n" });
        let mut size = 0.0f64;
        for (i, (a, b)) in a.iter().zip(b).enumerate() {
            let (a, b) = (floats(a), floats(b));
            size = size.max(a.iter().chain(&b).fold(0.0, |m, x| m.max(x.abs())));
            let values: Vec<String> = a.iter().chain(&b).map(|v| format!("{v:?}")).collect();
            csv.push_str(&values.join(","));
            if let Some(w) = &w {
                csv.push_str(&format!(",{:?}", w[i]));
            }
            csv.push('\n');
        }
        let mut args = vec!["align-vectors", "-o", "json", "-q"];
        if w.is_some() {
            args.extend(["--weights", "w"]);
        }
        match mode {
            "points" => args.extend(["--points", "--to", "tq"]),
            "scale" => args.extend(["--points", "--scale", "--to", "tq"]),
            _ => {}
        }
        let out: serde_json::Value =
            serde_json::from_str(&stdout(&piped(&args, &csv).success())).unwrap();
        let (q, t) = match mode {
            "vectors" => (floats(&out["quat"]), vec![0.0; 3]),
            _ => {
                let tq = floats(&out["tq"]);
                (tq[3..].to_vec(), tq[..3].to_vec())
            }
        };
        let e = angle(&q, &floats(&case["exact"]));
        assert!(
            e <= 4.0 * EPS,
            "{name}: {} ε from the exact rotation",
            e / EPS
        );
        if !case["scipy"].is_null() {
            let scipy = floats(&case["scipy"]);
            let exact = floats(&case["exact"]);
            assert!(
                angle(&q, &scipy) <= angle(&scipy, &exact) + 4.0 * EPS,
                "{name}"
            );
        }
        let scale = case["scale"].as_f64().unwrap();
        if mode == "scale" {
            let c = out["scale"].as_f64().unwrap();
            assert!(
                (c - scale).abs() <= 8.0 * EPS * scale,
                "{name}: scale {c} vs {scale}"
            );
        }
        for (g, x) in t.iter().zip(floats(&case["translation"])) {
            assert!(
                (g - x).abs() <= 8.0 * EPS * scale.max(1.0) * size,
                "{name}: t {t:?}"
            );
        }
        let (rms, exact) = (out["rms"].as_f64().unwrap(), case["rms"].as_f64().unwrap());
        assert!(
            (rms - exact).abs() <= 16.0 * EPS * scale.max(1.0) * size,
            "{name}: rms {rms} vs {exact}"
        );
    }
}

#[test]
fn align_vectors_inputs_outputs_and_refusals() {
    // One pair as VALUES: the smallest rotation taking b to a; its residual on stderr with text.
    let a = run(&[
        "align-vectors",
        "0",
        "1",
        "0",
        "2",
        "0",
        "0",
        "--to",
        "axis-angle",
        "-d",
    ])
    .success();
    assert_eq!(stdout(&a), "0 0 1 90\n");
    assert!(
        stderr(&a).contains("rms residual") && stderr(&a).contains("over 1 pair\n"),
        "{}",
        stderr(&a)
    );
    // Pairs from CSV, JSON and text give one rotation; CSV and JSON hold the rms.
    let csv = "ax,ay,az,bx,by,bz\n0,1,0,1,0,0\n0,0,1,0,0,1\n";
    let json = "{\"a\":[0,1,0],\"b\":[1,0,0]}\n{\"a\":[0,0,1],\"b\":[0,0,1]}\n";
    let text = "0 1 0 1 0 0\n0 0 1 0 0 1\n";
    let want = "0.7071067811865475 0 0 0.7071067811865475\n";
    for input in [csv, json, text] {
        let out = stdout(&piped(&["align-vectors", "-q", "-o", "text"], input).success());
        assert_eq!(out, want, "{input}");
    }
    // CSV in, CSV out (and JSON likewise), with the rms.
    assert_eq!(
        stdout(&piped(&["align-vectors"], csv).success()),
        "qw,qx,qy,qz,rms\n0.7071067811865475,0,0,0.7071067811865475,0\n"
    );
    let out = stdout(&piped(&["align-vectors"], json).success());
    assert!(
        out.starts_with("{\"quat\":[0.7071067811865475,0,0,0.7071067811865475],\"rms\":0"),
        "{out}"
    );
    // Weights: a pair of weight 0 is left out; an inconsistent pair pulls as its weight says.
    let weighted = "ax,ay,az,bx,by,bz,w\n0,1,0,1,0,0,1\n0,0,1,0,0,1,1\n1,0,0,1,0,0,0\n";
    assert_eq!(
        stdout(
            &piped(
                &["align-vectors", "-q", "--weights", "w", "-o", "text"],
                weighted
            )
            .success()
        ),
        want
    );
    // Points: the translation too; with --scale the scale first.
    let points = "0 0 0 1 2 3\n1 0 0 1 3 3\n0 2 0 -1 2 3\n0 0 3 1 2 6\n";
    let out = stdout(
        &piped(
            &["align-vectors", "--points", "-q", "--to", "t-euler", "-d"],
            points,
        )
        .success(),
    );
    let v = numbers(&out);
    assert!(
        v.iter()
            .zip([-2.0, 1.0, -3.0, -90.0, 0.0, 0.0])
            .all(|(a, b)| (a - b).abs() < 1e-13),
        "{out}"
    );
    let doubled = "0 0 0 1 2 3\n2 0 0 1 3 3\n0 4 0 -1 2 3\n0 0 6 1 2 6\n";
    let out = stdout(
        &piped(
            &["align-vectors", "--points", "--scale", "-q", "-o", "json"],
            doubled,
        )
        .success(),
    );
    let out: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert!(
        (out["scale"].as_f64().unwrap() - 2.0).abs() <= 4.0 * EPS,
        "{out}"
    );
    let tq = floats(&out["tq"]);
    assert!(
        tq[..3]
            .iter()
            .zip([-4.0, 2.0, -6.0])
            .all(|(a, b)| (a - b).abs() < 1e-14),
        "{out}"
    );
    // Parallel vectors fix no turn about their line: said, and the smallest rotation given.
    let a = piped(
        &["align-vectors", "--to", "rotvec"],
        "1 0 0 0 0 1\n2 0 0 0 0 3\n",
    )
    .success();
    assert!(stderr(&a).contains("are parallel"), "{}", stderr(&a));
    let v = numbers(&stdout(&a));
    assert!(
        (v[1] - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && v[0] == 0.0 && v[2] == 0.0,
        "{v:?}"
    );
    // Nearly on a line: warned. Opposite vectors: the half turn taken is named.
    let a = piped(&["align-vectors"], "1 0 0 1 0 0\n1 1e-5 0 1 0 1e-5\n").success();
    assert!(stderr(&a).contains("nearly on a line"), "{}", stderr(&a));
    let a = run(&["align-vectors", "-1", "0", "0", "1", "0", "0"]).success();
    assert!(
        stderr(&a).contains("point opposite ways") && stderr(&a).contains("0,0,1"),
        "{}",
        stderr(&a)
    );
    assert_eq!(stdout(&a), "0 0 0 1\n");
    // What has no alignment: input errors (exit 1).
    for (args, input, says) in [
        (&["align-vectors"][..], "", "no pairs to align"),
        (
            &["align-vectors", "--points"],
            "1 2 3 4 5 6\n",
            "1 is too few",
        ),
        (
            &["align-vectors", "--points"],
            "0 0 0 0 0 0\n1 1 1 1 1 1\n2 2 2 2 2 2\n",
            "lie on a line",
        ),
        (&["align-vectors"], "0 0 0 1 0 0\n", "has a zero vector"),
        (
            &["align-vectors"],
            "1 0 0 1 0\n",
            "a and b take 6 values (ax ay az bx by bz), got 5",
        ),
        (
            &["align-vectors", "--weights", "w"],
            "ax,ay,az,bx,by,bz,w\n1,0,0,1,0,0,-1\n",
            "line 2: a weight is at least 0",
        ),
        (
            &["align-vectors", "--weights", "w"],
            "ax,ay,az,bx,by,bz,w\n1,0,0,1,0,0,0\n",
            "weights all 0",
        ),
        (
            &["align-vectors"],
            "ax,ay,az,bx,by\n1,0,0,1,0\n",
            "no column 'bz'",
        ),
        (&["align-vectors"], "{\"a\":[1,0,0]}\n", "no \"b\" key"),
        (&["align-vectors"], "1 0 0 1deg 0 0\n", "no unit"),
    ] {
        let e = stderr(&piped(args, input).code(1));
        assert!(e.contains(says), "{args:?} {input:?}: {e}");
    }
    // What the command line cannot mean: usage errors (exit 2).
    for (args, input, says) in [
        (&["align-vectors", "--scale"][..], "", "--points"),
        (
            &["align-vectors", "--weights", "w"],
            "1 0 0 1 0 0\n",
            "text has no names",
        ),
        (
            &["align-vectors", "--points", "--to", "quat"],
            "0 0 0 0 0 0\n1 0 0 0 1 0\n0 1 0 -1 0 0\n",
            "--rotation-only",
        ),
        (
            &["align-vectors", "-o", "tum"],
            "1 0 0 1 0 0\n",
            "not a trajectory",
        ),
        (
            &["align-vectors", "-i", "tum"],
            "0 0 0 0 0 0 0 1\n",
            "and this reads a",
        ),
    ] {
        let e = stderr(&piped(args, input).code(2));
        assert!(e.contains(says), "{args:?}: {e}");
    }
}

/// The rotation vector of `literal`, through `rot compose`.
fn rotvec_of(literal: &str, extra: &[&str]) -> Vec<f64> {
    let mut args = vec!["compose", literal, "--to", "rotvec"];
    args.extend(extra);
    numbers(&stdout(&run(&args).success()))
}

#[test]
fn from_to_and_look_at_literals() {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let quat = |literal: &str, extra: &[&str]| {
        let mut args = vec!["compose", literal, "--to", "quat"];
        args.extend(extra);
        numbers(&stdout(&run(&args).success()))
    };
    // from-to: the smallest rotation taking u to v, whatever their lengths.
    assert_eq!(quat("from-to:1,0,0,0,1,0", &[]), [h, 0.0, 0.0, h]);
    assert_eq!(quat("from-to:2,0,0,0,3,0", &[]), [h, 0.0, 0.0, h]);
    assert_eq!(quat("from-to:0,0,1,0,0,7", &[]), [1.0, 0.0, 0.0, 0.0]);
    // Directions 1e-12 apart keep their relative precision; π − 1e-9 apart, the angle and axis.
    let v = rotvec_of("from-to:1,0,0,1,1e-12,0", &[]);
    assert!(
        v[..2] == [0.0, 0.0] && (v[2] - 1e-12).abs() <= 2.0 * EPS * 1e-12,
        "{v:?}"
    );
    let out = stdout(&run(&["compose", "from-to:1,0,0,-1,1e-9,0", "--to", "axis-angle"]).success());
    let v = numbers(&out);
    assert_eq!(v[..3], [0.0, 0.0, 1.0], "{out}");
    let want = std::f64::consts::PI - 1e-9;
    assert!((v[3] - want).abs() <= 2.0 * EPS * want, "{out}");
    // R u is along v, to rounding, for directions of all kinds.
    let mut rng = common::Rng::new(15);
    for _ in 0..200 {
        let (u, w) = (rng.unit_vector(), rng.unit_vector());
        let s = rng.log_uniform(-3.0, 3.0);
        let literal = format!(
            "from-to:{:?},{:?},{:?},{:?},{:?},{:?}",
            u[0],
            u[1],
            u[2],
            s * w[0],
            s * w[1],
            s * w[2]
        );
        let values: Vec<String> = u.iter().map(|x| format!("{x:?}")).collect();
        let mut args = vec!["apply", literal.as_str()];
        args.extend(values.iter().map(String::as_str));
        let got = numbers(&stdout(&run(&args).success()));
        let e: f64 = got
            .iter()
            .zip(w)
            .map(|(g, w)| (g - w).powi(2))
            .sum::<f64>()
            .sqrt();
        assert!(e <= 8.0 * EPS, "{literal}: {got:?}");
    }
    // look-at: forward is the body's x, up its z (FLU), in the world axes read.
    assert_eq!(quat("look-at:0,5,0,0,0.2,1", &[]), [h, 0.0, 0.0, h]);
    let m = |literal: &str, extra: &[&str]| {
        let mut args = vec!["compose", literal, "--to", "matrix"];
        args.extend(extra);
        numbers(&stdout(&run(&args).success()))
    };
    assert_eq!(
        m("look-at:1,0,0,0,0,1", &[]),
        [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    );
    // An OpenCV camera (x right, y down, z forward) looking along the world's x.
    let camera = [0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0];
    assert_eq!(m("look-at:1,0,0,0,0,1", &["--body", "flu:opencv"]), camera);
    // Built in --body's FROM axes, the same frame: re-expressed to FLU, the identity.
    assert_eq!(
        m("look-at:1,0,0,0,0,1", &["--body", "opencv:flu"]),
        m("look-at:1,0,0,0,0,1", &[])
    );
    // In NED, level and facing north: an FLU body is rolled half a turn from NED's FRD.
    let out = stdout(
        &run(&[
            "compose",
            "look-at:1,0,0,0,0,-1",
            "--world",
            "ned:ned",
            "--to",
            "ypr",
            "-d",
        ])
        .success(),
    );
    assert_eq!(numbers(&out), [0.0, 0.0, 180.0], "{out}");
    // An up direction that is not square to forward: its part across forward.
    let v = m("look-at:1,1,0,0,0.5,1", &[]);
    let s = std::f64::consts::FRAC_1_SQRT_2;
    assert!(
        (v[0] - s).abs() < 1e-15 && (v[3] - s).abs() < 1e-15 && v[6].abs() < 1e-15,
        "{v:?}"
    );
    let z = [-0.25, 0.25, 1.0].map(|c: f64| c / 1.125f64.sqrt());
    assert!(
        [v[2], v[5], v[8]]
            .iter()
            .zip(z)
            .all(|(a, b)| (a - b).abs() < 1e-15),
        "{v:?}"
    );
    // rot convert reads values, and says where literals go.
    let e = stderr(&run(&["convert", "from-to:1,0,0,0,1,0", "--to", "quat"]).code(2));
    assert!(
        e.contains("rot compose from-to:1,0,0,0,1,0 --to FORM converts it"),
        "{e}"
    );
    // What they refuse.
    for (literal, says) in [
        ("from-to:1,0,0,-2,0,0", "point opposite ways"),
        ("from-to:0,0,0,1,0,0", "zero vector"),
        ("from-to:1,0,0", "6 values, got 3"),
        ("from-to:1,0,0,0,1deg,0", "take no unit"),
        ("look-at:1,0,0,2,0,0", "parallel to forward"),
        ("look-at:1,0,0,0,0,0", "up direction is the zero vector"),
        (
            "look-at:1,0,0,0,1",
            "forward and up (fx fy fz ux uy uz): 6 values, got 5",
        ),
    ] {
        let e = stderr(&run(&["compose", literal]).code(1));
        assert!(e.contains(says), "{literal}: {e}");
    }
}

/// The quaternions of turns by `degrees` about `axis`, one a line.
fn turns(axis: [f64; 3], degrees: impl Iterator<Item = f64>) -> String {
    degrees
        .map(|d| {
            let (s, c) = (d.to_radians() / 2.0).sin_cos();
            format!(
                "{c:?} {:?} {:?} {:?}\n",
                s * axis[0],
                s * axis[1],
                s * axis[2]
            )
        })
        .collect()
}

#[test]
fn euler_continuity_unwraps_turns_and_keeps_the_nearer_branch() {
    let rows = |out: &str| -> Vec<Vec<f64>> { out.lines().map(numbers).collect() };
    // A yaw of two whole turns: 0 to 720° rather than back and forth across ±180°.
    let yaw = turns([0.0, 0.0, 1.0], (0..=16).map(|k| 45.0 * k as f64));
    let args = [
        "convert",
        "--from",
        "quat",
        "--to",
        "ypr",
        "-d",
        "--euler-continuity",
    ];
    let out = rows(&stdout(&piped(&args, &yaw).success()));
    for (k, r) in out.iter().enumerate() {
        assert!(
            (r[0] - 45.0 * k as f64).abs() < 1e-12 && r[1] == 0.0 && r[2] == 0.0,
            "{k}: {r:?}"
        );
    }
    // Pitch over the top: 0 to 360° on the other branch, where the plain output turns back at 90°
    // with yaw and roll jumping by 180°.
    let pitch = turns([0.0, 1.0, 0.0], (0..=12).map(|k| 30.0 * k as f64));
    let plain = rows(&stdout(&piped(&args[..6], &pitch).success()));
    assert!(
        (plain[4][0] - 180.0).abs() < 1e-12 && (plain[4][1] - 60.0).abs() < 1e-12,
        "{plain:?}"
    );
    let out = rows(&stdout(
        &piped(&[&args[..], &["-q"]].concat(), &pitch).success(),
    ));
    for (k, r) in out.iter().enumerate() {
        assert!((r[1] - 30.0 * k as f64).abs() < 1e-12, "{k}: {r:?}");
        assert!(r[0].abs() < 1e-12 && r[2].abs() < 1e-12, "{k}: {r:?}");
    }
    // Radians too; values by axis (Unreal's order, two counted the other way); a proper sequence.
    let rad = rows(&stdout(
        &piped(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "ypr",
                "--euler-continuity",
                "-q",
            ],
            &pitch,
        )
        .success(),
    ));
    assert!(
        (rad[12][1] - std::f64::consts::TAU).abs() < 1e-12,
        "{rad:?}"
    );
    let by_axis = rows(&stdout(
        &piped(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "euler",
                "-d",
                "--angle-order=-y,z,-x",
                "--euler-continuity",
                "-q",
            ],
            &pitch,
        )
        .success(),
    ));
    for (k, r) in by_axis.iter().enumerate() {
        assert!(
            (r[0] + 30.0 * k as f64).abs() < 1e-12 && r[1].abs() < 1e-12,
            "{k}: {r:?}"
        );
    }
    let roll = turns([1.0, 0.0, 0.0], (0..=12).map(|k| 30.0 * k as f64));
    let zxz = rows(&stdout(
        &piped(
            &[
                "convert",
                "--from",
                "quat",
                "--to",
                "ZXZ",
                "-d",
                "--euler-continuity",
                "-q",
            ],
            &roll,
        )
        .success(),
    ));
    for (k, r) in zxz.iter().enumerate() {
        assert!((r[1] - 30.0 * k as f64).abs() < 1e-12, "{k}: {r:?}");
    }
    // t-euler: the angles after the translation; several outputs keep their own last angles.
    let poses: String = turns([0.0, 0.0, 1.0], (0..=8).map(|k| 60.0 * k as f64))
        .lines()
        .map(|q| format!("1 2 3 {q}\n"))
        .collect();
    let out = rows(&stdout(
        &piped(
            &[
                "convert",
                "--from",
                "tq",
                "--to",
                "t-euler,rpy",
                "-d",
                "--euler-continuity",
                "--rotation-only",
            ],
            &poses,
        )
        .success(),
    ));
    for (k, r) in out.iter().enumerate() {
        assert_eq!(r[..3], [1.0, 2.0, 3.0]);
        assert!(
            (r[3] - 60.0 * k as f64).abs() < 1e-12 && (r[8] - 60.0 * k as f64).abs() < 1e-12,
            "{k}: {r:?}"
        );
    }
    // Each record alone is unchanged: the first record, and rot convert of one set of values.
    let one = [
        "convert", "--from", "quat", "--to", "ypr", "-d", "0", "0", "1", "0",
    ];
    let with = stdout(&run(&[&one[..], &["--euler-continuity"]].concat()).success());
    assert_eq!(with, stdout(&run(&one).success()));
}

/// The fixture's poses (tests/fixtures/twist/make.py: random ones, φ from 0 to 1e-16 and near and
/// at π, translations along and across the axis) to exponential coordinates and back: φ within 8 ε
/// of the exact one (relative to |φ| where it is small), v within 8 ε of its size; the exact twist
/// read back gives the pose within 8 ε.
#[test]
fn twist_is_exact_near_zero_and_half_a_turn() {
    let cases = fixture("twist/expected.jsonl");
    assert!(cases.len() >= 60);
    let text = |v: &[f64]| v.iter().map(|x| format!("{x:?}")).collect::<Vec<_>>();
    let size = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    for case in &cases {
        let name = case["name"].as_str().unwrap();
        let (q, t, exact) = (
            floats(&case["q"]),
            floats(&case["t"]),
            floats(&case["exact"]),
        );
        let mut args = vec![
            "convert".to_string(),
            "--from".into(),
            "tq".into(),
            "--to".into(),
            "twist".into(),
        ];
        args.extend(text(&t).into_iter().chain(text(&q)));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let got = numbers(&stdout(&run(&args).success()));
        let (phi, v) = (&got[..3], &got[3..]);
        let dphi = size(
            &phi.iter()
                .zip(&exact[..3])
                .map(|(a, b)| a - b)
                .collect::<Vec<_>>(),
        );
        assert!(
            dphi <= 8.0 * EPS * size(&exact[..3]).max(1e-300),
            "{name}: φ {phi:?} vs {:?}",
            &exact[..3]
        );
        let dv = size(
            &v.iter()
                .zip(&exact[3..])
                .map(|(a, b)| a - b)
                .collect::<Vec<_>>(),
        );
        assert!(
            dv <= 8.0 * EPS * size(&exact[3..]).max(size(&t)),
            "{name}: v {v:?} vs {:?}",
            &exact[3..]
        );
        // And back: the exact twist gives the pose.
        let mut args = vec![
            "convert".to_string(),
            "--from".into(),
            "twist".into(),
            "--to".into(),
            "tq".into(),
        ];
        args.extend(text(&exact));
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let back = numbers(&stdout(&run(&args).success()));
        assert!(angle(&back[3..], &q) <= 8.0 * EPS, "{name}: q {back:?}");
        let dt = size(
            &back[..3]
                .iter()
                .zip(&t)
                .map(|(a, b)| a - b)
                .collect::<Vec<_>>(),
        );
        assert!(dt <= 8.0 * EPS * size(&t), "{name}: t {back:?} vs {t:?}");
    }
    // Named columns and keys; degrees; a rotation is a twist with v = 0.
    let csv = stdout(
        &run(&[
            "convert", "--from", "tq", "--to", "twist", "-o", "csv", "1", "2", "3", "1", "0", "0",
            "0",
        ])
        .success(),
    );
    assert_eq!(csv, "rx,ry,rz,vx,vy,vz\n0,0,0,1,2,3\n");
    let read = stdout(
        &piped(
            &["convert", "--to", "tq"],
            "rx,ry,rz,vx,vy,vz\n0,0,0,1,2,3\n",
        )
        .success(),
    );
    assert!(
        read.starts_with("tx,ty,tz,qw,qx,qy,qz\n1,2,3,1,0,0,0"),
        "{read}"
    );
    let json = stdout(&piped(&["convert", "--to", "tq"], "{\"twist\":[0,0,0,1,2,3]}\n").success());
    assert!(json.starts_with("{\"tq\":[1,2,3,1,0,0,0]"), "{json}");
    let deg = stdout(
        &run(&[
            "convert",
            "--from",
            "twist",
            "--to",
            "axis-angle",
            "-d",
            "--rotation-only",
            "0",
            "0",
            "90deg",
            "1",
            "0",
            "0",
        ])
        .success(),
    );
    assert_eq!(deg, "0 0 1 90\n");
    let e = stderr(
        &run(&[
            "convert", "--from", "twist", "--to", "tq", "0", "0", "1", "1", "0", "1deg",
        ])
        .code(1),
    );
    assert!(e.contains("value 6"), "{e}");
}
