//! `rot identify VALUES --as LITERAL`: which convention are these numbers in? Every reading `rot`
//! knows for that many values (forms; the 24 Euler sequences in radians and degrees, in the
//! sequence's order and by axis; quaternions w-first and w-last; matrices active and passive; each
//! reading also of the inverse) is tried against the rotation the values are known to be, and the
//! readings that reproduce it within what the digits given allow are printed, best first, as the
//! options that read the values so. Several pairs (a CSV or JSON stream) narrow the readings down.

use super::write_stdout;
use crate::cli::IdentifyArgs;
use crate::diag::{Diagnostics, Error, Location};
use crate::form::{AngleOrder, Form, FormOptions, QuatOrder, Role};
use crate::format::short;
use crate::io::{Fields, Format, Source as Layout};
use crate::literal::{literal_roles, parse_operand, Names, Operand};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{AngleUnit, Axis, EulerSequence, Pose};
use crate::value::{parse_field, parse_value, tokens, Value};
use std::f64::consts::PI;

/// What an Euler reading is: whether it is of a pose, whether in degrees, and its three turns in
/// the order of the product, each about an axis by one of the values, negated or not.
type Key = (bool, bool, [(Axis, usize, bool); 3]);

/// One way of reading the values.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Reading {
    /// The form, an Euler form by axis (x, y, z) or in its sequence's order.
    form: Form,
    degrees: bool,
    passive: bool,
    /// The values are of the inverse.
    inverse: bool,
}

/// A known value of a pair: the number, and how precise its digits say it is.
#[derive(Clone, Debug)]
struct Pair {
    values: Vec<Value>,
    /// The quantum of each value (0 for an integer, taken as exact).
    quanta: Vec<f64>,
    /// The pose the values are known to be.
    known: Pose,
    /// Whether the known value is a pose (else only rotations are compared).
    known_is_pose: bool,
    /// The quanta of the known value's rotation (in radians) and translation.
    known_quanta: (f64, f64),
    at: Location,
}

impl Reading {
    fn options(&self) -> FormOptions {
        FormOptions {
            unit: if self.degrees {
                AngleUnit::Degrees
            } else {
                AngleUnit::Radians
            },
            tolerance: f64::INFINITY,
            passive: self.passive,
            ..FormOptions::default()
        }
    }

    /// The command that reads the values so.
    fn command(&self) -> String {
        let mut s = String::from(if self.inverse {
            "rot invert"
        } else {
            "rot convert"
        });
        let kind = self.form.kind().row().names[0].name;
        s.push_str(&format!(" --from {kind}"));
        if let Some(seq) = self.form.sequence() {
            s.push_str(&format!(" --seq {seq}"));
        }
        if self.form.order() == Some(QuatOrder::ScalarLast) {
            s.push_str(" --scalar-last");
        }
        if let Some(order) = self.form.angle_order() {
            s.push_str(&format!(" --angle-order {order}"));
        }
        if self.passive {
            s.push_str(" --passive");
        }
        if self.degrees {
            s.push_str(" -d");
        }
        s
    }

    /// What makes two readings one: an Euler reading is the product of its three turns, each about
    /// an axis by one of the values (negated in an inverse), so intrinsic ABC and extrinsic cba by
    /// axis are the same reading. Other readings are their own.
    fn key(&self) -> Option<Key> {
        let seq = self.form.sequence()?;
        let places = self
            .form
            .angle_order()
            .map_or(Ok([(0, false), (1, false), (2, false)]), |o| o.places(seq));
        let places = places.ok()?;
        let axes = seq.axes();
        let mut factors: [(Axis, usize, bool); 3] =
            std::array::from_fn(|j| (axes[j], places[j].0, places[j].1));
        if !seq.is_intrinsic() {
            factors.reverse();
        }
        if self.inverse {
            factors.reverse();
            for f in &mut factors {
                f.2 = !f.2;
            }
        }
        Some((self.form.is_pose(), self.degrees, factors))
    }

    /// The residuals allowed for `pair`, of the rotation (radians) and of the translation: two
    /// quanta of its least precise number (a degree as π/180 rad), what rounding each value by half
    /// a quantum can do to four quaternion components or three angles; at least 1e-12.
    fn tolerance(&self, pair: &Pair) -> (f64, f64) {
        let roles = self.form.kind().row().values;
        let (mut rotation, mut translation) = pair.known_quanta;
        for (spec, q) in roles.iter().zip(&pair.quanta) {
            match spec.role {
                Role::Translation => translation = translation.max(*q),
                Role::Angle if self.degrees => rotation = rotation.max(q * PI / 180.0),
                Role::Angle | Role::Number => rotation = rotation.max(*q),
                Role::LastRow => {}
            }
        }
        (2.0 * rotation + 1e-12, 2.0 * translation + 1e-9)
    }
}

