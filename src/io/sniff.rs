//! What a stream says of itself before it is read: its first bytes are looked at (and then read
//! again, as the stream) to tell JSON from a CSV header from text, a EuRoC or TUM header, and the
//! delimiter of a CSV header.

use super::buffer::BOM;
use super::trajectory::{is_euroc_header, TUM_HEADER};
use super::{Format, RawInput};
use crate::diag::Error;
use crate::value::{parse_field, ValueError};
use std::io::{Cursor, Read};

/// What the first lines of a stream say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Sniffed {
    /// The format, where the stream names it: `{` or `[` first (JSON), a first line of names (CSV),
    /// a EuRoC header, the column comment of a TUM file; none for anything else (text).
    pub format: Option<Format>,
    /// The delimiter of the first line, where it has a comma, a tab or a semicolon (in that order).
    pub delimiter: Option<u8>,
    /// Whether the stream has nothing but white space.
    pub empty: bool,
}

/// At most this much of a stream is looked at.
const LIMIT: usize = 1 << 16;

/// Looks at the start of `input` (the first line that is not blank or a `#` comment, and those
/// comments), and gives back what it says and the whole stream to read.
pub fn sniff(mut input: RawInput, what: &str) -> Result<(Sniffed, RawInput), Error> {
    let mut head = Vec::new();
    let mut chunk = [0u8; 4096];
    let mut ended = false;
    while head.len() < LIMIT {
        if first_record_line(&head).is_some() {
            break;
        }
        match input.read(&mut chunk) {
            Ok(0) => {
                ended = true;
                break;
            }
            Ok(n) => head.extend_from_slice(&chunk[..n]),
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(source) => {
                return Err(Error::Read {
                    what: what.to_string(),
                    source,
                })
            }
        }
    }
    let sniffed = look(&head);
    // Where the input has ended, it is not read again: a terminal would wait for a second Ctrl-D.
    let whole: RawInput = if ended {
        Box::new(Cursor::new(head))
    } else {
        Box::new(Cursor::new(head).chain(input))
    };
    Ok((sniffed, whole))
}

/// The span of the first line that is not blank or a comment, where it is whole in `head`.
fn first_record_line(head: &[u8]) -> Option<(usize, usize)> {
    let mut start = 0;
    while let Some(i) = memchr::memchr(b'\n', &head[start..]) {
        let line = head[start..start + i].trim_ascii();
        if !line.is_empty() && !line.starts_with(b"#") {
            return Some((start, start + i));
        }
        start += i + 1;
    }
    None
}

