//! What derives from the table: the layout of each form in streams (its names, columns and key, with
//! its quaternion order and Euler sequence applied), the help of the forms, and their names for
//! completions and suggestions.

use super::table::{Fixed, Kind, Listed, ALL, OUTPUT_ONLY, TABLE};
use super::{Form, FormName, QuatOrder};
use crate::io::Item;
use crate::rotation::{Axis, EulerSequence};
use std::sync::OnceLock;

/// Leaks `s`: the layouts of forms are made once per run and live as long as it.
fn leak(s: String) -> &'static str {
    Box::leak(s.into_boxed_str())
}

/// The layout of `form` in streams: the row's, with the quaternion order and the Euler sequence
/// applied.
fn layout(form: Form) -> Item {
    let row = form.kind().row();
    let mut names: Vec<&'static str> = row.values.iter().map(|v| v.name).collect();
    let mut columns: Vec<&'static str> = row.values.iter().map(|v| v.column).collect();
    let mut key = row.key;
    let mut label = row.names[0].name;
    let n = names.len();
    if form.order() == Some(QuatOrder::ScalarLast) {
        // The quaternion is the last four values: w moves to the end.
        names[n - 4..].rotate_left(1);
        columns[n - 4..].rotate_left(1);
        key = leak(format!("{key}_xyzw"));
    }
    if let Some(seq) = form.sequence() {
        // The angles are the last three values.
        let prefix = if form.is_pose() { "t_" } else { "" };
        if seq == EulerSequence::RPY {
            names[n - 3..].copy_from_slice(&["roll", "pitch", "yaw"]);
            columns[n - 3..].copy_from_slice(&["roll", "pitch", "yaw"]);
            key = leak(format!("{prefix}rpy"));
        } else if seq != EulerSequence::ZYX {
            names[n - 3..].copy_from_slice(&["a1", "a2", "a3"]);
            for (i, c) in columns[n - 3..].iter_mut().enumerate() {
                *c = leak(format!("euler_{seq}_{}", i + 1));
            }
            key = leak(format!("{prefix}euler_{seq}"));
        }
        label = leak(format!("{label} {seq}"));
    }
    Item {
        label,
        key,
        columns: Box::leak(columns.into_boxed_slice()),
        names: Box::leak(names.into_boxed_slice()),
        shape: row.shape,
    }
}

/// The layouts of every form, made once.
pub(super) fn item(form: Form) -> &'static Item {
    static ITEMS: OnceLock<Vec<(Form, Item)>> = OnceLock::new();
    let items = ITEMS.get_or_init(|| Form::all().map(|f| (f, layout(f))).collect());
    &items
        .iter()
        .find(|(f, _)| *f == form)
        .expect("every form has a layout")
        .1
}

/// The help of the forms, as `--help` lists them: every listed name with its values.
pub fn forms_help() -> String {
    let mut lines: Vec<(String, &str)> = Vec::new();
    for row in &TABLE {
        for n in row.names {
            match n.listed {
                Listed::Line(help) => lines.push((n.name.to_string(), help)),
                Listed::Alias => {
                    let last = lines.last_mut().expect("an alias follows a name");
                    last.0.push_str(", ");
                    last.0.push_str(n.name);
                }
                Listed::Hidden => {}
            }
        }
        if row.kind == Kind::Euler {
            lines.push((
                "ZYX, xyz, ZXZ, ...".to_string(),
                "Euler angles in that sequence (uppercase intrinsic, lowercase extrinsic)",
            ));
        }
    }
    let mut text = String::from("Forms (values in this order):\n");
    let line = |text: &mut String, names: &str, help: &str| {
        text.push_str(&format!("  {names:<22} {help}\n"));
    };
    for (names, help) in &lines {
        line(&mut text, names, help);
    }
    text.push_str("\nOutput only (--to):\n");
    for (name, help, _) in &OUTPUT_ONLY {
        line(&mut text, name, help);
    }
    line(&mut text, ALL.0, ALL.1);
    text.truncate(text.trim_end().len());
    text
}

/// The names of the pose forms, for messages: "pose, pose34, tq, ...".
pub fn pose_forms() -> String {
    let names: Vec<&str> = TABLE
        .iter()
        .filter(|row| row.kind.is_pose())
        .map(|row| row.kind.name())
        .collect();
    names.join(", ")
}

