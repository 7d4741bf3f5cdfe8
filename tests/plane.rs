//! Rotations and poses in the plane (issue 16): the bar of the planar forms against a double-double
//! reference (θ → complex → θ, θ → matrix2 → θ, lifting to every form in space and back, the
//! composition of planar poses, the circular mean; angles near 0, ±π/2, ±π and tiny ones with
//! relative precision), and every form, literal, command, warning and error of the plane through the
//! real binary.

mod common;

use common::cli::{numbers, ok, piped, run, stderr, stdout};
use common::dd::{dd, Dd, PI};
use proptest::prelude::*;
use rot::form::{Form, FormOptions, QuatOrder};
use rot::rotation::{EulerSequence, Pose};
use rot::value::Value;

const EPS: f64 = f64::EPSILON;

fn options() -> FormOptions {
    FormOptions::default()
}

/// The pose of `values` in `form`.
fn read(form: Form, values: &[f64]) -> Pose {
    let values: Vec<Value> = values.iter().map(|&x| Value::plain(x)).collect();
    form.read(&values, &options()).unwrap().pose
}

/// The values of `pose` in `form`.
fn write(form: Form, pose: &Pose) -> Vec<f64> {
    let mut out = vec![0.0; form.value_count()];
    form.write(pose, EPS, &options(), &mut out).unwrap();
    out
}

/// θ through `form` and back to an angle.
fn through(form: Form, theta: f64) -> f64 {
    let there = write(form, &read(Form::Angle, &[theta]));
    write(Form::Angle, &read(form, &there))[0]
}

/// |a − b| for angles, exact for doubles this close (Sterbenz), the way round a turn where they
/// straddle ±π.
fn apart(a: f64, b: f64) -> f64 {
    let d = (dd(a) - dd(b)).abs();
    let turn = PI * 2.0;
    if d.hi > 3.0 {
        (turn - d).abs().to_f64()
    } else {
        d.to_f64()
    }
}

/// The bar: 2 ε of the angle for angles below 1 (relative precision), 2 ε above.
fn bar(theta: f64) -> f64 {
    2.0 * EPS * theta.abs().min(1.0)
}

/// Angles in (−π, π]: uniform, next to 0, ±π/2 and ±π, and tiny (subnormal too).
fn theta() -> impl Strategy<Value = f64> {
    let near = prop::sample::select(vec![
        0.0,
        std::f64::consts::FRAC_PI_2,
        -std::f64::consts::FRAC_PI_2,
        std::f64::consts::PI,
        -std::f64::consts::PI,
    ]);
    prop_oneof![
        -std::f64::consts::PI..std::f64::consts::PI,
        (near, -16.0f64..-1.0, -1.0f64..1.0)
            .prop_map(|(base, e, u)| base + u * 10f64.powf(e))
            .prop_filter("in (−π, π]", |t| t.abs() <= std::f64::consts::PI),
        (-320.0f64..-1.0, any::<bool>()).prop_map(|(e, neg)| {
            let t = 10f64.powf(e);
            if neg {
                -t
            } else {
                t
            }
        }),
        Just(std::f64::consts::PI),
        Just(f64::from_bits(1)),
    ]
}

