//! Rotation literals: one argument names one rotation, `FORM:v1,v2,...` (`quat:1,0,0,0`,
//! `ZYX:90deg,0,0`, `rz:90deg`, `inv:rx:30deg`), and `-` stands for each rotation of the input stream.

use crate::diag::{Error, Location};
use crate::form::{FormName, FormOptions};
use crate::rotation::{Angle, EulerSequence, Rotation, Warning};
use crate::value::{parse_value, tokens, Value};

/// One operand of a command: a rotation, or the rotations of the input stream.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Operand {
    /// `-`: each rotation read from the input.
    Stream,
    /// A rotation given as a literal, and the warning its values deserve.
    Rotation(Rotation, Option<Warning>),
}

/// What a literal looks like, for messages.
pub const LITERAL_HELP: &str = "FORM:values, such as quat:1,0,0,0, matrix:1,0,0,0,1,0,0,0,1, \
axis-angle:0,0,1,90deg, rotvec:0,0,1.57, euler:90deg,0,0 (in --seq), ZYX:90deg,0,0 (any sequence), \
rx:30deg, ry:30deg, rz:30deg, or inv:LITERAL";

/// Parses an operand: `-` or a literal. `seq` is the sequence of `euler:`; `options` give the default
/// unit of angles and the tolerance.
pub fn parse_operand(
    text: &str,
    seq: EulerSequence,
    options: &FormOptions,
) -> Result<Operand, Error> {
    if text == "-" {
        return Ok(Operand::Stream);
    }
    let (rotation, warning) = parse_literal(text, text, seq, options)?;
    Ok(Operand::Rotation(rotation, warning))
}

fn parse_literal(
    whole: &str,
    text: &str,
    seq: EulerSequence,
    options: &FormOptions,
) -> Result<(Rotation, Option<Warning>), Error> {
    if let Some(rest) = text.strip_prefix("inv:") {
        let (r, w) = parse_literal(whole, rest, seq, options)?;
        return Ok((r.inverse(), w));
    }
    let Some((name, values)) = text.split_once(':') else {
        return Err(Error::Usage(format!(
            "'{whole}' is not a rotation literal; expected {LITERAL_HELP}"
        )));
    };
    let bad =
        |message: String| Error::input(Location::Arguments, format!("in '{whole}': {message}"));
    let values = tokens(values)
        .enumerate()
        .map(|(i, t)| parse_value(t).map_err(|e| bad(format!("value {}: {e}", i + 1))))
        .collect::<Result<Vec<Value>, Error>>()?;
    let axis = match name.to_ascii_lowercase().as_str() {
        "rx" => Some([1.0, 0.0, 0.0]),
        "ry" => Some([0.0, 1.0, 0.0]),
        "rz" => Some([0.0, 0.0, 1.0]),
        _ => None,
    };
    if let Some(axis) = axis {
        let [v] = values[..] else {
            return Err(bad(format!(
                "{name} takes one angle, got {} values",
                values.len()
            )));
        };
        let angle = Angle {
            value: v.number,
            unit: v.unit.unwrap_or(options.unit),
        };
        let r = Rotation::from_axis_angle(axis, angle).map_err(|e| bad(e.to_string()))?;
        return Ok((r, None));
    }
    let form = name
        .parse::<FormName>()
        .map_err(|e| Error::Usage(format!("in '{whole}': {e}; a literal is {LITERAL_HELP}")))?
        .resolve(seq);
    form.read(&values, options).map_err(|e| bad(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::QuatSign;

    fn rot(text: &str) -> Rotation {
        match parse_operand(text, EulerSequence::ZYX, &FormOptions::default()).unwrap() {
            Operand::Rotation(r, _) => r,
            Operand::Stream => panic!("{text}"),
        }
    }

    #[test]
    fn every_kind_of_literal() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let rz90 = [h, 0.0, 0.0, h];
        for text in [
            "rz:90deg",
            "RZ:90°",
            "quat:0.7071067811865476,0,0,0.7071067811865476",
            "q:0.7071067811865476 0 0 0.7071067811865476",
            "matrix:0,-1,0,1,0,0,0,0,1",
            "axis-angle:0,0,1,90deg",
            "rotvec:0,0,90deg",
            "euler:90deg,0,0",
            "ZYX:90deg,0,0",
            "xyz:0,0,90deg",
            "inv:rz:-90deg",
            "inv:inv:rz:90deg",
        ] {
            let q = rot(text).to_quat(QuatSign::Positive);
            assert!(
                q.iter().zip(rz90).all(|(a, b)| (a - b).abs() < 1e-15),
                "{text}: {q:?}"
            );
        }
        assert!(matches!(
            parse_operand("-", EulerSequence::ZYX, &FormOptions::default()),
            Ok(Operand::Stream)
        ));
    }

    #[test]
    fn bad_literals_quote_themselves() {
        let err = |t: &str| {
            parse_operand(t, EulerSequence::ZYX, &FormOptions::default())
                .unwrap_err()
                .to_string()
        };
        assert!(err("rz90").starts_with("'rz90' is not a rotation literal; expected FORM:values"));
        assert!(err("foo:1,2").starts_with("in 'foo:1,2': unknown form 'foo'"));
        assert_eq!(
            err("quat:1,x,0,0"),
            "in 'quat:1,x,0,0': value 2: 'x' is not a number"
        );
        assert_eq!(
            err("quat:1,0,0"),
            "in 'quat:1,0,0': quat takes 4 values (w x y z), got 3"
        );
        assert_eq!(
            err("rz:1,2"),
            "in 'rz:1,2': rz takes one angle, got 2 values"
        );
        assert!(err("quat:0,0,0,0").contains("the quaternion is zero"));
        assert!(err("inv:matrix:1,0,0,0,1,0,0,0,-1")
            .starts_with("in 'inv:matrix:1,0,0,0,1,0,0,0,-1': the matrix is not a rotation"));
    }
}
