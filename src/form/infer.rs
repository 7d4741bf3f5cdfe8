//! The form that a stream names: the CSV columns of a header, or a key of a JSON object. Where the
//! names fit several forms or none, the error lists what was found and what each form expects.

use super::{Fixed, Form, FormName, Kind};
use crate::diag::{Error, Location};
use crate::io::json::Object;
use crate::rotation::EulerSequence;
use std::collections::BTreeSet;

/// The forms whose columns are all among `names`, each with the set of its columns.
fn fitting(names: &[String]) -> Vec<(Form, BTreeSet<&'static str>)> {
    Form::all()
        .filter(|f| {
            f.item()
                .columns
                .iter()
                .all(|c| names.iter().any(|n| n == c))
        })
        .map(|f| (f, f.item().columns.iter().copied().collect()))
        .collect()
}

/// Of forms that fit a header or an object, those in space where there are any: the names of the
/// planar forms (`theta`, `c`, `s`, `x`, `y`, `angle`) are common words, which a stream of
/// rotations in space may hold as well.
fn in_space_first<T>(fits: Vec<T>, form: impl Fn(&T) -> Form) -> Vec<T> {
    if fits.iter().any(|t| !form(t).is_planar()) {
        fits.into_iter().filter(|t| !form(t).is_planar()).collect()
    } else {
        fits
    }
}

/// What each form's columns are, for messages: each kind's with its default parameters, and the
/// Euler forms' by their sequence.
fn expected() -> String {
    let columns = |form: Form| form.item().columns.join(",");
    let mut lines = Vec::new();
    for row in &super::table::TABLE {
        let name = FormName {
            kind: row.kind,
            fixed: Fixed::Flags,
        };
        let form = name.resolve(EulerSequence::ZYX, false);
        lines.push(match row.kind {
            Kind::Euler => format!(
                "ypr {}; rpy {}; another Euler sequence SEQ euler_SEQ_1,euler_SEQ_2,euler_SEQ_3",
                columns(form),
                columns(Form::Euler(EulerSequence::RPY, None))
            ),
            Kind::TEuler => "t-euler tx,ty,tz and an Euler form's".to_string(),
            _ => format!("{} {}", row.kind.name(), columns(form)),
        });
    }
    lines.join("; ")
}

/// The form a CSV header names: the one whose columns it has all of (a pose's columns include its
/// rotation's, so the pose wins). Where two forms have the same columns in another order (`quat` w
/// first or last, `ypr` and `rpy`), they are one rotation, and the order of the header picks one.
pub fn from_columns(names: &[String], at: Location) -> Result<Form, Error> {
    let fits = in_space_first(fitting(names), |(f, _)| *f);
    // Drop a form whose columns are a part of another's.
    let largest: Vec<&(Form, BTreeSet<&str>)> = fits
        .iter()
        .filter(|(_, set)| {
            !fits
                .iter()
                .any(|(_, other)| set.is_subset(other) && set != other)
        })
        .collect();
    let sets: BTreeSet<&BTreeSet<&str>> = largest.iter().map(|(_, s)| s).collect();
    match sets.len() {
        1 => {
            // Of the forms with these columns, the one in the header's order, else the first.
            let position = |c: &str| names.iter().position(|n| n == c);
            let in_order = largest.iter().find(|(f, _)| {
                let at: Vec<Option<usize>> = f.item().columns.iter().map(|c| position(c)).collect();
                at.windows(2).all(|w| w[0] < w[1])
            });
            let form = in_order.unwrap_or(&largest[0]).0;
            if form.is_planar() && form.is_pose() && names.iter().any(|n| n == "z") {
                // x, y and a z: most likely a pose in space, whose height pose2 would not read.
                return Err(Error::input(
                    at,
                    format!(
                        "the columns {} name a pose in the plane ({form}), but the header has a column z too, which {form} does not hold; a pose in space is read with --from and --columns (as --from t-euler --columns x,y,z,...), and with --from {form} z passes through",
                        form.item().columns.join(","),
                    ),
                ));
            }
            Ok(form)
        }
        0 => Err(Error::input(
            at,
            format!(
                "the header names no form (its columns: {}); a form's columns are: {}; name the form with --from, and its columns with --columns",
                names.join(", "),
                expected()
            ),
        )),
        _ => {
            let mut seen = Vec::new();
            let mut found = Vec::new();
            for (form, set) in &largest {
                if !seen.contains(&set) {
                    seen.push(set);
                    found.push(format!("{form} ({})", form.item().columns.join(",")));
                }
            }
            Err(Error::input(
                at,
                format!(
                    "the header has the columns of several forms: {}; say which to read with --from",
                    found.join(" and ")
                ),
            ))
        }
    }
}

