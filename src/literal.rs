//! Literals: one argument names one rotation or pose, `FORM:v1,v2,...` (`quat:1,0,0,0`,
//! `ZYX:90deg,0,0`, `rz:90deg`, `tq:1,2,3,1,0,0,0`, `t:1,2,3`, `inv:rx:30deg`), and `-` stands for each
//! rotation or pose of the input stream.

use crate::diag::{Error, Location, Warning};
use crate::form::{angle_of, AngleOrder, Form, FormName, FormOptions, Role};
use crate::rotation::{AxisMap, EulerSequence, Pose, Reexpression, Rotation};
use crate::value::{parse_value, tokens, Value};

/// One operand of a command: a literal, or the records of the input stream.
#[derive(Clone, Debug, PartialEq)]
pub enum Operand {
    /// `-`: each rotation or pose read from the input.
    Stream,
    Literal(Literal),
}

/// A rotation or pose given as a literal.
#[derive(Clone, Debug, PartialEq)]
pub struct Literal {
    /// The pose (a rotation literal: with no translation).
    pub pose: Pose,
    /// The warning its values deserve.
    pub warning: Option<Warning>,
    /// Its own error, in radians of rotation ([`crate::rotation::Reading::error`]).
    pub error: f64,
    /// Whether it was written as a pose (a pose form or `t:`), so that it has a translation to lose.
    pub is_pose: bool,
    /// The form it was written in; none for `rx:`, `ry:`, `rz:`, `t:`, `from-to:` and `look-at:`,
    /// which are in space.
    pub form: Option<Form>,
}

/// The form results are written in where `--to` names none, of operands in `forms` (a literal's,
/// or the stream's; none for a literal in space with no form): the planar form they all share, or
/// where all are planar `angle` (`pose2` with `poses`); in space the quaternion `quat` (`tq` with
/// `poses`).
pub fn default_form(forms: &[Option<Form>], poses: bool, quat: Form) -> Form {
    let planar = forms
        .iter()
        .copied()
        .collect::<Option<Vec<Form>>>()
        .filter(|fs| !fs.is_empty() && fs.iter().all(Form::is_planar));
    match planar {
        Some(fs) if fs.iter().all(|f| *f == fs[0]) && (fs[0].is_pose() || !poses) => fs[0],
        Some(_) if poses => Form::Pose2,
        Some(_) => Form::Angle,
        None if poses => Form::Tq(quat.order().expect("a quaternion form")),
        None => quat,
    }
}

/// What a literal looks like, for messages.
pub const LITERAL_HELP: &str =
    "FORM:values, such as quat:1,0,0,0, xyzw:0,0,0,1, matrix:1,0,0,0,1,0,0,0,1, \
axis-angle:0,0,1,90deg, rotvec:0,0,1.57, euler:90deg,0,0 (in --seq), ZYX:90deg,0,0 (any sequence), \
rx:30deg, ry:30deg, rz:30deg; poses: pose:(16 values), pose34:(12 values), tq:tx,ty,tz,w,x,y,z, \
t-euler:tx,ty,tz,a1,a2,a3, t:x,y,z (a translation); from-to:ux,uy,uz,vx,vy,vz (the smallest \
rotation taking u to v), look-at:fx,fy,fz,ux,uy,uz (the frame looking along f, u up); in the plane: \
angle:θ, complex:c,s, matrix2:(4 values), pose2:x,y,θ, pose2-matrix:(9 values); or inv:LITERAL";

/// How the names of literals resolve: the sequence of `euler:` and `t-euler:`, and whether `quat:`
/// and `tq:` are x y z w.
#[derive(Clone, Copy, Debug)]
pub struct Names {
    /// `--seq`.
    pub seq: EulerSequence,
    /// `--scalar-last`.
    pub scalar_last: bool,
    /// `--angle-order`, of `euler:` and `t-euler:`.
    pub angle_order: Option<AngleOrder>,
    /// The axes of the world and body frames values are read in (`--world`'s and `--body`'s FROM),
    /// which `look-at:` builds its frame in.
    pub read_axes: [AxisMap; 2],
}

