//! `--angle-order`: Euler angles given by the axis they turn about rather than in the order they are
//! applied, as engines' inspectors show them (Unity's x, y, z fields; Unreal's FRotator(pitch, yaw,
//! roll)), each angle with its sense where an engine counts it the other way.

use crate::rotation::{from_radians, AngleUnit, Axis, EulerSequence};
use std::fmt;
use std::str::FromStr;

/// The angle each of three values is: the axis it turns about, and whether it is counted the other
/// way (its negation is the angle of the sequence).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AngleOrder {
    slots: [(Axis, bool); 3],
}

impl FromStr for AngleOrder {
    type Err = String;

    /// Three axis letters, each with an optional `-` (or `+`) before it, commas allowed: `xyz`,
    /// `-y,z,-x`.
    fn from_str(s: &str) -> Result<AngleOrder, String> {
        let fail = || {
            Err(format!(
                "'{s}' is no angle order: give x, y and z once each, in the order of the values, \
                 each with - before it where the angle is counted the other way (xyz, -y,z,-x)"
            ))
        };
        let mut slots = Vec::new();
        let mut negated = false;
        for c in s.chars().filter(|c| !matches!(c, ',' | ' ')) {
            match c.to_ascii_lowercase() {
                '-' | '−' if !negated => negated = true,
                '+' if !negated => {}
                'x' | 'y' | 'z' => {
                    let axis = match c.to_ascii_lowercase() {
                        'x' => Axis::X,
                        'y' => Axis::Y,
                        _ => Axis::Z,
                    };
                    slots.push((axis, negated));
                    negated = false;
                }
                _ => return fail(),
            }
        }
        let axes: Vec<Axis> = slots.iter().map(|s| s.0).collect();
        if negated
            || slots.len() != 3
            || !([Axis::X, Axis::Y, Axis::Z].iter()).all(|a| axes.contains(a))
        {
            return fail();
        }
        Ok(AngleOrder {
            slots: [slots[0], slots[1], slots[2]],
        })
    }
}

impl fmt::Display for AngleOrder {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        // Commas where a sign would make the letters hard to read: xyz, -y,z,-x.
        let signed = self.slots.iter().any(|s| s.1);
        for (i, (axis, negated)) in self.slots.iter().enumerate() {
            if i > 0 && signed {
                f.write_str(",")?;
            }
            let letter = match axis {
                Axis::X => "x",
                Axis::Y => "y",
                Axis::Z => "z",
            };
            write!(f, "{}{letter}", if *negated { "-" } else { "" })?;
        }
        Ok(())
    }
}

/// Why an angle order does not apply to a sequence.
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("--angle-order names the angles by their axes, which the sequence {0} turns about twice; use a sequence of three different axes (as ZYX or zxy), or no --angle-order")]
pub struct ProperSequence(pub EulerSequence);

impl AngleOrder {
    /// Every order: the six orders of the axes, each angle counted either way.
    pub fn all() -> impl Iterator<Item = AngleOrder> {
        let perms = [
            [Axis::X, Axis::Y, Axis::Z],
            [Axis::X, Axis::Z, Axis::Y],
            [Axis::Y, Axis::X, Axis::Z],
            [Axis::Y, Axis::Z, Axis::X],
            [Axis::Z, Axis::X, Axis::Y],
            [Axis::Z, Axis::Y, Axis::X],
        ];
        perms.into_iter().flat_map(|axes| {
            (0..8).map(move |signs| AngleOrder {
                slots: std::array::from_fn(|i| (axes[i], signs & (1 << i) != 0)),
            })
        })
    }

    /// How many of the angles are counted the other way.
    pub fn negations(&self) -> usize {
        self.slots.iter().filter(|s| s.1).count()
    }

    /// The angles in axis order x, y, z, unsigned.
    pub fn xyz() -> AngleOrder {
        AngleOrder {
            slots: [(Axis::X, false), (Axis::Y, false), (Axis::Z, false)],
        }
    }

    /// For each place of the sequence, the value that holds its angle and whether it is negated.
    pub fn places(&self, seq: EulerSequence) -> Result<[(usize, bool); 3], ProperSequence> {
        if seq.is_proper() {
            return Err(ProperSequence(seq));
        }
        Ok(seq.axes().map(|axis| {
            let k = self
                .slots
                .iter()
                .position(|s| s.0 == axis)
                .expect("every axis has a slot");
            (k, self.slots[k].1)
        }))
    }

    /// Whether the order is the sequence's own (the values need no reordering).
    pub fn is_sequence_order(&self, seq: EulerSequence) -> bool {
        self.places(seq)
            .is_ok_and(|p| p == [(0, false), (1, false), (2, false)])
    }

    /// Euler angles of `seq`, in its order, as they are written by axis: an angle counted the other
    /// way negated (−0 as 0, and −π as π, so that the ranges stay (−π, π]). (A sequence the order
    /// does not apply to was refused when the plan was settled: its angles are left as they are.)
    pub fn written(&self, seq: EulerSequence, angles: [f64; 3], unit: AngleUnit) -> [f64; 3] {
        let Ok(places) = self.places(seq) else {
            return angles;
        };
        let half_turn = from_radians(std::f64::consts::PI, unit);
        let mut out = [0.0; 3];
        for (j, (k, negated)) in places.into_iter().enumerate() {
            out[k] = match (negated, 0.0 - angles[j]) {
                (false, _) => angles[j],
                (true, x) if x == -half_turn => half_turn,
                (true, x) => x,
            };
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orders_parse_and_place_values() {
        let unreal: AngleOrder = "-y,z,-x".parse().unwrap();
        assert_eq!(unreal, "-yz-x".parse().unwrap());
        assert_eq!(unreal.to_string(), "-y,z,-x");
        // ZYX: yaw (z) is the second value, pitch (y) the first negated, roll (x) the third negated.
        assert_eq!(
            unreal.places(EulerSequence::ZYX),
            Ok([(1, false), (0, true), (2, true)])
        );
        let unity = AngleOrder::xyz();
        let zxy: EulerSequence = "zxy".parse().unwrap();
        assert_eq!(unity.places(zxy), Ok([(2, false), (0, false), (1, false)]));
        assert!(unity.is_sequence_order(EulerSequence::RPY));
        assert!(!unity.is_sequence_order(zxy));
        let zxz: EulerSequence = "ZXZ".parse().unwrap();
        assert_eq!(unity.places(zxz), Err(ProperSequence(zxz)));
        // Written by axis: ZYX angles (yaw 1, pitch 2, roll 3) as Unreal's pitch, yaw, roll.
        let d = AngleUnit::Degrees;
        assert_eq!(
            unreal.written(EulerSequence::ZYX, [10.0, 20.0, 30.0], d),
            [-20.0, 10.0, -30.0]
        );
        assert_eq!(
            unreal.written(EulerSequence::ZYX, [180.0, 0.0, -180.0], d),
            [0.0, 180.0, 180.0]
        );
        assert_eq!(AngleOrder::all().count(), 48);
        assert_eq!(unreal.negations(), 2);
        for bad in ["xy", "xyzx", "xxz", "x-", "abc", "--xyz"] {
            assert!(bad.parse::<AngleOrder>().is_err(), "{bad}");
        }
    }
}