/// What the start of a stream says.
fn look(head: &[u8]) -> Sniffed {
    let head = head.strip_prefix(BOM).unwrap_or(head);
    let unknown = Sniffed {
        format: None,
        delimiter: None,
        empty: false,
    };
    let json = Sniffed {
        format: Some(Format::Json),
        ..unknown
    };
    let text = |from: usize| {
        head[from..]
            .iter()
            .copied()
            .find(|b| !b.is_ascii_whitespace())
    };
    match text(0) {
        None => {
            return Sniffed {
                empty: true,
                ..unknown
            }
        }
        Some(b'{') => return json,
        // An array of objects is JSON; numpy's [[1. 0. 0.] ...] is text.
        Some(b'[') => {
            let open = head.iter().position(|&b| b == b'[').expect("found") + 1;
            if matches!(text(open), Some(b'{' | b']')) {
                return json;
            }
        }
        _ => {}
    }
    let mut lines = head.split(|&b| b == b'\n').map(<[u8]>::trim_ascii);
    let mut record = None;
    for line in lines.by_ref() {
        if line.is_empty() {
            continue;
        }
        let Some(comment) = line.strip_prefix(b"#") else {
            record = Some(line);
            break;
        };
        // EuRoC: "#timestamp [ns],p_RS_R_x [m],..." or "#timestamp, p_RS_R_x [m], ...".
        if is_euroc_header(comment) {
            return Sniffed {
                format: Some(Format::Euroc),
                delimiter: Some(b','),
                empty: false,
            };
        }
        // TUM: "# timestamp tx ty tz qx qy qz qw", as TUM's own files and rot write it.
        let words = comment
            .split(u8::is_ascii_whitespace)
            .filter(|w| !w.is_empty());
        if words.eq(TUM_HEADER[1..].split_whitespace().map(str::as_bytes)) {
            return Sniffed {
                format: Some(Format::Tum),
                ..unknown
            };
        }
    }
    let Some(line) = record else {
        return unknown;
    };
    if is_euroc_header(line) {
        return Sniffed {
            format: Some(Format::Euroc),
            delimiter: Some(b','),
            empty: false,
        };
    }
    let delimiter = [b',', b'\t', b';'].into_iter().find(|d| line.contains(d));
    // A header: a delimiter, and fields that are names (none a number) with a letter in each.
    let names = delimiter.is_some_and(|d| {
        line.split(|&b| b == d).all(|field| {
            let field = field.trim_ascii();
            let field = field
                .strip_prefix(b"\"")
                .and_then(|f| f.strip_suffix(b"\""))
                .unwrap_or(field);
            field.iter().any(u8::is_ascii_alphabetic)
                && matches!(parse_field(field), Err(ValueError::NotANumber(_)))
        })
    });
    // Or a header of one column: the column of a form of one value (`theta`, of angles).
    let lone = delimiter.is_none()
        && crate::form::Form::all()
            .any(|f| matches!(f.item().columns, [c] if c.as_bytes() == line.trim_ascii()));
    Sniffed {
        format: (names || lone).then_some(Format::Csv),
        delimiter: delimiter.or(lone.then_some(b',')),
        empty: false,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn format(text: &str) -> Option<Format> {
        look(text.as_bytes()).format
    }

    #[test]
    fn streams_that_name_their_format() {
        assert_eq!(format("{\"quat\": [1, 0, 0, 0]}\n"), Some(Format::Json));
        assert_eq!(format("\u{feff}  [\n{}]"), Some(Format::Json));
        assert_eq!(format("[]"), Some(Format::Json));
        assert!(look(b" \n\t").empty);
        assert_eq!(format("qw,qx,qy,qz\n1,0,0,0\n"), Some(Format::Csv));
        assert_eq!(format("t,\"q w\",x\n"), Some(Format::Csv));
        assert_eq!(format("timestamp\ttx\tty\n"), Some(Format::Csv));
        // One column, of a form of one value; any other lone word is text.
        assert_eq!(format("theta\n0.5\n"), Some(Format::Csv));
        assert_eq!(format("yaw\n0.5\n"), None);
        assert_eq!(
            format("#timestamp [ns],p_RS_R_x [m],p_RS_R_y [m]\n1,2,3\n"),
            Some(Format::Euroc)
        );
        // EuRoC's header without its '#', as some tools write it; a CSV of rot's names is CSV.
        let bare = "timestamp [ns],p_RS_R_x [m],p_RS_R_y [m],p_RS_R_z [m],q_RS_w [],q_RS_x [],q_RS_y [],q_RS_z [],v_RS_R_x [m s^-1]\n";
        assert_eq!(format(bare), Some(Format::Euroc));
        assert_eq!(
            format("timestamp,tx,ty,tz,qw,qx,qy,qz\n"),
            Some(Format::Csv)
        );
        // Not EuRoC's marks: a CSV whose timestamps may be seconds, below a comment that starts
        // "#timestamp".
        assert_eq!(
            format("timestamp,p_x,p_y,p_z,q_w,q_x,q_y,q_z\n1,0,0,0,1,0,0,0\n"),
            Some(Format::Csv)
        );
        assert_eq!(
            format("#timestamp in seconds, pose in world frame\ntimestamp,tx,ty,tz,qw,qx,qy,qz\n"),
            Some(Format::Csv)
        );
        assert_eq!(
            format("#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z []\n1,2,3\n"),
            Some(Format::Euroc)
        );
        assert_eq!(
            format(
                "# ground truth trajectory\n# timestamp tx ty tz qx qy qz qw\n1 0 0 0 0 0 0 1\n"
            ),
            Some(Format::Tum)
        );
        assert_eq!(look(b"a;b\n").delimiter, Some(b';'));
    }

    #[test]
    fn streams_that_do_not() {
        for text in [
            "1 0 0 0\n",
            "1,0,0,0\n",
            "90deg, 0, 0\n",
            "# a comment\n1 2 3\n",
            "",
            "x,1,2\n",
            "1.5 1 2 3 0 0 0 1\n",
            "nan,nan,nan,nan\n",
            "[[1. 0. 0.]\n [0. 1. 0.]\n [0. 0. 1.]]\n",
            "[1, 0, 0, 0]\n",
        ] {
            assert_eq!(format(text), None, "{text}");
        }
    }

    #[test]
    fn the_stream_is_read_whole_after_sniffing() {
        let data = "qw,qx,qy,qz\n1,0,0,0\n".repeat(1000);
        let (s, mut whole) = sniff(Box::new(Cursor::new(data.clone())), "t").unwrap();
        assert_eq!(s.format, Some(Format::Csv));
        let mut back = String::new();
        whole.read_to_string(&mut back).unwrap();
        assert_eq!(back, data);
    }
}