/// Parses an operand: `-` or a literal, its names resolved by `names`; `options` give the default
/// unit of angles and the tolerance.
pub fn parse_operand(text: &str, names: Names, options: &FormOptions) -> Result<Operand, Error> {
    if text == "-" {
        return Ok(Operand::Stream);
    }
    parse_literal(text, text, names, options).map(Operand::Literal)
}

fn parse_literal(
    whole: &str,
    text: &str,
    names: Names,
    options: &FormOptions,
) -> Result<Literal, Error> {
    if let Some(rest) = text.strip_prefix("inv:") {
        let literal = parse_literal(whole, rest, names, options)?;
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
    let axis = match name.to_ascii_lowercase().as_str() {
        "rx" => Some([1.0, 0.0, 0.0]),
        "ry" => Some([0.0, 1.0, 0.0]),
        "rz" => Some([0.0, 0.0, 1.0]),
        _ => None,
    };
    let lower = name.to_ascii_lowercase();
    if lower == "from-to" || lower == "look-at" {
        let values = plain_values(values, &lower, &bad)?;
        let (u, v) = (
            [values[0], values[1], values[2]],
            [values[3], values[4], values[5]],
        );
        let r = if lower == "from-to" {
            from_to(u, v)
        } else {
            look_at(u, v, names.read_axes)
        };
        return Ok(Literal {
            pose: Pose::from(r.map_err(bad)?),
            warning: None,
            error: f64::EPSILON,
            is_pose: false,
            form: None,
        });
    }
    // The name first: an unknown one is a usage error, whatever the values.
    let form = match axis.is_some() || name.eq_ignore_ascii_case("t") {
        true => None,
        false => Some(
            name.parse::<FormName>()
                .map_err(|e| {
                    Error::Usage(format!("in '{whole}': {e}; a literal is {LITERAL_HELP}"))
                })?
                .resolve_by(names.seq, names.scalar_last, names.angle_order),
        ),
    };
    let values = tokens(values)
        .enumerate()
        .map(|(i, t)| parse_value(t).map_err(|e| bad(format!("value {}: {e}", i + 1))))
        .collect::<Result<Vec<Value>, Error>>()?;
    if let Some(form) = form {
        let read = form
            .read(&values, options)
            .map_err(|e| bad(e.to_string()))?;
        return Ok(Literal {
            pose: read.pose,
            warning: read.warning,
            error: read.error,
            is_pose: form.is_pose(),
            form: Some(form),
        });
    }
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
            error: f64::EPSILON,
            is_pose: true,
            form: None,
        });
    }
    let axis = axis.expect("rx, ry or rz");
    let [v] = values[..] else {
        return Err(bad(format!(
            "{name} takes one angle, got {} values",
            values.len()
        )));
    };
    let (angle, warning) = angle_of(v, options);
    let r = Rotation::from_axis_angle(axis, angle).map_err(|e| bad(e.to_string()))?;
    Ok(Literal {
        pose: Pose::from(r),
        warning,
        error: f64::EPSILON,
        is_pose: false,
        form: None,
    })
}

/// The six plain numbers of a `from-to:` or `look-at:` literal.
fn plain_values(text: &str, name: &str, bad: &dyn Fn(String) -> Error) -> Result<[f64; 6], Error> {
    let values = tokens(text)
        .enumerate()
        .map(|(i, t)| parse_value(t).map_err(|e| bad(format!("value {}: {e}", i + 1))))
        .collect::<Result<Vec<Value>, Error>>()?;
    let what = if name == "from-to" {
        "two directions, from and to (ux uy uz vx vy vz)"
    } else {
        "two directions, forward and up (fx fy fz ux uy uz)"
    };
    if values.len() != 6 {
        return Err(bad(format!(
            "{name} takes {what}: 6 values, got {}",
            values.len()
        )));
    }
    if values.iter().any(|v| v.unit.is_some()) {
        return Err(bad(format!(
            "{name} takes {what}, whose values take no unit"
        )));
    }
    if values.iter().any(|v| !v.number.is_finite()) {
        return Err(bad(format!("{name} takes {what}: finite numbers")));
    }
    Ok(std::array::from_fn(|i| values[i].number))
}

