//! The accuracy bar of the core, measured against double-double references.
//!
//! Error is the angle between the rotation the output values describe and the exact rotation the input
//! values describe (for a matrix, its nearest rotation), in units of f64 epsilon. Limits, from every
//! input form (a matrix, noisy or not, too: its nearest rotation is carried in double-double): 2 eps
//! (the outputs are rounded once); 3 eps for Euler angles, as three correctly rounded angles next to
//! ±π, each within 1 eps there (their ulp is 2 eps), reach about 2.2 eps together; and for tiny
//! rotations, error / angle within 4 eps for the forms other than Euler angles.
//!
//! Each set has `ROT_ACCURACY_CASES` seed rotations (default 1000), and every seed is given in every
//! input form (the 24 Euler conventions count as forms) and read back in every output form.
//! `cargo test --test accuracy -- --nocapture` prints the worst error per set and pair of forms.

mod common;

use common::reference::{angle, angle_between, exact, Mat};
use common::Rng;
use rot::form::{Form, FormOptions, QuatOrder};
use rot::rotation::{Angle, AngleUnit, EulerSequence, Pose, QuatSign, Rotation};
use rot::value::Value;
use std::collections::BTreeMap;
use std::f64::consts::{FRAC_PI_2, PI};

const EPS: f64 = f64::EPSILON;

/// The quaternion, w first.
const QUAT: Form = Form::Quat(QuatOrder::ScalarFirst);

fn cases() -> usize {
    std::env::var("ROT_ACCURACY_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(1000)
}

fn all_forms() -> Vec<Form> {
    let mut forms = vec![Form::Matrix, QUAT, Form::AxisAngle, Form::Rotvec];
    forms.extend(EulerSequence::all().map(|s| Form::Euler(s, None)));
    forms
}

fn kind(f: Form) -> &'static str {
    match f {
        Form::Matrix => "matrix",
        Form::Quat(_) => "quat",
        Form::AxisAngle => "axis-angle",
        Form::Rotvec => "rotvec",
        Form::Euler(.., None) => "euler",
        _ => unreachable!("the accuracy bar is measured on rotation forms"),
    }
}

fn is_euler(f: Form) -> bool {
    matches!(f, Form::Euler(.., None))
}

/// Values of a form, with their unit.
#[derive(Clone, Debug)]
struct Input {
    form: Form,
    values: Vec<f64>,
    degrees: bool,
}

fn options(degrees: bool) -> FormOptions {
    FormOptions {
        unit: if degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
        ..FormOptions::default()
    }
}

fn write(form: Form, r: &Rotation) -> Vec<f64> {
    let mut out = vec![0.0; form.value_count()];
    form.write(&Pose::from(*r), EPS, &options(false), &mut out)
        .expect("a form in space holds every rotation");
    out
}

/// The rotation in every form, written by the library in radians.
fn every_form(r: &Rotation) -> Vec<Input> {
    all_forms()
        .into_iter()
        .map(|form| Input {
            form,
            values: write(form, r),
            degrees: false,
        })
        .collect()
}

fn rotation(q: [f64; 4]) -> Rotation {
    Rotation::from_quat(q, 1e-5).unwrap().rotation
}

fn qmul(a: [f64; 4], b: [f64; 4]) -> [f64; 4] {
    [
        a[0] * b[0] - a[1] * b[1] - a[2] * b[2] - a[3] * b[3],
        a[0] * b[1] + a[1] * b[0] + a[2] * b[3] - a[3] * b[2],
        a[0] * b[2] - a[1] * b[3] + a[2] * b[0] + a[3] * b[1],
        a[0] * b[3] + a[1] * b[2] - a[2] * b[1] + a[3] * b[0],
    ]
}

fn turn(axis: [f64; 3], angle: f64) -> [f64; 4] {
    let (s, c) = (angle / 2.0).sin_cos();
    [c, s * axis[0], s * axis[1], s * axis[2]]
}

/// The worst error per (input kind, output kind) of a set, and the case that gave it.
#[derive(Default)]
struct Worst {
    table: BTreeMap<(String, &'static str, &'static str), (f64, String)>,
    failures: Vec<String>,
}

