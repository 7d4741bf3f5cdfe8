//! What a person types comes back exactly: the conversions of the core are rounded once, at the
//! output, so that round trips of representable values are exact and results are the correctly
//! rounded values of the exact ones (tests/fixtures/rounding.txt, from mpmath: make_rounding.py;
//! for a matrix, of its nearest rotation).

mod common;

use common::cli::{ok, piped, stdout};
use common::Rng;
use rot::form::{Form, FormOptions, QuatOrder};
use rot::rotation::{AngleUnit, EulerSequence, Pose};
use rot::value::Value;

fn options(unit: AngleUnit) -> FormOptions {
    FormOptions {
        unit,
        ..FormOptions::default()
    }
}

/// `values` read in `from` and written in `to`.
fn convert(from: Form, to: Form, values: &[f64], unit: AngleUnit) -> Vec<f64> {
    convert_to(from, &[to], values, &options(unit))
}

/// `values` read in `from` and written in each of `to`, one after the other.
fn convert_to(from: Form, to: &[Form], values: &[f64], options: &FormOptions) -> Vec<f64> {
    let values: Vec<Value> = values.iter().map(|&x| Value::plain(x)).collect();
    let pose: Pose = from
        .read(&values, options)
        .unwrap_or_else(|e| panic!("{from} {values:?}: {e}"))
        .pose;
    let mut all = Vec::new();
    for to in to {
        let mut out = vec![0.0; to.value_count()];
        to.write(&pose, f64::EPSILON, options, &mut out).unwrap();
        all.extend(out);
    }
    all
}

fn euler(seq: EulerSequence) -> Form {
    Form::Euler(seq, None)
}

/// The same angles, where ±180° (±π) are one.
fn same_angles(a: &[f64], b: &[f64], half: f64) -> bool {
    a.iter()
        .zip(b)
        .all(|(x, y)| x == y || (x.abs() == half && y.abs() == half))
}

/// Every sequence's output range on the grid of the issue: the first angle every 9°, the middle
/// every 5° from 1° inside the singularity, the third every 15°.
fn grid(seq: EulerSequence) -> Vec<[f64; 3]> {
    let middles: Vec<i32> = if seq.is_proper() {
        (1..180).step_by(5).collect()
    } else {
        (-89..90).step_by(5).collect()
    };
    let mut out = Vec::new();
    for a in (-180..180).step_by(9) {
        for &m in &middles {
            for c in (-180..180).step_by(15) {
                out.push([a as f64, m as f64, c as f64]);
            }
        }
    }
    out
}

#[test]
fn whole_degrees_come_back_exactly_in_every_sequence() {
    let mut report = String::new();
    for seq in EulerSequence::all() {
        let triples = grid(seq);
        let mut wrong = Vec::new();
        for t in &triples {
            let back = convert(euler(seq), euler(seq), t, AngleUnit::Degrees);
            if !same_angles(&back, t, 180.0) {
                wrong.push(format!("{t:?} → {back:?}"));
            }
        }
        report.push_str(&format!(
            "{seq}: {} of {} exact\n",
            triples.len() - wrong.len(),
            triples.len()
        ));
        assert!(
            wrong.is_empty(),
            "{seq}: {} of {} not exact, such as {}",
            wrong.len(),
            triples.len(),
            wrong[..wrong.len().min(3)].join("; ")
        );
    }
    print!("{report}");
}

#[test]
fn radians_with_six_decimals_come_back_exactly() {
    let mut rng = Rng::new(18);
    let lock = 1f64.to_radians();
    for seq in EulerSequence::all() {
        let (lo, hi) = if seq.is_proper() {
            (lock, std::f64::consts::PI - lock)
        } else {
            (
                -std::f64::consts::FRAC_PI_2 + lock,
                std::f64::consts::FRAC_PI_2 - lock,
            )
        };
        for n in 0..2000 {
            let decimals = 1 + n % 6;
            let round = |x: f64| {
                let k = 10f64.powi(decimals);
                (x * k).round() / k
            };
            // The outer angles inside (−π, π) and the middle inside its range, once rounded.
            let outer = |rng: &mut Rng| loop {
                let x = round(rng.range(-std::f64::consts::PI, std::f64::consts::PI));
                if x.abs() < std::f64::consts::PI {
                    break x;
                }
            };
            let mut middle = round(rng.range(lo, hi));
            while !(lo..=hi).contains(&middle) {
                middle = round(rng.range(lo, hi));
            }
            let mut t = [outer(&mut rng), middle, outer(&mut rng)];
            if n % 10 == 0 {
                t[2] = 0.0;
            }
            if n % 10 == 1 {
                t[0] = round(rng.range(-1e-3, 1e-3));
            }
            let back = convert(euler(seq), euler(seq), &t, AngleUnit::Radians);
            assert_eq!(back, t, "{seq} (radians)");
        }
    }
}