/// Every reading of `n` values.
fn readings(n: usize) -> Vec<Reading> {
    let plain = |form| Reading {
        form,
        degrees: false,
        passive: false,
        inverse: false,
    };
    let mut base = Vec::new();
    for form in Form::all().filter(|f| f.value_count() == n) {
        let angles = form.kind().has_angles();
        for degrees in [false, true] {
            if degrees && !angles {
                continue;
            }
            base.push(Reading {
                degrees,
                ..plain(form)
            });
            // By axis, where that is not the sequence's own order.
            let xyz = AngleOrder::xyz();
            let by_axis = match form {
                Form::Euler(seq, _) if xyz.places(seq).is_ok() && !xyz.is_sequence_order(seq) => {
                    Some(Form::Euler(seq, Some(xyz)))
                }
                Form::TEuler(seq, _) if xyz.places(seq).is_ok() && !xyz.is_sequence_order(seq) => {
                    Some(Form::TEuler(seq, Some(xyz)))
                }
                _ => None,
            };
            if let Some(form) = by_axis {
                base.push(Reading {
                    degrees,
                    ..plain(form)
                });
            }
        }
        if matches!(form, Form::Matrix | Form::Pose | Form::Pose34) {
            base.push(Reading {
                passive: true,
                ..plain(form)
            });
        }
    }
    // The inverse of each, but of matrices, whose inverse is the passive reading.
    let inverses: Vec<Reading> = base
        .iter()
        .filter(|r| !matches!(r.form, Form::Matrix | Form::Pose | Form::Pose34))
        .map(|r| Reading {
            inverse: true,
            ..*r
        })
        .collect();
    base.extend(inverses);
    base
}

/// How precise a number's digits say it is: 10^(exponent − decimals) for one written with a point,
/// 0 (exact) for an integer.
fn quantum(token: &str) -> f64 {
    let t = token.trim().trim_start_matches(['-', '+', '−']);
    let t = t
        .strip_suffix("deg")
        .or_else(|| t.strip_suffix('°'))
        .or_else(|| t.strip_suffix("rad"))
        .unwrap_or(t);
    let (mantissa, exponent) = match t.find(['e', 'E']) {
        Some(i) => (&t[..i], t[i + 1..].parse::<i32>().unwrap_or(0)),
        None => (t, 0),
    };
    match mantissa.split_once('.') {
        Some((_, decimals)) => 10f64.powi(exponent - decimals.len() as i32),
        None => 0.0,
    }
}

/// The quanta of a known value's rotation (radians) and translation, from its numbers as written and
/// their roles.
fn known_quanta(texts: &[&str], roles: &[Role]) -> (f64, f64) {
    let (mut rotation, mut translation) = (0.0f64, 0.0f64);
    for (text, role) in texts.iter().zip(roles) {
        let q = quantum(text);
        let degrees = text.ends_with("deg") || text.ends_with('°');
        match role {
            Role::Translation => translation = translation.max(q),
            _ if degrees => rotation = rotation.max(q * PI / 180.0),
            _ => rotation = rotation.max(q),
        }
    }
    (rotation, translation)
}

/// The numbers of a JSON value as written, in order.
fn json_numbers(text: &[u8]) -> Vec<String> {
    String::from_utf8_lossy(text)
        .split(|c: char| matches!(c, '[' | ']' | '{' | '}' | ',' | ':') || c.is_whitespace())
        .filter(|t| !t.is_empty() && !t.starts_with('"'))
        .map(String::from)
        .collect()
}