impl Worst {
    fn record(
        &mut self,
        input: &Input,
        output: Form,
        eps: f64,
        limit: f64,
        what: &str,
        out: &[f64],
    ) {
        let key = (what.to_string(), kind(input.form), kind(output));
        let entry = self.table.entry(key).or_insert((0.0, String::new()));
        if eps > entry.0 || eps.is_nan() {
            *entry = (
                eps,
                format!("{} {:?} → {output} {out:?}", input.form, input.values),
            );
        }
        let over = eps.is_nan() || eps > limit;
        if over && self.failures.len() < 20 {
            self.failures.push(format!(
                "{what} {eps:.2} eps > {limit}: {}{} {:?} → {output} {out:?}",
                input.form,
                if input.degrees { " (degrees)" } else { "" },
                input.values
            ));
        }
    }

    fn report(self, set: &str) {
        // One print, so that tests running side by side do not interleave their tables.
        let mut text = format!("\n{set}: worst error in eps (input → output)\n");
        for ((what, i, o), (e, case)) in &self.table {
            text.push_str(&format!(
                "  {what:<11} {i:>10} → {o:<10} {e:6.2}   {case}\n"
            ));
        }
        print!("{text}");
        assert!(
            self.failures.is_empty(),
            "{set}: {} cases over the limit:\n{}",
            self.failures.len(),
            self.failures.join("\n")
        );
    }
}