/// The JSON keys of the pose forms (with their default parameters), for messages.
pub fn pose_keys() -> String {
    let keys: Vec<&str> = TABLE
        .iter()
        .filter(|row| row.kind.is_pose())
        .map(|row| row.key)
        .collect();
    keys.join(", ")
}

/// Every name of a form that the help lists (aliases included), for completions.
pub fn listed_names() -> impl Iterator<Item = &'static str> {
    TABLE
        .iter()
        .flat_map(|row| row.names)
        .filter(|n| n.listed != Listed::Hidden)
        .map(|n| n.name)
}

/// Every name of a form, hidden spellings included, for suggestions.
pub fn every_name() -> impl Iterator<Item = &'static str> {
    TABLE.iter().flat_map(|row| row.names).map(|n| n.name)
}

/// The JSON keys of the forms, for messages: each kind's, with its x y z w quaternion's and its
/// Euler sequences' (`euler_SEQ` for the sequences other than ZYX and xyz).
pub fn json_keys() -> Vec<String> {
    let mut keys = Vec::new();
    for row in &TABLE {
        let form = |fixed| {
            FormName {
                kind: row.kind,
                fixed,
            }
            .resolve(EulerSequence::ZYX, false)
        };
        let plain = form(Fixed::Flags);
        keys.push(plain.item().key.to_string());
        if plain.order().is_some() {
            keys.push(
                form(Fixed::Order(QuatOrder::ScalarLast))
                    .item()
                    .key
                    .to_string(),
            );
        }
        if plain.sequence().is_some() {
            keys.push(
                form(Fixed::Sequence(EulerSequence::RPY))
                    .item()
                    .key
                    .to_string(),
            );
            let other = EulerSequence::new([Axis::X, Axis::Y, Axis::Z], true).expect("a sequence");
            let key = form(Fixed::Sequence(other)).item().key;
            keys.push(key.replace(&other.to_string(), "SEQ"));
        }
    }
    keys
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_keys_of_forms_for_messages() {
        assert_eq!(
            json_keys().join(", "),
            "matrix, quat, quat_xyzw, axis_angle, rotvec, ypr, rpy, euler_SEQ, pose, pose34, tq, tq_xyzw, t_ypr, t_rpy, t_euler_SEQ, twist, angle, complex, matrix2, pose2, pose2_matrix"
        );
    }

    #[test]
    fn every_layout_has_distinct_columns_and_keys() {
        let items: Vec<&Item> = Form::all().map(item).collect();
        for (i, a) in items.iter().enumerate() {
            assert_eq!(a.columns.len(), a.names.len());
            for b in &items[..i] {
                assert_ne!(a.key, b.key, "{} {}", a.label, b.label);
            }
            for (j, c) in a.columns.iter().enumerate() {
                assert!(!a.columns[..j].contains(c), "{}: {c}", a.label);
            }
        }
    }

    #[test]
    fn layouts_name_their_order_and_sequence() {
        let zxz: EulerSequence = "ZXZ".parse().unwrap();
        assert_eq!(
            item(Form::Quat(QuatOrder::ScalarLast)).columns,
            ["qx", "qy", "qz", "qw"]
        );
        assert_eq!(item(Form::Quat(QuatOrder::ScalarLast)).key, "quat_xyzw");
        assert_eq!(
            item(Form::Tq(QuatOrder::ScalarLast)).names,
            ["tx", "ty", "tz", "x", "y", "z", "w"]
        );
        assert_eq!(item(Form::Tq(QuatOrder::ScalarLast)).key, "tq_xyzw");
        assert_eq!(
            item(Form::Euler(EulerSequence::RPY, None)).columns,
            ["roll", "pitch", "yaw"]
        );
        assert_eq!(item(Form::Euler(EulerSequence::RPY, None)).key, "rpy");
        assert_eq!(item(Form::Euler(EulerSequence::ZYX, None)).key, "ypr");
        assert_eq!(
            item(Form::Euler(zxz, None)).columns,
            ["euler_ZXZ_1", "euler_ZXZ_2", "euler_ZXZ_3"]
        );
        assert_eq!(item(Form::Euler(zxz, None)).key, "euler_ZXZ");
        assert_eq!(item(Form::TEuler(zxz, None)).key, "t_euler_ZXZ");
        assert_eq!(item(Form::TEuler(EulerSequence::RPY, None)).key, "t_rpy");
        assert_eq!(item(Form::Euler(zxz, None)).label, "euler ZXZ");
    }
}