/// The units in the last place between two doubles.
fn ulps(a: f64, b: f64) -> u64 {
    let key = |x: f64| {
        let bits = x.to_bits() as i64;
        if bits < 0 {
            i64::MIN - bits
        } else {
            bits
        }
    };
    key(a).abs_diff(key(b))
}

#[test]
fn results_are_correctly_rounded() {
    let text = include_str!("fixtures/rounding.txt");
    let (mut values, mut exact, mut worst) = (0usize, 0usize, 0u64);
    let mut misses = Vec::new();
    for line in text.lines() {
        let words: Vec<&str> = line.split(' ').collect();
        let (kind, rest) = (words[0], &words[1..]);
        let unit_of = |w: &str| match w {
            "deg" => AngleUnit::Degrees,
            _ => AngleUnit::Radians,
        };
        let (unit, seq, numbers) = match kind {
            "q2m" | "m2q" | "q2c" => (AngleUnit::Radians, None, rest),
            "q2a" | "q2r" | "a2q" | "c2p" | "n2p" | "t2p" | "q2t" => {
                (unit_of(rest[0]), None, &rest[1..])
            }
            _ => (
                unit_of(rest[1]),
                Some(rest[0].parse::<EulerSequence>().unwrap()),
                &rest[2..],
            ),
        };
        let numbers: Vec<f64> = numbers.iter().map(|w| w.parse().unwrap()).collect();
        let quat = Form::Quat(QuatOrder::ScalarFirst);
        // (The plane's turns are written as their angle, complex number and quaternion.)
        let plane = &[Form::Angle, Form::Complex, quat][..];
        let (from, to, given) = match kind {
            "q2e" => (quat, &[euler(seq.unwrap())][..], 4),
            "e2q" => (euler(seq.unwrap()), &[quat][..], 3),
            "e2m" => (euler(seq.unwrap()), &[Form::Matrix][..], 3),
            "q2m" => (quat, &[Form::Matrix][..], 4),
            "q2a" => (quat, &[Form::AxisAngle][..], 4),
            "q2r" => (quat, &[Form::Rotvec][..], 4),
            "a2q" => (Form::AxisAngle, &[quat][..], 4),
            "m2q" => (Form::Matrix, &[quat][..], 9),
            "m2e" => (Form::Matrix, &[euler(seq.unwrap())][..], 9),
            "c2p" => (Form::Complex, plane, 2),
            "n2p" => (Form::Matrix2, plane, 4),
            "t2p" => (Form::Angle, &plane[1..], 1),
            "q2c" => (quat, &[Form::Complex][..], 4),
            "q2t" => (quat, &[Form::Angle][..], 4),
            _ => panic!("unknown case {line}"),
        };
        let (input, want) = numbers.split_at(given);
        // A turn in space is written in the plane by its yaw, as --project asks.
        let options = FormOptions {
            project: kind == "q2c",
            ..options(unit)
        };
        let got = convert_to(from, to, input, &options);
        for (g, w) in got.iter().zip(want) {
            values += 1;
            let u = ulps(*g, *w);
            // A value the exact result of which is 0 is 0, with either sign.
            if u == 0 || (*g == 0.0 && *w == 0.0) {
                exact += 1;
            } else {
                worst = worst.max(u);
                if misses.len() < 10 {
                    misses.push(format!("{line}: {got:?}"));
                }
            }
        }
    }
    println!(
        "{exact} of {values} values correctly rounded, the others within {worst} ulp:\n{}",
        misses.join("\n")
    );
    // Where correct rounding is out of reach (a result within 2⁻⁷⁰ of a half-way point), one ulp at
    // most.
    assert!(
        worst <= 1,
        "a value {worst} ulp off:\n{}",
        misses.join("\n")
    );
    // Every case of the fixture is correctly rounded: none lies within 2⁻⁷⁰ of a half-way point
    // (a value one ulp off is a regression, as the cases next to 1 of the plane and of
    // compositions showed).
    assert_eq!(
        exact,
        values,
        "only {exact} of {values} correctly rounded:\n{}",
        misses.join("\n")
    );
}