/// The pairs of the command line, or of the stream.
fn pairs(args: &IdentifyArgs, plan: &Plan) -> Result<Vec<Pair>, Error> {
    let names = Names {
        seq: EulerSequence::ZYX,
        scalar_last: false,
        angle_order: None,
    };
    let options = FormOptions {
        tolerance: f64::INFINITY,
        ..FormOptions::default()
    };
    if !args.values.is_empty() {
        let Some(known) = &args.known else {
            return Err(Error::usage(
                "--as LITERAL is needed: the rotation the values are known to be (quat:w,x,y,z, \
                 ZYX:30deg,20deg,10deg, matrix:..., tq:...)",
            ));
        };
        let Operand::Literal(literal) = parse_operand(known, names, &options)? else {
            return Err(Error::usage("--as takes a literal, not -"));
        };
        let (roles, numbers) = literal_roles(known, names).expect("the literal parsed");
        let known_texts: Vec<&str> = tokens(numbers).collect();
        let texts: Vec<&str> = args.values.iter().flat_map(|v| tokens(v)).collect();
        let values = texts
            .iter()
            .enumerate()
            .map(|(i, t)| parse_value(t).map_err(|e| Error::usage(format!("value {}: {e}", i + 1))))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(vec![Pair {
            quanta: texts.iter().map(|t| quantum(t)).collect(),
            values,
            known: literal.pose,
            known_is_pose: literal.is_pose,
            known_quanta: known_quanta(&known_texts, &roles),
            at: Location::Arguments,
        }]);
    }
    if args.known.is_some() {
        return Err(Error::usage(
            "--as goes with VALUES; a stream holds the known rotation of each pair in its own columns",
        ));
    }
    // (Text opens as quaternions, to be refused below with what identify reads.)
    let holds = Holds::Form {
        given: None,
        fallback: Some(Form::Quat(QuatOrder::ScalarFirst)),
    };
    let mut input = plan.open(Source::Stream, holds)?;
    if !matches!(input.format, Format::Csv | Format::Json) {
        return Err(Error::usage(format!(
            "rot identify reads pairs from CSV (the known rotation in its columns, the values in \
             the others) or JSON (the known rotation under its key, the values under \"values\"); \
             this input is {}",
            input.format.name()
        )));
    }
    let Some(form) = input.form else {
        return Ok(Vec::new());
    };
    let roles: Vec<Role> = form.kind().row().values.iter().map(|v| v.role).collect();
    let column_names: Vec<String> = match input.reader.source() {
        Layout::Csv { names, .. } => names.to_vec(),
        _ => Vec::new(),
    };
    let mut pairs = Vec::new();
    let mut known = Vec::new();
    let mut scratch = Vec::new();
    while let Some(at) = input.reader.next_record(&mut ())? {
        input.reader.values(&mut known).map_err(|e| e.at(at))?;
        let read = form
            .read(&known, &options)
            .map_err(|e| crate::codec::form_error(e, at))?;
        let (texts, known_texts): (Vec<String>, Vec<String>) = match input.reader.record().fields {
            Fields::Csv { record, read } => {
                let text = |i: usize, scratch: &mut Vec<u8>| {
                    String::from_utf8_lossy(record.content(i, scratch)).into_owned()
                };
                let mut values = Vec::new();
                for i in (0..record.len()).filter(|i| !read.contains(i)) {
                    let t = text(i, &mut scratch);
                    parse_field(t.as_bytes()).map_err(|e| {
                        Error::input(
                            at,
                            format!(
                                "column {}: {e}: rot identify reads the values from every column \
                                 that is not the known rotation's; leave only those",
                                column_names.get(i).map_or("?", String::as_str)
                            ),
                        )
                    })?;
                    values.push(t);
                }
                let known = read.iter().map(|&i| text(i, &mut scratch)).collect();
                (values, known)
            }
            Fields::Json(object) => {
                let Some(i) = object.named(b"values") else {
                    return Err(Error::input(
                        at,
                        "no member \"values\": rot identify reads the values of each pair from \
                         \"values\": [...]",
                    ));
                };
                let known = object
                    .read
                    .map_or(Vec::new(), |k| json_numbers(object.value(k)));
                (json_numbers(object.value(i)), known)
            }
            Fields::None => unreachable!("CSV or JSON"),
        };
        let values = texts
            .iter()
            .map(|t| parse_field(t.as_bytes()).map_err(|e| Error::input(at, e)))
            .collect::<Result<Vec<_>, _>>()?;
        let known_texts: Vec<&str> = known_texts.iter().map(String::as_str).collect();
        pairs.push(Pair {
            quanta: texts.iter().map(|t| quantum(t)).collect(),
            values,
            known: read.pose,
            known_is_pose: form.is_pose(),
            known_quanta: known_quanta(&known_texts, &roles),
            at,
        });
    }
    Ok(pairs)
}

/// A reading's fit: the largest rotation residual (radians) and translation residual over the pairs,
/// and whether every pair is within its tolerance.
#[derive(Clone, Copy, Debug)]
struct Fit {
    rotation: f64,
    translation: Option<f64>,
    fits: bool,
}

fn fit(reading: &Reading, pairs: &[Pair]) -> Option<Fit> {
    let options = reading.options();
    let mut result = Fit {
        rotation: 0.0,
        translation: None,
        fits: true,
    };
    for pair in pairs {
        let pose = reading.form.read(&pair.values, &options).ok()?.pose;
        let pose = if reading.inverse {
            pose.inverse()
        } else {
            pose
        };
        let (angle, _) = pose.rotation.angle_to(&pair.known.rotation);
        let (rotation_tol, translation_tol) = reading.tolerance(pair);
        result.rotation = result.rotation.max(angle);
        result.fits &= angle <= rotation_tol;
        if pair.known_is_pose && reading.form.is_pose() {
            let d = pose.distance_to(&pair.known);
            result.translation = Some(result.translation.map_or(d, |t: f64| t.max(d)));
            result.fits &= d <= translation_tol * (1.0 + norm(pair.known.translation));
        }
    }
    Some(result)
}