/// (cos θ, sin θ) exactly (double-double) of a double θ.
fn exact_cs(theta: f64) -> (Dd, Dd) {
    let (s, c) = dd(theta).sin_cos();
    (c, s)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4000))]

    /// θ → complex within 2 ε (sin θ with relative precision for tiny θ), and back to θ.
    #[test]
    fn angles_go_to_complex_numbers_and_back(t in theta()) {
        let cs = write(Form::Complex, &read(Form::Angle, &[t]));
        let (c, s) = exact_cs(t);
        prop_assert!((dd(cs[0]) - c).abs().to_f64() <= 2.0 * EPS, "{t}: {cs:?}");
        prop_assert!((dd(cs[1]) - s).abs().to_f64() <= 2.0 * EPS * s.abs().to_f64().min(1.0), "{t}: {cs:?}");
        let back = through(Form::Complex, t);
        prop_assert!(apart(back, t) <= bar(t), "{t} -> {back}");
        // (−fl(π) is a turn just inside (−π, π].)
        prop_assert!((-std::f64::consts::PI..=std::f64::consts::PI).contains(&back));
    }

    /// θ → matrix2 → θ, and the matrix is [c −s; s c] of the complex number.
    #[test]
    fn angles_go_to_matrices_and_back(t in theta()) {
        let m = write(Form::Matrix2, &read(Form::Angle, &[t]));
        let cs = write(Form::Complex, &read(Form::Angle, &[t]));
        prop_assert_eq!(m, vec![cs[0], -cs[1], cs[1], cs[0]]);
        let back = through(Form::Matrix2, t);
        prop_assert!(apart(back, t) <= bar(t), "{t} -> {back}");
    }

    /// Lifted to each form in space and projected back, θ is what it was, within 2 ε (relative
    /// for tiny angles whose half angle, which a quaternion holds, is a normal number).
    #[test]
    fn angles_lift_to_space_and_back(
        t in theta().prop_filter("a normal half angle", |t| t.abs() >= 4.0 * f64::MIN_POSITIVE),
    ) {
        for form in [
            Form::Quat(QuatOrder::ScalarFirst),
            Form::Rotvec,
            Form::AxisAngle,
            Form::Matrix,
            Form::Euler(EulerSequence::ZYX, None),
            Form::Euler(EulerSequence::RPY, None),
        ] {
            let back = through(form, t);
            prop_assert!(apart(back, t) <= bar(t), "{form}: {t} -> {back}");
        }
    }

    /// The product of planar poses against the exact one: the angle within 2 ε, the translation
    /// within 2 ε of |t₁| + |t₂|.
    #[test]
    fn planar_poses_compose_exactly(
        t1 in theta(), t2 in theta(), xy in prop::array::uniform4(-1e3f64..1e3),
    ) {
        let a = read(Form::Pose2, &[xy[0], xy[1], t1]);
        let b = read(Form::Pose2, &[xy[2], xy[3], t2]);
        let out = write(Form::Pose2, &a.compose(&b));
        let (c, s) = exact_cs(t1);
        let x = dd(xy[0]) + c * dd(xy[2]) - s * dd(xy[3]);
        let y = dd(xy[1]) + s * dd(xy[2]) + c * dd(xy[3]);
        let scale = xy.iter().map(|v| v.abs()).sum::<f64>().max(f64::MIN_POSITIVE);
        prop_assert!((dd(out[0]) - x).abs().to_f64() <= 2.0 * EPS * scale, "{out:?}");
        prop_assert!((dd(out[1]) - y).abs().to_f64() <= 2.0 * EPS * scale, "{out:?}");
        // θ₁ + θ₂ exactly, brought into (−π, π].
        let mut sum = dd(t1) + dd(t2);
        if sum.hi > std::f64::consts::PI { sum = sum - PI * 2.0 }
        if sum.hi <= -std::f64::consts::PI { sum = sum + PI * 2.0 }
        let d = (dd(out[2]) - sum).abs();
        let error = d.to_f64().min((PI * 2.0 - d).to_f64());
        // Within 2 ε, relative for tiny angles (to the larger of the two: their sum may cancel).
        prop_assert!(error <= bar(t1.abs().max(t2.abs())), "{t1} + {t2} -> {}", out[2]);
    }

    /// The mean of angles is their circular mean, atan2(Σ sin θ, Σ cos θ), within 2 ε.
    #[test]
    fn the_mean_of_angles_is_the_circular_mean(ts in prop::collection::vec(-3.0f64..3.0, 2..20)) {
        let mut mean = rot::rotation::Mean::default();
        for &t in &ts {
            mean.add(&read(Form::Angle, &[t]), 1.0).unwrap();
        }
        let Ok(average) = mean.average() else { return Ok(()) };
        let out = write(Form::Complex, &average.pose);
        let (mut c, mut s) = (dd(0.0), dd(0.0));
        for &t in &ts {
            let (ct, st) = exact_cs(t);
            c = c + ct;
            s = s + st;
        }
        let r = (c * c + s * s).sqrt();
        // sin of the angle between the mean and (Σc, Σs): out × (C, S)/R.
        let cross = ((dd(out[0]) * s - dd(out[1]) * c) / r).abs().to_f64();
        // Its error is about ε over the spread (R/n), as any mean's.
        let spread = (r / dd(ts.len() as f64)).to_f64();
        prop_assert!(cross <= 2.0 * EPS / spread, "{ts:?}: {out:?}");
    }
}

#[test]
fn half_turns_and_the_range_of_angles() {
    // The half turn is +π whatever the sign of the zero sine; −fl(π) is just inside (−π, π].
    assert_eq!(
        ok(&["convert", "--from", "complex", "--to", "angle", "-1", "-0"]),
        "3.141592653589793\n"
    );
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "angle",
            "--to",
            "angle",
            "-3.141592653589793"
        ]),
        "-3.141592653589793\n"
    );
    assert_eq!(
        ok(&["convert", "--from", "angle", "--to", "angle", "-d", "-180"]),
        "180\n"
    );
    // Past a turn, into the range.
    assert_eq!(
        ok(&["convert", "--from", "angle", "--to", "angle", "-d", "270"]),
        "-90\n"
    );
    // Degrees are reduced exactly: quarter turns are exact in every planar form.
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "angle",
            "-d",
            "--to",
            "complex,matrix2",
            "90"
        ]),
        "0 1 0 -1 1 0\n"
    );
}