/// Checks the ranges CONVENTIONS.md gives for output values.
fn check_ranges(form: Form, v: &[f64]) {
    let ok = match form {
        Form::Quat(_) => {
            v[0] > 0.0 || (v[0] == 0.0 && v[1..].iter().find(|x| **x != 0.0) > Some(&0.0))
        }
        Form::AxisAngle => (0.0..=PI).contains(&v[3]),
        Form::Rotvec => (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt() <= PI * (1.0 + 2.0 * EPS),
        Form::Euler(seq, None) => {
            let middle = if seq.is_proper() {
                (0.0..=PI).contains(&v[1])
            } else {
                (-FRAC_PI_2..=FRAC_PI_2).contains(&v[1])
            };
            middle && v[0].abs() <= PI && v[2].abs() <= PI
        }
        Form::Matrix => true,
        _ => unreachable!("the accuracy bar is measured on rotation forms"),
    };
    assert!(
        ok && v.iter().all(|x| x.is_finite()),
        "{form} out of range: {v:?}"
    );
}

/// Measures every input against every output form.
fn measure(worst: &mut Worst, inputs: &[Input], limit: impl Fn(Form, Form) -> f64, tiny: bool) {
    for input in inputs {
        let reference: Mat = exact(input.form, &input.values, false, input.degrees);
        let values: Vec<Value> = input.values.iter().map(|&x| Value::plain(x)).collect();
        let (r, _) = input
            .form
            .read(&values, &options(input.degrees))
            .map(|read| (read.pose.rotation, read.warning))
            .unwrap_or_else(|e| panic!("{} {:?}: {e}", input.form, input.values));
        for output in all_forms() {
            let out = write(output, &r);
            check_ranges(output, &out);
            let error = angle_between(&reference, &exact(output, &out, false, false));
            worst.record(
                input,
                output,
                error / EPS,
                limit(input.form, output),
                "error",
                &out,
            );
            if tiny && !is_euler(input.form) && !is_euler(output) {
                let relative = error / angle(&reference) / EPS;
                worst.record(input, output, relative, 4.0, "error/angle", &out);
            }
        }
    }
}

fn limit(_input: Form, output: Form) -> f64 {
    // Outputs are rounded once; Euler angles next to ±π have an ulp of 2 eps, so correctly rounded
    // triples reach about 2.2 eps.
    if output.sequence().is_some() {
        3.0
    } else {
        2.0
    }
}

#[test]
fn random_rotations() {
    let mut rng = Rng::new(1);
    let mut worst = Worst::default();
    for _ in 0..cases() {
        let r = rotation(rng.quaternion());
        measure(&mut worst, &every_form(&r), limit, false);
    }
    worst.report("random rotations");
}

#[test]
fn angles_near_zero() {
    let mut rng = Rng::new(2);
    let mut worst = Worst::default();
    for _ in 0..cases() {
        let angle = rng.sign() * rng.log_uniform(-12.0, -4.0);
        let r = rotation(turn(rng.unit_vector(), angle));
        measure(&mut worst, &every_form(&r), limit, true);
    }
    worst.report("angles 1e-12..1e-4 from 0");
}

#[test]
fn angles_near_pi() {
    let mut rng = Rng::new(3);
    let mut worst = Worst::default();
    for i in 0..cases() {
        let axis = rng.unit_vector();
        let q = if i % 10 == 0 {
            // Exactly a half turn.
            [0.0, axis[0], axis[1], axis[2]]
        } else {
            turn(axis, rng.sign() * (PI - rng.log_uniform(-12.0, -4.0)))
        };
        measure(&mut worst, &every_form(&rotation(q)), limit, false);
    }
    worst.report("angles 1e-12..1e-4 from π, and π");
}

/// The 24 rotations of the cube: quarter, half and third turns about axes, face and body diagonals.
fn cube_rotations() -> Vec<[f64; 4]> {
    let h = std::f64::consts::FRAC_1_SQRT_2;
    let mut out = vec![[1.0, 0.0, 0.0, 0.0]];
    for i in 1..4 {
        let mut q = [0.0; 4];
        q[i] = 1.0;
        out.push(q);
        for s in [1.0, -1.0] {
            let mut q = [h, 0.0, 0.0, 0.0];
            q[i] = s * h;
            out.push(q);
            let mut q = [0.0; 4];
            q[i] = h;
            q[1 + i % 3] = s * h;
            out.push(q);
        }
    }
    for n in 0..8 {
        let s = |b: usize| if n >> b & 1 == 0 { 0.5 } else { -0.5 };
        out.push([0.5, s(0), s(1), s(2)]);
    }
    out
}

#[test]
fn axis_aligned_turns() {
    let cube = cube_rotations();
    assert_eq!(cube.len(), 24);
    let mut rng = Rng::new(4);
    let mut worst = Worst::default();
    for (i, q) in cube.iter().cycle().take(cases().max(24)).enumerate() {
        let q = if i < cube.len() {
            *q
        } else {
            let tiny = turn(rng.unit_vector(), rng.sign() * rng.log_uniform(-12.0, -4.0));
            qmul(*q, tiny)
        };
        measure(&mut worst, &every_form(&rotation(q)), limit, false);
    }
    // Quarter and half turns written in degrees, in every sequence.
    let quarter = [-180.0, -90.0, 0.0, 90.0, 180.0];
    for seq in EulerSequence::all() {
        let inputs: Vec<Input> = (0..125)
            .map(|n| Input {
                form: Form::Euler(seq, None),
                values: vec![quarter[n / 25], quarter[n / 5 % 5], quarter[n % 5]],
                degrees: true,
            })
            .collect();
        measure(&mut worst, &inputs, limit, false);
    }
    worst.report("axis-aligned quarter and half turns, and 1e-12..1e-4 from them");
}

#[test]
fn exact_quarter_turns_give_exact_values() {
    // rz(90°)·ry(90°) is the permutation x → −z... every entry 0 or ±1 exactly, in every form.
    let d = Angle::degrees;
    let r = Rotation::from_euler(EulerSequence::ZYX, [d(90.0), d(90.0), d(0.0)]).unwrap();
    for v in r.to_matrix().iter().flatten() {
        assert!([0.0, 1.0, -1.0].contains(v), "{:?}", r.to_matrix());
    }
    assert_eq!(r.to_quat(QuatSign::Positive), [0.5, -0.5, 0.5, 0.5]);
}

#[test]
fn gimbal_lock() {
    let mut rng = Rng::new(5);
    let mut worst = Worst::default();
    let n = cases();
    for seq in EulerSequence::all() {
        for i in 0..n {
            let (a1, a3) = (rng.range(-PI, PI), rng.range(-PI, PI));
            let high = rng.next_u64() & 1 == 0;
            let euler = if i % 10 == 0 {
                // Exactly at the singularity, which only degrees can write.
                let middle = match (seq.is_proper(), high) {
                    (true, false) => 0.0,
                    (true, true) => 180.0,
                    (false, s) => {
                        if s {
                            90.0
                        } else {
                            -90.0
                        }
                    }
                };
                Input {
                    form: Form::Euler(seq, None),
                    values: vec![a1.to_degrees(), middle, a3.to_degrees()],
                    degrees: true,
                }
            } else {
                let delta = rng.log_uniform(-12.0, -3.0);
                let middle = match (seq.is_proper(), high) {
                    (true, false) => delta,
                    (true, true) => PI - delta,
                    (false, s) => (FRAC_PI_2 - delta) * if s { 1.0 } else { -1.0 },
                };
                Input {
                    form: Form::Euler(seq, None),
                    values: vec![a1, middle, a3],
                    degrees: false,
                }
            };
            let values: Vec<Value> = euler.values.iter().map(|&x| Value::plain(x)).collect();
            let r = euler
                .form
                .read(&values, &options(euler.degrees))
                .unwrap()
                .pose
                .rotation;
            let mut inputs: Vec<Input> = every_form(&r)
                .into_iter()
                .filter(|inp| !is_euler(inp.form))
                .collect();
            inputs.push(euler);
            measure(&mut worst, &inputs, limit, false);
        }
    }
    worst.report("Euler middle angles 1e-12..1e-3 from the singularity, and at it");
}

#[test]
fn noisy_matrices() {
    let mut rng = Rng::new(6);
    let mut worst = Worst::default();
    for _ in 0..cases() {
        let r = rotation(rng.quaternion());
        let mut values = write(Form::Matrix, &r);
        for v in values.iter_mut() {
            *v += rng.range(-1.0, 1.0) * rng.log_uniform(-12.0, -7.0);
        }
        let input = Input {
            form: Form::Matrix,
            values,
            degrees: false,
        };
        measure(&mut worst, &[input], limit, false);
    }
    worst.report("noisy matrices (entries off by 1e-12..1e-7)");
}

/// The fixture that mpmath wrote: its reference rotations, and the library measured against them.
#[test]
fn mpmath_references() {
    use common::dd::Dd;
    use common::reference::quat_matrix;
    let text = include_str!("fixtures/reference.txt");
    let mut worst = Worst::default();
    let mut count = 0;
    for line in text.lines().filter(|l| !l.starts_with('#')) {
        let parts: Vec<&str> = line.split(" | ").collect();
        let head: Vec<&str> = parts[0].split(' ').collect();
        let form = match head[0] {
            "euler" => Form::Euler(head[1].parse().unwrap(), None),
            name => name
                .parse::<rot::form::FormName>()
                .unwrap()
                .resolve(EulerSequence::ZYX, false),
        };
        let degrees = head[2] == "deg";
        let values: Vec<f64> = parts[1].split(' ').map(|v| v.parse().unwrap()).collect();
        let q: Vec<Dd> = parts[2]
            .split(' ')
            .map(|p| {
                let (hi, lo) = p.split_once(',').unwrap();
                Dd {
                    hi: hi.parse().unwrap(),
                    lo: lo.parse().unwrap(),
                }
            })
            .collect();
        let mpmath = quat_matrix([q[0], q[1], q[2], q[3]]);
        // The tests' own double-double reference agrees with mpmath to far below an ulp...
        let ours = exact(form, &values, false, degrees);
        let gap = angle_between(&mpmath, &ours);
        assert!(
            gap < 1e-28,
            "{line}: double-double reference off by {gap:e} rad"
        );
        // ...and the library meets the bar against mpmath directly.
        let input = Input {
            form,
            values,
            degrees,
        };
        let vals: Vec<Value> = input.values.iter().map(|&x| Value::plain(x)).collect();
        let r = form.read(&vals, &options(degrees)).unwrap().pose.rotation;
        for output in all_forms() {
            let out = write(output, &r);
            let error = angle_between(&mpmath, &exact(output, &out, false, false)) / EPS;
            worst.record(&input, output, error, limit(form, output), "error", &out);
        }
        count += 1;
    }
    assert!(count > 1000, "{count} cases");
    worst.report("mpmath fixture");
}

/// The largest error over every output form of one input, against the double-double reference, and
/// (for tiny rotations) the largest error / angle over the forms other than Euler angles.
fn worst_of(input: &Input) -> Result<(f64, f64), String> {
    let reference = exact(input.form, &input.values, false, input.degrees);
    let values: Vec<Value> = input.values.iter().map(|&x| Value::plain(x)).collect();
    let opts = FormOptions {
        tolerance: f64::INFINITY,
        ..options(input.degrees)
    };
    let r = input
        .form
        .read(&values, &opts)
        .map_err(|e| e.to_string())?
        .pose
        .rotation;
    let (mut worst, mut worst_relative) = (0.0f64, 0.0f64);
    for output in all_forms() {
        let out = write(output, &r);
        check_ranges(output, &out);
        let error = angle_between(&reference, &exact(output, &out, false, false));
        let eps = error / EPS;
        if eps.is_nan() || eps > limit(input.form, output) {
            return Err(format!("{eps} eps in {output}: {out:?}"));
        }
        worst = worst.max(eps);
        let turned = angle(&reference);
        if !is_euler(input.form) && !is_euler(output) && turned > 0.0 {
            let relative = error / turned / EPS;
            if !relative.is_finite() {
                return Err(format!("error/angle is {relative} in {output}: {out:?}"));
            }
            worst_relative = worst_relative.max(relative);
        }
    }
    Ok((worst, worst_relative))
}

fn sequence() -> impl Strategy<Value = EulerSequence> {
    (0..24usize).prop_map(|i| EulerSequence::all().nth(i).unwrap())
}

use proptest::prelude::*;

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    #[test]
    fn any_quaternion(q in prop::array::uniform4(-1.0f64..1.0)) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 1e-6);
        let input = Input { form: QUAT, values: q.to_vec(), degrees: false };
        prop_assert!(worst_of(&input).is_ok(), "{:?}", worst_of(&input));
    }

    #[test]
    fn any_euler_angles(seq in sequence(), a in prop::array::uniform3(-7.0f64..7.0), degrees: bool) {
        let values = a.iter().map(|x| if degrees { x * 100.0 } else { *x }).collect();
        let input = Input { form: Form::Euler(seq, None), values, degrees };
        prop_assert!(worst_of(&input).is_ok(), "{:?}", worst_of(&input));
    }

    #[test]
    fn euler_angles_next_to_gimbal_lock(
        seq in sequence(), a1 in -3.2f64..3.2, a3 in -3.2f64..3.2, e in -15.0f64..-1.0, side: bool,
    ) {
        let delta = 10f64.powf(e);
        let middle = match (seq.is_proper(), side) {
            (true, false) => delta,
            (true, true) => PI - delta,
            (false, s) => (FRAC_PI_2 - delta) * if s { 1.0 } else { -1.0 },
        };
        let input = Input { form: Form::Euler(seq, None), values: vec![a1, middle, a3], degrees: false };
        prop_assert!(worst_of(&input).is_ok(), "{:?}", worst_of(&input));
        // And the rotation of these angles read back as Euler angles in the same sequence.
        let r = rotation_of(&input);
        let out = write(Form::Euler(seq, None), &r);
        let back = Input { form: Form::Euler(seq, None), values: out, degrees: false };
        prop_assert!(worst_of(&back).is_ok(), "{:?}", worst_of(&back));
    }

    #[test]
    fn any_axis_angle(axis in prop::array::uniform3(-1.0f64..1.0), scale in -3.0f64..3.0, theta in -7.0f64..7.0) {
        prop_assume!(axis.iter().map(|x| x * x).sum::<f64>() > 1e-6);
        let mut values: Vec<f64> = axis.iter().map(|x| x * 10f64.powf(scale)).collect();
        values.push(theta);
        let input = Input { form: Form::AxisAngle, values, degrees: false };
        prop_assert!(worst_of(&input).is_ok(), "{:?}", worst_of(&input));
    }

    #[test]
    fn any_rotation_vector(r in prop::array::uniform3(-4.0f64..4.0)) {
        let input = Input { form: Form::Rotvec, values: r.to_vec(), degrees: false };
        prop_assert!(worst_of(&input).is_ok(), "{:?}", worst_of(&input));
    }

    #[test]
    fn tiny_rotations_keep_relative_precision(
        // Below 1e-150 the double-double reference itself would underflow.
        axis in prop::array::uniform3(-1.0f64..1.0), e in -150.0f64..-4.0, form in 0..4usize,
    ) {
        let n = axis.iter().map(|x| x * x).sum::<f64>().sqrt();
        prop_assume!(n > 1e-3);
        let theta = 10f64.powf(e);
        let r = Rotation::from_rotvec(axis.map(|x| x / n * theta), AngleUnit::Radians).unwrap();
        let form = [Form::Matrix, QUAT, Form::AxisAngle, Form::Rotvec][form];
        let input = Input { form, values: write(form, &r), degrees: false };
        let (_, relative) = worst_of(&input).map_err(TestCaseError::fail)?;
        prop_assert!(relative <= 4.0, "error/angle {relative} eps");
    }

    #[test]
    fn noisy_matrices_find_the_nearest_rotation(q in prop::array::uniform4(-1.0f64..1.0), noise in prop::array::uniform9(-1.0f64..1.0), e in -12.0f64..-7.0) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 1e-6);
        let m = write(Form::Matrix, &rotation(q));
        let values = m.iter().zip(noise).map(|(x, d)| x + d * 10f64.powf(e)).collect();
        let input = Input { form: Form::Matrix, values, degrees: false };
        let reference = exact(Form::Matrix, &input.values, false, false);
        let r = rotation_of(&input);
        for output in all_forms() {
            let out = write(output, &r);
            let eps = angle_between(&reference, &exact(output, &out, false, false)) / EPS;
            prop_assert!(eps <= limit(Form::Matrix, output), "{eps} eps in {output}");
        }
    }
}