fn norm(t: [f64; 3]) -> f64 {
    t.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// Runs `rot identify`.
pub fn run(args: &IdentifyArgs, diag: &mut Diagnostics) -> Result<(), Error> {
    let plan = Plan::new(
        &Default::default(),
        &Default::default(),
        &args.report,
        &args.stream,
    )?;
    let mut pairs = pairs(args, &plan)?;
    if pairs.is_empty() {
        return Err(Error::usage("no pairs to identify: the input is empty"));
    }
    let n = pairs[0].values.len();
    if let Some(other) = pairs.iter().find(|p| p.values.len() != n) {
        return Err(Error::input(
            other.at,
            format!(
                "{} values, where the first pair has {n}: every pair's values are read alike",
                other.values.len()
            ),
        ));
    }
    let candidates = readings(n);
    if candidates.is_empty() {
        return Err(Error::usage(format!(
            "{n} values are no form of rot's: 3 are Euler angles or a rotation vector, 4 a \
             quaternion or axis-angle, 6 a translation and Euler angles, 7 a translation and a \
             quaternion, 9 a matrix, 12 and 16 pose matrices"
        )));
    }
    if let Some(tolerance) = &args.tolerance {
        let v = parse_value(tolerance).map_err(|e| Error::usage(format!("--tolerance: {e}")))?;
        let radians = crate::form::angle_of(v, &FormOptions::default())
            .0
            .to_radians();
        for pair in &mut pairs {
            pair.quanta.fill(0.0);
            pair.known_quanta = (radians / 2.0, radians / 2.0);
        }
    }
    let mut fits: Vec<(Reading, Fit)> = candidates
        .iter()
        .filter_map(|r| fit(r, &pairs).map(|f| (*r, f)))
        .collect();
    fits.sort_by(|a, b| a.1.rotation.total_cmp(&b.1.rotation));
    // One line per reading; the same reading under other spellings follows it after "=".
    let mut lines: Vec<(Reading, Fit, Vec<Reading>)> = Vec::new();
    for (reading, f) in fits.iter().filter(|(_, f)| f.fits) {
        match lines
            .iter_mut()
            .find(|l| l.0.key().is_some() && l.0.key() == reading.key())
        {
            Some(line) => line.2.push(*reading),
            // A passive matrix is also the inverse of the active one.
            None if reading.passive => {
                let inverse = Reading {
                    passive: false,
                    inverse: true,
                    ..*reading
                };
                lines.push((*reading, *f, vec![inverse]))
            }
            None => lines.push((*reading, *f, Vec::new())),
        }
    }
    if lines.is_empty() {
        let nearest: Vec<String> = fits
            .iter()
            .take(3)
            .map(|(r, f)| format!("{} ({} rad)", r.command(), short(f.rotation)))
            .collect();
        return Err(Error::input(
            Location::Arguments,
            format!(
                "no reading of the {n} values gives the known rotation{}; the nearest: {}",
                if pairs.len() > 1 {
                    " for every pair"
                } else {
                    ""
                },
                nearest.join(", ")
            ),
        ));
    }
    let mut out = String::new();
    for (reading, f, same) in &lines {
        out.push_str(&format!("{:<10} {}", short(f.rotation), reading.command()));
        if let Some(t) = f.translation {
            out.push_str(&format!("  (translation off by {})", short(t)));
        }
        for other in same {
            out.push_str(&format!("  = {}", other.command()));
        }
        out.push('\n');
    }
    write_stdout(out.as_bytes())?;
    if lines.len() > 1 {
        diag.note(&format!(
            "{} readings fit {}: {} cannot tell them apart (a rotation about one axis, or by a \
             small angle, fits many); {}",
            lines.len(),
            if pairs.len() == 1 {
                "the pair".to_string()
            } else {
                format!("all {} pairs", pairs.len())
            },
            if pairs.len() == 1 { "it" } else { "they" },
            "a pair whose rotation turns about all three axes by large angles tells more"
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quanta_of_numbers() {
        assert_eq!(quantum("0.9515"), 1e-4);
        assert_eq!(quantum("-1.5e-3"), 1e-4);
        assert_eq!(quantum("30"), 0.0);
        assert_eq!(quantum("30.5deg"), 0.1);
        assert_eq!(quantum("1e-5"), 0.0);
    }

    #[test]
    fn readings_by_count() {
        // 24 sequences × 2 units, 12 Tait-Bryan sequences by axis (but xyz and XYZ, in that order
        // already) × 2 units, rotation vectors × 2 units; and each inverted.
        assert_eq!(readings(3).len(), 2 * (48 + 2 * 10 + 2));
        // Quaternions in two orders, axis-angle × 2 units; inverted.
        assert_eq!(readings(4).len(), 2 * 4);
        // A matrix, active and passive (the inverse).
        assert_eq!(readings(9).len(), 2);
        assert!(readings(5).is_empty());
    }
}