#[test]
fn every_planar_form_converts_to_every_other() {
    let pose = "1.5 -2 30deg";
    let every = "pose2,pose2-matrix,angle,complex,matrix2";
    let out = ok(&[
        "convert",
        "--from",
        "pose2",
        "--to",
        every,
        "-d",
        "--rotation-only",
        "1.5",
        "-2",
        "30deg",
    ]);
    let v = numbers(&out);
    let (c, s) = (3f64.sqrt() / 2.0, 0.5);
    let want = [
        1.5, -2.0, 30.0, c, -s, 1.5, s, c, -2.0, 0.0, 0.0, 1.0, 30.0, c, s, c, -s, s, c,
    ];
    assert_eq!(v.len(), want.len(), "{pose}: {out}");
    for (a, b) in v.iter().zip(want) {
        assert!((a - b).abs() <= 4.0 * EPS * b.abs().max(1.0), "{out}");
    }
    // Each reads back to the same pose.
    for (form, values) in [("pose2-matrix", &v[3..12]), ("pose2", &v[..3])] {
        let text: Vec<String> = values.iter().map(|x| x.to_string()).collect();
        let mut args = vec!["convert", "--from", form, "--to", "pose2", "-d"];
        args.extend(text.iter().map(String::as_str));
        assert_eq!(numbers(&ok(&args)), v[..3].to_vec(), "{form}");
    }
}

#[test]
fn planar_forms_lift_to_space_and_project_back() {
    // pose2 → tq: z = 0, the rotation about z.
    let tq = numbers(&ok(&[
        "convert", "--from", "pose2", "--to", "tq", "1", "2", "90deg",
    ]));
    let h = std::f64::consts::FRAC_1_SQRT_2;
    assert_eq!(tq, vec![1.0, 2.0, 0.0, h, 0.0, 0.0, h]);
    // And back, from a form in space that is in the plane.
    assert_eq!(
        ok(&[
            "convert",
            "--from",
            "tq",
            "--to",
            "pose2",
            "-d",
            "1",
            "2",
            "0",
            &h.to_string(),
            "0",
            "0",
            &h.to_string()
        ]),
        "1 2 90\n"
    );
    assert_eq!(
        ok(&["convert", "--from", "ypr", "--to", "angle", "-d", "30", "0", "0"]),
        "30\n"
    );
}

#[test]
fn what_is_not_in_the_plane_is_refused_or_projected() {
    let e = stderr(
        &run(&[
            "convert", "--from", "ypr", "--to", "angle", "-d", "10", "5", "0",
        ])
        .code(1),
    );
    assert!(e.contains("not in the plane: it tilts z by 5°"), "{e}");
    assert!(e.contains("pitch 5"), "{e}");
    assert!(e.contains("add --project"), "{e}");
    let e = stderr(
        &run(&[
            "convert", "--from", "tq", "--to", "pose2", "1", "2", "0.5", "1", "0", "0", "0",
        ])
        .code(1),
    );
    assert!(e.contains("is 0.5 off the plane (tz)"), "{e}");
    // With --project: the yaw kept, the roll and pitch (and height) named.
    let a = run(&[
        "convert",
        "--from",
        "t-euler",
        "--to",
        "pose2",
        "-d",
        "--project",
        "1",
        "2",
        "0.5",
        "10",
        "5",
        "3",
    ])
    .success();
    assert_eq!(numbers(&stdout(&a))[..2], [1.0, 2.0]);
    assert!((numbers(&stdout(&a))[2] - 10.0).abs() < 1e-12);
    let e = stderr(&a);
    assert!(e.contains("projected to the plane (--project)"), "{e}");
    assert!(
        e.contains("roll 0.05236 rad (3°) and pitch 0.08727 rad (5°)") && e.contains("tz = 0.5"),
        "{e}"
    );
    // Within --tolerance, no word: a tilt of 1e-9 rad.
    assert_eq!(
        ok(&["convert", "--from", "rpy", "--to", "angle", "1e-9", "0", "0.5"]),
        "0.5\n"
    );
    // --strict makes the projection an error.
    run(&[
        "convert",
        "--from",
        "ypr",
        "--to",
        "angle",
        "--project",
        "--strict",
        "1",
        "0.1",
        "0",
    ])
    .code(1);
}