fn rotation_of(input: &Input) -> Rotation {
    let values: Vec<Value> = input.values.iter().map(|&x| Value::plain(x)).collect();
    let opts = FormOptions {
        tolerance: f64::INFINITY,
        ..options(input.degrees)
    };
    input.form.read(&values, &opts).unwrap().pose.rotation
}

// ---------------------------------------------------------------- operations

fn quat_of(r: &Rotation) -> Vec<f64> {
    r.to_quat(QuatSign::Keep).to_vec()
}

fn exact_of(r: &Rotation) -> Mat {
    exact(QUAT, &quat_of(r), false, false)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    /// A·B within 4 eps of the exact product of the rotations A and B are.
    #[test]
    fn composition_is_exact(a in prop::array::uniform4(-1.0f64..1.0), b in prop::array::uniform4(-1.0f64..1.0)) {
        prop_assume!(a.iter().map(|x| x * x).sum::<f64>() > 1e-6 && b.iter().map(|x| x * x).sum::<f64>() > 1e-6);
        let (ra, rb) = (rotation(a), rotation(b));
        let reference = common::reference::mul(&exact_of(&ra), &exact_of(&rb));
        let eps = angle_between(&reference, &exact_of(&ra.compose(&rb))) / EPS;
        prop_assert!(eps <= 4.0, "{eps} eps");
        // A·A⁻¹ is the identity, and the angle of A to itself exactly 0.
        let id = ra.compose(&ra.inverse());
        prop_assert!(angle(&exact_of(&id)) / EPS <= 2.0);
        prop_assert_eq!(ra.angle_to(&ra).0, 0.0);
    }

    #[test]
    fn composition_is_associative(q in prop::array::uniform3(prop::array::uniform4(-1.0f64..1.0))) {
        prop_assume!(q.iter().all(|q| q.iter().map(|x| x * x).sum::<f64>() > 1e-6));
        let [a, b, c] = q.map(rotation);
        let left = a.compose(&b).compose(&c);
        let right = a.compose(&b.compose(&c));
        let eps = angle_between(&exact_of(&left), &exact_of(&right)) / EPS;
        prop_assert!(eps <= 8.0, "{eps} eps");
    }

    /// rz(a)·rz(b) = rz(a + b), to the accuracy of the turns themselves.
    #[test]
    fn turns_about_one_axis_add(a in -3.0f64..3.0, b in -3.0f64..3.0) {
        let rz = |t: f64| Rotation::from_axis_angle([0.0, 0.0, 1.0], Angle::radians(t)).unwrap();
        let composed = rz(a).compose(&rz(b));
        let reference = exact(Form::AxisAngle, &[0.0, 0.0, 1.0, a], false, false);
        let reference = common::reference::mul(&reference, &exact(Form::AxisAngle, &[0.0, 0.0, 1.0, b], false, false));
        let eps = angle_between(&reference, &exact_of(&composed)) / EPS;
        prop_assert!(eps <= 4.0, "{eps} eps");
    }

    /// R v within a few eps of ‖v‖, and apply(A·B, v) = apply(A, apply(B, v)).
    #[test]
    fn turning_vectors(q in prop::array::uniform4(-1.0f64..1.0), p in prop::array::uniform4(-1.0f64..1.0),
                       v in prop::array::uniform3(-1e3f64..1e3)) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 1e-6 && p.iter().map(|x| x * x).sum::<f64>() > 1e-6);
        let (a, b) = (rotation(q), rotation(p));
        let norm = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        prop_assume!(norm > 0.0);
        let exact_v = common::reference::apply(&exact_of(&a), v);
        let out = a.apply(v);
        for i in 0..3 {
            let e = ((common::dd::dd(out[i]) - exact_v[i]).to_f64()).abs() / norm / EPS;
            prop_assert!(e <= 3.0, "{e} eps of |v|");
        }
        let one = a.compose(&b).apply(v);
        let two = a.apply(b.apply(v));
        for i in 0..3 {
            prop_assert!((one[i] - two[i]).abs() / norm / EPS <= 8.0);
        }
    }
}