/// The form a JSON object names, and the key of the member that holds it: a form's key, or a member
/// that is an object with the keys w, x, y, z (a quaternion, as ROS messages hold one).
pub fn from_keys(object: Object, at: Location) -> Result<(Form, String), Error> {
    let keys: Vec<&[u8]> = object.keys().collect();
    // ("angle" next to "axis" is the report of rot diff or check, not a turn in the plane.)
    let report = keys.contains(&&b"axis"[..]);
    let named: Vec<Form> = Form::all()
        .filter(|f| keys.contains(&f.item().key.as_bytes()))
        .filter(|f| !(report && *f == Form::Angle))
        .collect();
    let named = in_space_first(named, |f| *f);
    let text = |k: &[u8]| String::from_utf8_lossy(k).into_owned();
    match named[..] {
        [form] => return Ok((form, form.item().key.to_string())),
        [] => {}
        _ => {
            let found: Vec<String> = named
                .iter()
                .map(|f| format!("\"{}\" ({f})", f.item().key))
                .collect();
            return Err(Error::input(
                at,
                format!(
                    "the object has the keys of several forms: {}; say which to read with --from",
                    found.join(", ")
                ),
            ));
        }
    }
    // A quaternion as an object: {"x": .., "y": .., "z": .., "w": ..}.
    let quats: Vec<usize> = (0..object.len())
        .filter(|&i| is_quaternion_object(object.value(i)))
        .collect();
    match quats[..] {
        [i] => {
            let key = text(keys[i]);
            return Ok((Form::Quat(super::QuatOrder::ScalarFirst), key));
        }
        [] => {}
        _ => {
            let found: Vec<String> = quats
                .iter()
                .map(|&i| format!("\"{}\"", text(keys[i])))
                .collect();
            return Err(Error::input(
                at,
                format!(
                    "the members {} each hold a quaternion (an object of w, x, y, z); say which to read with --from quat --key NAME",
                    found.join(", ")
                ),
            ));
        }
    }
    let all: Vec<String> = keys.iter().map(|k| format!("\"{}\"", text(k))).collect();
    let hint = if keys.contains(&&b"euler"[..]) {
        "; \"euler\" does not say its sequence: name it with --from (--from ypr, --from ZXZ, ...)"
    } else {
        ""
    };
    Err(Error::input(
        at,
        format!(
            "the object names no form (its keys: {}){hint}; a form's key is its name: {}; name the form with --from, and its member with --key",
            all.join(", "),
            super::layout::json_keys().join(", ")
        ),
    ))
}

/// Whether a JSON value is an object with exactly the keys w, x, y, z.
fn is_quaternion_object(value: &[u8]) -> bool {
    if value.first() != Some(&b'{') {
        return false;
    }
    let mut keys = crate::io::json::object_keys(value);
    keys.sort();
    keys == [b"w", b"x", b"y", b"z"]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::form::QuatOrder;
    use crate::rotation::EulerSequence;

    fn columns(header: &str) -> Result<Form, String> {
        let names: Vec<String> = header.split(',').map(String::from).collect();
        from_columns(&names, Location::Line(1)).map_err(|e| e.to_string())
    }

    #[test]
    fn headers_name_their_forms() {
        assert_eq!(
            columns("t,qw,qx,qy,qz"),
            Ok(Form::Quat(QuatOrder::ScalarFirst))
        );
        assert_eq!(
            columns("qx,qy,qz,qw,id"),
            Ok(Form::Quat(QuatOrder::ScalarLast))
        );
        assert_eq!(
            columns("timestamp,tx,ty,tz,qx,qy,qz,qw"),
            Ok(Form::Tq(QuatOrder::ScalarLast))
        );
        assert_eq!(
            columns("yaw,pitch,roll"),
            Ok(Form::Euler(EulerSequence::ZYX, None))
        );
        assert_eq!(
            columns("roll,pitch,yaw"),
            Ok(Form::Euler(EulerSequence::RPY, None))
        );
        assert_eq!(
            columns("euler_zxz_1,euler_zxz_2,euler_zxz_3"),
            Ok(Form::Euler("zxz".parse().unwrap(), None))
        );
        let pose34 = "r11,r12,r13,tx,r21,r22,r23,ty,r31,r32,r33,tz";
        assert_eq!(columns(pose34), Ok(Form::Pose34));
        assert_eq!(
            columns(&format!("{pose34},p41,p42,p43,p44")),
            Ok(Form::Pose)
        );
        assert_eq!(
            columns("r11,r12,r13,r21,r22,r23,r31,r32,r33"),
            Ok(Form::Matrix)
        );
    }

    #[test]
    fn headers_that_name_none_or_several_say_so() {
        let e = columns("a,b,c").unwrap_err();
        assert!(
            e.contains("the header names no form (its columns: a, b, c)"),
            "{e}"
        );
        assert!(e.contains("quat qw,qx,qy,qz"), "{e}");
        let e = columns("qw,qx,qy,qz,rx,ry,rz").unwrap_err();
        assert!(
            e.contains("several forms: quat (qw,qx,qy,qz) and rotvec (rx,ry,rz)"),
            "{e}"
        );
    }
}