#[test]
fn planar_values_are_validated_as_in_space() {
    let a = run(&[
        "convert", "--from", "complex", "--to", "angle", "-d", "0", "2",
    ])
    .success();
    assert_eq!(stdout(&a), "90\n");
    assert!(
        stderr(&a).contains("complex number norm is 2 (off 1 by 1"),
        "{}",
        stderr(&a)
    );
    let e = stderr(&run(&["convert", "--from", "complex", "--to", "angle", "0", "0"]).code(1));
    assert!(e.contains("the complex number is zero"), "{e}");
    let a = run(&[
        "convert", "--from", "matrix2", "--to", "angle", "1", "-0.1", "0", "1",
    ])
    .success();
    assert!((numbers(&stdout(&a))[0] - 0.05f64.atan()).abs() < 1e-16);
    assert!(
        stderr(&a).contains("matrix is not orthogonal"),
        "{}",
        stderr(&a)
    );
    let e = stderr(
        &run(&[
            "convert", "--from", "matrix2", "--to", "angle", "1", "0", "0", "-1",
        ])
        .code(1),
    );
    assert!(e.contains("its determinant is -1 (a reflection)"), "{e}");
    let e = stderr(
        &run(&[
            "convert",
            "--from",
            "pose2-matrix",
            "--to",
            "pose2",
            "1",
            "0",
            "1",
            "0",
            "1",
            "2",
            "0",
            "0",
            "2",
        ])
        .code(1),
    );
    assert!(
        e.contains("the last row of a planar pose must be 0 0 1, got 0 0 2"),
        "{e}"
    );
    let e = stderr(
        &run(&[
            "convert", "--from", "pose2", "--to", "angle", "1", "nan", "0",
        ])
        .code(1),
    );
    assert!(e.contains("not a finite number"), "{e}");
    let e = stderr(
        &run(&[
            "convert", "--from", "complex", "--to", "angle", "1", "0", "0",
        ])
        .code(1),
    );
    assert!(e.contains("complex takes 2 values (c s), got 3"), "{e}");
    let e = stderr(&run(&["convert", "--from", "complex", "--to", "angle", "1", "0deg"]).code(1));
    assert!(e.contains("is not an angle and takes no unit"), "{e}");
    // An angle past a turn in radians is most often degrees.
    let a = run(&["convert", "--from", "angle", "--to", "angle", "90"]).success();
    assert!(stderr(&a).contains("read as radians"), "{}", stderr(&a));
}

#[test]
fn check_reports_planar_values() {
    assert_eq!(
        ok(&["check", "--from", "complex", "0.6", "0.8"]),
        "valid=true norm=1 theta=0.9272952180016123\n"
    );
    let a = run(&["check", "--from", "matrix2", "1", "0.1", "0", "1"]).code(1);
    assert!(
        stdout(&a).starts_with("valid=false orthogonality="),
        "{}",
        stdout(&a)
    );
    assert!(
        stderr(&a).contains("not a rotation within the tolerance"),
        "{}",
        stderr(&a)
    );
    let a = run(&["check", "--from", "matrix2", "0", "1", "1", "0"]).code(1);
    assert!(stdout(&a).contains("det=-1"), "{}", stdout(&a));
}

#[test]
fn planar_streams_are_read_by_their_names() {
    // CSV: the columns name the form (pose2 over angle, whose column it includes).
    let csv = "t,x,y,theta\n0.5,1,2,0.5\n1.5,3,4,-0.25\n";
    assert_eq!(
        stdout(&piped(&["convert", "--to", "pose2-matrix", "--precision", "3"], csv).success()),
        "t,m11,m12,x,m21,m22,y,p31,p32,p33\n0.5,0.878,-0.479,1,0.479,0.878,2,0,0,1\n1.5,0.969,0.247,3,-0.247,0.969,4,0,0,1\n"
    );
    for (header, line, form) in [
        ("theta", "0.5", "angle"),
        ("c,s", "0.6,0.8", "complex"),
        ("m11,m12,m21,m22", "0.6,-0.8,0.8,0.6", "matrix2"),
        (
            "m11,m12,x,m21,m22,y,p31,p32,p33",
            "0.6,-0.8,1,0.8,0.6,2,0,0,1",
            "pose2-matrix",
        ),
    ] {
        let out =
            stdout(&piped(&["convert", "--to", form], &format!("{header}\n{line}\n")).success());
        assert_eq!(out, format!("{header}\n{line}\n"), "{form}");
    }
    // JSON: the keys after the forms' names.
    let json = "{\"angle\": 0.5}\n{\"complex\": [0.6, 0.8]}\n";
    let out = stdout(&piped(&["convert", "--to", "angle"], &json[..15]).success());
    assert_eq!(out, "{\"angle\":0.5}\n");
    let out = stdout(
        &piped(
            &["convert", "--to", "pose2_matrix"],
            "{\"pose2\": {\"x\": 1, \"y\": 2, \"theta\": 0}}\n",
        )
        .success(),
    );
    assert_eq!(out, "{\"pose2_matrix\":[[1,0,1],[0,1,2],[0,0,1]]}\n");
    let out = stdout(
        &piped(
            &["convert", "--to", "pose2"],
            "{\"matrix2\": [[0, -1], [1, 0]]}\n",
        )
        .success(),
    );
    assert!(out.starts_with("{\"pose2\":[0,0,1.57079632679"), "{out}");
}

