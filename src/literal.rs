//! Literals: one argument names one rotation or pose, `FORM:v1,v2,...` (`quat:1,0,0,0`,
//! `ZYX:90deg,0,0`, `rz:90deg`, `tq:1,2,3,1,0,0,0`, `t:1,2,3`, `inv:rx:30deg`), and `-` stands for each
//! rotation or pose of the input stream.

use crate::diag::{Error, Location};
use crate::form::{FormName, FormOptions};
use crate::rotation::{Angle, EulerSequence, Pose, Rotation, Warning};
use crate::value::{parse_value, tokens, Value};

/// One operand of a command: a literal, or the records of the input stream.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Operand {
    /// `-`: each rotation or pose read from the input.
    Stream,
    /// A literal.
    Literal(Literal),
}

/// A rotation or pose given as a literal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Literal {
    /// The pose (a rotation literal: with no translation).
    pub pose: Pose,
    /// The warning its values deserve.
    pub warning: Option<Warning>,
    /// Whether it was written as a pose (a pose form or `t:`), so that it has a translation to lose.
    pub is_pose: bool,
}

/// What a literal looks like, for messages.
pub const LITERAL_HELP: &str = "FORM:values, such as quat:1,0,0,0, matrix:1,0,0,0,1,0,0,0,1, \
axis-angle:0,0,1,90deg, rotvec:0,0,1.57, euler:90deg,0,0 (in --seq), ZYX:90deg,0,0 (any sequence), \
rx:30deg, ry:30deg, rz:30deg; poses: pose:(16 values), pose34:(12 values), tq:tx,ty,tz,w,x,y,z, \
t-euler:tx,ty,tz,a1,a2,a3, t:x,y,z (a translation); or inv:LITERAL";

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
    parse_literal(text, text, seq, options).map(Operand::Literal)
}

fn parse_literal(
    whole: &str,
    text: &str,
    seq: EulerSequence,
    options: &FormOptions,
) -> Result<Literal, Error> {
    if let Some(rest) = text.strip_prefix("inv:") {
        let literal = parse_literal(whole, rest, seq, options)?;
        return Ok(Literal {
            pose: literal.pose.inverse(),
            ..literal
        });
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
    let rotation = |r: Rotation| Literal {
        pose: Pose::from(r),
        warning: None,
        is_pose: false,
    };
    if name.eq_ignore_ascii_case("t") {
        let [x, y, z] = values[..] else {
            return Err(bad(format!(
                "t takes 3 values (x y z), got {}",
                values.len()
            )));
        };
        if [x, y, z].iter().any(|v| v.unit.is_some()) {
            return Err(bad("a translation's values take no unit".to_string()));
        }
        return Ok(Literal {
            pose: Pose::translation([x.number, y.number, z.number]),
            warning: None,
            is_pose: true,
        });
    }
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
        return Ok(rotation(r));
    }
    let form = name
        .parse::<FormName>()
        .map_err(|e| Error::Usage(format!("in '{whole}': {e}; a literal is {LITERAL_HELP}")))?
        .resolve(seq);
    let (pose, warning) = form
        .read(&values, options)
        .map_err(|e| bad(e.to_string()))?;
    Ok(Literal {
        pose,
        warning,
        is_pose: form.is_pose(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::QuatSign;

    fn literal(text: &str) -> Literal {
        match parse_operand(text, EulerSequence::ZYX, &FormOptions::default()).unwrap() {
            Operand::Literal(l) => l,
            Operand::Stream => panic!("{text}"),
        }
    }

    fn rot(text: &str) -> Rotation {
        let l = literal(text);
        assert!(!l.is_pose && l.pose.translation == [0.0; 3], "{text}");
        l.pose.rotation
    }

    #[test]
    fn pose_literals() {
        let h = std::f64::consts::FRAC_1_SQRT_2;
        for text in [
            "tq:1,2,3,0.7071067811865476,0,0,0.7071067811865476",
            "pose:0,-1,0,1,1,0,0,2,0,0,1,3,0,0,0,1",
            "pose34:0,-1,0,1,1,0,0,2,0,0,1,3",
            "kitti:0,-1,0,1,1,0,0,2,0,0,1,3",
            "t-euler:1,2,3,90deg,0,0",
            "inv:inv:tq:1,2,3,0.7071067811865476,0,0,0.7071067811865476",
        ] {
            let l = literal(text);
            assert!(l.is_pose, "{text}");
            assert_eq!(l.pose.translation, [1.0, 2.0, 3.0], "{text}");
            let q = l.pose.rotation.to_quat(QuatSign::Positive);
            assert!(q
                .iter()
                .zip([h, 0.0, 0.0, h])
                .all(|(a, b)| (a - b).abs() < 1e-15));
        }
        let t = literal("t:1,-2,3.5");
        assert!(t.is_pose);
        assert_eq!(t.pose, Pose::translation([1.0, -2.0, 3.5]));
        // inv:tq: the inverse [Rᵀ, −Rᵀt]: Rz(90°)ᵀ (1, 2, 3) = (2, −1, 3).
        let inv = literal("inv:tq:1,2,3,0.7071067811865476,0,0,0.7071067811865476").pose;
        let want = [-2.0, 1.0, -3.0];
        assert!(inv
            .translation
            .iter()
            .zip(want)
            .all(|(a, b)| (a - b).abs() < 1e-15));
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
        assert_eq!(err("t:1,2"), "in 't:1,2': t takes 3 values (x y z), got 2");
        assert_eq!(
            err("t:1,2,3deg"),
            "in 't:1,2,3deg': a translation's values take no unit"
        );
        assert_eq!(
            err("pose:1,0,0,0,0,1,0,0,0,0,1,0,0,0,1,1"),
            "in 'pose:1,0,0,0,0,1,0,0,0,0,1,0,0,0,1,1': the last row of a pose must be 0 0 0 1, got 0 0 1 1"
        );
        assert!(err("tq:1,2,3,0,0,0,0").contains("the quaternion is zero"));
        assert!(err("tq:1,2,1e999,1,0,0,0").starts_with("in 'tq:1,2,1e999,1,0,0,0': value 3"));
    }
}
