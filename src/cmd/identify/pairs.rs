//! The pairs `rot identify` reads: values whose convention is unknown, the rotation they are known to
//! be, and how precise the digits of both say they are.

use crate::cli::IdentifyArgs;
use crate::diag::{Error, Location};
use crate::form::{Form, FormOptions, QuatOrder, Role};
use crate::io::{Fields, Format, Source as Layout};
use crate::literal::{literal_roles, parse_operand, Names, Operand};
use crate::plan::{Holds, Plan, Source};
use crate::rotation::{AngleUnit, EulerSequence, Pose};
use crate::value::{parse_field, parse_value, tokens, Value};
use std::f64::consts::PI;

/// A known value of a pair: the number, and how precise its digits say it is.
#[derive(Clone, Debug)]
pub struct Pair {
    pub values: Vec<Value>,
    /// The quantum of each value (0 for an integer, taken as exact).
    pub quanta: Vec<f64>,
    /// The pose the values are known to be.
    pub known: Pose,
    /// Whether the known value is a pose (else only rotations are compared).
    pub known_is_pose: bool,
    /// The quanta of the known value's rotation (in radians) and translation.
    pub known_quanta: (f64, f64),
    pub at: Location,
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
fn known_quanta(texts: &[&str], roles: &[Role], degrees: bool) -> (f64, f64) {
    let (mut rotation, mut translation) = (0.0f64, 0.0f64);
    for (text, role) in texts.iter().zip(roles) {
        let q = quantum(text);
        let in_degrees = text.ends_with("deg")
            || text.ends_with('°')
            || (degrees && *role == Role::Angle && !text.ends_with("rad"));
        match role {
            Role::Translation => translation = translation.max(q),
            _ if in_degrees => rotation = rotation.max(q * PI / 180.0),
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
pub fn pairs(args: &IdentifyArgs, plan: &Plan) -> Result<Vec<Pair>, Error> {
    let names = Names {
        seq: EulerSequence::ZYX,
        scalar_last: false,
        angle_order: None,
        read_axes: [crate::rotation::AxisMap::IDENTITY; 2],
    };
    let options = FormOptions {
        tolerance: f64::INFINITY,
        unit: if args.degrees {
            AngleUnit::Degrees
        } else {
            AngleUnit::Radians
        },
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
            known_quanta: known_quanta(&known_texts, &roles, args.degrees),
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
        given: args.from.map(|n| n.resolve(EulerSequence::ZYX, false)),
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
            known_quanta: known_quanta(&known_texts, &roles, args.degrees),
            at,
        });
    }
    Ok(pairs)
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
}