#[test]
fn planar_values_round_trip_through_text_csv_and_json_to_the_bit() {
    let values = [
        ("angle", "-2.0943951023931957"),
        ("complex", "-0.4999999999999998 -0.8660254037844387"),
        (
            "matrix2",
            "0.28366218546322625 0.9589242746631385 -0.9589242746631385 0.28366218546322625",
        ),
        ("pose2", "1e-300 -7.25 3.141592653589793"),
        (
            "pose2-matrix",
            "-1 -1.2246467991473532e-16 5 1.2246467991473532e-16 -1 6 0 0 1",
        ),
    ];
    for (form, text) in values {
        let expected = ok(&["convert", "--from", form, "--to", form, text]);
        assert_eq!(expected.trim(), text, "{form}: text to itself");
        for format in ["csv", "json"] {
            let there = stdout(
                &piped(
                    &["convert", "--from", form, "--to", form, "-o", format],
                    text,
                )
                .success(),
            );
            let back = stdout(&piped(&["convert", "--to", form, "-o", "text"], &there).success());
            assert_eq!(back, expected, "{form} through {format}: {there}");
        }
    }
}

#[test]
fn literals_of_the_plane() {
    for (literal, want) in [
        ("angle:30deg", "30"),
        ("theta:30deg", "30"),
        ("complex:0.8660254037844386,0.5", "30"),
        ("matrix2:0,-1,1,0", "90"),
        ("pose2:1,2,45deg", "1 2 45"),
        ("pose2-matrix:0,-1,1,1,0,2,0,0,1", "1 2 90"),
        ("inv:angle:30deg", "-30"),
    ] {
        let to = if want.contains(' ') { "pose2" } else { "angle" };
        assert_eq!(
            ok(&["compose", literal, "-d", "--to", to]).trim(),
            want,
            "{literal}"
        );
    }
    // Each written in its own form where --to names none.
    assert_eq!(ok(&["compose", "matrix2:0,-1,1,0"]), "0 -1 1 0\n");
    let e = stderr(&run(&["compose", "pose2:1,2"]).code(1));
    assert!(e.contains("pose2 takes 3 values (x y theta), got 2"), "{e}");
}

#[test]
fn compose_and_invert_in_the_plane() {
    // The product of complex numbers (§3.3.1), and of planar poses.
    assert_eq!(ok(&["compose", "complex:0,1", "complex:0,1"]), "-1 0\n");
    assert_eq!(ok(&["compose", "angle:30deg", "angle:45deg", "-d"]), "75\n");
    assert_eq!(
        ok(&["compose", "pose2:1,0,90deg", "pose2:1,0,0", "-d"]),
        "1 1 90\n"
    );
    // Mixed forms in the plane: pose2 (or angle); with a literal in space, a quaternion.
    assert_eq!(
        ok(&["compose", "angle:90deg", "pose2:1,0,0", "-d"]),
        "0 1 90\n"
    );
    assert_eq!(ok(&["compose", "angle:90deg", "rz:90deg"]), "0 0 0 1\n");
    // A stream of angles (text names no form: the planar literal's is read).
    assert_eq!(
        stdout(&piped(&["compose", "angle:1", "-"], "0.5\n1\n").success()),
        "1.5\n2\n"
    );
    assert_eq!(
        stdout(&piped(&["invert", "--from", "pose2", "-d"], "1 0 90\n").success()),
        "0 1 -90\n"
    );
}

#[test]
fn apply_moves_points_of_the_plane() {
    assert_eq!(ok(&["apply", "pose2:1,2,90deg", "1", "0"]), "1 3\n");
    assert_eq!(
        ok(&["apply", "pose2:1,2,90deg", "--vector", "1", "0"]),
        "0 1\n"
    );
    assert_eq!(
        stdout(&piped(&["apply", "angle:90deg"], "x,y\n1,0\n0,1\n").success()),
        "x,y\n0,1\n-1,0\n"
    );
    let e = stderr(&run(&["apply", "pose2:1,2,90deg", "1", "0", "0"]).code(1));
    assert!(
        e.contains("a vector of the plane takes 2 values (x y), got 3"),
        "{e}"
    );
}

