//! The header of a trajectory file, where it has one: which pose column each name is (`tx`,
//! `p_RS_R_x [m]`, `qw`, `q_RS_w []`, ...), whether a header is EuRoC's, and whether it names the
//! columns in the format's order.

use super::TUM_HEADER;
use crate::diag::{Error, Location};
use crate::io::Format;

/// A EuRoC line's columns, for messages.
pub const EUROC_LINE: &str = "timestamp [ns], p x y z, q w x y z";

/// What a header names a pose column: a translation or a quaternion component, and its axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Column {
    /// A translation component (`tx`, `x`, `p_RS_R_x [m]`), of the axis `x`, `y` or `z`.
    T(u8),
    /// A quaternion component (`qw`, `q_RS_w []`), of `w`, `x`, `y` or `z`.
    Q(u8),
}

/// The pose columns of a TUM line, after its timestamp.
const TUM_COLUMNS: [Column; 7] = [
    Column::T(b'x'),
    Column::T(b'y'),
    Column::T(b'z'),
    Column::Q(b'x'),
    Column::Q(b'y'),
    Column::Q(b'z'),
    Column::Q(b'w'),
];

/// The pose columns of a EuRoC line, after its timestamp.
const EUROC_COLUMNS: [Column; 7] = [
    Column::T(b'x'),
    Column::T(b'y'),
    Column::T(b'z'),
    Column::Q(b'w'),
    Column::Q(b'x'),
    Column::Q(b'y'),
    Column::Q(b'z'),
];

/// The names of a header line (with no `#`): split at commas (EuRoC) or white space (TUM).
fn header_names(header: &[u8], format: Format) -> Vec<&[u8]> {
    let split: Box<dyn Iterator<Item = &[u8]>> = if format == Format::Euroc {
        Box::new(header.split(|&b| b == b','))
    } else {
        Box::new(header.split(u8::is_ascii_whitespace))
    };
    split
        .map(<[u8]>::trim_ascii)
        .filter(|n| !n.is_empty() || format == Format::Euroc)
        .collect()
}

/// The pose columns a header names after its timestamp (whose name starts with `time` or `stamp`,
/// or is `t` or `ts`), where it names them all, with their prefixes (`p_RS_R`, `q_RS`, or none);
/// none for a line that is no header of a pose. A translation's name starts with `t` or `p` (`tx`,
/// `pos_x`, `p_RS_R_x [m]`), a quaternion's with `q`, `rot` or `o` (`qw`, `rot_w`, `orientation.w`);
/// a bare axis letter is the translation's for the first three, the quaternion's after them. Units
/// in brackets, case, `_` and `.` do not count.
fn header_columns(names: &[&[u8]]) -> Option<[(Column, Vec<u8>); 7]> {
    let first = names.first()?.to_ascii_lowercase();
    let time = first.starts_with(b"time")
        || first.starts_with(b"stamp")
        || first == b"t"
        || first == b"ts";
    if !time || names.len() < 8 {
        return None;
    }
    let mut out = Vec::with_capacity(7);
    for (i, name) in names[1..8].iter().enumerate() {
        let name = name
            .split(|&b| b == b'[')
            .next()
            .unwrap_or(name)
            .trim_ascii();
        let word: Vec<u8> = name.to_ascii_lowercase();
        let (&axis, stem) = word.split_last()?;
        if !matches!(axis, b'w' | b'x' | b'y' | b'z') {
            return None;
        }
        let stem: Vec<u8> = stem
            .iter()
            .copied()
            .filter(|b| !matches!(b, b'_' | b'.'))
            .collect();
        let quaternion =
            stem.starts_with(b"q") || stem.starts_with(b"rot") || stem.starts_with(b"o");
        let kind = match stem.first() {
            _ if quaternion => Column::Q(axis),
            Some(b'p' | b't') if axis != b'w' => Column::T(axis),
            None if i < 3 && axis != b'w' => Column::T(axis),
            None => Column::Q(axis),
            _ => return None,
        };
        out.push((kind, word[..word.len() - 1].to_vec()));
    }
    out.try_into().ok()
}

/// Whether a header line (with its `#` or without) is EuRoC's: a timestamp, then pose columns, with
/// EuRoC's own marks: the timestamp's unit `[ns]`, or the names of EuRoC's frames (`p_RS_R_x [m]`,
/// `q_RS_w []`). A CSV header of other names (`timestamp,tx,...`, a timestamp in seconds) is not.
pub fn is_euroc_header(line: &[u8]) -> bool {
    let names = header_names(line, Format::Euroc);
    let first = names.first().map(|n| n.to_ascii_lowercase());
    let nanoseconds = first.is_some_and(|n| n.starts_with(b"timestamp") && n.ends_with(b"[ns]"));
    (nanoseconds && names.len() > 1)
        || header_columns(&names).is_some_and(|columns| {
            columns.iter().all(|(c, stem)| match c {
                Column::T(_) => stem.starts_with(b"p_rs"),
                Column::Q(_) => stem.starts_with(b"q_rs"),
            })
        })
}