// ---------------------------------------------------------------- poses

/// A pose of a random rotation and a translation.
fn pose(q: [f64; 4], t: [f64; 3]) -> Pose {
    Pose::new(rotation(q), t)
}

fn norm3(v: [f64; 3]) -> f64 {
    (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt()
}

/// The largest difference of two translations, in eps of `scale`.
fn eps_of(a: [f64; 3], b: [f64; 3], scale: f64) -> f64 {
    (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max) / scale.max(f64::MIN_POSITIVE) / EPS
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(4096))]

    /// T·T⁻¹ = I: the rotation within the core's bar, the translation within a few eps of ‖t‖.
    #[test]
    fn a_pose_times_its_inverse_is_the_identity(q in prop::array::uniform4(-1.0f64..1.0),
                                                t in prop::array::uniform3(-1e3f64..1e3)) {
        prop_assume!(q.iter().map(|x| x * x).sum::<f64>() > 1e-6);
        let p = pose(q, t);
        for id in [p.compose(&p.inverse()), p.inverse().compose(&p)] {
            prop_assert!(angle(&exact_of(&id.rotation)) / EPS <= 2.0);
            let e = eps_of(id.translation, [0.0; 3], norm3(t));
            prop_assert!(e <= 4.0, "{e} eps of |t|: {:?}", id.translation);
        }
    }

    /// (T₁T₂)T₃ = T₁(T₂T₃), and apply(T₁T₂, p) = apply(T₁, apply(T₂, p)), within a few eps of the
    /// sizes involved.
    #[test]
    fn poses_compose_and_apply_consistently(q in prop::array::uniform3(prop::array::uniform4(-1.0f64..1.0)),
                                            t in prop::array::uniform3(prop::array::uniform3(-1e3f64..1e3)),
                                            p in prop::array::uniform3(-1e3f64..1e3)) {
        prop_assume!(q.iter().all(|q| q.iter().map(|x| x * x).sum::<f64>() > 1e-6));
        let [a, b, c] = [0, 1, 2].map(|i| pose(q[i], t[i]));
        let scale = t.iter().map(|t| norm3(*t)).sum::<f64>() + norm3(p);
        let left = a.compose(&b).compose(&c);
        let right = a.compose(&b.compose(&c));
        prop_assert!(angle_between(&exact_of(&left.rotation), &exact_of(&right.rotation)) / EPS <= 8.0);
        let e = eps_of(left.translation, right.translation, scale);
        prop_assert!(e <= 8.0, "{e} eps");
        let e = eps_of(a.compose(&b).apply(p), a.apply(b.apply(p)), scale);
        prop_assert!(e <= 8.0, "{e} eps");
        // The translation of T₁T₂ against the exact R₁t₂ + t₁.
        let exact_t = common::reference::apply(&exact_of(&a.rotation), t[1]);
        let ab = a.compose(&b).translation;
        for i in 0..3 {
            let e = ((common::dd::dd(ab[i]) - exact_t[i] - common::dd::dd(t[0][i])).to_f64()).abs();
            prop_assert!(e / scale / EPS <= 3.0, "{} eps", e / scale / EPS);
        }
        // A direction is turned, not moved.
        prop_assert_eq!(a.apply_vector(p), a.rotation.apply(p));
    }
}
