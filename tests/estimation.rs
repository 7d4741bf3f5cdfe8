//! The estimation verbs (issue 15): `rot slerp` against scipy's `Slerp`
//! (tests/fixtures/slerp/make.py keeps scipy's results), exact at its ends, and every option and
//! refusal.

mod common;

use common::cli::{numbers, run, stderr, stdout};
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
    2.0 * norm(&|a, b| a - s * b).atan2(norm(&|a, b| a + s * b))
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
    let e = stderr(&run(&["slerp", "tq:0,0,0,1,0,0,0", "rz:1", "0.5"]).code(2));
    assert!(e.contains("--rotation-only"), "{e}");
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