/// Whether `line` is a header that names the pose columns of `format`, in its order; an error where
/// it names them in another (the poses would be read wrong).
pub fn check(format: Format, line: &[u8], at: Location) -> Result<bool, Error> {
    let expected = match format {
        Format::Tum => TUM_COLUMNS,
        Format::Euroc => EUROC_COLUMNS,
        Format::Kitti | Format::Text | Format::Csv | Format::Json => return Ok(false),
    };
    let names = header_names(line, format);
    let Some(columns) = header_columns(&names) else {
        return Ok(false);
    };
    let found: Vec<Column> = columns.iter().map(|(c, _)| *c).collect();
    if found == expected {
        return Ok(true);
    }
    // The quaternion's components, in the order of the columns.
    let order = |columns: &[Column]| -> Vec<String> {
        columns
            .iter()
            .filter_map(|c| match c {
                Column::Q(a) => Some((*a as char).to_string()),
                Column::T(_) => None,
            })
            .collect()
    };
    let written: Vec<String> = names[1..8]
        .iter()
        .map(|n| String::from_utf8_lossy(n).into_owned())
        .collect();
    let why = if found[..3] == expected[..3] && order(&found).len() == 4 {
        format!(
            "its quaternion is {}, and a {} line's is {}",
            order(&found).join(" "),
            format.name(),
            order(&expected).join(" ")
        )
    } else {
        format!(
            "a {} line is {}",
            format.name(),
            if format == Format::Tum {
                &TUM_HEADER[2..]
            } else {
                EUROC_LINE
            }
        )
    };
    let csv = if format == Format::Tum {
        format!("-i csv --delimiter ' ', under a header of rot's names without the '#': {}, in the file's order", &TUM_HEADER[2..])
    } else {
        "-i csv, under a header of rot's names without the '#': timestamp_ns,tx,ty,tz,qx,qy,qz,qw, in the file's order".to_string()
    };
    Err(Error::input(
        at,
        format!(
            "the header names the pose columns {}, but {why}: read as {}, every pose would be wrong; reorder the columns, or read the file as CSV ({csv})",
            written.join(" "),
            format.name()
        ),
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn columns(line: &str, format: Format) -> Option<Vec<Column>> {
        let names = header_names(line.as_bytes(), format);
        header_columns(&names).map(|c| c.iter().map(|(c, _)| *c).collect())
    }

    #[test]
    fn headers_name_their_columns() {
        let tum = Some(TUM_COLUMNS.to_vec());
        assert_eq!(columns("timestamp tx ty tz qx qy qz qw", Format::Tum), tum);
        assert_eq!(columns("t x y z q_x q_y q_z q_w", Format::Tum), tum);
        assert_eq!(columns("time x y z x y z w", Format::Tum), tum);
        assert_eq!(
            columns("timestamp pos.x pos.y pos.z orientation.x orientation.y orientation.z orientation.w", Format::Tum),
            tum
        );
        let euroc = Some(EUROC_COLUMNS.to_vec());
        assert_eq!(
            columns("timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],v_RS_R_x [m s^-1]", Format::Euroc),
            euroc
        );
        // Not headers of poses.
        assert_eq!(columns("ground truth of the robot", Format::Tum), None);
        assert_eq!(columns("timestamp tx ty tz qx qy qz", Format::Tum), None);
        assert_eq!(columns("timestamp a b c d e f g", Format::Tum), None);
    }

    #[test]
    fn euroc_headers_have_euroc_marks() {
        assert!(is_euroc_header(b"timestamp [ns],p_RS_R_x [m]"));
        assert!(is_euroc_header(
            b"timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z []"
        ));
        assert!(!is_euroc_header(b"timestamp,tx,ty,tz,qw,qx,qy,qz"));
        assert!(!is_euroc_header(b"timestamp,p_x,p_y,p_z,q_w,q_x,q_y,q_z"));
        assert!(!is_euroc_header(
            b"timestamp in seconds, pose in world frame"
        ));
    }

    #[test]
    fn a_header_in_another_order_is_an_error() {
        let at = Location::Line(1);
        assert_eq!(
            check(Format::Tum, b" timestamp tx ty tz qx qy qz qw", at).ok(),
            Some(true)
        );
        assert_eq!(check(Format::Tum, b" a comment", at).ok(), Some(false));
        let e = check(Format::Tum, b" timestamp tx ty tz qw qx qy qz", at).unwrap_err();
        assert!(
            e.to_string()
                .contains("its quaternion is w x y z, and a TUM line's is x y z w"),
            "{e}"
        );
        let e = check(Format::Euroc, b"timestamp,qw,qx,qy,qz,tx,ty,tz", at).unwrap_err();
        assert!(
            e.to_string()
                .contains("a EuRoC line is timestamp [ns], p x y z, q w x y z"),
            "{e}"
        );
    }
}