#[test]
fn diff_gives_the_signed_angle_in_the_plane() {
    assert_eq!(
        ok(&[
            "diff",
            "angle:10deg",
            "angle:-20deg",
            "-d",
            "--precision",
            "9"
        ]),
        "-30\n"
    );
    assert_eq!(
        ok(&[
            "diff",
            "pose2:0,0,10deg",
            "pose2:3,4,-20deg",
            "-d",
            "-o",
            "csv",
            "--precision",
            "9"
        ]),
        "theta,distance\n-30,5\n"
    );
    // Across ±π, the short way.
    assert_eq!(
        ok(&[
            "diff",
            "angle:170deg",
            "angle:-170deg",
            "-d",
            "--precision",
            "9"
        ]),
        "20\n"
    );
    // With a rotation in space, the angle and axis of space.
    assert_eq!(
        ok(&["diff", "angle:10deg", "rz:-20deg", "-d", "--precision", "9"]),
        "30 0 0 -1\n"
    );
    let e = stderr(&run(&["diff", "angle:0", "angle:10deg", "--max-angle", "5deg"]).code(1));
    assert!(e.contains("exceeds --max-angle 5deg"), "{e}");
}

#[test]
fn mean_slerp_and_random_in_the_plane() {
    // The circular mean, across ±π.
    assert_eq!(
        ok(&["mean", "angle:170deg", "angle:-170deg", "-d"]),
        "180\n"
    );
    assert_eq!(
        ok(&[
            "mean",
            "pose2:0,0,10deg",
            "pose2:2,2,20deg",
            "-d",
            "--precision",
            "9"
        ]),
        "1 1 15\n"
    );
    let e = stderr(&run(&["mean", "angle:0", "angle:180deg"]).code(1));
    assert!(e.contains("no single mean"), "{e}");
    // Slerp: linear in θ along the shorter arc.
    assert_eq!(
        ok(&[
            "slerp",
            "angle:170deg",
            "angle:-170deg",
            "0.25",
            "0.5",
            "-d",
            "--precision",
            "9"
        ]),
        "175\n180\n"
    );
    // Random turns about z: within --max-angle, the same for the same seed, about z in space too.
    let a = ok(&[
        "random",
        "-n",
        "200",
        "--seed",
        "3",
        "--to",
        "angle",
        "-d",
        "--max-angle",
        "10deg",
    ]);
    assert_eq!(
        a,
        ok(&[
            "random",
            "-n",
            "200",
            "--seed",
            "3",
            "--to",
            "angle",
            "-d",
            "--max-angle",
            "10deg"
        ])
    );
    let angles = numbers(&a);
    assert_eq!(angles.len(), 200);
    assert!(angles.iter().all(|t| t.abs() <= 10.0));
    assert!(angles.iter().any(|t| *t < -5.0) && angles.iter().any(|t| *t > 5.0));
    for line in ok(&["random", "-n", "20", "--seed", "4", "--to", "quat,angle"]).lines() {
        let v = numbers(line);
        assert_eq!((v[1], v[2]), (0.0, 0.0), "{line}");
    }
}

#[test]
fn euler_continuity_unwraps_planar_angles() {
    assert_eq!(
        stdout(
            &piped(
                &[
                    "convert",
                    "--from",
                    "angle",
                    "-d",
                    "--to",
                    "angle",
                    "--euler-continuity"
                ],
                "170\n179\n-175\n-160\n"
            )
            .success()
        ),
        "170\n179\n185\n200\n"
    );
}

