//! The value and literal parsers: any text parses or fails, never panics, and a parsed number is
//! finite; a literal that parses is a unit rotation.
#![no_main]

use libfuzzer_sys::fuzz_target;
use rot::form::FormOptions;
use rot::literal::{parse_operand, Names, Operand};
use rot::rotation::{EulerSequence, QuatSign};
use rot::value::{parse_field, parse_value, tokens};

fuzz_target!(|data: &[u8]| {
    if let Ok(v) = parse_field(data) {
        assert!(v.number.is_finite());
    }
    let text = String::from_utf8_lossy(data);
    for token in tokens(&text) {
        if let Ok(v) = parse_value(token) {
            assert!(v.number.is_finite());
            // A plain number reads the same through the quick path of CSV fields.
            if v.unit.is_none() {
                if let Ok(w) = parse_field(token.as_bytes()) {
                    assert_eq!(w.number.to_bits(), v.number.to_bits(), "{token}");
                }
            }
        }
    }
    for seq in [EulerSequence::ZYX, "xzx".parse().unwrap()] {
        let names = Names {
            seq,
            scalar_last: seq != EulerSequence::ZYX,
            angle_order: (seq == EulerSequence::ZYX).then(rot::form::AngleOrder::xyz),
            // (look-at: in the axes of OpenCV's camera, RDF, for the second.)
            read_axes: [
                rot::rotation::AxisMap::IDENTITY,
                if seq == EulerSequence::ZYX {
                    rot::rotation::AxisMap::IDENTITY
                } else {
                    "opencv"
                        .parse::<rot::frame::Convention>()
                        .unwrap()
                        .reference_map()
                },
            ],
        };
        if let Ok(Operand::Literal(l)) = parse_operand(&text, names, &FormOptions::default()) {
            let q = l.pose.rotation.to_quat(QuatSign::Keep);
            let n = q.iter().map(|c| c * c).sum::<f64>().sqrt();
            assert!((n - 1.0).abs() < 1e-15, "{text}: {q:?}");
            assert!(l.pose.translation.iter().all(|t| t.is_finite()), "{text}");
        }
    }
});