/// `from-to:u,v`: the smallest rotation taking the direction u to v.
fn from_to(u: [f64; 3], v: [f64; 3]) -> Result<Rotation, String> {
    let (r, opposite) = Rotation::between(u, v).map_err(|e| e.to_string())?;
    if opposite {
        return Err(
            "the directions point opposite ways: every half turn about an axis perpendicular to \
             them takes one to the other, and none is the smallest; name the one meant \
             (axis-angle:x,y,z,180deg)"
                .to_string(),
        );
    }
    Ok(r)
}

/// `look-at:f,u`: the frame looking along f with u up ([`Rotation::look_at`]), with its axes named
/// as the body frame read (`--body`'s FROM: FLU unless it says otherwise), in the world axes read.
fn look_at(f: [f64; 3], u: [f64; 3], [world, body]: [AxisMap; 2]) -> Result<Rotation, String> {
    // Into the reference axes (ENU's x y z), where the frame is built as FLU.
    let back = world.inverse();
    let r = Rotation::look_at(back.apply(f), back.apply(u)).map_err(|e| e.to_string())?;
    let change = Reexpression::new(world, body).ok_or_else(|| {
        "the world and body frames read are of different handedness: no rotation relates them"
            .to_string()
    })?;
    Ok(change.rotation(&r))
}

/// The roles of a literal's values (angles, translations, plain numbers), in order, for what their
/// digits say of their precision; none where the literal does not parse so far.
pub fn literal_roles(text: &str, names: Names) -> Option<(Vec<Role>, &str)> {
    let mut text = text;
    while let Some(rest) = text.strip_prefix("inv:") {
        text = rest;
    }
    let (name, values) = text.split_once(':')?;
    let roles = match name.to_ascii_lowercase().as_str() {
        "rx" | "ry" | "rz" => vec![Role::Angle],
        "from-to" | "look-at" => vec![Role::Number; 6],
        "t" => vec![Role::Translation; 3],
        _ => {
            let form = name.parse::<FormName>().ok()?.resolve_by(
                names.seq,
                names.scalar_last,
                names.angle_order,
            );
            form.kind().row().values.iter().map(|v| v.role).collect()
        }
    };
    Some((roles, values))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rotation::QuatSign;

    const NAMES: Names = Names {
        seq: EulerSequence::ZYX,
        scalar_last: false,
        angle_order: None,
        read_axes: [AxisMap::IDENTITY; 2],
    };

    fn literal(text: &str) -> Literal {
        match parse_operand(text, NAMES, &FormOptions::default()).unwrap() {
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
            "rpy:0,0,90deg",
            "xyzw:0,0,0.7071067811865476,0.7071067811865476",
            "wxyz:0.7071067811865476,0,0,0.7071067811865476",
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
            parse_operand("-", NAMES, &FormOptions::default()),
            Ok(Operand::Stream)
        ));
    }

    #[test]
    fn bad_literals_quote_themselves() {
        let err = |t: &str| {
            parse_operand(t, NAMES, &FormOptions::default())
                .unwrap_err()
                .to_string()
        };
        assert!(err("rz90").starts_with("'rz90' is not a rotation literal; expected FORM:values"));
        assert!(err("foo:1,2").starts_with("in 'foo:1,2': unknown form 'foo'"));
        // The name is told before the values: an unknown form, not a bad number.
        assert!(err("foo:abc").starts_with("in 'foo:abc': unknown form 'foo'"));
        assert!(err("quaterion:1,0,0,0").contains("(did you mean 'quaternion'?)"));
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