#[test]
fn help_man_pages_and_completions_list_the_planar_forms() {
    let help = ok(&["convert", "--help"]);
    for name in [
        "angle",
        "complex",
        "matrix2",
        "pose2,",
        "pose2-matrix",
        "--project",
    ] {
        assert!(help.contains(name), "{name}");
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let man = std::fs::read_to_string(root.join("man/rot-convert.1")).unwrap();
    assert!(
        man.contains("pose2\\-matrix") && man.contains("matrix2"),
        "man page"
    );
    let bash = std::fs::read_to_string(root.join("completions/rot.bash")).unwrap();
    assert!(
        bash.contains("pose2-matrix") && bash.contains("complex"),
        "completions"
    );
}

#[test]
fn angles_come_back_to_the_bit() {
    // Through angle and pose2, inverted and composed: the angle given, negated, summed once.
    for t in [
        "0.03810703212573863",
        "0.05",
        "-3.141592653589793",
        "1e-300",
        "5e-324",
    ] {
        assert_eq!(
            ok(&["convert", "--from", "angle", "--to", "angle", t]).trim(),
            t
        );
        assert_eq!(
            ok(&["convert", "--from", "pose2", "--to", "pose2", "1", "2", t]).trim(),
            format!("1 2 {t}")
        );
    }
    assert_eq!(
        ok(&["convert", "--from", "angle", "--to", "angle", "-d", "1"]),
        "1\n"
    );
    assert_eq!(ok(&["invert", "--from", "angle", "0.05"]), "-0.05\n");
    assert_eq!(ok(&["compose", "angle:0.05", "angle:0.05"]), "0.1\n");
    assert_eq!(ok(&["compose", "angle:10deg", "angle:20deg", "-d"]), "30\n");
    assert_eq!(ok(&["diff", "angle:10deg", "angle:350deg", "-d"]), "-20\n");
    assert_eq!(
        ok(&["slerp", "angle:10deg", "angle:350deg", "0.25", "-d"]),
        "5\n"
    );
    // A turn about z given in space is held in the plane too.
    assert_eq!(
        ok(&["convert", "--from", "angle", "-d", "--to", "ypr", "30"]),
        "30 0 0\n"
    );
}

#[test]
fn extreme_values_in_the_plane() {
    // Complex numbers past 1e300 and below 1e-300 are scaled first: no overflow, no lost digits.
    for v in [
        ["1.5e308", "1.5e308"],
        ["1e300", "1e300"],
        ["1e-310", "1e-310"],
    ] {
        let a = run(&[
            "convert", "--from", "complex", "--to", "complex", v[0], v[1],
        ])
        .success();
        assert_eq!(
            stdout(&a),
            "0.7071067811865476 0.7071067811865476\n",
            "{v:?}"
        );
    }
    let a = run(&[
        "convert", "--from", "complex", "--to", "angle", "--", "-1.7e308", "1e308",
    ]);
    assert!((numbers(&stdout(&a.success()))[0] - 1e308f64.atan2(-1.7e308)).abs() < 1e-15);
    // A matrix too large for ‖MᵀM − I‖ to be a number is not orthogonal.
    run(&[
        "convert", "--strict", "--from", "matrix2", "--to", "angle", "1e200", "-1e200", "1e200",
        "1e200",
    ])
    .code(1);
    // The height is bounded absolutely: 40 m is dropped at no scale.
    let e = stderr(
        &run(&[
            "convert", "--from", "tq", "--to", "pose2", "500000", "5000000", "40", "1", "0", "0",
            "0",
        ])
        .code(1),
    );
    assert!(e.contains("is 40 off the plane (tz)"), "{e}");
    // A CSV of x, y, z and theta is not read as pose2, which would drop z.
    let e = stderr(&piped(&["convert", "--to", "tq"], "x,y,z,theta\n1,2,3,0.5\n").code(1));
    assert!(e.contains("the header has a column z too"), "{e}");
    // Text compared with a planar literal is read in its form.
    assert_eq!(
        stdout(&piped(&["diff", "angle:0", "-"], "0.5\n").success()),
        "0.5\n"
    );
    // A height alone dropped with --project is named alone.
    let e = stderr(
        &run(&[
            "convert",
            "--from",
            "tq",
            "--to",
            "pose2",
            "--project",
            "1",
            "2",
            "3",
            "1",
            "0",
            "0",
            "0",
        ])
        .success(),
    );
    assert!(
        e.contains("dropped the height tz = 3") && !e.contains("roll"),
        "{e}"
    );
}

#[test]
fn planar_trajectories_are_streams_as_any_other() {
    let dir = common::cli::tempdir();
    let (mut gt, mut est) = (
        String::from("timestamp,x,y,theta\n"),
        String::from("timestamp,x,y,theta\n"),
    );
    let (mut gt_tum, mut est_tum) = (String::new(), String::new());
    for i in 0..40 {
        let t = f64::from(i) * 0.1;
        let (x, y, th) = (t.cos(), t.sin(), (t * 0.5).sin());
        let (ex, ey, eth) = (x + 0.01 * (7.0 * t).sin(), y + 0.01, th + 0.001);
        gt.push_str(&format!("{t},{x},{y},{th}\n"));
        est.push_str(&format!("{t},{ex},{ey},{eth}\n"));
        let q = |a: f64| format!("0 0 {} {}", (a / 2.0).sin(), (a / 2.0).cos());
        gt_tum.push_str(&format!("{t} {x} {y} 0 {}\n", q(th)));
        est_tum.push_str(&format!("{t} {ex} {ey} 0 {}\n", q(eth)));
    }
    let write = |name: &str, text: &str| {
        let path = dir.join(name);
        std::fs::write(&path, text).unwrap();
        path.to_str().unwrap().to_string()
    };
    let (g, e) = (write("gt.csv", &gt), write("est.csv", &est));
    let (gt_t, est_t) = (write("gt.tum", &gt_tum), write("est.tum", &est_tum));
    // The same errors as the trajectories lifted to TUM files (within their quaternions' rounding).
    for metric in ["ape", "rpe"] {
        let planar = ok(&[metric, &g, &e, "--precision", "9"]);
        let space = ok(&[metric, &gt_t, &est_t, "-i", "tum", "--precision", "9"]);
        assert_eq!(planar, space, "{metric}");
    }
    // Aligned in the plane, and written back as pose2.
    let aligned = ok(&["align", &g, &e, "--apply", "--precision", "6"]);
    assert!(aligned.starts_with("timestamp,x,y,theta\n0,"), "{aligned}");
    assert_eq!(aligned.lines().count(), 41);
    assert!(ok(&["check", "--trajectory", "--file", &g]).starts_with("poses=40 duration=3.9"));
}

#[test]
fn convert_to_all_shows_a_turn_about_z_in_the_plane_too() {
    let out = ok(&[
        "convert", "--from", "pose2", "--to", "all", "-d", "1", "2", "30",
    ]);
    assert!(out.starts_with("translation           1 2 0\n"), "{out}");
    assert!(
        out.contains("theta (rad, deg)      0.5235987755982989 30\n"),
        "{out}"
    );
    assert!(
        out.contains("complex (c s)         0.8660254037844386 0.5\n"),
        "{out}"
    );
    assert!(out.contains("euler ZYX (deg)       30 0 0\n"), "{out}");
    // A rotation in space that is not about z has no planar lines.
    let out = ok(&[
        "convert", "--from", "ypr", "--to", "all", "-d", "30", "10", "0",
    ]);
    assert!(!out.contains("theta") && !out.contains("complex"), "{out}");
}

#[test]
fn what_the_review_found() {
    // A passive pose2-matrix is the transformation of coordinates of the pose projected to the
    // plane: the pose projected first, then inverted.
    let projected = numbers(&ok(&[
        "convert",
        "--from",
        "t-euler",
        "--to",
        "pose2",
        "--project",
        "-q",
        "1",
        "2",
        "5",
        "0.5",
        "0.2",
        "0.1",
    ]));
    let passive = numbers(&ok(&[
        "convert",
        "--from",
        "t-euler",
        "--to",
        "pose2-matrix",
        "--project",
        "--passive",
        "-q",
        "1",
        "2",
        "5",
        "0.5",
        "0.2",
        "0.1",
    ]));
    let (c, s) = (projected[2].cos(), projected[2].sin());
    let want = [
        c,
        s,
        -(c * 1.0 + s * 2.0),
        -s,
        c,
        -(-s * 1.0 + c * 2.0),
        0.0,
        0.0,
        1.0,
    ];
    assert!(
        passive
            .iter()
            .zip(want)
            .all(|(a, b)| (a - b).abs() < 4.0 * EPS * 3.0),
        "{passive:?}"
    );
    // Frames that take z elsewhere make planar turns turns in space: diff and check say so.
    assert_eq!(
        ok(&[
            "diff",
            "angle:10deg",
            "angle:30deg",
            "-d",
            "--precision",
            "9",
            "--world",
            "flu:luf",
            "--body",
            "flu:luf"
        ]),
        "20 0 1 0\n"
    );
    assert!(
        ok(&["check", "--from", "angle", "0.5", "--world", "flu:luf", "--body", "flu:luf"])
            .contains("axis=0,1,0")
    );
    // The planar forms' names are common words: where a form in space fits as well, it is read.
    assert_eq!(
        stdout(
            &piped(
                &["convert", "--to", "ypr"],
                "t,qw,qx,qy,qz,theta\n0,1,0,0,0,0.5\n"
            )
            .success()
        ),
        "t,yaw,pitch,roll,theta\n0,0,0,0,0.5\n"
    );
    assert_eq!(
        stdout(
            &piped(
                &["convert", "--to", "ypr"],
                "{\"quat\":[1,0,0,0],\"angle\":0.5}\n"
            )
            .success()
        ),
        "{\"ypr\":[0,0,0],\"angle\":0.5}\n"
    );
    // rot diff's own report (angle and axis) is not a turn in the plane.
    let e = stderr(
        &piped(
            &["convert", "--to", "ypr"],
            "{\"angle\":0.5,\"axis\":[0,0,1]}\n",
        )
        .code(1),
    );
    assert!(e.contains("the object names no form"), "{e}");
}