#[test]
fn exact_inputs_give_exact_results_on_the_command_line() {
    // The issue's own cases.
    assert_eq!(
        ok(&["convert", "--from", "ypr", "--to", "ypr", "-d", "30", "20", "10"]),
        "30 20 10\n"
    );
    assert_eq!(
        ok(&["compose", "rz:30deg", "rz:60deg", "--to", "ypr", "-d"]),
        "90 0 0\n"
    );
    // Compositions of exact angles in space, not only about one axis: a quarter turn about x
    // after the same about y, and back.
    assert_eq!(
        ok(&[
            "compose",
            "rx:90deg",
            "ry:90deg",
            "inv:ry:90deg",
            "--to",
            "ypr",
            "-d"
        ]),
        "0 0 90\n"
    );
    assert_eq!(
        ok(&[
            "compose",
            "ZYX:30deg,20deg,10deg",
            "inv:ZYX:30deg,20deg,10deg"
        ]),
        "1 0 0 0\n"
    );
    assert_eq!(
        ok(&["compose", "rz:90deg", "--to", "matrix"]),
        "0 -1 0 1 0 0 0 0 1\n"
    );
    // The plane too: the angle of 3 + 4i and its half angles are rounded once (normalizing the
    // complex number first gave the angle 0.9272952180016123 and w 0.447213595499958), and a
    // turn by 30° lifted to space has sin 15° rounded once (0.2588190451025208 from its rounded
    // cosine and sine).
    assert_eq!(
        ok(&[
            "convert",
            "-q",
            "--from",
            "complex",
            "--to",
            "angle,quat",
            "3",
            "4"
        ]),
        "0.9272952180016122 0.8944271909999159 0 0 0.4472135954999579\n"
    );
    assert_eq!(
        ok(&["convert", "--from", "angle", "-d", "--to", "quat", "30"]),
        "0.9659258262890683 0 0 0.25881904510252074\n"
    );
    // Numbers held as read (unit to 2 ε) whose products are unit to within 2⁻⁶⁰ but not 2⁻⁹⁶ are
    // normalized all the same: a composition of two complex numbers and of two quaternions, a 2×2
    // whose halves are not doubles, a complex number lifted to space (each was an ulp off).
    assert_eq!(
        ok(&[
            "compose",
            "complex:-0.3506233174239876,-0.9365165718120516",
            "complex:0.9988282033074969,0.04839649034297493",
            "--to",
            "complex"
        ]),
        "-0.3048883429565778 -0.9523881027864597\n"
    );
    assert_eq!(
        ok(&[
            "compose",
            "quat:-0.711305161915224,-0.21032524688905258,-0.5345303880662683,-0.40507471087139063",
            "quat:-0.5223732700086265,0.5065976782834243,0.46333084473462366,0.5057761238491184",
        ]),
        "0.9306586185349577 -0.3331463563815089 -0.1491776547407443 0.025180712904522038\n"
    );
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "matrix2",
            "--to",
            "complex",
            "--",
            "-0.687893459449139",
            "-0.7258116756067621",
            "0.7258116756067621",
            "-0.6878934594491392"
        ]),
        "-0.6878934594491392 0.7258116756067621\n"
    );
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "complex",
            "--to",
            "quat",
            "--",
            "0.240324275296011",
            "-0.970692661300912"
        ]),
        "0.7875037381803375 0 0 -0.6163098752672996\n"
    );
    // The gimbal example: only yaw − roll is determined, and it is −10 exactly.
    let locked = piped(
        &["convert", "--from", "ypr", "--to", "ypr", "-d", "-q"],
        "10 90 20\n",
    );
    assert_eq!(stdout(&locked), "-10 90 0\n");
}

#[test]
fn a_stream_gives_the_bytes_of_the_same_values_given_one_by_one() {
    // The same triples as CSV rows and as arguments: the same bytes, whichever way they come in.
    let rows = [
        "30,20,10",
        "-171,-84,0",
        "0.1,0.2,0.3",
        "12.5,-45.25,179.75",
    ];
    let csv = piped(
        &[
            "convert",
            "--from",
            "ypr",
            "--to",
            "quat",
            "-d",
            "-i",
            "csv",
            "-o",
            "csv",
            "--no-header",
        ],
        &(rows.join("\n") + "\n"),
    );
    let streamed: Vec<String> = stdout(&csv).lines().map(|l| l.replace(',', " ")).collect();
    for (row, line) in rows.iter().zip(&streamed) {
        let args: Vec<&str> = row.split(',').collect();
        let mut cmd = vec!["convert", "--from", "ypr", "--to", "quat", "-d", "--"];
        cmd.extend(&args);
        assert_eq!(ok(&cmd).trim(), line, "{row}");
    }
}
